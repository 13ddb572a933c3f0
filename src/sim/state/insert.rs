//! Random insertion of the grains at low φ (deterministic in the seed): the radii and species
//! the scene's size distribution draws, and sequential placement without overlap in a
//! periodic cell or between two planes. Builds a `World`; imports nothing above it.

use crate::sim::base::error::SimError;
use crate::sim::base::params::SimParams;
use crate::sim::base::rng::Rng;
use crate::sim::base::vec3::*;
use crate::sim::state::cell::LeesEdwardsCell;
use crate::sim::state::world::World;

/// Solid fraction of the random insertion (well below random-sequential-addition jamming, 0.38).
pub const INSERT_SOLID_FRACTION: f64 = 0.3;
/// Random placements tried per particle before the cell is dilated (see `insert_random`).
pub const INSERT_ATTEMPTS: usize = 10_000;
/// Linear dilation of the cell when a particle finds no place (φ drops by 1 − 1/1.02³ ≈ 6 %).
pub const INSERT_GROWTH: f64 = 1.02;
/// Dilations allowed before the insertion gives up (1.02^50 ≈ 2.7: φ below 0.02).
pub const INSERT_MAX_GROWTHS: usize = 50;

/// Radii of `particles.count` grains, diameters uniform in d(1 ± polydispersity), and their
/// species: one species (all 0), or each species' count in turn, largest diameter first
/// (random sequential addition places the large spheres while there is room).
pub fn draw_radii(rng: &mut Rng, p: &SimParams) -> (Vec<f64>, Vec<u8>) {
    let pp = &p.particles;
    if pp.species.is_empty() {
        let (d, w) = (pp.diameter, pp.polydispersity);
        let r = (0..pp.count)
            .map(|_| 0.5 * d * (1.0 + w * (2.0 * rng.uniform() - 1.0)))
            .collect();
        return (r, vec![0; pp.count]);
    }
    let mut order: Vec<usize> = (0..pp.species.len()).collect();
    order.sort_by(|&a, &b| pp.species[b].diameter.total_cmp(&pp.species[a].diameter));
    let (mut radius, mut species) = (Vec::new(), Vec::new());
    for k in order {
        let s = &pp.species[k];
        for _ in 0..s.count {
            radius.push(0.5 * s.diameter * (1.0 + s.polydispersity * (2.0 * rng.uniform() - 1.0)));
            species.push(k as u8);
        }
    }
    (radius, species)
}

/// Positions without overlap for spheres of `radius` in `cell`, y drawn in
/// `[y_range[0], y_range[1])` (between the walls of a walled cell, the caller keeping the
/// range a radius clear of each wall; no growth: the walls fix the cell).
pub fn place_between(
    rng: &mut Rng,
    radius: &[f64],
    cell: &LeesEdwardsCell,
    y_range: [f64; 2],
) -> Result<Vec<V3>, SimError> {
    let r_max = radius.iter().cloned().fold(0.0, f64::max);
    let mut grid = InsertGrid::new(cell, r_max);
    let mut pos: Vec<V3> = Vec::with_capacity(radius.len());
    for i in 0..radius.len() {
        let x = place(rng, cell, y_range, &grid, &pos, radius, i).ok_or_else(|| {
            SimError::BadParams(format!(
                "could not insert particle {i} of particles.count = {} without overlap between the walls at φ = {INSERT_SOLID_FRACTION}",
                radius.len()
            ))
        })?;
        grid.push(x, i);
        pos.push(x);
    }
    Ok(pos)
}

