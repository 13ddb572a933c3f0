//! The wall-driven planar shear cell: geometry and the top wall's rigid-body drive.
//!
//! Two walls normal to y, each a triangular lattice of glued spheres (diameter D, centre
//! spacing s ≥ D; seed 002 used D = 2d), periodic in x and z, optionally backed by a fine
//! lattice of glued spheres (`cell.backing_diameter`) that grains small enough to pass the
//! coarse lattice cannot cross (a flat plate behind glued beads, in particles: no other
//! contact type is needed; wall particles are never paired with each other). The bottom wall is at rest; the
//! top wall moves as one rigid body: along x at an imposed velocity, or under an imposed force
//! f per wall particle (M dVx/dt = N f + Fx, seed 002's "constant torque"); along y at a fixed
//! gap, or under the normal load P (M dVy/dt = Fy − P A, speed capped at `WALL_SPEED_CAP`
//! √(P/ρs), or faster onto a loose fill during preparation). The light wall rings on the
//! packing (stress waves of ±40 % at ~1 kHz in the instantaneous layer stress), but its force
//! averaged over any interval of many periods is P A to within M ΔV/T: the wall figures are
//! interval means, and the profiles average several snapshots per sample for the same reason. M is the wall's total mass, F the contact force of the grains on it, A = Lx Lz.
//!
//! Non-periodicity in y without touching the periodic cell: the Lees–Edwards cell (offset 0,
//! γ̇ = 0) is made taller than twice the wall-to-wall span, so a minimum image never crosses
//! the empty band above the top wall; the top wall may rise until
//! `MIN_HALF_CELL_MARGIN_DIAMETERS` wall diameters below Ly/2.

use super::barostat::PREP_GAS_FRACTION;
use super::cell::LeesEdwardsCell;
use super::error::SimError;
use super::insert::{draw_radii, has_species_densities, place_between, INSERT_SOLID_FRACTION};
use super::loads::ParticleLoads;
use super::params::{SimParams, WallDrive, WallShearParams};
use super::rng::Rng;
use super::vec3::*;
use super::world::{WallMotion, World, BOTTOM_WALL, GRAIN, TOP_WALL};

/// Under a normal load the top wall's y speed is capped at this × √(P/ρs) (a wall falling
/// freely onto a loose fill would hit it at several √(P/ρs) and overlap the grains deeply).
pub const WALL_SPEED_CAP: f64 = 0.1;
/// The cell height is this × the initial wall-to-wall span (centre plane to centre plane),
/// plus `WALL_BAND_DIAMETERS` wall diameters: a minimum image then never crosses the band.
pub const CELL_HEIGHT_SPANS: f64 = 2.0;
pub const WALL_BAND_DIAMETERS: f64 = 4.0;
/// The run stops with an error if the wall-to-wall span comes closer than this many wall
/// diameters to Ly/2 (the minimum image would start to pair particles across the band).
pub const MIN_HALF_CELL_MARGIN_DIAMETERS: f64 = 1.0;

/// Where the walls are.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WallLayout {
    /// Centre plane of the bottom wall, m.
    pub bottom_y: f64,
    /// Wall particle diameter, m.
    pub diameter: f64,
    /// Wall particles per wall.
    pub per_wall: usize,
    /// Area A = Lx Lz of a wall, m².
    pub area: f64,
    /// Total mass of the top wall, kg.
    pub top_mass: f64,
    /// Edges Lx, Lz (whole wall lattices), m.
    pub size_xz: [f64; 2],
    /// Total mass of the grains, kg.
    pub grain_mass: f64,
}

/// The centre positions of one triangular lattice wall at height y (rows along x, staggered
/// by half a spacing every other row along z).
fn lattice(nx: usize, nz: usize, s: f64, row: f64, y: f64) -> Vec<V3> {
    let mut p = Vec::with_capacity(nx * nz);
    for k in 0..nz {
        let shift = if k % 2 == 1 { 0.5 * s } else { 0.0 };
        for i in 0..nx {
            p.push([(i as f64 + 0.25) * s + shift, y, (k as f64 + 0.5) * row]);
        }
    }
    p
}

