//! The result of a fit as the user sees it: parameters with standard errors and 95 %
//! profile intervals, correlations, χ²/dof, AIC, BIC, R², residuals, the identifiability
//! verdict and its warnings — as JSON (the documented form first, details after) and as
//! a short text table.

use crate::loss::Loss;
use crate::profile::{Interval, Limit};
use crate::verdict::short;
use serde_json::{json, Map, Value};

/// How a parameter got its value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParamStatus {
    Free,
    Fixed,
    /// Computed by the law from the others (barker's I1).
    Derived,
}

impl ParamStatus {
    pub fn name(&self) -> &'static str {
        match self {
            ParamStatus::Free => "free",
            ParamStatus::Fixed => "fixed",
            ParamStatus::Derived => "derived",
        }
    }
    pub fn parse(s: &str) -> Option<ParamStatus> {
        match s {
            "free" => Some(ParamStatus::Free),
            "fixed" => Some(ParamStatus::Fixed),
            "derived" => Some(ParamStatus::Derived),
            _ => None,
        }
    }
}

/// One parameter of the result.
#[derive(Debug, Clone)]
pub struct ParamResult {
    /// Name (qualified "law.name" in a joint fit).
    pub name: String,
    pub law: String,
    pub value: f64,
    /// Standard error of a free parameter.
    pub stderr: Option<f64>,
    /// 95 % profile interval of a free parameter, when computed.
    pub ci95: Option<Interval>,
    pub status: ParamStatus,
    pub unit: String,
}

/// The columns one law was fitted on.
#[derive(Debug, Clone)]
pub struct PartInfo {
    pub law: String,
    pub x: Vec<String>,
    pub y: String,
    pub sigma: Option<String>,
    pub n_points: usize,
    /// 1 − SS_res/SS_tot of this law's own (unweighted) values.
    pub r2: f64,
}

/// A complete fit result.
#[derive(Debug, Clone)]
pub struct FitReport {
    /// The law, or the laws joined by '+' for a joint fit.
    pub law: String,
    pub parts: Vec<PartInfo>,
    pub params: Vec<ParamResult>,
    /// Names of the free parameters: the order of `correlation`.
    pub free: Vec<String>,
    pub correlation: Vec<Vec<f64>>,
    pub chi2: f64,
    pub dof: usize,
    pub chi2_dof: f64,
    pub aic: f64,
    pub bic: f64,
    /// Condition number of the unit-diagonal JᵀJ.
    pub condition: f64,
    /// Model − data, every observation in record order (part after part).
    pub residuals: Vec<f64>,
    pub identifiable: bool,
    pub warnings: Vec<String>,
    /// Why the fit is not identifiable (empty when it is): the verdict's findings, then the
    /// plain-language hints of [`crate::hints`]; each is also among `warnings`.
    pub reasons: Vec<String>,
    pub loss: Loss,
    pub absolute_sigma: bool,
    pub solver: String,
    pub iterations: u64,
    pub converged: bool,
}

/// A finite number as JSON, anything else as null.
fn num(v: f64) -> Value {
    serde_json::Number::from_f64(v).map_or(Value::Null, Value::Number)
}

fn limit_json(l: Limit) -> Value {
    match l {
        Limit::At(v) => num(v),
        _ => Value::Null,
    }
}

impl FitReport {
    /// The parameter called `name`.
    pub fn param(&self, name: &str) -> Option<&ParamResult> {
        self.params.iter().find(|p| p.name == name)
    }

    /// R² of a single-law fit (of the first law for a joint fit).
    pub fn r2(&self) -> f64 {
        self.parts.first().map_or(f64::NAN, |p| p.r2)
    }

    /// Number of observations.
    pub fn n_points(&self) -> usize {
        self.parts.iter().map(|p| p.n_points).sum()
    }

