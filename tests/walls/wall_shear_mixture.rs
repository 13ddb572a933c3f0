//! Mixtures in the wall-shear cell (seed 002 §4.2): `[[species]]` with `[mixture]` number and
//! size ratios, cohesion switched on between large–large pairs only by the `[[pair]]` table,
//! the species counts the ratio asks for, and the distribution of small neighbours around
//! large particles (fig. 4.5), whose mean grows with the number ratio.

use crate::common;
use common::{large_and_lubricant, read_json, run_text, tmp};
use serde_json::Value;

/// Run a bidisperse wall-shear scene at number ratio `n`; (summary, resolved params,
/// small_neighbours.csv rows (k, count)).
fn run(name: &str, n: f64) -> (Value, Value, Vec<(usize, u64)>) {
    let particles = large_and_lubricant(500, "");
    let text = format!(
        r#"{particles}
[mixture]
number_ratio = {n}
size_ratio = 0.5

[[pair]]
species = ["large", "large"]
cohesion = true

[[pair]]
species = ["large", "lubricant"]
cohesion = false

[cohesion]
model = "sjkr"
energy_density = 2.0e4

[contact]
model = "linear"
stiffness_ratio = 1.0e4
restitution = 0.5
friction = 0.5

[cell]
kind = "wall-shear"
gap = 8.0
wall_particle_diameter = 1.0e-3
size_xz = [6.0, 6.0]

[control]
wall_velocity = 0.1
pressure = 100.0

[run]
strain = 2.0
steady_strain = 0.5
sample_strain = 0.02
seed = 11
threads = 1
"#
    );
    let out = run_text(&tmp(&format!("wall_shear_mixture/{name}")), &text, &[]);
    let summary = common::summary(&out);
    let resolved = read_json(&out.join("scene.resolved.json"));
    let read = |f: &str| std::fs::read_to_string(out.join(f)).unwrap();
    let hist = read("small_neighbours.csv")
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with('k'))
        .map(|l| {
            let v: Vec<&str> = l.split(',').collect();
            (v[0].parse().unwrap(), v[1].parse().unwrap())
        })
        .collect();
    (summary, resolved, hist)
}

#[test]
fn small_neighbours_around_large_grains_grow_with_the_number_ratio() {
    let mut means = Vec::new();
    for (name, n) in [("n05", 0.5), ("n2", 2.0)] {
        let (s, r, hist) = run(name, n);
        let species = r["params"]["particles"]["species"].as_array().unwrap();
        let count = |k: usize| species[k]["count"].as_u64().unwrap() as f64;
        // N_small / N_large = n to the rounding of one particle, and the size ratio applied.
        assert!((count(1) / count(0) - n).abs() * count(0) < 1.5);
        assert_eq!(count(0) + count(1), 500.0);
        let d1 = species[1]["diameter"].as_f64().unwrap();
        assert!((d1 - 0.5e-3).abs() < 1e-15);
        // Every large grain is counted once per steady sample (0.5 to 2.0 every 0.02: ~75).
        let total: u64 = hist.iter().map(|(_, c)| c).sum();
        let large = count(0) as u64;
        assert_eq!(total % large, 0, "{name}");
        assert!(
            (70..=80).contains(&(total / large)),
            "{name}: {}",
            total / large
        );
        let mean = s["small_neighbours_mean"].as_f64().unwrap();
        let from_csv = hist.iter().map(|(k, c)| *k as f64 * *c as f64).sum::<f64>() / total as f64;
        assert!((mean - from_csv).abs() < 1e-12);
        assert!(s["granular_flux"].as_f64().unwrap() > 0.0);
        means.push(mean);
    }
    // Seed 002 fig. 4.5: more lubricant per large grain, more small neighbours.
    assert!(means[1] > 1.5 * means[0], "means {means:?}");
}
