//! Particle snapshots through `rheocal run` (`[output] snapshot_strain`): a periodic run writes
//! one VTU per snapshot strain and collections listing them with increasing strain; the
//! snapshot taken at the last checkpoint holds the checkpoint's particles exactly; a run
//! resumed from that checkpoint writes the later snapshots and the collections again, byte
//! for byte as the uninterrupted run did (stale later files removed); a wall-shear run flags
//! its wall particles; a scene without `[output]` writes no snapshot.
use crate::common;
use crate::snapshot_support;

use common::{example_scene, run_ok as run, summary, tmp};
use rheocal::sim::checkpoint::Checkpoint;
use snapshot_support::*;
use std::path::Path;

/// `examples/scenes/shear_linear.toml` cut down to 300 spheres at I = 0.1 for 0.8 of strain:
/// checkpoints every 0.2 (the last at 0.6), snapshots every 0.2 (at 0, 0.2, 0.4, 0.6 with that
/// checkpoint, and 0.8 at the end).
fn scene_text() -> String {
    let text = example_scene("shear_linear.toml")
        .replace("count = 2000", "count = 300")
        .replace("inertial_number = 0.01 ", "inertial_number = 0.1 ")
        .replace("strain = 20.0", "strain = 0.8")
        .replace("steady_strain = \"auto\"", "steady_strain = 0.2")
        .replace("seed = 1", "seed = 5\ncheckpoint_strain = 0.2\nthreads = 1");
    format!("{text}\n[output]\nsnapshot_strain = 0.2\n")
}
const SNAPSHOTS: usize = 5;

/// Name and bytes of every file in `dir` (folders left out), sorted by name.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .filter(|e| e.as_ref().unwrap().path().is_file())
        .map(|e| {
            let e = e.unwrap();
            let name = e.file_name().to_string_lossy().into_owned();
            (name, std::fs::read(e.path()).unwrap())
        })
        .collect();
    v.sort();
    v
}

/// Check the collection `pvd` in `dir`: `n` files of `points` points, strains increasing
/// and equal to each file's own; returns the entries.
fn check_collection(dir: &Path, pvd: &str, n: usize, points: usize) -> Vec<(f64, String)> {
    let entries = read_pvd(&dir.join(pvd));
    assert_eq!(entries.len(), n, "{entries:?}");
    assert!(entries.windows(2).all(|e| e[0].0 < e[1].0), "{entries:?}");
    for (strain, file) in &entries {
        let v = read_vtu(&dir.join(file));
        assert_eq!(v.points, points, "{file}");
        assert_eq!(v.field["strain"], vec![*strain], "{file}");
    }
    entries
}

