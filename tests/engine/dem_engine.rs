//! Engine properties that are not physics laws but must hold exactly: bit-identical results
//! for 1 and 2 threads, contact history carried through re-sorts and rebuilds, refused
//! parameters, blow-up detection, and packings that save and load.
use crate::dem_support;
use dem_support::*;
use rheocal::sim::*;

fn sheared(threads: usize) -> Simulation {
    let mut p = dense_linear(400, 1e4, 1000.0, 0.1, 4);
    p.run.threads = threads;
    let mut sim = Simulation::new(&p).unwrap();
    sim.prepare().unwrap();
    sim
}

#[test]
fn one_and_two_threads_give_bit_identical_trajectories() {
    let mut runs = Vec::new();
    for threads in [1, 2] {
        let mut sim = sheared(threads);
        let mut mu = Vec::new();
        sim.run_shear(0.3, 0.05, &mut |s| mu.push(s.friction().to_bits()))
            .unwrap();
        let w = sim.world();
        let state: Vec<u64> = w
            .pos
            .iter()
            .chain(w.vel.iter())
            .chain(w.omega.iter())
            .flatten()
            .map(|x| x.to_bits())
            .collect();
        runs.push((state, mu, w.cell.l.map(f64::to_bits), w.id.clone()));
    }
    assert!(
        runs[0].0 == runs[1].0,
        "states differ between 1 and 2 threads"
    );
    assert_eq!(runs[0].1, runs[1].1);
    assert_eq!(runs[0].2, runs[1].2);
    assert_eq!(runs[0].3, runs[1].3);
}

/// Tangential histories keyed by global ids, oriented from the smaller id to the larger.
fn histories(sim: &Simulation) -> Vec<((u32, u32), [u64; 3])> {
    let w = sim.world();
    let list = sim.pair_list();
    let mut h: Vec<((u32, u32), [u64; 3])> = (0..list.len())
        .map(|p| list.slot(p))
        .filter(|s| s.xi != [0.0; 3])
        .map(|s| {
            let (a, b) = (w.id[s.i as usize], w.id[s.j as usize]);
            let xi = if a < b { s.xi } else { s.xi.map(|x| -x) };
            ((a.min(b), a.max(b)), xi.map(f64::to_bits))
        })
        .collect();
    h.sort();
    h
}

#[test]
fn contact_history_survives_a_resort_and_a_rebuild_bit_for_bit() {
    let mut sim = sheared(1);
    sim.run_shear(0.2, 0.2, &mut |_| {}).unwrap();
    let before = histories(&sim);
    assert!(
        before.len() > 100,
        "only {} contacts carry history",
        before.len()
    );
    let order_before = sim.world().id.clone();
    sim.resort_now().unwrap();
    let after = histories(&sim);
    assert_ne!(
        order_before,
        sim.world().id,
        "the re-sort must change the particle order"
    );
    assert_eq!(before, after);
}

/// Force and torque on each particle by global id, from the pair slots.
fn loads_by_id(sim: &Simulation) -> Vec<([f64; 3], [f64; 3])> {
    let w = sim.world();
    let mut v = vec![([0.0; 3], [0.0; 3]); w.len()];
    for k in 0..w.len() {
        v[w.id[k] as usize] = rheocal::sim::integrate::gather(sim.pair_list(), w.radius[k], k);
    }
    v
}

/// Force and torque on each particle by global id, from the kernel's totals (what the
/// integrator reads).
fn kernel_loads_by_id(sim: &Simulation) -> Vec<([f64; 3], [f64; 3])> {
    let (w, loads) = (sim.world(), sim.loads());
    let mut v = vec![([0.0; 3], [0.0; 3]); w.len()];
    for k in 0..w.len() {
        v[w.id[k] as usize] = (loads.force[k], loads.torque[k]);
    }
    v
}

/// Largest |component| of the forces and of the torques.
fn load_scales(l: &[([f64; 3], [f64; 3])]) -> (f64, f64) {
    let max = |f: &dyn Fn(&([f64; 3], [f64; 3])) -> [f64; 3]| {
        l.iter()
            .flat_map(|x| f(x).map(f64::abs))
            .fold(0.0, f64::max)
    };
    (max(&|x| x.0), max(&|x| x.1))
}

/// Every force and torque of `b` equals that of `a` to 1e-12 of the largest one.
fn assert_same_loads(a: &[([f64; 3], [f64; 3])], b: &[([f64; 3], [f64; 3])]) {
    let (fs, ts) = load_scales(a);
    assert!(fs > 0.0 && ts > 0.0, "contact forces and torques expected");
    for ((f0, t0), (f1, t1)) in a.iter().zip(b) {
        for c in 0..3 {
            assert!((f0[c] - f1[c]).abs() < 1e-12 * fs, "{f0:?} vs {f1:?}");
            assert!((t0[c] - t1[c]).abs() < 1e-12 * ts, "{t0:?} vs {t1:?}");
        }
    }
}

