//! Lubricated pairs in batches of `FILM_LANES`, laid out lane by lane (issue 22): the same law as
//! `LubricatedNormal::respond` (Maxwell normal element, seed 000 eqs. 10–11) or the explicit
//! dashpot, with the tangential force and the rolling and twisting torques of
//! `Lubrication::respond_at_gap` (seed 000 eqs. 3–9), written as one branch-free loop over the
//! lanes so that it compiles to vector instructions: the logarithms and the Maxwell
//! relaxation come from `base::lanes` (`ln`, `exp_m1_nonpositive`), taken once per pair and
//! shared by the terms (ln(a/u) by the rolling and twisting torques and the Jeffrey–Onishi
//! force; e^{−k_n Δt/ν} − 1 by the force update and its one-step stiffness), and the variant
//! switches (tangential law, rolling, twisting) become per-run coefficients. Each lane agrees
//! with the pair-at-a-time law to a few ulps (test below), not bit for bit.

use super::lubricated_pair::{LubricatedNormal, LubricationSums};
use super::lubrication::{TangentialLubrication, ROLLING_LINEAR_COEF};
use crate::sim::base::lanes::{exp_m1_nonpositive, get3, ln, set3, LANES};
use crate::sim::base::vec3::*;
use std::f64::consts::PI;

/// Pairs per batch of the film law: two vectors of `LANES`. The law is one long chain of
/// dependent operations per lane (a square root, five divisions, two logarithms and an
/// exponential's polynomial); two vectors give the core two independent chains to overlap
/// (one vector left it waiting on latencies), and halve the batches' fixed costs.
pub const FILM_LANES: usize = 2 * LANES;
/// One f64 per film lane.
pub type F1 = [f64; FILM_LANES];
/// A vector per film lane (component, lane).
pub type F3 = [[f64; FILM_LANES]; 3];

/// One lubricated pair as the kernel hands it to a batch (n from j to i, velocities
/// peculiar, as in `lubricated_pair::PairState`).
#[derive(Clone, Copy, Debug)]
pub struct FilmInput {
    /// Minimum-image branch l = r_i − r_j and |l|², m and m².
    pub l: V3,
    pub r2: f64,
    pub ri: f64,
    pub rj: f64,
    /// v_i − v_j (peculiar), m/s, and the spins, 1/s.
    pub dv: V3,
    pub wi: V3,
    pub wj: V3,
    /// The stored Maxwell force along n on i, N (positive apart).
    pub f: f64,
}

/// The inputs of a batch, lane-major.
#[derive(Clone, Copy, Default)]
pub struct FilmLanes {
    l: F3,
    r2: F1,
    ri: F1,
    rj: F1,
    dv: F3,
    wi: F3,
    wj: F3,
    f_prev: F1,
}

impl FilmLanes {
    /// Put one pair into lane k.
    #[inline(always)]
    pub fn set(&mut self, k: usize, p: &FilmInput) {
        self.set_geometry(k, p.l, p.r2, p.rj, p.f);
        self.set_motion(k, p.ri, p.dv, p.wi, p.wj);
    }

    /// Put a pair's branch vector, |l|², second radius and stored Maxwell force into lane k
    /// (the kernel stages every listed pair's this way and keeps the lane only if the pair is
    /// inside the cut-off).
    #[inline(always)]
    pub fn set_geometry(&mut self, k: usize, l: V3, r2: f64, rj: f64, f_prev: f64) {
        set3(&mut self.l, k, l);
        self.r2[k] = r2;
        self.rj[k] = rj;
        self.f_prev[k] = f_prev;
    }

    /// Put the first radius and the motion of a pair into lane k (gathered for the kept lanes
    /// only).
    #[inline(always)]
    pub fn set_motion(&mut self, k: usize, ri: f64, dv: V3, wi: V3, wj: V3) {
        self.ri[k] = ri;
        set3(&mut self.dv, k, dv);
        set3(&mut self.wi, k, wi);
        set3(&mut self.wj, k, wj);
    }

    /// Fill lanes `from..FILM_LANES` with copies of lane 0 (a partial batch computes whole
    /// lanes; the copies are discarded).
    #[inline(always)]
    pub fn pad(&mut self, from: usize) {
        let p = FilmInput {
            l: get3(&self.l, 0),
            r2: self.r2[0],
            ri: self.ri[0],
            rj: self.rj[0],
            dv: get3(&self.dv, 0),
            wi: get3(&self.wi, 0),
            wj: get3(&self.wj, 0),
            f: self.f_prev[0],
        };
        for k in from..FILM_LANES {
            self.set(k, &p);
        }
    }
}

