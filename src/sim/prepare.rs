//! Preparation: validation of the plain parameters, random insertion at low φ, and
//! isotropic compression to the target.
//!
//! Protocol (friction kept as in the scene throughout, so the packing is the one the
//! frictional material builds itself; shear then finds its own steady state):
//! - Pressure target P: all three edges follow the mean-pressure barostat (`barostat`) with
//!   the scene's gain, the free (gas) compression capped at `PREP_RATE_CAP` √(P/ρs)/d, until
//!   |p/P − 1| < `PREP_PRESSURE_TOL` and the kinetic energy per particle is below
//!   `PREP_KE_TOL`·P d³ (or `PREP_MAX_INERTIAL_TIMES` inertial times d√(ρs/P) have passed).
//!   Shear then hands over to the σyy controller.
//! - Solid-fraction target φ*: all edges shrink at `PREP_VOLUME_RATE`/t_c until φ*, the cell
//!   is set to φ* exactly, and the packing relaxes at fixed volume until its kinetic energy per
//!   particle is below `PREP_KE_TOL`·p d³ (p its mean pressure), or `PREP_RELAX_COLLISION_TIMES`.

use super::cell::LeesEdwardsCell;
use super::params::{ElasticModel, SimParams, Target};
use super::pipeline::Control;
use super::rng::Rng;
use super::simulation::{PrepReport, SimError, Simulation, MAX_TIMESTEP_FRACTION};
use super::vec3::*;
use super::world::World;
use std::time::Instant;

/// Solid fraction of the random insertion (well below random-sequential-addition jamming, 0.38).
pub const INSERT_SOLID_FRACTION: f64 = 0.3;
/// Random placements tried per particle before the cell is dilated (see `insert_random`).
pub const INSERT_ATTEMPTS: usize = 10_000;
/// Linear dilation of the cell when a particle finds no place (φ drops by 1 − 1/1.02³ ≈ 6 %).
pub const INSERT_GROWTH: f64 = 1.02;
/// Dilations allowed before the insertion gives up (1.02^50 ≈ 2.7: φ below 0.02).
pub const INSERT_MAX_GROWTHS: usize = 50;
/// Free-compression cap during pressure preparation, in units of √(P/ρs)/d.
pub const PREP_RATE_CAP: f64 = 0.02;
/// Relative pressure tolerance that ends pressure preparation.
pub const PREP_PRESSURE_TOL: f64 = 0.01;
/// Kinetic energy per particle, in units of (stress) × d³, that counts as relaxed.
pub const PREP_KE_TOL: f64 = 1e-5;
/// Give up converging a pressure preparation after this many inertial times d√(ρs/P).
pub const PREP_MAX_INERTIAL_TIMES: f64 = 200.0;
/// Compression rate of a solid-fraction preparation, per collision time.
pub const PREP_VOLUME_RATE: f64 = 1e-3;
/// Longest relaxation at fixed volume, in collision times.
pub const PREP_RELAX_COLLISION_TIMES: f64 = 2000.0;
/// Steps between two convergence checks.
pub const PREP_CHECK_STEPS: u64 = 200;

fn bad(msg: String) -> Result<(), SimError> {
    Err(SimError::BadParams(msg))
}

