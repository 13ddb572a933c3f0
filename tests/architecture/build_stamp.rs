//! The build's git stamp (`build.rs`): inside a git checkout the binary carries the commit it
//! was built from (with `-dirty` when the work tree differed), outside one it carries none —
//! never a made-up value.

use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let dir = env!("CARGO_MANIFEST_DIR");
    let out = Command::new("git")
        .args(args)
        .current_dir(dir)
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

#[test]
fn the_build_carries_the_commit_of_its_checkout() {
    let stamp = option_env!("RHEOCAL_GIT_COMMIT");
    match git(&["rev-parse", "HEAD"]) {
        Some(head) => {
            let s = stamp.expect("a build inside a git checkout is stamped");
            let commit = s.strip_suffix("-dirty").unwrap_or(s);
            assert_eq!(commit.len(), 40, "{s}");
            assert!(commit.chars().all(|c| c.is_ascii_hexdigit()), "{s}");
            // The commit the build saw is HEAD or one of its ancestors (a commit may have
            // landed since the build).
            assert!(
                git(&["merge-base", "--is-ancestor", commit, &head]).is_some(),
                "{s} is not HEAD {head} or an ancestor"
            );
        }
        None if std::env::var_os("RHEOCAL_GIT_COMMIT").is_none() => {
            assert_eq!(stamp, None, "no checkout, no stamp")
        }
        None => {}
    }
}
