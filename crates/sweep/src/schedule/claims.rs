//! Point claims: a process runs a point only after creating its `claim.json` with
//! `create_new` (atomic on POSIX file systems, NFS ≥ 3 included), so any number of
//! `vesphase sweep` processes on one results folder divide the points and never run one twice
//! at once. A claim holds host, pid and a heartbeat; it is stale when its process is gone (same
//! host, no `/proc/<pid>`) or its heartbeat is older than [`STALE_AFTER`] (another host).
//! A stale claim is taken over by renaming it away and checking that what was moved is the
//! claim judged stale (otherwise it is put back): two takers cannot both win. (A third process
//! creating a claim in the instant between a mistaken rename and its undoing is not excluded.)
//! A holder only refreshes or removes a claim that is still its own.
//!
//! Clocks of different hosts need not agree: a heartbeat more than the timeout in the future
//! cannot be judged by its age (its host's clock is ahead, or the file was written by hand), so
//! it is suspect, and the waiting sweep judges it by whether the claim still changes: unchanged
//! for the timeout on the waiter's own clock, it is taken over ([`Waiting`]).

use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

pub use crate::spec::STALE_AFTER;

/// Seconds between heartbeats of a running point under `timeout`: ten beats per timeout, at
/// most every 30 s.
pub fn beat_every(timeout: f64) -> f64 {
    (timeout / 10.0).min(30.0)
}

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

/// `HH:MM:SS UTC` of a Unix time (for messages that say until when a sweep waits).
pub fn utc_clock(unix: f64) -> String {
    let s = unix.max(0.0) as u64 % 86_400;
    format!("{:02}:{:02}:{:02} UTC", s / 3600, (s / 60) % 60, s % 60)
}

/// This machine's host name.
pub fn hostname() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .or_else(|_| std::fs::read_to_string("/etc/hostname"))
        .map(|s| s.trim().to_string())
        .unwrap_or_else(|_| "unknown".into())
}

impl Claim {
    /// Why the claiming process is judged gone, if it is: on this host, its pid no longer
    /// exists; anywhere, its heartbeat is older than `timeout` seconds.
    pub fn stale_reason(&self, timeout: f64, now: f64) -> Option<String> {
        if self.host == hostname() && !Path::new(&format!("/proc/{}", self.pid)).exists() {
            return Some(format!("process {} no longer runs on this host", self.pid));
        }
        let silent = now - self.heartbeat;
        (silent > timeout)
            .then(|| format!("no heartbeat for {silent:.0} s (timeout {timeout:.0} s)"))
    }

    /// Whether the claim is stale (see [`Claim::stale_reason`]).
    pub fn is_stale(&self, timeout: f64) -> bool {
        self.stale_reason(timeout, now()).is_some()
    }

    /// Seconds by which the heartbeat lies in the future beyond `timeout`: such a heartbeat
    /// cannot be judged by its age (see the module docs).
    pub fn future_by(&self, timeout: f64, now: f64) -> Option<f64> {
        let ahead = self.heartbeat - now;
        (ahead > timeout).then_some(ahead)
    }
}

/// A claim this process holds; dropping it releases the point.
pub struct Held {
    path: PathBuf,
    claim: Claim,
    last_beat: f64,
    beat_every: f64,
}

/// Outcome of trying to claim a point.
pub enum Attempt {
    /// Ours now.
    Won(Held),
    /// Another live process runs it: its claim, and the claim file's bytes as read.
    Busy(Claim, Vec<u8>),
}

fn claim_path(dir: &Path) -> PathBuf {
    dir.join("claim.json")
}

/// Reads a point's claim, if any.
pub fn read(dir: &Path) -> Option<Claim> {
    serde_json::from_str(&std::fs::read_to_string(claim_path(dir)).ok()?).ok()
}

/// Tries to claim the point in `dir`, taking over a stale claim (`timeout`: seconds of silence
/// after which another host's claim is abandoned).
pub fn try_claim(dir: &Path, timeout: f64) -> std::io::Result<Attempt> {
    try_claim_judged(dir, timeout, &|_: &[u8]| false)
}

/// Creates `path` holding `bytes`, or fails with `AlreadyExists` if it is there: the bytes go
/// to a file of this process's own first and are hard-linked into place, so no other process
/// ever reads a claim half-written (it used to see an empty one, "held by ? pid 0", between
/// the create and the write); a link is atomic on local and network file systems alike. No
/// fsync: a claim speaks for a live process only, and after a crash of the machine a lost or
/// empty one is judged like any silent claim (taken over once unchanged for the timeout).
fn create_whole(dir: &Path, path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let own = dir.join(format!("claim.new.{}.{n}", std::process::id()));
    std::fs::write(&own, bytes)?;
    let linked = std::fs::hard_link(&own, path);
    let _ = std::fs::remove_file(&own);
    linked
}

