//! Particle snapshots (`rheocal::snapshot`) read back through a strict XML parser: two
//! spheres pressed together at rest carry the linear spring force kn·δ each; a sheared
//! packing's file holds every particle with its exact position, lab velocity and angular
//! velocity, and the force magnitudes sum to twice the contact sum and bound each particle's
//! net contact force (triangle inequality, with equality for a single contact); the
//! collection lists every snapshot with increasing strain, and a resumed series keeps the
//! snapshots up to its strain and drops the later ones.
use crate::dem_support;
use crate::snapshot_support;

use dem_support::*;
use rheocal::sim::vec3::norm2;
use rheocal::sim::*;
use rheocal::snapshot::{contact_force_magnitudes, SnapshotSeries, PARTICLES_PVD};
use snapshot_support::*;
use std::path::{Path, PathBuf};

const D: f64 = 1e-3;

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn two_pressed_spheres_carry_the_linear_spring_force() {
    let kn = 1e4;
    let p = binary_linear(kn, 0.5, 0.5, 0.5, 0.5, 0.05);
    let delta = 2e-6;
    let w = pair_world(
        D,
        10.0,
        2500.0,
        [
            [2.0 * D, 5.0 * D, 5.0 * D],
            [3.0 * D - delta, 5.0 * D, 5.0 * D],
        ],
    );
    let mut sim = Simulation::with_world(&p, w).unwrap();
    sim.sample_now().unwrap(); // the forces of this state (at rest: no damping, no slip)
    let dir = tmp("snapshot_pair");
    let mut series = SnapshotSeries::start(&dir, 1.0, 0.0, "test".into()).unwrap();
    assert!(series
        .record(sim.world(), sim.pair_list(), 0.0, 0.0)
        .unwrap());
    let v = read_vtu(&dir.join("particles_00000.vtu"));
    assert_eq!((v.points, v.cells), (2, 2));
    assert!(v.cell_types.iter().all(|&t| t == 1.0), "vertex cells");
    for i in 0..2 {
        let f = v.tuple("contact_force", i)[0];
        // Hooke: |F| = kn δ (linear spring–dashpot, velocities zero).
        assert!((f / (kn * delta) - 1.0).abs() < 1e-9, "particle {i}: {f}");
        assert_eq!(v.tuple("diameter", i)[0], D);
        assert_eq!(v.tuple("radius", i)[0], 0.5 * D);
    }
    // The cell box: one hexahedron on the edges of the periodic cell.
    let c = read_vtu(&dir.join("cell_00000.vtu"));
    assert_eq!((c.points, c.cells, c.cell_types[0]), (8, 1, 12.0));
    let top = c.positions.iter().cloned().fold(0.0, f64::max);
    assert!((top - 10.0 * D).abs() < 1e-15);
}

/// A packing sheared for `strain` (200 frictional spheres at I = 0.1).
fn sheared(strain: f64) -> Simulation {
    let p = dense_linear(200, 1e4, 1000.0, 0.1, 9);
    let mut sim = Simulation::new(&p).unwrap();
    sim.prepare().unwrap();
    sim.run_shear(strain, 0.05, &mut |_| {}).unwrap();
    sim
}

