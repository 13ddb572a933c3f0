//! Terzaghi consolidation through the PFV coupling (issue 19, "Show"): a saturated packing
//! in the wall cell, drained at the top and sealed at the bottom, under a sudden load step
//! Δσ on the top wall. The fluid first carries the load (p ≈ Δσ) and drains on the time
//! scale H²/c_v, c_v = k M/η, with k the packing's permeability (the coupling's own network,
//! periodic in x and z, along y between its walls) and M its constrained modulus (measured:
//! the drained settlement of the same packing under the same step, dry). The pressure profile
//! is compared with Terzaghi's series
//! p(z, t) = Σ_m 4Δσ/((2m+1)π) sin((2m+1)π z/(2H)) exp(−(2m+1)² π² c_v t/(4H²)),
//! z the distance from the drained face, at three times.
//!
//! Terzaghi's skeleton is elastic. A granular packing loaded past the stress it was prepared
//! at is not: it rearranges, and at constant volume (undrained) a dense packing dilates, so
//! the fluid takes less than the step. The packing is therefore preloaded dry to 1.4 P0 and
//! unloaded (overconsolidated, as a soil sample is before an elastic consolidation test),
//! rested dry until its rebound has finished (a still-swelling packing, saturated, holds a
//! suction of −0.2 Δσ that decays on the same time scale and reads as a missing fifth of the
//! pressure), and only then saturated (`Simulation::saturate_from`) and loaded.

use rheocal::scene::parse;
use rheocal::sim::engine::simulation::Simulation;
use rheocal::sim::fluid::pfv::coupling::floor_conductances;
use rheocal::sim::fluid::pfv::coupling::PfvCoupling;
use rheocal::sim::fluid::pfv::domain::{Axis, BoxDomain};
use rheocal::sim::fluid::pfv::network::PoreKind;
use rheocal::sim::fluid::pfv::periodic_network::build_slab;
use rheocal::sim::fluid::pfv::permeability::permeability;
use rheocal::sim::fluid::pfv::slab_walls::{SlabWalls, BOTTOM};
use rheocal::sim::fluid::pfv::solve::{fluxes, PressureSolver};
use rheocal::sim::state::world::GRAIN;
use std::path::Path;

pub(crate) const P0: f64 = 1000.0;
pub(crate) const STEP: f64 = 200.0;
const ETA: f64 = 0.1;
/// The preload before the test, Pa over P0 (an overconsolidation ratio of 1.4).
const PRELOAD: f64 = 400.0;
/// Dry steps of rest at P0 after the unloading: with 4000 the saturated packing still read
/// −0.22 Δσ at the bottom 200 steps after saturation, with 20000 +0.02, with 80000 +0.001.
const REST_STEPS: u64 = 80_000;
/// Largest |p/Δσ − Terzaghi| over six depths at T = 0.05, 0.2, 0.5 (measured 0.158, see the
/// test's doc).
const PROFILE_TOLERANCE: f64 = 0.2;
/// Largest |U − U_Terzaghi| at the three times (measured 0.031).
const SETTLEMENT_TOLERANCE: f64 = 0.06;
/// The wet run's Δt is the contact one over this.
const DT_DIVISOR: f64 = 2.0;

/// A wall-cell layer: its grains, the initial gap (mean diameters) and the contact stiffness
/// over P0 d.
#[derive(Clone, Copy)]
pub(crate) struct Layer {
    pub count: usize,
    pub gap: f64,
    pub stiffness_ratio: f64,
}

/// The thin layer the explicit-limit test runs on: 300 grains, about seven high.
pub(crate) const THIN: Layer = Layer {
    count: 300,
    gap: 8.0,
    stiffness_ratio: 1.0e4,
};

/// The consolidation test's layer: 800 grains, about 18 high, contacts soft enough
/// (k_n = 10³ P0 d) that the step's elastic strain (≈ 8e-4) is well above the grains'
/// rearrangements (≈ 1e-3 d at 10⁴).
const THICK: Layer = Layer {
    count: 800,
    gap: 24.0,
    stiffness_ratio: 1.0e3,
};