/// The lattice of the fine backing layer over the wall's edges: (nx, nz, x spacing, row
/// spacing), the spacings as close to the backing diameter D_b as whole, even-rowed
/// lattices allow (never below: the glued backing particles do not overlap each other).
pub fn backing_lattice(wp: &WallShearParams, db: f64) -> (usize, usize, f64, f64) {
    let (nx, nz) = lattice_counts(wp);
    let s = wp.wall_spacing;
    let (lx, lz) = (nx as f64 * s, nz as f64 * 0.5 * 3f64.sqrt() * s);
    let bx = ((lx / db).floor() as usize).max(1);
    let sx = lx / bx as f64;
    let bz = (2 * ((lz / (3f64.sqrt() * sx)).floor() as usize)).max(2);
    (bx, bz, sx, lz / bz as f64)
}

/// Diameter of the largest sphere that passes a hole of the backing lattice: the circle
/// tangent to the three particles of a lattice triangle (base sx, height row), concentric
/// with its circumcircle, 2 (R_c − D_b/2) with R_c = (sx²/4 + row²) / (2 row).
pub fn backing_hole(wp: &WallShearParams, db: f64) -> f64 {
    let (_, _, sx, row) = backing_lattice(wp, db);
    let rc = (0.25 * sx * sx + row * row) / (2.0 * row);
    2.0 * (rc - 0.5 * db)
}

/// Height of the backing layer's centre plane above the wall lattice's centre plane (towards
/// the grains), m. Its top touches the lowest point of the smallest grain the lattice holds,
/// resting in a lattice hole on three wall particles (centre √((R_w + r)² − s²/3) above
/// the plane): the layer fills the crevices only grains that pass the lattice could reach,
/// and leaves every contact of the held grains with the rough wall as it was.
pub fn backing_height(wp: &WallShearParams, db: f64, grain_radii: &[f64]) -> f64 {
    let (rw, s) = (0.5 * wp.wall_diameter, wp.wall_spacing);
    // The lattice hole admits spheres of radius up to s/√3 − R_w.
    let hole_r = s / 3f64.sqrt() - rw;
    let held = grain_radii
        .iter()
        .cloned()
        .filter(|&r| r > hole_r)
        .fold(f64::INFINITY, f64::min);
    let r = if held.is_finite() { held } else { hole_r };
    ((rw + r).powi(2) - s * s / 3.0).max(0.0).sqrt() - r - 0.5 * db
}

/// Whole lattice cells along x and z (an even number of rows, so the stagger is periodic).
pub fn lattice_counts(wp: &WallShearParams) -> (usize, usize) {
    let s = wp.wall_spacing;
    let row = 0.5 * 3f64.sqrt() * s;
    let nx = ((wp.size_xz[0] / s).round() as usize).max(1);
    let nz = (2 * ((wp.size_xz[1] / (2.0 * row)).round() as usize)).max(2);
    (nx, nz)
}

