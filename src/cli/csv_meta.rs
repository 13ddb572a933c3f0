//! Provenance of an output CSV in a side file `NAME.csv.meta.json`, so that the CSV itself
//! starts with its header row (`pandas.read_csv` takes the first line as the header; a `#`
//! provenance line there became the column names). Older rheocal CSVs that begin with a
//! `#` line are still read: every reader skips `#` lines.

use super::run_files::GIT_COMMIT;
use super::CliError;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// The side file of `csv`: `rheology.csv` → `rheology.csv.meta.json`.
pub fn meta_path(csv: &Path) -> PathBuf {
    let mut name = csv.file_name().unwrap_or_default().to_os_string();
    name.push(".meta.json");
    csv.with_file_name(name)
}

/// Write the side file of `csv`: the crate version, the git commit, what wrote the file
/// (`made_by`) and the command's own details (`extra`, an object merged in).
pub fn write_meta(csv: &Path, made_by: &str, extra: Value) -> Result<PathBuf, CliError> {
    let mut meta = json!({
        "file": csv.file_name().map(|n| n.to_string_lossy().to_string()),
        "made_by": made_by,
        "rheocal_version": env!("CARGO_PKG_VERSION"),
        "git_commit": GIT_COMMIT,
    });
    if let (Some(m), Value::Object(e)) = (meta.as_object_mut(), extra) {
        m.extend(e);
    }
    let path = meta_path(csv);
    let text = serde_json::to_string_pretty(&meta).expect("JSON of plain values");
    std::fs::write(&path, text + "\n")
        .map_err(|e| CliError::failed(format!("cannot write {}: {e}", path.display())))?;
    Ok(path)
}

/// Write `csv` (header first) and its side file holding `provenance` (the run's version,
/// scene hash, seed and scene file, as `run::provenance` gives them).
pub fn write_csv_with_provenance(
    csv: &Path,
    text: &str,
    provenance: &str,
    write: impl Fn(&Path, &str) -> Result<(), CliError>,
) -> Result<(), CliError> {
    write(csv, text)?;
    write_meta(csv, "rheocal run", json!({ "provenance": provenance })).map(|_| ())
}

/// A CSV reader of rheocal tables: header first, `#` lines (old provenance) skipped.
pub fn reader(flexible: bool) -> csv::ReaderBuilder {
    let mut b = csv::ReaderBuilder::new();
    b.flexible(flexible).comment(Some(b'#'));
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn side_file_is_named_after_the_csv() {
        assert_eq!(
            meta_path(Path::new("out/rheology.csv")),
            PathBuf::from("out/rheology.csv.meta.json")
        );
    }
}
