//! Coarse-grained profiles along y (Weinhart et al. 2012, Granular Matter 14, 289; Babic 1997):
//! mass, momentum and volume densities, the kinetic stress and the contact stress spread along
//! each branch vector, as bin averages of a kernel field (`cg_kernel`). Every particle or pair
//! contributes differences of the kernel's C or G across the bin edges, so the bins sum to the
//! particle totals (mass, momentum, Σ f ⊗ l) to rounding — the conservation the tests check.
//!
//! The y axis is periodic (images of the kernel are summed: the Lees–Edwards cell) or bounded
//! (wall cells: the kernel mass past the ends is lost, as in any wall-bounded CG). Velocities are
//! the world's (peculiar in a sheared periodic cell; the streaming γ̇ y is added to `vx`).
//! In a walled cell the wall particles add no mass, momentum or volume, but their contacts
//! with grains are spread like any other (the stress carried into the walls).

use super::cg_kernel::Kernel;
use crate::sim::neighbour::PairList;
use crate::sim::vec3::*;
use crate::sim::world::World;

/// Below this |l_y| / kernel width a branch vector is treated as a point at its midpoint
/// (the error of that is O((l_y/w)²) = 1e-12; the exact segment formula would divide by l_y).
pub const FLAT_SEGMENT_RATIO: f64 = 1e-6;

/// The bins of a profile: `bins` equal bins over [lo, hi), m; `periodic` = y wraps with
/// period hi − lo.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ProfileGrid {
    pub lo: f64,
    pub hi: f64,
    pub bins: usize,
    pub periodic: bool,
}

impl ProfileGrid {
    pub fn width(&self) -> f64 {
        (self.hi - self.lo) / self.bins as f64
    }
    pub fn centre(&self, k: usize) -> f64 {
        self.lo + (k as f64 + 0.5) * self.width()
    }
}

/// Bin-averaged densities (per unit volume: divided by the cell's x–z area).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Profile {
    pub grid: ProfileGrid,
    /// Mass density ρ, kg/m³.
    pub mass: Vec<f64>,
    /// Momentum density, kg/(m² s).
    pub momentum: Vec<V3>,
    /// Solid fraction φ (volume density of the spheres).
    pub solid: Vec<f64>,
    /// Σ m v ⊗ v density, Pa (the kinetic stress adds −ρ v̄ ⊗ v̄, see `stress_kinetic`).
    pub mvv: Vec<[[f64; 3]; 3]>,
    /// Contact stress Σ f ⊗ l spread along the branch vectors, compression positive, Pa.
    pub contact: Vec<[[f64; 3]; 3]>,
    /// Snapshots averaged into this profile.
    pub samples: usize,
    /// Streaming shear rate of the periodic cell (its γ̇ y is added to vx), 1/s.
    pub shear_rate: f64,
}

/// Sum `f(y − y0 + n·period)` over the images that can reach the grid.
#[inline]
fn images(grid: &ProfileGrid, reach: f64, y0: f64, mut f: impl FnMut(f64)) {
    if !grid.periodic {
        f(y0);
        return;
    }
    let period = grid.hi - grid.lo;
    let lo = ((grid.lo - reach - y0) / period).floor() as i64 - 1;
    let hi = ((grid.hi + reach - y0) / period).ceil() as i64 + 1;
    for n in lo..=hi {
        f(y0 + n as f64 * period);
    }
}

/// Per-bin sums of the particles in one flat row per bin: mass, solid volume, momentum (3),
/// m v ⊗ v (9) — one vectorisable multiply-add of the particle's row per bin.
const POINT_FIELDS: usize = 14;
/// Per-bin sums of the pairs: f ⊗ l (9).
const PAIR_FIELDS: usize = 9;

