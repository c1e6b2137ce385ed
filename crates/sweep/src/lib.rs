//! # vesphase-sweep
//!
//! The user-facing layer of vesphase. It runs one scene (`vesphase run`), launches and resumes
//! (Ca, λ) grids across cores (`vesphase sweep`), relabels finished runs (`vesphase classify`)
//! and regenerates the phase diagram from stored results (`vesphase plot`). The `vesphase`
//! binary is a thin command line over this crate.
//!
//! Data flows one way: the solver produces samples; observers here write them, checkpoint the
//! state and feed the classifier; the sweep collects per-point summaries into `summary.csv`; the
//! figure is drawn from `summary.csv` alone.

pub mod accuracy;
pub mod accuracy_plot;
pub mod checkpoint;
pub mod claims;
pub mod cli;
pub mod figure;
pub mod output;
pub mod paper;
pub mod paper_fields;
pub mod paper_plot;
pub mod paper_series;
pub mod plot;
pub mod progress;
pub mod run;
pub mod spec;
pub mod status;
pub mod sweep;
pub mod table;
