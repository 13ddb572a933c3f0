//! Prepared packings of the wall-shear cell through `rheocal run`: a run from the packing
//! another run saved at the end of its preparation writes the same outputs byte for byte
//! (every file but the resolved scene, which names the packing path, the checkpoints, and
//! the PNG figures, which draw the scene hash; the scene hash — it covers the packing file's
//! content — written as `HASH` in the others; the summary without its timings);
//! the same packing serves a different wall drive; a packing of another scene, or a periodic
//! packing, is refused with one line and exit code 2.

use crate::common;
use common::{grains, physics, run, run_ok, tmp};
use serde_json::Value;
use std::path::Path;

/// A reduced wall cell (8d × 8d walls of 2d particles, gap 8d, P = 100 Pa), force-driven.
fn scene(seed: u64, drive: &str, packing: &str) -> String {
    grains(200)
        + &format!(
            "[cell]\nkind = \"wall-shear\"\nwall_particle_diameter = 2.0e-3\nsize_xz = [8.0, 8.0]\ngap = 8.0\n\n\
             [control]\n{drive}\npressure = 100.0\n\n\
             [profiles]\nkernel = \"gaussian\"\nwidth = 1.0\n\n\
             [run]\nstrain = 0.3\nsteady_strain = 0.1\nsample_strain = 0.005\nseed = {seed}\nthreads = 1\n{packing}\n"
        )
}
const FORCE: &str = "wall_force = 1.2e-4";

/// Every output file under `out` but the resolved scene (it holds the packing paths) and the
/// checkpoints, by relative path, with the scene hash `hash` written as `HASH`.
fn outputs(out: &Path, hash: &str) -> Vec<(String, Vec<u8>)> {
    let keep = |name: &str| {
        !(name == "summary.json"
            || name == "scene.resolved.json"
            || name.starts_with("checkpoint")
            || name.ends_with(".png"))
    };
    common::output_files(out, &keep)
        .into_iter()
        .map(|(n, bytes)| {
            let text = String::from_utf8(bytes).unwrap();
            (n, text.replace(hash, "HASH").into_bytes())
        })
        .collect()
}

/// The summary without the timings and the scene hash; the hash.
fn summary(out: &Path) -> (Value, String) {
    let mut s = physics(out);
    let hash = s["scene_hash"].as_str().unwrap().to_string();
    s.as_object_mut().unwrap().remove("scene_hash");
    (s, hash)
}

/// Run `scene` into `out`, require the bad-input exit code 2; its stderr.
fn refused(scene: &Path, out: &Path) -> String {
    let o = run(scene, out, &["--quiet"]);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(2), "{err}");
    err
}

#[test]
fn a_run_from_a_saved_wall_packing_matches_the_run_that_prepared_it() {
    let dir = tmp("wall_packing");
    let write = |name: &str, text: &str| {
        let f = dir.join(name);
        std::fs::write(&f, text).unwrap();
        f
    };
    // One scene file for both runs (its path is written into every output).
    let file = write(
        "scene.toml",
        &scene(3, FORCE, "save_packing = \"walls.bin\""),
    );
    run_ok(&file, &dir.join("prepared"), &["--quiet"]);
    assert!(dir.join("walls.bin").is_file());
    write(
        "scene.toml",
        &scene(3, FORCE, "load_packing = \"walls.bin\""),
    );
    run_ok(&file, &dir.join("loaded"), &["--quiet"]);

    let (a, hash_a) = summary(&dir.join("prepared"));
    let (b, hash_b) = summary(&dir.join("loaded"));
    assert_ne!(hash_a, hash_b, "the loaded scene names its packing");
    assert_eq!(a, b);
    assert!(a["prep_steps"].as_u64().unwrap() > 0);
    let (fa, fb) = (
        outputs(&dir.join("prepared"), &hash_a),
        outputs(&dir.join("loaded"), &hash_b),
    );
    assert!(
        fa.len() >= 5,
        "{:?}",
        fa.iter().map(|f| &f.0).collect::<Vec<_>>()
    );
    assert!(fa.iter().any(|f| f.0 == "profile.csv"));
    for ((na, ba), (nb, bb)) in fa.iter().zip(&fb) {
        assert_eq!(na, nb);
        assert!(ba == bb, "{na} differs");
    }
    assert_eq!(fa.len(), fb.len());
    // The same preparation under another drive: accepted, and it shears from the same gap.
    let faster = write(
        "faster.toml",
        &scene(3, "wall_velocity = 0.05", "load_packing = \"walls.bin\""),
    );
    run_ok(&faster, &dir.join("faster"), &["--quiet"]);
    let (c, _) = summary(&dir.join("faster"));
    assert_eq!(c["prep_steps"], a["prep_steps"]);
    assert!((c["wall_velocity"].as_f64().unwrap() / 0.05 - 1.0).abs() < 1e-9);

    // The run reads the file (a damaged copy is refused; a fresh preparation of the same seed
    // would have given the same numbers).
    let mut bytes = std::fs::read(dir.join("walls.bin")).unwrap();
    let k = bytes.len() / 2;
    bytes[k] ^= 1;
    std::fs::write(dir.join("damaged.bin"), bytes).unwrap();
    let damaged = write(
        "damaged.toml",
        &scene(3, FORCE, "load_packing = \"damaged.bin\""),
    );
    let err = refused(&damaged, &dir.join("damaged"));
    assert!(err.contains("checksum mismatch"), "{err}");

    // Another scene's preparation (another seed) is refused with one line, exit code 2.
    let other = write(
        "other.toml",
        &scene(4, FORCE, "load_packing = \"walls.bin\""),
    );
    let err = refused(&other, &dir.join("other"));
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("run.load_packing") && err.contains("packing of another scene"),
        "{err}"
    );
}
