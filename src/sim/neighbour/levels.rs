//! Hierarchical linked cells for wide size ratios (after Ogarko & Luding 2012): the particles
//! are split into levels by radius (a factor `LEVEL_RATIO` apart), each level binned into a
//! grid of its own whose edge is set by its largest member (2 R_max + skin). Particle i
//! searches every level b over the cells within R_i + R_max(b) + skin: a 27-cell stencil on
//! coarser levels, a wider one on finer levels. The cost then scales with the real neighbours:
//! with one grid sized by the largest particle, a cell holds hundreds of fine grains at a
//! 20:1 size ratio and every fine grain would test all of them.
//!
//! Used instead of the single grid when the radii span `LEVEL_RATIO` or more, or when the
//! cell's walls are built of particles of more than one size (`applies`). As in the single
//! grid, wall particles are never paired with wall particles (`grid::wall_particle`): a wall
//! moves as one rigid body, its fine backing layer overlaps the coarse particles it is glued
//! to, and forces inside a wall would only enter the stress. Each row i lists its partners
//! j > i, sorted, as the single grid does, so the pair list is the same set in the same order.

use crate::sim::neighbour::grid::{listed, wall_particle, Grid};
use crate::sim::state::cell::wrap_coord;
use crate::sim::state::world::{World, GRAIN};

/// Radii at least this factor apart go to different levels (log2 bins of R / R_min).
pub const LEVEL_RATIO: f64 = 2.0;
/// Largest number of levels (radius spans above 2^(MAX_LEVELS−1) share the top level).
const MAX_LEVELS: usize = 8;

/// One level's grid: cells of edge ≥ 2 R_max + skin, counting-sorted members.
#[derive(Clone, Debug, Default)]
struct LevelGrid {
    g: Grid,
    r_max: f64,
    start: Vec<u32>,
    items: Vec<u32>,
}

impl LevelGrid {
    #[inline(always)]
    fn members(&self, c: [usize; 3]) -> &[u32] {
        let k = self.g.index(c);
        &self.items[self.start[k] as usize..self.start[k + 1] as usize]
    }
}

/// The level grids of one build.
#[derive(Clone, Debug, Default)]
pub struct LevelGrids {
    grids: Vec<LevelGrid>,
    level: Vec<u8>,
    /// The world has walls: pairs of wall particles of different sizes (a backing particle
    /// and a coarse one it overlaps, see `walls`) are left out.
    walls: bool,
}

/// Whether the hierarchical search applies to `w`: radii spanning `LEVEL_RATIO`, or walls
/// built of particles of more than one size (a backing layer overlaps the coarse wall
/// particles it is glued to, and only these grids leave such pairs out). Walls of one size
/// of particle, with grains of about their size, take the plain linked cells: the same pairs
/// in the same order (see the module doc), found faster.
pub fn applies(w: &World) -> bool {
    let (lo, hi) = radius_span(w, |_| true);
    if hi >= LEVEL_RATIO * lo {
        return true;
    }
    w.walls.is_some() && {
        let (wall_lo, wall_hi) = radius_span(w, |i| !w.is_grain(i));
        wall_hi > wall_lo
    }
}

/// Whether the free grains alone span `LEVEL_RATIO` in radius (a re-sort then orders by the
/// finest level's cells: the single grid would lump hundreds of fine grains per cell).
pub fn grains_span_levels(w: &World) -> bool {
    let (lo, hi) = radius_span(w, |i| w.is_grain(i));
    hi >= LEVEL_RATIO * lo
}

fn radius_span(w: &World, take: impl Fn(usize) -> bool) -> (f64, f64) {
    (0..w.len())
        .filter(|&i| take(i))
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), i| {
            (lo.min(w.radius[i]), hi.max(w.radius[i]))
        })
}

