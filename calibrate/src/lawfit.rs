//! Fits of registry laws to records: picks the columns (a law's arguments, its output and
//! `<output>_err` as σ by default), decides which parameters are free (required ones),
//! fixed (`--fix`, or optional ones at their default unless freed) or derived (barker's
//! I1), builds the [`FitProblem`], runs the [`engine`] and assembles the [`FitReport`].
//! Several laws fitted on the same records at once (μ(I) with Φ(I)) form a joint fit with
//! one parameter vector and one covariance.

use crate::bounds::Bounds;
use crate::data::Records;
use crate::engine::{self, FitError, Passes};
use crate::guess;
use crate::hints;
use crate::loss::{Loss, LossKind};
use crate::model::{Model, Rejected};
use crate::problem::FitProblem;
use crate::report::{FitReport, ParamResult, ParamStatus, PartInfo};
use rheocal_laws::registry::{self, AnyLaw, LawSpec};

/// 1.4826 × the median absolute deviation estimates a Gaussian σ (robust scale).
const MAD_TO_SIGMA: f64 = 1.4826;
/// Floor of the robust loss scale relative to the residual RMS, for data fitted exactly.
const SCALE_FLOOR: f64 = 1e-12;

/// Where σ comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum SigmaChoice {
    /// `<output>_err` if the records have it, no σ otherwise.
    Auto,
    Column(String),
    /// Unit weights; errors scaled by χ²/dof.
    Unweighted,
}

/// One law to fit and how.
#[derive(Debug, Clone)]
pub struct LawRequest {
    pub law: String,
    /// Argument columns; empty = the law's argument names.
    pub x: Vec<String>,
    /// Value column; `None` = the law's output name.
    pub y: Option<String>,
    pub sigma: SigmaChoice,
    /// Parameters held at a value.
    pub fixed: Vec<(String, f64)>,
    /// Optional parameters to fit instead of holding at their default.
    pub freed: Vec<String>,
}

impl LawRequest {
    /// The law with every default (columns, σ, free set).
    pub fn new(law: &str) -> LawRequest {
        LawRequest {
            law: law.to_string(),
            x: vec![],
            y: None,
            sigma: SigmaChoice::Auto,
            fixed: vec![],
            freed: vec![],
        }
    }
}

/// Settings shared by every part of a fit.
#[derive(Debug, Clone, Copy)]
pub struct Settings {
    pub loss: LossKind,
    /// Scale of a robust loss in units of σ; `None`: 1 with a σ column, the robust spread
    /// (1.4826 MAD) of the l2 residuals without.
    pub loss_scale: Option<f64>,
    pub profile: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            loss: LossKind::L2,
            loss_scale: None,
            profile: true,
        }
    }
}

/// One law on its records, ready to evaluate.
struct Part {
    spec: &'static LawSpec,
    /// Argument vectors, row-major (n × args).
    x: Vec<f64>,
    n: usize,
    /// Offset of this part's parameters in the full vector.
    offset: usize,
}

/// Several laws side by side: the full vector is their parameter vectors concatenated,
/// the observations their outputs concatenated.
struct JointModel {
    parts: Vec<Part>,
}

impl Model for JointModel {
    fn n_obs(&self) -> usize {
        self.parts.iter().map(|p| p.n).sum()
    }
    fn predict(&self, theta: &[f64], out: &mut [f64]) -> Result<(), Rejected> {
        let mut at = 0;
        for p in &self.parts {
            let np = p.spec.params.len();
            let law = AnyLaw::build(p.spec.name, &theta[p.offset..p.offset + np])
                .map_err(|e| Rejected(e.to_string()))?;
            crate::fast_eval::eval_points(&law, &p.x, &mut out[at..at + p.n]);
            at += p.n;
        }
        Ok(())
    }
}