/// The outputs of a batch, lane-major: the normal force on i along n (also the Maxwell force
/// to store), the total force on i (normal + tangential; −force on j) and the torques on i
/// and on j, so that the kernel only adds them up.
#[derive(Clone, Copy, Default)]
pub struct FilmResponseLanes {
    pub normal: F1,
    pub force: F3,
    pub torque_i: F3,
    pub torque_j: F3,
}

/// The batch's share of the film sums, kept per lane across the batches of one row chunk
/// (vector adds instead of one scalar sum per pair; `reduce` adds the lanes in lane order,
/// so a chunk's totals are the same bits whatever the threads): Σ f ⊗ l of the normal and
/// of the tangential forces (seed 000 eq. 13), Σ k_step n_y² l_y² and Σ k_step |l|² with
/// k_step = ∂f/∂δ of the normal element over one step, and the pairs counted.
#[derive(Clone, Copy, Default)]
pub struct FilmSumLanes {
    normal_fl: [[F1; 3]; 3],
    shear_fl: [[F1; 3]; 3],
    stiffness_yy: F1,
    stiffness_iso: F1,
    pairs: F1,
}

impl FilmSumLanes {
    /// The lanes' totals added in lane order into `split`; returns (Σ k_step n_y² l_y²,
    /// Σ k_step |l|², pairs).
    pub fn reduce(&self, split: &mut LubricationSums) -> (f64, f64, f64) {
        let (mut yy, mut iso, mut pairs) = (0.0, 0.0, 0.0);
        for k in 0..FILM_LANES {
            for a in 0..3 {
                for b in 0..3 {
                    split.normal_fl[a][b] += self.normal_fl[a][b][k];
                    split.shear_fl[a][b] += self.shear_fl[a][b][k];
                }
            }
            yy += self.stiffness_yy[k];
            iso += self.stiffness_iso[k];
            pairs += self.pairs[k];
        }
        (yy, iso, pairs)
    }
}

/// The per-run constants of the batch law.
#[derive(Clone, Copy, Debug)]
pub struct FilmConstants {
    /// (3/2) π η: ν_n = c_n a²/u.
    c_n: f64,
    /// Frankel–Acrivos and Jeffrey–Onishi prefactors (π η/2, π η), zero for the laws not
    /// chosen: ν_t = c_fa [−2a + (2a + u) ln((2a + u)/u)] + c_jo a ln(a/u).
    c_fa: f64,
    c_jo: f64,
    /// π η × (1 when the torque acts, else 0).
    c_roll: f64,
    c_twist: f64,
    rolling_prefactor: f64,
    roughness: f64,
    /// 1/k_n, m/N; k_n Δt/c_n (the relaxation exponent is −(k_n Δt/c_n) u/a²), m²; 1/Δt.
    inv_k: f64,
    k_dt_per_c_n: f64,
    inv_dt: f64,
}

impl FilmConstants {
    /// The constants of `law` over steps of Δt.
    pub fn of(law: &LubricatedNormal, dt: f64) -> FilmConstants {
        let lub = &law.lubrication;
        let eta_pi = PI * lub.viscosity;
        let on = |b: bool| if b { eta_pi } else { 0.0 };
        let c_n = 1.5 * eta_pi;
        FilmConstants {
            c_n,
            c_fa: if lub.tangential == TangentialLubrication::FrankelAcrivos {
                0.5 * eta_pi
            } else {
                0.0
            },
            c_jo: on(lub.tangential == TangentialLubrication::JeffreyOnishi),
            c_roll: on(lub.rolling),
            c_twist: on(lub.twisting),
            rolling_prefactor: lub.rolling_prefactor,
            roughness: lub.roughness,
            inv_k: 1.0 / law.maxwell.stiffness,
            k_dt_per_c_n: law.maxwell.stiffness * dt / c_n,
            inv_dt: 1.0 / dt,
        }
    }
}

/// Run the law on every lane of `inp` at shear rate γ̇ (`c` of Δt; `MAXWELL`: the Maxwell
/// element, seed 000 eq. 11, else the explicit dashpot ν(h)·vn): lane k of `out` is what
/// `LubricatedNormal::respond` (or `Lubrication::respond`) gives for input lane k, and the
/// first `filled` lanes (the others are padding) are added to `sums` — all of Σ f ⊗ l with
/// `FULL` (a measured step), else only its diagonal (what the stress controllers read; the
/// off-diagonal sums stay zero), as the dry contact sums do.
#[inline(always)]
pub fn respond_film_lanes<const MAXWELL: bool, const FULL: bool>(
    c: &FilmConstants,
    inp: &FilmLanes,
    filled: usize,
    shear_rate: f64,
    out: &mut FilmResponseLanes,
    sums: &mut FilmSumLanes,
) {
    // A full batch sums every lane; only a chunk's last batch has padding to leave out.
    if filled == FILM_LANES {
        film_lanes::<MAXWELL, FULL, false>(c, inp, filled, shear_rate, out, sums);
    } else {
        film_lanes::<MAXWELL, FULL, true>(c, inp, filled, shear_rate, out, sums);
    }
}

