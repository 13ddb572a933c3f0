//! The plots of `rheocal fit`: for each fitted quantity, the data with their error bars
//! and every fitted curve with its 95 % confidence band (delta method: the variance of the
//! prediction is gᵀ C g, g the gradient of the law with respect to the free parameters by
//! central differences, C their covariance), solid over the data's range and dashed beyond;
//! and the normalised residuals (data − fit)/σ. SVG + PNG, as the demo draws them.

use rheocal::plot::{curve_plot, residual_plot, Curve, Points};
use rheocal_calibrate::data::Records;
use rheocal_calibrate::report::{FitReport, ParamStatus};
use rheocal_laws::AnyLaw;
use std::path::{Path, PathBuf};

/// Two-sided 95 % point of the standard normal distribution.
const Z95: f64 = 1.959964;
/// Relative step of the central differences of the band, times max(|θ|, σθ).
const FD_STEP: f64 = 1e-5;
/// Ratio max/min of positive arguments from which the x axis is logarithmic.
const LOG_SPAN: f64 = 10.0;
/// Points of the curve grid, and how far beyond the data it runs (a factor on a log axis,
/// a fraction of the span on a linear one) to show the extrapolation.
const GRID_POINTS: usize = 200;
const LOG_EXTEND: f64 = 3.0;
const LIN_EXTEND: f64 = 0.15;

/// One fitted law of one part, ready to evaluate near its optimum.
struct Fitted {
    law: String,
    /// Parameters in spec order (NaN for a derived one, which the law recomputes).
    values: Vec<f64>,
    /// (index in `values`, index in the report's free list) of each free parameter.
    free: Vec<(usize, usize)>,
    /// Covariance of the report's free parameters.
    cov: Vec<Vec<f64>>,
}

impl Fitted {
    fn of(report: &FitReport, law: &str) -> Fitted {
        let mine: Vec<_> = report.params.iter().filter(|p| p.law == law).collect();
        let values = mine
            .iter()
            .map(|p| {
                if p.status == ParamStatus::Derived {
                    f64::NAN
                } else {
                    p.value
                }
            })
            .collect();
        let free = mine
            .iter()
            .enumerate()
            .filter_map(|(j, p)| {
                report
                    .free
                    .iter()
                    .position(|n| *n == p.name)
                    .map(|k| (j, k))
            })
            .collect();
        let se: Vec<f64> = report
            .free
            .iter()
            .map(|n| report.param(n).and_then(|p| p.stderr).unwrap_or(f64::NAN))
            .collect();
        let cov = report
            .correlation
            .iter()
            .enumerate()
            .map(|(a, row)| {
                row.iter()
                    .enumerate()
                    .map(|(b, c)| c * se[a] * se[b])
                    .collect()
            })
            .collect();
        Fitted {
            law: law.to_string(),
            values,
            free,
            cov,
        }
    }

    fn eval(&self, values: &[f64], x: &[f64]) -> Vec<f64> {
        match AnyLaw::build(&self.law, values) {
            Ok(l) => x.iter().map(|&v| l.eval(&[v])).collect(),
            Err(_) => vec![f64::NAN; x.len()],
        }
    }

    /// Curve and 95 % band (lower, upper) on `x`.
    fn curve(&self, x: &[f64]) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let y = self.eval(&self.values, x);
        let grads: Vec<(usize, Vec<f64>)> = self
            .free
            .iter()
            .map(|&(j, k)| {
                let theta = self.values[j];
                let h = FD_STEP
                    * theta
                        .abs()
                        .max(self.cov[k][k].sqrt())
                        .max(f64::MIN_POSITIVE);
                let mut up = self.values.clone();
                let mut down = self.values.clone();
                up[j] += h;
                down[j] -= h;
                let (a, b) = (self.eval(&up, x), self.eval(&down, x));
                (
                    k,
                    a.iter().zip(&b).map(|(a, b)| (a - b) / (2.0 * h)).collect(),
                )
            })
            .collect();
        let half: Vec<f64> = (0..x.len())
            .map(|i| {
                let mut var = 0.0;
                for (a, ga) in &grads {
                    for (b, gb) in &grads {
                        var += ga[i] * self.cov[*a][*b] * gb[i];
                    }
                }
                Z95 * var.max(0.0).sqrt()
            })
            .collect();
        let lo = y.iter().zip(&half).map(|(y, h)| y - h).collect();
        let hi = y.iter().zip(&half).map(|(y, h)| y + h).collect();
        (y, lo, hi)
    }
}

