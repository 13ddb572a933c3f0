//! The particle snapshots of `rheocal run` (`output.snapshot_strain`; files and numbering in
//! `rheocal::snapshot`) into `DIR/snapshots/`: the series opened fresh — with the prepared
//! packing as snapshot 0 when its forces are at hand (a loaded packing has none before its
//! first step: its snapshot 0 is the first sample) — or picked up where a resumed run's
//! checkpoint left it, and the snapshot due at each sample written from the world and the
//! pair list. A scene without `output.snapshot_strain` writes nothing.

use super::run_files::provenance;
use super::CliError;
use rheocal::scene::Scene;
use rheocal::sim::Simulation;
use rheocal::snapshot::{SnapshotSeries, SNAPSHOT_DIR};
use std::path::Path;

/// The snapshot series of `scene` in `out` (`None` when the scene asks for none): fresh, or
/// that of a run resumed at `resumed_at`.
pub fn open(
    scene: &Scene,
    out: &Path,
    sim: &Simulation,
    resumed_at: Option<f64>,
) -> Result<Option<SnapshotSeries>, CliError> {
    let Some(every) = scene.resolved.snapshot_strain else {
        return Ok(None);
    };
    let dir = out.join(SNAPSHOT_DIR);
    // Due half a sample early: a sample a rounding short of k·Δ takes snapshot k.
    let tolerance = 0.5 * scene.params().run.sample_strain;
    let provenance = provenance(scene);
    let mut series = match resumed_at {
        Some(s) => SnapshotSeries::resume(&dir, every, tolerance, provenance, s),
        None => SnapshotSeries::start(&dir, every, tolerance, provenance),
    }
    .map_err(CliError::failed)?;
    if resumed_at.is_none() && sim.forces_current() {
        series
            .record(sim.world(), sim.pair_list(), 0.0, 0.0)
            .map_err(CliError::failed)?;
    }
    Ok(Some(series))
}
