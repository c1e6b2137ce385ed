//! Atomic file replacement: a reader sees the old file or the new one, never half of either
//! (temporary name beside the target, fsync, rename). Every summary, spec, table, checkpoint
//! and figure is written this way; a point's figure, drawn again when it is missing or
//! out of date, its `scene.json` and a claim's heartbeat without the fsync
//! ([`write_derived_atomic`]).

use serde::Serialize;
use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// Writes `value` as pretty JSON to `path` atomically (temporary file, fsync, rename).
pub fn write_json_atomic(path: &Path, value: &impl Serialize) -> io::Result<()> {
    let tmp = temp_name(path);
    {
        let mut f = BufWriter::new(File::create(&tmp)?);
        serde_json::to_writer_pretty(&mut f, value)?;
        writeln!(f)?;
        f.flush()?;
        f.get_ref().sync_all()?;
    }
    std::fs::rename(&tmp, path)
}

/// Writes `bytes` to `path` atomically.
pub fn write_bytes_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let tmp = temp_name(path);
    {
        let mut f = File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
    }
    std::fs::rename(&tmp, path)
}

/// Writes `bytes` to `path` atomically but without the fsync, for a file that is made again
/// whenever it is found missing or out of date (a point's figure, its `scene.json`) or that
/// speaks for a live process only (a claim's heartbeat): after a crash of the machine it may
/// be absent or empty, never half of another. Saves the
/// fsync's 0.4 ms on this machine per file, thousands of them in a large sweep's last step.
pub fn write_derived_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let tmp = temp_name(path);
    std::fs::write(&tmp, bytes)?;
    std::fs::rename(&tmp, path)
}

fn temp_name(path: &Path) -> PathBuf {
    let mut name = path
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_default();
    name.push(format!(".tmp.{}", std::process::id()));
    path.with_file_name(name)
}