/// The bins [first, last) a kernel centred at `yc` with half-support `reach` can touch.
#[inline]
fn touched(grid: &ProfileGrid, yc: f64, reach: f64) -> (usize, usize) {
    let h = grid.width();
    // An image past either end of the grid touches no bin: first = last (an empty range).
    let first = (((yc - reach - grid.lo) / h).floor().max(0.0) as usize).min(grid.bins);
    let last = (((yc + reach - grid.lo) / h).ceil().max(0.0) as usize).min(grid.bins);
    (first, last.max(first))
}

/// Add `q` × (bin average of ψ(y − y0)) to each bin's row via the C differences at the bin
/// edges.
fn spread_point<const F: usize>(
    k: &Kernel,
    grid: &ProfileGrid,
    y0: f64,
    q: &[f64; F],
    rows: &mut [[f64; F]],
) {
    let h = grid.width();
    let inv_h = 1.0 / h;
    images(grid, k.reach(), y0, |yc| {
        let (first, last) = touched(grid, yc, k.reach());
        let mut c0 = k.cumulative(grid.lo + first as f64 * h - yc);
        for (b, row) in (first..last).zip(rows[first..last].iter_mut()) {
            let c1 = k.cumulative(grid.lo + (b + 1) as f64 * h - yc);
            let wgt = (c1 - c0) * inv_h;
            for (r, v) in row.iter_mut().zip(q) {
                *r += wgt * v;
            }
            c0 = c1;
        }
    });
}

/// Add `q` × (bin averages of ∫_0^1 ψ(y − y_j − s l_y) ds) to each bin's row (a unit segment
/// from y_j to y_j + l_y): F(y) = [G(y − y_j) − G(y − y_j − l_y)]/l_y, averaged as F
/// differences over each bin.
fn spread_segment<const F: usize>(
    k: &Kernel,
    grid: &ProfileGrid,
    yj: f64,
    ly: f64,
    q: &[f64; F],
    rows: &mut [[f64; F]],
) {
    if ly.abs() < FLAT_SEGMENT_RATIO * k.reach() {
        return spread_point(k, grid, yj + 0.5 * ly, q, rows);
    }
    let h = grid.width();
    let inv_h = 1.0 / h;
    let (ymin, ymax) = (yj.min(yj + ly), yj.max(yj + ly));
    let f =
        |y: f64, y0: f64| (k.cumulative_integral(y - y0) - k.cumulative_integral(y - y0 - ly)) / ly;
    images(grid, k.reach() + (ymax - ymin), yj, |y0| {
        let (a, b) = (ymin - yj + y0, ymax - yj + y0);
        let (first, _) = touched(grid, a, k.reach());
        let (_, last) = touched(grid, b, k.reach());
        let last = last.max(first);
        let mut f0 = f(grid.lo + first as f64 * h, y0);
        for (bin, row) in (first..last).zip(rows[first..last].iter_mut()) {
            let f1 = f(grid.lo + (bin + 1) as f64 * h, y0);
            let wgt = (f1 - f0) * inv_h;
            for (r, v) in row.iter_mut().zip(q) {
                *r += wgt * v;
            }
            f0 = f1;
        }
    });
}

impl Profile {
    pub fn empty(grid: ProfileGrid, shear_rate: f64) -> Profile {
        let n = grid.bins;
        Profile {
            grid,
            mass: vec![0.0; n],
            momentum: vec![[0.0; 3]; n],
            solid: vec![0.0; n],
            mvv: vec![[[0.0; 3]; 3]; n],
            contact: vec![[[0.0; 3]; 3]; n],
            samples: 0,
            shear_rate,
        }
    }

