//! The inclined-plane host solver (examples/inclined_plane) embedding the laws crate's μ(I):
//! from rest it must reach the analytic Bagnold profile (GDR MiDi 2004) to within its
//! discretisation error, with the convergence orders the analysis predicts.

#[path = "../../examples/inclined_plane/solver.rs"]
#[allow(dead_code)]
mod solver;

use rheocal_laws::mu_i::Jop;
use solver::{solve_from_rest, Column, SolverOptions};

fn glass_beads() -> Jop {
    Jop::new(
        20.9f64.to_radians().tan(),
        32.76f64.to_radians().tan(),
        0.279,
    )
    .unwrap()
}

fn column(slope_deg: f64) -> Column {
    Column {
        depth: 0.02,
        diameter: 5e-4,
        grain_density: 2500.0,
        solid_fraction: 0.6,
        gravity: 9.81,
        slope: slope_deg.to_radians(),
    }
}

/// (max-norm error, relative error of the depth average) on `cells` cells.
fn errors(law: &Jop, col: &Column, cells: usize) -> (f64, f64) {
    let i_star = law.inverse(col.slope.tan());
    let closure = |i: f64| (law.eval(i), law.deriv(i));
    let sol = solve_from_rest(
        col,
        &closure,
        &SolverOptions {
            cells,
            ..Default::default()
        },
    )
    .unwrap();
    let max_err = sol
        .z
        .iter()
        .zip(&sol.u)
        .map(|(&z, &u)| (u - col.bagnold_velocity(i_star, z)).abs())
        .fold(0.0, f64::max);
    let ub = col.bagnold_mean_velocity(i_star);
    (max_err, (sol.mean_velocity() - ub).abs() / ub)
}

#[test]
fn reaches_bagnold_profile_with_expected_orders() {
    let law = glass_beads();
    let col = column(25.0);
    let i_star = law.inverse(col.slope.tan());
    let scale = col.bagnold_velocity(i_star, col.depth);
    let e: Vec<(f64, f64)> = [32, 64, 128]
        .iter()
        .map(|&n| errors(&law, &col, n))
        .collect();
    // Already close on a coarse grid: max error < 0.5 % of the surface velocity.
    assert!(
        e[0].0 < 5e-3 * scale,
        "max error {} vs surface velocity {scale}",
        e[0].0
    );
    for w in e.windows(2) {
        let p_max = (w[0].0 / w[1].0).log2();
        let p_mean = (w[0].1 / w[1].1).log2();
        // Max norm: order 1.5 from the (h − z)^½ free-surface singularity of the shear rate.
        assert!((1.4..1.75).contains(&p_max), "max-norm order {p_max}");
        // Depth average: midpoint-rule order 2.
        assert!((1.8..2.2).contains(&p_mean), "depth-average order {p_mean}");
    }
}

#[test]
fn steeper_slope_flows_faster_as_the_law_says() {
    let law = glass_beads();
    let ratio_expected = {
        let (a, b) = (column(24.0), column(27.0));
        b.bagnold_mean_velocity(law.inverse(b.slope.tan()))
            / a.bagnold_mean_velocity(law.inverse(a.slope.tan()))
    };
    let mean = |deg: f64| {
        let col = column(deg);
        let closure = |i: f64| (law.eval(i), law.deriv(i));
        solve_from_rest(
            &col,
            &closure,
            &SolverOptions {
                cells: 128,
                ..Default::default()
            },
        )
        .unwrap()
        .mean_velocity()
    };
    let ratio = mean(27.0) / mean(24.0);
    assert!(
        (ratio / ratio_expected - 1.0).abs() < 1e-3,
        "ratio {ratio} vs {ratio_expected}"
    );
}

#[test]
fn below_the_static_angle_there_is_no_steady_flow() {
    // tan θ < μs: the law has no inertial number with μ(I) = tan θ.
    let law = glass_beads();
    assert!(law.inverse(18f64.to_radians().tan()).is_nan());
}
