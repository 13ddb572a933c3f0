//! `rheocal run --resume` through the binary (issue 8): a run killed with SIGKILL after its
//! first checkpoint and resumed writes a summary and a time series bit-identical to the
//! uninterrupted run's (every number but the wall-clock timings); a truncated, bit-flipped,
//! wrong-version, other-scene or missing checkpoint is refused with one line and exit code 2,
//! and the files in the folder are left as they were.

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const SCENE: &str = r#"
[particles]
count = 300
diameter = 1.0e-3
polydispersity = 0.1
density = 2500.0
[contact]
model = "linear"
stiffness_ratio = 1.0e4
restitution = 0.5
friction = 0.5
[control]
inertial_number = 0.1
pressure = 1000.0
[run]
strain = 2.0
steady_strain = 0.5
checkpoint_strain = 0.1
seed = 5
"#;

/// Summary keys that measure the machine, not the physics.
const TIMINGS: [&str; 5] = [
    "wall_s",
    "prep_wall_s",
    "particle_steps_per_s",
    "threads",
    "scene_file",
];
/// Longest wait for the first checkpoint of the killed run.
const CHECKPOINT_WAIT: Duration = Duration::from_secs(300);

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rheocal"))
}

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(scene: &Path, out: &Path, threads: &str, extra: &[&str]) -> Output {
    bin()
        .args([
            "run",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .args(["--threads", threads])
        .args(extra)
        .output()
        .unwrap()
}

fn physics(out: &Path) -> Value {
    let mut s: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for k in TIMINGS {
        s.as_object_mut().unwrap().remove(k);
    }
    s
}

fn ok(o: &Output) {
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn a_run_killed_after_a_checkpoint_and_resumed_matches_the_uninterrupted_run_bit_for_bit() {
    let dir = tmp("cli_run_resume_kill");
    let scene = dir.join("scene.toml");
    std::fs::write(&scene, SCENE).unwrap();
    let whole = dir.join("whole");
    ok(&run(&scene, &whole, "2", &["--quiet"]));

    let cut = dir.join("cut");
    let mut child = bin()
        .args([
            "run",
            scene.to_str().unwrap(),
            "--out",
            cut.to_str().unwrap(),
        ])
        .args(["--threads", "1", "--quiet"])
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
    assert_eq!(
        std::fs::read(cut.join("timeseries.csv")).unwrap(),
        std::fs::read(whole.join("timeseries.csv")).unwrap()
    );
    // 2.0 / 0.01 samples; the summary counts every shear step, not only the resumed ones.
    assert!(physics(&cut)["samples"].as_u64().unwrap() > 100);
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
    // A short run (the checkpoint of its strain 0.1 is kept).
    let short = SCENE
        .replace("strain = 2.0", "strain = 0.6")
        .replace("steady_strain = 0.5", "steady_strain = 0.2");
    std::fs::write(&scene, &short).unwrap();
    let out = dir.join("out");
    ok(&run(&scene, &out, "2", &["--quiet"]));
    let ck = out.join("checkpoint.bin");
    let good = std::fs::read(&ck).unwrap();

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
