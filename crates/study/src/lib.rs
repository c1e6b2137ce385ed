//! # vesphase-study
//!
//! Studies built on the runner (`vesphase-sweep`), each a module folder with its data apart
//! from its drawing (the drawing reads the data; the data never imports the drawing):
//!
//! - [`paper`]: the figures of Kabacaoglu & Lushi, *Cross-stream migration of a vesicle in
//!   vortical flows*, from this project's own runs (`vesphase figure`): which runs each
//!   figure needs ([`paper::runs`]), the stored runs as read back ([`paper::data`]), the
//!   drawings
//!   ([`paper::draw`]) and `results/paper/summary.json` ([`paper::record`]).
//! - [`accuracy`]: speed against accuracy (`vesphase accuracy`): one scene on a ladder of
//!   resolutions against the finest ([`accuracy::ladder`](mod@accuracy::ladder)) and its Pareto plot
//!   ([`accuracy::plot`]).
//!
//! ```no_run
//! use vesphase_study::paper::{FigureName, figure_command, FigureOptions};
//! figure_command(&FigureOptions {
//!     name: FigureName::Fig2,
//!     out: "results/paper".into(),
//!     scenes: "sweeps/paper".into(),
//!     rerun: false,
//!     jobs: 1,
//!     progress: vesphase_sweep::run::no_progress,
//! })
//! .unwrap();
//! ```

pub mod accuracy;
pub mod error;
pub mod paper;

pub use error::StudyError;
