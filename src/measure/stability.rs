//! The stability map (`rheocal stability`, issue 21): the largest value of a knob (the time
//! step, as Δt/t_c) at which an integration scheme still holds, found by bisection between a
//! stable and an unstable value. The probe decides what "stable" means (no blow-up and the
//! energy bound held over a set strain, or a decaying test mode); the bisection only assumes
//! that stability is lost once, at one threshold, as the knob grows.

/// The bracket a bisection ends with and every probe it made.
#[derive(Clone, Debug, PartialEq)]
pub struct Bisection {
    /// The largest value found stable.
    pub stable: f64,
    /// The smallest value found unstable (None: the whole range held).
    pub unstable: Option<f64>,
    /// (value, stable) of every probe, in the order made.
    pub probes: Vec<(f64, bool)>,
}

impl Bisection {
    /// The estimate of the limit: the geometric middle of the final bracket (the top of the
    /// range when nothing failed).
    pub fn limit(&self) -> f64 {
        match self.unstable {
            Some(u) => (self.stable * u).sqrt(),
            None => self.stable,
        }
    }
}

/// Bisect in log space for the largest stable value in [lo, hi] until the bracket's ratio is
/// below 1 + `rel_tol`. `lo` must be stable (else an error naming it); if `hi` is stable the
/// whole range holds. A probe's own error (a failed run, not an instability) ends the search.
pub fn largest_stable<E>(
    lo: f64,
    hi: f64,
    rel_tol: f64,
    mut stable: impl FnMut(f64) -> Result<bool, E>,
    not_stable_at_lo: impl FnOnce(f64) -> E,
) -> Result<Bisection, E> {
    let mut probes = Vec::new();
    let mut probe = |x: f64, probes: &mut Vec<(f64, bool)>| -> Result<bool, E> {
        let s = stable(x)?;
        probes.push((x, s));
        Ok(s)
    };
    if !probe(lo, &mut probes)? {
        return Err(not_stable_at_lo(lo));
    }
    if probe(hi, &mut probes)? {
        return Ok(Bisection {
            stable: hi,
            unstable: None,
            probes,
        });
    }
    let (mut a, mut b) = (lo, hi);
    while b / a > 1.0 + rel_tol {
        let m = (a * b).sqrt();
        if probe(m, &mut probes)? {
            a = m;
        } else {
            b = m;
        }
    }
    Ok(Bisection {
        stable: a,
        unstable: Some(b),
        probes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bisection_brackets_a_known_threshold() {
        let threshold = 0.3137;
        let b = largest_stable(
            1e-3,
            1.0,
            1e-3,
            |x| Ok::<_, String>(x < threshold),
            |x| format!("{x}"),
        )
        .unwrap();
        let u = b.unstable.unwrap();
        assert!(b.stable < threshold && u >= threshold && u / b.stable <= 1.001 + 1e-12);
        assert!((b.limit() / threshold - 1.0).abs() < 1e-3);
        // Stable everywhere: the top of the range; unstable at the bottom: the error.
        let all = largest_stable(
            0.1,
            1.0,
            1e-2,
            |_| Ok::<_, String>(true),
            |x| format!("{x}"),
        )
        .unwrap();
        assert_eq!((all.stable, all.unstable), (1.0, None));
        let none = largest_stable(
            0.1,
            1.0,
            1e-2,
            |_| Ok::<_, String>(false),
            |x| format!("at {x}"),
        );
        assert_eq!(none.unwrap_err(), "at 0.1");
    }
}
