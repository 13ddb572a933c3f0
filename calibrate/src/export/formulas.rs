//! The formula of every exportable law, written in [`Expr`] in the same operation order as
//! its implementation in `rheocal-laws` (so the exported module agrees with the crate to
//! round-off), with the parameter values — and constants the law derives from them, such
//! as barker's I1 and ln A — baked in.

use super::expr::{Cases, Cond, Expr};
use rheocal_laws::edges::{LARGE_ARG, SUBNORMAL_FLOOR};
use rheocal_laws::mu_i::Jop;
use rheocal_laws::nonlocal::KimKamrin;
use rheocal_laws::registry::AnyLaw;

/// A law ready to print: named constants, argument names, value and first-argument
/// derivative.
#[derive(Debug, Clone)]
pub struct LawFormula {
    pub law: &'static str,
    /// (name, value): the law's parameters in spec order, then derived constants.
    pub consts: Vec<(String, f64)>,
    pub args: Vec<String>,
    pub eval: Cases,
    pub deriv: Cases,
    /// (name, value, doc): public constants for the embedder (data range, well-posed range).
    pub public: Vec<(String, f64, String)>,
}

/// Laws that `export` can write — the one list: `formula` writes exactly these (a unit
/// test holds the two together) and `calibrate/tests/calibrate/export_compiled.rs` compiles and checks each.
pub const EXPORTABLE: &[&str] = &[
    "jop",
    "hm",
    "barker",
    "barker-hm",
    "phi-hyperbolic",
    "phi-linear",
    "boyer-phi",
    "boyer-mu",
    "boyer-eta-s",
    "krieger-dougherty",
    "maron-pierce",
    "mu-eff-pg",
    "mu-eff-ps",
    "kim-kamrin",
];

impl LawFormula {
    fn start(law: &AnyLaw) -> LawFormula {
        let spec = law.spec();
        LawFormula {
            law: spec.name,
            consts: spec
                .params
                .iter()
                .map(|p| p.name.to_string())
                .zip(law.params())
                .collect(),
            args: spec.args.iter().map(|a| a.to_lowercase()).collect(),
            eval: Cases::default(),
            deriv: Cases::default(),
            public: Vec::new(),
        }
    }

    /// The index of the constant called `name` (a parameter of the law or a derived one).
    fn k(&self, name: &str) -> usize {
        let k = self.consts.iter().position(|(n, _)| n == name);
        k.unwrap_or_else(|| unreachable!("formula of {} uses unknown constant {name}", self.law))
    }

    /// The constant called `name`.
    fn c(&self, name: &str) -> Expr {
        Expr::Const(self.k(name))
    }

    fn push_const(&mut self, name: &str, v: f64) -> Expr {
        self.consts.push((name.to_string(), v));
        Expr::Const(self.consts.len() - 1)
    }
}

fn x() -> Expr {
    Expr::Arg(0)
}

fn y() -> Expr {
    Expr::Arg(1)
}

/// The guard 0 ≤ φ < φm shared by the suspension viscosities.
fn below_jamming(pm: &Expr) -> Cond {
    x().ge(0.0).and(x().lt(pm.clone()))
}

/// `LARGE_ARG` of the laws crate: above it the laws use division-first forms.
fn large() -> Expr {
    Expr::Lit(LARGE_ARG)
}

/// The finite pieces of Jop μ(I) (laws.md §1), as `Jop::eval`/`deriv` compute them:
/// (condition, μ, μ') for 0 ≤ I ≤ LARGE_ARG and for LARGE_ARG < I < ∞.
fn jop_pieces(f: &LawFormula) -> Vec<(Cond, Expr, Expr)> {
    let (mus, mu2, i0) = (f.c("mu_s"), f.c("mu_2"), f.c("I0"));
    let d = || mu2.clone() - mus.clone();
    let s = || i0.clone() + x();
    vec![
        (
            x().ge(0.0).and(x().le(large())),
            mus.clone() + d() * x() / s(),
            d() * i0.clone() / (s() * s()),
        ),
        (
            x().gt(large()).and(x().lt(Expr::Inf)),
            mus.clone() + d() * (x() / s()),
            d() * i0.clone() / s() / s(),
        ),
    ]
}

/// Jop μ(I) (laws.md §1): value and derivative cases, for use alone or as an upper branch;
/// I = +∞ gives μ2 and slope 0, as in the crate.
fn jop_cases(f: &LawFormula) -> (Cases, Cases) {
    let p = jop_pieces(f);
    let mut eval = Cases::default();
    let mut deriv = Cases::default();
    for (c, mu, dmu) in p {
        eval = eval.when(c.clone(), mu);
        deriv = deriv.when(c, dmu);
    }
    let mu2 = f.c("mu_2");
    eval = eval.when(x().eq_(Expr::Inf), mu2);
    deriv = deriv.when(x().eq_(Expr::Inf), Expr::Lit(0.0));
    (eval, deriv)
}

