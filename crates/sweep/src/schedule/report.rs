//! Where a sweep tells how it is going. The grid runner calls a [`Reporter`] and does not know
//! who draws: the command line's progress bars, a log, or nothing in a test.

use crate::spec::Point;

/// Receives a sweep's progress. Called from the worker threads, so it must be `Sync`; every
/// method has a do-nothing default except [`Reporter::log`], which goes to stderr.
pub trait Reporter: Sync {
    /// The sweep starts: `total` points, `done` of them finished before this invocation.
    fn begin(&self, _total: usize, _done: usize) {}
    /// Refinement added points: the sweep now has `total`.
    fn grown(&self, _total: usize) {}
    /// A worker claimed `point` and starts (or resumes) its simulation.
    fn started(&self, _point: &Point) {}
    /// `point` reached time `t` (flow time units) at a delivered sample.
    fn advanced(&self, _point: &Point, _t: f64) {}
    /// `point`'s simulation returned (finished, failed or interrupted).
    fn finished(&self, _point: &Point) {}
    /// One more point of the grid is done.
    fn point_done(&self) {}
    /// A line for the user (a failed point, an unwritable table).
    fn log(&self, line: &str) {
        eprintln!("sweep: {line}");
    }
    /// The sweep's workers have all returned.
    fn end(&self) {}
}

/// A reporter that only logs.
pub struct Silent;

impl Reporter for Silent {}
