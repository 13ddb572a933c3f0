//! Saturating a dry packing: the whole state of a simulation run without fluid (its grains,
//! contact springs, walls and clocks, as a checkpoint holds them) taken into a simulation
//! whose scene adds the fluid, as a laboratory saturates a sample it has prepared and
//! preloaded dry. The fluid's couplings start fresh at the next step.

use crate::sim::base::error::SimError;
use crate::sim::engine::simulation::Simulation;

impl Simulation {
    /// Take the state of `dry` (a simulation of the same grains, contacts and cell, with no
    /// fluid) into this one. Δt is derived again: the fluid's couplings may need a shorter
    /// one. Errors, naming what differs, if the two scenes disagree on anything but the
    /// fluid, if `dry` has a fluid, or if it has taken no step yet.
    pub fn saturate_from(&mut self, dry: &Simulation) -> Result<(), SimError> {
        let (a, b) = (&dry.params, &self.params);
        let differs = [
            ("particles", a.particles != b.particles),
            ("contact", a.contact != b.contact),
            ("cell", a.cell != b.cell),
        ];
        if let Some((what, _)) = differs.iter().find(|(_, d)| *d) {
            return Err(SimError::BadParams(format!(
                "saturate: the dry scene's [{what}] differs from this scene's"
            )));
        }
        if a.suspension.is_some() {
            return Err(SimError::BadParams(
                "saturate: the packing to saturate already has a fluid".into(),
            ));
        }
        if dry.world.steps == 0 {
            return Err(SimError::BadParams(
                "saturate: the packing to saturate has taken no step yet (prepare it first)".into(),
            ));
        }
        let names = self.coupling_names();
        self.restore(dry.state().with_fresh_couplings(&names))
            .map_err(|e| SimError::BadParams(format!("saturate: {e}")))?;
        self.pipe.invalidate();
        self.derive_timestep();
        Ok(())
    }
}