/// A Jop μ(I) factor times `factor` on the domain `guard` of the second argument
/// (μ_eff(I, Pg*), μ_eff(I, Ps*)): value and first-argument derivative.
fn jop_times(f: &LawFormula, guard: Cond, factor: Expr) -> (Cases, Cases) {
    let (je, jd) = jop_cases(f);
    let times = |e: &Expr| e.clone() * factor.clone();
    (je.guarded(&guard, times), jd.guarded(&guard, times))
}

/// Holyoake–McElwaine μ(I) (laws.md §2), with the crate's division-first form above
/// LARGE_ARG.
fn hm_cases(f: &LawFormula) -> (Cases, Cases) {
    let (mus, mud, muinf, i0) = (f.c("mu_s"), f.c("mu_d"), f.c("mu_inf"), f.c("I0"));
    let small = || x().ge(0.0).and(x().le(large()));
    let big = || x().gt(large()).and(x().lt(Expr::Inf));
    let s = || i0.clone() + x();
    let eval = Cases::default()
        .when(
            small(),
            (mus.clone() * i0.clone() + x() * (mud.clone() + muinf.clone() * x())) / s(),
        )
        .when(
            big(),
            muinf.clone() * x()
                + (mus.clone() * i0.clone() + (mud.clone() - muinf.clone() * i0.clone()) * x())
                    / s(),
        );
    let deriv = Cases::default()
        .when(
            small(),
            ((mud.clone() - mus.clone()) * i0.clone()
                + muinf.clone() * x() * (2.0 * i0.clone() + x()))
                / (s() * s()),
        )
        .when(
            big(),
            muinf.clone()
                + ((mud - mus) * i0.clone() - muinf * i0.clone() * i0.clone()) / s() / s(),
        );
    (eval, deriv)
}

/// Barker & Gray (2017) eqs. 6.3–6.4: sqrt(α/(ln A − ln I)) up to I1 (0 at I = 0, without
/// ln 0), the upper branch above; ln A = ln I1 + α/μ(I1)² with μ(I1) from the upper branch.
/// A subnormal I gets the slope at SUBNORMAL_FLOOR, baked as a constant.
fn barker(
    f: &mut LawFormula,
    law: &AnyLaw,
    upper: &str,
    upper_values: &[f64],
) -> Result<(), String> {
    let alpha_v = f.consts[f.k("alpha")].1;
    let i1_v = f.consts[f.k("I1")].1;
    let upper_law = AnyLaw::build(upper, upper_values).map_err(|e| e.to_string())?;
    let mu1 = upper_law.eval(&[i1_v]);
    let ln_a_v = i1_v.ln() + alpha_v / (mu1 * mu1);
    let ln_a = f.push_const("ln_A", ln_a_v);
    let floor_slope = f.push_const("slope_floor", law.deriv(&[SUBNORMAL_FLOOR]));
    let (alpha, i1) = (f.c("alpha"), f.c("I1"));
    let (ue, ud) = if upper == "jop" {
        jop_cases(f)
    } else {
        hm_cases(f)
    };
    let low = || (alpha.clone() / (ln_a.clone() - x().ln())).sqrt();
    let on_low = || x().gt(0.0).and(x().le(i1.clone()));
    f.eval = Cases::default()
        .when(x().eq_(0.0), Expr::Lit(0.0))
        .when(on_low(), low())
        .then(ue);
    f.deriv = Cases::default()
        .when(x().gt(0.0).and(x().lt(SUBNORMAL_FLOOR)), floor_slope)
        .when(
            on_low(),
            low() * low() * low() / (2.0 * alpha.clone() * x()),
        )
        .when(x().eq_(0.0), Expr::Inf)
        .then(ud);
    Ok(())
}

