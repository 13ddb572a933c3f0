//! The numbering and the files of a run's snapshot series. Snapshot k is due at the first
//! sample whose shear strain reaches k·Δ − tol (Δ = `output.snapshot_strain`, tol half a
//! sample interval, so a sample a rounding short of k·Δ still takes it); it is written to
//! `particles_KKKKK.vtu` and `cell_KKKKK.vtu`, and both collections are rewritten to list
//! every snapshot so far. Every file goes through a temporary file and a rename: a run killed
//! at any moment leaves whole files behind.
//!
//! A resumed run (restarted from a checkpoint at strain s) keeps the snapshots due at or
//! before s — their strains read back from the files — and removes later ones, which it
//! writes again on the same samples (a resumed run is bit-identical to an uninterrupted one).

use super::contact_force::contact_force_magnitudes;
use super::pvd::{collection, PvdEntry, CELL_PVD, PARTICLES_PVD};
use super::vtu::{write_cell, write_particles, SnapshotTime};
use crate::sim::neighbour::PairList;
use crate::sim::world::World;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Bytes read from the head of a kept snapshot to find its strain (the field data comes
/// right after the XML header).
const HEAD_BYTES: usize = 4096;

/// A run's snapshot series (see the module doc).
#[derive(Debug)]
pub struct SnapshotSeries {
    dir: PathBuf,
    every: f64,
    tolerance: f64,
    /// Index of the next snapshot due.
    next: u64,
    /// Index and strain of every snapshot in the series so far, in order.
    written: Vec<(u64, f64)>,
    provenance: String,
    /// Scratch of the force magnitudes (filled at the cadence only).
    forces: Vec<f64>,
}

fn particles_file(k: u64) -> String {
    format!("particles_{k:05}.vtu")
}
fn cell_file(k: u64) -> String {
    format!("cell_{k:05}.vtu")
}

/// The index of a file of ours (`particles_KKKKK.vtu`, `cell_KKKKK.vtu`, or either with
/// `.tmp` after it).
fn index_of(name: &str) -> Option<u64> {
    let name = name.strip_suffix(".tmp").unwrap_or(name);
    let stem = name.strip_suffix(".vtu")?;
    let digits = stem
        .strip_prefix("particles_")
        .or_else(|| stem.strip_prefix("cell_"))?;
    if digits.len() < 5 || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    digits.parse().ok()
}

fn io_err(path: &Path, e: std::io::Error) -> String {
    format!("cannot write {}: {e}", path.display())
}

/// Write `path` atomically (`crate::files`) from what `body` writes.
fn write_atomic(
    path: &Path,
    body: impl FnOnce(&mut Vec<u8>) -> std::io::Result<()>,
) -> Result<(), String> {
    let mut bytes = Vec::new();
    body(&mut bytes).map_err(|e| io_err(path, e))?;
    crate::files::write_atomic(path, &bytes)
}

/// The strain a snapshot file was written at, from its `strain` field data.
fn strain_of(path: &Path) -> Option<f64> {
    use std::io::Read;
    let mut head = vec![0u8; HEAD_BYTES];
    let mut f = std::fs::File::open(path).ok()?;
    let n = f.read(&mut head).ok()?;
    let text = String::from_utf8_lossy(&head[..n]);
    let at = text.find("Name=\"strain\"")?;
    let rest = &text[at..];
    let open = rest.find('>')? + 1;
    let close = rest.find("</DataArray>")?;
    rest[open..close].trim().parse().ok()
}

impl SnapshotSeries {
    /// A series into `dir` (created) every `every` of strain, due `tolerance` early; files
    /// of an earlier series in `dir` are removed. `provenance` heads every file.
    pub fn start(
        dir: &Path,
        every: f64,
        tolerance: f64,
        provenance: String,
    ) -> Result<SnapshotSeries, String> {
        Self::open(dir, every, tolerance, provenance, None)
    }

    /// The series of a run resumed at `strain` (see the module doc).
    pub fn resume(
        dir: &Path,
        every: f64,
        tolerance: f64,
        provenance: String,
        strain: f64,
    ) -> Result<SnapshotSeries, String> {
        Self::open(dir, every, tolerance, provenance, Some(strain))
    }

    fn open(
        dir: &Path,
        every: f64,
        tolerance: f64,
        provenance: String,
        resumed_at: Option<f64>,
    ) -> Result<SnapshotSeries, String> {
        if !(every > 0.0 && every.is_finite()) {
            return Err(format!(
                "snapshots: the strain between snapshots must be positive, got {every}"
            ));
        }
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        let mut series = SnapshotSeries {
            dir: dir.to_path_buf(),
            every,
            tolerance,
            next: 0,
            written: Vec::new(),
            provenance,
            forces: Vec::new(),
        };
        if let Some(s) = resumed_at {
            series.next = series.last_due(s).map_or(0, |k| k + 1);
        }
        let entries =
            std::fs::read_dir(dir).map_err(|e| format!("cannot read {}: {e}", dir.display()))?;
        for e in entries.flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            if let Some(k) = index_of(&name) {
                if k >= series.next || name.ends_with(".tmp") {
                    std::fs::remove_file(e.path())
                        .map_err(|er| format!("cannot remove {}: {er}", e.path().display()))?;
                }
            }
        }
        for k in 0..series.next {
            if let Some(s) = strain_of(&dir.join(particles_file(k))) {
                series.written.push((k, s));
            }
        }
        series.write_collections()?;
        Ok(series)
    }

    /// The highest snapshot index due at `strain`, if any.
    fn last_due(&self, strain: f64) -> Option<u64> {
        let k = ((strain + self.tolerance) / self.every).floor();
        (k >= 0.0).then_some(k as u64)
    }

    /// Whether a snapshot is due at `strain`.
    pub fn due(&self, strain: f64) -> bool {
        self.last_due(strain).is_some_and(|k| k >= self.next)
    }

    /// Write a snapshot of `w` (forces from `list`) if one is due at `strain`; returns whether
    /// it wrote one. `time` is the time since the start of shear, s.
    pub fn record(
        &mut self,
        w: &World,
        list: &PairList,
        strain: f64,
        time: f64,
    ) -> Result<bool, String> {
        let Some(k) = self.last_due(strain).filter(|&k| k >= self.next) else {
            return Ok(false);
        };
        // A cadence finer than the samples skips the indices that fell between two samples.
        let at = SnapshotTime {
            index: k,
            strain,
            time,
        };
        contact_force_magnitudes(list, w.len(), &mut self.forces);
        let forces = &self.forces;
        let provenance = &self.provenance;
        write_atomic(&self.dir.join(particles_file(k)), |out| {
            write_particles(out, w, forces, at, provenance)
        })?;
        write_atomic(&self.dir.join(cell_file(k)), |out| {
            write_cell(out, w, at, provenance)
        })?;
        self.written.push((k, strain));
        self.next = k + 1;
        self.write_collections()?;
        Ok(true)
    }

    /// Rewrite `particles.pvd` and `cell.pvd` from the snapshots written so far.
    fn write_collections(&self) -> Result<(), String> {
        for (name, file) in [
            (PARTICLES_PVD, particles_file as fn(u64) -> String),
            (CELL_PVD, cell_file),
        ] {
            let entries: Vec<PvdEntry> = self
                .written
                .iter()
                .map(|&(k, strain)| PvdEntry {
                    strain,
                    file: file(k),
                })
                .collect();
            let text = collection(&entries, &self.provenance);
            write_atomic(&self.dir.join(name), |out| out.write_all(text.as_bytes()))?;
        }
        Ok(())
    }

    /// Index and strain of every snapshot of the series so far.
    pub fn written(&self) -> &[(u64, f64)] {
        &self.written
    }

    /// The folder of the series.
    pub fn dir(&self) -> &Path {
        &self.dir
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_our_file_names_are_recognised() {
        assert_eq!(index_of("particles_00012.vtu"), Some(12));
        assert_eq!(index_of("cell_00003.vtu.tmp"), Some(3));
        assert_eq!(index_of("particles_123456.vtu"), Some(123456));
        for other in [
            "particles.pvd",
            "particles_12.vtu",
            "mine_00001.vtu",
            "particles_0001a.vtu",
        ] {
            assert_eq!(index_of(other), None, "{other}");
        }
    }
}
