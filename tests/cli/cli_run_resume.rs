//! `rheocal run --resume` through the binary (issue 8): a run on two threads killed with
//! SIGKILL after its first checkpoint and resumed on one thread writes a summary (every number
//! but the wall-clock timings), a time series, plots and — for a wall-shear cell — profiles
//! bit-identical to the uninterrupted one-thread run's, for a dry periodic, a wall-shear, a
//! lubricated and a PFV scene; a truncated, bit-flipped, wrong-version, other-scene or missing
//! checkpoint is refused with one line and exit code 2, and the files in the folder are left
//! as they were; a damaged newest checkpoint falls back to the previous one (one warning
//! line), and a run that blows up keeps its last good checkpoint.

use crate::common;
use common::{bin, grains, ok, physics, tmp};
use serde_json::Value;
use std::path::Path;
use std::process::{Output, Stdio};
use std::time::{Duration, Instant};

/// A dense periodic shear at imposed pressure, checkpointed every 0.1 of strain 2.
fn scene() -> String {
    grains(300)
        + "[control]\ninertial_number = 0.1\npressure = 1000.0\n\
           [run]\nstrain = 2.0\nsteady_strain = 0.5\ncheckpoint_strain = 0.1\nseed = 5\n"
}

/// Longest wait for the first checkpoint of the killed run.
const CHECKPOINT_WAIT: Duration = Duration::from_secs(300);

/// `rheocal run SCENE --out OUT --threads THREADS EXTRA...`.
fn run(scene: &Path, out: &Path, threads: &str, extra: &[&str]) -> Output {
    let mut args = vec!["--threads", threads];
    args.extend_from_slice(extra);
    common::run(scene, out, &args)
}

/// Every output file under `out` that does not depend on the machine (all but summary.json,
/// compared without its timings; scene.resolved.json, which holds the thread count; and
/// the checkpoints, which hold the wall clock), by path relative to `out`, with its bytes.
fn outputs(out: &Path) -> Vec<(String, Vec<u8>)> {
    common::output_files(out, &|name| {
        !(name == "summary.json" || name == "scene.resolved.json" || name.starts_with("checkpoint"))
    })
}