/// The scene of `layer`, saturated with a fluid of viscosity `wet` (Pa·s) or dry.
fn scene(layer: Layer, wet: Option<f64>) -> String {
    let fluid = match wet {
        Some(eta) => format!("[fluid]\nviscosity = {eta}\ndensity = 1000.0\n\n[pfv]\n"),
        None => String::new(),
    };
    let Layer {
        count,
        gap,
        stiffness_ratio,
    } = layer;
    format!(
        r#"[particles]
count = {count}
diameter = 1.0e-3
polydispersity = 0.1
density = 2500.0

[contact]
model = "linear"
stiffness_ratio = {stiffness_ratio:e}
restitution = 0.5
friction = 0.5

[cell]
kind = "wall-shear"
gap = {gap:.1}
wall_particle_diameter = 2.0e-3
size_xz = [6.0, 6.0]

[control]
wall_velocity = 0.1
pressure = {P0}

[run]
strain = 1.0
seed = 3
threads = 1

{fluid}"#
    )
}

/// The scene of `layer` built (not prepared).
fn built(layer: Layer, wet: Option<f64>) -> Simulation {
    let s = parse(&scene(layer, wet), "consolidation.toml", Path::new(".")).expect("scene");
    Simulation::new(s.params()).expect("simulation")
}

/// The thin layer prepared, with a fluid of viscosity `wet` (Pa·s), or dry.
pub(crate) fn prepared_with(count: usize, wet: Option<f64>) -> Simulation {
    let mut sim = built(Layer { count, ..THIN }, wet);
    sim.prepare().expect("prepare");
    sim
}

pub(crate) fn top_y(sim: &Simulation) -> f64 {
    sim.world().walls.expect("walls").top_y
}

/// Mean top-wall height over `chunks` chunks of `steps` under `stress`.
fn mean_top(sim: &mut Simulation, stress: f64, chunks: usize, steps: u64) -> f64 {
    let mut s = 0.0;
    for _ in 0..chunks {
        sim.load_top_wall(stress, steps).expect("load");
        s += top_y(sim);
    }
    s / chunks as f64
}

/// Terzaghi's excess pore pressure at depth z below the drained face, dimensionless time
/// T = c_v t/H², over the step Δσ.
fn terzaghi(z_over_h: f64, t: f64) -> f64 {
    let mut p = 0.0;
    for m in 0..200 {
        let a = (2 * m + 1) as f64 * std::f64::consts::PI / 2.0;
        p += 2.0 / a * (a * z_over_h).sin() * (-a * a * t).exp();
    }
    p
}

/// Terzaghi's degree of consolidation U(T) = 1 − Σ_m 2/M² exp(−M² T), M = (2m+1)π/2: the
/// settlement over the drained one.
fn terzaghi_settlement(t: f64) -> f64 {
    let mut u = 1.0;
    for m in 0..200 {
        let a = (2 * m + 1) as f64 * std::f64::consts::PI / 2.0;
        u -= 2.0 / (a * a) * (-a * a * t).exp();
    }
    u
}

/// Fluid-volume-weighted mean pressure of the pores in `bins` slabs between `lo` and `hi`
/// (y of the pore centres at mesh time).
fn profile(c: &PfvCoupling, lo: f64, hi: f64, bins: usize) -> Vec<f64> {
    let (mut pv, mut vv) = (vec![0.0; bins], vec![0.0; bins]);
    for ((p, v), x) in c
        .pressures()
        .iter()
        .zip(c.pore_volumes())
        .zip(c.pore_centres())
    {
        let f = (x[1] - lo) / (hi - lo);
        if (0.0..1.0).contains(&f) && *v > 0.0 {
            let b = (f * bins as f64) as usize;
            pv[b] += p * v;
            vv[b] += v;
        }
    }
    pv.iter().zip(&vv).map(|(a, b)| a / b).collect()
}

pub(crate) fn pfv(sim: &Simulation) -> &PfvCoupling {
    sim.coupling("pfv")
        .and_then(|c| c.as_any())
        .and_then(|a| a.downcast_ref::<PfvCoupling>())
        .expect("the pfv coupling")
}

/// What a consolidation run measured against Terzaghi.
struct Consolidation {
    /// Worst |U − U_Terzaghi| at the three times.
    settlement: f64,
    /// Worst |p/Δσ − Terzaghi| over the profiles.
    profile: f64,
    /// The lowest p/Δσ in the lower half at T = 0.01 (the undrained response, ≈ 1).
    undrained: f64,
    /// The factor on c_v that fits the three profiles best (least squares; 1 is k M/η).
    fitted_cv: f64,
    /// M of the middle of the layer over M.
    interior_over_m: f64,
}

