//! What a run directory's files are known to hold: a length and an FNV-1a (64-bit) checksum of
//! the bytes, kept while the file is written and recorded in the checkpoint and the summary,
//! so a resume or a re-launch trusts a file only after checking it (a crash can leave a CSV
//! cut short, a disk or a hand can change it).

use serde::{Deserialize, Serialize};
use std::cell::Cell;
use std::io::{self, Read, Write};
use std::path::Path;
use std::rc::Rc;

/// Files found to match a digest: (path, length, modification time, digest).
type Verified = std::collections::HashSet<(
    std::path::PathBuf,
    u64,
    Option<std::time::SystemTime>,
    Digest,
)>;
static VERIFIED: std::sync::LazyLock<std::sync::Mutex<Verified>> =
    std::sync::LazyLock::new(Default::default);

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
const FNV_PRIME: u64 = 0x0000_0100_0000_01b3;

/// Length and checksum of a file's first `bytes` bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Digest {
    /// Bytes covered.
    pub bytes: u64,
    /// FNV-1a of those bytes.
    pub fnv1a: u64,
}

impl Default for Digest {
    fn default() -> Self {
        Self {
            bytes: 0,
            fnv1a: FNV_OFFSET,
        }
    }
}

impl Digest {
    /// Extends the digest by `data`. Cost O(len).
    pub fn update(&mut self, data: &[u8]) {
        let mut h = self.fnv1a;
        for &b in data {
            h ^= b as u64;
            h = h.wrapping_mul(FNV_PRIME);
        }
        self.fnv1a = h;
        self.bytes += data.len() as u64;
    }

    /// The digest of the first `len` bytes of `path`; `None` if the file is shorter. Cost: one
    /// read of those bytes.
    pub fn of_prefix(path: &Path, len: u64) -> io::Result<Option<Digest>> {
        let mut f = std::fs::File::open(path)?;
        if f.metadata()?.len() < len {
            return Ok(None);
        }
        let mut d = Digest::default();
        let mut buf = vec![0u8; 1 << 16];
        let mut left = len;
        while left > 0 {
            let want = buf.len().min(left as usize);
            let n = f.read(&mut buf[..want])?;
            if n == 0 {
                return Ok(None);
            }
            d.update(&buf[..n]);
            left -= n as u64;
        }
        Ok(Some(d))
    }

    /// Checks `path` against this digest: `whole` asks that the file hold exactly these bytes
    /// (a finished run), otherwise that it begin with them (a checkpoint's prefix; rows written
    /// after the checkpoint are cut on resume). The error says what differs.
    pub fn verify(&self, path: &Path, whole: bool) -> Result<(), String> {
        let len = match std::fs::metadata(path) {
            Ok(m) => m.len(),
            Err(e) if e.kind() == io::ErrorKind::NotFound => return Err("is missing".into()),
            Err(e) => return Err(format!("cannot be read: {e}")),
        };
        if len < self.bytes || (whole && len != self.bytes) {
            return Err(format!(
                "is {len} bytes, {} records {}",
                if whole {
                    "the summary"
                } else {
                    "the checkpoint"
                },
                self.bytes
            ));
        }
        // A file verified before and not modified since (same length and modification time)
        // is not read again: a sweep judges every point several times.
        let stamp = std::fs::metadata(path).and_then(|m| m.modified()).ok();
        let memo_key = (path.to_path_buf(), len, stamp, *self);
        if stamp.is_some() && VERIFIED.lock().unwrap().contains(&memo_key) {
            return Ok(());
        }
        match Digest::of_prefix(path, self.bytes) {
            Ok(Some(d)) if d == *self => {
                if stamp.is_some() {
                    VERIFIED.lock().unwrap().insert(memo_key);
                }
                Ok(())
            }
            Ok(_) => Err(format!(
                "its first {} bytes differ from what was written (checksum mismatch)",
                self.bytes
            )),
            Err(e) => Err(format!("cannot be read: {e}")),
        }
    }
}

/// A writer that keeps the [`Digest`] of everything that reached the file, shared with
/// whoever records it (the checkpointer).
pub struct Digesting<W> {
    inner: W,
    digest: Rc<Cell<Digest>>,
}

impl<W> Digesting<W> {
    /// Wraps `inner`, continuing from `start` (the digest of what the file already holds).
    pub fn new(inner: W, start: Digest) -> Self {
        Self {
            inner,
            digest: Rc::new(Cell::new(start)),
        }
    }

    /// The shared digest.
    pub fn digest(&self) -> Rc<Cell<Digest>> {
        Rc::clone(&self.digest)
    }
}

impl<W: Write> Write for Digesting<W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = self.inner.write(buf)?;
        let mut d = self.digest.get();
        d.update(&buf[..n]);
        self.digest.set(d);
        Ok(n)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.inner.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn digest_of_written_bytes_matches_the_file_and_catches_damage() {
        let dir = std::env::temp_dir().join(format!("vesphase-digest-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.csv");
        let mut w = Digesting::new(std::fs::File::create(&path).unwrap(), Digest::default());
        let d = w.digest();
        w.write_all(b"t,x\n0,1\n").unwrap();
        w.write_all(b"1,2\n").unwrap();
        w.flush().unwrap();
        let whole = d.get();
        assert_eq!(whole.bytes, 12);
        assert_eq!(Digest::of_prefix(&path, 12).unwrap(), Some(whole));
        assert!(whole.verify(&path, true).is_ok());
        // FNV-1a 64 of the empty input is the offset basis; of "a" the published 0xaf63dc4c8601ec8c.
        let mut a = Digest::default();
        a.update(b"a");
        assert_eq!(a.fnv1a, 0xaf63_dc4c_8601_ec8c);
        // Cut short, changed, or grown: each is caught.
        std::fs::write(&path, b"t,x\n0,1\n1,").unwrap();
        assert!(
            whole
                .verify(&path, true)
                .unwrap_err()
                .contains("is 10 bytes")
        );
        std::fs::write(&path, b"t,x\n0,9\n1,2\n").unwrap();
        assert!(whole.verify(&path, true).unwrap_err().contains("checksum"));
        std::fs::write(&path, b"t,x\n0,1\n1,2\n2,3\n").unwrap();
        assert!(whole.verify(&path, true).is_err());
        assert!(
            whole.verify(&path, false).is_ok(),
            "a longer file keeps the prefix"
        );
        std::fs::remove_file(&path).unwrap();
        assert_eq!(whole.verify(&path, false).unwrap_err(), "is missing");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
