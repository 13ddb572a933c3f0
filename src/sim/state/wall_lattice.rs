//! The wall-shear cell's geometry: two walls normal to y, each a triangular lattice of glued
//! spheres (diameter D, centre spacing s ≥ D; seed 002 used D = 2d), periodic in x and z,
//! optionally backed by a fine lattice of glued spheres (`cell.backing_diameter`) that grains
//! small enough to pass the coarse lattice cannot cross (a flat plate behind glued beads, in
//! particles: no other contact type is needed; wall particles are never paired with each
//! other); and the world of a wall-shear scene, its grains inserted at low φ between them.
//! (The top wall's drive is `wall_drive`.)
//!
//! Non-periodicity in y without touching the periodic cell: the Lees–Edwards cell (offset 0,
//! γ̇ = 0) is made taller than twice the wall-to-wall span, so a minimum image never crosses
//! the empty band above the top wall; the top wall may rise until
//! `wall_drive::MIN_HALF_CELL_MARGIN_DIAMETERS` wall diameters below Ly/2.

use crate::sim::base::error::SimError;
use crate::sim::base::params::{SimParams, WallShearParams};
use crate::sim::base::rng::Rng;
use crate::sim::base::vec3::*;
use crate::sim::state::cell::LeesEdwardsCell;
use crate::sim::state::insert::{
    draw_radii, has_species_densities, place_between, INSERT_SOLID_FRACTION,
};
use crate::sim::state::world::{WallMotion, World, BOTTOM_WALL, GRAIN, TOP_WALL};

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

/// The cell height is this × the initial wall-to-wall span (centre plane to centre plane),
/// plus `WALL_BAND_DIAMETERS` wall diameters: a minimum image then never crosses the band.
pub const CELL_HEIGHT_SPANS: f64 = 2.0;
pub const WALL_BAND_DIAMETERS: f64 = 4.0;

/// The centre positions of one triangular lattice wall at height y (rows along x, staggered
/// by half a spacing every other row along z).
pub(crate) fn lattice(nx: usize, nz: usize, s: f64, row: f64, y: f64) -> Vec<V3> {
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
    // The centres go between the inner wall surfaces less the largest radius on each side:
    // the layer holds `INSERT_SOLID_FRACTION` over that band, not over the whole gap (which
    // would ask for φ ≈ 0.33–0.38 in a gap of 10–20 grains and jam the insertion).
    let r_max = radius.iter().cloned().fold(0.0, f64::max);
    let fill = (solid / (INSERT_SOLID_FRACTION * lx * lz) + 2.0 * r_max).max(wp.gap);
    let bottom_y = dw;
    let top_y = bottom_y + dw + fill;
    let span = top_y - bottom_y;
    let cell = LeesEdwardsCell {
        l: [lx, CELL_HEIGHT_SPANS * span + WALL_BAND_DIAMETERS * dw, lz],
        offset: 0.0,
    };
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