/// Each grain's global id and height.
fn grain_heights(sim: &Simulation) -> Vec<(u32, f64)> {
    let w = sim.world();
    (0..w.len())
        .filter(|&i| w.kind[i] == GRAIN)
        .map(|i| (w.id[i], w.pos[i][1]))
        .collect()
}

/// The compressive strain of the middle 60 % of the layer between two snapshots: minus the
/// least-squares slope of the grains' displacement against their height there.
fn interior_strain(before: &[(u32, f64)], after: &[(u32, f64)]) -> f64 {
    let now: std::collections::HashMap<u32, f64> = after.iter().cloned().collect();
    let (lo, hi) = before
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (_, y)| {
            (a.min(*y), b.max(*y))
        });
    let (a, b) = (lo + 0.2 * (hi - lo), hi - 0.2 * (hi - lo));
    let pts: Vec<(f64, f64)> = before
        .iter()
        .filter(|(_, y)| (a..b).contains(y))
        .map(|(id, y)| (*y, now[id] - y))
        .collect();
    let n = pts.len() as f64;
    let (my, mu) = (
        pts.iter().map(|p| p.0).sum::<f64>() / n,
        pts.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxy: f64 = pts.iter().map(|p| (p.0 - my) * (p.1 - mu)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - my).powi(2)).sum();
    -sxy / sxx
}

/// Preload the dry packing to P0 + `PRELOAD` and back in ten steps each way, then rest it at
/// P0 for `REST_STEPS`.
fn overconsolidate(sim: &mut Simulation) {
    for r in (1..=10).chain((0..10).rev()) {
        sim.load_top_wall(P0 + PRELOAD * r as f64 / 10.0, 400)
            .expect("preload");
        if r == 10 {
            sim.load_top_wall(P0 + PRELOAD, 4000).expect("preload");
        }
    }
    sim.load_top_wall(P0, REST_STEPS).expect("rest");
}

/// Terzaghi's profile at `bins` depths (the bins' middles, bottom to top) at T.
fn series(bins: usize, t: f64) -> Vec<f64> {
    (0..bins)
        .map(|b| terzaghi(1.0 - (b as f64 + 0.5) / bins as f64, t))
        .collect()
}