/// Kim & Kamrin 2020 (laws.md §8.2): μ = μ_loc(I) (Θ_loc(I)/Θ)^p, Θ_loc = θc I^θn, with the
/// crate's switch to exp(p (ln θc + θn ln I − ln Θ)) past I_direct_max or below
/// Θ = 1/LARGE_ARG, and the slope of a subnormal I taken at SUBNORMAL_FLOOR.
fn kim_kamrin(f: &mut LawFormula, law: &AnyLaw) -> Result<(), String> {
    let v = law.params();
    let kk = KimKamrin::new(
        Jop::new(v[0], v[1], v[2]).map_err(|e| e.to_string())?,
        v[3],
        v[4],
        v[5],
    )
    .map_err(|e| e.to_string())?;
    let (tc, tn, p) = (f.c("theta_c"), f.c("theta_n"), f.c("p"));
    let i_max = f.push_const("I_direct_max", kk.i_direct_max());
    let ln_tc = f.push_const("ln_theta_c", f.consts[f.k("theta_c")].1.ln());
    let scales = [
        (
            Some(x().le(i_max).and(y().ge(1.0 / LARGE_ARG))),
            (tc.clone() * x().powf(tn.clone()) / y()).powf(p.clone()),
        ),
        (
            None,
            (p.clone() * (ln_tc + tn.clone() * x().ln() - y().ln())).exp(),
        ),
    ];
    let dom = x()
        .gt(0.0)
        .and(x().lt(Expr::Inf))
        .and(y().gt(0.0))
        .and(y().lt(Expr::Inf));
    let mut eval = Cases::default();
    let mut slope = Cases::default();
    for (cj, mu, dmu) in jop_pieces(f) {
        for (cs, sc) in &scales {
            let c = match cs {
                Some(cs) => dom.clone().and(cj.clone()).and(cs.clone()),
                None => dom.clone().and(cj.clone()),
            };
            eval = eval.when(c.clone(), mu.clone() * sc.clone());
            slope = slope.when(
                c,
                sc.clone() * (dmu.clone() + mu.clone() * tn.clone() * p.clone() / x()),
            );
        }
    }
    let floor = Expr::Lit(SUBNORMAL_FLOOR);
    let at_floor = Cases(
        slope
            .0
            .iter()
            .map(|(c, e)| {
                let c = c.as_ref().map(|c| c.subst(0, &floor));
                let inside = x().gt(0.0).and(x().lt(floor.clone())).and(dom.clone());
                (
                    Some(c.map_or(inside.clone(), |c| inside.and(c))),
                    e.subst(0, &floor),
                )
            })
            .collect(),
    );
    f.eval = eval;
    f.deriv = at_floor.then(slope);
    Ok(())
}