/// `respond_film_lanes` for a batch with (`PADDED`) or without padding lanes.
#[inline(always)]
fn film_lanes<const MAXWELL: bool, const FULL: bool, const PADDED: bool>(
    c: &FilmConstants,
    inp: &FilmLanes,
    filled: usize,
    shear_rate: f64,
    out: &mut FilmResponseLanes,
    sums: &mut FilmSumLanes,
) {
    for k in 0..FILM_LANES {
        // Kinematics at the mid-gap point (sheet §1.6, `PairState::kinematics`).
        let l = get3(&inp.l, k);
        let (ri, rj) = (inp.ri[k], inp.rj[k]);
        let r2 = inp.r2[k];
        let d = r2.sqrt();
        let n = scale(l, 1.0 / d);
        let h = d - ri - rj;
        let inv_2a = 1.0 / (ri + rj);
        let a = 0.5 * (ri + rj);
        let inv_a = 2.0 * inv_2a;
        let (a2, inv_a2) = (a * a, inv_a * inv_a);
        let mut v = get3(&inp.dv, k);
        v[0] += shear_rate * l[1];
        let (wi, wj) = (get3(&inp.wi, k), get3(&inp.wj, k));
        let half = 0.5 * h;
        let spin = axpy(scale(wi, ri + half), rj + half, wj);
        let v_rel = sub(v, cross(spin, n));
        let w_rel = sub(wi, wj);
        let vn = dot(v_rel, n);
        // Normal element (seed 000 eq. 11 exact update, or the explicit dashpot), ν = c_n a²/u.
        let floor = c.roughness * a;
        let (u, inv_u, f, k_step) = if MAXWELL {
            // The force along n carried over from the last step (a scalar: the element acts
            // along the line of centres, whatever its turn since).
            let f_prev = inp.f_prev[k];
            let u = (h + f_prev * c.inv_k).max(floor);
            let inv_u = 1.0 / u;
            let nu = c.c_n * a2 * inv_u;
            // 1 − e^{−k_n Δt/ν}, with k_n Δt/ν = (k_n Δt/c_n) u/a².
            let relaxed = -exp_m1_nonpositive(-c.k_dt_per_c_n * u * inv_a2);
            let f = f_prev + (-nu * vn - f_prev) * relaxed;
            (u, inv_u, f, nu * relaxed * c.inv_dt)
        } else {
            let u = h.max(floor);
            let inv_u = 1.0 / u;
            let nu = c.c_n * a2 * inv_u;
            (u, inv_u, -nu * vn, nu * c.inv_dt)
        };
        // Tangential force (seed 000 eq. 4) and the torques' resistances (eqs. 5–6), zero
        // for u ≥ a (sheet §1.4–1.5).
        // ln(a/u) and ln((2a + u)/u) = ln(2 + t) − ln t from t ≈ u/a, t's rounding δ = (u −
        // t a)/a (exact by the fused multiply-add) corrected to first order, δ/t ≈ (u − t a)/u:
        // ln(a/u) to 4e-16 relative even as u → a, where it vanishes (ln of the rounded ratio
        // a·(1/u) loses it there: 7e-10). Not faster than that ratio, measured: more accurate.
        let t = u * inv_a;
        let ln_t = ln(t) + (-t).mul_add(a, u) * inv_u;
        let ln_au = -ln_t;
        let wide = 2.0 * a + u;
        let nu_t = c.c_fa * (wide * (ln(2.0 + t) - ln_t) - 2.0 * a) + c.c_jo * a * ln_au;
        let thin = u < a;
        let a2_ln = a2 * ln_au;
        let c_r = if thin {
            c.c_roll * a * a2_ln * (c.rolling_prefactor + ROLLING_LINEAR_COEF * u * inv_a)
        } else {
            0.0
        };
        let c_t = if thin { c.c_twist * u * a2_ln } else { 0.0 };
        let v_t = axpy(v_rel, -vn, n);
        let shear = scale(v_t, -nu_t);
        let n_x_f = cross(n, shear);
        // c_r (w − w_n n) + c_t w_n n, the rolling and twisting resistances' torque on i.
        let w_n = dot(w_rel, n);
        let resist = axpy(scale(w_rel, c_r), (c_t - c_r) * w_n, n);
        // T_i = −(R_i + h/2) n × f − resist and T_j = −(R_j + h/2) n × f + resist, f the
        // shear force on i acting at the mid-gap point (sheet §1.6).
        let torque_i = sub(scale(n_x_f, -(ri + half)), resist);
        let torque_j = add(scale(n_x_f, -(rj + half)), resist);
        let normal = scale(n, f);
        out.normal[k] = f;
        set3(&mut out.force, k, add(normal, shear));
        set3(&mut out.torque_i, k, torque_i);
        set3(&mut out.torque_j, k, torque_j);
        // The sums of the filled lanes (a padded lane weighs zero).
        let (wn, ws, wk) = if PADDED {
            let weight = if k < filled { 1.0 } else { 0.0 };
            (scale(normal, weight), scale(shear, weight), weight * k_step)
        } else {
            (normal, shear, k_step)
        };
        for a in 0..3 {
            for b in 0..3 {
                if FULL || a == b {
                    sums.normal_fl[a][b][k] += wn[a] * l[b];
                    sums.shear_fl[a][b][k] += ws[a] * l[b];
                }
            }
        }
        sums.stiffness_yy[k] += wk * n[1] * n[1] * l[1] * l[1];
        sums.stiffness_iso[k] += wk * r2;
        sums.pairs[k] += if PADDED && k >= filled { 0.0 } else { 1.0 };
    }
}

