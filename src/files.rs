//! Writing a file so that a crash leaves either the old file or the new one whole, never
//! half of one: the bytes go to `NAME.tmp` beside it, are flushed to disk, and the temporary
//! file is renamed over `NAME`; then the folder is synced so the rename itself is durable.
//! Every output of rheocal is written this way (summaries, tables, profiles, snapshots,
//! checkpoints, packings). Imports nothing of the crate.

use std::io::Write;
use std::path::{Path, PathBuf};

/// `path` with `.tmp` appended (`summary.json` → `summary.json.tmp`: files that differ only
/// in their extension never share a temporary file).
pub fn tmp_path(path: &Path) -> PathBuf {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    PathBuf::from(tmp)
}

/// Write `bytes` to `path` and flush them to disk (no rename).
pub fn write_synced(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let mut f = std::fs::File::create(path)?;
    f.write_all(bytes)?;
    f.sync_all()
}

/// Make the renames in `path`'s folder durable (Linux; folders cannot be synced everywhere,
/// so a failure here is not an error).
pub fn sync_parent(path: &Path) {
    if let Some(dir) = path.parent().and_then(|d| std::fs::File::open(d).ok()) {
        let _ = dir.sync_all();
    }
}

/// Replace `path` by `bytes` atomically (see the module doc). The error names the file.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let tmp = tmp_path(path);
    write_synced(&tmp, bytes).map_err(|e| format!("cannot write {}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    sync_parent(path);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_atomic_write_replaces_the_file_whole_and_leaves_no_temporary() {
        let dir = std::env::temp_dir().join(format!("rheocal-files-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("summary.json");
        std::fs::write(&path, "old").unwrap();
        write_atomic(&path, b"new contents").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new contents");
        assert!(!tmp_path(&path).exists());
        assert_eq!(tmp_path(&path), dir.join("summary.json.tmp"));
        // A folder that does not exist: one line naming the temporary file.
        let e = write_atomic(&dir.join("missing/x.csv"), b"").unwrap_err();
        assert!(
            e.starts_with("cannot write ") && e.contains("x.csv.tmp"),
            "{e}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
