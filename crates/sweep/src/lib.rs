//! # vesphase-sweep
//!
//! The user-facing layer of vesphase: runs a scene (`vesphase run`) and writes its trajectory,
//! shapes and summary. The `vesphase` binary is a thin command line over this crate.
//!
//! Data flows one way: the solver produces samples, observers here write them, the classifier
//! labels them, and the figure is rendered from stored results.

pub mod cli;
pub mod output;
pub mod progress;
pub mod run;