/// Diameters uniform in d(1 ± polydispersity), positions random without overlap at φ = 0.3,
/// in a cell of the requested aspect ratio. Deterministic in `run.seed`.
///
/// Random sequential addition jams near φ = 0.38 in a large box, but in a small periodic box
/// (N ≲ 200) the space left for the last, possibly largest, spheres fluctuates and can vanish
/// before φ = 0.3. When a particle finds no place in `INSERT_ATTEMPTS` tries, the cell and
/// every placed position are scaled up by `INSERT_GROWTH` (an affine dilation keeps all gaps
/// open) and the particle tries again; the compression that follows removes the difference.
pub fn insert_random(p: &SimParams) -> Result<World, SimError> {
    let mut rng = Rng::new(p.run.seed);
    let n = p.particles.count;
    let (radius, species) = draw_radii(&mut rng, p);
    let solid: f64 = radius
        .iter()
        .map(|r| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
        .sum();
    let a = p.cell.aspect;
    let unit = (solid / INSERT_SOLID_FRACTION / (a[0] * a[1] * a[2])).cbrt();
    let mut cell = LeesEdwardsCell {
        l: [a[0] * unit, a[1] * unit, a[2] * unit],
        offset: 0.0,
    };
    let r_max = radius.iter().cloned().fold(0.0, f64::max);
    let mut grid = InsertGrid::new(&cell, r_max);
    let mut pos: Vec<V3> = Vec::with_capacity(n);
    let mut growths = 0;
    for i in 0..n {
        loop {
            let ys = [0.0, cell.l[1]];
            if let Some(x) = place(&mut rng, &cell, ys, &grid, &pos, &radius, i) {
                grid.push(x, i);
                pos.push(x);
                break;
            }
            growths += 1;
            if growths > INSERT_MAX_GROWTHS {
                return Err(SimError::BadParams(format!(
                    "could not insert particle {i} of particles.count = {n} without overlap, even at φ = {:.3}",
                    solid / cell.volume()
                )));
            }
            for k in 0..3 {
                cell.l[k] *= INSERT_GROWTH;
            }
            for x in pos.iter_mut() {
                *x = scale(*x, INSERT_GROWTH);
            }
            grid = InsertGrid::new(&cell, r_max);
            for (k, &x) in pos.iter().enumerate() {
                grid.push(x, k);
            }
        }
    }
    let mut world = World::new(cell, pos, radius, p.particles.density);
    world.species = species;
    if has_species_densities(p) {
        world.set_species_densities(|s| p.particles.species_density(s));
    }
    Ok(world)
}

/// Whether a species has a density of its own (else every mass is `particles.density`'s).
pub fn has_species_densities(p: &SimParams) -> bool {
    p.particles.species.iter().any(|s| s.density.is_some())
}

/// A hash grid of cell width ≥ 2 R_max for the insertion: an overlap can only be with a
/// sphere of the 27 surrounding cells.
struct InsertGrid {
    g: [usize; 3],
    gw: V3,
    items: Vec<Vec<u32>>,
}

impl InsertGrid {
    fn new(cell: &LeesEdwardsCell, r_max: f64) -> InsertGrid {
        let g: [usize; 3] =
            std::array::from_fn(|k| ((cell.l[k] / (2.0 * r_max)).floor() as usize).max(1));
        InsertGrid {
            g,
            gw: std::array::from_fn(|k| cell.l[k] / g[k] as f64),
            items: vec![Vec::new(); g[0] * g[1] * g[2]],
        }
    }
    fn coord(&self, x: V3) -> [usize; 3] {
        std::array::from_fn(|k| ((x[k] / self.gw[k]) as usize).min(self.g[k] - 1))
    }
    fn index(&self, c: [usize; 3]) -> usize {
        c[0] + self.g[0] * (c[1] + self.g[1] * c[2])
    }
    fn push(&mut self, x: V3, i: usize) {
        let c = self.index(self.coord(x));
        self.items[c].push(i as u32);
    }
}

/// A random position for particle i that overlaps none of the placed ones, if one is found
/// in `INSERT_ATTEMPTS` tries; y uniform in `y_range` (the whole cell: `[0, Ly]`).
fn place(
    rng: &mut Rng,
    cell: &LeesEdwardsCell,
    y_range: [f64; 2],
    grid: &InsertGrid,
    pos: &[V3],
    radius: &[f64],
    i: usize,
) -> Option<V3> {
    let g = grid.g;
    'attempt: for _ in 0..INSERT_ATTEMPTS {
        // y = y0 + u (y1 − y0): exactly u Ly for the whole cell (adding 0 is exact).
        let x: V3 = std::array::from_fn(|k| {
            let u = rng.uniform();
            if k == 1 {
                y_range[0] + u * (y_range[1] - y_range[0])
            } else {
                u * cell.l[k]
            }
        });
        let c = grid.coord(x);
        for dz in 0..3usize.min(g[2]) {
            for dy in 0..3usize.min(g[1]) {
                for dx in 0..3usize.min(g[0]) {
                    let cc = [
                        (c[0] + g[0] + dx - 1) % g[0],
                        (c[1] + g[1] + dy - 1) % g[1],
                        (c[2] + g[2] + dz - 1) % g[2],
                    ];
                    for &j in &grid.items[grid.index(cc)] {
                        let dd = cell.min_image(sub(x, pos[j as usize]));
                        let reach = radius[i] + radius[j as usize];
                        if norm2(dd) < reach * reach {
                            continue 'attempt;
                        }
                    }
                }
            }
        }
        return Some(x);
    }
    None
}
