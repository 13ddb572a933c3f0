//! Measurement of the wall-shear cell: coarse-grained profile snapshots, one per sample by
//! default (`profiles.snapshots_per_sample` asks for more), their average over the steady
//! window and over the per-time output intervals,
//! the granular flux f_g = Δz ∫ v_x dy of seed 002 (eq. of §4.2.1, the area under the velocity
//! profile times the cell depth), and the wall figures (velocity, shear and normal stress of
//! the top wall, normal stress on the bottom wall) with block-averaged error bars.

use super::autocorr::integrated_autocorr_time;
use super::blocks::{block_means, choose_blocking, standard_error};
use super::cg_kernel::Kernel;
use super::profile::{Profile, ProfileGrid, ProfileRow};
use super::rheology::Estimate;
use crate::sim::neighbour::PairList;
use crate::sim::walls::WallLayout;
use crate::sim::world::World;
use crate::sim::Sample;

/// Headroom of the profile grid above the top wall's centre plane at the start of shear, in
/// wall diameters (a wall under a load rises a little as the flow dilates).
pub const GRID_HEADROOM_WALLS: f64 = 1.0;

/// Profile snapshots of a wall-shear run, one per sample (serialisable: a checkpoint of a
/// wall-shear run holds it, so that a resumed run averages the same snapshots).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct ProfileRecorder {
    kernel: Kernel,
    grid: ProfileGrid,
    /// Inner surface of the bottom wall, m; the lowest top-wall surface seen, m.
    floor: f64,
    ceiling: f64,
    /// Cell depth Δz, m.
    depth: f64,
    /// Shear strain and profile (the average of its snapshots) of each sample.
    pub snapshots: Vec<(f64, Profile)>,
    /// The snapshots of the sample being gathered.
    current: Option<Profile>,
}

impl ProfileRecorder {
    /// A recorder for the walls of `lay` in world `w` (at the start of shear), bins of
    /// `bin_width`, m.
    pub fn new(kernel: Kernel, bin_width: f64, lay: &WallLayout, w: &World) -> ProfileRecorder {
        let top = w.walls.map_or(w.cell.l[1], |m| m.top_y);
        let lo = lay.bottom_y;
        let hi = top + GRID_HEADROOM_WALLS * lay.diameter;
        let bins = ((hi - lo) / bin_width).ceil().max(1.0) as usize;
        ProfileRecorder {
            kernel,
            grid: ProfileGrid {
                lo,
                hi: lo + bins as f64 * bin_width,
                bins,
                periodic: false,
            },
            floor: lo + 0.5 * lay.diameter,
            ceiling: top - 0.5 * lay.diameter,
            depth: w.cell.l[2],
            snapshots: Vec::new(),
            current: None,
        }
    }

    /// Add the profile of the current state to the sample being gathered.
    pub fn snapshot(&mut self, w: &World, list: &PairList, lay: &WallLayout) {
        if let Some(m) = w.walls {
            self.ceiling = self.ceiling.min(m.top_y - 0.5 * lay.diameter);
        }
        let p = Profile::snapshot(&self.kernel, self.grid, w, list);
        match self.current.as_mut() {
            Some(c) => c.accumulate(&p),
            None => self.current = Some(p),
        }
    }

    /// Close the sample at `strain`: its snapshots become one entry of `snapshots`.
    pub fn close_sample(&mut self, strain: f64) {
        if let Some(p) = self.current.take() {
            self.snapshots.push((strain, p));
        }
    }

    /// The average of the snapshots with strain in [from, to).
    pub fn average(&self, from: f64, to: f64) -> Option<Profile> {
        let mut acc: Option<Profile> = None;
        for (_, p) in self.snapshots.iter().filter(|(s, _)| *s >= from && *s < to) {
            match acc.as_mut() {
                Some(a) => a.accumulate(p),
                None => acc = Some(p.clone()),
            }
        }
        acc
    }

    /// The rows of `p` between the inner wall surfaces with a load on them (σyy > 0).
    pub fn gap_rows(&self, p: &Profile, d: f64, rho_s: f64) -> Vec<ProfileRow> {
        p.rows(d, rho_s)
            .into_iter()
            .filter(|r| r.y >= self.floor && r.y <= self.ceiling && r.syy > 0.0)
            .collect()
    }

    /// f_g = Δz ∫ v_x dy over the gap (seed 002 §4.2.1), m³/s, from the rows of one profile.
    pub fn granular_flux(&self, p: &Profile) -> f64 {
        let h = self.grid.width();
        let rows = p.rows(1.0, 1.0);
        self.depth
            * rows
                .iter()
                .filter(|r| r.y >= self.floor && r.y <= self.ceiling)
                .map(|r| r.vx * h)
                .sum::<f64>()
    }

    /// Bin width of the grid, m.
    pub fn bin_width(&self) -> f64 {
        self.grid.width()
    }
}

/// The wall figures of the steady window with error bars.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallFigures {
    /// Top wall velocity along x, m/s.
    pub wall_velocity: Estimate,
    /// −F_x/A on the top wall: the shear stress the grains carry, Pa (the profile's σxy is its
    /// negative in this compression-positive convention).
    pub wall_shear_stress: Estimate,
    /// F_y/A on the top wall, Pa.
    pub wall_normal_stress: Estimate,
    /// −F_y/A on the bottom wall (the load it carries), Pa.
    pub bottom_normal_stress: Estimate,
    /// Granular flux f_g, m³/s.
    pub granular_flux: Estimate,
    /// Gap between the inner wall surfaces, m.
    pub gap: Estimate,
    /// U_wall/gap, wall slip included, 1/s.
    pub nominal_shear_rate: Estimate,
    /// φ of the bulk band (`Sample::bulk_solid_fraction`).
    pub phi_bulk: Estimate,
}

/// Block-averaged wall figures over the samples at strain ≥ `steady_strain`; `flux[k]` is
/// the granular flux of sample k's profile snapshot.
pub fn wall_figures(
    samples: &[Sample],
    flux: &[f64],
    steady_strain: f64,
    area: f64,
) -> Option<WallFigures> {
    let rows: Vec<[f64; 8]> = samples
        .iter()
        .zip(flux)
        .filter(|(s, _)| s.strain >= steady_strain)
        .map(|(s, f)| {
            [
                s.wall_velocity,
                -s.wall_force[1][0] / area,
                s.wall_force[1][1] / area,
                -s.wall_force[0][1] / area,
                *f,
                s.gap,
                s.nominal_shear_rate,
                s.bulk_solid_fraction,
            ]
        })
        .collect();
    if rows.len() < 2 {
        return None;
    }
    let tau = (0..8)
        .map(|k| integrated_autocorr_time(&rows.iter().map(|r| r[k]).collect::<Vec<_>>()).tau_int)
        .fold(0.5, f64::max);
    let blocks = block_means(&rows, choose_blocking(rows.len(), tau));
    let est = |k: usize| {
        let v: Vec<f64> = blocks.iter().map(|b| b[k]).collect();
        Estimate {
            value: v.iter().sum::<f64>() / v.len() as f64,
            err: standard_error(&v),
        }
    };
    Some(WallFigures {
        wall_velocity: est(0),
        wall_shear_stress: est(1),
        wall_normal_stress: est(2),
        bottom_normal_stress: est(3),
        granular_flux: est(4),
        gap: est(5),
        nominal_shear_rate: est(6),
        phi_bulk: est(7),
    })
}
