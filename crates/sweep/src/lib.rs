//! # vesphase-sweep
//!
//! Runs scenes and grids of them, and draws the phase diagram. Data flows one way, and the
//! modules follow it:
//!
//! - [`spec`]: the sweep file — a base scene, axes over Ca, λ and any further scene field named
//!   by its path (one map per value of every axis beyond the map's two: facets), starts, and
//!   the `refine` section — expanded into [`spec::Point`]s, each a full scene keyed by its JSON.
//! - [`run`]: one scene in one directory — the simulation with its observers (trajectory and
//!   shape writer, checkpoints, the classifier with early stop, Ctrl-C) and its `summary.json`.
//!   `vesphase run` is [`run::execute`]; so is every point of a sweep.
//! - [`policy`]: what a sweep does with a point beyond one run: escalate a failure to a finer
//!   N, extend an undecided run past its duration, refine a regime boundary.
//! - [`folder`]: a sweep's results folder — where each point lives and where it stands.
//! - [`schedule`]: `vesphase sweep` ([`schedule::run_sweep`]) — points longest first on a pool
//!   of threads, claims that let several processes (a Slurm array) share one folder.
//! - [`tables`]: `summary.csv`, `timing.csv` and `boundary.csv`, each file's schema written and
//!   read in one place.
//! - [`status`]: `vesphase status`, where every point of a folder stands.
//! - [`plot`]: the phase diagram and its page from stored results alone (`vesphase plot` is
//!   [`plot::folder::render_figure`]), and the SVG helpers every figure of the project shares.
//!
//! The solver produces samples; observers in [`run`] write them, checkpoint the state and
//! feed the classifier; [`tables`] collects per-point summaries into `summary.csv`; [`plot`]
//! reads it. The studies (`vesphase-study`) and the command line (`vesphase-cli`) build on
//! this crate; it knows neither.
//!
//! Errors are [`SweepError`]s: each variant says what went wrong as data (the path at fault,
//! the field of a bad scene, the time an interrupted run reached) and displays as one line.
//! Which of them are bad input and which failed runs is the caller's to decide; the command
//! line maps them to exit codes.
//!
//! A sweep file expands into its points, each a full scene keyed by a hash of its JSON:
//!
//! ```
//! use vesphase_sweep::spec::SweepSpec;
//!
//! let (spec, points) = SweepSpec::from_json(
//!     r#"{
//!         "name": "doc-grid",
//!         "base": {
//!             "flow": { "kind": "taylor_green", "vortex_size": 18 },
//!             "vesicle": { "reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90 },
//!             "duration": 1,
//!             "resolution": { "points": 16, "dt": 0.01, "order": 1 }
//!         },
//!         "capillary": { "min": 0.1, "max": 10, "count": 3 },
//!         "viscosity_ratio": [1, 10]
//!     }"#,
//! )?;
//! assert_eq!(spec.name, "doc-grid");
//! assert_eq!(points.len(), 6); // 3 capillary numbers × 2 viscosity ratios
//! for p in &points {
//!     let s = &p.scene;
//!     println!("{}: Ca = {:.3}, λ = {}", p.key, s.capillary_or_zero(), s.viscosity_ratio);
//! }
//! let ca: Vec<f64> = points.iter().map(|p| p.scene.capillary_or_zero()).collect();
//! assert!((ca[0] - 0.1).abs() < 1e-12 && (ca[ca.len() - 1] - 10.0).abs() < 1e-9);
//! # Ok::<(), vesphase_solver::SceneError>(())
//! ```
//!
//! One scene run into a folder, as `vesphase run` does (trajectory, shapes, `summary.json`):
//!
//! ```
//! use vesphase_sweep::run::{RunOptions, execute, prepare_output_dir};
//! use vesphase_solver::Scene;
//!
//! let scene = Scene::from_json(
//!     r#"{
//!         "flow": { "kind": "shear" }, "capillary": 1,
//!         "vesicle": { "reduced_area": 0.8, "center": [0, 0], "angle_deg": 45 },
//!         "duration": 0.1,
//!         "resolution": { "points": 16, "dt": 0.01, "order": 1 },
//!         "output": { "every": 5 }
//!     }"#,
//! )?;
//! let dir = std::env::temp_dir().join(format!("vesphase-sweep-doc-{}", std::process::id()));
//! prepare_output_dir(&dir, true)?;
//! let options = RunOptions {
//!     resume: false,
//!     checkpoint_every: None,
//!     early_stop: true,
//!     extra: vec![],
//!     keep_final_state: None,
//! };
//! let summary = execute(&scene, &dir, options)?;
//! assert_eq!(summary.status, vesphase_sweep::run::PointStatus::Completed);
//! assert_eq!(summary.steps, 10);
//! assert!(dir.join("summary.json").exists() && dir.join("trajectory.csv").exists());
//! // A second run into the same folder is refused unless forced: bad input, said as data.
//! let again = prepare_output_dir(&dir, false).unwrap_err();
//! assert!(matches!(again, vesphase_sweep::SweepError::AlreadyHoldsResults { .. }));
//! std::fs::remove_dir_all(&dir)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! A whole sweep, resumable, into `results/<name>/` (minutes per point at the file's N):
//!
//! ```no_run
//! use vesphase_sweep::schedule::{SweepArgs, Silent, run_sweep};
//! let report = run_sweep(
//!     &SweepArgs {
//!         spec_path: "sweeps/tg-phase-quick.json".into(),
//!         results: "results".into(),
//!         jobs: 2,
//!     },
//!     &Silent,
//! )?;
//! println!("{} of {} points failed", report.failed, report.total);
//! # Ok::<(), vesphase_sweep::SweepError>(())
//! ```

pub mod atomic;
pub mod error;
pub mod folder;
pub mod json;
pub mod number;
pub mod plot;
pub mod policy;
pub mod run;
pub mod schedule;
pub mod spec;
pub mod status;
pub mod tables;

pub use error::SweepError;
