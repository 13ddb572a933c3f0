//! The linked-cell grid of a neighbour-list build (`neighbour`, and each level of
//! `neighbour_levels`) and the listing test of a pair. Imports only the cell geometry.

use crate::sim::base::vec3::*;
use crate::sim::state::cell::LeesEdwardsCell;
use crate::sim::state::world::World;

/// Fewer cells than this along an axis: the 27-cell stencil would visit a cell twice, so
/// the all-pairs search is used instead (small test systems only).
pub const MIN_CELLS_PER_AXIS: usize = 3;

/// The linked-cell grid of a build (also one level of `neighbour_levels`).
#[derive(Clone, Copy, Debug, Default)]
pub struct Grid {
    pub n: [usize; 3],
    pub w: V3,
}

impl Grid {
    pub fn new(cell: &LeesEdwardsCell, reach: f64) -> Option<Grid> {
        let mut n = [0usize; 3];
        let mut w = [0.0; 3];
        for a in 0..3 {
            n[a] = (cell.l[a] / reach).floor() as usize;
            if n[a] < MIN_CELLS_PER_AXIS {
                return None;
            }
            w[a] = cell.l[a] / n[a] as f64;
        }
        Some(Grid { n, w })
    }
    #[inline(always)]
    pub fn coord(&self, x: f64, a: usize) -> usize {
        ((x / self.w[a]) as usize).min(self.n[a] - 1)
    }
    #[inline(always)]
    pub fn index(&self, c: [usize; 3]) -> usize {
        c[0] + self.n[0] * (c[1] + self.n[1] * c[2])
    }
    pub fn of(&self, p: V3) -> usize {
        self.index([
            self.coord(p[0], 0),
            self.coord(p[1], 1),
            self.coord(p[2], 2),
        ])
    }
}

/// Whether particle i is a wall particle of a walled world, whose pairs with other wall
/// particles are never listed (a wall is one rigid body; forces inside it would only enter
/// the stress, and a backing layer overlaps the coarse particles it is glued to).
#[inline(always)]
pub fn wall_particle(w: &World, i: usize) -> bool {
    w.walls.is_some() && !w.is_grain(i)
}

/// Is j a neighbour of i (i < j within Ri + Rj + skin, minimum image)?
#[inline(always)]
pub fn listed(w: &World, i: usize, j: usize, skin: f64) -> bool {
    let d = w.cell.min_image(sub(w.pos[i], w.pos[j]));
    let reach = w.radius[i] + w.radius[j] + skin;
    norm2(d) < reach * reach
}
