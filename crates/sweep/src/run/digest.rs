//! What a run directory's files are known to hold: a length and the SHA-256 of the bytes
//! (FIPS 180-4, the `sha2` crate), kept while the file is written and recorded in the
//! checkpoint and the summary, so a resume or a re-launch trusts a file only after checking it
//! (a crash can leave a CSV cut short, a disk or a hand can change it). A user checks a finished
//! run with common tools: `sha256sum trajectory.csv` prints the `sha256` its `summary.json`
//! records. Results written before SHA-256 record a 64-bit FNV-1a instead; those are still
//! verified by it.
//!
//! The hash of a file being written is kept by [`Hasher`] (its running state); [`Digest`] is
//! the record of a prefix (length and hash). On resume the hasher is rebuilt by reading the
//! verified prefix again, so no hash state is ever stored.

use serde::{Deserialize, Serialize};
use sha2::{Digest as _, Sha256};
use std::cell::RefCell;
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

/// Length and checksum of a file's first `bytes` bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Digest {
    /// Bytes covered.
    pub bytes: u64,
    /// SHA-256 of those bytes, as 64 lowercase hex digits in JSON.
    #[serde(default, with = "hex32", skip_serializing_if = "Option::is_none")]
    pub sha256: Option<[u8; 32]>,
    /// FNV-1a (64-bit) of those bytes: results written before SHA-256 only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fnv1a: Option<u64>,
}

impl Default for Digest {
    /// The digest of no bytes.
    fn default() -> Self {
        Hasher::default().digest()
    }
}

/// The running SHA-256 of a file being written, and its length.
#[derive(Clone, Default)]
pub struct Hasher {
    sha: Sha256,
    bytes: u64,
}

impl Hasher {
    /// Extends the hash by `data`. Cost O(len): 0.58 ns a byte on this machine (its SHA
    /// extensions), half the byte-wise FNV-1a's 1.16 (`cargo bench -p vesphase-sweep --bench
    /// write_path`).
    pub fn update(&mut self, data: &[u8]) {
        self.sha.update(data);
        self.bytes += data.len() as u64;
    }

    /// The digest of what was hashed so far (the state is kept: hashing may go on). O(1).
    pub fn digest(&self) -> Digest {
        Digest {
            bytes: self.bytes,
            sha256: Some(self.sha.clone().finalize().into()),
            fnv1a: None,
        }
    }

