//! Thinning a freshly built pair list: keep only the pairs a caller can still need before the
//! next build (the lubrication films keep those that can enter their cut-off within the
//! margin, issue 22). The kept pairs stay in their order, so the list is still sorted by i
//! then j and its row and column indexes are rebuilt to match; every per-pair array moves
//! with its pair.

use super::PairList;

impl PairList {
    /// Keep pair p only if `keep(p, i, j)` (i, j its members), in order, for a world of `n`
    /// particles; the row and column indexes are rebuilt.
    pub fn retain(&mut self, n: usize, keep: impl Fn(usize, usize, usize) -> bool) {
        assert_eq!(self.row_start.len(), n + 1, "a list of this world");
        let m = self.j.len();
        let mut kept = 0usize;
        let mut row_end = 0u32;
        for i in 0..n {
            let (start, end) = (self.row_start[i] as usize, self.row_start[i + 1] as usize);
            self.row_start[i] = row_end;
            for p in start..end {
                if !keep(p, i, self.j[p] as usize) {
                    continue;
                }
                self.i[kept] = self.i[p];
                self.j[kept] = self.j[p];
                self.m_eff[kept] = self.m_eff[p];
                self.touching[kept] = self.touching[p];
                self.xi[kept] = self.xi[p];
                self.force[kept] = self.force[p];
                self.lever[kept] = self.lever[p];
                if self.rolling {
                    self.roll[kept] = self.roll[p];
                }
                if self.keeps_normal {
                    self.normal[kept] = self.normal[p];
                }
                kept += 1;
            }
            row_end = kept as u32;
        }
        self.row_start[n] = row_end;
        for v in [&mut self.xi, &mut self.force, &mut self.lever] {
            v.truncate(kept);
        }
        self.i.truncate(kept);
        self.j.truncate(kept);
        self.m_eff.truncate(kept);
        self.touching.truncate(kept);
        if self.rolling {
            self.roll.truncate(kept);
        }
        if self.keeps_normal {
            self.normal.truncate(kept);
        }
        debug_assert!(kept <= m);
        self.transpose(n);
    }
}

#[cfg(test)]
mod tests {
    use crate::sim::neighbour::PairList;

    /// A hand-made list of 4 particles, pairs (0,1) (0,2) (1,3) (2,3): dropping (0,2) and
    /// (2,3) leaves rows [0,1) [1,2) [2,2) [2,2), the kept pairs' data in order, and a
    /// transposed index that names them.
    #[test]
    fn retain_keeps_order_rows_and_data() {
        let mut l = PairList::new(0.1, true);
        l.i = vec![0, 0, 1, 2];
        l.j = vec![1, 2, 3, 3];
        l.m_eff = (0..4)
            .map(|k| crate::sim::contact::EffectiveMass::new(1.0 + k as f64))
            .collect();
        l.touching = vec![true, false, false, true];
        l.xi = (0..4).map(|k| [k as f64, 0.0, 0.0]).collect();
        l.force = (0..4).map(|k| [0.0, k as f64, 0.0]).collect();
        l.lever = (0..4).map(|k| [0.0, 0.0, k as f64]).collect();
        l.roll = (0..4).map(|k| [k as f64; 3]).collect();
        l.row_start = vec![0, 2, 3, 4, 4];
        l.retain(4, |p, i, j| {
            assert_eq!((l_i(p), l_j(p)), (i, j));
            !(j == 2 || i == 2)
        });
        assert_eq!(l.i, vec![0, 1]);
        assert_eq!(l.j, vec![1, 3]);
        assert_eq!(l.row_start, vec![0, 1, 2, 2, 2]);
        assert_eq!(l.xi, vec![[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]]);
        assert_eq!(l.force[1], [0.0, 2.0, 0.0]);
        assert_eq!(l.lever[1], [0.0, 0.0, 2.0]);
        assert_eq!(l.roll[1], [2.0; 3]);
        assert_eq!(l.touching, vec![true, false]);
        assert_eq!(l.m_eff[1].m, 3.0);
        // Particle 3 is the second member of the second kept pair only.
        assert_eq!(&l.col_start[..], &[0, 0, 1, 1, 2]);
        assert_eq!(&l.col_pair[..], &[0, 1]);
    }

    /// The members of the test list's pair p before the thinning.
    fn l_i(p: usize) -> usize {
        [0, 0, 1, 2][p]
    }
    fn l_j(p: usize) -> usize {
        [1, 2, 3, 3][p]
    }
}
