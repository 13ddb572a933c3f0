//! PARAMS.toml, the record of a calibration: the law(s), every parameter with its status,
//! standard error and 95 % profile interval, the data file with its SHA-256, and the
//! fit's statistics and warnings. `rheocal export` and `--fix-from` read it back.

use crate::data::Records;
use crate::profile::Limit;
use crate::report::{FitReport, ParamStatus};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// The whole file.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Record {
    pub fit: FitSection,
    pub law: Vec<LawSection>,
    /// SHA-256 of the PARAMS.toml text this record was parsed from (not stored in it).
    #[serde(skip)]
    pub sha256: Option<String>,
}

/// Where the fit came from and how good it is.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitSection {
    /// The law, or laws joined by '+'.
    pub law: String,
    pub data: String,
    pub data_sha256: String,
    pub n_points: usize,
    /// "absolute" (σ column) or "none" (errors scaled by χ²/dof).
    pub sigma: String,
    pub loss: String,
    pub loss_scale: f64,
    pub chi2: f64,
    pub dof: usize,
    pub chi2_dof: f64,
    pub aic: f64,
    pub bic: f64,
    pub r2: f64,
    pub identifiable: bool,
    pub warnings: Vec<String>,
    pub solver: String,
    pub rheocal_version: String,
    /// Particle diameter (m) and density (kg/m³) that define I = γ̇ d/sqrt(P/ρs) in the
    /// data: its `d` and `rho_s` columns when it has them with one value each; absent in
    /// records written before they were kept, or when the data does not carry them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub d: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rho_s: Option<f64>,
}

/// One law and its parameters.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LawSection {
    pub name: String,
    pub x: Vec<String>,
    pub y: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sigma: Option<String>,
    /// Smallest and largest value of each argument (`x` order) in the fitted data; empty in
    /// records written before they were kept.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub x_min: Vec<f64>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub x_max: Vec<f64>,
    pub param: Vec<ParamSection>,
}

/// One parameter.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParamSection {
    pub name: String,
    pub value: f64,
    /// "free", "fixed" or "derived".
    pub status: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stderr: Option<f64>,
    /// 95 % profile interval ends; absent where the profile stays open.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ci95_lower: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ci95_upper: Option<f64>,
    #[serde(default)]
    pub unit: String,
}

/// Lower-case hex SHA-256 of bytes.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// A finite value, or None (TOML has no null; an infinite error bar is left out).
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

impl Record {
    /// The record of `report`, fitted to the file `data` whose bytes are `data_bytes`.
    pub fn of(report: &FitReport, data: &str, data_bytes: &[u8]) -> Record {
        let table = std::str::from_utf8(data_bytes)
            .ok()
            .and_then(|t| Records::parse(t, data).ok());
        let column = |name: &str| -> Vec<f64> {
            table
                .as_ref()
                .and_then(|t| t.column(name).ok())
                .map(|c| c.into_iter().filter(|v| v.is_finite()).collect())
                .unwrap_or_default()
        };
        let range = |names: &[String]| -> (Vec<f64>, Vec<f64>) {
            let cols: Vec<Vec<f64>> = names.iter().map(|n| column(n)).collect();
            if cols.iter().any(|c| c.is_empty()) {
                return (vec![], vec![]);
            }
            cols.iter()
                .map(|c| {
                    let lo = c.iter().copied().fold(f64::INFINITY, f64::min);
                    let hi = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                    (lo, hi)
                })
                .unzip()
        };
        // One value for the whole data set, or none.
        let single = |name: &str| -> Option<f64> {
            let c = column(name);
            (!c.is_empty() && c.iter().all(|&v| v == c[0])).then(|| c[0])
        };
        let law = report
            .parts
            .iter()
            .map(|part| LawSection {
                name: part.law.clone(),
                x: part.x.clone(),
                y: part.y.clone(),
                sigma: part.sigma.clone(),
                x_min: range(&part.x).0,
                x_max: range(&part.x).1,
                param: report
                    .params
                    .iter()
                    .filter(|p| p.law == part.law)
                    .map(|p| ParamSection {
                        name: p.name.rsplit('.').next().unwrap_or(&p.name).to_string(),
                        value: p.value,
                        status: p.status.name().into(),
                        stderr: p.stderr.and_then(finite),
                        ci95_lower: p.ci95.and_then(|c| match c.lower {
                            Limit::At(v) => Some(v),
                            _ => None,
                        }),
                        ci95_upper: p.ci95.and_then(|c| match c.upper {
                            Limit::At(v) => Some(v),
                            _ => None,
                        }),
                        unit: p.unit.clone(),
                    })
                    .collect(),
            })
            .collect();
        Record {
            fit: FitSection {
                law: report.law.clone(),
                data: data.to_string(),
                data_sha256: sha256_hex(data_bytes),
                n_points: report.n_points(),
                sigma: if report.absolute_sigma {
                    "absolute".into()
                } else {
                    "none".into()
                },
                loss: report.loss.kind.name().into(),
                loss_scale: report.loss.scale,
                chi2: report.chi2,
                dof: report.dof,
                chi2_dof: report.chi2_dof,
                aic: report.aic,
                bic: report.bic,
                r2: report.r2(),
                identifiable: report.identifiable,
                warnings: report.warnings.clone(),
                solver: report.solver.clone(),
                rheocal_version: env!("CARGO_PKG_VERSION").into(),
                d: single("d"),
                rho_s: single("rho_s"),
            },
            law,
            sha256: None,
        }
    }

