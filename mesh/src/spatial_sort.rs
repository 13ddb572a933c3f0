//! Insertion order: points sorted along a 3-D Hilbert curve over their bounding box, so that
//! consecutive insertions are close in space and the point-location walk from the last inserted
//! cell is short (Amenta, Choi, Rote 2003; Liu & Snoeyink 2005). Deterministic: equal keys keep
//! index order.

/// Bits per axis of the Hilbert key (3 × 21 = 63 bits).
const BITS: u32 = 21;

/// The indices `ids`, reordered along the Hilbert curve of their points.
pub fn hilbert_order(points: &[[f64; 3]], ids: &mut [u32]) {
    if ids.len() < 2 {
        return;
    }
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for &i in ids.iter() {
        let p = points[i as usize];
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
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
    for (slot, (_, i)) in ids.iter_mut().zip(keyed) {
        *slot = i;
    }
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
