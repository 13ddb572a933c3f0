//! Speed against accuracy (`rheocal chart`): how far a cheaper run's measured value lies
//! from the reference (highest-fidelity) run, judged by the error bars of both.
//!
//! The deviation of a quantity q of run k from the reference r is relative,
//! e = |q_k/q_r − 1|, and its error bar combines both runs' standard errors (independent
//! runs): σ_e = √(σ_k² + σ_r²)/|q_r|. A deviation smaller than its own error bar is *within
//! noise*: it says the cheaper run is as good as the data can tell, never that its error is
//! that small, and a ladder whose every deviation is within noise shows no trend. The cost
//! is the run's wall time; the Pareto front is the set of runs that no other run beats on
//! both cost and error.

/// A measured value and its standard error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    pub value: f64,
    pub err: f64,
}

/// The relative deviation of a run's value from the reference's, with its error bar.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Deviation {
    /// |q_k/q_r − 1|.
    pub rel: f64,
    /// √(σ_k² + σ_r²)/|q_r|.
    pub rel_err: f64,
}

/// Deviations at least this many error bars away count as a real difference in the words
/// of a conclusion (between one and this many: "a hint, not a result"). Two error bars is
/// the usual 95 % line for a difference of two Gaussian estimates.
pub const SIGNIFICANT_SIGMAS: f64 = 2.0;

impl Deviation {
    /// How many error bars the deviation spans (∞ for a zero error bar and a non-zero
    /// deviation, 0 for none).
    pub fn sigmas(&self) -> f64 {
        if self.rel == 0.0 {
            0.0
        } else {
            self.rel / self.rel_err
        }
    }
    /// Smaller than its own error bar: as good as the reference, as far as the data tell.
    pub fn within_noise(&self) -> bool {
        self.rel < self.rel_err
    }
    /// At least `SIGNIFICANT_SIGMAS` error bars away: a real difference.
    pub fn significant(&self) -> bool {
        self.sigmas() >= SIGNIFICANT_SIGMAS
    }
}

/// The deviation of `q` from the reference `r`: None when either is not finite or the
/// reference is zero (no relative error exists).
pub fn deviation(q: Measured, r: Measured) -> Option<Deviation> {
    let finite = q.value.is_finite() && r.value.is_finite();
    if !finite || r.value == 0.0 {
        return None;
    }
    let bar = |e: f64| if e.is_finite() { e } else { 0.0 };
    Some(Deviation {
        rel: (q.value / r.value - 1.0).abs(),
        rel_err: bar(q.err).hypot(bar(r.err)) / r.value.abs(),
    })
}

/// Indices of the Pareto front of (cost, error) points, cheapest first: a point is on it
/// when no other point is at most as costly and at most as wrong, and strictly better in
/// one. Non-finite points are never on it.
pub fn pareto_front(points: &[(f64, f64)]) -> Vec<usize> {
    let ok = |&(c, e): &(f64, f64)| c.is_finite() && e.is_finite();
    let mut idx: Vec<usize> = (0..points.len()).filter(|&i| ok(&points[i])).collect();
    // Cheapest first, then least wrong: a sweep keeps each point that beats every cheaper one.
    idx.sort_by(|&a, &b| {
        let (pa, pb) = (points[a], points[b]);
        pa.0.total_cmp(&pb.0).then(pa.1.total_cmp(&pb.1))
    });
    let mut front = Vec::new();
    let mut best = f64::INFINITY;
    for i in idx {
        if points[i].1 < best {
            best = points[i].1;
            front.push(i);
        }
    }
    front
}

/// What a ladder of rising fidelity shows for one quantity.
#[derive(Clone, Debug, PartialEq)]
pub enum Trend {
    /// Every deviation is within its error bar: no trend can be read.
    WithinNoise,
    /// At least one deviation is outside its error bar, and each step up the ladder
    /// shrinks the deviation or changes it by less than the steps' combined error bar.
    Shrinks,
    /// The deviation grows by more than the combined error bar from rung `from` to the
    /// next rung (indices into the ladder).
    Grows { from: usize },
}

/// The trend of `ladder`, the deviations from the reference in order of rising fidelity
/// (the reference itself left out).
pub fn trend(ladder: &[Deviation]) -> Trend {
    if ladder.iter().all(Deviation::within_noise) {
        return Trend::WithinNoise;
    }
    for (k, w) in ladder.windows(2).enumerate() {
        if w[1].rel - w[0].rel > w[0].rel_err.hypot(w[1].rel_err) {
            return Trend::Grows { from: k };
        }
    }
    Trend::Shrinks
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(value: f64, err: f64) -> Measured {
        Measured { value, err }
    }

    #[test]
    fn deviation_is_relative_and_combines_both_error_bars() {
        let d = deviation(m(0.42, 0.03), m(0.40, 0.04)).unwrap();
        assert!((d.rel - 0.05).abs() < 1e-12);
        // √(0.03² + 0.04²) = 0.05, over 0.40.
        assert!((d.rel_err - 0.125).abs() < 1e-12);
        assert!(d.within_noise() && !d.significant());
        assert!(deviation(m(1.0, 0.1), m(0.0, 0.1)).is_none());
        assert!(deviation(m(f64::NAN, 0.1), m(1.0, 0.1)).is_none());
    }

    #[test]
    fn pareto_front_keeps_only_undominated_points() {
        // (cost, error): 1 is dominated by 0 (dearer and worse), 3 by 2.
        let p = [
            (1.0, 0.1),
            (2.0, 0.2),
            (3.0, 0.05),
            (4.0, 0.06),
            (5.0, 0.01),
        ];
        assert_eq!(pareto_front(&p), vec![0, 2, 4]);
        assert_eq!(pareto_front(&[(1.0, f64::NAN), (2.0, 0.1)]), vec![1]);
    }

    #[test]
    fn trend_needs_a_difference_outside_the_error_bars() {
        let d = |rel, rel_err| Deviation { rel, rel_err };
        assert_eq!(trend(&[d(0.01, 0.02), d(0.015, 0.02)]), Trend::WithinNoise);
        assert_eq!(trend(&[d(0.10, 0.02), d(0.03, 0.02)]), Trend::Shrinks);
        // Grows by 0.05 against a combined bar of 0.028: not a shrinking ladder.
        assert_eq!(
            trend(&[d(0.05, 0.02), d(0.10, 0.02)]),
            Trend::Grows { from: 0 }
        );
        // Grows by 0.01 with bars of 0.02: within noise of shrinking.
        assert_eq!(trend(&[d(0.08, 0.02), d(0.09, 0.02)]), Trend::Shrinks);
    }
}