    /// The profile of one snapshot: particles of `w`, the forces of `list`'s pairs.
    pub fn snapshot(k: &Kernel, grid: ProfileGrid, w: &World, list: &PairList) -> Profile {
        let inv_area = 1.0 / (w.cell.l[0] * w.cell.l[2]);
        let mut points = vec![[0.0; POINT_FIELDS]; grid.bins];
        for i in 0..w.len() {
            // Wall particles carry no mass or volume of the material (their contacts count).
            if !w.is_grain(i) {
                continue;
            }
            let m = inv_area / w.inv_mass[i];
            let vol = inv_area * 4.0 / 3.0 * std::f64::consts::PI * w.radius[i].powi(3);
            let v = w.vel[i];
            let mut q = [0.0; POINT_FIELDS];
            q[0] = m;
            q[1] = vol;
            for a in 0..3 {
                q[2 + a] = m * v[a];
                for c in 0..3 {
                    q[5 + 3 * a + c] = m * v[a] * v[c];
                }
            }
            spread_point(k, &grid, w.pos[i][1], &q, &mut points);
        }
        let mut pairs = vec![[0.0; PAIR_FIELDS]; grid.bins];
        for (p, &f) in list.force.iter().enumerate() {
            if f == [0.0; 3] {
                continue;
            }
            let (i, j) = (list.i[p] as usize, list.j[p] as usize);
            if !w.is_grain(i) && !w.is_grain(j) {
                continue;
            }
            let l = w.cell.min_image(sub(w.pos[i], w.pos[j]));
            let mut q = [0.0; PAIR_FIELDS];
            for a in 0..3 {
                for c in 0..3 {
                    q[3 * a + c] = inv_area * f[a] * l[c];
                }
            }
            spread_segment(k, &grid, w.pos[j][1], l[1], &q, &mut pairs);
        }
        let mut p = Profile::empty(grid, w.shear_rate);
        for (b, (pt, pr)) in points.iter().zip(&pairs).enumerate() {
            p.mass[b] = pt[0];
            p.solid[b] = pt[1];
            for a in 0..3 {
                p.momentum[b][a] = pt[2 + a];
                for c in 0..3 {
                    p.mvv[b][a][c] = pt[5 + 3 * a + c];
                    p.contact[b][a][c] = pr[3 * a + c];
                }
            }
        }
        p.samples = 1;
        p
    }

    /// Accumulate another snapshot on the same grid (call `rows` for the average).
    pub fn accumulate(&mut self, o: &Profile) {
        for b in 0..self.grid.bins {
            self.mass[b] += o.mass[b];
            self.solid[b] += o.solid[b];
            for a in 0..3 {
                self.momentum[b][a] += o.momentum[b][a];
                for c in 0..3 {
                    self.mvv[b][a][c] += o.mvv[b][a][c];
                    self.contact[b][a][c] += o.contact[b][a][c];
                }
            }
        }
        self.samples += o.samples;
    }

    /// ∫ ρ dy · area etc.: the totals the profile carries (per snapshot), for checks.
    pub fn integrated(&self, area: f64) -> (f64, V3, [[f64; 3]; 3]) {
        let h = self.grid.width() * area / self.samples.max(1) as f64;
        let mut m = 0.0;
        let mut p = [0.0; 3];
        let mut c = [[0.0; 3]; 3];
        for b in 0..self.grid.bins {
            m += self.mass[b] * h;
            for a in 0..3 {
                p[a] += self.momentum[b][a] * h;
                for e in 0..3 {
                    c[a][e] += self.contact[b][a][e] * h;
                }
            }
        }
        (m, p, c)
    }

