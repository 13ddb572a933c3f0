//! Checkpoints (issue 8): the whole state of a shear run in one file, from which the run goes
//! on bit for bit as if it had never stopped.
//!
//! **What is saved.** The world (every per-particle array in its current local order, the
//! Lees–Edwards cell with its offset and edges, the clock), the predicted velocities the
//! normal damping uses, Δt, the shear-phase clock (steps, time, strain), the pair list with
//! every slot — touching or not — holding the tangential spring, the rolling torque, the
//! last force and lever (a cohesive bond is a nonzero slot, so bonds survive too), its pairs
//! written by global particle id and mapped back on load, the number of list builds (the
//! re-sort cadence), the kernel's per-particle force and torque totals, and the pipeline's bookkeeping: the displacement since the last build
//! and the strain since (when the next rebuild happens), the contact and kinetic sums of the
//! last step and the barostat's smoothed stiffness (the stress controller's state). Nothing
//! is rebuilt or recomputed on load: a rebuild would reset the skin bookkeeping and move the
//! next re-sort, which reorders the force sums. The random generator is used only to insert
//! the particles before preparation, so a shear run has no random state to save. The caller
//! adds the samples taken so far and its own clock, and the scene hash.
//!
//! **File.** `magic (8 bytes) | format (u32 LE) | payload length (u64 LE) | SHA-256 of the
//! payload (32 bytes) | payload (bincode, fixed-width little-endian integers, f64 bit for
//! bit)`. It is written to a temporary file in the same folder, flushed to disk and renamed
//! over the old one (then the folder is synced), so a crash leaves either the old or the new
//! checkpoint, never half of one. A file with another magic, format or length, or whose
//! checksum fails, is refused with one line, and left as it is.

use super::forces::ContactSums;
use super::integrate::KineticSums;
use super::neighbour::{PairSlot, RollSlot};
use super::params::{CellKind, SimParams};
use super::simulation::{Sample, SimError, Simulation};
use super::vec3::V3;
use super::world::World;
use bincode::Options;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::io::Write;
use std::path::Path;

/// First bytes of every checkpoint file.
pub const CHECKPOINT_MAGIC: &[u8; 8] = b"RHEOCKPT";
/// The payload layout version; bump it whenever a saved struct changes.
pub const CHECKPOINT_FORMAT: u32 = 1;
/// Header bytes: magic, format, payload length, SHA-256.
const HEADER_LEN: usize = 8 + 4 + 8 + 32;

/// Everything of a `Simulation` that the continuation depends on (see the module doc).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SimState {
    world: World,
    vel_pred: Vec<V3>,
    dt: f64,
    t_c: f64,
    shear_time: f64,
    shear_strain: f64,
    shear_steps: u64,
    /// Pair slots with `i`, `j` holding global particle ids.
    slots: Vec<PairSlot>,
    roll: Vec<RollSlot>,
    builds: u64,
    /// The kernel's per-particle force and torque totals (local order), which the next
    /// integration reads.
    load_force: Vec<V3>,
    load_torque: Vec<V3>,
    disp: Vec<V3>,
    contact: ContactSums,
    kinetic: KineticSums,
    strain_since: f64,
    dilation_since: f64,
    forces_valid: bool,
    solid_volume: f64,
    resort_requested: bool,
    smoothed_stiffness: f64,
}

/// What the run cost before the checkpoint (reported in the summary of a resumed run).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RunClock {
    pub prep_steps: u64,
    pub prep_wall_s: f64,
    pub shear_wall_s: f64,
}

/// One checkpoint file's content.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Checkpoint {
    /// The scene the state belongs to (a resume of another scene is refused).
    pub scene_hash: String,
    pub state: SimState,
    /// The samples of the shear phase so far (the time series).
    pub samples: Vec<Sample>,
    pub clock: RunClock,
}

/// Why runs of `p` write no checkpoints yet, if they do not: the wall-shear cell and the
/// lubrication stage keep state of their own (the wall sums; the lubrication pair list with
/// its Maxwell forces) that `SimState` does not hold, so a resume would not be exact.
pub fn unsupported(p: &SimParams) -> Option<&'static str> {
    if matches!(p.cell.kind, CellKind::WallShear(_)) {
        return Some("wall-shear cells");
    }
    if p.suspension.is_some() {
        return Some("lubricated suspensions");
    }
    None
}

