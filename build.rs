//! Stamps the build with the git commit it was built from (`RHEOCAL_GIT_COMMIT`, read by
//! `cli::run` into every `summary.json`): `git rev-parse HEAD`, with `-dirty` when the work
//! tree differs from it; nothing (the summary says null, honestly) outside a git checkout or
//! without git. A commit set by the builder in the environment wins.

use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    println!("cargo:rerun-if-env-changed=RHEOCAL_GIT_COMMIT");
    if std::env::var_os("RHEOCAL_GIT_COMMIT").is_some() {
        return;
    }
    let Some(head) = git(&["rev-parse", "HEAD"]).filter(|h| !h.is_empty()) else {
        return;
    };
    // Rebuild when HEAD moves (a commit, a checkout) or the index changes (dirty state).
    if let Some(dir) = git(&["rev-parse", "--git-dir"]) {
        println!("cargo:rerun-if-changed={dir}/HEAD");
        println!("cargo:rerun-if-changed={dir}/index");
        if let Some(r) = git(&["symbolic-ref", "-q", "HEAD"]) {
            println!("cargo:rerun-if-changed={dir}/{r}");
        }
    }
    let dirty =
        git(&["status", "--porcelain", "--untracked-files=no"]).is_some_and(|s| !s.is_empty());
    let commit = if dirty { format!("{head}-dirty") } else { head };
    println!("cargo:rustc-env=RHEOCAL_GIT_COMMIT={commit}");
}
