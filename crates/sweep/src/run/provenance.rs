//! Which code made a result: the vesphase version, the git commit of the build and whether its
//! sources differed from that commit (taken at build time by `build.rs`, with `git`, no
//! dependency). Every run records it in its `summary.json` and checkpoint, `summary.csv` has it
//! per point, and `vesphase status` names the points another build made.
//!
//! **Resume policy.** A checkpoint is continued only by the build that wrote it: a run resumed
//! by another build would be a result of two codes, reproducible by neither. A checkpoint of
//! another build (or of one before provenance) is judged like damage — its files are set
//! aside, kept, and the point is rerun from its start by the running build; the message names
//! both builds. A *finished* point of another build is kept as it is (a result is what its
//! build computed, and its scene key says the physics asked for is the same); `vesphase
//! status` lists such points so a user can rerun them on purpose. Two builds from one commit
//! with uncommitted changes both read `-dirty` and cannot be told apart.

use serde::{Deserialize, Serialize};

/// A build of vesphase.
#[derive(Clone, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Build {
    /// The workspace version (`Cargo.toml`).
    pub version: String,
    /// The git commit the sources were at (40 hex digits), or `unknown`.
    pub commit: String,
    /// Whether the compiled sources differed from the commit; `None` where git could not tell.
    pub dirty: Option<bool>,
}

/// `vesphase 0.1.0 (1cc73bf2a4e5, dirty)`-style label of the running build, as a constant.
pub const CURRENT_LABEL: &str = concat!(
    env!("CARGO_PKG_VERSION"),
    " (",
    env!("VESPHASE_COMMIT"),
    ", dirty: ",
    env!("VESPHASE_DIRTY"),
    ")"
);

impl Build {
    /// The running build.
    pub fn current() -> Self {
        Self {
            version: env!("CARGO_PKG_VERSION").to_string(),
            commit: env!("VESPHASE_COMMIT").to_string(),
            dirty: match env!("VESPHASE_DIRTY") {
                "true" => Some(true),
                "false" => Some(false),
                _ => None,
            },
        }
    }

    /// Short form: the version, 12 digits of the commit, and `-dirty` where it was.
    pub fn label(&self) -> String {
        let commit: String = self.commit.chars().take(12).collect();
        let dirty = match self.dirty {
            Some(true) => "-dirty",
            Some(false) => "",
            None => "-unknown",
        };
        format!("{} {commit}{dirty}", self.version)
    }
}

/// The label of a recorded build, `before provenance` for a result that records none.
pub fn label_of(build: Option<&Build>) -> String {
    build.map_or_else(|| "before provenance".to_string(), Build::label)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_running_build_knows_its_commit_and_labels_it_short() {
        let b = Build::current();
        assert_eq!(b.version, env!("CARGO_PKG_VERSION"));
        // Built from this repository: a 40-digit commit (CI's fresh clone is a repository too).
        assert_eq!(b.commit.len(), 40, "{b:?}");
        assert!(b.commit.chars().all(|c| c.is_ascii_hexdigit()), "{b:?}");
        assert!(b.dirty.is_some(), "{b:?}");
        let label = b.label();
        assert!(
            label.starts_with(&format!("{} {}", b.version, &b.commit[..12])),
            "{label}"
        );
        assert_eq!(label.ends_with("-dirty"), b.dirty == Some(true));
        let other = Build {
            commit: "0".repeat(40),
            dirty: Some(false),
            ..b.clone()
        };
        assert_eq!(other.label(), format!("{} 000000000000", b.version));
        assert_eq!(label_of(None), "before provenance");
    }
}
