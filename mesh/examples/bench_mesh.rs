//! Seconds to triangulate N random polydisperse spheres in a unit box (radii of a dense
//! packing, φ ≈ 0.6, ±10 %), N = 1900, 2000, 20000; best and median of several runs.
//!
//! `cargo run --release -p rheocal-mesh --example bench_mesh`

use rheocal_mesh::regular_triangulation;
use std::time::Instant;

fn spheres(n: usize, seed: u64) -> (Vec<[f64; 3]>, Vec<f64>) {
    let mut s = seed;
    let mut f = move || {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    // Mean radius of n spheres filling 60 % of the unit box.
    let r = (0.6 / (n as f64 * 4.0 / 3.0 * std::f64::consts::PI)).cbrt();
    let p: Vec<[f64; 3]> = (0..n).map(|_| [f(), f(), f()]).collect();
    let w: Vec<f64> = (0..n).map(|_| (r * (0.9 + 0.2 * f())).powi(2)).collect();
    (p, w)
}

fn main() {
    for (n, reps) in [(1900, 30), (2000, 30), (20000, 5)] {
        let (p, w) = spheres(n, 42);
        let mut times = Vec::new();
        let mut cells = 0;
        let mut hidden = 0;
        for _ in 0..reps {
            let t0 = Instant::now();
            let t = regular_triangulation(&p, &w).expect("random spheres are not flat");
            times.push(t0.elapsed().as_secs_f64());
            cells = t.tets.len();
            hidden = t.hidden.len();
        }
        times.sort_by(f64::total_cmp);
        println!(
            "N = {n:6}: {cells:7} cells, {hidden} hidden, best {:.4} s, median {:.4} s ({:.2} µs/point)",
            times[0],
            times[times.len() / 2],
            1e6 * times[times.len() / 2] / n as f64
        );
    }
}