/// Run the consolidation of `layer`.
fn consolidate(layer: Layer) -> Consolidation {
    let mut dry = built(layer, None);
    dry.prepare().expect("prepare");
    overconsolidate(&mut dry);
    let mut wet = built(layer, Some(ETA));
    wet.saturate_from(&dry).expect("saturate");
    // M from the dry packing's drained settlement under the same step, ramped in twenty
    // steps (a sudden step on the dry packing overshoots and settles 25 % further).
    let lay = dry.wall_layout().expect("walls");
    let chunk = 200;
    let before = mean_top(&mut dry, P0, 20, chunk);
    let heights = grain_heights(&dry);
    for r in 1..=20 {
        dry.load_top_wall(P0 + STEP * r as f64 / 20.0, 400)
            .expect("load");
    }
    mean_top(&mut dry, P0 + STEP, 20, chunk);
    let after = mean_top(&mut dry, P0 + STEP, 20, chunk);
    let gap = before - lay.bottom_y - lay.diameter;
    let modulus = STEP * gap / (before - after);
    let interior = STEP / interior_strain(&heights, &grain_heights(&dry));
    // k of the grains between the walls, along y.
    let w = wet.world();
    let (mut x, mut r) = (Vec::new(), Vec::new());
    for i in 0..w.len() {
        if w.kind[i] == GRAIN {
            x.push(w.pos[i]);
            r.push(w.radius[i]);
        }
    }
    let lo = x
        .iter()
        .zip(&r)
        .map(|(p, r)| p[1] - r)
        .fold(f64::INFINITY, f64::min);
    let hi = x
        .iter()
        .zip(&r)
        .map(|(p, r)| p[1] + r)
        .fold(f64::NEG_INFINITY, f64::max);
    let domain = BoxDomain {
        lo: [0.0, lo, 0.0],
        hi: [w.cell.l[0], hi, w.cell.l[2]],
    };
    // For comparison: the same grains in a box with no-flux x and z faces.
    let k_box = permeability(&x, &r, &domain, Axis::Y, ETA, 1.0)
        .expect("k")
        .k;
    // The coupling's own network (periodic in x and z, its conductance floor), the bottom
    // pores at p = 1, the drained top at 0.
    let walls = SlabWalls { lo, hi };
    let mut net = build_slab(&x, &r, domain.size(), walls, ETA)
        .expect("mesh")
        .net;
    floor_conductances(&mut net);
    let bottom_wall = (net.n_grains + BOTTOM) as u32;
    for (kind, tet) in net.kind.iter_mut().zip(&net.vertices) {
        if *kind == PoreKind::Free && tet.contains(&bottom_wall) {
            *kind = PoreKind::Inlet;
        }
    }
    let mut solver = PressureSolver::new(&net).expect("solver");
    let mut p = vec![0.0; net.pores()];
    solver.solve(&net, 1.0, 0.0, None, &mut p);
    let (q_in, q_out) = fluxes(&net, &p);
    let k = 0.5 * (q_in + q_out) * ETA * domain.size()[1] / domain.cross_section(Axis::Y);
    println!("k = {k:.4e} m² (in a box with no-flux sides, unfloored: {k_box:.4e})");
    let cv = k * modulus / ETA;
    // Drainage length: the network's box, sealed at the lowest grain bottom, drained at the
    // highest grain top (the porous piston).
    let (bottom, h) = (domain.lo[1], domain.size()[1]);
    let t_c = h * h / cv;
    let dt = wet.timestep() / DT_DIVISOR;
    wet.set_timestep(dt).expect("timestep");
    let rho_mix = 2500.0 * 0.6 + 1000.0 * 0.4;
    println!(
        "N = {}: M = {modulus:.4e} Pa, k = {k:.4e} m², c_v = {cv:.4e} m²/s, H = {h:.4e} m, H²/c_v = {t_c:.4e} s = {:.0} steps = {:.0} wave crossings",
        layer.count,
        t_c / dt,
        t_c / (h / (modulus / rho_mix).sqrt())
    );
    let (mut worst, mut worst_u, mut undrained) = (0.0f64, 0.0f64, f64::INFINITY);
    let mut t = 0.0;
    let top0 = top_y(&wet);
    let bins = 6;
    let mut measured = Vec::new();
    for tv in [0.01, 0.05, 0.2, 0.5] {
        let steps = ((tv * t_c - t) / dt).round() as u64;
        wet.load_top_wall(P0 + STEP, steps).expect("consolidate");
        t += steps as f64 * dt;
        let c = pfv(&wet);
        let p: Vec<f64> = profile(c, bottom, bottom + h, bins)
            .iter()
            .map(|p| p / STEP)
            .collect();
        let tt = cv * t / (h * h);
        let exact = series(bins, tt);
        println!("T = {tt:.3}: p/Δσ bottom → top {p:.3?}, Terzaghi {exact:.3?}");
        if tv == 0.01 {
            undrained = p[..bins / 2].iter().cloned().fold(f64::INFINITY, f64::min);
            continue;
        }
        for (a, b) in p.iter().zip(&exact) {
            worst = worst.max((a - b).abs());
        }
        let settled = (top0 - top_y(&wet)) / (before - after);
        let exact_u = terzaghi_settlement(tt);
        println!(
            "T = {tt:.3}: settlement over the dry one U = {settled:.3} (Terzaghi {exact_u:.3})"
        );
        worst_u = worst_u.max((settled - exact_u).abs());
        measured.push((tt, p));
    }
    // The c_v factor that fits the profiles best, by golden section on [0.25, 4].
    let misfit = |f: f64| -> f64 {
        measured
            .iter()
            .map(|(tt, p)| {
                let e = series(bins, f * tt);
                p.iter().zip(&e).map(|(a, b)| (a - b).powi(2)).sum::<f64>()
            })
            .sum()
    };
    let (mut a, mut b) = (0.25f64.ln(), 4.0f64.ln());
    let g = 0.5 * (5.0f64.sqrt() - 1.0);
    for _ in 0..60 {
        let (c, d) = (b - g * (b - a), a + g * (b - a));
        if misfit(c.exp()) < misfit(d.exp()) {
            b = d;
        } else {
            a = c;
        }
    }
    let fitted_cv = (0.5 * (a + b)).exp();
    println!(
        "M of the middle 60 % of the layer (the grains' displacements) = {interior:.4e} Pa = {:.2} M; the profiles' c_v = {:.2} × k M_middle/η",
        interior / modulus,
        fitted_cv * modulus / interior
    );
    Consolidation {
        settlement: worst_u,
        profile: worst,
        undrained,
        fitted_cv,
        interior_over_m: interior / modulus,
    }
}