/// A part's columns after defaults.
struct Resolved {
    spec: &'static LawSpec,
    x_cols: Vec<String>,
    y_col: String,
    sigma_col: Option<String>,
    x: Vec<f64>,
    first_x: Vec<f64>,
    y: Vec<f64>,
    sigma: Option<Vec<f64>>,
    /// Per parameter: fixed value, or None if free; derived ones are NaN-fixed.
    values: Vec<f64>,
    status: Vec<ParamStatus>,
}

fn bad(msg: String) -> FitError {
    FitError::Bad(msg)
}

fn resolve(records: &Records, req: &LawRequest) -> Result<Resolved, FitError> {
    let spec = registry::find(&req.law).ok_or_else(|| {
        let names: Vec<&str> = registry::laws().iter().map(|l| l.name).collect();
        bad(format!(
            "unknown law '{}' (known: {})",
            req.law,
            names.join(", ")
        ))
    })?;
    let x_cols: Vec<String> = if req.x.is_empty() {
        spec.args.iter().map(|s| s.to_string()).collect()
    } else {
        req.x.clone()
    };
    if x_cols.len() != spec.args.len() {
        return Err(bad(format!(
            "law '{}' takes {} argument column(s) ({}), got {} in --x",
            spec.name,
            spec.args.len(),
            spec.args.join(", "),
            x_cols.len()
        )));
    }
    let y_col = req.y.clone().unwrap_or_else(|| spec.output.to_string());
    let sigma_col = match &req.sigma {
        SigmaChoice::Auto => Some(format!("{y_col}_err")).filter(|c| records.has(c)),
        SigmaChoice::Column(c) => Some(c.clone()),
        SigmaChoice::Unweighted => None,
    };
    let cols: Vec<Vec<f64>> = x_cols
        .iter()
        .map(|c| records.column(c))
        .collect::<Result<_, _>>()
        .map_err(|e| bad(e.0))?;
    let y = records.column(&y_col).map_err(|e| bad(e.0))?;
    let sigma = match &sigma_col {
        Some(c) => Some(records.sigma_column(c).map_err(|e| bad(e.0))?),
        None => None,
    };
    let n = y.len();
    let mut x = Vec::with_capacity(n * cols.len());
    for i in 0..n {
        x.extend(cols.iter().map(|c| c[i]));
    }
    for (name, _) in &req.fixed {
        if spec.param(name).is_none() {
            return Err(bad(unknown_param(spec, name)));
        }
    }
    let mut values = Vec::new();
    let mut status = Vec::new();
    for p in spec.params {
        let fixed = req.fixed.iter().find(|(n, _)| n == p.name).map(|(_, v)| *v);
        let freed = req.freed.iter().any(|n| n == p.name);
        let (v, s) = match (fixed, p.default) {
            (Some(v), _) => {
                if !(v >= p.lower && v <= p.upper) {
                    return Err(bad(format!(
                        "--fix {}={v}: outside the domain of {} [{}, {}]",
                        p.name, p.name, p.lower, p.upper
                    )));
                }
                (v, ParamStatus::Fixed)
            }
            (None, Some(d)) if d.is_nan() => {
                if freed {
                    return Err(bad(format!(
                        "{} of law '{}' is derived from the others and cannot be fitted",
                        p.name, spec.name
                    )));
                }
                (f64::NAN, ParamStatus::Derived)
            }
            (None, Some(d)) if !freed => (d, ParamStatus::Fixed),
            _ => (f64::NAN, ParamStatus::Free),
        };
        values.push(v);
        status.push(s);
    }
    for name in &req.freed {
        if spec.param(name).is_none() {
            return Err(bad(unknown_param(spec, name)));
        }
    }
    Ok(Resolved {
        spec,
        first_x: cols[0].clone(),
        x_cols,
        y_col,
        sigma_col,
        x,
        y,
        sigma,
        values,
        status,
    })
}

fn unknown_param(spec: &LawSpec, name: &str) -> String {
    let names: Vec<&str> = spec.params.iter().map(|p| p.name).collect();
    format!(
        "law '{}' has no parameter '{name}' (parameters: {})",
        spec.name,
        names.join(", ")
    )
}

