//! Seed 002 fig. 4.4 and 4.5, reduced (`examples/scenes/wall_shear_fig44_n*.toml`): the
//! granular flux of 225 large cohesive grains at constant wall force and fixed gap as a
//! non-cohesive lubricant of size ratio 0.05 is added at number ratio n = 0…150, and the
//! number of lubricant neighbours around each large grain.
//!
//! At a fixed gap every added fine also adds solid volume (n s³ of the large grains' volume,
//! +0.0036 in φ per 50), and at φ ≈ 0.58 the flux of this cell falls steeply with φ. So beside
//! each lubricated run two unlubricated controls run at the same total φ (the n = 0 scene with
//! its gap scaled by the grain-mass ratio, and 2e-4 d wider); a line through all n = 0 runs
//! gives the unlubricated flux at any φ and, from its residuals, the realisation noise. The
//! lubricant's own effect is the distance of a lubricated run from that line.
//!
//! About 2.5 h of one core: `cargo test --release --test walls fig44_number_ratio:: -- --ignored --nocapture`.

use crate::common;
use common::{example_scene, num, run_ok, summary, tmp};
use serde_json::Value;
use std::path::PathBuf;

const RATIOS: [u32; 5] = [50, 75, 100, 125, 150];
const GAP_LINE: &str = "gap = 4.85";

/// Run `text` as DIR/scene.toml; its summary.
fn run(name: &str, text: &str) -> (Value, PathBuf) {
    let dir = tmp(&format!("fig44/{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("scene.toml");
    std::fs::write(&scene, text).unwrap();
    let out = dir.join("out");
    run_ok(&scene, &out, &["--quiet"]);
    (summary(&out), out)
}

/// Mean and variance of the number of lubricant neighbours per large grain
/// (small_neighbours.csv: k, count, fraction).
fn neighbour_moments(out: &std::path::Path) -> (f64, f64) {
    let text = std::fs::read_to_string(out.join("small_neighbours.csv")).unwrap();
    let rows: Vec<(f64, f64)> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with('k'))
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (v[0], v[1])
        })
        .collect();
    let total: f64 = rows.iter().map(|r| r.1).sum();
    let mean = rows.iter().map(|r| r.0 * r.1).sum::<f64>() / total;
    let var = rows.iter().map(|r| (r.0 - mean).powi(2) * r.1).sum::<f64>() / total;
    (mean, var)
}

#[test]
#[ignore = "the full fig. 4.4 curve: about 2.5 h of one core"]
fn lubricant_raises_the_flux_above_a_number_ratio_at_equal_solid_fraction() {
    let base = example_scene("wall_shear_fig44_n0.toml");
    assert!(base.contains(GAP_LINE), "the n = 0 scene's gap changed");
    let (dry, _) = run("n0", &base);
    // Two workers, one core each (the scenes run on one thread): the lubricated runs, longest
    // first, and each one's equal-φ control.
    let jobs: Vec<u32> = RATIOS.iter().rev().copied().collect();
    // Per lubricated run (n, summary, neighbour mean, variance) and its two controls.
    type Row = (u32, Value, f64, f64, [Value; 2]);
    let results: Vec<Row> = std::thread::scope(|s| {
        let handles: Vec<_> = jobs
            .chunks(jobs.len().div_ceil(2))
            .map(|chunk| {
                let (base, dry) = (&base, &dry);
                s.spawn(move || {
                    let mut rows = Vec::new();
                    for &n in chunk {
                        let text = example_scene(&format!("wall_shear_fig44_n{n}.toml"));
                        let (lub, out) = run(&format!("n{n}"), &text);
                        let (mean, var) = neighbour_moments(&out);
                        // Same total φ: the gap scaled by the grain-mass ratio; a second
                        // control 2e-4 d wider is another realisation at (nearly) that φ.
                        let gap = 4.85 * num(dry, "grain_mass") / num(&lub, "grain_mass");
                        let control = |k: usize| {
                            let g = format!("gap = {:.4}", gap + 2e-4 * k as f64);
                            run(&format!("n0_at_n{n}_{k}"), &base.replace(GAP_LINE, &g)).0
                        };
                        rows.push((n, lub, mean, var, [control(0), control(1)]));
                    }
                    rows
                })
            })
            .collect();
        let mut all: Vec<_> = handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect();
        all.sort_by_key(|r| r.0);
        all
    });
    let flux = |s: &Value| (num(s, "granular_flux"), num(s, "granular_flux_err"));
    // The unlubricated flux against φ: a straight line through every n = 0 run, whose
    // residual scatter σr is the realisation-to-realisation noise (larger than the block
    // standard errors of one run).
    let dry_runs: Vec<(f64, f64)> = std::iter::once(&dry)
        .chain(results.iter().flat_map(|r| r.4.iter()))
        .map(|s| (num(s, "phi"), num(s, "granular_flux")))
        .collect();
    let m = dry_runs.len() as f64;
    let (px, py) = dry_runs
        .iter()
        .fold((0.0, 0.0), |a, p| (a.0 + p.0 / m, a.1 + p.1 / m));
    let slope = dry_runs
        .iter()
        .map(|p| (p.0 - px) * (p.1 - py))
        .sum::<f64>()
        / dry_runs.iter().map(|p| (p.0 - px).powi(2)).sum::<f64>();
    let line = |phi: f64| py + slope * (phi - px);
    let sigma_r = (dry_runs
        .iter()
        .map(|p| (p.1 - line(p.0)).powi(2))
        .sum::<f64>()
        / (m - 2.0))
        .sqrt();
    let (f0, e0) = flux(&dry);
    eprintln!(
        "n = 0 runs: f_g = {py:.3e} {slope:+.3e} (φ − {px:.4}) m³/s, scatter σr = {sigma_r:.2e}"
    );
    eprintln!("n    f_g (m^3/s)          phi     | n=0 line at that phi, z | controls | neighbours mean, variance");
    eprintln!("0    {f0:.3e} ± {e0:.1e}  {:.4}", num(&dry, "phi"));
    // The unlubricated flux falls as φ rises (the fixed-gap cell near jamming).
    assert!(slope < 0.0, "n = 0 flux rises with φ: slope {slope:e}");
    let mut last_mean = 0.0;
    for (n, lub, mean, var, controls) in &results {
        let (f, e) = flux(lub);
        let phi = num(lub, "phi");
        let z = (f - line(phi)) / (sigma_r * sigma_r + e * e).sqrt();
        eprintln!(
            "{n:<4} {f:.3e} ± {e:.1e}  {phi:.4}  | {:.3e}, {z:+.1} σ | {:.3e}, {:.3e} | {mean:.1}, {var:.0}",
            line(phi),
            flux(&controls[0]).0,
            flux(&controls[1]).0
        );
        // Fig. 4.5: the mean grows in proportion to n (seed: 11, 17, 22, 28, 35 at n = 50…150).
        assert!(
            (0.15..0.25).contains(&(mean / *n as f64)) && *mean > last_mean,
            "n = {n}: {mean} lubricant neighbours per large grain"
        );
        last_mean = *mean;
        // Fig. 4.4: too little lubricant does not lubricate; from n = 100 on the flux is
        // raised well above that of the unlubricated cell at the same solid fraction.
        if *n == 50 {
            assert!(
                z.abs() < 2.0,
                "n = 50: lubricated {f:e} ({z:.1} σ from n = 0)"
            );
        }
        if *n >= 100 {
            assert!(z > 2.0, "n = {n}: lubricated {f:e} ({z:.1} σ from n = 0)");
        }
    }
}