/// The formula of `law`, or why it cannot be exported.
pub fn formula(law: &AnyLaw) -> Result<LawFormula, String> {
    let mut f = LawFormula::start(law);
    let v = law.params();
    match f.law {
        "jop" => (f.eval, f.deriv) = jop_cases(&f),
        "hm" => (f.eval, f.deriv) = hm_cases(&f),
        "barker" => barker(&mut f, law, "jop", &v[..3])?,
        "barker-hm" => barker(&mut f, law, "hm", &v[..4])?,
        "phi-hyperbolic" => {
            // laws.md §4: Φ = Φmax/(1 + a I); above LARGE_ARG (Φmax/a)/(I + 1/a).
            let (pm, a) = (f.c("phi_max"), f.c("a"));
            let s = || 1.0 + a.clone() * x();
            let t = || x() + 1.0 / a.clone();
            let small = || x().ge(0.0).and(x().le(large()));
            f.eval = Cases::default()
                .when(small(), pm.clone() / s())
                .when(x().gt(large()), pm.clone() / a.clone() / t());
            f.deriv = Cases::default()
                .when(small(), (-a.clone()) * pm.clone() / (s() * s()))
                .when(x().gt(large()), -(pm / a.clone() / t() / t()));
        }
        "phi-linear" => {
            // laws.md §4: Φ = Φmax − b I, NaN once it would be negative. Past twice the end
            // of the domain NaN without forming b I (which could overflow).
            let (pm, b) = (f.c("phi_max"), f.c("b"));
            let cap = 2.0 * pm.clone() / b.clone();
            let value = pm.clone() - b.clone() * x();
            let outside = || {
                Cases::default()
                    .when(x().lt(0.0), Expr::Nan)
                    .when(x().gt(cap.clone()), Expr::Nan)
            };
            f.eval = outside().when(value.clone().ge(0.0), value.clone());
            f.deriv = outside().when(value.ge(0.0), -b.clone());
        }
        "boyer-phi" => {
            // Boyer et al. 2011 (laws.md §4): φ = φm/(1 + √Iv); slope −∞ at Iv = 0 as a
            // constant, divided factor by factor above LARGE_ARG.
            let pm = f.c("phi_m");
            let r = || x().sqrt();
            let s = || 1.0 + r();
            f.eval = Cases::default().when(x().ge(0.0), pm.clone() / (1.0 + x().sqrt()));
            f.deriv = Cases::default()
                .when(x().eq_(0.0), -Expr::Inf)
                .when(
                    x().gt(0.0).and(x().le(large())),
                    (-pm.clone()) / (2.0 * r() * s() * s()),
                )
                .when(x().gt(large()), (-pm) / (2.0 * r()) / s() / s());
        }
        "boyer-mu" => {
            // Boyer, Guazzelli & Pouliquen 2011 (laws.md §5): contact + hydrodynamic part;
            // below Iv = I0·MIN_POSITIVE the contact part as μ1 + (μ2 − μ1) Iv/(I0 + Iv).
            let (m1, m2, i0, pm) = (f.c("mu_1"), f.c("mu_2"), f.c("I0"), f.c("phi_m"));
            let tiny = f.push_const("Iv_tiny", f.consts[f.k("I0")].1 * f64::MIN_POSITIVE);
            let dom = || x().ge(0.0).and(x().lt(Expr::Inf));
            let d = || m2.clone() - m1.clone();
            let contact = m1.clone() + d() / (1.0 + i0.clone() / x());
            let contact_small = m1.clone() + d() * x() / (i0.clone() + x());
            let hydro = || x() + 2.5 * pm.clone() * x().sqrt();
            f.eval = Cases::default()
                .when(dom().and(x().ge(tiny)), contact + hydro())
                .when(dom(), contact_small + hydro());
            let s = || x() + i0.clone();
            let sqrt_term = || 1.25 * pm.clone() / x().sqrt();
            f.deriv = Cases::default()
                .when(x().eq_(0.0), Expr::Inf)
                .when(
                    x().gt(0.0).and(x().le(large())),
                    d() * i0.clone() / (s() * s()) + 1.0 + sqrt_term(),
                )
                .when(
                    x().gt(large()).and(x().lt(Expr::Inf)),
                    d() * i0.clone() / s() / s() + 1.0 + sqrt_term(),
                );
        }
        "boyer-eta-s" => {
            // laws.md §5: η_s = 1 + (5/2) φm r + μc(φ) r², r = φ/(φm − φ).
            let (m1, m2, i0, pm) = (f.c("mu_1"), f.c("mu_2"), f.c("I0"), f.c("phi_m"));
            let gap = || pm.clone() - x();
            let r = || x() / gap();
            let dr = || pm.clone() / (gap() * gap());
            let mu_c = |q: Expr| m1.clone() + (m2.clone() - m1.clone()) / q;
            let q = || 1.0 + i0.clone() * r() * r();
            f.eval = Cases::default().when(
                below_jamming(&pm),
                1.0 + 2.5 * pm.clone() * r() + mu_c(q()) * r() * r(),
            );
            let dmu_c = (-(m2.clone() - m1.clone())) * i0.clone() * 2.0 * r() * dr() / (q() * q());
            f.deriv = Cases::default().when(
                below_jamming(&pm),
                2.5 * pm.clone() * dr() + dmu_c * r() * r() + 2.0 * mu_c(q()) * r() * dr(),
            );
        }
        "krieger-dougherty" => {
            // Krieger & Dougherty 1959 (laws.md §6): (1 − φ/φm)^(−[η] φm).
            let (pm, k) = (f.c("phi_m"), f.c("intrinsic"));
            let g = || 1.0 - x() / pm.clone();
            f.eval = Cases::default().when(below_jamming(&pm), g().powf((-k.clone()) * pm.clone()));
            f.deriv = Cases::default().when(
                below_jamming(&pm),
                k.clone() * g().powf((-k.clone()) * pm.clone() - 1.0),
            );
        }
        "maron-pierce" => {
            // Maron & Pierce 1956 (laws.md §6): (1 − φ/φm)^−2.
            let pm = f.c("phi_m");
            let g = || 1.0 - x() / pm.clone();
            f.eval = Cases::default().when(below_jamming(&pm), 1.0 / (g() * g()));
            f.deriv =
                Cases::default().when(below_jamming(&pm), 2.0 / (pm.clone() * g() * g() * g()));
        }
        "mu-eff-pg" => {
            // laws.md §7: μ_eff = μ(I)(1 − α Pg*).
            let alpha = f.c("alpha");
            let guard = y().ge(0.0).and(y().lt(Expr::Inf));
            (f.eval, f.deriv) = jop_times(&f, guard, 1.0 - alpha * y());
        }
        "mu-eff-ps" => {
            // laws.md §7: μ_eff = μ(I) Ps*.
            let guard = y().ge(0.0).and(y().lt(Expr::Inf));
            (f.eval, f.deriv) = jop_times(&f, guard, y());
        }
        "kim-kamrin" => kim_kamrin(&mut f, law)?,
        other => {
            return Err(format!(
                "law '{other}' cannot be exported yet (exportable: {})",
                EXPORTABLE.join(", ")
            ))
        }
    }
    Ok(f)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rheocal_laws::registry;

    #[test]
    fn formula_writes_exactly_the_exportable_laws() {
        for spec in registry::laws() {
            let law = AnyLaw::build(spec.name, &spec.typical_values()).unwrap();
            let listed = EXPORTABLE.contains(&spec.name);
            match formula(&law) {
                Ok(_) => assert!(listed, "{} exports but is not in EXPORTABLE", spec.name),
                Err(e) => {
                    assert!(!listed, "{} is in EXPORTABLE but: {e}", spec.name);
                    assert!(e.contains("cannot be exported yet"), "{e}");
                }
            }
        }
        assert_eq!(EXPORTABLE.len(), 14);
    }
}