impl LevelGrids {
    /// Split the particles of `w` into levels and bin each level (grids of edge
    /// 2 R_max + skin, at least one cell per axis).
    pub fn bin(&mut self, w: &World, skin: f64) {
        let (lo, _) = radius_span(w, |_| true);
        let raw: Vec<usize> = w
            .radius
            .iter()
            .map(|&r| ((r / lo).log2() / LEVEL_RATIO.log2()).floor().max(0.0) as usize)
            .map(|l| l.min(MAX_LEVELS - 1))
            .collect();
        // Compact the non-empty levels, finest first.
        let mut used = [false; MAX_LEVELS];
        for &l in &raw {
            used[l] = true;
        }
        let mut rank = [0u8; MAX_LEVELS];
        let mut count = 0u8;
        for l in 0..MAX_LEVELS {
            if used[l] {
                rank[l] = count;
                count += 1;
            }
        }
        self.level.clear();
        self.level.extend(raw.iter().map(|&l| rank[l]));
        self.walls = w.walls.is_some() && !w.kind.is_empty();
        self.grids.resize(count as usize, LevelGrid::default());
        for (b, g) in self.grids.iter_mut().enumerate() {
            g.r_max = w
                .radius
                .iter()
                .zip(&self.level)
                .filter(|(_, &l)| l as usize == b)
                .fold(0.0f64, |m, (&r, _)| m.max(r));
            let edge = 2.0 * g.r_max + skin;
            for a in 0..3 {
                g.g.n[a] = ((w.cell.l[a] / edge).floor() as usize).max(1);
                g.g.w[a] = w.cell.l[a] / g.g.n[a] as f64;
            }
            let nc = g.g.n[0] * g.g.n[1] * g.g.n[2];
            g.start.clear();
            g.start.resize(nc + 1, 0);
            g.items.clear();
        }
        // Counting sort per level.
        let cell_of: Vec<u32> = (0..w.len())
            .map(|i| self.grids[self.level[i] as usize].g.of(w.pos[i]) as u32)
            .collect();
        for (i, &c) in cell_of.iter().enumerate() {
            self.grids[self.level[i] as usize].start[c as usize + 1] += 1;
        }
        for g in &mut self.grids {
            for c in 0..g.start.len() - 1 {
                g.start[c + 1] += g.start[c];
            }
            g.items.resize(*g.start.last().unwrap() as usize, 0);
        }
        let mut fill: Vec<Vec<u32>> = self
            .grids
            .iter()
            .map(|g| g.start[..g.start.len() - 1].to_vec())
            .collect();
        for (i, &c) in cell_of.iter().enumerate() {
            let l = self.level[i] as usize;
            let f = &mut fill[l][c as usize];
            self.grids[l].items[*f as usize] = i as u32;
            *f += 1;
        }
    }

    /// Number of levels of the last `bin`.
    pub fn levels(&self) -> usize {
        self.grids.len()
    }

    /// The particles in the cell order of the finest level's grid (for re-sorting).
    pub fn fine_order(&self, w: &World) -> Vec<u32> {
        let g = &self.grids[0].g;
        let mut keyed: Vec<(u32, u32)> = (0..w.len() as u32)
            .map(|i| (g.of(w.pos[i as usize]) as u32, i))
            .collect();
        keyed.sort_unstable();
        keyed.into_iter().map(|(_, i)| i).collect()
    }

    /// Append to `row` the partners j > i of particle i (within Ri + Rj + skin, minimum
    /// image), unsorted.
    pub fn search(&self, w: &World, i: usize, skin: f64, row: &mut Vec<u32>) {
        let p = w.pos[i];
        let wall_i = self.walls && w.kind[i] != GRAIN;
        debug_assert_eq!(wall_i, wall_particle(w, i));
        for lg in &self.grids {
            let g = &lg.g;
            let range = w.radius[i] + lg.r_max + skin;
            let k: [usize; 3] = std::array::from_fn(|a| (range / g.w[a]).ceil() as usize);
            // An axis whose stencil would wrap onto itself is walked whole, once; a whole y
            // axis needs a whole x axis too (no sheared image row to centre on).
            let full_y = 2 * k[1] + 1 > g.n[1];
            let full_x = full_y || 2 * k[0] + 1 > g.n[0];
            let full_z = 2 * k[2] + 1 > g.n[2];
            let c = [g.coord(p[0], 0), g.coord(p[1], 1), g.coord(p[2], 2)];
            let zs = axis(c[2], k[2], g.n[2], full_z);
            let mut visit = |cx: usize, cy: usize, cz: usize| {
                for &j in lg.members([cx, cy, cz]) {
                    let j = j as usize;
                    if j > i && !(wall_i && w.kind[j] != GRAIN) && listed(w, i, j, skin) {
                        row.push(j as u32);
                    }
                }
            };
            for cz in zs.clone() {
                if full_y {
                    for cy in 0..g.n[1] {
                        for cx in 0..g.n[0] {
                            visit(cx, cy, cz);
                        }
                    }
                    continue;
                }
                for dy in -(k[1] as i64)..=k[1] as i64 {
                    let cy_raw = c[1] as i64 + dy;
                    // Across a y face the row is the sheared image: its x column is taken
                    // around x_i ∓ δ.
                    let (cy, cx_center) = if cy_raw >= g.n[1] as i64 {
                        (
                            (cy_raw - g.n[1] as i64) as usize,
                            g.coord(wrap_coord(p[0] - w.cell.offset, w.cell.l[0]), 0),
                        )
                    } else if cy_raw < 0 {
                        (
                            (cy_raw + g.n[1] as i64) as usize,
                            g.coord(wrap_coord(p[0] + w.cell.offset, w.cell.l[0]), 0),
                        )
                    } else {
                        (cy_raw as usize, c[0])
                    };
                    for cx in axis(cx_center, k[0], g.n[0], full_x) {
                        visit(cx, cy, cz);
                    }
                }
            }
        }
    }
}

/// The cells c−k..=c+k along an axis of n cells (periodic), or all n once when `full`.
fn axis(c: usize, k: usize, n: usize, full: bool) -> impl Iterator<Item = usize> + Clone {
    let (first, len) = if full {
        (0i64, n as i64)
    } else {
        (c as i64 - k as i64, 2 * k as i64 + 1)
    };
    (first..first + len).map(move |x| x.rem_euclid(n as i64) as usize)
}
