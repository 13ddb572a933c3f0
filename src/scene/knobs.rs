//! The knobs of a fidelity ladder (`rheocal chart`): `--knob NAME=v1,v2,...` names any
//! scene key by its dotted path and the values to try. Each point of the ladder is the
//! scene file with the knob values set on its parsed TOML table *before* validation (the
//! sweep expansion, `sweep::expand`), so a misspelt knob gets the scene's own one-line
//! unknown-key error and a bad value the key's own range error.
//!
//! The reference of the chart is the highest-fidelity point: every knob at its most
//! faithful value, known for the keys below (`fidelity_direction`) and given with
//! `--reference NAME=v` for any other key (or to choose another reference).

use super::error::SceneError;
use super::sweep::{expand, SweepPoint};
use super::{diagnose::from_toml_error, read_text};
use std::path::Path;
use toml::{Table, Value};

/// Which way a knob's value raises fidelity.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// A larger value is more faithful (more grains, stiffer grains, more strain).
    Higher,
    /// A smaller value is more faithful (a smaller time step, a smaller roughness).
    Lower,
}

/// The keys whose fidelity direction is known: more grains (less finite-size error),
/// stiffer grains (nearer the rigid limit), more strain (smaller error bars), a wider
/// lubrication cut-off (fewer neglected films) are more faithful; a smaller time step
/// (smaller integration error) and a smaller roughness (nearer smooth spheres) too.
pub const KNOWN_DIRECTIONS: [(&str, Direction); 6] = [
    ("particles.count", Direction::Higher),
    ("contact.stiffness_ratio", Direction::Higher),
    ("run.strain", Direction::Higher),
    ("lubrication.cutoff", Direction::Higher),
    ("run.timestep_fraction", Direction::Lower),
    ("lubrication.roughness", Direction::Lower),
];

/// The fidelity direction of `key`, if known.
pub fn fidelity_direction(key: &str) -> Option<Direction> {
    KNOWN_DIRECTIONS
        .iter()
        .find(|(k, _)| *k == key)
        .map(|(_, d)| *d)
}

/// One knob: its dotted key, its values and the text each was given as (for labels).
#[derive(Clone, Debug)]
pub struct Knob {
    pub key: String,
    pub values: Vec<Value>,
    pub texts: Vec<String>,
    /// Index into `values` of the reference value.
    pub reference: usize,
}

impl Knob {
    /// The last part of the key (`stiffness_ratio`), for point labels.
    pub fn short(&self) -> &str {
        self.key.rsplit('.').next().unwrap_or(&self.key)
    }
    /// Value indices in order of rising fidelity (ending at the reference when it is the
    /// most faithful; with an unknown direction, the order given, reference last).
    pub fn rising(&self) -> Vec<usize> {
        let mut idx: Vec<usize> = (0..self.values.len()).collect();
        if let Some(dir) = fidelity_direction(&self.key) {
            idx.sort_by(|&a, &b| {
                let (x, y) = (number(&self.values[a]), number(&self.values[b]));
                let o = x.total_cmp(&y);
                if dir == Direction::Higher {
                    o
                } else {
                    o.reverse()
                }
            });
        } else {
            idx.retain(|&i| i != self.reference);
            idx.push(self.reference);
        }
        idx
    }
}

/// A TOML value as a number (integers and floats; NaN otherwise).
fn number(v: &Value) -> f64 {
    match v {
        Value::Integer(i) => *i as f64,
        Value::Float(f) => *f,
        _ => f64::NAN,
    }
}

