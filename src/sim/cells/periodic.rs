//! The periodic Lees–Edwards cell's side of the shear loop (`simulation::ShearDrive`): the
//! imposed shear rate, σyy held by the cell height (or fixed edges at imposed volume), sample
//! intervals of whole steps that end on multiples of `run.sample_strain` counted from the
//! start of the shear phase, and checkpoints on whole samples.

use crate::sim::base::error::SimError;
use crate::sim::base::params::Target;
use crate::sim::base::sample::Sample;
use crate::sim::control::barostat::{Barostat, STIFFNESS_SMOOTHING_STRAIN};
use crate::sim::engine::shear_drive::{ShearDrive, ShearPlan};
use crate::sim::engine::simulation::{Simulation, SHEAR_DILATION_CAP};
use crate::sim::step::blowup::EnergyGuard;
use crate::sim::step::pipeline::Control;

/// The shear drive of the periodic cell.
pub(crate) struct PeriodicDrive {
    control: Control,
    /// Shear-phase steps in all.
    total: u64,
    /// Steps per sample and per checkpoint.
    every: u64,
    checkpoint_every: u64,
    /// Strain per step γ̇ Δt.
    step_strain: f64,
}

impl PeriodicDrive {
    /// The drive for `plan`; sets the world's shear rate to the imposed one.
    pub(crate) fn new(sim: &mut Simulation, plan: &ShearPlan) -> Result<PeriodicDrive, SimError> {
        let rate = sim.params.control.shear_rate;
        if !(rate > 0.0 && rate.is_finite()) {
            return Err(SimError::BadParams(format!(
                "control.shear_rate must be positive to shear (got {rate})"
            )));
        }
        if sim.world.shear_rate != rate {
            // Peculiar velocities unchanged: the lab velocities take the affine profile γ̇ y.
            sim.world.shear_rate = rate;
            sim.pipe.invalidate();
        }
        let control = match sim.params.control.target {
            Target::Pressure(p) => {
                let d = sim.params.particles.diameter;
                let rho = sim.params.particles.density;
                Control::NormalStress(Barostat {
                    gain: sim.params.control.pressure_gain,
                    target: p,
                    rate_cap: SHEAR_DILATION_CAP * (p / rho).sqrt() / d,
                    density: rho,
                    stiffness_smoothing: STIFFNESS_SMOOTHING_STRAIN / rate,
                })
            }
            Target::SolidFraction(_) => Control::Fixed,
        };
        let step_strain = rate * sim.dt;
        let total = (plan.strain / step_strain).round();
        if !(total >= 0.0) {
            return Err(SimError::BadParams(format!(
                "run.strain must be ≥ 0 (got {})",
                plan.strain
            )));
        }
        let every = ((plan.sample_strain / step_strain).round() as u64).max(1);
        let samples_per_checkpoint =
            (plan.checkpoint_strain / (every as f64 * step_strain)).round();
        Ok(PeriodicDrive {
            control,
            total: total as u64,
            every,
            checkpoint_every: every.saturating_mul((samples_per_checkpoint as u64).max(1)),
            step_strain,
        })
    }
}

impl ShearDrive for PeriodicDrive {
    fn next_interval(&mut self, sim: &Simulation) -> u64 {
        let done = sim.shear_steps;
        if done >= self.total {
            return 0;
        }
        // Intervals end on multiples of `every` counted from the start of the shear phase.
        (self.every - done % self.every).min(self.total - done)
    }

    fn control(&self) -> Control {
        self.control
    }

    fn end_interval(&mut self, sim: &mut Simulation, steps: u64) -> Result<Sample, SimError> {
        sim.shear_steps += steps;
        sim.shear_time += steps as f64 * sim.dt;
        sim.shear_strain += steps as f64 * self.step_strain;
        sim.sample_now()
    }

    fn checkpoint_due(&self, sim: &Simulation, _before: f64) -> bool {
        sim.shear_steps % self.checkpoint_every == 0 && sim.shear_steps < self.total
    }

    fn energy_guard(&self, sim: &Simulation) -> EnergyGuard {
        EnergyGuard::for_shear(&sim.world, &sim.pipe.contact, &sim.params)
    }
}
