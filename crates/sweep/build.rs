//! Records which code this build is — the git commit of the source tree and whether the
//! sources differed from it — for the provenance every result carries (`run::provenance`).
//! Only `git` is asked (no dependency); without it, or outside a repository, the commit is
//! `unknown`.

use std::path::Path;
use std::process::Command;

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let git = |args: &[&str]| {
        Command::new("git")
            .arg("-C")
            .arg(&root)
            .args(args)
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    let commit = git(&["rev-parse", "HEAD"]).unwrap_or_else(|| "unknown".into());
    // Dirty: the code that is compiled (crates/ and the workspace's manifests) differs from the
    // commit, untracked source files included; results and docs do not count.
    let dirty = match git(&[
        "status",
        "--porcelain",
        "--untracked-files=normal",
        "--",
        "crates",
        "Cargo.toml",
        "Cargo.lock",
    ]) {
        Some(s) if s.is_empty() => "false",
        Some(_) => "true",
        None => "unknown",
    };
    println!("cargo:rustc-env=VESPHASE_COMMIT={commit}");
    println!("cargo:rustc-env=VESPHASE_DIRTY={dirty}");
    // Rerun when the commit moves or a source changes (a directory is scanned whole). Only
    // existing paths: a missing one would rerun this script on every build.
    for p in [
        ".git/HEAD",
        ".git/index",
        ".git/refs/heads",
        ".git/packed-refs",
        "crates",
        "Cargo.toml",
        "Cargo.lock",
    ] {
        let path = root.join(p);
        if path.exists() {
            println!("cargo:rerun-if-changed={}", path.display());
        }
    }
}
