//! The PFV pore network of the periodic (Lees–Edwards) cell (`pfv::periodic_network`,
//! `pfv::periodic_flow`) on fixed random packings: the sum rules of the tetrahedra and the
//! pore volumes, four neighbours per pore, invariance under a translation of every grain,
//! the same under a Lees–Edwards offset; and the flow under a mean pressure gradient — flux
//! conservation, linearity, isotropy, the box permeability of the same packing and
//! Kozeny–Carman, the force balance. Packings from `sim::state::box_packing` (seeded):
//! `periodic_packing` (no overlap by the minimum image at offset 0), and for the comparison
//! with the box network `box_packing` (non-overlapping across the periodic faces too,
//! whatever the offset, since every grain keeps its radius from each face).

use rheocal::sim::fluid::pfv::domain::{Axis, BoxDomain};
use rheocal::sim::fluid::pfv::periodic_flow::periodic_permeability;
use rheocal::sim::fluid::pfv::periodic_network::{build_periodic, Lattice, PeriodicNetwork};
use rheocal::sim::fluid::pfv::permeability::permeability;
use rheocal::sim::state::box_packing::{box_packing, periodic_packing};

const ETA: f64 = 1.0e-3;
const EDGE: f64 = 0.01;

/// `n` grains of mean diameter ≈ 1 mm ±20 %, φ ≈ 0.55, in a periodic cube of 10 mm (for
/// 1000 grains).
fn packing(n: usize, seed: u64) -> (Vec<[f64; 3]>, Vec<f64>) {
    let edge = EDGE * (n as f64 / 1000.0).cbrt();
    periodic_packing(n, 0.55, 0.2, [edge; 3], seed)
}

