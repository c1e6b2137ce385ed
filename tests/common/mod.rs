//! Helpers shared by the end-to-end tests.

use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs the `vesphase` binary with `args` and waits for it.
pub fn vesphase(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_vesphase"))
        .args(args)
        .output()
        .expect("run vesphase")
}

/// A fresh, empty scratch folder named after the test process and `name`.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("vesphase-e2e-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}
