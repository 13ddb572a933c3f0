//! The corpus of bad inputs: every `tests/bad_inputs/*.toml` carries on its first line
//! `# expect: <message>`; `rheocal run` on it (`rheocal sweep` for the `sweep_*` files,
//! `rheocal permeability` for the `pfv_*` flow scenes) must exit with code 2 and print one
//! error line that names the file and contains the message, and never a panic.

use std::path::{Path, PathBuf};
use std::process::Command;

fn corpus() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad_inputs");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("tests/bad_inputs exists")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

/// The expected message from the first line of a file (read as bytes: some files are binary).
fn expectation(path: &Path) -> String {
    let bytes = std::fs::read(path).unwrap();
    let first = bytes.split(|b| *b == b'\n').next().unwrap();
    let line = String::from_utf8(first.to_vec()).expect("the first line is UTF-8");
    line.strip_prefix("# expect: ")
        .unwrap_or_else(|| panic!("{} lacks '# expect: '", path.display()))
        .to_string()
}

#[test]
fn corpus_is_large_enough() {
    assert!(corpus().len() >= 30, "only {} bad inputs", corpus().len());
}

#[test]
fn every_bad_input_gives_its_message_and_exit_code_2() {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("bad_inputs_out");
    let mut failures = Vec::new();
    for file in corpus() {
        let expect = expectation(&file);
        let name = file.file_name().unwrap().to_string_lossy().to_string();
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_rheocal"));
        if name.starts_with("pfv_") {
            cmd.arg("permeability").arg(&file);
        } else {
            let sub = if name.starts_with("sweep_") {
                "sweep"
            } else {
                "run"
            };
            cmd.arg(sub).arg(&file).arg("--out").arg(&out);
        }
        let o = cmd.output().unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        let errors: Vec<&str> = stderr.lines().filter(|l| l.starts_with("error:")).collect();
        let ok = o.status.code() == Some(2)
            && errors.len() == 1
            && errors[0].contains(&expect)
            && errors[0].contains(&file.display().to_string())
            && !stderr.contains("panicked")
            && !stderr.contains("internal error");
        if !ok {
            failures.push(format!(
                "{}: exit {:?}, stderr {stderr:?}, expected {expect:?}",
                file.display(),
                o.status.code()
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
