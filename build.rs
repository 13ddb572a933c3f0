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
    // Each path as git resolves it (`--git-path`: in a worktree the branch refs live in the
    // common git dir, not the worktree's), and only if it exists: cargo reruns a build script
    // on every build for a watched path that is missing.
    let mut watch = vec![
        "HEAD".to_string(),
        "index".to_string(),
        "packed-refs".to_string(),
    ];
    if let Some(r) = git(&["symbolic-ref", "-q", "HEAD"]) {
        watch.push(r);
    }
    for w in &watch {
        if let Some(path) = git(&["rev-parse", "--git-path", w]) {
            if std::path::Path::new(&path).exists() {
                println!("cargo:rerun-if-changed={path}");
            }
        }
    }
    let dirty =
        git(&["status", "--porcelain", "--untracked-files=no"]).is_some_and(|s| !s.is_empty());
    let commit = if dirty { format!("{head}-dirty") } else { head };
    println!("cargo:rustc-env=RHEOCAL_GIT_COMMIT={commit}");
}
