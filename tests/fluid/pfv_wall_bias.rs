//! The known bias of PFV in a sheared wall cell (`scene::pfv::SHEARED_WALL_CELL_BIAS`): the
//! pore mesh's x and z faces are no-flux walls while the cell is periodic, so the grains
//! streaming through them press on them. This measures it on
//! `examples/scenes/wall_shear_pfv.toml` (P = 100 Pa): the fluid-volume-mean pore pressure of
//! the top half in 8 slabs along x, after 150, 300, …, 900 shear steps. Measured 2026-12-25:
//! −27.0 Pa in the upstream slab, +13.4 Pa in the downstream one after 900 steps. `#[ignore]`d
//! (it documents a defect; run with `-- --ignored pressure_along_the_flow --nocapture`); it
//! asserts the gradient, so it fails once the mesh is made periodic in x and z.

use rheocal::scene::parse;
use rheocal::sim::engine::simulation::Simulation;
use rheocal::sim::fluid::pfv::coupling::PfvCoupling;
use std::path::Path;

#[test]
#[ignore]
fn the_sheared_wall_cell_has_a_spurious_pressure_along_the_flow() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes/wall_shear_pfv.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let s = parse(&text, "wall_shear_pfv.toml", Path::new(".")).expect("scene");
    let mut sim = Simulation::new(s.params()).expect("simulation");
    sim.prepare().expect("prepare");
    let lx = sim.world().cell.l[0];
    let bins = 8;
    let mut last = vec![0.0; bins];
    for round in 0..6 {
        sim.shear_speed(150).expect("shear");
        let c = sim
            .coupling("pfv")
            .and_then(|c| c.as_any())
            .and_then(|a| a.downcast_ref::<PfvCoupling>())
            .expect("the pfv coupling");
        let d = c.domain().expect("a mesh");
        let (mut pv, mut vv) = (vec![0.0; bins], vec![0.0; bins]);
        for ((p, v), x) in c
            .pressures()
            .iter()
            .zip(c.pore_volumes())
            .zip(c.pore_centres())
        {
            if *v > 0.0 && x[1] >= 0.5 * (d.lo[1] + d.hi[1]) {
                let b = ((x[0] / lx) * bins as f64).clamp(0.0, bins as f64 - 1.0) as usize;
                pv[b] += p * v;
                vv[b] += v;
            }
        }
        last = pv.iter().zip(&vv).map(|(a, b)| a / b).collect();
        println!(
            "after {} steps: top-half p by x slab (Pa): {last:.2?}",
            150 * (round + 1)
        );
    }
    // The top moves along +x: the upstream slab sucks, the downstream one is pressurised.
    assert!(
        last[bins - 1] - last[0] > 10.0,
        "no spurious gradient along the flow: {last:?}"
    );
}
