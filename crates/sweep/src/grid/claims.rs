//! Point claims: a process runs a point only after creating its `claim.json` with
//! `create_new` (atomic on POSIX file systems, NFS ≥ 3 included), so any number of
//! `vesphase sweep` processes on one results folder divide the points and never run one twice
//! at once. A claim holds host, pid and a heartbeat; it is stale when its process is gone (same
//! host, no `/proc/<pid>`) or its heartbeat is older than [`STALE_AFTER`] (another host).
//! A stale claim is taken over by renaming it away and checking that what was moved is the
//! claim judged stale (otherwise it is put back): two takers cannot both win. (A third process
//! creating a claim in the instant between a mistaken rename and its undoing is not excluded.)
//! A holder only refreshes or removes a claim that is still its own.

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
    /// Whether the claiming process is gone: its heartbeat is older than [`STALE_AFTER`], or, on
    /// this host, its pid no longer exists.
    pub fn is_stale(&self) -> bool {
        let silent = now() - self.heartbeat > STALE_AFTER;
        if self.host == hostname() {
            return silent || !Path::new(&format!("/proc/{}", self.pid)).exists();
        }
        silent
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
                let Ok(seen) = std::fs::read(&path) else {
                    continue;
                };
                let parsed: Option<Claim> = serde_json::from_slice(&seen).ok();
                let stale = match &parsed {
                    Some(other) => other.is_stale(),
                    // Empty or torn: a claim being written this instant, or one whose writer died
                    // between creating and writing it. Give it a few seconds.
                    None => file_age(&path).is_some_and(|age| age > UNREADABLE_AFTER),
                };
                if !stale {
                    return Ok(Attempt::Busy(parsed.unwrap_or_else(unknown_claim)));
                }
                let away = dir.join(format!(
                    "claim.stale.{}.{}",
                    std::process::id(),
                    now() as u64
                ));
                if std::fs::rename(&path, &away).is_ok() {
                    // The rename moved whatever was there at that instant: if it is not the stale
                    // claim we judged (another taker replaced it, or its owner beat), put it back.
                    if std::fs::read(&away).ok().as_deref() != Some(&seen[..]) {
                        let _ = std::fs::hard_link(&away, &path);
                        let _ = std::fs::remove_file(&away);
                        return Ok(Attempt::Busy(read(dir).unwrap_or_else(unknown_claim)));
                    }
                    let _ = std::fs::remove_file(&away);
                }
            }
            Err(e) => return Err(e),
        }
    }
    Ok(Attempt::Busy(read(dir).unwrap_or_else(unknown_claim)))
}

/// Seconds after which an unreadable (empty or torn) claim file counts as abandoned.
pub const UNREADABLE_AFTER: f64 = 10.0;

fn unknown_claim() -> Claim {
    Claim {
        host: "?".into(),
        pid: 0,
        since: now(),
        heartbeat: now(),
    }
}

/// Seconds since `path` was last modified.
pub fn file_age(path: &Path) -> Option<f64> {
    let modified = std::fs::metadata(path).ok()?.modified().ok()?;
    Some(
        SystemTime::now()
            .duration_since(modified)
            .ok()?
            .as_secs_f64(),
    )
}

impl Held {
    /// Whether `claim.json` is still this holder's (same host, pid and claim time).
    fn still_ours(&self) -> bool {
        let on_disk: Option<Claim> = std::fs::read(&self.path)
            .ok()
            .and_then(|b| serde_json::from_slice(&b).ok());
        on_disk.is_some_and(|c| {
            c.host == self.claim.host && c.pid == self.claim.pid && c.since == self.claim.since
        })
    }

    /// Refreshes the heartbeat if [`BEAT_EVERY`] seconds have passed (atomic rewrite), unless
    /// the claim has been taken over.
    pub fn beat(&mut self) {
        let t = now();
        if t - self.last_beat < BEAT_EVERY || !self.still_ours() {
            return;
        }
        self.last_beat = t;
        self.claim.heartbeat = t;
        if let Ok(text) = serde_json::to_vec(&self.claim) {
            let _ = crate::atomic::write_bytes_atomic(&self.path, &text);
        }
    }
}

impl Drop for Held {
    fn drop(&mut self) {
        if self.still_ours() {
            let _ = std::fs::remove_file(&self.path);
        }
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
