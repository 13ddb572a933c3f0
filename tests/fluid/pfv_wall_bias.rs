//! No spurious pressure along the flow in the sheared PFV wall cell: the wall cell is
//! periodic in x and z, and so is its pore mesh (`pfv::periodic_network::build_slab`). With
//! the box mesh it had before (no-flux x and z faces) the grains streaming through those
//! faces pressed on them: on `examples/scenes/wall_shear_pfv.toml` (P = 100 Pa) the top
//! half's pore pressure ran from −27.0 Pa in the upstream x slab to +13.4 Pa in the
//! downstream one after 900 shear steps (measured 2026-12-25, the warning
//! `SHEARED_WALL_CELL_BIAS` of session 14).
//!
//! This runs the same scene and bins the fluid-volume-mean pore pressure of the top half in 8
//! slabs along x (pore centres wrapped into the cell) after 150, 300, …, 900 shear steps; in
//! each round it fits p = a + b (x/Lx − ½) to the slabs (the box mesh's bias is such a
//! sawtooth, b ≈ +40 Pa) and asserts that the rounds' mean slope is within three times the
//! rounds' scatter of it from zero (the scatter itself, not over √rounds: the rounds are 150
//! steps apart and correlated), and that the scatter is small enough for the old bias to stand
//! out. Measured 2026-12-25 on the periodic mesh: slopes −0.25, 1.28, 0.34, 0.80, 2.31,
//! 2.08 Pa, mean 1.09 Pa, scatter 0.99 Pa (3 s).

use rheocal::scene::parse;
use rheocal::sim::engine::simulation::Simulation;
use std::path::Path;

/// The slope b of p = a + b (x/Lx − ½) by least squares over slabs at centres x/Lx.
fn slope(p: &[f64]) -> f64 {
    let n = p.len() as f64;
    let s: Vec<f64> = (0..p.len()).map(|b| (b as f64 + 0.5) / n - 0.5).collect();
    let mean = p.iter().sum::<f64>() / n;
    let sxy: f64 = s.iter().zip(p).map(|(s, p)| s * (p - mean)).sum();
    let sxx: f64 = s.iter().map(|s| s * s).sum();
    sxy / sxx
}

#[test]
fn the_sheared_wall_cell_has_no_pressure_trend_along_the_flow() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes/wall_shear_pfv.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let s = parse(&text, "wall_shear_pfv.toml", Path::new(".")).expect("scene");
    let mut sim = Simulation::new(s.params()).expect("simulation");
    sim.prepare().expect("prepare");
    let lx = sim.world().cell.l[0];
    let bins = 8;
    let rounds = 6;
    let mut slopes = Vec::new();
    for round in 0..rounds {
        sim.shear_speed(150).expect("shear");
        let c = crate::pfv_consolidation::pfv(&sim);
        let d = c.domain().expect("a mesh");
        let (mut pv, mut vv) = (vec![0.0; bins], vec![0.0; bins]);
        for ((p, v), x) in c
            .pressures()
            .iter()
            .zip(c.pore_volumes())
            .zip(c.pore_centres())
        {
            if *v > 0.0 && x[1] >= 0.5 * (d.lo[1] + d.hi[1]) {
                let u = x[0] / lx - (x[0] / lx).floor();
                let b = ((u * bins as f64) as usize).min(bins - 1);
                pv[b] += p * v;
                vv[b] += v;
            }
        }
        let slabs: Vec<f64> = pv.iter().zip(&vv).map(|(a, b)| a / b).collect();
        let b = slope(&slabs);
        println!(
            "after {} steps: top-half p by x slab (Pa): {slabs:.2?}, slope {b:.2} Pa",
            150 * (round + 1)
        );
        slopes.push(b);
    }
    let n = slopes.len() as f64;
    let mean = slopes.iter().sum::<f64>() / n;
    let var = slopes.iter().map(|b| (b - mean).powi(2)).sum::<f64>() / (n - 1.0);
    let scatter = var.sqrt();
    println!("mean slope {mean:.2} Pa, scatter {scatter:.2} Pa (box mesh: ≈ +40 Pa)");
    assert!(
        mean.abs() <= 3.0 * scatter,
        "a pressure trend along the flow: {mean:.2} Pa, scatter {scatter:.2} Pa"
    );
    // The box mesh's sawtooth (+40 Pa across the cell) would be over ten scatters out.
    assert!(
        scatter < 4.0,
        "too noisy to see a trend: scatter {scatter:.2} Pa"
    );
}
