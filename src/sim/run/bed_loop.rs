//! The time-driven loop of a bed (issue 20): a bed has no imposed strain, so its run is
//! `time` seconds of physical time in whole steps, a sample (`cells::bed::BedSample`) every
//! `sample_time`, the fluid column acting on every step (its inflow U(t) counted from the
//! run's first step), the energy bound armed, and a guard on the cell's height.

use crate::sim::base::error::SimError;
use crate::sim::cells::bed::BedSample;
use crate::sim::engine::simulation::Simulation;
use crate::sim::step::blowup::EnergyGuard;
use crate::sim::step::pipeline::Control;

/// A grain may rise to this many mean diameters below the top of the cell; above, the run
/// stops (the periodic image of the base would be next: the bed was blown out of its cell).
pub const BED_TOP_CLEARANCE_DIAMETERS: f64 = 2.0;

/// What a bed run did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BedReport {
    pub steps: u64,
    pub wall_s: f64,
}

impl Simulation {
    /// Run the bed for `time` s, sampling every `sample_time` s (rounded to whole steps).
    pub fn run_bed(
        &mut self,
        time: f64,
        sample_time: f64,
        on_sample: &mut dyn FnMut(&BedSample, &Simulation),
    ) -> Result<BedReport, SimError> {
        if !(time >= 0.0 && sample_time > 0.0) {
            return Err(SimError::BadParams(format!(
                "run.time must be ≥ 0 and run.sample_time > 0 (got {time}, {sample_time})"
            )));
        }
        let start = std::time::Instant::now();
        let geo = self.bed_geometry()?;
        let per_sample = ((sample_time / self.dt).round() as u64).max(1);
        let total = (time / self.dt).round() as u64;
        let u_max = self
            .params
            .fluid_column()
            .map_or(0.0, |c| c.inflow.max.max(c.inflow.initial));
        let g = self.params.gravity();
        let g_norm = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
        let mass = geo.solid_volume * self.params.particles.density;
        // v_ref² = 2 |g| L_y + U²: a free fall through the cell, the fluid's speed.
        self.guard = Some(EnergyGuard::new(
            mass,
            2.0 * g_norm * self.world.cell.l[1] + u_max * u_max,
        ));
        let ceiling =
            self.world.cell.l[1] - BED_TOP_CLEARANCE_DIAMETERS * self.params.particles.diameter;
        let t0 = self.world.time;
        let mut done = 0;
        let result = (|| {
            while done < total {
                let n = per_sample.min(total - done);
                self.advance(n, Control::Fixed)?;
                done += n;
                let w = &self.world;
                if let Some(i) = (0..w.len()).find(|&i| w.is_grain(i) && w.pos[i][1] > ceiling) {
                    return Err(SimError::BlowUp {
                        step: w.steps,
                        particle: w.id[i] as usize,
                        what: format!(
                            "a grain rose to y = {:.4} m, within {BED_TOP_CLEARANCE_DIAMETERS} diameters of the top of the cell ({:.4} m): the inflow blows the bed out of its cell (lower column.superficial_velocity_max, or more grains)",
                            w.pos[i][1], w.cell.l[1]
                        ),
                    });
                }
                let s = self.bed_sample(self.world.time - t0)?;
                on_sample(&s, self);
            }
            Ok(())
        })();
        self.guard = None;
        result?;
        Ok(BedReport {
            steps: done,
            wall_s: start.elapsed().as_secs_f64(),
        })
    }
}
