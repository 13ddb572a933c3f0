//! Checkpoints in process (issue 8): a shear run stopped at a checkpoint and restored from its
//! bytes into a new `Simulation` goes on bit for bit like the uninterrupted run (samples and
//! final state), while re-building the neighbour list on load — the shortcut — does not;
//! damaged checkpoint bytes are refused; the energy bound stops a run that gains energy, and
//! leaves the last good checkpoint and the one before it as they were.
use crate::dem_support;
use dem_support::*;
use rheocal::sim::blowup::ENERGY_BOUND_FACTOR;
use rheocal::sim::checkpoint::{Checkpoint, RunClock};
use rheocal::sim::ShearObserver;
use rheocal::sim::*;

const STRAIN: f64 = 0.6;
const SAMPLE_STRAIN: f64 = 0.02;
const CHECKPOINT_STRAIN: f64 = 0.25;

fn params() -> SimParams {
    let mut p = dense_linear(300, 1e4, 1000.0, 0.1, 11);
    p.run.threads = 2;
    p
}

fn prepared() -> Simulation {
    let mut sim = Simulation::new(&params()).unwrap();
    sim.prepare().unwrap();
    sim
}

/// Collects samples; with `stop`, keeps the first checkpoint's bytes and ends the run there.
struct Observer {
    samples: Vec<Sample>,
    stop: bool,
    saved: Option<Vec<u8>>,
}

impl ShearObserver for Observer {
    fn sample(&mut self, s: &Sample, _sim: &Simulation) -> Result<(), SimError> {
        self.samples.push(s.clone());
        Ok(())
    }
    fn checkpoint(&mut self, sim: &Simulation) -> Result<(), SimError> {
        let c = Checkpoint {
            scene_hash: "test".into(),
            state: sim.state(),
            samples: self.samples.clone(),
            clock: RunClock::default(),
            observer: (),
        };
        self.saved = Some(c.encode()?);
        if self.stop {
            return Err(SimError::Io("stopped at the checkpoint".into()));
        }
        Ok(())
    }
}

fn observer(stop: bool) -> Observer {
    Observer {
        samples: Vec::new(),
        stop,
        saved: None,
    }
}

/// Every bit of the particle state, in global-id order.
fn state_bits(sim: &Simulation) -> Vec<u64> {
    let w = sim.world();
    let mut order: Vec<usize> = (0..w.len()).collect();
    order.sort_by_key(|&k| w.id[k]);
    order
        .iter()
        .flat_map(|&k| w.pos[k].iter().chain(&w.vel[k]).chain(&w.omega[k]))
        .chain(&w.cell.l)
        .chain(std::iter::once(&w.cell.offset))
        .map(|x| x.to_bits())
        .collect()
}

fn sample_bits(s: &[Sample]) -> Vec<u64> {
    s.iter()
        .flat_map(|x| {
            let mut v = vec![x.strain, x.solid_fraction, x.coordination, x.kinetic_energy];
            v.extend(x.stress().iter().flatten());
            v.extend(x.cell);
            v
        })
        .map(f64::to_bits)
        .collect()
}

/// The run stopped at its first checkpoint, restored from the checkpoint's bytes.
fn restored() -> (Simulation, Vec<Sample>) {
    let mut sim = prepared();
    let mut obs = observer(true);
    let stop = sim.continue_shear(STRAIN, SAMPLE_STRAIN, CHECKPOINT_STRAIN, &mut obs);
    assert!(matches!(stop, Err(SimError::Io(_))), "{stop:?}");
    let c = Checkpoint::<()>::decode(&obs.saved.expect("a checkpoint was written")).unwrap();
    assert_eq!(c.samples, obs.samples);
    let mut again = Simulation::with_world(&params(), c.state.world().clone()).unwrap();
    again.restore(c.state).unwrap();
    (again, c.samples)
}

