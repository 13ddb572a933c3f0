//! The interfaces of the one shear loop (`shear_loop`): what a caller observes
//! (`ShearObserver`), how long and how often (`ShearPlan`), and the cell kind's side
//! (`ShearDrive`, implemented by `periodic_shear` and `wall_shear`).

use crate::sim::base::error::SimError;
use crate::sim::base::sample::Sample;
use crate::sim::engine::simulation::Simulation;
use crate::sim::neighbour::PairList;
use crate::sim::state::world::World;
use crate::sim::step::blowup::EnergyGuard;
use crate::sim::step::pipeline::Control;

/// What a shear phase reports besides its end, for every cell kind: the state between the
/// steps of a sample interval (walled cells take several per sample for their profiles), each
/// sample with the simulation at that moment, and a checkpoint now and then.
pub trait ShearObserver {
    /// The state between two steps of a sample interval (`ShearPlan::snapshots` per sample,
    /// the last at the sample); by default nothing.
    fn snapshot(&mut self, _w: &World, _list: &PairList) {}
    /// A sample of the cell, and the simulation right after it (outputs that keep their own
    /// cadence, e.g. particle snapshots, read it).
    fn sample(&mut self, s: &Sample, sim: &Simulation) -> Result<(), SimError>;
    /// The simulation at a checkpoint (right after a sample).
    fn checkpoint(&mut self, _sim: &Simulation) -> Result<(), SimError> {
        Ok(())
    }
}

/// A plain sample callback as an observer without checkpoints.
pub(crate) struct SampleFn<'a>(pub &'a mut dyn FnMut(&Sample));

impl ShearObserver for SampleFn<'_> {
    fn sample(&mut self, s: &Sample, _sim: &Simulation) -> Result<(), SimError> {
        (self.0)(s);
        Ok(())
    }
}

/// How long a shear phase lasts and how often it reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShearPlan {
    /// Shear strain of the whole shear phase, counted from its start (a simulation restored
    /// from a checkpoint goes on where it stopped).
    pub strain: f64,
    /// Strain between samples.
    pub sample_strain: f64,
    /// Strain between checkpoints (∞ for none; none at the very end).
    pub checkpoint_strain: f64,
    /// Observer snapshots per sample interval, evenly spaced, the last at the sample.
    pub snapshots: u64,
}

/// The cell kind's side of the one shear loop (`Simulation::shear`): how long the next
/// sample interval is, what drives the cell, what a sample is, and when a checkpoint is due.
/// Intervals follow from the saved shear-phase state alone, so an interrupted and resumed
/// run samples and checkpoints on the same steps.
pub(crate) trait ShearDrive {
    /// Steps of the next sample interval; 0 when the phase is over.
    fn next_interval(&mut self, sim: &Simulation) -> u64;
    /// What moves the cell during the interval.
    fn control(&self) -> Control;
    /// Called before the interval's first step.
    fn begin_interval(&mut self, _sim: &mut Simulation) {}
    /// The interval of `steps` is over: advance the shear-phase clocks, take the sample.
    fn end_interval(&mut self, sim: &mut Simulation, steps: u64) -> Result<Sample, SimError>;
    /// Whether a checkpoint is due after the interval that began at strain `before`.
    fn checkpoint_due(&self, sim: &Simulation, before: f64) -> bool;
    /// The energy bound of this phase.
    fn energy_guard(&self, sim: &Simulation) -> EnergyGuard;
}