#[cfg(test)]
mod tests {
    use super::super::lubricated_pair::PairState;
    use super::super::lubrication::Lubrication;
    use super::super::maxwell::MaxwellNormal;
    use super::*;
    use crate::sim::base::rng::Rng;

    const R: f64 = 5e-4;

    fn law(tangential: TangentialLubrication, rolling: bool, twisting: bool) -> LubricatedNormal {
        LubricatedNormal {
            lubrication: Lubrication::new(0.7, tangential, rolling, twisting, 0.01, 0.5).unwrap(),
            maxwell: MaxwellNormal::new(150.0).unwrap(),
        }
    }

    /// A pair at a random gap inside the cut-off (some overlapping, some below the roughness
    /// floor, some beyond h = a where the torques switch off), with random motion and history.
    fn random_film(rng: &mut Rng) -> FilmInput {
        let mut u = |s: f64| s * (2.0 * rng.uniform() - 1.0);
        let (ri, rj) = (R * (1.0 + 0.2 * u(1.0)), R * (1.0 + 0.2 * u(1.0)));
        let dir = [u(1.0), u(1.0), u(1.0)];
        let gap = 0.5 * (ri + rj) * (0.6 + u(0.62));
        let l = scale(dir, (ri + rj + gap) / norm2(dir).sqrt());
        let f = u(1e-4);
        let mut v = |s: f64| [u(s), u(s), u(s)];
        FilmInput {
            l,
            r2: norm2(l),
            ri,
            rj,
            dv: v(0.01),
            wi: v(20.0),
            wj: v(20.0),
            f,
        }
    }

    fn close(a: V3, b: V3, scale_of: f64) -> bool {
        (0..3).all(|c| (a[c] - b[c]).abs() <= 1e-13 * scale_of)
    }

