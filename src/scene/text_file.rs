//! Reading a scene or packing file as text, refusing binary or unreadable files with one line.

use super::error::SceneError;
use std::path::Path;

/// Read `path` as text, refusing binary or unreadable files with one line.
pub fn read_text(path: &Path) -> Result<String, SceneError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path)
        .map_err(|e| SceneError::new(&file, None, format!("cannot read the file: {e}")))?;
    String::from_utf8(bytes).map_err(|e| {
        SceneError::new(
            &file,
            None,
            format!(
                "not a text file (invalid UTF-8 at byte {})",
                e.utf8_error().valid_up_to()
            ),
        )
    })
}
