//! Random insertion in small periodic cells: every seed 1..50 at N = 50, 100 and 200 places
//! all particles without overlap (small boxes used to run out of room for the last spheres
//! before φ = 0.3), at the target φ unless the cell had to be dilated, and then only a little.
use crate::dem_support;
use dem_support::*;
use rheocal::sim::insert::{insert_random, INSERT_GROWTH, INSERT_SOLID_FRACTION};
use rheocal::sim::vec3::*;

#[test]
fn small_cells_insert_every_seed_without_overlap() {
    let mut dilated = 0;
    for n in [50, 100, 200] {
        for seed in 1..=50 {
            let p = dense_linear(n, 1e4, 1000.0, 0.05, seed);
            let w = insert_random(&p).unwrap_or_else(|e| panic!("N {n} seed {seed}: {e}"));
            assert_eq!(w.len(), n);
            let mut worst = f64::INFINITY;
            for i in 0..n {
                for j in i + 1..n {
                    let gap = norm2(w.cell.min_image(sub(w.pos[i], w.pos[j]))).sqrt()
                        - w.radius[i]
                        - w.radius[j];
                    worst = worst.min(gap);
                }
            }
            assert!(worst >= 0.0, "N {n} seed {seed}: overlap {worst:e} m");
            let phi = w.solid_fraction();
            assert!(
                phi <= INSERT_SOLID_FRACTION * (1.0 + 1e-12),
                "N {n} seed {seed}: φ = {phi}"
            );
            if phi < INSERT_SOLID_FRACTION * (1.0 - 1e-12) {
                dilated += 1;
                // At most three dilations (φ ≥ 0.3/1.02⁹ = 0.251).
                assert!(
                    phi > INSERT_SOLID_FRACTION / INSERT_GROWTH.powi(9) * (1.0 - 1e-12),
                    "N {n} seed {seed}: φ = {phi}"
                );
            }
        }
    }
    // The fallback is rare: 3 of these 150 cells needed it when it was written.
    assert!(
        dilated <= 10,
        "{dilated} of 150 insertions dilated the cell"
    );
}