fn codec() -> impl Options {
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_little_endian()
}

impl SimState {
    /// The saved world (to build the `Simulation` that `restore` then fills).
    pub fn world(&self) -> &World {
        &self.world
    }
}

impl Simulation {
    /// The state to checkpoint (valid between steps, e.g. in `ShearObserver::checkpoint`).
    pub fn state(&self) -> SimState {
        let w = &self.world;
        let pipe = &self.pipe;
        let list = &pipe.list;
        let slots = (0..list.len())
            .map(|p| {
                let s = list.slot(p);
                PairSlot {
                    i: w.id[s.i as usize],
                    j: w.id[s.j as usize],
                    ..s
                }
            })
            .collect();
        SimState {
            world: w.clone(),
            vel_pred: w.vel_pred.clone(),
            dt: self.dt,
            t_c: self.t_c,
            shear_time: self.shear_time,
            shear_strain: self.shear_strain,
            shear_steps: self.shear_steps,
            slots,
            roll: list.roll.iter().map(|&torque| RollSlot { torque }).collect(),
            builds: pipe.list.builds,
            load_force: pipe.list.loads.force.clone(),
            load_torque: pipe.list.loads.torque.clone(),
            disp: pipe.disp.clone(),
            contact: pipe.contact,
            kinetic: pipe.kinetic,
            strain_since: pipe.strain_since,
            dilation_since: pipe.dilation_since,
            forces_valid: pipe.forces_valid,
            solid_volume: pipe.solid_volume,
            resort_requested: pipe.resort_requested,
            smoothed_stiffness: pipe.smoothed_stiffness,
        }
    }

    /// Replace the whole state by a saved one (the parameters must be the scene's own).
    pub fn restore(&mut self, s: SimState) -> Result<(), String> {
        let n = s.world.len();
        let w = &s.world;
        let arrays = [
            w.vel.len(),
            w.omega.len(),
            w.radius.len(),
            w.inv_mass.len(),
            w.inv_inertia.len(),
            w.id.len(),
            w.species.len(),
            s.vel_pred.len(),
            s.disp.len(),
            s.load_force.len(),
            s.load_torque.len(),
        ];
        if arrays.iter().any(|&len| len != n) {
            return Err(format!(
                "per-particle arrays of unequal length ({n} positions)"
            ));
        }
        if n != self.params.particles.count {
            return Err(format!(
                "{n} particles, but the scene has particles.count = {}",
                self.params.particles.count
            ));
        }
        // Local index of each global id (the ids must be a permutation of 0..n).
        let mut local = vec![u32::MAX; n];
        for (k, &id) in w.id.iter().enumerate() {
            match local.get_mut(id as usize) {
                Some(l) if *l == u32::MAX => *l = k as u32,
                _ => return Err(format!("particle id {id} is out of range or repeated")),
            }
        }
        let mut slots = s.slots;
        for p in slots.iter_mut() {
            let (i, j) = (local.get(p.i as usize), local.get(p.j as usize));
            match (i, j) {
                (Some(&i), Some(&j)) => (p.i, p.j) = (i, j),
                _ => return Err(format!("pair ({}, {}) names a missing particle", p.i, p.j)),
            }
        }
        let sorted = slots
            .windows(2)
            .all(|q| (q[0].i, q[0].j) < (q[1].i, q[1].j));
        if !sorted || slots.iter().any(|p| p.i >= p.j) {
            return Err("the pair list is not in the engine's (i < j, sorted) order".into());
        }
        if s.roll.len()
            != if self.pipe.list.rolling {
                slots.len()
            } else {
                0
            }
        {
            return Err("rolling histories do not match the pairs".into());
        }
        let list = &mut self.pipe.list;
        list.restore_pairs(n, &slots, &s.roll);
        list.builds = s.builds;
        list.loads.force = s.load_force;
        list.loads.torque = s.load_torque;
        let pipe = &mut self.pipe;
        pipe.disp = s.disp;
        pipe.contact = s.contact;
        pipe.kinetic = s.kinetic;
        pipe.strain_since = s.strain_since;
        pipe.dilation_since = s.dilation_since;
        pipe.forces_valid = s.forces_valid;
        pipe.solid_volume = s.solid_volume;
        pipe.resort_requested = s.resort_requested;
        pipe.smoothed_stiffness = s.smoothed_stiffness;
        self.world = s.world;
        self.world.vel_pred = s.vel_pred;
        self.dt = s.dt;
        self.t_c = s.t_c;
        self.shear_time = s.shear_time;
        self.shear_strain = s.shear_strain;
        self.shear_steps = s.shear_steps;
        Ok(())
    }
}

