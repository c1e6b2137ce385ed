//! Point claims: a process runs a point only after creating its `claim.json` with
//! `create_new` (atomic on POSIX file systems, NFS ≥ 3 included), so any number of
//! `vesphase sweep` processes on one results folder divide the points and never run one twice
//! at once. A claim holds host, pid and a heartbeat; it is stale when its process is gone (same
//! host, no `/proc/<pid>`) or its heartbeat is older than [`STALE_AFTER`] (another host).
//! A stale claim is taken over by renaming it away first: only one taker's rename succeeds.

use serde::{Deserialize, Serialize};
use std::fs::OpenOptions;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

/// Heartbeats older than this mark a claim from another host as abandoned (seconds). A running
/// point beats every [`BEAT_EVERY`] seconds, so this is ten missed beats.
pub const STALE_AFTER: f64 = 300.0;
/// Seconds between heartbeats of a running point.
pub const BEAT_EVERY: f64 = 30.0;

/// The content of `claim.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Claim {
    /// Host name of the claiming process.
    pub host: String,
    /// Its process id.
    pub pid: u32,
    /// Unix seconds of the claim.
    pub since: f64,
    /// Unix seconds of the last heartbeat.
    pub heartbeat: f64,
}

/// Unix time in seconds.
pub fn now() -> f64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.as_secs_f64())
        .unwrap_or(0.0)
}

/// This machine's host name.
pub fn hostname() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .or_else(|_| std::fs::read_to_string("/etc/hostname"))
        .map(|s| s.trim().to_string())
        .unwrap_or_else(|_| "unknown".into())
}

impl Claim {
    /// Whether the claiming process is gone.
    pub fn is_stale(&self) -> bool {
        if self.host == hostname() {
            return !Path::new(&format!("/proc/{}", self.pid)).exists();
        }
        now() - self.heartbeat > STALE_AFTER
    }
}

/// A claim this process holds; dropping it releases the point.
pub struct Held {
    path: PathBuf,
    claim: Claim,
    last_beat: f64,
}

/// Outcome of trying to claim a point.
pub enum Attempt {
    /// Ours now.
    Won(Held),
    /// Another live process runs it.
    Busy(Claim),
}

fn claim_path(dir: &Path) -> PathBuf {
    dir.join("claim.json")
}

/// Reads a point's claim, if any.
pub fn read(dir: &Path) -> Option<Claim> {
    serde_json::from_str(&std::fs::read_to_string(claim_path(dir)).ok()?).ok()
}

/// Tries to claim the point in `dir`, taking over a stale claim.
pub fn try_claim(dir: &Path) -> std::io::Result<Attempt> {
    let path = claim_path(dir);
    for _ in 0..3 {
        let claim = Claim {
            host: hostname(),
            pid: std::process::id(),
            since: now(),
            heartbeat: now(),
        };
        match OpenOptions::new().write(true).create_new(true).open(&path) {
            Ok(mut f) => {
                f.write_all(serde_json::to_string(&claim)?.as_bytes())?;
                f.sync_all()?;
                let last_beat = claim.heartbeat;
                return Ok(Attempt::Won(Held {
                    path,
                    claim,
                    last_beat,
                }));
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                match read(dir) {
                    // A claim being written this instant reads as empty: treat as busy.
                    None => {
                        return Ok(Attempt::Busy(Claim {
                            host: "?".into(),
                            pid: 0,
                            since: now(),
                            heartbeat: now(),
                        }));
                    }
                    Some(other) if !other.is_stale() => return Ok(Attempt::Busy(other)),
                    Some(_) => {
                        let away = dir.join(format!(
                            "claim.stale.{}.{}",
                            std::process::id(),
                            now() as u64
                        ));
                        // Only one taker's rename succeeds; the others loop and find a live claim.
                        if std::fs::rename(&path, &away).is_ok() {
                            let _ = std::fs::remove_file(&away);
                        }
                    }
                }
            }
            Err(e) => return Err(e),
        }
    }
    Ok(Attempt::Busy(read(dir).unwrap_or(Claim {
        host: "?".into(),
        pid: 0,
        since: now(),
        heartbeat: now(),
    })))
}

impl Held {
    /// Refreshes the heartbeat if [`BEAT_EVERY`] seconds have passed (atomic rewrite).
    pub fn beat(&mut self) {
        let t = now();
        if t - self.last_beat < BEAT_EVERY {
            return;
        }
        self.last_beat = t;
        self.claim.heartbeat = t;
        if let Ok(text) = serde_json::to_vec(&self.claim) {
            let _ = crate::output::write_bytes_atomic(&self.path, &text);
        }
    }
}

impl Drop for Held {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_claim_at_a_time_and_stale_claims_are_taken_over() {
        let dir = std::env::temp_dir().join(format!("vesphase-claims-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let held = match try_claim(&dir).unwrap() {
            Attempt::Won(h) => h,
            Attempt::Busy(_) => panic!("fresh point must be claimable"),
        };
        assert!(
            matches!(try_claim(&dir).unwrap(), Attempt::Busy(_)),
            "a live claim must block"
        );
        drop(held);
        assert!(!claim_path(&dir).exists(), "dropping releases the claim");
        // A claim by a dead process on this host (pid beyond pid_max) is stale.
        let dead = Claim {
            host: hostname(),
            pid: 4_194_304 + 7,
            since: 0.0,
            heartbeat: 0.0,
        };
        std::fs::write(claim_path(&dir), serde_json::to_string(&dead).unwrap()).unwrap();
        assert!(dead.is_stale());
        assert!(
            matches!(try_claim(&dir).unwrap(), Attempt::Won(_)),
            "a stale claim must be taken over"
        );
        // Another host's claim is live while its heartbeat is fresh.
        let remote = Claim {
            host: "elsewhere".into(),
            pid: 1,
            since: now(),
            heartbeat: now(),
        };
        assert!(!remote.is_stale());
        assert!(
            Claim {
                heartbeat: now() - 2.0 * STALE_AFTER,
                ..remote
            }
            .is_stale()
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