#[test]
fn a_run_restored_from_a_checkpoint_is_bit_identical_to_the_uninterrupted_one() {
    let mut whole = prepared();
    let mut obs = observer(false);
    whole
        .continue_shear(STRAIN, SAMPLE_STRAIN, CHECKPOINT_STRAIN, &mut obs)
        .unwrap();
    // Re-sorts (every RESORT_EVERY_BUILDS builds) and rebuilds happen on both sides of the cut.
    assert!(whole.list_builds() > 2 * rheocal::sim::pipeline::RESORT_EVERY_BUILDS);
    let (mut resumed, mut samples) = restored();
    // The first checkpoint comes after 13 samples (0.25 / 0.02 rounded), of the whole run's
    // 30 (31 when the step count rounds so that a short last sample is left).
    assert_eq!(samples.len(), 13);
    assert!((30..=31).contains(&obs.samples.len()));
    let steps_at_cut = resumed.shear_steps();
    let mut rest = observer(false);
    resumed
        .continue_shear(STRAIN, SAMPLE_STRAIN, CHECKPOINT_STRAIN, &mut rest)
        .unwrap();
    samples.extend(rest.samples);
    assert_eq!(sample_bits(&samples), sample_bits(&obs.samples));
    assert_eq!(state_bits(&resumed), state_bits(&whole));
    assert_eq!(resumed.shear_steps(), whole.shear_steps());
    assert!(steps_at_cut > 0 && steps_at_cut < whole.shear_steps());
}

#[test]
fn rebuilding_the_pair_list_on_load_instead_changes_the_trajectory() {
    let mut whole = prepared();
    whole
        .continue_shear(STRAIN, SAMPLE_STRAIN, f64::INFINITY, &mut observer(false))
        .unwrap();
    let (mut shortcut, _) = restored();
    // Forces recomputed and the skin bookkeeping reset: the next rebuilds and re-sorts move.
    shortcut.world_mut();
    shortcut
        .continue_shear(STRAIN, SAMPLE_STRAIN, f64::INFINITY, &mut observer(false))
        .unwrap();
    assert_ne!(state_bits(&shortcut), state_bits(&whole));
}

#[test]
fn damaged_checkpoint_bytes_are_refused_with_the_reason() {
    let mut sim = prepared();
    let mut obs = observer(false);
    sim.continue_shear(0.1, SAMPLE_STRAIN, 0.04, &mut obs)
        .unwrap();
    let good = obs.saved.unwrap();
    assert!(Checkpoint::<()>::decode(&good).is_ok());
    let mut flipped = good.clone();
    let mid = flipped.len() / 2;
    flipped[mid] ^= 0x10;
    assert!(Checkpoint::<()>::decode(&flipped)
        .unwrap_err()
        .contains("checksum"));
    let truncated = &good[..good.len() - 7];
    assert!(Checkpoint::<()>::decode(truncated)
        .unwrap_err()
        .contains("truncated"));
    let mut version = good.clone();
    version[8] = 99;
    assert!(Checkpoint::<()>::decode(&version)
        .unwrap_err()
        .contains("format 99"));
    assert!(Checkpoint::<()>::decode(b"RHEOCKPT")
        .unwrap_err()
        .contains("magic"));
    assert!(Checkpoint::<()>::decode(&[0u8; 100])
        .unwrap_err()
        .contains("magic"));
}

/// Every 10th particle (local indices) and a speed along z (no streaming motion) of 0.4
/// radius per step, just below the runaway check (half a radius): only the energy bound
/// can stop this.
fn energy_kick(sim: &Simulation) -> (Vec<usize>, Vec<f64>) {
    let w = sim.world();
    let kicked: Vec<usize> = (0..w.len()).step_by(10).collect();
    let speeds = kicked
        .iter()
        .map(|&k| 0.4 * w.radius[k] / sim.timestep())
        .collect();
    (kicked, speeds)
}

fn apply_kick(sim: &mut Simulation, kicked: &[usize], speeds: &[f64]) {
    let w = sim.world_mut();
    for (&k, &v) in kicked.iter().zip(speeds) {
        w.vel[k] = [0.0, 0.0, v];
    }
}

