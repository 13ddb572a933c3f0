//! The one shear loop of every cell kind: sample intervals as the cell's drive plans them
//! (`periodic_shear::PeriodicDrive`, `wall_shear::WallShearDrive`), observer snapshots within
//! each, a sample after each, a checkpoint when due, and the energy bound (`blowup`) armed
//! over the whole phase.

use crate::sim::base::error::SimError;
use crate::sim::base::sample::{Sample, ShearReport};
use crate::sim::cells::periodic::PeriodicDrive;
use crate::sim::cells::wall_shear::WallShearDrive;
use crate::sim::engine::shear_drive::{SampleFn, ShearDrive, ShearObserver, ShearPlan};
use crate::sim::engine::simulation::Simulation;
use std::time::Instant;

impl Simulation {
    /// Shear for `strain` more, calling `on_sample` every `sample_strain`.
    pub fn run_shear(
        &mut self,
        strain: f64,
        sample_strain: f64,
        on_sample: &mut dyn FnMut(&Sample),
    ) -> Result<ShearReport, SimError> {
        let total = if self.walls.is_some() {
            // The wall cell's strain is measured (the top wall's displacement over the gap).
            self.shear_strain + strain
        } else {
            // Whole steps at the imposed rate from where the shear phase is now.
            let step_strain = self.params.control.shear_rate * self.dt;
            ((strain / step_strain).round() + self.shear_steps as f64) * step_strain
        };
        let plan = ShearPlan {
            strain: total,
            sample_strain,
            checkpoint_strain: f64::INFINITY,
            snapshots: 1,
        };
        self.shear(&plan, &mut SampleFn(on_sample))
    }

    /// Shear until the shear phase has lasted `strain` in all (counted from its start, so a
    /// simulation restored from a checkpoint goes on where it stopped), with a sample every
    /// `sample_strain` and a checkpoint every `checkpoint_strain` (rounded to whole samples;
    /// none at the very end). Samples and checkpoints fall on the same steps whether or not
    /// the run was interrupted, so a resumed run is bit-identical to an uninterrupted one.
    pub fn continue_shear(
        &mut self,
        strain: f64,
        sample_strain: f64,
        checkpoint_strain: f64,
        observer: &mut dyn ShearObserver,
    ) -> Result<ShearReport, SimError> {
        let plan = ShearPlan {
            strain,
            sample_strain,
            checkpoint_strain,
            snapshots: 1,
        };
        self.shear(&plan, observer)
    }

    /// The one shear loop of every cell kind: sample intervals as the cell's drive plans them
    /// (`periodic_shear`, `wall_shear`), observer snapshots within each, a sample after each,
    /// a checkpoint when due, and the energy bound (`blowup`) checked after every step.
    pub fn shear(
        &mut self,
        plan: &ShearPlan,
        observer: &mut dyn ShearObserver,
    ) -> Result<ShearReport, SimError> {
        if !(plan.strain >= 0.0 && plan.sample_strain > 0.0) {
            return Err(SimError::BadParams(format!(
                "run.strain must be ≥ 0 and run.sample_strain > 0 (got {}, {})",
                plan.strain, plan.sample_strain
            )));
        }
        let mut drive: Box<dyn ShearDrive> = if self.walls.is_some() {
            Box::new(WallShearDrive::new(self, plan)?)
        } else {
            Box::new(PeriodicDrive::new(self, plan)?)
        };
        let start = Instant::now();
        let first = self.shear_steps;
        self.guard = Some(drive.energy_guard(self));
        let result = self.shear_loop(drive.as_mut(), plan.snapshots, observer);
        self.guard = None;
        result?;
        Ok(ShearReport {
            steps: self.shear_steps.saturating_sub(first),
            wall_s: start.elapsed().as_secs_f64(),
        })
    }

    fn shear_loop(
        &mut self,
        drive: &mut dyn ShearDrive,
        snapshots: u64,
        observer: &mut dyn ShearObserver,
    ) -> Result<(), SimError> {
        loop {
            let steps = drive.next_interval(self);
            if steps == 0 {
                return Ok(());
            }
            let before = self.shear_strain;
            let parts = snapshots.clamp(1, steps);
            drive.begin_interval(self);
            for k in 0..parts {
                self.advance(steps * (k + 1) / parts - steps * k / parts, drive.control())?;
                observer.snapshot(&self.world, &self.pipe.list);
            }
            let s = drive.end_interval(self, steps)?;
            observer.sample(&s, self)?;
            if drive.checkpoint_due(self, before) {
                observer.checkpoint(self)?;
            }
        }
    }
}
