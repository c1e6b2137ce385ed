//! # vesphase-sweep
//!
//! Runs scenes and grids of them, and draws the phase diagram. Three jobs, one folder each:
//!
//! - [`run`]: one scene in one directory — the simulation with its observers (trajectory and
//!   shape writer, checkpoints, the classifier with early stop, Ctrl-C) and its `summary.json`.
//!   `vesphase run` is [`run::execute`]; so is every point of a sweep.
//! - [`grid`]: a (Ca, λ) sweep — the spec and its points, scheduling across cores, claims
//!   that let several processes (a Slurm array) share one results folder, `summary.csv`, and
//!   [`grid::status`]. `vesphase sweep` is [`grid::run_sweep`].
//! - [`plot`]: the phase diagram as SVG from stored results alone, and the SVG helpers
//!   (fonts, colour bars, ticks, rasters) every figure of the project shares.
//!
//! Data flows one way: the solver produces samples; observers in [`run`] write them,
//! checkpoint the state and feed the classifier; [`grid`] collects per-point summaries into
//! `summary.csv`; [`plot`] reads `summary.csv`. The studies (`vesphase-study`) and the command
//! line (`vesphase-cli`) build on this crate; it knows neither.
//!
//! ```no_run
//! use vesphase_sweep::grid::{SweepArgs, Silent, run_sweep};
//! let report = run_sweep(
//!     &SweepArgs {
//!         spec_path: "sweeps/tg-phase-quick.json".into(),
//!         results: "results".into(),
//!         jobs: 2,
//!     },
//!     &Silent,
//! )
//! .unwrap();
//! println!("{} of {} points failed", report.failed, report.total);
//! ```

pub mod atomic;
pub mod error;
pub mod grid;
pub mod json;
pub mod plot;
pub mod run;

pub use error::SweepError;
