//! # vesphase-study
//!
//! Studies built on the runner (`vesphase-sweep`), each a module folder with its data apart
//! from its drawing (the drawing reads the data; the data never imports the drawing):
//!
//! - [`paper`]: the figures of Kabacaoglu & Lushi, *Cross-stream migration of a vesicle in
//!   vortical flows*, from this project's own runs (`vesphase figure`): which runs each
//!   figure needs ([`paper::runs`]), the stored runs as read back ([`paper::data`]), the
//!   drawings ([`paper::draw`]) and `results/paper/summary.json` ([`paper::record`]).
//! - [`accuracy`]: speed against accuracy (`vesphase accuracy`): one scene on a ladder of
//!   resolutions against the finest ([`accuracy::ladder`](mod@accuracy::ladder)) and its
//!   Pareto plot ([`accuracy::plot`]).
//!
//! Errors are [`StudyError`]s (wrapping the runner's [`vesphase_sweep::SweepError`] where a
//! run itself went wrong); the command line decides their exit codes.
//!
//! Speed against accuracy on a small scale: two fixed-step rungs at N = 16 of a short shear
//! run, the coarser compared with the finer:
//!
//! ```
//! use vesphase_solver::Scene;
//! use vesphase_study::accuracy::{ladder::compare, run_ladder, step_rungs};
//!
//! let scene = Scene::from_json(
//!     r#"{
//!         "flow": { "kind": "shear" }, "capillary": 1,
//!         "vesicle": { "reduced_area": 0.8, "center": [0, 0], "angle_deg": 45 },
//!         "duration": 0.1,
//!         "resolution": { "points": 16, "dt": 0.01, "order": 1 }
//!     }"#,
//! )?;
//! let rungs = step_rungs(&[16], &[0.02, 0.01], &[1]);
//! let names: Vec<&str> = rungs.iter().map(|r| r.name.as_str()).collect();
//! assert_eq!(names, ["N16-dt2e-2-o1", "N16-dt1e-2-o1"]);
//! let results = run_ladder(&scene, &rungs, 1, &|r| println!("{}: {} steps", r.name, r.steps))?;
//! assert_eq!((results[0].steps, results[1].steps), (5, 10));
//! let c = compare(&results[0], &results[1]);
//! println!("{c:?}");
//! assert!(c.center_error.is_some_and(|e| e < 1e-2));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! The paper's Fig. 2 from stored runs (simulating those not stored yet: hours), as
//! `fig2.svg`, `fig2.pdf` and `fig2.png`:
//!
//! ```no_run
//! use vesphase_study::paper::{FigureName, FigureOptions, figure_command};
//! let lines = figure_command(&FigureOptions {
//!     name: FigureName::Fig2,
//!     out: "results/paper".into(),
//!     scenes: "sweeps/paper".into(),
//!     rerun: false,
//!     jobs: 1,
//!     progress: vesphase_sweep::run::no_progress,
//!     formats: vesphase_sweep::plot::export::Format::ALL.to_vec(),
//! })?;
//! for l in lines {
//!     println!("{l}");
//! }
//! # Ok::<(), vesphase_study::StudyError>(())
//! ```

pub mod accuracy;
pub mod error;
pub mod paper;

pub use error::StudyError;
