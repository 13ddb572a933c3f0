//! A random polydisperse packing of spheres in a box, for flow-through tests and benchmarks
//! (`rheocal permeability`): radii uniform in d/2·(1 ± polydispersity), centres drawn
//! uniformly, then overlaps relaxed away by repeated pairwise separation (a soft-sphere
//! energy descent) inside the walls, and finally every radius scaled down by the largest
//! remaining overlap so no two spheres overlap. Deterministic for a seed. `periodic_packing`
//! is the same in a periodic cell (no walls: pairs by the minimum image, centres wrapped),
//! for the periodic pore network's tests (`fluid::pfv::periodic_network`).

use crate::sim::base::rng::Rng;

/// Relaxation sweeps before the final shrink.
const SWEEPS: usize = 3000;
/// Stop relaxing when the largest overlap is below this fraction of the smaller radius.
const OVERLAP_GOAL: f64 = 1.0e-3;

/// A packing of `n` spheres of mean diameter `d` with solid fraction close to (just below)
/// `phi` in the box `lo`..`hi`: (centres, radii).
pub fn box_packing(
    n: usize,
    phi: f64,
    polydispersity: f64,
    lo: [f64; 3],
    hi: [f64; 3],
    seed: u64,
) -> (Vec<[f64; 3]>, Vec<f64>) {
    relaxed(n, phi, polydispersity, lo, hi, seed, false)
}

/// As `box_packing` in the periodic cell `[0, l)`: no wall, so no layering at the faces.
pub fn periodic_packing(
    n: usize,
    phi: f64,
    polydispersity: f64,
    l: [f64; 3],
    seed: u64,
) -> (Vec<[f64; 3]>, Vec<f64>) {
    relaxed(n, phi, polydispersity, [0.0; 3], l, seed, true)
}

