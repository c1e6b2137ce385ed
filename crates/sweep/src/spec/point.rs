//! One point of a sweep: its scene, keyed by a hash of the scene's JSON (as signac keys its
//! jobs by state point), so a changed physics field makes a new point and a stale result is
//! never reused.

use vesphase_solver::Scene;

/// One point of the grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// 16 hex digits of the FNV-1a hash of the scene's JSON.
    pub key: String,
    /// The full scene.
    pub scene: Scene,
    /// Index of the start in `starts` (0 without starts).
    pub start_index: usize,
    /// 0 for a point of the grid; r for one added by the r-th round of refinement.
    pub round: usize,
}

impl Point {
    /// `, M = 4, φ = 0.08, seed 1` for a crowd (a scene with a `suspension`), empty for one
    /// vesicle: what tells a crowd's points apart where Ca and λ are printed.
    pub fn crowd_note(&self) -> String {
        self.scene.suspension.as_ref().map_or(String::new(), |g| {
            format!(
                ", M = {}, φ = {}, seed {}",
                g.count,
                crate::number::show(g.area_fraction),
                g.seed
            )
        })
    }
}

/// FNV-1a (64 bit) of the scene's canonical JSON (fields in declaration order, shortest
/// round-trip floats), as 16 hex digits.
pub fn scene_key(scene: &Scene) -> String {
    let text = serde_json::to_string(scene).expect("a scene always serialises");
    format!("{:016x}", fnv1a(text.as_bytes()))
}

/// FNV-1a, 64 bit. Cost O(len).
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}
