//! `[gravity]` → the body acceleration g of the grains, m/s²: either `vector` as written, or
//! a slope `slope_degrees` = θ (with `magnitude` |g|, default `STANDARD_GRAVITY`) as
//! g = |g| [sin θ, −cos θ, 0] — down the slope along x, into the base along −y — never both.

use super::checks::{check, Range};
use super::config::GravityConfig;

/// Default |g| with `gravity.slope_degrees`, m/s² (the value of seed 001).
pub const STANDARD_GRAVITY: f64 = 9.81;

/// g from `[gravity]`; `None` when the scene has no `[gravity]`.
pub fn resolve(cfg: Option<&GravityConfig>) -> Result<Option<[f64; 3]>, String> {
    let Some(g) = cfg else { return Ok(None) };
    match (g.vector, g.slope_degrees) {
        (Some(_), Some(_)) => Err(
            "gravity: give either gravity.vector or gravity.slope_degrees (with gravity.magnitude), not both".into(),
        ),
        (Some(v), None) => {
            if g.magnitude.is_some() {
                return Err("gravity.magnitude applies only with gravity.slope_degrees (gravity.vector is the whole acceleration)".into());
            }
            for (i, x) in v.iter().enumerate() {
                if !x.is_finite() {
                    return Err(format!("gravity.vector[{i}] = {x} is not a finite number"));
                }
            }
            Ok(Some(v))
        }
        (None, Some(theta)) => {
            let theta = check("gravity.slope_degrees", theta, Range::open(-90.0, 90.0))?;
            let m = check(
                "gravity.magnitude",
                g.magnitude.unwrap_or(STANDARD_GRAVITY),
                Range::POSITIVE,
            )?;
            // g = |g| [sin θ, −cos θ, 0] (issue 20: a slope θ along x)
            let t = theta.to_radians();
            Ok(Some([m * t.sin(), -m * t.cos(), 0.0]))
        }
        (None, None) => Err("gravity: give gravity.vector or gravity.slope_degrees".into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg(vector: Option<[f64; 3]>, slope: Option<f64>, m: Option<f64>) -> GravityConfig {
        GravityConfig {
            vector,
            slope_degrees: slope,
            magnitude: m,
        }
    }

    #[test]
    fn a_slope_is_the_rotated_vector_and_both_ways_are_refused() {
        let g = resolve(Some(&cfg(None, Some(30.0), Some(10.0))))
            .unwrap()
            .unwrap();
        assert!((g[0] - 5.0).abs() < 1e-12 && (g[1] + 10.0 * 0.75f64.sqrt()).abs() < 1e-12);
        let g = resolve(Some(&cfg(None, Some(0.0), None))).unwrap().unwrap();
        assert_eq!(g, [0.0, -STANDARD_GRAVITY, 0.0]);
        let both = resolve(Some(&cfg(Some([0.0; 3]), Some(15.0), None))).unwrap_err();
        assert!(both.starts_with("gravity: give either"), "{both}");
        let steep = resolve(Some(&cfg(None, Some(90.0), None))).unwrap_err();
        assert!(
            steep.starts_with("gravity.slope_degrees must be in"),
            "{steep}"
        );
        assert_eq!(resolve(None), Ok(None));
    }
}
