//! Seed 000's start-up check in the periodic cell: the transient pore pressure of the
//! dilatancy a start-up drives — negative for a dense packing that dilates, positive for a
//! loose one that contracts. A cell drained at its mean has p̄ = 0 by construction, so the
//! start-ups run sealed (`[pfv] drainage = "none"`, a compressible fluid K_f = 1e4 P): the
//! cell is a point of an undrained layer, the barostat holds the total σyy = P, and the
//! volume change the dilatancy asks for compresses or stretches the fluid.
//!
//! `examples/scenes/shear_suspension_pfv.toml` with 100 grains at Iv = 0.1 over strain 0.06.
//! The dense start is the prepared packing (φ = 0.582, the steady state at Iv = 0.1 is
//! φ ≈ 0.45); the loose one the same packing dilated affinely to φ = 0.40, below it.

use crate::common::{example_scene, num, run_text, summary, tmp};
use std::path::Path;

const P: f64 = 100.0;
const KF: f64 = 1.0e6;

/// The example, 100 grains, over strain 0.06 sampled every 0.001; `pfv_extra` appended to
/// `[pfv]`, `run_extra` to `[run]`.
fn scene(pfv_extra: &str, run_extra: &str) -> String {
    let s = example_scene("shear_suspension_pfv.toml")
        .replace("count = 300", "count = 100")
        .replace(
            "strain = 1.0\nsteady_strain = 0.5",
            "strain = 0.06\nsteady_strain = 0.03",
        )
        .replace("sample_strain = 0.02", "sample_strain = 0.001")
        .replace("seed = 1\n", &format!("seed = 1\n{run_extra}"))
        .replace("[pfv]\n", &format!("[pfv]\n{pfv_extra}"));
    assert!(s.contains("count = 100") && s.contains("strain = 0.06"));
    s
}

const SEALED: &str = "drainage = \"none\"\nfluid_bulk_modulus = 1.0e6\n";

/// (strain, P, P_fluid, φ) of each row of a run's timeseries.csv.
fn series(out: &Path) -> Vec<[f64; 4]> {
    let text = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |k: &str| head.iter().position(|h| *h == k).unwrap();
    let (s, p, pf, phi) = (col("strain"), col("P"), col("P_fluid"), col("phi"));
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|c| c.parse().unwrap()).collect();
            [v[s], v[p], v[pf], v[phi]]
        })
        .collect()
}

/// The prepared packing of the example, dilated affinely to solid fraction `phi`, as a
/// packing file in `dir`.
fn loose_packing(dir: &Path, phi: f64) -> String {
    let out = run_text(dir, &scene("", "save_packing = \"dense.json\"\n"), &[]);
    assert!(out.exists());
    let path = dir.join("dense.json");
    let mut p: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let cell: Vec<f64> = p["cell"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_f64().unwrap())
        .collect();
    let solid: f64 = p["diameters"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| std::f64::consts::PI * d.as_f64().unwrap().powi(3) / 6.0)
        .sum();
    let s = (solid / (cell[0] * cell[1] * cell[2]) / phi).cbrt();
    let scaled = |v: &serde_json::Value| -> serde_json::Value {
        serde_json::Value::from(
            v.as_array()
                .unwrap()
                .iter()
                .map(|c| c.as_f64().unwrap() * s)
                .collect::<Vec<f64>>(),
        )
    };
    p["cell"] = scaled(&p["cell"]);
    p["offset"] = serde_json::Value::from(p["offset"].as_f64().unwrap() * s);
    let positions: Vec<serde_json::Value> = p["positions"]
        .as_array()
        .unwrap()
        .iter()
        .map(scaled)
        .collect();
    p["positions"] = serde_json::Value::from(positions);
    let name = "loose.json";
    std::fs::write(dir.join(name), p.to_string()).unwrap();
    name.to_string()
}

#[test]
fn a_sealed_start_up_sucks_when_dense_and_pressurises_when_loose() {
    // Dense: the dilatancy is held back by suction that grows with the strain (Reynolds
    // dilatancy hardening), and the fluid's compression accounts for it: p̄ ≈ −K_f ΔV/V_f.
    let dense = series(&run_text(
        &tmp("pfv_startup_dense"),
        &scene(SEALED, ""),
        &[],
    ));
    let (first, mid, last) = (dense[0], dense[dense.len() / 2], dense[dense.len() - 1]);
    eprintln!(
        "dense: P_fluid {:.2} → {:.2} → {:.2} Pa, φ {:.6} → {:.6}",
        first[2], mid[2], last[2], first[3], last[3]
    );
    assert!(
        mid[2] < -0.2 * P && last[2] < 1.5 * mid[2],
        "growing suction: {first:?} {mid:?} {last:?}"
    );
    assert!(
        last[3] < first[3],
        "a dense packing dilates, however little"
    );
    let dilation = first[3] / last[3] - 1.0;
    let expected = first[2] - KF * dilation / (1.0 - first[3]);
    assert!(
        (last[2] / expected - 1.0).abs() < 0.1,
        "P_fluid {:.2} against the fluid's compression {expected:.2}",
        last[2]
    );
    for r in &dense[5..] {
        assert!((r[1] / P - 1.0).abs() < 0.03, "total σyy held at P: {r:?}");
    }

    // Loose: the contracting packing puts its load on the fluid — liquefied, p̄ ≈ P.
    let dir = tmp("pfv_startup_loose");
    let packing = loose_packing(&dir, 0.40);
    let loose_dir = dir.join("run");
    let loose = series(&run_text(
        &loose_dir,
        &scene(SEALED, &format!("load_packing = \"../{packing}\"\n")),
        &[],
    ));
    eprintln!(
        "loose: P_fluid {:.2} → {:.2} Pa at φ {:.4}",
        loose[0][2],
        loose[loose.len() - 1][2],
        loose[0][3]
    );
    assert!((loose[0][3] - 0.40).abs() < 1e-3);
    for r in &loose[5..] {
        assert!(r[2] > 0.9 * P, "the fluid carries the load: {r:?}");
    }

    // Drained at the mean, the same dense start carries only the uneven pressures' small
    // stresslet.
    let drained = summary(&run_text(&tmp("pfv_startup_drained"), &scene("", ""), &[]));
    assert!(num(&drained, "P_fluid").abs() < 0.1 * P, "{drained:#}");
}