    /// Every lane of full and partial batches gives the pair-at-a-time law's force, torques
    /// and stored Maxwell force, for each tangential law and torque switch and both normal
    /// schemes, to 1e-13 of the pair's largest component; the batch's sums are those of the
    /// filled lanes only (Σ f ⊗ l split as `LubricationSums::add_pair`, the one-step
    /// stiffness of the Maxwell element, the pair count), to 1e-12.
    #[test]
    fn a_batch_gives_the_law_pair_by_pair_to_rounding() {
        let (shear_rate, dt) = (10.0, 2e-5);
        let mut rng = Rng::new(7);
        for (tangential, rolling, twisting) in [
            (TangentialLubrication::FrankelAcrivos, true, true),
            (TangentialLubrication::JeffreyOnishi, true, false),
            (TangentialLubrication::Off, false, true),
        ] {
            let m = law(tangential, rolling, twisting);
            let c = FilmConstants::of(&m, dt);
            for filled in [FILM_LANES, 5, 1] {
                let films: Vec<FilmInput> = (0..filled).map(|_| random_film(&mut rng)).collect();
                let mut lanes = FilmLanes::default();
                for (k, p) in films.iter().enumerate() {
                    lanes.set(k, p);
                }
                lanes.pad(filled);
                let (mut maxwell, mut explicit) =
                    (FilmResponseLanes::default(), FilmResponseLanes::default());
                let (mut maxwell_sums, mut explicit_sums) =
                    (FilmSumLanes::default(), FilmSumLanes::default());
                respond_film_lanes::<true, true>(
                    &c,
                    &lanes,
                    filled,
                    shear_rate,
                    &mut maxwell,
                    &mut maxwell_sums,
                );
                respond_film_lanes::<false, true>(
                    &c,
                    &lanes,
                    filled,
                    shear_rate,
                    &mut explicit,
                    &mut explicit_sums,
                );
                // Off a measured step only the diagonal of Σ f ⊗ l is summed, to the same bits.
                let (mut diagonal, mut diagonal_sums) =
                    (FilmResponseLanes::default(), FilmSumLanes::default());
                respond_film_lanes::<true, false>(
                    &c,
                    &lanes,
                    filled,
                    shear_rate,
                    &mut diagonal,
                    &mut diagonal_sums,
                );
                let (mut full_split, mut diagonal_split) =
                    (LubricationSums::default(), LubricationSums::default());
                let full_rest = maxwell_sums.reduce(&mut full_split);
                assert_eq!(diagonal_sums.reduce(&mut diagonal_split), full_rest);
                for a in 0..3 {
                    for b in 0..3 {
                        let (n, s) = (
                            diagonal_split.normal_fl[a][b],
                            diagonal_split.shear_fl[a][b],
                        );
                        if a == b {
                            assert_eq!(
                                (n, s),
                                (full_split.normal_fl[a][b], full_split.shear_fl[a][b])
                            );
                        } else {
                            assert_eq!((n, s), (0.0, 0.0));
                        }
                    }
                }
                assert_eq!(get3(&diagonal.force, 0), get3(&maxwell.force, 0));
                let mut expected = LubricationSums::default();
                let (mut yy, mut iso) = (0.0, 0.0);
                for (k, p) in films.iter().enumerate() {
                    let pair = PairState {
                        l: p.l,
                        r_i: p.ri,
                        r_j: p.rj,
                        v_i: p.dv,
                        v_j: [0.0; 3],
                        w_i: p.wi,
                        w_j: p.wj,
                        shear_rate,
                    }
                    .kinematics();
                    let (r, f) = m.respond(&pair, p.f, dt);
                    let e = m.lubrication.respond(&pair, None);
                    expected.add_pair(&r, p.l);
                    for (out, r, f) in [(&maxwell, r, f), (&explicit, e, dot(e.normal, pair.n))] {
                        let force_scale = norm2(r.normal).sqrt() + norm2(r.shear).sqrt();
                        let torque_scale =
                            norm2(r.torque_i).sqrt() + norm2(r.torque_j).sqrt() + 1e-30;
                        assert!((out.normal[k] - f).abs() <= 1e-13 * force_scale, "lane {k}");
                        let total = add(r.normal, r.shear);
                        assert!(close(get3(&out.force, k), total, force_scale));
                        assert!(close(get3(&out.torque_i, k), r.torque_i, torque_scale));
                        assert!(close(get3(&out.torque_j, k), r.torque_j, torque_scale));
                    }
                    let a = 0.5 * (p.ri + p.rj);
                    let u = m.lubrication.gap(m.maxwell.fluid_gap(pair.h, p.f), a);
                    let nu = m.lubrication.normal_resistance(a, u);
                    let k_step = -nu * (-m.maxwell.stiffness * dt / nu).exp_m1() / dt;
                    yy += k_step * pair.n[1] * pair.n[1] * p.l[1] * p.l[1];
                    iso += k_step * p.r2;
                }
                let mut got = LubricationSums::default();
                let (got_yy, got_iso, pairs) = maxwell_sums.reduce(&mut got);
                assert_eq!(pairs, filled as f64);
                assert!((got_yy / yy - 1.0).abs() < 1e-12 && (got_iso / iso - 1.0).abs() < 1e-12);
                let fl_scale =
                    (0..3)
                        .flat_map(|a| (0..3).map(move |b| (a, b)))
                        .fold(0.0f64, |s, (a, b)| {
                            s.max(expected.normal_fl[a][b].abs() + expected.shear_fl[a][b].abs())
                        });
                for a in 0..3 {
                    for b in 0..3 {
                        let dn = got.normal_fl[a][b] - expected.normal_fl[a][b];
                        let ds = got.shear_fl[a][b] - expected.shear_fl[a][b];
                        assert!(dn.abs() < 1e-12 * fl_scale && ds.abs() < 1e-12 * fl_scale);
                    }
                }
            }
        }
    }
}