fn lattice(x: &[[f64; 3]], offset_fraction: f64) -> Lattice {
    let n = x.len();
    let edge = EDGE * (n as f64 / 1000.0).cbrt();
    Lattice {
        l: [edge; 3],
        offset: offset_fraction * edge,
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(a.abs())
}

fn solid(r: &[f64]) -> f64 {
    r.iter()
        .map(|r| 4.0 / 3.0 * std::f64::consts::PI * r * r * r)
        .sum()
}

/// The tetrahedra tile the cell once, the pores fill it around the grains, every pore has
/// four neighbours that list it back across the same face with the opposite image.
fn check_sum_rules(pn: &PeriodicNetwork, r: &[f64], lat: &Lattice) {
    check_tiling(pn, r, lat.volume(), "");
}

/// The sum rules and neighbours of a periodic network over a period of volume `v`, m³
/// (`note` printed with the counts).
pub(crate) fn check_tiling(pn: &PeriodicNetwork, r: &[f64], v: f64, note: &str) {
    let tets: f64 = pn.tet_volume.iter().sum();
    let fluid: f64 = pn.net.fluid_volume.iter().sum();
    eprintln!(
        "pores {}, throats {}, mesh vertices {} for {} grains, ghost layer {:.2} d, {note}\
         Σ V_tet/V − 1 = {:.1e}, Σ V_f/(V − V_s) − 1 = {:.1e}",
        pn.pores(),
        pn.net.throats.len(),
        pn.mesh_vertices,
        r.len(),
        pn.ghost_layer_diameters,
        tets / v - 1.0,
        fluid / (v - solid(r)) - 1.0
    );
    assert_eq!(pn.hidden, 0);
    assert!(rel(tets, v) < 1e-12, "Σ V_tet {tets} vs V {v}");
    assert!(rel(fluid, v - solid(r)) < 1e-9, "Σ V_f {fluid}");
    for (a, nb) in pn.neighbour.iter().enumerate() {
        for (b, i) in nb {
            let back = pn.neighbour[*b as usize]
                .iter()
                .any(|(c, j)| *c as usize == a && *j == [-i[0], -i[1], -i[2]]);
            assert!(back, "pore {b} does not list pore {a} back");
        }
    }
}

#[test]
fn periodic_pores_tile_the_cell_around_the_grains_with_four_neighbours_each() {
    let (x, r) = packing(500, 11);
    let lat = lattice(&x, 0.0);
    let pn = build_periodic(&x, &r, lat, ETA).expect("periodic mesh");
    check_sum_rules(&pn, &r, &lat);
    // Each pore has its four faces, all with a pore across.
    assert_eq!(pn.net.facets, 4 * pn.pores());
}

#[test]
fn under_a_lees_edwards_offset_the_sum_rules_still_hold() {
    // A box packing: non-overlapping across the y faces whatever the offset.
    let edge = EDGE * 0.5f64.cbrt();
    let (x, r) = box_packing(500, 0.55, 0.2, [0.0; 3], [edge; 3], 12);
    for f in [0.37, 0.5, 0.93] {
        let lat = lattice(&x, f);
        let pn = build_periodic(&x, &r, lat, ETA).expect("periodic mesh");
        check_sum_rules(&pn, &r, &lat);
    }
}

/// `x` moved by `d` and wrapped back into the cell (Lees–Edwards: through a y face x shifts by
/// ∓δ).
fn translated(x: &[[f64; 3]], d: [f64; 3], lat: &Lattice) -> Vec<[f64; 3]> {
    x.iter()
        .map(|p| {
            let mut q = [p[0] + d[0], p[1] + d[1], p[2] + d[2]];
            let j = (q[1] / lat.l[1]).floor();
            q[1] -= j * lat.l[1];
            q[0] -= j * lat.offset;
            q[0] -= (q[0] / lat.l[0]).floor() * lat.l[0];
            q[2] -= (q[2] / lat.l[2]).floor() * lat.l[2];
            q
        })
        .collect()
}

fn sorted(mut v: Vec<f64>) -> Vec<f64> {
    v.sort_by(f64::total_cmp);
    v
}

#[test]
fn translating_every_grain_gives_the_same_network_up_to_relabelling() {
    let edge = EDGE * 0.4f64.cbrt();
    let (x, r) = box_packing(400, 0.55, 0.2, [0.0; 3], [edge; 3], 13);
    for f in [0.0, 0.41] {
        let lat = lattice(&x, f);
        let a = build_periodic(&x, &r, lat, ETA).expect("mesh");
        let d = [0.3183 * lat.l[0], 0.5477 * lat.l[1], 0.7071 * lat.l[2]];
        let b = build_periodic(&translated(&x, d, &lat), &r, lat, ETA).expect("mesh");
        same_up_to_relabelling(&a, &b);
    }
}

/// Two networks with the same pore and throat counts, fluid volumes and conductances as sets.
pub(crate) fn same_up_to_relabelling(a: &PeriodicNetwork, b: &PeriodicNetwork) {
    assert_eq!(a.pores(), b.pores());
    assert_eq!(a.net.throats.len(), b.net.throats.len());
    let va = sorted(a.net.fluid_volume.clone());
    let vb = sorted(b.net.fluid_volume.clone());
    let vmax = va.iter().cloned().fold(0.0, f64::max);
    for (p, q) in va.iter().zip(&vb) {
        assert!((p - q).abs() <= 1e-9 * vmax, "{p} vs {q}");
    }
    let ka = sorted(a.net.throats.iter().map(|t| t.k).collect());
    let kb = sorted(b.net.throats.iter().map(|t| t.k).collect());
    for (p, q) in ka.iter().zip(&kb) {
        assert!(rel(*p, *q) < 1e-6, "{p} vs {q}");
    }
}

#[test]
fn periodic_darcy_flow_conserves_mass_is_linear_isotropic_and_near_the_box_k() {
    let (x, r) = packing(1000, 4);
    let lat = lattice(&x, 0.0);
    let g0 = 1.0e5; // Pa/m
    let mut ks = Vec::new();
    for a in 0..3 {
        let mut g = [0.0; 3];
        g[a] = g0;
        let s = periodic_permeability(&x, &r, lat, ETA, g).expect("solve");
        // Mass: every pore's throat fluxes sum to zero (the pinned one too).
        let mut net_out = vec![0.0; s.net.pores()];
        let mut q = Vec::new();
        rheocal::sim::fluid::pfv::periodic_flow::throat_flux(&s.net, &lat, g, &s.pressure, &mut q);
        for (t, q) in s.net.net.throats.iter().zip(&q) {
            net_out[t.a as usize] += q;
            net_out[t.b as usize] -= q;
        }
        let qmax = q.iter().map(|q| q.abs()).fold(0.0, f64::max);
        let worst = net_out.iter().map(|q| q.abs()).fold(0.0, f64::max);
        // Round-off: the solve stops at a componentwise backward error of a few ulps
        // (`solve::BACKWARD_ERROR_TOLERANCE`), so a pore's imbalance is bounded by ulps of its
        // largest K·|p| term, not of the largest flux (measured 1.1e-10 of it on 2026-12-25).
        assert!(worst < 1e-9 * qmax, "pore imbalance {worst:e} of {qmax:e}");
        // The flux is along G, against it.
        for b in (0..3).filter(|&b| b != a) {
            assert!(s.flux[b].abs() < 0.05 * s.flux[a].abs(), "{:?}", s.flux);
        }
        // The fluid pushes the grains along −G with the whole gradient: Σ f = −G V (drag on
        // the grains plus their buoyancy, no wall to take a share).
        let fsum: f64 = s.grain_force.iter().map(|f| f[a]).sum();
        eprintln!(
            "axis {a}: k = {:.4e} m², Σ f / (−G V) = {:.6}",
            s.k,
            fsum / (-g0 * lat.volume())
        );
        assert!(rel(fsum, -g0 * lat.volume()) < 1e-6, "Σ f {fsum}");
        if a == 0 {
            // Linearity: doubling G doubles every pressure and force, k unchanged.
            let s2 = periodic_permeability(&x, &r, lat, ETA, [2.0 * g0, 0.0, 0.0]).unwrap();
            assert!(rel(s2.k, s.k) < 1e-10);
            let pmax = s.pressure.iter().map(|p| p.abs()).fold(0.0, f64::max);
            for (p, p2) in s.pressure.iter().zip(&s2.pressure) {
                assert!((p2 - 2.0 * p).abs() < 1e-9 * pmax);
            }
        }
        ks.push(s.k);
    }
    let mean = ks.iter().sum::<f64>() / 3.0;
    let (s3, s2) = r
        .iter()
        .fold((0.0, 0.0), |(a, b), r| (a + r * r * r, b + r * r));
    let (d, phi) = (2.0 * s3 / s2, solid(&r) / lat.volume());
    let kc = d * d * (1.0 - phi).powi(3) / (180.0 * phi * phi);
    eprintln!(
        "periodic packing: k = {:.4e} {:.4e} {:.4e} m² (x y z), mean {mean:.4e}; \
         k_KC = {kc:.4e}, k/k_KC = {:.3}; φ = {phi:.4}",
        ks[0],
        ks[1],
        ks[2],
        mean / kc,
    );
    for k in &ks {
        assert!(rel(*k, mean) < 0.05, "k {k} vs mean {mean}");
    }
    assert!(mean / kc > 0.5 && mean / kc < 2.0, "k/k_KC = {}", mean / kc);
}

#[test]
fn a_box_packing_made_periodic_is_more_permeable_than_in_its_box() {
    // The same grains (a box packing) in their box and as a periodic cell: along x the box's
    // inlet and outlet faces and its four no-flux walls, against no face at all. The box
    // packing keeps every centre a radius from each face, so the periodic cell has a loose
    // slab at each face: the slabs along the flow are channels, k rises above the box's.
    let domain = BoxDomain {
        lo: [0.0; 3],
        hi: [EDGE; 3],
    };
    let (x, r) = box_packing(1000, 0.55, 0.2, domain.lo, domain.hi, 4);
    let lat = Lattice {
        l: domain.hi,
        offset: 0.0,
    };
    let boxed = permeability(&x, &r, &domain, Axis::X, ETA, 1000.0).expect("box k");
    let per = periodic_permeability(&x, &r, lat, ETA, [1.0e5, 0.0, 0.0]).expect("periodic k");
    let kc = boxed.kozeny_carman();
    eprintln!(
        "box packing: box k_x = {:.4e} m², periodic k_x = {:.4e} m², periodic/box = {:.3}, \
         box/KC = {:.3}, periodic/KC = {:.3}",
        boxed.k,
        per.k,
        per.k / boxed.k,
        boxed.k / kc,
        per.k / kc
    );
    assert!(per.k > boxed.k && per.k < 4.0 * boxed.k);
}

/// The prepared packing of `examples/scenes/NAME`, sheared for `steps` steps at the scene's
/// rate.
fn sheared_example(name: &str, steps: u64) -> rheocal::sim::engine::simulation::Simulation {
    use rheocal::sim::engine::simulation::Simulation;
    let text = crate::common::example_scene(name);
    let s = rheocal::scene::parse(&text, name, std::path::Path::new(".")).expect("scene");
    let mut sim = Simulation::new(s.params()).expect("simulation");
    sim.prepare().expect("prepare");
    sim.world_mut().shear_rate = s.params().control.shear_rate;
    sim.run_steps(steps).expect("steps");
    sim
}

#[test]
fn the_a_priori_damping_bound_covers_the_measured_rate() {
    // Δt is set before the packing exists from DAMPING_OVER_DRAG × the Kozeny–Carman drag
    // rate at random close packing; the mesh of the prepared, sheared packing measures the
    // fluid forces' true largest damping rate, which must stay below it.
    use rheocal::sim::fluid::pfv::periodic_coupling::PeriodicPfvCoupling;
    use rheocal::sim::step::coupling::Coupling;
    let sim = sheared_example("shear_suspension_pfv.toml", 20);
    assert!(sim.coupling_names().contains(&"pfv"));
    let c = sim
        .coupling("pfv")
        .and_then(|c| c.as_any())
        .and_then(|a| a.downcast_ref::<PeriodicPfvCoupling>())
        .expect("the periodic pfv coupling");
    let (measured, bound) = (c.damping_rate(), c.explicit_rate(sim.world()));
    eprintln!(
        "damping rate measured {measured:.4e} 1/s, a-priori {bound:.4e} 1/s (ratio {:.2}), \
         φ = {:.4}, ghost layer {:.2} d, {} pores, Δt = {:.4e} s",
        bound / measured,
        sim.world().solid_fraction(),
        c.ghost_layer_diameters(),
        c.pores(),
        sim.timestep()
    );
    assert!(measured > 0.0 && measured < bound);
    assert!(2.0 / measured > sim.timestep());
    // The fluid carries no mean pressure and no net force.
    assert!(
        c.mean_pressure().abs() < 1e-9 * c.pressures().iter().map(|p| p.abs()).fold(0.0, f64::max)
    );
}
