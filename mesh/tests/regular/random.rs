//! Random weighted point sets: the validator on every set, the brute-force triangulation on
//! the small ones, the brute-force hull volume on the mid-sized ones.

use crate::support::{brute_force, cell_set, hull_volume, validate, Rng};
use rheocal_mesh::regular_triangulation;

fn random_set(rng: &mut Rng, n: usize, wmax: f64) -> (Vec<[f64; 3]>, Vec<f64>) {
    let p: Vec<[f64; 3]> = (0..n).map(|_| rng.point()).collect();
    let w: Vec<f64> = (0..n).map(|_| wmax * rng.f()).collect();
    (p, w)
}

#[test]
fn random_sets_are_valid_regular_triangulations_covering_the_hull() {
    let mut hidden_seen = 0;
    for n in 5..=60 {
        for seed in 0..8u64 {
            let mut rng = Rng(1000 * n as u64 + seed);
            // Weights up to (0.3)²: radii comparable to the spacing, so some points are hidden.
            let wmax = [0.0, 0.01, 0.09][seed as usize % 3];
            let (p, w) = random_set(&mut rng, n, wmax);
            let t = regular_triangulation(&p, &w).unwrap();
            let r = validate(&p, &w, &t).unwrap_or_else(|e| panic!("n={n} seed={seed}: {e}"));
            hidden_seen += t.hidden.len();
            if n <= 20 || seed == 0 {
                let v = hull_volume(&p);
                assert!(
                    (r.volume - v).abs() <= 1e-12 * v.max(1e-300) * n as f64,
                    "n={n} seed={seed}: cells {} vs hull {v}",
                    r.volume
                );
            }
        }
    }
    assert!(
        hidden_seen > 50,
        "the weights must hide some points ({hidden_seen})"
    );
}

#[test]
fn small_sets_equal_the_brute_force_regular_triangulation() {
    let mut compared = 0;
    for n in 5..=12 {
        for seed in 0..25u64 {
            let mut rng = Rng(77 + 100 * n as u64 + seed);
            let (p, w) = random_set(&mut rng, n, [0.0, 0.02, 0.1, 0.3][seed as usize % 4]);
            let t = regular_triangulation(&p, &w).unwrap();
            let Some(bf) = brute_force(&p, &w) else {
                continue;
            };
            assert_eq!(cell_set(&t), bf, "n={n} seed={seed}");
            let mut bf_hidden: Vec<u32> = (0..n as u32)
                .filter(|v| !bf.iter().any(|c| c.contains(v)))
                .collect();
            bf_hidden.sort_unstable();
            assert_eq!(t.hidden, bf_hidden, "n={n} seed={seed}");
            compared += 1;
        }
    }
    assert!(
        compared >= 190,
        "general position almost surely ({compared})"
    );
}

#[test]
fn the_output_is_deterministic() {
    let mut rng = Rng(5);
    let (p, w) = random_set(&mut rng, 500, 0.001);
    let a = regular_triangulation(&p, &w).unwrap();
    let b = regular_triangulation(&p, &w).unwrap();
    assert_eq!(a, b);
}