/// 800 grains, H ≈ 18 d, overconsolidated and rested dry, then saturated (η = 0.1 Pa·s) and
/// loaded by a step of 0.2 P0: about 34000 steps and 43 wave crossings per H²/c_v. Measured
/// on 2026-12-25 (six depths, bottom to top):
/// - the fluid takes the step: p/Δσ = 1.011, 1.011, 1.009 in the lower half at T = 0.01;
/// - the settlement follows Terzaghi's U(T): 0.277, 0.512, 0.733 against 0.252, 0.504,
///   0.764 at T = 0.05, 0.2, 0.5 (worst 0.031);
/// - the profile runs ahead of the series with M, the whole layer's modulus from the top
///   wall's settlement (bottom depth 0.963, 0.620, 0.250 against 0.996, 0.766, 0.368; worst
///   0.158 Δσ); the c_v that fits the three profiles best is 1.47 × k M/η;
/// - the grains' displacements show why: the middle 60 % of the layer is stiffer than the
///   whole (M_middle = 1.62 M), and the contacts with the bottom wall particles take a fifth
///   of the settlement (2.2 of 10.9 µm). With M_middle the profiles' c_v is 0.90 × k M/η:
///   the pressure diffuses through the bulk, at the bulk's c_v within 10 %.
///
/// Before (a 300-grain, 7-high layer at k_n = 10⁴ P0 d, loaded as prepared): the profile
/// decayed two to three times as fast as the series. That layer was loaded past its
/// preparation stress (rearranging, not elastic), and its M from the wall settlement was
/// dominated by the soft contacts with the walls (its interior strain gave an M 3.3× higher).
#[test]
fn a_loaded_saturated_packing_drains_on_terzaghis_time_scale() {
    let c = consolidate(THICK);
    println!(
        "worst |U − U_Terzaghi| = {:.3}, worst |p/Δσ − Terzaghi| = {:.3}, undrained p/Δσ = {:.3}, best-fitting c_v = {:.2} × k M/η",
        c.settlement, c.profile, c.undrained, c.fitted_cv
    );
    assert!(
        (c.undrained - 1.0).abs() < 0.05,
        "undrained response p/Δσ = {}",
        c.undrained
    );
    assert!(
        c.settlement < SETTLEMENT_TOLERANCE,
        "worst |U − U_Terzaghi| = {}",
        c.settlement
    );
    assert!(
        c.profile < PROFILE_TOLERANCE,
        "worst |p/Δσ − Terzaghi| = {}",
        c.profile
    );
    // The pressure diffuses through the layer's bulk: at the middle's c_v within 25 %.
    let bulk = c.fitted_cv / c.interior_over_m;
    assert!(
        (0.75..1.25).contains(&bulk),
        "the profiles' c_v is {bulk} × k M_middle/η"
    );
}

/// `saturate_from` takes only a dry packing of the same grains, contacts and cell: a scene
/// that differs is refused with one line naming the table.
#[test]
fn saturating_refuses_another_packing() {
    // The one-line refusal of saturating `dry` into a fresh wet scene of `layer`.
    let refusal = |layer: Layer, dry: &Simulation| -> String {
        let e = built(layer, Some(ETA))
            .saturate_from(dry)
            .expect_err("refused")
            .to_string();
        assert!(!e.contains('\n'), "{e}");
        e
    };
    let mut dry = built(THIN, None);
    let e = refusal(Layer { count: 301, ..THIN }, &dry);
    assert!(e.contains("[particles]"), "{e}");
    let e = refusal(THIN, &dry);
    assert!(e.contains("no step yet"), "{e}");
    let e = refusal(THIN, &prepared_with(THIN.count, Some(ETA)));
    assert!(e.contains("already has a fluid"), "{e}");
    dry.prepare().expect("prepare");
    let mut ok = built(THIN, Some(ETA));
    ok.saturate_from(&dry).expect("the same packing");
    assert_eq!(ok.world().pos, dry.world().pos);
    assert_eq!(ok.coupling_names(), ["pfv"]);
    // The fluid's network is built at the first step.
    ok.load_top_wall(P0, 1).expect("a step");
    assert!(!pfv(&ok).pressures().is_empty());
}