/// One value as TOML reads it (`1e4`, `500`, `true`), or as a string when it is no TOML
/// value (`hertz`).
fn parse_value(text: &str) -> Value {
    toml::from_str::<Table>(&format!("v = {text}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| Value::String(text.to_string()))
}

/// `NAME=v1,v2,...` → (NAME, [(value, text)]).
pub fn parse_knob(arg: &str) -> Result<(String, Vec<(Value, String)>), String> {
    let (key, list) = arg.split_once('=').ok_or_else(|| {
        format!("--knob {arg}: write NAME=v1,v2,... (e.g. contact.stiffness_ratio=1e3,1e4,1e5)")
    })?;
    let key = key.trim();
    if key.is_empty() {
        return Err(format!("--knob {arg}: the key before '=' is empty"));
    }
    let values: Vec<(Value, String)> = list
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| (parse_value(s), s.to_string()))
        .collect();
    if values.is_empty() {
        return Err(format!("--knob {arg}: give at least one value after '='"));
    }
    Ok((key.to_string(), values))
}

/// `NAME=v` → (NAME, text of v).
pub fn parse_reference(arg: &str) -> Result<(String, String), String> {
    let (k, v) = arg
        .split_once('=')
        .ok_or_else(|| format!("--reference {arg}: write NAME=v, one of the --knob values"))?;
    Ok((k.trim().to_string(), v.trim().to_string()))
}

/// The reference index of a knob: the `--reference` value when given, else its most
/// faithful value.
fn reference_of(
    key: &str,
    values: &[(Value, String)],
    given: Option<&String>,
) -> Result<usize, String> {
    if let Some(text) = given {
        let want = parse_value(text);
        return values
            .iter()
            .position(|(v, t)| *v == want || t == text)
            .ok_or_else(|| {
                let list: Vec<&str> = values.iter().map(|(_, t)| t.as_str()).collect();
                format!(
                    "--reference {key}={text} is not one of the --knob {key} values ({})",
                    list.join(",")
                )
            });
    }
    let dir = fidelity_direction(key).ok_or_else(|| {
        format!("--knob {key}: which value is the most faithful is not known for this key; name it with --reference {key}=v")
    })?;
    let mut best = 0;
    for (k, (v, _)) in values.iter().enumerate() {
        let (x, b) = (number(v), number(&values[best].0));
        if x.is_nan() {
            return Err(format!(
                "--knob {key}: {} is not a number; name the reference with --reference {key}=v",
                values[k].1
            ));
        }
        let better = match dir {
            Direction::Higher => x > b,
            Direction::Lower => x < b,
        };
        if better {
            best = k;
        }
    }
    Ok(best)
}

/// A ladder of fidelities of one scene: its knobs and every point of their product.
#[derive(Clone, Debug)]
pub struct Ladder {
    pub file: String,
    pub knobs: Vec<Knob>,
    /// The cartesian product of the knobs, the last knob varying fastest.
    pub points: Vec<SweepPoint>,
    /// Index into `points` of the reference (every knob at its reference value).
    pub reference: usize,
}

impl Ladder {
    /// The value index of knob `k` at point `index` (mixed radix, last knob fastest).
    pub fn rung(&self, index: usize, k: usize) -> usize {
        let inner: usize = self.knobs[k + 1..]
            .iter()
            .map(|kn| kn.values.len())
            .product();
        (index / inner) % self.knobs[k].values.len()
    }
    /// The point whose knobs sit at `rungs`.
    pub fn index_of(&self, rungs: &[usize]) -> usize {
        rungs
            .iter()
            .zip(&self.knobs)
            .fold(0, |acc, (&r, kn)| acc * kn.values.len() + r)
    }
    /// The point's label: `stiffness_ratio = 1e4, count = 500`, each value as given.
    pub fn label(&self, index: usize) -> String {
        (0..self.knobs.len())
            .map(|k| {
                let kn = &self.knobs[k];
                format!("{} = {}", kn.short(), kn.texts[self.rung(index, k)])
            })
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// The ladder of the scene at `path` over `knobs` (`--knob` arguments) with the
/// `--reference` choices `references`.
pub fn load_ladder(
    path: &Path,
    knobs: &[String],
    references: &[String],
) -> Result<Ladder, SceneError> {
    let file = path.display().to_string();
    let bad = |m: String| SceneError::new(&file, None, m);
    if knobs.is_empty() {
        return Err(bad("give at least one --knob NAME=v1,v2,...".into()));
    }
    let mut parsed = Vec::new();
    for k in knobs {
        let (key, values) = parse_knob(k).map_err(bad)?;
        if parsed.iter().any(|(p, _): &(String, _)| *p == key) {
            return Err(bad(format!(
                "--knob {key} is given twice; list all its values in one"
            )));
        }
        parsed.push((key, values));
    }
    // The scene first: a misspelt knob is the scene's own unknown-key error.
    let text = read_text(path)?;
    let base: Table = toml::from_str(&text).map_err(|e| from_toml_error(&e, &text, &file))?;
    let dir = path.parent().unwrap_or_else(|| Path::new("."));
    let lists: Vec<(String, Vec<Value>)> = parsed
        .iter()
        .map(|(k, v)| (k.clone(), v.iter().map(|(x, _)| x.clone()).collect()))
        .collect();
    let points = expand(&base, dir, &file, &lists, "knob point")?;
    let mut refs = Vec::new();
    for r in references {
        let (key, v) = parse_reference(r).map_err(bad)?;
        if !parsed.iter().any(|(p, _)| *p == key) {
            return Err(bad(format!(
                "--reference {key}: not one of the --knob keys"
            )));
        }
        refs.push((key, v));
    }
    let mut out = Vec::new();
    for (key, values) in parsed {
        let given = refs.iter().find(|(k, _)| *k == key).map(|(_, v)| v);
        let reference = match values.len() {
            1 => 0,
            _ => reference_of(&key, &values, given).map_err(bad)?,
        };
        out.push(Knob {
            key,
            texts: values.iter().map(|(_, t)| t.clone()).collect(),
            values: values.into_iter().map(|(v, _)| v).collect(),
            reference,
        });
    }
    let mut ladder = Ladder {
        file,
        knobs: out,
        points,
        reference: 0,
    };
    let rungs: Vec<usize> = ladder.knobs.iter().map(|k| k.reference).collect();
    ladder.reference = ladder.index_of(&rungs);
    Ok(ladder)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn knob_values_parse_as_toml_and_keep_their_text() {
        let (k, v) = parse_knob("contact.stiffness_ratio=1e3, 1e4").unwrap();
        assert_eq!(k, "contact.stiffness_ratio");
        assert_eq!(v[0], (Value::Float(1000.0), "1e3".to_string()));
        assert_eq!(
            parse_knob("particles.count=500").unwrap().1[0].0,
            Value::Integer(500)
        );
        assert_eq!(
            parse_knob("contact.model=hertz").unwrap().1[0].0,
            Value::String("hertz".into())
        );
        assert!(parse_knob("particles.count").is_err());
        assert!(parse_knob("particles.count=").is_err());
    }

    #[test]
    fn the_reference_is_the_most_faithful_value_or_the_one_named() {
        let vals = |s: &str| parse_knob(s).unwrap().1;
        assert_eq!(
            reference_of("run.timestep_fraction", &vals("k=0.1,0.02,0.05"), None).unwrap(),
            1
        );
        assert_eq!(
            reference_of("particles.count", &vals("k=100,400,200"), None).unwrap(),
            1
        );
        assert_eq!(
            reference_of("particles.count", &vals("k=100,400"), Some(&"100".into())).unwrap(),
            0
        );
        let e = reference_of("contact.friction", &vals("k=0.1,0.5"), None).unwrap_err();
        assert!(e.contains("--reference contact.friction=v"), "{e}");
        assert!(reference_of("particles.count", &vals("k=100,400"), Some(&"7".into())).is_err());
    }
}
