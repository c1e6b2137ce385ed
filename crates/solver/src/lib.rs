//! # vesphase-solver
//!
//! One 2D vesicle — an inextensible closed membrane with bending rigidity, enclosing a fluid of
//! viscosity λη0 — in an imposed Stokes flow v∞, by the semi-implicit spectral boundary-integral
//! method of Veerapaneni et al. (2009) and Rahimian et al. (2010), as used by Kabacaoglu & Lushi,
//! *Cross-stream migration of a vesicle in vortical flows*. Units and conventions are the
//! project's physics contract (`shared/spec/physics.md`): R = √(A/π) = 1, η0 = 1, κ = 1, so the
//! capillary number is the flow's rate scale.
//!
//! A run is a [`Scene`] (flow, capillary number, viscosity contrast, start shape, duration,
//! resolution; the JSON of a scene file, see [`scene`]) turned into a [`Simulation`], whose
//! [`Simulation::run`] steps to the scene's duration and hands a [`Sample`] (centre,
//! dispersion, angles, area and length errors) to an [`Observer`] every `output.every` steps.
//! Any closure `FnMut(&Sample, &State) -> Result<bool, ObserverError>` is an observer;
//! returning `Ok(false)` stops the run. The run's [`Outcome`] says how it ended ([`Status`]).
//! The solver writes no files: `vesphase-sweep` adds the output writer, checkpoints and the
//! classifier as observers.
//!
//! Five steps of a vesicle in shear flow at the coarsest resolution (N = 16):
//!
//! ```
//! use vesphase_solver::{ObserverError, Sample, Scene, Simulation, State, Status};
//!
//! let scene = Scene::from_json(
//!     r#"{
//!         "flow": { "kind": "shear" },
//!         "capillary": 1,
//!         "vesicle": { "reduced_area": 0.8, "center": [0, 0], "angle_deg": 45 },
//!         "duration": 0.05,
//!         "resolution": { "points": 16, "dt": 0.01, "order": 1 },
//!         "output": { "every": 1 }
//!     }"#,
//! )?;
//! let mut sim = Simulation::new(&scene)?;
//! let mut rows: Vec<Sample> = Vec::new();
//! let outcome = sim.run(&mut |s: &Sample, _: &State| -> Result<bool, ObserverError> {
//!     rows.push(s.clone());
//!     Ok(true) // Ok(false) would stop the run here
//! });
//! assert_eq!(outcome.status, Status::Completed);
//! assert_eq!(outcome.steps, 5);
//! assert_eq!(rows.len(), 6); // t = 0, then every step
//! assert!((rows[5].t - 0.05).abs() < 1e-12);
//! // Inextensible and incompressible: area and length hold to within the scheme's error.
//! assert!(sim.state().max_area_error < 1e-3 && sim.state().max_length_error < 1e-3);
//! # Ok::<(), vesphase_solver::SceneError>(())
//! ```
//!
//! A scene out of range is refused before anything runs, naming the field:
//!
//! ```
//! let err = vesphase_solver::Scene::from_json(
//!     r#"{ "flow": { "kind": "shear" }, "capillary": 1, "duration": 1,
//!          "vesicle": { "reduced_area": 1.5, "center": [0, 0] } }"#,
//! )
//! .unwrap_err();
//! assert_eq!(err.field, "vesicle.reduced_area");
//! ```
//!
//! Where things are (the split of Ves2D's: geometry, potentials, forces, stepping, monitoring):
//! - [`curve`]: the membrane as a closed curve — [`curve::geometry`], the FFT derivatives of
//!   [`curve::spectral`], initial [`curve::shape`]s, and what keeps a coarse curve faithful:
//!   [`curve::redistribute`], [`curve::filter`], [`curve::antialias`], [`curve::correction`];
//! - [`potentials`]: Stokes layer potentials — [`potentials::single_layer`] with the
//!   log-singular rule of [`potentials::log_quadrature`], and [`potentials::double_layer`];
//! - [`membrane`]: bending and tension forces, inextensibility; [`flows`]: the imposed flows;
//! - [`stepping`]: one implicit step's system ([`stepping::stepper`]), its GMRES
//!   ([`stepping::krylov`]) and the step-size controller ([`stepping::adaptive`]);
//! - [`contact`]: between vesicles — the pair gap, the crossing test and the short-range
//!   repulsion with its law (range, strength);
//! - [`simulation`]: the run — the step as a pipeline of stages and the time loop — and its
//!   [`state`] (what a checkpoint holds and an observer is given);
//! - [`measure`]: what is measured on each output step; [`observer`]: who listens;
//! - [`scene`]: the scene file, its discretisation ([`scene::resolution`]) and the numerical
//!   knobs derived from it ([`scene::params`]).

pub mod contact;
pub mod curve;
pub mod flows;
pub mod measure;
pub mod membrane;
pub mod observer;
pub mod potentials;
pub mod scene;
pub mod simulation;
pub mod state;
pub mod stepping;
pub mod suspension;

pub use curve::geometry::Geometry;
pub use flows::{Flow, FlowSpec};
pub use measure::Sample;
pub use observer::{Fanout, Observer, ObserverError};
pub use scene::params::Numerics;
pub use scene::{Preset, Resolution, Scene, SceneError};
pub use simulation::{Outcome, Simulation, Status};
pub use state::State;
