//! Atomic file replacement: a reader sees the old file or the new one, never half of either
//! (temporary name beside the target, fsync, rename). Every summary, spec, table, checkpoint
//! and figure is written this way; a point's figure, drawn again when it is missing or
//! out of date, its `scene.json` and a claim's heartbeat without the fsync
//! ([`write_derived_atomic`]).
//!
//! **Group commits.** A sweep ([`group_commits`]) does not fsync each result file as it writes
//! it: it makes everything written since the last time durable with one `syncfs(2)` of the
//! results' file system once a second and when it ends ([`commit`]), as databases commit in
//! groups. On this machine a trivial point's half-dozen fsyncs were most of the runner's cost
//! (2.5 ms a point with fsync made a no-op by `eatmydata`, 10–16 ms with it, in one loaded
//! hour: docs/sweep-timings.md). Nothing is trusted for having been written: every summary and
//! checkpoint is verified against the checksums of the bytes it covers before a resume uses it
//! (`run::stored`), so a crash of the machine within the last second leaves points that are
//! judged damaged or not finished and are run again, never a result padded or counted done.
//! A killed process loses nothing (its writes are in the kernel's cache). A single run
//! (`vesphase run`) and other platforms fsync each file as before.

use serde::Serialize;
use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

/// Whether result files are left to [`commit`] instead of fsynced one by one.
static GROUPED: AtomicBool = AtomicBool::new(false);

/// From now on this process fsyncs result files in groups ([`commit`]; the module docs), on
/// Linux; elsewhere each file is fsynced as before. Returns whether grouping is on.
pub fn group_commits() -> bool {
    GROUPED.store(cfg!(target_os = "linux"), Ordering::Relaxed);
    grouped()
}

fn grouped() -> bool {
    GROUPED.load(Ordering::Relaxed)
}

/// fsyncs `f`, unless this process commits in groups.
pub fn sync_file(f: &File) -> io::Result<()> {
    if grouped() { Ok(()) } else { f.sync_all() }
}

/// Makes every file written so far on the file system holding `dir` durable: one `syncfs(2)`,
/// when this process commits in groups (nothing to do otherwise: each file was fsynced).
/// Cost: the file system's outstanding writes, once.
pub fn commit(dir: &Path) -> io::Result<()> {
    if !grouped() {
        return Ok(());
    }
    #[cfg(target_os = "linux")]
    {
        use std::os::fd::AsRawFd;
        let d = File::open(dir)?;
        // SAFETY: `d` is an open descriptor for the duration of the call.
        if unsafe { libc::syncfs(d.as_raw_fd()) } != 0 {
            return Err(io::Error::last_os_error());
        }
    }
    Ok(())
}

/// Writes `value` as pretty JSON to `path` atomically (temporary file, fsync unless committed
/// in groups, rename).
pub fn write_json_atomic(path: &Path, value: &impl Serialize) -> io::Result<()> {
    let tmp = temp_name(path);
    {
        let mut f = BufWriter::new(File::create(&tmp)?);
        serde_json::to_writer_pretty(&mut f, value)?;
        writeln!(f)?;
        f.flush()?;
        sync_file(f.get_ref())?;
    }
    std::fs::rename(&tmp, path)
}

/// Writes `bytes` to `path` atomically.
pub fn write_bytes_atomic(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let tmp = temp_name(path);
    {
        let mut f = File::create(&tmp)?;
        f.write_all(bytes)?;
        sync_file(&f)?;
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_group_commit_syncs_the_file_system_and_the_files_read_back_whole() {
        let dir = std::env::temp_dir().join(format!("vesphase-atomic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        // Grouping is process-wide: the other tests of this binary then skip their fsyncs,
        // which changes no byte they write.
        assert_eq!(group_commits(), cfg!(target_os = "linux"));
        let path = dir.join("summary.json");
        write_json_atomic(&path, &serde_json::json!({"steps": 12})).unwrap();
        write_bytes_atomic(&dir.join("summary.csv"), b"key\n").unwrap();
        commit(&dir).unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "{\n  \"steps\": 12\n}\n"
        );
        assert_eq!(std::fs::read(dir.join("summary.csv")).unwrap(), b"key\n");
        // No temporary file is left beside them.
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
        // A folder that is not there is an error, not a silent success.
        assert!(commit(&dir.join("missing")).is_err() || !cfg!(target_os = "linux"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
