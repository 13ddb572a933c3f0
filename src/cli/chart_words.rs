//! The conclusions of a fidelity chart in words, from its numbers only (`measure::fidelity`):
//! the cheapest run that is as good as the reference within the error bars, each point's
//! verdict, and along each knob whether the error shrinks as fidelity rises. A deviation
//! smaller than its error bar is said to be within its error bar, never given as a trend.

use rheocal::measure::fidelity::{trend, Deviation, Trend};
use rheocal::scene::knobs::Ladder;

/// What the words need of each point: its cost and its deviation per quantity.
pub struct Judged {
    pub cost: f64,
    /// Per quantity; None for the reference itself or a missing value.
    pub devs: Vec<Option<Deviation>>,
}

/// A relative error as a percentage with two significant digits (`3.2 %`, `0.041 %`).
pub fn pct(x: f64) -> String {
    if !x.is_finite() {
        return "n/a".into();
    }
    let p = 100.0 * x;
    if p == 0.0 {
        return "0 %".into();
    }
    let digits = (1 - p.abs().log10().floor() as i32).clamp(0, 6) as usize;
    format!("{p:.digits$} %")
}

/// "at 1/10 of the cost", "at 60 % of the cost", "at about the same cost", "at 2.5× the cost".
pub fn cost_phrase(cost: f64, reference: f64) -> String {
    let r = cost / reference;
    if !r.is_finite() {
        "at an unknown cost".into()
    } else if r <= 0.5 {
        format!("at 1/{:.0} of the cost", 1.0 / r)
    } else if r < 0.95 {
        format!("at {:.0} % of the cost", 100.0 * r)
    } else if r <= 1.05 {
        "at about the same cost".into()
    } else {
        format!("at {r:.1}× the cost")
    }
}

/// One deviation in words: `3.2 % ± 0.9 % (3.6 error bars)`, `(within its error bar)`, or
/// `(1.4 error bars: a hint, not a result)`.
pub fn judged(d: &Deviation) -> String {
    let verdict = if d.within_noise() {
        "within its error bar".to_string()
    } else if d.significant() {
        format!("{:.1} error bars", d.sigmas())
    } else {
        format!("{:.1} error bars: a hint, not a result", d.sigmas())
    };
    format!("{} ± {} ({verdict})", pct(d.rel), pct(d.rel_err))
}

/// The conclusions of `ladder` with `points[i]` judged against the reference, for the
/// quantities `names` (`μ`, `φ`, …); `at` names the state point (`at I = 0.1`).
pub fn conclusions(ladder: &Ladder, points: &[Judged], names: &[String], at: &str) -> Vec<String> {
    let r = ladder.reference;
    let ref_label = ladder.label(r);
    let ref_cost = points[r].cost;
    let mut out = Vec::new();
    let all_within = |p: &Judged| p.devs.iter().all(|d| d.is_some_and(|d| d.within_noise()));
    let cheapest = (0..points.len())
        .filter(|&i| i != r && all_within(&points[i]))
        .min_by(|&a, &b| points[a].cost.total_cmp(&points[b].cost));
    let list = names.join(" and ");
    match cheapest {
        Some(i) if points[i].cost < ref_cost => {
            let bars: Vec<String> = names
                .iter()
                .zip(&points[i].devs)
                .filter_map(|(n, d)| d.map(|d| format!("{n} {} ± {}", pct(d.rel), pct(d.rel_err))))
                .collect();
            out.push(format!(
                "{} is enough {at}: its {list} differ from {ref_label} by less than one error bar ({}) {} ({:.3} s against {:.3} s).",
                ladder.label(i),
                bars.join(", "),
                cost_phrase(points[i].cost, ref_cost),
                points[i].cost,
                ref_cost
            ));
        }
        _ => out.push(format!(
            "No cheaper run reproduces {ref_label} {at} within one error bar in {list}."
        )),
    }
    for (i, p) in points.iter().enumerate() {
        if i == r {
            out.push(format!("  {ref_label}: the reference, {:.3} s", p.cost));
            continue;
        }
        let words: Vec<String> = names
            .iter()
            .zip(&p.devs)
            .map(|(n, d)| match d {
                Some(d) => format!("{n} {}", judged(d)),
                None => format!("{n} not measured"),
            })
            .collect();
        out.push(format!(
            "  {}: {:.3} s ({}); {}",
            ladder.label(i),
            p.cost,
            cost_phrase(p.cost, ref_cost),
            words.join("; ")
        ));
    }
    for k in 0..ladder.knobs.len() {
        out.extend(knob_trends(ladder, points, names, k));
    }
    out
}

