//! `rheocal plan SCENE.toml --measure`: the wall-time estimate from a rate measured on the
//! scene itself, with the physics it switches on (issue 21), instead of the nominal dry rate.
//!
//! The probe prepares the scene's packing (a periodic cell with more than
//! `PROBE_MAX_PARTICLES` grains at that many: the cost per particle-step of a DEM step does
//! not depend on N once the cell holds a few hundred grains — cell lists, no long-range
//! term), shears it `PROBE_WARMUP_STEPS` untimed, then times `steps` steps of the real step
//! function (couplings included) at the scene's own Δt. For a scene with couplings it also
//! times the same packing dry at the same Δt, alternately with the wet one, so the cost
//! factor of the physics is a ratio measured side by side. Preparation is not counted in
//! either rate (the estimate is of the shear phase, like the nominal one).

use super::CliError;
use rheocal::sim::{CellKind, SimParams, Simulation};
use serde::Serialize;
use std::time::Instant;

/// Grains of the probe's periodic cell at most (larger scenes are probed at this N).
pub const PROBE_MAX_PARTICLES: usize = 400;
/// Shear steps before timing: the packing leaves its isotropic start and the lists settle.
pub const PROBE_WARMUP_STEPS: u64 = 50;
/// Timed rounds of each case (dry and wet alternated); the best round is kept (the least
/// disturbed by the other jobs of a shared machine).
const PROBE_ROUNDS: usize = 2;

/// What the probe measured.
#[derive(Clone, Debug, Serialize)]
pub struct Measured {
    /// Grains of the probe.
    pub particles: usize,
    /// Timed steps per round.
    pub steps: u64,
    /// Particle-steps/s of the scene's physics.
    pub particle_steps_per_s: f64,
    /// Particle-steps/s of the same packing without couplings at the same Δt (None: the
    /// scene has no coupling, the rate above is the dry rate).
    pub dry_particle_steps_per_s: Option<f64>,
    /// The couplings switched on (lubrication, drag, …).
    pub couplings: Vec<String>,
    /// Wall-clock seconds the probe took (preparation included).
    pub probe_s: f64,
}

impl Measured {
    /// How many times a dry step the scene's step costs (1 for a dry scene).
    pub fn cost_factor(&self) -> f64 {
        self.dry_particle_steps_per_s
            .map_or(1.0, |dry| dry / self.particle_steps_per_s)
    }
}

/// The best of `PROBE_ROUNDS` rates of `steps` shear steps of each simulation, alternated.
fn rates(sims: &mut [&mut Simulation], steps: u64) -> Result<Vec<f64>, CliError> {
    let mut best = vec![0.0f64; sims.len()];
    for _ in 0..PROBE_ROUNDS {
        for (k, sim) in sims.iter_mut().enumerate() {
            let r = sim.shear_speed(steps).map_err(super::error::sim_error)?;
            best[k] = best[k].max(r);
        }
    }
    Ok(best)
}

/// Measure the scene's rate (and, with couplings, the dry rate of the same packing).
pub fn measure(params: &SimParams, steps: u64) -> Result<Measured, CliError> {
    if steps == 0 {
        return Err(CliError::bad("--measure needs at least 1 step"));
    }
    let start = Instant::now();
    let mut p = params.clone();
    match p.cell.kind {
        CellKind::PeriodicShear => p.particles.count = p.particles.count.min(PROBE_MAX_PARTICLES),
        CellKind::WallShear(_) => {}
        CellKind::Bed(_) => {
            return Err(CliError::bad(
                "plan --measure: a bed has no shear phase to time; run it with rheocal run",
            ))
        }
    }
    let mut wet = Simulation::new(&p).map_err(super::error::sim_error)?;
    wet.prepare().map_err(super::error::sim_error)?;
    let couplings: Vec<String> = wet.coupling_names().iter().map(|s| s.to_string()).collect();
    let mut dry_params = p.clone();
    dry_params.suspension = None;
    let mut dry = if couplings.is_empty() {
        None
    } else {
        // The same prepared packing, without the couplings, at the wet Δt.
        let mut d = Simulation::new(&dry_params).map_err(super::error::sim_error)?;
        let file =
            std::env::temp_dir().join(format!("rheocal-plan-probe-{}.json", std::process::id()));
        wet.save_packing(&file).map_err(super::error::sim_error)?;
        let loaded = d.load_packing(&file);
        let _ = std::fs::remove_file(&file);
        loaded.map_err(super::error::sim_error)?;
        d.probe_timestep(wet.timestep())
            .map_err(super::error::sim_error)?;
        Some(d)
    };
    let warm = |s: &mut Simulation| s.shear_speed(PROBE_WARMUP_STEPS).map(|_| ());
    warm(&mut wet).map_err(super::error::sim_error)?;
    let measured = match dry.as_mut() {
        Some(d) => {
            warm(d).map_err(super::error::sim_error)?;
            let r = rates(&mut [d, &mut wet], steps)?;
            (r[1], Some(r[0]))
        }
        None => (rates(&mut [&mut wet], steps)?[0], None),
    };
    Ok(Measured {
        particles: wet.particle_count(),
        steps,
        particle_steps_per_s: measured.0,
        dry_particle_steps_per_s: measured.1,
        couplings,
        probe_s: start.elapsed().as_secs_f64(),
    })
}
