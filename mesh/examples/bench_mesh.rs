//! Seconds to triangulate N random polydisperse spheres in a unit box (radii of a dense
//! packing, φ ≈ 0.6, ±10 %), N = 1900, 2000, 20000; best and median of several runs, as wall
//! time and as this thread's CPU time (Linux `/proc/thread-self/schedstat`; the machine may be
//! shared, and the CPU time is what a free core would take).
//!
//! Then the crate's `atan2` against the library's on the same 10⁶ random points, alternated
//! (`BENCH_CASE=atan2` runs only that).
//!
//! `cargo run --release -p rheocal-mesh --example bench_mesh`

use rheocal_mesh::atan::atan2;
use rheocal_mesh::geometry::boundary_spheres;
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

/// This thread's CPU time in seconds (0 where /proc is not available).
fn cpu_seconds() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or(0.0, |ns| ns * 1e-9)
}

/// The spheres and Yade's six boundary spheres of radius 1e6 behind the faces of the box.
fn with_walls((mut p, mut w): (Vec<[f64; 3]>, Vec<f64>)) -> (Vec<[f64; 3]>, Vec<f64>) {
    for (c, wc) in boundary_spheres([0.0; 3], [1.0; 3], 1e6) {
        p.push(c);
        w.push(wc);
    }
    (p, w)
}

/// A cubic lattice of about n equal spheres (every cell cospherical: the exact path's worst case).
fn lattice(n: usize) -> (Vec<[f64; 3]>, Vec<f64>) {
    let k = (n as f64).cbrt().round() as usize;
    let mut p = Vec::new();
    for i in 0..k {
        for j in 0..k {
            for l in 0..k {
                p.push([i as f64, j as f64, l as f64]);
            }
        }
    }
    let w = vec![0.2; p.len()];
    (p, w)
}

fn main() {
    let cases: [(&str, usize, usize); 5] = [
        ("random", 1900, 30),
        ("walls", 1900, 30),
        ("random", 2000, 30),
        ("random", 20000, 5),
        ("lattice", 8000, 3),
    ];
    // `BENCH_CASE=walls` (for example) runs one case only, for profiling.
    let only = std::env::var("BENCH_CASE").ok();
    for (kind, n, reps) in cases {
        if only.as_deref().is_some_and(|o| o != kind) {
            continue;
        }
        let (p, w) = match kind {
            "random" => spheres(n, 42),
            "walls" => with_walls(spheres(n, 42)),
            _ => lattice(n),
        };
        let mut times = Vec::new();
        let mut cpu = Vec::new();
        let mut cells = 0;
        let mut hidden = 0;
        for _ in 0..reps {
            let (t0, c0) = (Instant::now(), cpu_seconds());
            let t = regular_triangulation(&p, &w).expect("random spheres are not flat");
            times.push(t0.elapsed().as_secs_f64());
            cpu.push(cpu_seconds() - c0);
            cells = t.tets.len();
            hidden = t.hidden.len();
        }
        times.sort_by(f64::total_cmp);
        cpu.sort_by(f64::total_cmp);
        println!(
            "{kind:7} N = {n:6}: {cells:7} cells, {hidden} hidden; wall best {:.4} s, median {:.4} s; \
             CPU best {:.4} s, median {:.4} s ({:.2} µs/point)",
            times[0],
            times[times.len() / 2],
            cpu[0],
            cpu[cpu.len() / 2],
            1e6 * cpu[cpu.len() / 2] / n as f64
        );
    }
    if only.as_deref().is_none_or(|o| o == "atan2") {
        atan2_timing();
    }
}

/// CPU nanoseconds per call of the crate's `atan2` and of `f64::atan2` on the same points
/// (median of 9 alternated rounds each).
fn atan2_timing() {
    let (p, _) = spheres(1_000_000, 7);
    let pts: Vec<(f64, f64)> = p.iter().map(|q| (q[0], 2.0 * q[1] - 1.0)).collect();
    let (mut ours, mut lib) = (Vec::new(), Vec::new());
    let mut sink = 0.0;
    for _ in 0..9 {
        let c0 = cpu_seconds();
        sink += pts.iter().map(|&(y, x)| atan2(y, x)).sum::<f64>();
        let c1 = cpu_seconds();
        sink -= pts.iter().map(|&(y, x)| y.atan2(x)).sum::<f64>();
        let c2 = cpu_seconds();
        ours.push(c1 - c0);
        lib.push(c2 - c1);
    }
    ours.sort_by(f64::total_cmp);
    lib.sort_by(f64::total_cmp);
    let per = |v: &[f64]| 1e9 * v[v.len() / 2] / pts.len() as f64;
    println!(
        "atan2: crate {:.1} ns, library {:.1} ns per call (CPU, median of 9; sums differ by {sink:.1e})",
        per(&ours),
        per(&lib)
    );
}