#[test]
fn kernel_totals_equal_the_sums_over_the_pair_slots_with_and_without_rolling_on_any_threads() {
    // The kernel sums each particle's loads itself (first-member pairs, then the deferred
    // reactions); the slots keep every pair's force, so the two must agree to round-off,
    // rolling torques included, also after a re-sort renames the particles. Three threads
    // cut the targets into blocks that do not line up with the reaction lists' target groups
    // (each block must still find every list that reaches it).
    for (rolling, threads) in [(0.0, 1), (0.1, 1), (0.0, 3), (0.1, 3)] {
        let mut p = dense_linear(400, 1e4, 1000.0, 0.1, 4);
        p.contact.rolling_friction = rolling;
        p.run.threads = threads;
        let mut sim = Simulation::new(&p).unwrap();
        sim.prepare().unwrap();
        sim.run_shear(0.05, 0.05, &mut |_| {}).unwrap();
        assert_same_loads(&loads_by_id(&sim), &kernel_loads_by_id(&sim));
        sim.resort_now().unwrap();
        assert_same_loads(&loads_by_id(&sim), &kernel_loads_by_id(&sim));
    }
}

#[test]
fn resorting_keeps_every_force_and_torque() {
    // A re-sort renames particles and rebuilds the list; forces and torques on each particle
    // (by global id) must not change beyond the round-off of a new summation order.
    let mut sim = sheared(1);
    sim.run_shear(0.1, 0.1, &mut |_| {}).unwrap();
    let before = loads_by_id(&sim);
    sim.resort_now().unwrap();
    assert_same_loads(&before, &loads_by_id(&sim));
}

#[test]
fn too_large_timestep_fraction_is_refused_naming_the_key() {
    let mut p = dense_linear(100, 1e4, 1000.0, 0.1, 1);
    p.run.timestep_fraction = 0.25;
    match Simulation::new(&p) {
        Err(SimError::BadParams(m)) => assert!(m.contains("run.timestep_fraction"), "{m}"),
        other => panic!("expected BadParams, got {:?}", other.map(|_| ())),
    }
    p.run.timestep_fraction = 0.2;
    assert!(Simulation::new(&p).is_ok());
}

#[test]
fn bad_parameters_name_their_scene_key() {
    let base = dense_linear(100, 1e4, 1000.0, 0.1, 1);
    let cases: Vec<(&str, Box<dyn Fn(&mut SimParams)>)> = vec![
        (
            "contact.restitution",
            Box::new(|p| p.contact.restitution = 0.0),
        ),
        ("contact.friction", Box::new(|p| p.contact.friction = -1.0)),
        (
            "particles.polydispersity",
            Box::new(|p| p.particles.polydispersity = 1.5),
        ),
        (
            "control.pressure",
            Box::new(|p| p.control.target = Target::Pressure(-1.0)),
        ),
        (
            "contact.normal_stiffness",
            Box::new(|p| {
                p.contact.model = ElasticModel::Linear {
                    kn: 0.0,
                    tangential_ratio: 0.5,
                    tangential_damping_ratio: 0.5,
                }
            }),
        ),
        (
            "control.pressure_gain",
            Box::new(|p| p.control.pressure_gain = 0.0),
        ),
    ];
    for (key, mutate) in cases {
        let mut p = base.clone();
        mutate(&mut p);
        match Simulation::new(&p) {
            Err(SimError::BadParams(m)) => assert!(m.contains(key), "{key}: {m}"),
            other => panic!("{key}: expected BadParams, got {:?}", other.map(|_| ())),
        }
    }
}

#[test]
fn too_soft_contacts_blow_up_with_a_named_particle_and_cause() {
    // κ = kn/(P d) = 2: overlaps of order d/κ — far beyond any valid soft-sphere regime.
    let p = dense_linear(200, 2.0, 1000.0, 0.1, 1);
    let mut sim = Simulation::new(&p).unwrap();
    match sim.prepare() {
        Err(SimError::BlowUp { what, particle, .. }) => {
            assert!(what.contains("overlap") && particle < 200, "{what}");
        }
        other => panic!("expected BlowUp, got {other:?}"),
    }
}

#[test]
fn a_saved_packing_loads_back_identically() {
    let mut sim = sheared(1);
    let dir = std::env::temp_dir().join(format!("rheocal-packing-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("packing.json");
    sim.save_packing(&path).unwrap();
    let phi = sim.world().solid_fraction();
    let mut other = Simulation::new(&dense_linear(400, 1e4, 1000.0, 0.1, 99)).unwrap();
    other.load_packing(&path).unwrap();
    assert!((other.world().solid_fraction() / phi - 1.0).abs() < 1e-14);
    assert!((other.timestep() / sim.timestep() - 1.0).abs() < 1e-14);
    let p_loaded = other.sample_now().unwrap().stress()[1][1];
    let p_saved = sim.sample_now().unwrap().stress_contact[1][1];
    // At rest the loaded packing carries the same contact stress (no kinetic part, same overlaps).
    assert!(
        (p_loaded / p_saved - 1.0).abs() < 0.05,
        "σyy {p_loaded} vs {p_saved}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