#[test]
fn the_energy_bound_stops_a_run_that_gains_energy_within_one_step() {
    let p = params();
    let mut sim = prepared();
    sim.run_shear(0.05, 0.01, &mut |_| {}).unwrap();
    let (kicked, speeds) = energy_kick(&sim);
    let w = sim.world();
    let dt = sim.timestep();
    let speed = |k: usize| 0.4 * w.radius[k] / dt;
    let energy = |k: usize| 0.5 * speed(k).powi(2) / w.inv_mass[k];
    let injected: f64 = kicked.iter().map(|&k| energy(k)).sum();
    let top = *kicked
        .iter()
        .max_by(|&&a, &&b| energy(a).total_cmp(&energy(b)))
        .unwrap();
    let top_id = w.id[top] as usize;
    let total_mass: f64 = w.inv_mass.iter().map(|m| 1.0 / m).sum();
    let target = match p.control.target {
        Target::Pressure(t) => t,
        _ => unreachable!(),
    };
    // The bound with twice the target as the contact pressure (an upper estimate of it).
    let v_ref2 = (p.control.shear_rate * w.cell.l[1]).powi(2) + 2.0 * target / p.particles.density;
    let bound = ENERGY_BOUND_FACTOR * 0.5 * total_mass * v_ref2;
    assert!(injected > 5.0 * bound, "the kick must exceed the bound");
    let step = sim.world().steps;
    apply_kick(&mut sim, &kicked, &speeds);
    match sim.run_shear(0.05, 0.01, &mut |_| {}) {
        Err(SimError::BlowUp {
            step: at,
            particle,
            what,
        }) => {
            assert_eq!(at, step + 1);
            assert_eq!(particle, top_id);
            assert!(what.contains("kinetic energy") && what.contains("timestep_fraction"));
        }
        other => panic!("expected the energy bound to stop the run, got {other:?}"),
    }
}

/// Writes every checkpoint to `path` with the engine's atomic save (the one before kept).
struct FileObserver {
    path: std::path::PathBuf,
    samples: Vec<Sample>,
    written: usize,
}

impl ShearObserver for FileObserver {
    fn sample(&mut self, s: &Sample, _sim: &Simulation) -> Result<(), SimError> {
        self.samples.push(s.clone());
        Ok(())
    }
    fn checkpoint(&mut self, sim: &Simulation) -> Result<(), SimError> {
        self.written += 1;
        Checkpoint {
            scene_hash: "test".into(),
            state: sim.state(),
            samples: self.samples.clone(),
            clock: RunClock::default(),
            observer: (),
        }
        .save(&self.path)
    }
}

#[test]
fn a_blow_up_leaves_the_last_good_checkpoint_and_the_one_before_it_in_place() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("dem_checkpoint_blowup");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("checkpoint.bin");
    let previous = rheocal::sim::checkpoint::previous_path(&path);
    let mut sim = prepared();
    let mut obs = FileObserver {
        path: path.clone(),
        samples: Vec::new(),
        written: 0,
    };
    // Checkpoints at strains 0.04 and 0.08 of 0.1.
    sim.continue_shear(0.1, SAMPLE_STRAIN, 0.04, &mut obs)
        .unwrap();
    assert_eq!(obs.written, 2);
    let (newest, before) = (
        std::fs::read(&path).unwrap(),
        std::fs::read(&previous).unwrap(),
    );
    let strain = |b: &[u8]| {
        let c = Checkpoint::<()>::decode(b).unwrap();
        c.samples.last().unwrap().strain
    };
    assert!(strain(&before) < strain(&newest));

    let (kicked, speeds) = energy_kick(&sim);
    apply_kick(&mut sim, &kicked, &speeds);
    let r = sim.continue_shear(0.3, SAMPLE_STRAIN, 0.04, &mut obs);
    assert!(matches!(r, Err(SimError::BlowUp { .. })), "{r:?}");
    assert_eq!(obs.written, 2, "no checkpoint of the blown-up state");
    assert_eq!(std::fs::read(&path).unwrap(), newest);
    assert_eq!(std::fs::read(&previous).unwrap(), before);
    // The kept checkpoint is good: restored, it shears on.
    let c = Checkpoint::<()>::load(&path, "test").unwrap();
    let mut again = Simulation::with_world(&params(), c.state.world().clone()).unwrap();
    again.restore(c.state).unwrap();
    again
        .continue_shear(0.14, SAMPLE_STRAIN, f64::INFINITY, &mut observer(false))
        .unwrap();
}