/// Run `text` uninterrupted on one thread; run it again on two threads, SIGKILL that run
/// once its first checkpoint is on disk, resume it on one thread; every output must match
/// the uninterrupted run's bit for bit (`expected` files among them). Returns the summary.
fn killed_and_resumed(name: &str, text: &str, expected: &[&str]) -> Value {
    let dir = tmp(name);
    let scene = dir.join("scene.toml");
    std::fs::write(&scene, text).unwrap();
    let whole = dir.join("whole");
    ok(&run(&scene, &whole, "1", &["--quiet"]));

    let cut = dir.join("cut");
    let mut child = bin()
        .args([
            "run",
            scene.to_str().unwrap(),
            "--out",
            cut.to_str().unwrap(),
        ])
        .args(["--threads", "2", "--quiet"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let t = Instant::now();
    while !cut.join("checkpoint.bin").is_file() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before its first checkpoint"
        );
        assert!(
            t.elapsed() < CHECKPOINT_WAIT,
            "no checkpoint after {CHECKPOINT_WAIT:?}"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap(); // SIGKILL on Unix
    child.wait().unwrap();
    assert!(
        !cut.join("summary.json").exists(),
        "the kill came too late: the run had finished"
    );
    let resumed = run(&scene, &cut, "1", &["--resume"]);
    ok(&resumed);
    let stderr = String::from_utf8_lossy(&resumed.stderr);
    assert!(stderr.contains("resuming"), "{stderr}");
    assert_eq!(physics(&cut), physics(&whole));
    let (a, b) = (outputs(&cut), outputs(&whole));
    let names: Vec<&str> = b.iter().map(|(n, _)| n.as_str()).collect();
    for e in expected {
        assert!(names.contains(e), "{name}: no {e} among {names:?}");
    }
    assert_eq!(
        a.iter().map(|(n, _)| n).collect::<Vec<_>>(),
        b.iter().map(|(n, _)| n).collect::<Vec<_>>()
    );
    for ((n, x), (_, y)) in a.iter().zip(&b) {
        assert!(x == y, "{name}: {n} differs after the resume");
    }
    physics(&whole)
}

#[test]
fn a_run_killed_after_a_checkpoint_and_resumed_matches_the_uninterrupted_run_bit_for_bit() {
    let s = killed_and_resumed("cli_run_resume_kill", &scene(), &["timeseries.csv"]);
    // 2.0 / 0.01 samples; the summary counts every shear step, not only the resumed ones.
    assert!(s["samples"].as_u64().unwrap() > 100);
}

/// A wall-shear cell under a normal load (the top wall's height is state) with the default
/// profiles: 200 grains between walls of 2d particles, 8d × 8d. (A force-driven wall needs
/// strains of several units before its first samples are steady: too long for CI.)
fn wall_scene() -> String {
    grains(200)
        + "[cell]\nkind = \"wall-shear\"\ngap = 10.0\nwall_particle_diameter = 2.0e-3\nsize_xz = [8.0, 8.0]\n\
           [control]\nwall_velocity = 0.1\npressure = 100.0\n\
           [run]\nstrain = 1.2\nsteady_strain = 0.4\nsample_strain = 0.02\ncheckpoint_strain = 0.2\nseed = 9\n"
}

#[test]
fn a_killed_wall_shear_run_resumes_to_the_same_profiles_and_wall_figures() {
    let s = killed_and_resumed(
        "cli_run_resume_walls",
        &wall_scene(),
        &["timeseries.csv", "profile.csv", "profiles/index.csv"],
    );
    assert!(s["wall_shear_stress"].as_f64().unwrap() > 0.0);
    assert!(s["granular_flux"].as_f64().unwrap() > 0.0);
}

/// The example suspension (Maxwell normal lubrication, Frankel–Acrivos tangential force,
/// rolling and twisting) cut to 150 spheres and a strain of 0.6.
fn lubricated_scene() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/scenes/shear_suspension.toml");
    let text = std::fs::read_to_string(path).unwrap();
    let cut = text
        .replace("count = 300", "count = 150")
        .replace("strain = 4.0", "strain = 0.6")
        .replace("steady_strain = 2.0", "steady_strain = 0.2")
        .replace("sample_strain = 0.02", "sample_strain = 0.01")
        .replace("[run]\n", "[run]\ncheckpoint_strain = 0.1\n");
    for key in [
        "count = 150",
        "\nstrain = 0.6",
        "steady_strain = 0.2",
        "sample_strain = 0.01",
    ] {
        assert!(cut.contains(key), "the example scene changed: no {key:?}");
    }
    cut
}

#[test]
fn a_killed_lubricated_run_resumes_bit_for_bit() {
    let s = killed_and_resumed(
        "cli_run_resume_lub",
        &lubricated_scene(),
        &["timeseries.csv"],
    );
    assert_eq!(s["lubricated"], Value::Bool(true));
    assert!(s["tau_lub_normal"].as_f64().unwrap() != 0.0);
}

/// The PFV wall cell of `examples/scenes/wall_shear_pfv.toml` cut to a strain of 0.3 with a
/// checkpoint every 0.1: the pore mesh (rebuilt from the checkpoint's mesh-time positions),
/// the pressures and the volume change since the mesh are state.
fn pfv_scene() -> String {
    let text = common::example_scene("wall_shear_pfv.toml");
    let mut cut = text;
    for (from, to) in [
        ("strain = 2.0", "strain = 0.3"),
        ("steady_strain = 1.0", "steady_strain = 0.15"),
        (
            "sample_strain = 0.02",
            "sample_strain = 0.005\ncheckpoint_strain = 0.1",
        ),
    ] {
        assert!(cut.contains(from), "the example scene changed: no {from:?}");
        cut = cut.replace(from, to);
    }
    cut
}

#[test]
fn a_killed_pfv_run_resumes_bit_for_bit() {
    let s = killed_and_resumed("cli_run_resume_pfv", &pfv_scene(), &["timeseries.csv"]);
    assert!(s["P_fluid"].as_f64().unwrap() != 0.0, "{s:#}");
}

/// Every file of `out`, name and bytes, sorted by name.
fn snapshot(out: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v: Vec<_> = std::fs::read_dir(out)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (
                e.file_name().to_string_lossy().into_owned(),
                std::fs::read(e.path()).unwrap(),
            )
        })
        .collect();
    v.sort();
    v
}