/// The world of a wall-shear scene: grains inserted at low φ between two walls whose gap is
/// the larger of the scene's gap and the height that insertion needs. Deterministic in the seed.
pub fn insert_between_walls(
    p: &SimParams,
    wp: &WallShearParams,
) -> Result<(World, WallLayout), SimError> {
    let mut rng = Rng::new(p.run.seed);
    let (radius, mut species) = draw_radii(&mut rng, p);
    let (nx, nz) = lattice_counts(wp);
    let s = wp.wall_spacing;
    let row = 0.5 * 3f64.sqrt() * s;
    let (lx, lz) = (nx as f64 * s, nz as f64 * row);
    let dw = wp.wall_diameter;
    let solid: f64 = radius
        .iter()
        .map(|r| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
        .sum();
    let fill = (solid / (INSERT_SOLID_FRACTION * lx * lz)).max(wp.gap);
    let bottom_y = dw;
    let top_y = bottom_y + dw + fill;
    let span = top_y - bottom_y;
    let cell = LeesEdwardsCell {
        l: [lx, CELL_HEIGHT_SPANS * span + WALL_BAND_DIAMETERS * dw, lz],
        offset: 0.0,
    };
    let r_max = radius.iter().cloned().fold(0.0, f64::max);
    let lo = bottom_y + 0.5 * dw + r_max;
    let hi = top_y - 0.5 * dw - r_max;
    let mut pos = place_between(&mut rng, &radius, &cell, [lo, hi])?;
    let mut bottom = lattice(nx, nz, s, row, bottom_y);
    let mut top = lattice(nx, nz, s, row, top_y);
    let per_wall = bottom.len();
    let mut wall_r = vec![0.5 * dw; per_wall];
    let mut backing_mass = 0.0;
    if let Some(db) = wp.backing_diameter {
        // Glued behind (and into the crevices of) each wall lattice, see `backing_height`;
        // the backing particles belong to their wall's rigid body.
        let h = backing_height(wp, db, &radius);
        let (bx, bz, sx, brow) = backing_lattice(wp, db);
        bottom.extend(lattice(bx, bz, sx, brow, bottom_y + h));
        top.extend(lattice(bx, bz, sx, brow, top_y - h));
        wall_r.resize(bottom.len(), 0.5 * db);
        backing_mass =
            p.particles.density * std::f64::consts::PI / 6.0 * db.powi(3) * (bx * bz) as f64;
    }
    let mut kind = vec![GRAIN; pos.len()];
    // Wall particles get a species of their own past the grains' (so a cohesion pair table
    // leaves them dry); with one species they share the grains' (cohesion between all pairs).
    let wall_species = p.particles.species.len() as u8;
    species.resize(pos.len() + bottom.len() + top.len(), wall_species);
    let mut all_r = radius;
    for (k, w) in [(BOTTOM_WALL, bottom), (TOP_WALL, top)] {
        kind.extend(std::iter::repeat_n(k, w.len()));
        all_r.extend_from_slice(&wall_r);
        pos.extend(w);
    }
    let rho = p.particles.density;
    let mut world = World::new(cell, pos, all_r, rho);
    world.kind = kind;
    world.species = species;
    if has_species_densities(p) {
        world.set_species_densities(|s| p.particles.species_density(s));
    }
    let grain_mass = (0..world.len())
        .filter(|&i| world.is_grain(i))
        .map(|i| 1.0 / world.inv_mass[i])
        .sum();
    world.walls = Some(WallMotion {
        top_velocity: [0.0; 3],
        bottom_y,
        top_y,
    });
    let m_wall = rho * std::f64::consts::PI / 6.0 * dw.powi(3);
    Ok((
        world,
        WallLayout {
            bottom_y,
            diameter: dw,
            per_wall,
            area: lx * lz,
            top_mass: m_wall * per_wall as f64 + backing_mass,
            size_xz: [lx, lz],
            grain_mass,
        },
    ))
}

/// How the top wall moves in y during a stage of the run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WallNormal {
    /// At rest in y.
    Fixed,
    /// Rigid body under the normal stress, Pa, its speed capped at `cap`, m/s, or at
    /// `gas_cap` while the grains push on it with less than `PREP_GAS_FRACTION` of the stress
    /// (a loose fill during preparation: no contact network to hit hard yet).
    Pressure { stress: f64, cap: f64, gas_cap: f64 },
    /// Moving down at `speed`, m/s, until its centre plane reaches `target_y`, m.
    Approach { target_y: f64, speed: f64 },
}

/// The top wall's drive in one stage (preparation: no x drive; shear: the scene's).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallControl {
    pub drive: WallDrive,
    pub normal: WallNormal,
    pub layout: WallLayout,
}