impl Checkpoint {
    /// The file's bytes: header and payload.
    pub fn encode(&self) -> Result<Vec<u8>, SimError> {
        let payload = codec()
            .serialize(self)
            .map_err(|e| SimError::Io(format!("cannot encode the checkpoint: {e}")))?;
        let mut bytes = Vec::with_capacity(HEADER_LEN + payload.len());
        bytes.extend_from_slice(CHECKPOINT_MAGIC);
        bytes.extend_from_slice(&CHECKPOINT_FORMAT.to_le_bytes());
        bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        bytes.extend_from_slice(&Sha256::digest(&payload));
        bytes.extend_from_slice(&payload);
        Ok(bytes)
    }

    /// Check the header and checksum and decode (the error says what is wrong, without the file name).
    pub fn decode(bytes: &[u8]) -> Result<Checkpoint, String> {
        if bytes.len() < HEADER_LEN || &bytes[..8] != CHECKPOINT_MAGIC {
            return Err("not a rheocal checkpoint (bad magic or shorter than its header)".into());
        }
        let format = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
        if format != CHECKPOINT_FORMAT {
            return Err(format!(
                "checkpoint format {format}, this rheocal reads format {CHECKPOINT_FORMAT}"
            ));
        }
        let len = u64::from_le_bytes(bytes[12..20].try_into().expect("8 bytes"));
        let payload = &bytes[HEADER_LEN..];
        if payload.len() as u64 != len {
            return Err(format!(
                "truncated or padded: {} payload bytes, the header says {len}",
                payload.len()
            ));
        }
        if Sha256::digest(payload).as_slice() != &bytes[20..HEADER_LEN] {
            return Err("checksum mismatch (the file is corrupted)".into());
        }
        codec()
            .with_limit(len)
            .deserialize(payload)
            .map_err(|e| format!("payload does not decode: {e}"))
    }

    /// Write atomically: temporary file, flush to disk, rename over `path`, sync the folder.
    pub fn save(&self, path: &Path) -> Result<(), SimError> {
        let bytes = self.encode()?;
        let io = |e: std::io::Error| {
            SimError::Io(format!("cannot write checkpoint {}: {e}", path.display()))
        };
        let tmp = path.with_extension("bin.tmp");
        let mut f = std::fs::File::create(&tmp).map_err(io)?;
        f.write_all(&bytes).map_err(io)?;
        f.sync_all().map_err(io)?;
        drop(f);
        std::fs::rename(&tmp, path).map_err(io)?;
        if let Some(dir) = path.parent().and_then(|d| std::fs::File::open(d).ok()) {
            // Makes the rename durable on Linux; folders cannot be synced everywhere.
            let _ = dir.sync_all();
        }
        Ok(())
    }

    /// Read and check `path`; refuse a checkpoint of another scene. One-line errors.
    pub fn load(path: &Path, scene_hash: &str) -> Result<Checkpoint, String> {
        let bytes = std::fs::read(path)
            .map_err(|e| format!("cannot read checkpoint {}: {e}", path.display()))?;
        let c = Checkpoint::decode(&bytes)
            .map_err(|e| format!("checkpoint {} refused: {e}", path.display()))?;
        if c.scene_hash != scene_hash {
            return Err(format!(
                "checkpoint {} belongs to scene {}, not to this scene {scene_hash}",
                path.display(),
                c.scene_hash
            ));
        }
        Ok(c)
    }
}