    /// The rows of the (time-averaged) profile with the local rheology: mean diameter `d`, m,
    /// and grain density `rho_s`, kg/m³.
    pub fn rows(&self, d: f64, rho_s: f64) -> Vec<ProfileRow> {
        let n = self.grid.bins;
        let inv = 1.0 / self.samples.max(1) as f64;
        let mut rows: Vec<ProfileRow> = (0..n)
            .map(|b| {
                let y = self.grid.centre(b);
                let rho = self.mass[b] * inv;
                let v = if rho > 0.0 {
                    scale(self.momentum[b], inv / rho)
                } else {
                    [0.0; 3]
                };
                let mut kin = [[0.0; 3]; 3];
                let mut con = [[0.0; 3]; 3];
                for a in 0..3 {
                    for c in 0..3 {
                        kin[a][c] = self.mvv[b][a][c] * inv - rho * v[a] * v[c];
                        con[a][c] = self.contact[b][a][c] * inv;
                    }
                }
                let t = if rho > 0.0 {
                    (kin[0][0] + kin[1][1] + kin[2][2]) / (3.0 * rho)
                } else {
                    0.0
                };
                let sxy = 0.5 * (kin[0][1] + kin[1][0] + con[0][1] + con[1][0]);
                let syy = kin[1][1] + con[1][1];
                ProfileRow {
                    y,
                    rho,
                    vx: v[0] + self.shear_rate * y,
                    vy: v[1],
                    phi: self.solid[b] * inv,
                    sxy,
                    syy,
                    sxy_contact: 0.5 * (con[0][1] + con[1][0]),
                    sxy_kinetic: 0.5 * (kin[0][1] + kin[1][0]),
                    syy_contact: con[1][1],
                    syy_kinetic: kin[1][1],
                    temperature: t,
                    shear_rate: 0.0,
                    inertial_number: f64::NAN,
                    mu: if syy > 0.0 { -sxy / syy } else { f64::NAN },
                    theta: if syy > 0.0 { rho_s * t / syy } else { f64::NAN },
                }
            })
            .collect();
        // Local shear rate dvx/dy: central differences inside, one-sided at bounded ends
        // (wrapping, with the streaming jump removed, in a periodic cell).
        let h = self.grid.width();
        let period = self.grid.hi - self.grid.lo;
        let jump = self.shear_rate * period;
        for b in 0..n {
            let g = if n < 2 {
                0.0
            } else if self.grid.periodic {
                // The neighbour across an end is an image one period away (streaming ± γ̇ L).
                let below = rows[(b + n - 1) % n].vx - if b == 0 { jump } else { 0.0 };
                let above = rows[(b + 1) % n].vx + if b + 1 == n { jump } else { 0.0 };
                (above - below) / (2.0 * h)
            } else {
                let (lo, hi) = (b.saturating_sub(1), (b + 1).min(n - 1));
                (rows[hi].vx - rows[lo].vx) / ((hi - lo) as f64 * h)
            };
            let r = &mut rows[b];
            r.shear_rate = g;
            r.inertial_number = if r.syy > 0.0 {
                g.abs() * d / (r.syy / rho_s).sqrt()
            } else {
                f64::NAN
            };
        }
        rows
    }
}

/// One row of `profile.csv`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ProfileRow {
    pub y: f64,
    pub rho: f64,
    pub vx: f64,
    pub vy: f64,
    pub phi: f64,
    /// Total −(shear) and normal stress, compression positive, Pa.
    pub sxy: f64,
    pub syy: f64,
    pub sxy_contact: f64,
    pub sxy_kinetic: f64,
    pub syy_contact: f64,
    pub syy_kinetic: f64,
    /// Granular temperature T = tr σ_kin/(3ρ), m²/s².
    #[serde(rename = "T")]
    pub temperature: f64,
    /// Local dvx/dy, 1/s.
    pub shear_rate: f64,
    /// I = |γ̇| d/√(σyy/ρs), μ = −σxy/σyy, Θ = ρs T/σyy.
    #[serde(rename = "I")]
    pub inertial_number: f64,
    pub mu: f64,
    #[serde(rename = "Theta")]
    pub theta: f64,
}

/// Write rows as CSV with a header (`y, rho, vx, …, I, mu, Theta`).
pub fn write_csv(path: &std::path::Path, rows: &[ProfileRow]) -> std::io::Result<()> {
    let mut w = csv::Writer::from_path(path)?;
    for r in rows {
        w.serialize(r).map_err(std::io::Error::other)?;
    }
    w.flush()
}