/// [`try_claim`], also taking over a claim whose bytes `abandoned` says are abandoned (the
/// waiter saw them unchanged for the timeout).
pub fn try_claim_judged(
    dir: &Path,
    timeout: f64,
    abandoned: &dyn Fn(&[u8]) -> bool,
) -> std::io::Result<Attempt> {
    let path = claim_path(dir);
    for _ in 0..3 {
        let claim = Claim {
            host: hostname(),
            pid: std::process::id(),
            since: now(),
            heartbeat: now(),
        };
        match create_whole(dir, &path, serde_json::to_string(&claim)?.as_bytes()) {
            Ok(()) => {
                let last_beat = claim.heartbeat;
                return Ok(Attempt::Won(Held {
                    path,
                    claim,
                    last_beat,
                    beat_every: beat_every(timeout),
                }));
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                let Ok(seen) = std::fs::read(&path) else {
                    continue;
                };
                let parsed: Option<Claim> = serde_json::from_slice(&seen).ok();
                let stale = abandoned(&seen)
                    || match &parsed {
                        Some(other) => other.is_stale(timeout),
                        // Empty or torn: a claim being written this instant, or one whose writer
                        // died between creating and writing it. Give it a few seconds.
                        None => file_age(&path).is_some_and(|age| age > UNREADABLE_AFTER),
                    };
                if !stale {
                    return Ok(Attempt::Busy(parsed.unwrap_or_else(unknown_claim), seen));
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
                        let now_there = std::fs::read(&path).unwrap_or_default();
                        return Ok(Attempt::Busy(
                            read(dir).unwrap_or_else(unknown_claim),
                            now_there,
                        ));
                    }
                    let _ = std::fs::remove_file(&away);
                }
            }
            Err(e) => return Err(e),
        }
    }
    let now_there = std::fs::read(&path).unwrap_or_default();
    Ok(Attempt::Busy(
        read(dir).unwrap_or_else(unknown_claim),
        now_there,
    ))
}

/// A waiter's watch on claims held elsewhere: when each was first seen with its current bytes,
/// on this process's clock. A claim unchanged for the timeout is abandoned whatever its
/// heartbeat says (a live holder rewrites it every [`beat_every`] seconds).
#[derive(Default)]
pub struct Waiting {
    seen: std::collections::HashMap<PathBuf, (Vec<u8>, std::time::Instant)>,
}

impl Waiting {
    /// Records the claim bytes of `dir` as seen now; returns whether this is news (first sight,
    /// or changed since), so the waiter says once what it waits for.
    pub fn observe(&mut self, dir: &Path, bytes: &[u8]) -> bool {
        match self.seen.get(dir) {
            Some((b, _)) if b == bytes => false,
            _ => {
                self.seen.insert(
                    dir.to_path_buf(),
                    (bytes.to_vec(), std::time::Instant::now()),
                );
                true
            }
        }
    }

    /// Whether `bytes` are what `dir`'s claim has held, unchanged, for `timeout` seconds.
    pub fn unchanged_for(&self, dir: &Path, bytes: &[u8], timeout: f64) -> bool {
        self.seen
            .get(dir)
            .is_some_and(|(b, t)| b == bytes && t.elapsed().as_secs_f64() > timeout)
    }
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

    /// Refreshes the heartbeat (atomic rewrite) once [`beat_every`] seconds of the claim
    /// timeout have passed since the last beat, unless the claim has been taken over.
    pub fn beat(&mut self) {
        let t = now();
        if t - self.last_beat < self.beat_every || !self.still_ours() {
            return;
        }
        self.last_beat = t;
        self.claim.heartbeat = t;
        if let Ok(text) = serde_json::to_vec(&self.claim) {
            let _ = crate::atomic::write_derived_atomic(&self.path, &text);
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
        let held = match try_claim(&dir, STALE_AFTER).unwrap() {
            Attempt::Won(h) => h,
            Attempt::Busy(..) => panic!("fresh point must be claimable"),
        };
        assert!(
            matches!(try_claim(&dir, STALE_AFTER).unwrap(), Attempt::Busy(..)),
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
        assert!(dead.is_stale(STALE_AFTER));
        assert!(
            matches!(try_claim(&dir, STALE_AFTER).unwrap(), Attempt::Won(_)),
            "a stale claim must be taken over"
        );
        // Another host's claim is live while its heartbeat is fresh.
        let remote = Claim {
            host: "elsewhere".into(),
            pid: 1,
            since: now(),
            heartbeat: now(),
        };
        assert!(!remote.is_stale(STALE_AFTER));
        assert!(
            Claim {
                heartbeat: now() - 2.0 * STALE_AFTER,
                ..remote.clone()
            }
            .is_stale(STALE_AFTER)
        );
        // A heartbeat far in the future is not stale by age, but flagged; a waiter that sees
        // its bytes unchanged for the timeout takes it over.
        let future = Claim {
            heartbeat: now() + 3600.0,
            ..remote
        };
        assert!(!future.is_stale(STALE_AFTER));
        let ahead = future.future_by(STALE_AFTER, now()).unwrap();
        assert!((ahead - 3600.0).abs() < 5.0, "{ahead}");
        let bytes = serde_json::to_vec(&future).unwrap();
        std::fs::write(claim_path(&dir), &bytes).unwrap();
        let mut w = Waiting::default();
        assert!(w.observe(&dir, &bytes), "first sight is news");
        assert!(!w.observe(&dir, &bytes), "the same bytes are not");
        assert!(!w.unchanged_for(&dir, &bytes, 0.05));
        std::thread::sleep(std::time::Duration::from_millis(80));
        assert!(w.unchanged_for(&dir, &bytes, 0.05));
        assert!(matches!(
            try_claim(&dir, STALE_AFTER).unwrap(),
            Attempt::Busy(..)
        ));
        assert!(matches!(
            try_claim_judged(&dir, STALE_AFTER, &|b: &[u8]| w
                .unchanged_for(&dir, b, 0.05))
            .unwrap(),
            Attempt::Won(_)
        ));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