    /// TOML text, with a header comment.
    pub fn to_toml(&self) -> String {
        let body = toml::to_string(self).expect("a record always serialises");
        format!("# rheocal calibration record: written by `rheocal fit`, read by `rheocal export`.\n{body}")
    }

    /// Parses PARAMS.toml text; `source` names it in errors, which give the line and the
    /// key. Text that is not a calibration record at all (a CSV, a scene) is refused as such.
    pub fn parse(text: &str, source: &str) -> Result<Record, String> {
        let not_a_record = || {
            format!("{source} is not a PARAMS.toml (the calibration record `rheocal fit --out` writes, with [fit] and [[law]] tables)")
        };
        match toml::from_str::<toml::Table>(text) {
            Ok(t) if t.contains_key("fit") || t.contains_key("law") => {}
            _ => return Err(not_a_record()),
        }
        let r: Record = toml::from_str(text).map_err(|e| located(text, source, &e))?;
        for l in &r.law {
            for p in &l.param {
                if ParamStatus::parse(&p.status).is_none() {
                    return Err(format!(
                        "{source}: law {} parameter {}: status '{}' is not free, fixed or derived",
                        l.name, p.name, p.status
                    ));
                }
            }
        }
        if r.law.is_empty() {
            return Err(format!("{source}: no [[law]] table"));
        }
        Ok(Record {
            sha256: Some(sha256_hex(text.as_bytes())),
            ..r
        })
    }
}

/// A TOML error as "SOURCE: line N, key K: message" (the key when the error points into a
/// `key = value` line), on one line.
fn located(text: &str, source: &str, e: &toml::de::Error) -> String {
    let msg = e.message().replace('\n', " ");
    let Some(span) = e.span() else {
        return format!("{source}: {msg}");
    };
    let start = span.start.min(text.len());
    let line_no = text[..start].matches('\n').count() + 1;
    let line = text.lines().nth(line_no - 1).unwrap_or("");
    match line.split_once('=') {
        Some((key, _)) if !line.trim_start().starts_with('[') => {
            format!("{source}: line {line_no}, key {}: {msg}", key.trim())
        }
        _ => format!("{source}: line {line_no} ({}): {msg}", line.trim()),
    }
}

impl LawSection {
    /// Parameter values in the order of the registry's spec (a name missing from the file
    /// is NaN: the law's default).
    pub fn values_in_spec_order(
        &self,
        spec: &rheocal_laws::registry::LawSpec,
    ) -> Result<Vec<f64>, String> {
        for p in &self.param {
            if spec.param(&p.name).is_none() {
                return Err(format!("law {} has no parameter '{}'", self.name, p.name));
            }
        }
        Ok(spec
            .params
            .iter()
            .map(|ps| {
                self.param
                    .iter()
                    .find(|p| p.name == ps.name)
                    .map_or(f64::NAN, |p| p.value)
            })
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = "[fit]\nlaw = \"jop\"\ndata = \"d.csv\"\ndata_sha256 = \"0\"\nn_points = 3\nsigma = \"none\"\nloss = \"l2\"\nloss_scale = 1.0\nchi2 = 0.0\ndof = 0\nchi2_dof = 0.0\naic = 0.0\nbic = 0.0\nr2 = 1.0\nidentifiable = true\nwarnings = []\nsolver = \"lm\"\nrheocal_version = \"0\"\n\n[[law]]\nname = \"jop\"\nx = [\"I\"]\ny = \"mu\"\n\n[[law.param]]\nname = \"mu_s\"\nvalue = 0.38\nstatus = \"free\"\n";

    #[test]
    fn an_old_record_without_the_embedding_fields_still_reads() {
        let r = Record::parse(GOOD, "P.toml").unwrap();
        assert_eq!(r.law[0].param[0].value, 0.38);
        assert!(r.law[0].x_min.is_empty() && r.fit.d.is_none() && r.fit.rho_s.is_none());
        assert_eq!(
            r.sha256.as_deref(),
            Some(sha256_hex(GOOD.as_bytes()).as_str())
        );
    }

    #[test]
    fn errors_give_the_line_and_the_key() {
        let bad = GOOD.replace("value = 0.38", "value = \"high\"");
        let e = Record::parse(&bad, "P.toml").unwrap_err();
        assert!(
            e.starts_with("P.toml: line 27, key value: invalid type"),
            "{e}"
        );
        assert!(!e.contains('\n'));
        let bad = GOOD.replace("n_points = 3\n", "");
        let e = Record::parse(&bad, "P.toml").unwrap_err();
        assert!(e.contains("missing field `n_points`"), "{e}");
        assert!(e.starts_with("P.toml: line 1 ([fit])"), "{e}");
    }

    #[test]
    fn a_csv_is_refused_as_not_a_record() {
        for text in ["I,mu\n0.1,0.4\n", "[scene]\nseed = 1\n", ""] {
            let e = Record::parse(text, "data.csv").unwrap_err();
            assert!(e.starts_with("data.csv is not a PARAMS.toml"), "{e}");
        }
    }

    #[test]
    fn sha256_of_a_known_string() {
        // FIPS 180-2 test vector.
        assert_eq!(
            sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }
}
