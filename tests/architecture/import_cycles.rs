//! No two source files of the workspace import each other, directly or around a loop: the
//! file-level import graph (see `import_graph`) of `src/`, `laws/src/` and `calibrate/src/`
//! has no strongly connected component of two files or more.

use crate::import_graph::{build, describe, loops, Graph};
use std::collections::BTreeMap;
use std::path::Path;

/// The source folders of the workspace's crates, relative to the root package.
const CRATE_SOURCES: [&str; 4] = ["src", "laws/src", "calibrate/src", "mesh/src"];

/// Every `.rs` file under `dir` (relative to `root`), path → text.
fn read_tree(root: &Path, dir: &str, out: &mut BTreeMap<String, String>) {
    for e in std::fs::read_dir(root.join(dir)).unwrap() {
        let p = e.unwrap().path();
        let rel = p
            .strip_prefix(root)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        if p.is_dir() {
            read_tree(root, &rel, out);
        } else if rel.ends_with(".rs") {
            out.insert(rel, std::fs::read_to_string(&p).unwrap());
        }
    }
}

/// The workspace graph: crate roots are each source folder's `lib.rs`, `main.rs` and
/// `bin/*.rs`.
fn workspace() -> (BTreeMap<String, String>, Graph) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = BTreeMap::new();
    for dir in CRATE_SOURCES {
        read_tree(root, dir, &mut files);
    }
    let roots: Vec<&str> = files
        .keys()
        .map(|f| f.as_str())
        .filter(|f| {
            CRATE_SOURCES.iter().any(|d| {
                let rest = f.strip_prefix(d).and_then(|r| r.strip_prefix('/'));
                matches!(rest, Some("lib.rs" | "main.rs"))
                    || rest.map_or(false, |r| r.starts_with("bin/") && !r[4..].contains('/'))
            })
        })
        .collect();
    let g = build(&files, &roots);
    (files, g)
}

#[test]
fn every_source_file_is_reached_from_a_crate_root() {
    let (files, g) = workspace();
    assert!(files.len() > 100, "only {} source files read", files.len());
    assert!(
        g.missing.is_empty(),
        "mod declarations without a file: {:?}",
        g.missing
    );
    assert!(
        g.unreached.is_empty(),
        "files no crate declares: {:?}",
        g.unreached
    );
    // The graph is not empty: the scene resolver imports the simulator's parameters.
    assert!(g.edges["src/scene/mod.rs"].contains_key("src/sim/mod.rs"));
}

#[test]
fn no_source_files_import_each_other_in_a_loop() {
    let (_, g) = workspace();
    let l = loops(&g);
    assert!(
        l.is_empty(),
        "{} import loop(s) between source files (break each by moving what both sides \
         need into a file both import):\n{}",
        l.len(),
        describe(&g, &l)
    );
}
