//! The distribution of the number of small neighbours around large particles (seed 002
//! §4.2.1, fig. 4.5): a small particle is a neighbour of a large one when their centres are
//! closer than (d_g + 2 d_l)/2 = R_g + d_l, i.e. within one small diameter of touching.

use crate::sim::vec3::*;
use crate::sim::world::World;

/// Counts of large particles by their number of small neighbours: `hist[k]` large particles
/// have k small neighbours (species `large` and `small` of `w`, walls excluded).
pub fn small_neighbour_histogram(w: &World, large: u8, small: u8) -> Vec<u64> {
    let grains = |s: u8| -> Vec<usize> {
        (0..w.len())
            .filter(|&i| w.is_grain(i) && w.species.get(i) == Some(&s))
            .collect()
    };
    let (big, little) = (grains(large), grains(small));
    let mut hist = Vec::new();
    for &i in &big {
        let k = little
            .iter()
            .filter(|&&j| {
                let l = w.cell.min_image(sub(w.pos[i], w.pos[j]));
                let reach = w.radius[i] + 2.0 * w.radius[j];
                norm2(l) < reach * reach
            })
            .count();
        if hist.len() <= k {
            hist.resize(k + 1, 0);
        }
        hist[k] += 1;
    }
    hist
}

/// Add histogram `b` into `a`.
pub fn add_histogram(a: &mut Vec<u64>, b: &[u64]) {
    if a.len() < b.len() {
        a.resize(b.len(), 0);
    }
    for (x, y) in a.iter_mut().zip(b) {
        *x += y;
    }
}

/// Mean of a histogram (`hist[k]` counts of value k).
pub fn histogram_mean(hist: &[u64]) -> f64 {
    let n: u64 = hist.iter().sum();
    let s: u64 = hist.iter().enumerate().map(|(k, c)| k as u64 * c).sum();
    s as f64 / n.max(1) as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::cell::LeesEdwardsCell;

    #[test]
    fn counts_small_spheres_within_one_small_diameter_of_touching() {
        // A large sphere (R = 1); small ones (r = 0.1) at centre distances 1.15 (touching +
        // 0.05), 1.19 (inside R + 2r = 1.2) and 1.21 (outside); a second large sphere near
        // the periodic x face with one small sphere beyond the face.
        let cell = LeesEdwardsCell {
            l: [10.0, 10.0, 10.0],
            offset: 0.0,
        };
        let pos = vec![
            [5.0, 5.0, 5.0],
            [1.0, 1.0, 1.0],
            [6.15, 5.0, 5.0],
            [5.0, 6.19, 5.0],
            [5.0, 5.0, 6.21],
            [9.5, 1.0, 1.0],
        ];
        let radius = vec![1.0, 1.0, 0.1, 0.1, 0.1, 0.1];
        let mut w = World::new(cell, pos, radius, 1.0);
        w.species = vec![0, 0, 1, 1, 1, 1];
        // Across the x face: 9.5 → 1.0 is 1.5 apart: outside.
        assert_eq!(small_neighbour_histogram(&w, 0, 1), vec![1, 0, 1]);
        w.pos[5] = [9.85, 1.0, 1.0]; // 1.15 across the face: inside
        assert_eq!(small_neighbour_histogram(&w, 0, 1), vec![0, 1, 1]);
        assert_eq!(histogram_mean(&[0, 1, 1]), 1.5);
    }
}