/// Along knob `k` (the other knobs at their reference values): does each quantity's error
/// shrink as fidelity rises?
fn knob_trends(ladder: &Ladder, points: &[Judged], names: &[String], k: usize) -> Vec<String> {
    let knob = &ladder.knobs[k];
    let mut rungs: Vec<usize> = ladder.knobs.iter().map(|kn| kn.reference).collect();
    let order: Vec<usize> = knob
        .rising()
        .into_iter()
        .filter(|&v| v != knob.reference)
        .collect();
    if order.len() < 2 {
        return Vec::new();
    }
    let path: Vec<&str> = order
        .iter()
        .chain(std::iter::once(&knob.reference))
        .map(|&v| knob.texts[v].as_str())
        .collect();
    let mut out = Vec::new();
    for (q, name) in names.iter().enumerate() {
        let devs: Option<Vec<Deviation>> = order
            .iter()
            .map(|&v| {
                rungs[k] = v;
                points[ladder.index_of(&rungs)].devs[q]
            })
            .collect();
        let Some(devs) = devs else { continue };
        let each: Vec<String> = order
            .iter()
            .zip(&devs)
            .map(|(&v, d)| format!("{}: {} ± {}", knob.texts[v], pct(d.rel), pct(d.rel_err)))
            .collect();
        let along = format!("Along {} ({})", knob.key, path.join(" → "));
        out.push(match trend(&devs) {
            Trend::WithinNoise => format!(
                "{along}, {name} differs from the reference by less than its error bar at every step ({}): no trend can be read from these runs.",
                each.join(", ")
            ),
            Trend::Shrinks => format!(
                "{along}, the error of {name} shrinks towards the reference as fidelity rises, within the error bars ({}).",
                each.join(", ")
            ),
            Trend::Grows { from } => format!(
                "{along}, the error of {name} grows from {} to {} by more than the error bars ({}): it does not shrink steadily here.",
                knob.texts[order[from]],
                knob.texts[order[from + 1]],
                each.join(", ")
            ),
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentages_keep_two_significant_digits() {
        assert_eq!(pct(0.032), "3.2 %");
        assert_eq!(pct(0.00041), "0.041 %");
        assert_eq!(pct(0.25), "25 %");
        assert_eq!(pct(0.0), "0 %");
    }

    #[test]
    fn cost_phrases_read_as_fractions_or_multiples() {
        assert_eq!(cost_phrase(1.0, 10.0), "at 1/10 of the cost");
        assert_eq!(cost_phrase(6.0, 10.0), "at 60 % of the cost");
        assert_eq!(cost_phrase(10.0, 10.0), "at about the same cost");
        assert_eq!(cost_phrase(25.0, 10.0), "at 2.5× the cost");
    }

    #[test]
    fn a_deviation_inside_its_bar_is_called_so() {
        let d = Deviation {
            rel: 0.004,
            rel_err: 0.009,
        };
        assert_eq!(judged(&d), "0.40 % ± 0.90 % (within its error bar)");
        let d = Deviation {
            rel: 0.03,
            rel_err: 0.01,
        };
        assert_eq!(judged(&d), "3.0 % ± 1.0 % (3.0 error bars)");
    }
}
