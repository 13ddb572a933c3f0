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
//! last step and the barostat's smoothed stiffness (the stress controller's state). A
//! wall-shear cell adds its layout (wall particle count, top-wall mass, area) and its
//! shear-phase state (`wall_shear::WallRun`: the gap at the start of shear and the planned
//! wall speed); the wall particles, their kinds and the top wall's position and velocity are
//! in the world. Each coupling of the step (`coupling`) adds its own state as bytes under its
//! name (`Coupling::save`; the lubrication films: the second pair list by global ids, its
//! build count and the sums of its last evaluation), and the couplings' summed stress parts
//! of the last evaluation (the barostat reads them at the next step). Nothing
//! is rebuilt or recomputed on load: a rebuild would reset the skin bookkeeping and move the
//! next re-sort, which reorders the force sums. The random generator is used only to insert
//! the particles before preparation, so a shear run has no random state to save. The caller
//! adds the samples taken so far, its own clock, the scene hash and whatever else its
//! observer gathered (`Checkpoint::observer`: the CLI's profile snapshots of a wall-shear
//! run).
//!
//! **File.** `magic (8 bytes) | format (u32 LE) | payload length (u64 LE) | SHA-256 of the
//! payload (32 bytes) | payload (bincode, fixed-width little-endian integers, f64 bit for
//! bit)`. It is written to a temporary file in the same folder, flushed to disk and renamed
//! over the old one (then the folder is synced), so a crash leaves either the old or the new
//! checkpoint, never half of one. The old one, if its checksum holds, is first renamed to
//! `previous_path` (`checkpoint.prev.bin`): a newest checkpoint damaged later (disk, copy,
//! hand) still leaves a good one to resume from. A file with another magic, format or
//! length, or whose checksum fails, is refused with one line, and left as it is.

use crate::sim::base::error::SimError;
use crate::sim::base::params::CellKind;
use crate::sim::base::sample::Sample;
use crate::sim::base::vec3::V3;
use crate::sim::control::wall_drive::WallRun;
use crate::sim::engine::simulation::Simulation;
use crate::sim::neighbour::saved::{state_codec, SavedPairs};
use crate::sim::state::wall_lattice::WallLayout;
use crate::sim::state::world::World;
use crate::sim::step::coupling::CouplingStress;
use crate::sim::step::forces::ContactSums;
use crate::sim::step::integrate::KineticSums;
use bincode::Options;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};

/// First bytes of every checkpoint file.
pub const CHECKPOINT_MAGIC: &[u8; 8] = b"RHEOCKPT";
/// The payload layout version; bump it whenever a saved struct changes.
pub const CHECKPOINT_FORMAT: u32 = 5;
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
    /// The contact list by global particle ids.
    pairs: SavedPairs,
    /// The step's per-particle force and torque totals (local order), which the next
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
    /// A wall-shear cell's layout and shear-phase state.
    walls: Option<WallLayout>,
    wall_run: Option<WallRun>,
    /// Each coupling's own state, in registration order, and their summed stress parts.
    couplings: Vec<SavedCoupling>,
    coupling_stress: SavedStress,
}

/// One coupling's state: its name and the bytes of `Coupling::save`.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct SavedCoupling {
    name: String,
    bytes: Vec<u8>,
}

/// `CouplingStress` as saved.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
struct SavedStress {
    lub_normal: [[f64; 3]; 3],
    lub_shear: [[f64; 3]; 3],
    fluid: [[f64; 3]; 3],
    stiffness_yy: f64,
    stiffness_iso: f64,
    held_stiffness_yy: f64,
    held_stiffness_iso: f64,
}

impl From<CouplingStress> for SavedStress {
    fn from(c: CouplingStress) -> SavedStress {
        SavedStress {
            lub_normal: c.lub_normal,
            lub_shear: c.lub_shear,
            fluid: c.fluid,
            stiffness_yy: c.stiffness_yy,
            stiffness_iso: c.stiffness_iso,
            held_stiffness_yy: c.held_stiffness_yy,
            held_stiffness_iso: c.held_stiffness_iso,
        }
    }
}