fn grid(x: &[f64], log: bool) -> Vec<f64> {
    let lo = x.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = x.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let n = GRID_POINTS - 1;
    if log {
        let (a, b) = (lo / LOG_EXTEND, hi * LOG_EXTEND);
        (0..=n)
            .map(|k| a * (b / a).powf(k as f64 / n as f64))
            .collect()
    } else {
        let pad = LIN_EXTEND * (hi - lo).max(f64::MIN_POSITIVE);
        let (a, b) = (
            (lo - pad).max(if lo >= 0.0 { 0.0 } else { f64::NEG_INFINITY }),
            hi + pad,
        );
        (0..=n).map(|k| a + (b - a) * k as f64 / n as f64).collect()
    }
}

/// Draw the plots of `fits` (label, report) — several laws of one quantity (`--compare`)
/// or the parts of one joint fit — into `dir`, named after `stem`; returns every file.
pub fn draw(
    records: &Records,
    fits: &[(&str, &FitReport)],
    dir: &Path,
    stem: &str,
) -> Result<Vec<PathBuf>, String> {
    let Some((_, first)) = fits.first() else {
        return Ok(vec![]);
    };
    let mut written = Vec::new();
    let mut offset = 0;
    for (k, part) in first.parts.iter().enumerate() {
        let col = |c: &str| records.column(c).map_err(|e| e.0);
        let x = col(&part.x[0])?;
        let y = col(&part.y)?;
        let sigma = match &part.sigma {
            Some(s) => Some(records.sigma_column(s).map_err(|e| e.0)?),
            None => None,
        };
        let log = x.iter().all(|&v| v > 0.0)
            && x.iter().cloned().fold(0.0, f64::max)
                >= LOG_SPAN * x.iter().cloned().fold(f64::INFINITY, f64::min);
        let g = grid(&x, log);
        // A law of several arguments has no single curve against the first one.
        let one_arg = part.x.len() == 1;
        let curves: Vec<(String, (Vec<f64>, Vec<f64>, Vec<f64>))> = fits
            .iter()
            .filter(|_| one_arg)
            .filter_map(|(_, r)| r.parts.get(k).map(|p| (r, p)))
            .map(|(r, p)| {
                let label = format!("{} (AIC {:.1})", p.law, r.aic);
                (label, Fitted::of(r, &p.law).curve(&g))
            })
            .collect();
        let drawn: Vec<Curve> = curves
            .iter()
            .map(|(label, (c, lo, hi))| Curve {
                label,
                x: &g,
                y: c,
                band: Some((lo, hi)),
            })
            .collect();
        let what = if one_arg {
            format!("{}({}): data and fitted law", part.y, part.x[0])
        } else {
            format!(
                "{}({}): data (a law of {} arguments: no single curve)",
                part.y,
                part.x.join(", "),
                part.x.len()
            )
        };
        let name = if first.parts.len() > 1 {
            format!("{stem}_fit_{}", part.y)
        } else {
            format!("{stem}_fit")
        };
        let svg = dir.join(format!("{name}.svg"));
        let data_label = if sigma.is_some() {
            "data (± σ)"
        } else {
            "data"
        };
        curve_plot(
            &svg,
            &what,
            &part.x[0],
            &part.y,
            &Points {
                label: data_label,
                x: &x,
                y: &y,
                y_err: sigma.as_deref(),
            },
            &drawn,
            &[],
            log,
        )
        .map_err(|e| format!("{}: {e}", svg.display()))?;
        written.push(svg.clone());
        written.push(svg.with_extension("png"));
        // Residuals normalised by σ, or by the residual scale sqrt(χ²/dof) without σ.
        let n = part.n_points;
        let norm: Vec<(String, Vec<f64>)> = fits
            .iter()
            .filter_map(|(_, r)| r.parts.get(k).map(|p| (r, p)))
            .map(|(r, p)| {
                let at = if fits.len() > 1 { 0 } else { offset };
                let res = &r.residuals[at..at + n];
                let scale = r.chi2_dof.sqrt();
                let v = res
                    .iter()
                    .enumerate()
                    .map(|(i, d)| -d / sigma.as_ref().map_or(scale, |s| s[i]))
                    .collect();
                (p.law.clone(), v)
            })
            .collect();
        let series: Vec<(&str, &[f64], &[f64])> = norm
            .iter()
            .map(|(l, r)| (l.as_str(), x.as_slice(), r.as_slice()))
            .collect();
        let res_svg = dir.join(format!("{name}_residuals.svg"));
        let title = if sigma.is_some() {
            format!("{} fit residuals / σ", part.y)
        } else {
            format!("{} fit residuals / sqrt(χ²/dof) (no σ)", part.y)
        };
        residual_plot(&res_svg, &title, &part.x[0], &series, log)
            .map_err(|e| format!("{}: {e}", res_svg.display()))?;
        written.push(res_svg.clone());
        written.push(res_svg.with_extension("png"));
        offset += n;
    }
    Ok(written)
}
