//! `rheocal merge`: shards joined into one table, each scene once, mismatched shards refused.

use std::path::Path;
use std::process::{Command, Output};

fn dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("rheocal-merge-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `rheocal merge SHARD... --out OUT`.
fn merge(shards: &[&Path], out: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rheocal"))
        .arg("merge")
        .args(shards)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap()
}

#[test]
fn joins_shards_keeping_each_scene_once() {
    let (a, b, out) = (dir("a"), dir("b"), dir("out"));
    std::fs::write(
        a.join("rheology.csv"),
        "scene_hash,I,mu\nh1,0.01,0.38\nh2,0.1,0.43\n",
    )
    .unwrap();
    std::fs::write(
        b.join("rheology.csv"),
        "scene_hash,I,mu\nh2,0.1,0.43\nh3,0.3,0.52\n",
    )
    .unwrap();
    let o = merge(&[&a, &b], &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let merged = std::fs::read_to_string(out.join("rheology.csv")).unwrap();
    assert_eq!(
        merged,
        "scene_hash,I,mu\nh1,0.01,0.38\nh2,0.1,0.43\nh3,0.3,0.52\n"
    );
    assert!(String::from_utf8_lossy(&o.stdout).contains("3 scene(s), 1 duplicate"));
    // Merging again into the same folder changes nothing.
    let o = merge(&[&b], &out);
    assert!(o.status.success());
    assert_eq!(
        std::fs::read_to_string(out.join("rheology.csv")).unwrap(),
        merged
    );
}

#[test]
fn refuses_shards_of_different_sweeps() {
    let (a, b, out) = (dir("c"), dir("d"), dir("out2"));
    std::fs::write(a.join("rheology.csv"), "scene_hash,I,mu\nh1,0.01,0.38\n").unwrap();
    std::fs::write(
        b.join("rheology.csv"),
        "scene_hash,I,mu,friction\nh9,0.01,0.30,0.3\n",
    )
    .unwrap();
    let o = merge(&[&a, &b], &out);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("not of one sweep"), "{err}");
    assert!(
        !out.join("rheology.csv").exists(),
        "nothing written on refusal"
    );
}

#[test]
fn the_merged_table_starts_with_its_header_and_reads_old_provenance_lines() {
    let (a, out) = (dir("old"), dir("out-old"));
    // An older shard began with a `#` provenance line.
    std::fs::write(
        a.join("rheology.csv"),
        "# rheocal 0.1.0 seed 1\nscene_hash,I,mu\nh1,0.01,0.38\n",
    )
    .unwrap();
    let o = merge(&[&a], &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let merged = std::fs::read_to_string(out.join("rheology.csv")).unwrap();
    assert_eq!(merged, "scene_hash,I,mu\nh1,0.01,0.38\n");
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("rheology.csv.meta.json")).unwrap())
            .unwrap();
    assert_eq!(meta["made_by"], "rheocal merge");
    assert_eq!(meta["rheocal_version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(meta["scenes"], 1);
}