impl From<SavedStress> for CouplingStress {
    fn from(c: SavedStress) -> CouplingStress {
        CouplingStress {
            lub_normal: c.lub_normal,
            lub_shear: c.lub_shear,
            fluid: c.fluid,
            stiffness_yy: c.stiffness_yy,
            stiffness_iso: c.stiffness_iso,
            held_stiffness_yy: c.held_stiffness_yy,
            held_stiffness_iso: c.held_stiffness_iso,
        }
    }
}

/// What the run cost before the checkpoint (reported in the summary of a resumed run).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RunClock {
    pub prep_steps: u64,
    pub prep_wall_s: f64,
    pub shear_wall_s: f64,
}

/// One checkpoint file's content; `X` is what the caller's observer gathered besides the
/// samples (`()` for none).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Checkpoint<X = ()> {
    /// The scene the state belongs to (a resume of another scene is refused).
    pub scene_hash: String,
    pub state: SimState,
    /// The samples of the shear phase so far (the time series).
    pub samples: Vec<Sample>,
    pub clock: RunClock,
    pub observer: X,
}

/// Why a checkpoint file was refused, in one line; `foreign` = it is a sound checkpoint of
/// another scene (the previous one would be too: no fallback).
#[derive(Clone, Debug, PartialEq)]
pub struct Refusal {
    pub message: String,
    pub foreign: bool,
}

impl std::fmt::Display for Refusal {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

/// Where the checkpoint before the one at `path` is kept: `checkpoint.bin` →
/// `checkpoint.prev.bin`.
pub fn previous_path(path: &Path) -> PathBuf {
    path.with_extension("prev.bin")
}

fn codec() -> impl Options {
    state_codec()
}

impl SimState {
    /// The saved world (to build the `Simulation` that `restore` then fills).
    pub fn world(&self) -> &World {
        &self.world
    }

