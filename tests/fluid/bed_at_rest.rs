//! A rained bed at rest below U_mf (issue 20): seed 001's material (800 grains over 6 d ×
//! 6 d, a bed about 17 d high, air, Gidaspow drag, cells of 2 d) under a constant inflow U = 1 m/s (about half of
//! U_mf ≈ 2.05 m/s) holds, from the top of the column down to every cell face inside the
//! bed, the pressure drop of Ergun (1952) integrated over its own measured φ(y):
//! Δp(y) = Σ_{cells above y} [150 φ² η U/(ε³ d²) + 1.75 φ ρ_f U²/(ε³ d)] Δy. And the run is
//! the same to the bit on 1 and 2 threads (the column's per-grain passes run in parallel).

use rheocal::sim::base::bed_params::Inflow;
use rheocal::sim::presets::{seed001_air, seed001_bed};
use rheocal::sim::Simulation;

const D: f64 = 5e-3;
const U: f64 = 1.0;

fn bed_at_rest(threads: usize) -> Simulation {
    let mut air = seed001_air(0.0, 1.0);
    air.inflow = Inflow {
        initial: U,
        rate: 0.0,
        max: U,
    };
    let mut params = seed001_bed(800, 6.0, [0.0, -9.81, 0.0], Some(air), 0.1);
    params.run.threads = threads;
    let mut sim = Simulation::new(&params).unwrap();
    sim.prepare().unwrap();
    sim.run_bed(0.1, 0.01, &mut |_, _| {}).unwrap();
    sim
}

#[test]
fn a_bed_below_u_mf_holds_the_ergun_profile_of_its_own_voidage() {
    let sim = bed_at_rest(1);
    let c = sim.column().expect("the column");
    let (f, dy, n) = (&c.fluid, c.grid.dy, c.grid.cells);
    let (eta, rho) = (1.8e-5, 1.204);
    // Ergun's gradient at each cell's φ, Pa/m.
    let ergun: Vec<f64> = c
        .voidage
        .phi
        .iter()
        .map(|&phi| {
            let eps = 1.0 - phi;
            150.0 * phi * phi * eta * U / (eps.powi(3) * D * D)
                + 1.75 * phi * rho * U * U / (eps.powi(3) * D)
        })
        .collect();
    // Locally: each bulk cell's drag gradient −(∂p/∂y − ρ_f g_y) is Ergun's at its φ (a cell
    // whose neighbours are in the bulk too: the grains' voidage, interpolated over two
    // cells, is then its own).
    let bulk = |k: usize| c.voidage.phi[k] > 0.5;
    let mut checked = 0;
    for k in 1..n - 1 {
        let measured = -(f.dpdy[k] - f.rho[k] * -9.81);
        let rel = measured / ergun[k] - 1.0;
        if bulk(k - 1) && bulk(k) && bulk(k + 1) {
            eprintln!(
                "cell {k}: φ {:.3}, −∂p/∂y {measured:.1} Pa/m, Ergun {:.1} Pa/m ({:+.2} %)",
                c.voidage.phi[k],
                ergun[k],
                100.0 * rel
            );
            assert!(
                rel.abs() < 0.03,
                "cell {k}: {measured} vs Ergun {}",
                ergun[k]
            );
            checked += 1;
        }
    }
    assert!(checked >= 5, "only {checked} cells inside the bed");
    // Integrated: the whole bed's Δp is Ergun's over its φ(y), top cells included.
    let expected: f64 = ergun.iter().sum::<f64>() * dy;
    let dp = c.pressure_drop();
    eprintln!("bed: Δp {dp:.2} Pa, Ergun over φ(y) {expected:.2} Pa");
    assert!((dp / expected - 1.0).abs() < 0.03, "Δp {dp} vs {expected}");
    // At rest: the grains' mean speed is far below the interstitial U/ε.
    let w = sim.world();
    let v2: f64 = (0..w.len())
        .filter(|&i| w.is_grain(i))
        .map(|i| w.vel[i].iter().map(|v| v * v).sum::<f64>())
        .sum::<f64>()
        / 800.0;
    assert!(v2.sqrt() < 1e-2 * U, "grains move at {} m/s", v2.sqrt());
}

#[test]
fn a_fluidised_step_is_the_same_on_one_and_two_threads() {
    let (a, b) = (bed_at_rest(1), bed_at_rest(2));
    assert_eq!(a.world().pos, b.world().pos);
    assert_eq!(a.world().vel, b.world().vel);
    let (ca, cb) = (a.column().unwrap(), b.column().unwrap());
    assert_eq!(ca.fluid.p_face, cb.fluid.p_face);
}