/// Fits one law.
pub fn fit_law(
    records: &Records,
    req: &LawRequest,
    settings: Settings,
) -> Result<FitReport, FitError> {
    fit_joint(records, std::slice::from_ref(req), settings)
}

/// Fits several laws jointly on the same records (one part per request).
pub fn fit_joint(
    records: &Records,
    reqs: &[LawRequest],
    settings: Settings,
) -> Result<FitReport, FitError> {
    if reqs.is_empty() {
        return Err(bad("no law to fit".into()));
    }
    let parts: Vec<Resolved> = reqs
        .iter()
        .map(|r| resolve(records, r))
        .collect::<Result<_, _>>()?;
    let with_sigma = parts.iter().filter(|p| p.sigma.is_some()).count();
    if with_sigma != 0 && with_sigma != parts.len() {
        return Err(bad(
            "a joint fit needs a σ column for every law or for none (mixing error bars with unit weights has no meaning)".into(),
        ));
    }
    let absolute_sigma = with_sigma > 0;
    let joint = parts.len() > 1;
    let qualify = |p: &Resolved, name: &str| {
        if joint {
            format!("{}.{name}", p.spec.name)
        } else {
            name.to_string()
        }
    };

    // Full vector, free list with bounds, names, starts.
    let mut base = Vec::new();
    let mut free = Vec::new();
    let mut names = Vec::new();
    let mut model_parts = Vec::new();
    let mut part_starts = Vec::new();
    let mut offsets = Vec::new();
    let (mut y, mut sigma) = (Vec::new(), Vec::new());
    for p in &parts {
        let offset = base.len();
        let free_here: Vec<usize> = (0..p.values.len())
            .filter(|&j| p.status[j] == ParamStatus::Free)
            .collect();
        for &j in &free_here {
            let ps = &p.spec.params[j];
            free.push((offset + j, Bounds::new(ps.lower, ps.upper)));
            names.push(qualify(p, ps.name));
        }
        part_starts.push(guess::starts(p.spec, &free_here, &p.first_x, &p.y));
        offsets.push(offset);
        base.extend_from_slice(&p.values);
        model_parts.push(Part {
            spec: p.spec,
            x: p.x.clone(),
            n: p.y.len(),
            offset,
        });
        y.extend_from_slice(&p.y);
        if let Some(s) = &p.sigma {
            sigma.extend_from_slice(s);
        }
    }
    // Starts of a joint fit: the k-th start of every part side by side (cycling).
    let n_starts = part_starts.iter().map(Vec::len).max().unwrap_or(1);
    let starts: Vec<Vec<f64>> = (0..n_starts)
        .map(|k| {
            part_starts
                .iter()
                .flat_map(|s| s[k % s.len()].clone())
                .collect()
        })
        .collect();
    let model = JointModel { parts: model_parts };
    let l2 = FitProblem::new(
        &model,
        y.clone(),
        absolute_sigma.then_some(sigma),
        base,
        free,
        Loss::L2,
    );
    let passes = Passes {
        absolute_sigma,
        profile: settings.profile,
    };
    let (fitted, loss) = if settings.loss == LossKind::L2 {
        (engine::fit(&l2, &names, &starts, passes)?, Loss::L2)
    } else {
        // The robust fit starts from the l2 optimum; its scale is in units of σ.
        let first = engine::fit(
            &l2,
            &names,
            &starts,
            Passes {
                profile: false,
                ..passes
            },
        )?;
        let scale = settings.loss_scale.unwrap_or_else(|| {
            if absolute_sigma {
                1.0
            } else {
                robust_spread(&first.uncertainty.residuals)
            }
        });
        let loss = Loss::new(settings.loss, scale);
        let robust = l2.clone().with_loss(loss);
        let mut rs = vec![first.optimum.theta.clone()];
        rs.extend(starts.iter().cloned());
        (engine::fit(&robust, &names, &rs, passes)?, loss)
    };

    // Assemble the report: every parameter of every part, in spec order.
    let mut params = Vec::new();
    let mut infos = Vec::new();
    let mut free_k = 0;
    let mut at = 0;
    let mut part_index = 0;
    let mut warnings = fitted.verdict.warnings.clone();
    let mut reasons = fitted.verdict.reasons.clone();
    for p in &parts {
        let full = l2.full(&fitted.optimum.theta);
        let offset = offsets[part_index];
        part_index += 1;
        let resolved = AnyLaw::build(p.spec.name, &full[offset..offset + p.values.len()])
            .map(|l| l.params())
            .unwrap_or_else(|_| full[offset..offset + p.values.len()].to_vec());
        let mut part_free = Vec::new();
        for (j, ps) in p.spec.params.iter().enumerate() {
            let status = p.status[j];
            let (stderr, ci95) = if status == ParamStatus::Free {
                let k = free_k;
                free_k += 1;
                part_free.push((ps.name, k));
                (Some(fitted.uncertainty.stderr[k]), fitted.intervals[k])
            } else {
                (None, None)
            };
            params.push(ParamResult {
                name: qualify(p, ps.name),
                law: p.spec.name.to_string(),
                value: resolved[j],
                stderr,
                ci95,
                status,
                unit: ps.unit.to_string(),
            });
        }
        let n = p.y.len();
        let part_res = &fitted.uncertainty.residuals[at..at + n];
        at += n;
        let hinted = hints::for_law(
            p.spec,
            &p.first_x,
            &resolved,
            &part_free,
            &fitted.verdict.flags,
        );
        if !fitted.verdict.identifiable {
            reasons.extend(hinted.iter().cloned());
        }
        warnings.extend(hinted);
        infos.push(PartInfo {
            law: p.spec.name.to_string(),
            x: p.x_cols.clone(),
            y: p.y_col.clone(),
            sigma: p.sigma_col.clone(),
            n_points: n,
            r2: r2(&p.y, part_res),
        });
    }
    let unc = &fitted.uncertainty;
    let k = names.len();
    Ok(FitReport {
        law: parts
            .iter()
            .map(|p| p.spec.name)
            .collect::<Vec<_>>()
            .join("+"),
        parts: infos,
        params,
        free: names,
        correlation: (0..k)
            .map(|i| (0..k).map(|j| unc.correlation[(i, j)]).collect())
            .collect(),
        chi2: unc.chi2,
        dof: unc.dof(),
        chi2_dof: unc.chi2_dof(),
        aic: unc.aic(),
        bic: unc.bic(),
        condition: unc.condition,
        residuals: unc.residuals.clone(),
        identifiable: fitted.verdict.identifiable,
        warnings,
        reasons,
        loss,
        absolute_sigma,
        solver: fitted.optimum.solver.name().to_string(),
        iterations: fitted.optimum.iterations,
        converged: fitted.optimum.converged,
    })
}

fn r2(y: &[f64], residuals: &[f64]) -> f64 {
    let mean = y.iter().sum::<f64>() / y.len() as f64;
    let ss_tot: f64 = y.iter().map(|v| (v - mean).powi(2)).sum();
    let ss_res: f64 = residuals.iter().map(|r| r * r).sum();
    1.0 - ss_res / ss_tot
}

/// 1.4826 × median |r|: the σ of Gaussian residuals, unmoved by a few outliers.
fn robust_spread(residuals: &[f64]) -> f64 {
    let mut a: Vec<f64> = residuals.iter().map(|r| r.abs()).collect();
    a.sort_by(f64::total_cmp);
    let med = if a.len() % 2 == 1 {
        a[a.len() / 2]
    } else {
        0.5 * (a[a.len() / 2 - 1] + a[a.len() / 2])
    };
    let rms = (residuals.iter().map(|r| r * r).sum::<f64>() / residuals.len() as f64).sqrt();
    (MAD_TO_SIGMA * med)
        .max(SCALE_FLOOR * rms)
        .max(f64::MIN_POSITIVE)
}