#[test]
fn a_periodic_run_writes_its_snapshots_and_a_resumed_run_writes_the_same_ones() {
    let dir = tmp("cli_snapshots_periodic");
    let scene = dir.join("scene.toml");
    std::fs::write(&scene, scene_text()).unwrap();
    let whole = dir.join("whole");
    run(&scene, &whole, &["--quiet"]);
    let snaps = whole.join("snapshots");
    let entries = check_collection(&snaps, "particles.pvd", SNAPSHOTS, 300);
    check_collection(&snaps, "cell.pvd", SNAPSHOTS, 8);
    for (k, (strain, _)) in entries.iter().enumerate() {
        // Each at the sample nearest k·0.2 (samples every 0.01 of strain).
        assert!((strain - 0.2 * k as f64).abs() < 0.006, "{k}: {strain}");
    }

    // The snapshot at 0.6 and the last checkpoint hold the same particles.
    let hash = summary(&whole)["scene_hash"].as_str().unwrap().to_string();
    // The CLI's checkpoints carry Option<WallRecord>; a periodic run's is None, which
    // decodes as Option<()>.
    let ck = Checkpoint::<Option<()>>::load(&whole.join("checkpoint.bin"), &hash).unwrap();
    let w = ck.state.world();
    let at = read_vtu(&snaps.join(&entries[3].1));
    assert_eq!(at.field["strain"][0], ck.samples.last().unwrap().strain);
    for i in 0..w.len() {
        assert_eq!(
            at.tuple("velocity", i),
            &w.lab_velocity(i)[..],
            "particle {i}"
        );
        assert_eq!(at.tuple("angular_velocity", i), &w.omega[i][..]);
        assert_eq!(&at.positions[3 * i..3 * i + 3], &w.pos[i][..]);
        assert_eq!(at.tuple("id", i)[0], w.id[i] as f64);
    }
    let f: Vec<f64> = (0..w.len())
        .map(|i| at.tuple("contact_force", i)[0])
        .collect();
    assert!(f.iter().all(|&x| x >= 0.0) && f.iter().sum::<f64>() > 0.0);

    // Cut after that checkpoint: the last snapshot and the collections lost, a stale file
    // of a later index left behind. The resumed run mends all of it.
    let cut = dir.join("cut");
    std::fs::create_dir_all(cut.join("snapshots")).unwrap();
    for (name, bytes) in files(&whole) {
        if name != "summary.json" {
            std::fs::write(cut.join(&name), bytes).unwrap();
        }
    }
    for (name, bytes) in files(&snaps) {
        let later = name.ends_with("00004.vtu") || name.ends_with(".pvd");
        if !later {
            std::fs::write(cut.join("snapshots").join(&name), bytes).unwrap();
        }
    }
    std::fs::write(cut.join("snapshots/particles_00009.vtu"), "stale").unwrap();
    let o = run(&scene, &cut, &["--resume"]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("resuming"));
    assert!(files(&cut.join("snapshots")) == files(&snaps));
}

#[test]
fn wall_particles_are_flagged_and_a_scene_without_output_writes_no_snapshot() {
    let dir = tmp("cli_snapshots_walls");
    let text = example_scene("wall_shear.toml")
        .replace("strain = 6.0", "strain = 0.5")
        .replace("steady_strain = 2.0", "steady_strain = 0.2")
        .replace("sample_strain = 0.05", "sample_strain = 0.01");
    let plain = dir.join("plain.toml");
    std::fs::write(&plain, &text).unwrap();
    run(&plain, &dir.join("plain"), &["--quiet"]);
    assert!(!dir.join("plain/snapshots").exists());

    let scene = dir.join("scene.toml");
    std::fs::write(
        &scene,
        format!("{text}\n[output]\nsnapshot_strain = 0.25\n"),
    )
    .unwrap();
    let out = dir.join("out");
    run(&scene, &out, &["--quiet"]);
    let s = summary(&out);
    let n = s["particles"].as_u64().unwrap() as usize;
    let per_wall = s["wall_particles"].as_u64().unwrap() as usize;
    let snaps = out.join("snapshots");
    let entries = check_collection(&snaps, "particles.pvd", 3, n);
    let v = read_vtu(&snaps.join(&entries[2].1));
    let count = |k: f64| (0..n).filter(|&i| v.tuple("kind", i)[0] == k).count();
    assert_eq!((count(1.0), count(2.0)), (per_wall, per_wall));
    assert_eq!(count(0.0), n - 2 * per_wall);
    // The top wall moves at the imposed 0.1 m/s, the bottom wall rests.
    for i in 0..n {
        let vx = v.tuple("velocity", i)[0];
        match v.tuple("kind", i)[0] as u8 {
            1 => assert_eq!(vx, 0.0),
            2 => assert!((vx - 0.1).abs() < 1e-12, "{vx}"),
            _ => {}
        }
    }
    // The box spans the wall centre planes.
    let c = read_vtu(&snaps.join("cell_00002.vtu"));
    let y: Vec<f64> = c.positions.chunks(3).map(|p| p[1]).collect();
    let wall_y = |k: f64| {
        (0..n)
            .find(|&i| v.tuple("kind", i)[0] == k)
            .map(|i| v.positions[3 * i + 1])
            .unwrap()
    };
    let (lo, hi) = y
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
    assert_eq!((lo, hi), (wall_y(1.0), wall_y(2.0)));
}
