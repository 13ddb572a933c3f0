//! The world of a bed (`[cell] kind = "bed"`, issue 20): a rough base of fixed grains — one
//! triangular lattice of spheres of diameter D_b touching each other, their bottoms on y = 0 —
//! periodic in x and z, and the grains inserted at random without overlap at φ = 0.3 in a band
//! above it, to rain onto it under gravity (`cells::bed`). The cell is periodic in y too, but
//! tall enough that no grain reaches its top (`BED_CELL_HEADROOM`): the base is the floor, the
//! bed's surface free.

use crate::sim::base::bed_params::BedParams;
use crate::sim::base::error::SimError;
use crate::sim::base::params::SimParams;
use crate::sim::base::rng::Rng;
use crate::sim::state::cell::LeesEdwardsCell;
use crate::sim::state::insert::{draw_radii, place_between, INSERT_SOLID_FRACTION};
use crate::sim::state::wall_lattice::lattice;
use crate::sim::state::world::{WallMotion, World, BOTTOM_WALL, GRAIN};

/// The cell is this many times the insertion band high (plus `BED_CELL_MARGIN_DIAMETERS`):
/// the settled bed is about half the band (φ 0.3 → 0.6), so a bed may expand four-fold.
pub const BED_CELL_HEADROOM: f64 = 2.0;
/// Clear height above the headroom, in mean diameters.
pub const BED_CELL_MARGIN_DIAMETERS: f64 = 10.0;

/// Where a bed's base is.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct BedLayout {
    /// Height of the base grains' tops, m (2 R_b: their bottoms touch y = 0).
    pub base_top: f64,
    /// Base area A = Lx Lz, m².
    pub area: f64,
    /// Number of base grains.
    pub base_count: usize,
}

/// The world of a bed scene. Deterministic in the seed.
pub fn insert_bed(p: &SimParams, bp: &BedParams) -> Result<(World, BedLayout), SimError> {
    let mut rng = Rng::new(p.run.seed);
    let (radius, species) = draw_radii(&mut rng, p);
    let db = bp.base_diameter;
    let row = 0.5 * 3f64.sqrt() * db;
    let nx = ((bp.size_xz[0] / db).round() as usize).max(1);
    let nz = (2 * ((bp.size_xz[1] / (2.0 * row)).round() as usize)).max(2);
    let (lx, lz) = (nx as f64 * db, nz as f64 * row);
    let solid: f64 = radius
        .iter()
        .map(|r| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
        .sum();
    let band = solid / (INSERT_SOLID_FRACTION * lx * lz);
    let r_max = radius.iter().cloned().fold(0.0, f64::max);
    let lo = db + r_max;
    let hi = lo + band;
    let ly = hi + BED_CELL_HEADROOM * band + BED_CELL_MARGIN_DIAMETERS * p.particles.diameter;
    let cell = LeesEdwardsCell {
        l: [lx, ly, lz],
        offset: 0.0,
    };
    let mut pos = place_between(&mut rng, &radius, &cell, [lo, hi])?;
    let base = lattice(nx, nz, db, row, 0.5 * db);
    let base_count = base.len();
    let mut kind = vec![GRAIN; pos.len()];
    kind.resize(pos.len() + base_count, BOTTOM_WALL);
    let mut all_species = species;
    all_species.resize(pos.len() + base_count, p.particles.species.len() as u8);
    let mut all_r = radius;
    all_r.resize(pos.len() + base_count, 0.5 * db);
    pos.extend(base);
    let mut world = World::new(cell, pos, all_r, p.particles.density);
    world.kind = kind;
    world.species = all_species;
    world.walls = Some(WallMotion {
        top_velocity: [0.0; 3],
        bottom_y: 0.5 * db,
        top_y: ly,
    });
    Ok((
        world,
        BedLayout {
            base_top: db,
            area: lx * lz,
            base_count,
        },
    ))
}
