//! `rheocal eval LAW --param k=v ... --at x1,x2,...`: evaluates any registry law of
//! `rheocal-laws` at points and prints one JSON object with the resolved parameters, the
//! values and the derivative with respect to the law's first argument.

use super::CliError;
use rheocal_laws::{AnyLaw, LawError, LawSpec};
use serde_json::{json, Map, Value};

/// Arguments of `rheocal eval`.
#[derive(clap::Args, Debug)]
#[command(after_long_help = law_table())]
pub struct Args {
    /// Law name, e.g. jop, hm, barker, barker-hm, phi-hyperbolic, boyer-mu, krieger-dougherty,
    /// mu-eff-pg, kim-kamrin, gidaspow (an unknown name prints the full list).
    pub law: String,
    /// A parameter as NAME=VALUE (repeat the flag); optional parameters take their defaults.
    #[arg(long = "param", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    pub params: Vec<String>,
    /// Comma-separated points; a point of a two-argument law is x:y in the law's argument
    /// order (e.g. I:pg_star). Values outside a law's domain print as null.
    #[arg(long, value_name = "X1,X2,...", allow_hyphen_values = true)]
    pub at: String,
}

pub fn main(args: &Args) -> Result<(), CliError> {
    let spec = super::law_name::resolve(&args.law, "")?;
    let values = parse_params(spec, &args.params)?;
    let law = AnyLaw::build(spec.name, &values).map_err(bad)?;
    let points = parse_points(spec, &args.at)?;
    let out = report(&law, &points);
    println!("{out}");
    Ok(())
}

/// The `--help` table of every law: name, arguments → output, parameters (optional ones
/// with their default, "derived" when the law derives them).
fn law_table() -> String {
    let mut out = String::from("Laws (arguments -> output; parameters):\n");
    for s in rheocal_laws::laws() {
        let params: Vec<String> = s
            .params
            .iter()
            .map(|p| match p.default {
                None => p.name.to_string(),
                Some(d) if d.is_nan() => format!("[{}: derived]", p.name),
                Some(d) => format!("[{}={d}]", p.name),
            })
            .collect();
        let params = if params.is_empty() {
            "no parameters".to_string()
        } else {
            params.join(", ")
        };
        out.push_str(&format!(
            "  {:<18} {} -> {}; {}\n",
            s.name,
            s.args.join(":"),
            s.output,
            params
        ));
    }
    out
}

fn bad(e: LawError) -> CliError {
    CliError::bad(e.to_string())
}

/// The parameter vector in spec order, NaN where not given (default or derived).
fn parse_params(spec: &LawSpec, given: &[String]) -> Result<Vec<f64>, CliError> {
    let mut values = vec![f64::NAN; spec.params.len()];
    let mut seen = vec![false; spec.params.len()];
    let valid = || {
        spec.params
            .iter()
            .map(|p| p.name)
            .collect::<Vec<_>>()
            .join(", ")
    };
    for item in given {
        let (name, text) = item
            .split_once('=')
            .ok_or_else(|| CliError::bad(format!("--param '{item}' must be NAME=VALUE")))?;
        let name = name.trim();
        let k = spec
            .params
            .iter()
            .position(|p| p.name == name)
            .ok_or_else(|| {
                let list = if spec.params.is_empty() {
                    "none".to_string()
                } else {
                    valid()
                };
                CliError::bad(format!(
                    "unknown parameter '{name}' for law {}; valid parameters: {list}",
                    spec.name
                ))
            })?;
        if seen[k] {
            return Err(CliError::bad(format!("--param {name} is given twice")));
        }
        seen[k] = true;
        let v = parse_number(text, &format!("--param {name}"))?;
        if !v.is_finite() {
            // NaN would read as "not given" (default or derived); say so instead.
            return Err(CliError::bad(format!(
                "--param {name}: '{}' is not a finite number",
                text.trim()
            )));
        }
        values[k] = v;
    }
    Ok(values)
}

/// The points of `--at`, each with exactly as many coordinates as the law has arguments.
fn parse_points(spec: &LawSpec, at: &str) -> Result<Vec<Vec<f64>>, CliError> {
    let n = spec.args.len();
    at.split(',')
        .map(|point| {
            let coords: Vec<&str> = point.split(':').collect();
            if coords.len() != n {
                return Err(CliError::bad(format!(
                    "--at point '{}' of law {} needs {n} value(s) {}",
                    point.trim(),
                    spec.name,
                    spec.args.join(":")
                )));
            }
            coords.iter().map(|c| parse_number(c, "--at")).collect()
        })
        .collect()
}

fn parse_number(text: &str, what: &str) -> Result<f64, CliError> {
    let t = text.trim();
    t.parse::<f64>()
        .map_err(|_| CliError::bad(format!("{what}: '{t}' is not a number")))
}

/// The JSON object: law, argument and output names, resolved parameters, points, values
/// and ∂/∂(first argument). NaN (outside the domain) is printed as null.
fn report(law: &AnyLaw, points: &[Vec<f64>]) -> Value {
    let spec = law.spec();
    let mut params = Map::new();
    for (p, v) in spec.params.iter().zip(law.params()) {
        params.insert(p.name.to_string(), json!(v));
    }
    let at: Vec<Value> = points
        .iter()
        .map(|x| if x.len() == 1 { json!(x[0]) } else { json!(x) })
        .collect();
    let values: Vec<f64> = points.iter().map(|x| law.eval(x)).collect();
    let derivative: Vec<f64> = points.iter().map(|x| law.deriv(x)).collect();
    json!({
        "law": spec.name,
        "args": spec.args,
        "output": spec.output,
        "params": params,
        "at": at,
        "values": values,
        "derivative": derivative,
        "derivative_with_respect_to": spec.args[0],
    })
}
