//! The file-writing pieces every part of `rheocal run` shares (`run`, `run_walls`,
//! `run_snapshots`): atomic writes, a summary value with its error bar, and the provenance
//! line of a run's CSV files. They sit here so that `run` imports its parts and the parts
//! import only this file: no import runs back from a part to `run`.

use super::CliError;
use rheocal::measure::Estimate;
use rheocal::scene::Scene;
use serde_json::{json, Map, Value};
use std::path::Path;

/// The git commit of the build (`build.rs`; `None` outside a git checkout).
pub const GIT_COMMIT: Option<&str> = option_env!("RHEOCAL_GIT_COMMIT");

/// Write `text` to `path` atomically (`rheocal::files::write_atomic`).
pub fn write_atomic(path: &Path, text: &str) -> Result<(), CliError> {
    rheocal::files::write_atomic(path, text.as_bytes()).map_err(CliError::failed)
}

/// `name` and `name_err` of an estimate into a summary map.
pub fn put(map: &mut Map<String, Value>, name: &str, e: Estimate) {
    map.insert(name.into(), json!(e.value));
    map.insert(format!("{name}_err"), json!(e.err));
}

/// The provenance line of a run's CSV files: version, scene hash, seed and scene file.
pub fn provenance(scene: &Scene) -> String {
    format!(
        "rheocal {} scene_hash {} seed {} scene {}",
        env!("CARGO_PKG_VERSION"),
        scene.hash,
        scene.params().run.seed,
        scene.file
    )
}

/// The provenance keys of a run's summary.json: seed, threads, scene hash and file, crate
/// version, git commit.
pub fn provenance_fields(scene: &Scene) -> Map<String, Value> {
    let p = scene.params();
    let v = json!({
        "seed": p.run.seed,
        "threads": p.run.threads,
        "scene_hash": scene.hash,
        "scene_file": scene.file,
        "version": env!("CARGO_PKG_VERSION"),
        "git_commit": GIT_COMMIT,
    });
    match v {
        Value::Object(m) => m,
        _ => Map::new(),
    }
}