/// Refuse parameters the engine cannot run with, naming the scene key.
pub fn validate(p: &SimParams) -> Result<(), SimError> {
    let pos = |x: f64| x > 0.0 && x.is_finite();
    if p.particles.count < 2 {
        return bad(format!(
            "particles.count = {} (need at least 2)",
            p.particles.count
        ));
    }
    if !pos(p.particles.diameter) {
        return bad(format!(
            "particles.diameter = {} (must be positive)",
            p.particles.diameter
        ));
    }
    if !(0.0..1.0).contains(&p.particles.polydispersity) {
        return bad(format!(
            "particles.polydispersity = {} (must be in [0, 1))",
            p.particles.polydispersity
        ));
    }
    if !pos(p.particles.density) {
        return bad(format!(
            "particles.density = {} (must be positive)",
            p.particles.density
        ));
    }
    let c = &p.contact;
    if !(c.restitution > 0.0 && c.restitution <= 1.0) {
        return bad(format!(
            "contact.restitution = {} (must be in (0, 1])",
            c.restitution
        ));
    }
    if !(c.friction >= 0.0 && c.friction.is_finite()) {
        return bad(format!("contact.friction = {} (must be ≥ 0)", c.friction));
    }
    if !(c.rolling_friction >= 0.0 && c.rolling_friction.is_finite()) {
        return bad(format!(
            "contact.rolling_friction = {} (must be ≥ 0)",
            c.rolling_friction
        ));
    }
    match c.model {
        ElasticModel::Linear {
            kn,
            tangential_ratio,
            tangential_damping_ratio,
        } => {
            if !pos(kn) {
                return bad(format!(
                    "contact.normal_stiffness = {kn} (must be positive)"
                ));
            }
            if !(tangential_ratio >= 0.0 && tangential_ratio.is_finite()) {
                return bad(format!(
                    "contact.tangential_ratio = {tangential_ratio} (must be ≥ 0)"
                ));
            }
            if !(tangential_damping_ratio >= 0.0 && tangential_damping_ratio.is_finite()) {
                return bad(format!(
                    "contact.tangential_damping_ratio = {tangential_damping_ratio} (must be ≥ 0)"
                ));
            }
        }
        ElasticModel::HertzMindlin {
            youngs_modulus,
            poisson_ratio,
        } => {
            if !pos(youngs_modulus) {
                return bad(format!(
                    "contact.youngs_modulus = {youngs_modulus} (must be positive)"
                ));
            }
            if !(poisson_ratio > -1.0 && poisson_ratio < 0.5) {
                return bad(format!(
                    "contact.poisson_ratio = {poisson_ratio} (must be in (-1, 0.5))"
                ));
            }
        }
    }
    if p.cell.aspect.iter().any(|&a| !pos(a)) {
        return bad(format!(
            "cell.aspect = {:?} (must be positive)",
            p.cell.aspect
        ));
    }
    let ctl = &p.control;
    if !(ctl.shear_rate >= 0.0 && ctl.shear_rate.is_finite()) {
        return bad(format!(
            "control.shear_rate = {} (must be ≥ 0)",
            ctl.shear_rate
        ));
    }
    match ctl.target {
        Target::Pressure(x) if !pos(x) => {
            return bad(format!("control.pressure = {x} (must be positive)"))
        }
        Target::SolidFraction(x) if !(x > 0.0 && x < 0.74) => {
            return bad(format!(
                "control.solid_fraction = {x} (must be in (0, 0.74))"
            ))
        }
        _ => {}
    }
    if !pos(ctl.pressure_gain) {
        return bad(format!(
            "control.pressure_gain = {} (must be positive)",
            ctl.pressure_gain
        ));
    }
    let f = p.run.timestep_fraction;
    if !(f > 0.0 && f <= MAX_TIMESTEP_FRACTION) {
        return bad(format!(
            "run.timestep_fraction = {f}: must be in (0, {MAX_TIMESTEP_FRACTION}] (Δt / binary collision time; above 0.1 is already inaccurate)"
        ));
    }
    Ok(())
}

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

/// Kinetic energy per particle at the last step, J.
fn kinetic_per_particle(sim: &Simulation) -> f64 {
    let k = &sim.pipe.kinetic;
    (k.trans_energy() + k.rot_energy) / sim.world.len() as f64
}

fn mean_pressure(sim: &Simulation) -> f64 {
    let s = sim.pipe.stress(&sim.world);
    (s[0][0] + s[1][1] + s[2][2]) / 3.0
}

/// Compress isotropically to the target (see the module doc).
pub fn prepare(sim: &mut Simulation) -> Result<PrepReport, SimError> {
    let start = Instant::now();
    let first_step = sim.world.steps;
    sim.world.shear_rate = 0.0;
    sim.pipe.invalidate_and_resort();
    let d = sim.params.particles.diameter;
    let rho = sim.params.particles.density;
    match sim.params.control.target {
        Target::Pressure(p) => {
            let t_inertial = d * (rho / p).sqrt();
            let b = super::barostat::Barostat {
                gain: sim.params.control.pressure_gain,
                target: p,
                rate_cap: PREP_RATE_CAP / t_inertial,
                density: rho,
                stiffness_smoothing: 0.0,
            };
            let max_steps = (PREP_MAX_INERTIAL_TIMES * t_inertial / sim.dt) as u64;
            while sim.world.steps - first_step < max_steps {
                sim.advance(PREP_CHECK_STEPS, Control::Isotropic(b))?;
                let relaxed = kinetic_per_particle(sim) < PREP_KE_TOL * p * d.powi(3);
                if relaxed && (mean_pressure(sim) / p - 1.0).abs() < PREP_PRESSURE_TOL {
                    break;
                }
            }
        }
        Target::SolidFraction(phi) => {
            let rate = PREP_VOLUME_RATE / sim.collision_time();
            while sim.world.solid_fraction() < phi {
                sim.advance(1, Control::IsotropicRate(-rate))?;
            }
            // Land on φ* exactly.
            let s = (sim.world.solid_fraction() / phi).cbrt();
            let w = sim.world_mut();
            for a in 0..3 {
                w.cell.l[a] *= s;
            }
            for x in w.pos.iter_mut() {
                *x = scale(*x, s);
            }
            let max_steps = (PREP_RELAX_COLLISION_TIMES * sim.collision_time() / sim.dt) as u64;
            let relax_start = sim.world.steps;
            while sim.world.steps - relax_start < max_steps {
                sim.advance(PREP_CHECK_STEPS, Control::Fixed)?;
                if kinetic_per_particle(sim) < PREP_KE_TOL * mean_pressure(sim).abs() * d.powi(3) {
                    break;
                }
            }
        }
    }
    Ok(PrepReport {
        steps: sim.world.steps - first_step,
        wall_s: start.elapsed().as_secs_f64(),
        solid_fraction: sim.world.solid_fraction(),
        pressure: mean_pressure(sim),
    })
}