/// The packing of `box_packing` (`periodic`: in the periodic cell lo..hi).
fn relaxed(
    n: usize,
    phi: f64,
    polydispersity: f64,
    lo: [f64; 3],
    hi: [f64; 3],
    seed: u64,
    periodic: bool,
) -> (Vec<[f64; 3]>, Vec<f64>) {
    let mut rng = Rng::new(seed);
    let size = [0, 1, 2].map(|a| hi[a] - lo[a]);
    let vol = size[0] * size[1] * size[2];
    let mut r: Vec<f64> = (0..n)
        .map(|_| 1.0 + polydispersity * (2.0 * rng.uniform() - 1.0))
        .collect();
    let solid: f64 = r
        .iter()
        .map(|r| 4.0 / 3.0 * std::f64::consts::PI * r * r * r)
        .sum();
    let s = (phi * vol / solid).cbrt();
    r.iter_mut().for_each(|r| *r *= s);
    let mut x: Vec<[f64; 3]> = r
        .iter()
        .map(|ri| {
            let gap = if periodic { 0.0 } else { *ri };
            [0, 1, 2].map(|a| lo[a] + gap + (size[a] - 2.0 * gap) * rng.uniform())
        })
        .collect();
    // The branch vector of a pair (the nearest image when periodic).
    let branch = |a: &[f64; 3], b: &[f64; 3]| {
        [0, 1, 2].map(|k| {
            let d = b[k] - a[k];
            if periodic {
                d - (d / size[k]).round() * size[k]
            } else {
                d
            }
        })
    };
    let rmax = r.iter().cloned().fold(0.0, f64::max);
    let cell = 2.0 * rmax;
    let mut nc = size.map(|s| ((s / cell).floor() as usize).max(1));
    if periodic && nc.iter().any(|&c| c < 3) {
        nc = [1; 3]; // fewer than three bins would meet a neighbour bin twice
    }
    let mut bins: Vec<Vec<u32>> = vec![Vec::new(); nc[0] * nc[1] * nc[2]];
    let bin_of = |p: &[f64; 3]| -> [usize; 3] {
        [0, 1, 2].map(|a| (((p[a] - lo[a]) / size[a] * nc[a] as f64) as usize).min(nc[a] - 1))
    };
    let mut shift = vec![[0.0; 3]; n];
    for _ in 0..SWEEPS {
        bins.iter_mut().for_each(|b| b.clear());
        for (i, p) in x.iter().enumerate() {
            let b = bin_of(p);
            bins[(b[2] * nc[1] + b[1]) * nc[0] + b[0]].push(i as u32);
        }
        shift.iter_mut().for_each(|s| *s = [0.0; 3]);
        let mut worst: f64 = 0.0;
        let reach = if nc == [1; 3] { 0i64 } else { 1 };
        for i in 0..n {
            let b = bin_of(&x[i]);
            for dz in -reach..=reach {
                for dy in -reach..=reach {
                    for dx in -reach..=reach {
                        let mut c = [b[0] as i64 + dx, b[1] as i64 + dy, b[2] as i64 + dz];
                        if periodic {
                            c = [0, 1, 2].map(|a| c[a].rem_euclid(nc[a] as i64));
                        }
                        if (0..3).any(|a| c[a] < 0 || c[a] >= nc[a] as i64) {
                            continue;
                        }
                        let k = ((c[2] as usize * nc[1]) + c[1] as usize) * nc[0] + c[0] as usize;
                        for &j in &bins[k] {
                            let j = j as usize;
                            if j <= i {
                                continue;
                            }
                            let dv = branch(&x[i], &x[j]);
                            let d = (dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]).sqrt();
                            let overlap = r[i] + r[j] - d;
                            if overlap > 0.0 && d > 0.0 {
                                worst = worst.max(overlap / r[i].min(r[j]));
                                let f = 0.5 * overlap / d;
                                for a in 0..3 {
                                    shift[i][a] -= f * dv[a];
                                    shift[j][a] += f * dv[a];
                                }
                            }
                        }
                    }
                }
            }
        }
        for i in 0..n {
            for a in 0..3 {
                x[i][a] = if periodic {
                    (x[i][a] + shift[i][a] - lo[a]).rem_euclid(size[a]) + lo[a]
                } else {
                    (x[i][a] + shift[i][a]).clamp(lo[a] + r[i], hi[a] - r[i])
                };
            }
        }
        if worst < OVERLAP_GOAL {
            break;
        }
    }
    // No overlap at all: scale the radii by the closest pair's d/(r_i + r_j).
    let mut ratio: f64 = 1.0;
    for i in 0..n {
        for j in i + 1..n {
            let dv = branch(&x[i], &x[j]);
            let d2 = dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2];
            let s = r[i] + r[j];
            if d2 < s * s {
                ratio = ratio.min(d2.sqrt() / s);
            }
        }
    }
    r.iter_mut().for_each(|r| *r *= ratio);
    (x, r)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_packing_is_dense_inside_its_box_and_has_no_overlap() {
        let (lo, hi) = ([0.0; 3], [1.0, 1.2, 0.9]);
        let (x, r) = box_packing(300, 0.5, 0.2, lo, hi, 3);
        let solid: f64 = r
            .iter()
            .map(|r| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
            .sum();
        let phi = solid / 1.08;
        assert!(phi > 0.49 && phi <= 0.5, "phi {phi}");
        for i in 0..x.len() {
            for a in 0..3 {
                assert!(x[i][a] - r[i] >= lo[a] && x[i][a] + r[i] <= hi[a]);
            }
            for j in i + 1..x.len() {
                let d2: f64 = (0..3).map(|a| (x[i][a] - x[j][a]).powi(2)).sum();
                assert!(d2.sqrt() >= (r[i] + r[j]) * (1.0 - 1e-12));
            }
        }
        assert_eq!(box_packing(300, 0.5, 0.2, lo, hi, 3), (x, r));
    }

    #[test]
    fn the_periodic_packing_has_no_overlap_across_the_faces() {
        let l = [1.0, 1.2, 0.9];
        let (x, r) = periodic_packing(300, 0.5, 0.2, l, 3);
        let solid: f64 = r
            .iter()
            .map(|r| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
            .sum();
        let phi = solid / 1.08;
        assert!(phi > 0.49 && phi <= 0.5, "phi {phi}");
        let mut touching_a_face = 0;
        for i in 0..x.len() {
            touching_a_face += (0..3).any(|a| x[i][a] < r[i] || x[i][a] > l[a] - r[i]) as usize;
            for j in i + 1..x.len() {
                let d2: f64 = (0..3)
                    .map(|a| {
                        let d = x[i][a] - x[j][a];
                        (d - (d / l[a]).round() * l[a]).powi(2)
                    })
                    .sum();
                assert!(d2.sqrt() >= (r[i] + r[j]) * (1.0 - 1e-12));
            }
        }
        // No wall: grains straddle the faces as often as anywhere.
        assert!(touching_a_face > 50, "{touching_a_face}");
    }
}
