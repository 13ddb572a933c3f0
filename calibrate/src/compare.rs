//! Model choice: several laws fitted to the same records, ranked by AIC with ΔAIC and
//! Akaike weights w_i = exp(−Δ_i/2)/Σ exp(−Δ_j/2) (Burnham & Anderson 2002, §2.9).
//! AIC compares likelihoods of the same observations, so every law ranked must give the
//! same quantity (μ laws with μ laws): a μ fit and a φ fit have no common likelihood.

use crate::data::Records;
use crate::engine::FitError;
use crate::lawfit::{fit_law, LawRequest, Settings};
use crate::report::FitReport;
use crate::verdict::short;
use rheocal_laws::registry::LawSpec;
use serde_json::{json, Value};

/// `Err` with one line naming the laws and their quantities unless every spec of `specs`
/// gives the same output quantity.
pub fn same_quantity(specs: &[&LawSpec]) -> Result<(), String> {
    let Some(first) = specs.first() else {
        return Ok(());
    };
    if specs.iter().all(|s| s.output == first.output) {
        return Ok(());
    }
    let each: Vec<String> = specs
        .iter()
        .map(|s| format!("{} gives {}", s.name, s.output))
        .collect();
    Err(format!(
        "Akaike weights rank laws of one quantity, but {}: compare laws of one quantity (fit the others apart, or jointly with --law a+b)",
        each.join(", ")
    ))
}

/// One row of the ranking.
#[derive(Debug, Clone)]
pub struct Ranked {
    pub law: String,
    pub report: Result<FitReport, FitError>,
    pub delta_aic: f64,
    pub weight: f64,
}

/// Fits every law of `laws` (each with its default columns and free set) and ranks the
/// fits by AIC; laws that could not be fitted come last with their error. Laws unknown or
/// of different quantities are refused ([`same_quantity`]).
pub fn compare(
    records: &Records,
    laws: &[String],
    template: &LawRequest,
    settings: Settings,
) -> Result<Vec<Ranked>, FitError> {
    let specs: Vec<&LawSpec> = laws
        .iter()
        .map(|l| {
            rheocal_laws::registry::find(l)
                .ok_or_else(|| FitError::Bad(format!("--compare: unknown law '{l}'")))
        })
        .collect::<Result<_, _>>()?;
    same_quantity(&specs).map_err(|e| FitError::Bad(format!("--compare: {e}")))?;
    let mut rows: Vec<Ranked> = laws
        .iter()
        .map(|law| {
            let req = LawRequest {
                law: law.clone(),
                ..template.clone()
            };
            Ranked {
                law: law.clone(),
                report: fit_law(records, &req, settings),
                delta_aic: f64::NAN,
                weight: f64::NAN,
            }
        })
        .collect();
    let best = rows
        .iter()
        .filter_map(|r| r.report.as_ref().ok().map(|f| f.aic))
        .fold(f64::INFINITY, f64::min);
    let total: f64 = rows
        .iter()
        .filter_map(|r| {
            r.report
                .as_ref()
                .ok()
                .map(|f| (-(f.aic - best) / 2.0).exp())
        })
        .sum();
    for r in &mut rows {
        if let Ok(f) = &r.report {
            r.delta_aic = f.aic - best;
            r.weight = (-r.delta_aic / 2.0).exp() / total;
        }
    }
    rows.sort_by(|a, b| match (&a.report, &b.report) {
        (Ok(x), Ok(y)) => x.aic.total_cmp(&y.aic),
        (Ok(_), Err(_)) => std::cmp::Ordering::Less,
        (Err(_), Ok(_)) => std::cmp::Ordering::Greater,
        _ => std::cmp::Ordering::Equal,
    });
    Ok(rows)
}

/// One row as JSON: the ranking figures, then the fit's parameters with their errors.
pub fn row_json(r: &Ranked) -> Value {
    match &r.report {
        Ok(f) => {
            let full = f.to_json();
            json!({"law": r.law, "k": f.free.len(), "chi2_dof": full["chi2_dof"], "aic": full["aic"],
                   "delta_aic": r.delta_aic, "weight": r.weight, "bic": full["bic"],
                   "identifiable": f.identifiable, "reasons": f.reasons,
                   "params": full["params"], "warnings": f.warnings})
        }
        Err(e) => json!({"law": r.law, "error": e.to_string()}),
    }
}

/// The ranking as a text table.
pub fn table(rows: &[Ranked]) -> String {
    let mut s = format!(
        "{:<18} {:>3} {:>10} {:>11} {:>8} {:>7} {:>11} {:>12}\n",
        "law", "k", "chi2/dof", "AIC", "dAIC", "weight", "BIC", "identifiable"
    );
    for r in rows {
        match &r.report {
            Ok(f) => {
                s += &format!(
                    "{:<18} {:>3} {:>10} {:>11} {:>8} {:>7.3} {:>11} {:>12}\n",
                    r.law,
                    f.free.len(),
                    short(f.chi2_dof),
                    short(f.aic),
                    short(r.delta_aic),
                    r.weight,
                    short(f.bic),
                    if f.identifiable { "yes" } else { "NO" }
                );
                if !f.identifiable {
                    s += &format!("{:<18} not identifiable: {}\n", "", f.reasons.join("; "));
                }
            }
            Err(e) => s += &format!("{:<18} not fitted: {e}\n", r.law),
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synth::{geomspace, noisy};
    use rheocal_laws::registry::AnyLaw;

    /// Jop glass beads (laws.md §1).
    const JOP: [f64; 3] = [0.38186287, 0.64346838, 0.279];

    fn jop_records(lo: f64, hi: f64) -> Records {
        let law = AnyLaw::build("jop", &JOP).unwrap();
        noisy(&law, &[geomspace(lo, hi, 20)], &[0.003; 20], 3)
    }

    #[test]
    fn laws_of_different_quantities_are_refused() {
        let r = Records::from_columns(&[
            ("I", &[0.01, 0.1, 0.3]),
            ("mu", &[0.4, 0.5, 0.55]),
            ("phi", &[0.6, 0.58, 0.55]),
        ]);
        let laws = ["jop".to_string(), "phi-hyperbolic".to_string()];
        let e = compare(&r, &laws, &LawRequest::new("jop"), Settings::default()).unwrap_err();
        assert_eq!(
            e.to_string(),
            "--compare: Akaike weights rank laws of one quantity, but jop gives mu, phi-hyperbolic gives phi: compare laws of one quantity (fit the others apart, or jointly with --law a+b)"
        );
    }

    #[test]
    fn the_table_gives_the_reason_of_a_not_identifiable_verdict() {
        // Data only at high I: the plateau mu -> mu_s is never reached.
        let r = jop_records(0.5, 5.0);
        let laws = ["jop".to_string(), "hm".to_string()];
        let rows = compare(&r, &laws, &LawRequest::new("jop"), Settings::default()).unwrap();
        let t = table(&rows);
        let jop = rows.iter().find(|r| r.law == "jop").unwrap();
        let f = jop.report.as_ref().unwrap();
        assert!(!f.identifiable);
        assert!(
            f.reasons
                .iter()
                .any(|w| w.starts_with("no data below I = 0.5000")),
            "{:?}",
            f.reasons
        );
        assert!(
            t.lines()
                .any(|l| l.trim_start().starts_with("not identifiable: ") && l.contains("mu_s")),
            "{t}"
        );
        // The JSON row carries the parameters with their errors.
        let j = row_json(jop);
        assert!(j["params"]["mu_s"]["value"].as_f64().is_some(), "{j}");
        assert!(j["params"]["I0"].get("stderr").is_some(), "{j}");
    }
}