    /// This state with `names` for its couplings, each with no saved state (it starts fresh
    /// at the next step: a PFV mesh is built then), and no coupling stress: a dry packing's
    /// state handed to a scene that adds a fluid (`Simulation::saturate_from`).
    pub(crate) fn with_fresh_couplings(mut self, names: &[&str]) -> SimState {
        self.couplings = names
            .iter()
            .map(|n| SavedCoupling {
                name: n.to_string(),
                bytes: Vec::new(),
            })
            .collect();
        self.coupling_stress = crate::sim::step::coupling::CouplingStress::default().into();
        self
    }
}

impl Simulation {
    /// The state to checkpoint (valid between steps, e.g. in `ShearObserver::checkpoint`).
    pub fn state(&self) -> SimState {
        let w = &self.world;
        let pipe = &self.pipe;
        let mut couplings = Vec::with_capacity(pipe.couplings.len());
        for c in &pipe.couplings {
            couplings.push(SavedCoupling {
                name: c.name().to_string(),
                bytes: c.save(w),
            });
        }
        SimState {
            world: w.clone(),
            vel_pred: w.vel_pred.clone(),
            dt: self.dt,
            t_c: self.t_c,
            shear_time: self.shear_time,
            shear_strain: self.shear_strain,
            shear_steps: self.shear_steps,
            pairs: SavedPairs::of(&pipe.list, w),
            load_force: pipe.loads.force.clone(),
            load_torque: pipe.loads.torque.clone(),
            disp: pipe.disp.clone(),
            contact: pipe.contact,
            kinetic: pipe.kinetic,
            strain_since: pipe.strain_since,
            dilation_since: pipe.dilation_since,
            forces_valid: pipe.forces_valid,
            solid_volume: pipe.solid_volume,
            resort_requested: pipe.resort_requested,
            smoothed_stiffness: pipe.smoothed_stiffness,
            walls: self.walls,
            wall_run: self.wall_run,
            couplings,
            coupling_stress: pipe.coupling_stress.into(),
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
        if !(w.kind.is_empty() || w.kind.len() == n) {
            return Err(format!("{} particle kinds for {n} positions", w.kind.len()));
        }
        let grains = (0..n).filter(|&k| w.is_grain(k)).count();
        if grains != self.params.particles.count {
            return Err(format!(
                "{grains} grains, but the scene has particles.count = {}",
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
        let saved: Vec<&str> = s.couplings.iter().map(|c| c.name.as_str()).collect();
        let scene: Vec<&str> = self.pipe.couplings.iter().map(|c| c.name()).collect();
        if saved != scene {
            let list = |v: &[&str]| {
                if v.is_empty() {
                    "none".to_string()
                } else {
                    v.join(", ")
                }
            };
            return Err(format!(
                "couplings {} in the checkpoint, {} in the scene",
                list(&saved),
                list(&scene)
            ));
        }
        if s.walls.is_some() != matches!(self.params.cell.kind, CellKind::WallShear(_)) {
            return Err("walls in the checkpoint's cell or in the scene's, not in both".into());
        }
        s.pairs
            .install(&mut self.pipe.list, &local, &s.world.inv_mass)
            .map_err(|m| format!("contact list: {m}"))?;
        let loads = &mut self.pipe.loads;
        loads.force = s.load_force;
        loads.torque = s.load_torque;
        for (c, saved) in self.pipe.couplings.iter_mut().zip(s.couplings) {
            c.restore(&saved.bytes, &local, &s.world.inv_mass)
                .map_err(|m| format!("{}: {m}", saved.name))?;
        }
        self.pipe.coupling_stress = s.coupling_stress.into();
        self.walls = s.walls;
        self.wall_run = s.wall_run;
        let pipe = &mut self.pipe;
        pipe.disp = s.disp;
        pipe.contact = s.contact;
        pipe.kinetic = s.kinetic;
        pipe.strain_since = s.strain_since;
        pipe.dilation_since = s.dilation_since;
        pipe.forces_valid = s.forces_valid;
        pipe.reach = None;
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

/// The payload of checkpoint bytes whose header and checksum hold.
fn checked_payload(bytes: &[u8]) -> Result<&[u8], String> {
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
    Ok(payload)
}

impl<X: Serialize + DeserializeOwned> Checkpoint<X> {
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
    pub fn decode(bytes: &[u8]) -> Result<Checkpoint<X>, String> {
        let payload = checked_payload(bytes)?;
        codec()
            .with_limit(payload.len() as u64)
            .deserialize(payload)
            .map_err(|e| format!("payload does not decode: {e}"))
    }

    /// Write atomically: temporary file, flush to disk, keep the checkpoint at `path` (if its
    /// checksum holds) as `previous_path`, rename the new one over `path`, sync the folder.
    pub fn save(&self, path: &Path) -> Result<(), SimError> {
        let bytes = self.encode()?;
        let io = |e: std::io::Error| {
            SimError::Io(format!("cannot write checkpoint {}: {e}", path.display()))
        };
        let tmp = crate::files::tmp_path(path);
        crate::files::write_synced(&tmp, &bytes).map_err(io)?;
        // A damaged current checkpoint is not kept: the previous one stays the last good one.
        if std::fs::read(path).is_ok_and(|b| checked_payload(&b).is_ok()) {
            std::fs::rename(path, previous_path(path)).map_err(io)?;
        }
        std::fs::rename(&tmp, path).map_err(io)?;
        crate::files::sync_parent(path);
        Ok(())
    }

    /// Read and check `path`; refuse a checkpoint of another scene. One-line errors.
    pub fn load(path: &Path, scene_hash: &str) -> Result<Checkpoint<X>, Refusal> {
        let damaged = |message| Refusal {
            message,
            foreign: false,
        };
        let bytes = std::fs::read(path)
            .map_err(|e| damaged(format!("cannot read checkpoint {}: {e}", path.display())))?;
        let c = Checkpoint::decode(&bytes)
            .map_err(|e| damaged(format!("checkpoint {} refused: {e}", path.display())))?;
        if c.scene_hash != scene_hash {
            return Err(Refusal {
                message: format!(
                    "checkpoint {} belongs to scene {}, not to this scene {scene_hash}",
                    path.display(),
                    c.scene_hash
                ),
                foreign: true,
            });
        }
        Ok(c)
    }
}
