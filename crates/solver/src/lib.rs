//! # vesphase-solver
//!
//! One 2D vesicle — an inextensible closed membrane with bending rigidity, enclosing a fluid of
//! viscosity λη0 — in an imposed Stokes flow v∞, by the semi-implicit spectral boundary-integral
//! method of Veerapaneni et al. (2009) and Rahimian et al. (2010), as used by Kabacaoglu & Lushi,
//! *Cross-stream migration of a vesicle in vortical flows*. Units and conventions are the
//! project's physics contract (`shared/spec/physics.md`): R = √(A/π) = 1, η0 = 1, κ = 1, so the
//! capillary number is the flow's rate scale.
//!
//! ```no_run
//! use vesphase_solver::{Scene, Simulation, Sample, State, ObserverError};
//! let scene = Scene::from_json(&std::fs::read_to_string("scene.json").unwrap()).unwrap();
//! let mut sim = Simulation::new(&scene).unwrap();
//! let mut rows = Vec::new();
//! let outcome = sim.run(&mut |s: &Sample, _: &State| -> Result<bool, ObserverError> {
//!     rows.push(s.clone());
//!     Ok(true) // Ok(false) stops the run
//! });
//! println!("{:?} after {} steps", outcome.status, outcome.steps);
//! ```
//!
//! Where things are:
//! - curve geometry: [`geometry`]; spectral derivatives: [`spectral`]; initial shapes: [`shape`];
//! - layer potentials: [`single_layer`] (with the log-singular rule in [`log_quadrature`]) and
//!   [`double_layer`]; membrane forces and inextensibility: [`membrane`];
//!   area and length correction: [`correction`]; arclength redistribution: [`redistribute`];
//!   the 2/3 cut after it and the smooth filter after every step: [`filter`];
//! - imposed flows: [`flows`]; one time step: [`stepper`]; the run: [`simulation`];
//! - what is measured: [`measure`]; who listens: [`observer`], and what it is given: [`state`]; numerical knobs: [`params`];
//!   the scene file: [`scene`], its discretisation: [`resolution`].

pub mod adaptive;
pub mod antialias;
pub mod correction;
pub mod double_layer;
pub mod filter;
pub mod flows;
pub mod geometry;
pub mod log_quadrature;
pub mod measure;
pub mod membrane;
pub mod observer;
pub mod params;
pub mod redistribute;
pub mod resolution;
pub mod scene;
pub mod shape;
pub mod simulation;
pub mod single_layer;
pub mod spectral;
pub mod state;
pub mod stepper;

pub use flows::{Flow, FlowSpec};
pub use geometry::Geometry;
pub use measure::Sample;
pub use observer::{Fanout, Observer, ObserverError};
pub use params::Numerics;
pub use scene::{Preset, Resolution, Scene, SceneError};
pub use simulation::{Outcome, Simulation, Status};
pub use state::State;
