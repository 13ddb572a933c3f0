//! `rheocal chart` end to end on a tiny dry scene (150 grains, I = 0.1, 4 strains, about a
//! second a run): the ladder κ = 1e2, 1e3, 1e4 of contact.stiffness_ratio. Softer grains
//! overlap more (δ/d ~ 1/κ), so φ reads high and μ low at small κ: the error of both must
//! shrink towards the κ = 1e4 reference as κ rises — each step up the ladder smaller, or
//! larger by less than the two rungs' combined error bar, and the softest rung more than two
//! error bars off in φ (a real difference, not a lucky point). Shards split the points and
//! the last one draws the chart; a second chart reuses every run; a misspelt knob is the
//! scene's own unknown-key error (exit 2).

use crate::common;
use common::{bin, tmp};
use std::collections::HashMap;
use std::path::Path;

const SCENE: &str = r#"
[particles]
count = 150
diameter = 1.0e-3
polydispersity = 0.1
density = 2500.0
[contact]
model = "linear"
stiffness_ratio = 1.0e4
restitution = 0.5
friction = 0.5
[control]
pressure = 1000.0
inertial_number = 0.1
[run]
strain = 4.0
steady_strain = 1.0
seed = 3
"#;

fn chart(scene: &Path, out: &Path, extra: &[&str]) -> (Option<i32>, String, String) {
    let o = bin()
        .args([
            "chart",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--quiet",
        ])
        .args(extra)
        .output()
        .unwrap();
    common::outcome(o)
}

fn rows(out: &Path) -> Vec<HashMap<String, String>> {
    let mut r = csv::Reader::from_path(out.join("chart.csv")).unwrap();
    let header: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
    r.records()
        .map(|rec| {
            header
                .iter()
                .cloned()
                .zip(rec.unwrap().iter().map(String::from))
                .collect()
        })
        .collect()
}

fn f(row: &HashMap<String, String>, k: &str) -> f64 {
    row[k]
        .parse()
        .unwrap_or_else(|_| panic!("{k} = {:?}", row[k]))
}

const KNOB: &str = "contact.stiffness_ratio=1e2,1e3,1e4";

#[test]
fn stiffness_ladder_error_shrinks_towards_the_rigid_reference() {
    let dir = tmp("cli_chart");
    let scene = dir.join("tiny.toml");
    std::fs::write(&scene, SCENE).unwrap();
    let out = dir.join("out");
    // Shard 1/2 runs points 1 and 3 and cannot draw yet; shard 2/2 runs point 2 and draws.
    let (code, stdout, stderr) = chart(&scene, &out, &["--knob", KNOB, "--shard", "1/2"]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stdout.contains("1 of 3 points are not run yet"), "{stdout}");
    let (code, stdout, stderr) = chart(&scene, &out, &["--knob", KNOB, "--shard", "2/2"]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stdout.contains("ran 1 of 3 points"), "{stdout}");
    for f in ["chart.csv", "chart.svg", "chart.png", "conclusions.txt"] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let rows = rows(&out);
    assert_eq!(rows.len(), 3);
    assert_eq!(rows[2]["reference"], "true", "κ = 1e4 is the most faithful");
    for q in ["mu", "phi"] {
        // Rising fidelity: rows 0 (κ = 1e2), 1 (1e3); the reference's error is 0.
        let (e0, b0) = (
            f(&rows[0], &format!("{q}_rel_error")),
            f(&rows[0], &format!("{q}_rel_error_bar")),
        );
        let (e1, b1) = (
            f(&rows[1], &format!("{q}_rel_error")),
            f(&rows[1], &format!("{q}_rel_error_bar")),
        );
        assert!(
            e1 - e0 <= b0.hypot(b1),
            "{q}: the error grows from κ = 1e2 ({e0} ± {b0}) to 1e3 ({e1} ± {b1})"
        );
        assert!(
            e1 <= e0,
            "{q}: κ = 1e3 ({e1}) is further off than κ = 1e2 ({e0})"
        );
        assert_eq!(f(&rows[2], &format!("{q}_rel_error")), 0.0);
        assert!(f(&rows[2], "cost_s") > 0.0);
    }
    // Soft grains pack denser: φ at κ = 1e2 is high, by more than two error bars.
    assert!(f(&rows[0], "phi") > f(&rows[2], "phi"));
    assert!(f(&rows[0], "phi_error_bars") > 2.0, "{:?}", rows[0]);
    assert!(
        stdout.contains("the error of φ shrinks towards the reference as fidelity rises"),
        "{stdout}"
    );
    // The words say the reference and give each rung its verdict in error bars.
    assert!(
        stdout.contains("stiffness_ratio = 1e4: the reference"),
        "{stdout}"
    );
    assert!(stdout.contains("error bars"), "{stdout}");
    // A second chart with a new figure reruns nothing.
    let (code, stdout, stderr) = chart(&scene, &out, &["--knob", KNOB, "--figure", "coordination"]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stdout.contains("ran 0 of 3 points"), "{stdout}");
    assert!(rows_have(&out, "coordination_rel_error"));
    // Bad input: the scene's own unknown-key line; an unknown figure; exit 2 each.
    let (code, _, stderr) = chart(&scene, &out, &["--knob", "contact.stifness_ratio=1e3"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains("unknown key") && stderr.contains("did you mean contact.stiffness_ratio"),
        "{stderr}"
    );
    let (code, _, stderr) = chart(&scene, &out, &["--knob", KNOB, "--figure", "nonsense"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("--figure nonsense"), "{stderr}");
    let (code, _, stderr) = chart(&scene, &out, &["--knob", "contact.friction=0.3,0.5"]);
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("--reference contact.friction=v"),
        "{stderr}"
    );
}

fn rows_have(out: &Path, column: &str) -> bool {
    rows(out).iter().all(|r| r.contains_key(column))
}