#[test]
fn a_sheared_packing_reads_back_exactly_and_its_forces_add_up() {
    let sim = sheared(0.3);
    let (w, list) = (sim.world(), sim.pair_list());
    let dir = tmp("snapshot_sheared");
    let mut series = SnapshotSeries::start(&dir, 0.1, 0.025, "test".into()).unwrap();
    assert!(series.record(w, list, 0.3, 1.5).unwrap());
    let v = read_vtu(&dir.join("particles_00003.vtu"));
    assert_eq!(v.points, w.len());
    assert_eq!(v.field["strain"], vec![0.3]);
    assert_eq!(v.field["time"], vec![1.5]);
    assert_eq!(v.field["cell_edges"], w.cell.l.to_vec());
    for i in 0..w.len() {
        // Shortest round-trip text: the very f64 of the run.
        assert_eq!(
            v.tuple("velocity", i),
            &w.lab_velocity(i)[..],
            "particle {i}"
        );
        assert_eq!(v.tuple("peculiar_velocity", i), &w.vel[i][..]);
        assert_eq!(v.tuple("angular_velocity", i), &w.omega[i][..]);
        assert_eq!(&v.positions[3 * i..3 * i + 3], &w.pos[i][..]);
        assert_eq!(v.tuple("id", i)[0], w.id[i] as f64);
        assert_eq!(v.tuple("kind", i)[0], 0.0);
    }
    // Streaming: the lab velocity is the peculiar one plus γ̇ y in x.
    let rate = v.field["shear_rate"][0];
    assert_eq!(rate, sim.world().shear_rate);
    for i in 0..w.len() {
        let (lab, pec, y) = (
            v.tuple("velocity", i),
            v.tuple("peculiar_velocity", i),
            v.positions[3 * i + 1],
        );
        assert_eq!(lab[0], pec[0] + rate * y);
    }
    // Σ_i Σ|F| = 2 Σ_c |F_c|, and |Σ_c F_c| ≤ Σ_c |F_c| for each particle (equal for one).
    let contacts: Vec<_> = (0..list.len())
        .map(|p| list.slot(p))
        .filter(|s| s.touching)
        .collect();
    assert!(
        contacts.len() > w.len(),
        "a dense packing: {}",
        contacts.len()
    );
    let pair_sum: f64 = contacts.iter().map(|s| norm2(s.force).sqrt()).sum();
    let f: Vec<f64> = (0..w.len())
        .map(|i| v.tuple("contact_force", i)[0])
        .collect();
    let particle_sum: f64 = f.iter().sum();
    assert!(
        (particle_sum / (2.0 * pair_sum) - 1.0).abs() < 1e-12,
        "{particle_sum} vs 2 × {pair_sum}"
    );
    let mut count = vec![0usize; w.len()];
    for s in &contacts {
        count[s.i as usize] += 1;
        count[s.j as usize] += 1;
    }
    let mut singles = 0;
    for i in 0..w.len() {
        let net = norm2(sim.loads().force[i]).sqrt();
        assert!(
            net <= f[i] * (1.0 + 1e-12) + 1e-300,
            "particle {i}: {net} > {}",
            f[i]
        );
        if count[i] == 1 {
            singles += 1;
            assert!(
                (net / f[i] - 1.0).abs() < 1e-12,
                "particle {i}: {net} vs {}",
                f[i]
            );
        }
        if count[i] == 0 {
            assert_eq!(f[i], 0.0);
        }
    }
    eprintln!(
        "{} contacts, {singles} particles with a single contact",
        contacts.len()
    );
    // The library's sum is the file's.
    let mut again = Vec::new();
    contact_force_magnitudes(list, w.len(), &mut again);
    assert_eq!(again, f);
}

#[test]
fn the_collection_lists_every_snapshot_and_a_resumed_series_drops_the_later_ones() {
    let mut sim = sheared(0.0);
    let dir = tmp("snapshot_series");
    let mut series = SnapshotSeries::start(&dir, 0.1, 0.025, "test".into()).unwrap();
    let mut strains = Vec::new();
    // Samples every 0.05: snapshots at 0, 0.1, 0.2, ... (one per two samples).
    sim.run_shear(0.5, 0.05, &mut |_| {}).unwrap();
    for k in 0..=10 {
        let s = 0.05 * k as f64;
        if series.record(sim.world(), sim.pair_list(), s, s).unwrap() {
            strains.push(s);
        }
    }
    assert_eq!(strains.len(), 6, "{strains:?}");
    let pvd = read_pvd(&dir.join(PARTICLES_PVD));
    assert_eq!(pvd.len(), 6);
    for (k, (t, file)) in pvd.iter().enumerate() {
        assert_eq!(*t, strains[k]);
        assert_eq!(file, &format!("particles_{k:05}.vtu"));
        assert_eq!(read_vtu(&dir.join(file)).field["strain"], vec![*t]);
    }
    assert!(pvd.windows(2).all(|p| p[0].0 < p[1].0));
    // Resumed at strain 0.25: snapshots 0..=2 kept, 3..=5 removed, 3 due next at 0.3.
    let mut resumed = SnapshotSeries::resume(&dir, 0.1, 0.025, "test".into(), 0.25).unwrap();
    assert_eq!(resumed.written().len(), 3);
    assert!(!dir.join("particles_00003.vtu").exists());
    assert!(!dir.join("cell_00005.vtu").exists());
    assert_eq!(read_pvd(&dir.join(PARTICLES_PVD)).len(), 3);
    assert!(!resumed.due(0.25) && resumed.due(0.3));
    assert!(resumed
        .record(sim.world(), sim.pair_list(), 0.3, 0.3)
        .unwrap());
    let pvd = read_pvd(&dir.join(PARTICLES_PVD));
    assert_eq!(
        pvd.iter().map(|e| e.0).collect::<Vec<_>>(),
        vec![0.0, 0.1, 0.2, 0.3]
    );
    // A fresh series in the same folder starts over.
    SnapshotSeries::start(&dir, 0.1, 0.025, "test".into()).unwrap();
    assert!(!dir.join("particles_00000.vtu").exists());
    assert!(read_pvd(&dir.join(PARTICLES_PVD)).is_empty());
}