    /// The JSON form: `law, params{name:{value, stderr, ...}}, correlation, chi2_dof, aic,
    /// bic, identifiable, warnings`, then the details.
    pub fn to_json(&self) -> Value {
        let mut params = Map::new();
        for p in &self.params {
            let mut m = Map::new();
            m.insert("value".into(), num(p.value));
            m.insert("stderr".into(), p.stderr.map_or(Value::Null, num));
            if let Some(ci) = p.ci95 {
                m.insert(
                    "ci95".into(),
                    json!([limit_json(ci.lower), limit_json(ci.upper)]),
                );
            }
            m.insert("status".into(), json!(p.status.name()));
            m.insert("unit".into(), json!(p.unit));
            params.insert(p.name.clone(), Value::Object(m));
        }
        let corr: Vec<Value> = self
            .correlation
            .iter()
            .map(|row| Value::Array(row.iter().map(|&c| num(c)).collect()))
            .collect();
        let parts: Vec<Value> = self
            .parts
            .iter()
            .map(|p| json!({"law": p.law, "x": p.x, "y": p.y, "sigma": p.sigma, "n_points": p.n_points, "r2": num(p.r2)}))
            .collect();
        let mut m = Map::new();
        m.insert("law".into(), json!(self.law));
        m.insert("params".into(), Value::Object(params));
        m.insert("correlation".into(), Value::Array(corr));
        m.insert("chi2_dof".into(), num(self.chi2_dof));
        m.insert("aic".into(), num(self.aic));
        m.insert("bic".into(), num(self.bic));
        m.insert("identifiable".into(), json!(self.identifiable));
        m.insert("warnings".into(), json!(self.warnings));
        m.insert("free".into(), json!(self.free));
        m.insert("r2".into(), num(self.r2()));
        m.insert("chi2".into(), num(self.chi2));
        m.insert("dof".into(), json!(self.dof));
        m.insert("n_points".into(), json!(self.n_points()));
        m.insert("condition".into(), num(self.condition));
        m.insert(
            "sigma".into(),
            json!(if self.absolute_sigma {
                "absolute"
            } else {
                "none: errors scaled by chi2/dof"
            }),
        );
        m.insert(
            "loss".into(),
            json!({"kind": self.loss.kind.name(), "scale": num(self.loss.scale)}),
        );
        m.insert("solver".into(), json!({"name": self.solver, "iterations": self.iterations, "converged": self.converged}));
        m.insert("parts".into(), Value::Array(parts));
        m.insert(
            "residuals".into(),
            Value::Array(self.residuals.iter().map(|&r| num(r)).collect()),
        );
        Value::Object(m)
    }

    /// The text report: a parameter table, the statistics and the warnings.
    pub fn to_text(&self) -> String {
        let mut s = format!("law {}  ({} points", self.law, self.n_points());
        for p in &self.parts {
            s += &format!(
                "; {} = {}({}){}",
                p.y,
                p.law,
                p.x.join(", "),
                p.sigma
                    .as_ref()
                    .map_or(String::new(), |c| format!(" ± {c}"))
            );
        }
        s += ")\n";
        s += &format!(
            "{:<16} {:>14} {:>12} {:>30}\n",
            "parameter", "value", "stderr", "95 % profile interval"
        );
        for p in &self.params {
            let se = p.stderr.map_or_else(|| p.status.name().to_string(), short);
            let ci = p.ci95.map_or(String::new(), |c| {
                let f = |l: Limit| match l {
                    Limit::At(v) => short(v),
                    Limit::Bound(b) => format!("bound {}", short(b)),
                    Limit::Open(_) => "open".into(),
                };
                format!("[{}, {}]", f(c.lower), f(c.upper))
            });
            s += &format!(
                "{:<16} {:>14} {:>12} {:>30}\n",
                p.name,
                short(p.value),
                se,
                ci
            );
        }
        s += &format!(
            "chi2/dof {}  (chi2 {}, dof {}; {})  AIC {}  BIC {}  R2 {}\n",
            short(self.chi2_dof),
            short(self.chi2),
            self.dof,
            if self.absolute_sigma {
                "absolute sigma"
            } else {
                "no sigma: errors scaled by chi2/dof"
            },
            short(self.aic),
            short(self.bic),
            short(self.r2())
        );
        if self.free.len() > 1 {
            s += "correlation:\n";
            for (i, row) in self.correlation.iter().enumerate() {
                let cells: Vec<String> = row.iter().map(|c| format!("{c:>7.3}")).collect();
                s += &format!("  {:<14} {}\n", self.free[i], cells.join(" "));
            }
        }
        s += &format!(
            "identifiable: {}\n",
            if self.identifiable { "yes" } else { "NO" }
        );
        for w in &self.warnings {
            s += &format!("warning: {w}\n");
        }
        s
    }
}