/// Contact forces on the bottom and the top wall at the last force evaluation, N.
pub fn wall_forces(w: &World, loads: &ParticleLoads) -> [V3; 2] {
    let mut f = [[0.0; 3]; 2];
    for (i, &k) in w.kind.iter().enumerate() {
        if k != GRAIN {
            let fi = loads.force[i];
            let slot = usize::from(k == TOP_WALL);
            f[slot] = add(f[slot], fi);
        }
    }
    f
}

/// The wall stage of a step: the top wall's velocity over the coming half step from the forces
/// at t (leapfrog, like the grains); returns the forces on the walls. Errors if the top wall
/// rose so far that the minimum image would pair grains across the empty band.
pub fn drive_top_wall(
    ctl: &WallControl,
    w: &mut World,
    loads: &ParticleLoads,
    dt: f64,
) -> Result<[V3; 2], SimError> {
    let f = wall_forces(w, loads);
    let ly = w.cell.l[1];
    let Some(m) = w.walls.as_mut() else {
        return Ok(f);
    };
    let lay = &ctl.layout;
    let top = f[1];
    let mut v = m.top_velocity;
    v[0] = match ctl.drive {
        WallDrive::Velocity(u) => u,
        // M dVx/dt = N f + Fx (seed 002, constant force per wall particle).
        WallDrive::Force(per) => v[0] + dt * (lay.per_wall as f64 * per + top[0]) / lay.top_mass,
    };
    v[1] = match ctl.normal {
        WallNormal::Fixed => 0.0,
        // M dVy/dt = Fy − P A, capped.
        WallNormal::Pressure {
            stress,
            cap,
            gas_cap,
        } => {
            let c = if top[1] < PREP_GAS_FRACTION * stress * lay.area {
                gas_cap
            } else {
                cap
            };
            let free = v[1] + dt * (top[1] - stress * lay.area) / lay.top_mass;
            free.clamp(-c, c)
        }
        WallNormal::Approach { target_y, speed } => -speed.min((m.top_y - target_y) / dt),
    };
    v[2] = 0.0;
    m.top_velocity = v;
    m.top_y += v[1] * dt;
    let max_span = 0.5 * ly - MIN_HALF_CELL_MARGIN_DIAMETERS * lay.diameter;
    if m.top_y - m.bottom_y > max_span {
        return Err(SimError::BlowUp {
            step: w.steps,
            particle: 0,
            what: format!(
                "the top wall rose to a span of {:.3e} m, beyond {max_span:.3e} m (half the cell height less a wall diameter): the grains dilated far more than a dense flow does (normal load too small for the drive?)",
                m.top_y - m.bottom_y
            ),
        });
    }
    Ok(f)
}

/// Wall forces and the top wall's displacement summed over the steps since the last sample
/// (the sample reports their means: far less noisy than the force of one step).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WallSums {
    /// Σ F Δt on the bottom and the top wall, N·s.
    pub impulse: [V3; 2],
    /// Σ V_top Δt, m.
    pub top_displacement: V3,
    /// Σ Δt, s.
    pub time: f64,
}

impl WallSums {
    pub fn add(&mut self, f: [V3; 2], top_velocity: V3, dt: f64) {
        for k in 0..2 {
            self.impulse[k] = axpy(self.impulse[k], dt, f[k]);
        }
        self.top_displacement = axpy(self.top_displacement, dt, top_velocity);
        self.time += dt;
    }
    /// Mean forces on the bottom and the top wall, N.
    pub fn mean_forces(&self) -> [V3; 2] {
        let inv = if self.time > 0.0 {
            1.0 / self.time
        } else {
            0.0
        };
        [scale(self.impulse[0], inv), scale(self.impulse[1], inv)]
    }
}

/// The shear-phase state of a wall-shear run that is not in the world: the gap at the start
/// of shear (the strain's unit) and the planned wall speed of the next sample interval
/// (set from the last interval's wall velocity under a force drive). Checkpointed.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WallRun {
    /// Gap between the inner wall surfaces when shear started, m.
    pub gap0: f64,
    /// Planned top-wall speed of the next interval, m/s.
    pub speed: f64,
}