    /// The hasher after the first `len` bytes of `path`, and their FNV-1a (for records made
    /// before SHA-256); `None` if the file is shorter. Cost: one read of those bytes.
    pub fn of_prefix(path: &Path, len: u64) -> io::Result<Option<(Hasher, u64)>> {
        let mut f = std::fs::File::open(path)?;
        if f.metadata()?.len() < len {
            return Ok(None);
        }
        let mut h = Hasher::default();
        let mut fnv = FNV_OFFSET;
        let mut buf = vec![0u8; 1 << 16];
        let mut left = len;
        while left > 0 {
            let want = buf.len().min(left as usize);
            let n = f.read(&mut buf[..want])?;
            if n == 0 {
                return Ok(None);
            }
            h.update(&buf[..n]);
            fnv = fnv1a(fnv, &buf[..n]);
            left -= n as u64;
        }
        Ok(Some((h, fnv)))
    }
}

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// FNV-1a (64 bit) continued from `h` over `data`: the checksum of results written before
/// SHA-256, kept to verify them. O(len).
pub fn fnv1a(mut h: u64, data: &[u8]) -> u64 {
    for &b in data {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

impl Digest {
    /// Whether the prefix read as `(hasher, fnv)` is what this digest records (by SHA-256, or
    /// by FNV-1a for a record made before it).
    fn matches(&self, hasher: &Hasher, fnv: u64) -> bool {
        hasher.bytes == self.bytes
            && match (self.sha256, self.fnv1a) {
                (Some(sha), _) => hasher.digest().sha256 == Some(sha),
                (None, Some(f)) => f == fnv,
                (None, None) => false,
            }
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
        match Hasher::of_prefix(path, self.bytes) {
            Ok(Some((h, fnv))) if self.matches(&h, fnv) => {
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

/// A writer that keeps the [`Hasher`] of everything that reached the file, shared with
/// whoever records its digest (the checkpointer).
pub struct Digesting<W> {
    inner: W,
    hasher: Rc<RefCell<Hasher>>,
}

impl<W> Digesting<W> {
    /// Wraps `inner`, continuing from `start` (the hasher of what the file already holds).
    pub fn new(inner: W, start: Hasher) -> Self {
        Self {
            inner,
            hasher: Rc::new(RefCell::new(start)),
        }
    }

    /// The shared hasher.
    pub fn hasher(&self) -> Rc<RefCell<Hasher>> {
        Rc::clone(&self.hasher)
    }
}

impl<W: Write> Write for Digesting<W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        let n = self.inner.write(buf)?;
        self.hasher.borrow_mut().update(&buf[..n]);
        Ok(n)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.inner.flush()
    }
}

/// `Option<[u8; 32]>` as 64 lowercase hex digits.
mod hex32 {
    use serde::{Deserialize, Deserializer, Serializer, de::Error};

    pub fn serialize<S: Serializer>(v: &Option<[u8; 32]>, s: S) -> Result<S::Ok, S::Error> {
        match v {
            Some(b) => s.serialize_str(&b.iter().map(|x| format!("{x:02x}")).collect::<String>()),
            None => s.serialize_none(),
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<[u8; 32]>, D::Error> {
        let Some(text) = Option::<String>::deserialize(d)? else {
            return Ok(None);
        };
        if text.len() != 64 || !text.bytes().all(|c| c.is_ascii_hexdigit()) {
            return Err(D::Error::custom("a SHA-256 is 64 hex digits"));
        }
        let mut out = [0u8; 32];
        for (i, o) in out.iter_mut().enumerate() {
            *o = u8::from_str_radix(&text[2 * i..2 * i + 2], 16).map_err(D::Error::custom)?;
        }
        Ok(Some(out))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hex(d: &Digest) -> String {
        d.sha256
            .unwrap()
            .iter()
            .map(|x| format!("{x:02x}"))
            .collect()
    }

    #[test]
    fn digest_of_written_bytes_matches_the_file_and_catches_damage() {
        let dir = std::env::temp_dir().join(format!("vesphase-digest-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.csv");
        let mut w = Digesting::new(std::fs::File::create(&path).unwrap(), Hasher::default());
        let h = w.hasher();
        w.write_all(b"t,x\n0,1\n").unwrap();
        w.write_all(b"1,2\n").unwrap();
        w.flush().unwrap();
        let whole = h.borrow().digest();
        assert_eq!(whole.bytes, 12);
        assert!(whole.verify(&path, true).is_ok());
        // The published SHA-256 test vectors (FIPS 180-4 examples): "" and "abc".
        assert_eq!(
            hex(&Digest::default()),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"
        );
        let mut abc = Hasher::default();
        abc.update(b"abc");
        assert_eq!(
            hex(&abc.digest()),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
        // What the summary records reads back, and is what `sha256sum` prints.
        let json = serde_json::to_string(&abc.digest()).unwrap();
        assert_eq!(
            json,
            r#"{"bytes":3,"sha256":"ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"}"#
        );
        assert_eq!(serde_json::from_str::<Digest>(&json).unwrap(), abc.digest());
        // A record made before SHA-256 (FNV-1a 64 of "a" is the published 0xaf63dc4c8601ec8c)
        // is still verified by its checksum.
        assert_eq!(fnv1a(FNV_OFFSET, b"a"), 0xaf63_dc4c_8601_ec8c);
        std::fs::write(dir.join("old.csv"), b"a").unwrap();
        let old: Digest =
            serde_json::from_str(r#"{"bytes": 1, "fnv1a": 12638187200555641996}"#).unwrap();
        assert!(old.verify(&dir.join("old.csv"), true).is_ok());
        std::fs::write(dir.join("old.csv"), b"b").unwrap();
        assert!(
            old.verify(&dir.join("old.csv"), true)
                .unwrap_err()
                .contains("checksum")
        );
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
        // The hasher of a verified prefix goes on as if it had never stopped.
        let (mut again, _) = Hasher::of_prefix(&path, 12).unwrap().unwrap();
        assert_eq!(again.digest(), whole);
        again.update(b"2,3\n");
        let (all, _) = Hasher::of_prefix(&path, 16).unwrap().unwrap();
        assert_eq!(again.digest(), all.digest());
        std::fs::remove_file(&path).unwrap();
        assert_eq!(whole.verify(&path, false).unwrap_err(), "is missing");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
