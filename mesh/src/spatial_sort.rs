//! Insertion order: points sorted along a 3-D Hilbert curve over their bounding box, so that
//! consecutive insertions are close in space and the point-location walk from the last inserted
//! cell is short (Amenta, Choi, Rote 2003; Liu & Snoeyink 2005). Deterministic: equal keys keep
//! index order.

/// Bits per axis of the Hilbert key (3 × 21 = 63 bits).
const BITS: u32 = 21;

/// The indices `ids`, reordered along the Hilbert curve of their points.
pub fn hilbert_order(points: &[[f64; 3]], ids: &mut [u32]) {
    let keyed = keys_of(points, ids);
    for (slot, (_, i)) in ids.iter_mut().zip(keyed) {
        *slot = i;
    }
}

/// (Hilbert key, index) of every point, sorted: the insertion order, with equal positions
/// adjacent (they have equal keys).
pub fn hilbert_keys(points: &[[f64; 3]]) -> Vec<(u64, u32)> {
    let ids: Vec<u32> = (0..points.len() as u32).collect();
    keys_of(points, &ids)
}

fn keys_of(points: &[[f64; 3]], ids: &[u32]) -> Vec<(u64, u32)> {
    let (lo, hi) = bulk_box(points, ids);
    let cells = ((1u64 << BITS) - 1) as f64;
    let scale: Vec<f64> = (0..3)
        .map(|k| {
            let span = hi[k] - lo[k];
            if span > 0.0 {
                cells / span
            } else {
                0.0
            }
        })
        .collect();
    let mut keyed: Vec<(u64, u32)> = ids
        .iter()
        .map(|&i| {
            let p = points[i as usize];
            let mut q = [0u32; 3];
            for k in 0..3 {
                q[k] = (((p[k] - lo[k]) * scale[k]).clamp(0.0, cells)) as u32;
            }
            (hilbert_index(q), i)
        })
        .collect();
    keyed.sort_unstable();
    keyed
}

/// Fraction of the points on each side of each axis left out of the box the curve is laid
/// over (`bulk_box`), so that a few far outliers — the virtual wall spheres of radius ~1e6
/// grains — do not squeeze all the others into one cell of the curve.
const OUTLIER_FRACTION: f64 = 0.005;

/// The box of the bulk of the points: per axis, from the `OUTLIER_FRACTION` quantile to the
/// (1 − `OUTLIER_FRACTION`) one (the full range below 200 points). Points outside are
/// clamped onto its faces.
fn bulk_box(points: &[[f64; 3]], ids: &[u32]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [0.0; 3];
    let mut hi = [0.0; 3];
    let n = ids.len();
    if n == 0 {
        return (lo, hi);
    }
    let cut = (OUTLIER_FRACTION * n as f64) as usize;
    let mut c: Vec<f64> = Vec::with_capacity(n);
    for k in 0..3 {
        c.clear();
        c.extend(ids.iter().map(|&i| points[i as usize][k]));
        let (_, l, _) = c.select_nth_unstable_by(cut, f64::total_cmp);
        lo[k] = *l;
        let (_, h, _) = c.select_nth_unstable_by(n - 1 - cut, f64::total_cmp);
        hi[k] = *h;
    }
    (lo, hi)
}

/// The position along the Hilbert curve of the cell with integer coordinates `x` (Skilling 2004,
/// "Programming the Hilbert curve": axes → transposed index, then bit interleaving).
fn hilbert_index(mut x: [u32; 3]) -> u64 {
    let m = 1u32 << (BITS - 1);
    let mut q = m;
    while q > 1 {
        let p = q - 1;
        for i in 0..3 {
            if x[i] & q != 0 {
                x[0] ^= p;
            } else {
                let t = (x[0] ^ x[i]) & p;
                x[0] ^= t;
                x[i] ^= t;
            }
        }
        q >>= 1;
    }
    for i in 1..3 {
        x[i] ^= x[i - 1];
    }
    let mut t = 0;
    let mut q = m;
    while q > 1 {
        if x[2] & q != 0 {
            t ^= q - 1;
        }
        q >>= 1;
    }
    for v in x.iter_mut() {
        *v ^= t;
    }
    let mut h = 0u64;
    for b in (0..BITS).rev() {
        for v in x.iter() {
            h = (h << 1) | ((v >> b) & 1) as u64;
        }
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn consecutive_cells_along_the_curve_are_face_neighbours() {
        // Invert the index on a 2^k grid by sorting all cells; the curve is continuous: each
        // step moves to a face-adjacent cell (the defining property of a Hilbert curve).
        let n = 8u32;
        let mut cells: Vec<(u64, [u32; 3])> = Vec::new();
        for x in 0..n {
            for y in 0..n {
                for z in 0..n {
                    // Place the small grid at the top of the key's range.
                    let s = 1u32 << (BITS - 3);
                    cells.push((hilbert_index([x * s, y * s, z * s]), [x, y, z]));
                }
            }
        }
        cells.sort();
        for w in cells.windows(2) {
            let d: u32 = (0..3).map(|k| w[0].1[k].abs_diff(w[1].1[k])).sum();
            assert_eq!(d, 1, "{:?} -> {:?}", w[0].1, w[1].1);
        }
    }

    #[test]
    fn far_outliers_do_not_collapse_the_order() {
        // 1000 points on a 10×10×10 grid and six points 1e6 away: the grid still gets 1000
        // distinct keys (a box over all the points would put the grid in one cell of the curve).
        let mut pts: Vec<[f64; 3]> = (0..1000)
            .map(|i| [(i % 10) as f64, ((i / 10) % 10) as f64, (i / 100) as f64])
            .collect();
        for k in 0..3 {
            for s in [-1e6, 1e6] {
                let mut p = [4.5; 3];
                p[k] = s;
                pts.push(p);
            }
        }
        let keys = hilbert_keys(&pts);
        let mut grid: Vec<u64> = keys.iter().filter(|k| k.1 < 1000).map(|k| k.0).collect();
        grid.sort_unstable();
        grid.dedup();
        assert_eq!(grid.len(), 1000);
    }

    #[test]
    fn order_is_a_permutation() {
        let pts: Vec<[f64; 3]> = (0..100)
            .map(|i| {
                let f = i as f64;
                [(f * 0.37).sin(), (f * 1.3).cos(), (f * 0.11).sin()]
            })
            .collect();
        let mut ids: Vec<u32> = (0..100).collect();
        hilbert_order(&pts, &mut ids);
        let mut sorted = ids.clone();
        sorted.sort();
        assert_eq!(sorted, (0..100).collect::<Vec<u32>>());
    }
}
