//! The settled points one process knows of: an in-memory index from a point's key to the
//! verified summary of the run that stands for it, so that the tables, the refinement rounds
//! and the schedule look a point up by its key instead of reading and verifying every point's
//! files again after each one finishes (which made a sweep's own cost grow like P² in its
//! points P).
//!
//! A point enters the ledger only after [`standing`] judged its files (summary parsed, of
//! this scene, both outputs holding exactly the bytes it records) and found it settled
//! ([`is_settled`]); a settled point is final, so it never leaves. A process fills its ledger
//! once when it starts ([`Ledger::scan`]), adds the points it runs as they settle
//! ([`Ledger::settle`]), and takes in the points other processes settled ([`Ledger::learn`]:
//! one `stat` of each point it does not know, a full judgement only of those that have a
//! summary) before it writes tables or computes a refinement round.

use super::{is_settled, point_dir, standing};
use crate::policy::refine::Outcome;
use crate::run::PointSummary;
use crate::spec::{Point, SweepSpec};
use std::collections::HashMap;
use std::path::Path;

/// The verified summary of `point` when its files say it is settled, else `None`: what
/// [`Ledger::settle`] records, for a caller that judges outside a lock on the ledger. Cost:
/// one point's [`standing`] (a read of its summary and a pass over its output files).
pub fn judge(root: &Path, spec: &SweepSpec, point: &Point) -> Option<PointSummary> {
    let current = standing(root, point, spec);
    if !is_settled(&current) {
        return None;
    }
    match current.stored {
        crate::run::stored::Stored::Finished(s) => Some(*s),
        _ => None,
    }
}

/// Key → summary of every settled point this process has verified.
#[derive(Debug, Default)]
pub struct Ledger {
    settled: HashMap<String, PointSummary>,
}

impl Ledger {
    /// The ledger of `points` as their files stand: judges every point once. Cost: one read of
    /// each point's summary and one pass over its output files (the checksums).
    pub fn scan(root: &Path, spec: &SweepSpec, points: &[Point]) -> Self {
        let mut ledger = Self::default();
        for p in points {
            ledger.settle(root, spec, p);
        }
        ledger
    }

    /// Judges `point`'s files and records it when settled; returns whether it is. Cost: one
    /// point's [`standing`].
    pub fn settle(&mut self, root: &Path, spec: &SweepSpec, point: &Point) -> bool {
        if self.settled.contains_key(&point.key) {
            return true;
        }
        match judge(root, spec, point) {
            Some(s) => {
                self.record(point, s);
                true
            }
            None => false,
        }
    }

    /// Records `point` as settled with the verified summary `s` ([`judge`]'s).
    pub fn record(&mut self, point: &Point, s: PointSummary) {
        self.settled.insert(point.key.clone(), s);
    }

    /// Takes in the points of `points` that settled since this ledger last looked (another
    /// process's, or this one's other threads'): judges each unknown point that has a
    /// `summary.json`. Returns how many it added. Cost: one `stat` per unknown point.
    pub fn learn(&mut self, root: &Path, spec: &SweepSpec, points: &[Point]) -> usize {
        let before = self.settled.len();
        for p in points {
            if !self.settled.contains_key(&p.key)
                && point_dir(root, p).join("summary.json").exists()
            {
                self.settle(root, spec, p);
            }
        }
        self.settled.len() - before
    }

    /// The verified summary of a settled point.
    pub fn get(&self, key: &str) -> Option<&PointSummary> {
        self.settled.get(key)
    }

    /// Whether the point of `key` is settled.
    pub fn contains(&self, key: &str) -> bool {
        self.settled.contains_key(key)
    }

    /// A settled point's outcome, as refinement and `boundary.csv` read it.
    pub fn outcome(&self, p: &Point) -> Option<Outcome> {
        self.get(&p.key).map(Outcome::of)
    }

    /// How many settled points it holds.
    pub fn len(&self) -> usize {
        self.settled.len()
    }

    /// Whether it holds none.
    pub fn is_empty(&self) -> bool {
        self.settled.is_empty()
    }
}