fn refused(scene: &Path, out: &Path, what: &str) {
    let before = snapshot(out);
    let o = run(scene, out, "2", &["--resume", "--quiet"]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{what}: {stderr}");
    assert_eq!(stderr.lines().count(), 1, "{what}: {stderr}");
    assert!(stderr.starts_with("error: --resume: "), "{what}: {stderr}");
    assert!(stderr.contains(what), "expected '{what}' in: {stderr}");
    assert!(snapshot(out) == before, "{what}: the folder changed");
}

#[test]
fn damaged_or_foreign_checkpoints_are_refused_with_one_line_and_exit_code_2() {
    let dir = tmp("cli_run_resume_refused");
    let scene = dir.join("scene.toml");
    // A short run (the checkpoints of its strains 0.4 and 0.5 are kept).
    let short = short_scene();
    std::fs::write(&scene, &short).unwrap();
    let out = dir.join("out");
    ok(&run(&scene, &out, "2", &["--quiet"]));
    let ck = out.join("checkpoint.bin");
    let good = std::fs::read(&ck).unwrap();
    // Without the previous checkpoint to fall back on.
    std::fs::remove_file(out.join("checkpoint.prev.bin")).unwrap();

    let other = dir.join("other.toml");
    std::fs::write(&other, short.replace("seed = 5", "seed = 6")).unwrap();
    refused(&other, &out, "belongs to scene");

    std::fs::write(&ck, &good[..good.len() / 2]).unwrap();
    refused(&scene, &out, "truncated");
    let mut flipped = good.clone();
    let k = good.len() - 100;
    flipped[k] ^= 0x01;
    std::fs::write(&ck, &flipped).unwrap();
    refused(&scene, &out, "checksum mismatch");
    let mut version = good.clone();
    version[8] = 7;
    std::fs::write(&ck, &version).unwrap();
    refused(&scene, &out, "checkpoint format 7");
    std::fs::write(&ck, b"not a checkpoint at all").unwrap();
    refused(&scene, &out, "not a rheocal checkpoint");
    std::fs::remove_file(&ck).unwrap();
    refused(&scene, &out, "cannot read checkpoint");

    // The good bytes back: the resumed run redoes only the last stretch, same answer.
    let first = physics(&out);
    std::fs::write(&ck, &good).unwrap();
    ok(&run(&scene, &out, "1", &["--resume", "--quiet"]));
    assert_eq!(physics(&out), first);
}

/// The short scene of the refusal tests: checkpoints at strain 0.1 … 0.5 of 0.6.
fn short_scene() -> String {
    scene()
        .replace("strain = 2.0", "strain = 0.6")
        .replace("steady_strain = 0.5", "steady_strain = 0.2")
}

#[test]
fn a_damaged_newest_checkpoint_falls_back_to_the_previous_one() {
    let dir = tmp("cli_run_resume_fallback");
    let scene = dir.join("scene.toml");
    std::fs::write(&scene, short_scene()).unwrap();
    let out = dir.join("out");
    ok(&run(&scene, &out, "2", &["--quiet"]));
    let first = physics(&out);
    let (ck, prev) = (out.join("checkpoint.bin"), out.join("checkpoint.prev.bin"));
    let (newest, previous) = (std::fs::read(&ck).unwrap(), std::fs::read(&prev).unwrap());
    assert_ne!(newest, previous, "two checkpoints of different strains");

    let mut flipped = newest.clone();
    let k = flipped.len() - 100;
    flipped[k] ^= 0x01;
    std::fs::write(&ck, &flipped).unwrap();
    let o = run(&scene, &out, "1", &["--resume", "--quiet"]);
    ok(&o);
    let stderr = String::from_utf8_lossy(&o.stderr);
    let warnings: Vec<&str> = stderr.lines().filter(|l| l.contains("--resume")).collect();
    assert_eq!(warnings.len(), 1, "{stderr}");
    let w = warnings[0];
    assert!(w.starts_with("warning: --resume: checkpoint "), "{w}");
    assert!(w.contains("checksum mismatch"), "{w}");
    assert!(w.contains("continuing from the previous checkpoint"), "{w}");
    assert!(w.contains("checkpoint.prev.bin"), "{w}");
    // Resumed one checkpoint earlier, same answer; the previous one is still the good one,
    // and the damaged one was replaced by a good one (a resume now takes it silently).
    assert_eq!(physics(&out), first);
    assert_eq!(std::fs::read(&prev).unwrap(), previous);
    let o = run(&scene, &out, "1", &["--resume", "--quiet"]);
    ok(&o);
    assert!(!String::from_utf8_lossy(&o.stderr).contains("--resume"));

    // A missing newest one (a crash between the two renames) falls back too.
    std::fs::remove_file(&ck).unwrap();
    let o = run(&scene, &out, "1", &["--resume", "--quiet"]);
    ok(&o);
    assert!(String::from_utf8_lossy(&o.stderr).contains("cannot read checkpoint"));
    assert_eq!(physics(&out), first);

    // Both damaged: refused in one line naming both problems.
    std::fs::write(&ck, &newest[..newest.len() / 2]).unwrap();
    std::fs::write(&prev, b"RHEOCKPT and nothing else").unwrap();
    refused(&scene, &out, "the previous one is no better");
    refused(&scene, &out, "truncated");
    refused(
        &scene,
        &out,
        "checkpoint.prev.bin refused: not a rheocal checkpoint",
    );
}
