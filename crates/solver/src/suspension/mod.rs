//! Several vesicles in one flow, coupled through the fluid: a [`SuspensionScene`] run step by
//! step. Each vesicle keeps its own [`Simulation`] (shape, history, tension, measures,
//! reference point: its own Taylor–Green cell), whose one-vesicle stages predict X* and settle
//! the new nodes; between them one linear solve couples every vesicle's unknowns
//! ([`coupled`]), with the other vesicles' layer potentials evaluated by the near-singular rule
//! of [`crate::potentials::near_singular`] and a short-range repulsion ([`crate::contact`]).
//! After each step the gap of every pair is measured; a pair that touches fails the run,
//! naming the pair and the time.
//!
//! ```
//! use vesphase_solver::scene::suspension::{SceneFile, SuspensionScene};
//! use vesphase_solver::suspension::Suspension;
//! let text = r#"{ "flow": { "kind": "shear" }, "capillary": 1, "duration": 0.02,
//!     "vesicles": [ { "reduced_area": 0.8, "center": [-3, 0] },
//!                   { "reduced_area": 0.8, "center": [3, 0], "viscosity_ratio": 4 } ],
//!     "resolution": { "points": 16, "dt": 0.01, "order": 1 } }"#;
//! let SceneFile::Suspension(scene) = SceneFile::from_json(text)? else { unreachable!() };
//! let mut run = Suspension::new(&scene)?;
//! let outcome = run.run(&mut |_: &vesphase_solver::suspension::SuspensionSample| Ok(true));
//! assert_eq!(outcome.status, vesphase_solver::Status::Completed);
//! assert!(run.min_gap().0 > 3.0);
//! # Ok::<(), vesphase_solver::SceneError>(())
//! ```

pub mod coupled;

use crate::contact;
use crate::curve::geometry::Geometry;
use crate::measure::Sample;
use crate::observer::ObserverError;
use crate::scene::SceneError;
use crate::scene::suspension::SuspensionScene;
use crate::simulation::{Failure, Outcome, Simulation, Status};

/// What a suspension's observer receives at each output step.
#[derive(Clone, Debug)]
pub struct SuspensionSample {
    /// Each vesicle's sample, in the scene's order.
    pub members: Vec<Sample>,
    /// The gap of every pair (i < j): (i, j, gap in R) — a bounding-box lower bound for pairs
    /// more than [`contact::FAR`] apart.
    pub gaps: Vec<(usize, usize, f64)>,
    /// GMRES iterations of the last step's coupled solve.
    pub iterations: usize,
    /// Each vesicle's nodes (x, y).
    pub shapes: Vec<(Vec<f64>, Vec<f64>)>,
}

impl SuspensionSample {
    /// The smallest gap and its pair.
    pub fn min_gap(&self) -> Option<(f64, usize, usize)> {
        self.gaps
            .iter()
            .map(|&(i, j, g)| (g, i, j))
            .min_by(|a, b| a.0.total_cmp(&b.0))
    }
}

/// Receives a suspension's samples; `Ok(false)` stops the run.
pub trait SuspensionObserver {
    /// One output step.
    fn observe(&mut self, sample: &SuspensionSample) -> Result<bool, ObserverError>;
}

impl<F: FnMut(&SuspensionSample) -> Result<bool, ObserverError>> SuspensionObserver for F {
    fn observe(&mut self, sample: &SuspensionSample) -> Result<bool, ObserverError> {
        self(sample)
    }
}

/// A suspension being run.
pub struct Suspension {
    scene: SuspensionScene,
    members: Vec<Simulation>,
    /// The smallest gap over the run so far: (gap, i, j, t).
    min_gap: (f64, usize, usize, f64),
    /// GMRES iterations over the run, and of the last step.
    iterations: (u64, usize),
    /// Steps at which the repulsion acted.
    repulsion_steps: u64,
}

impl Suspension {
    /// Validates the scene and builds every vesicle's start. Cost O(M N²) memory.
    pub fn new(scene: &SuspensionScene) -> Result<Self, SceneError> {
        scene.validate()?;
        let members = (0..scene.vesicles.len())
            .map(|i| Simulation::new(&scene.into_single(i)))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            scene: scene.clone(),
            members,
            min_gap: (f64::INFINITY, 0, 0, 0.0),
            iterations: (0, 0),
            repulsion_steps: 0,
        })
    }

    /// The scene as run.
    pub fn scene(&self) -> &SuspensionScene {
        &self.scene
    }

    /// Each vesicle's simulation (its state, flow and numerics).
    pub fn members(&self) -> &[Simulation] {
        &self.members
    }

    /// The smallest gap over the run so far: (gap in R, i, j, t).
    pub fn min_gap(&self) -> (f64, usize, usize, f64) {
        self.min_gap
    }

    /// GMRES iterations of the coupled solves over the run.
    pub fn krylov_iterations(&self) -> u64 {
        self.iterations.0
    }

    /// Steps at which the repulsion acted (0: it never changed the motion).
    pub fn repulsion_steps(&self) -> u64 {
        self.repulsion_steps
    }

    /// Runs to the duration, or until the observer stops it, or until it fails. Samples go to
    /// `observer` at t = 0, every `output.every` steps and at the end; a failure delivers the
    /// failing step's sample first.
    pub fn run(&mut self, observer: &mut dyn SuspensionObserver) -> Outcome {
        let status = self.run_to_end(observer);
        let first = &self.members[0];
        Outcome {
            status,
            steps: first.state().step,
            t: first.state().t,
            steps_this_run: first.state().step,
        }
    }

    fn run_to_end(&mut self, observer: &mut dyn SuspensionObserver) -> Status {
        let geoms: Vec<Geometry> = self.members.iter().map(current_geometry).collect();
        let (gaps, _) = self.monitor(&geoms);
        if let Err(status) = self.deliver(&geoms, gaps, true, observer) {
            return status;
        }
        for (m, g) in self.members.iter_mut().zip(geoms) {
            m.keep_geometry(g);
        }
        while !self.members[0].finished() {
            // The step's own geometries of the new nodes; after a failure, those of whatever
            // nodes each vesicle holds.
            let (geoms, failed) = match self.step() {
                Ok(geoms) => (geoms, None),
                Err(f) => (self.members.iter().map(current_geometry).collect(), Some(f)),
            };
            let (gaps, touching) = self.monitor(&geoms);
            let failure = failed.or(touching);
            if self.members[0].at_output() || failure.is_some() {
                if let Err(status) = self.deliver(&geoms, gaps, failure.is_none(), observer) {
                    return failure.map_or(status, Status::Failed);
                }
            } else {
                for (m, g) in self.members.iter_mut().zip(&geoms) {
                    m.angles(g, true);
                }
            }
            if let Some(f) = failure {
                return Status::Failed(f);
            }
            for (m, g) in self.members.iter_mut().zip(geoms) {
                m.keep_geometry(g);
            }
        }
        Status::Completed
    }

    /// One coupled step of every vesicle ([`coupled::step`]); the geometries of the new nodes.
    pub fn step(&mut self) -> Result<Vec<Geometry>, Failure> {
        let report = coupled::step(&mut self.members, &self.scene)?;
        self.iterations.0 += report.iterations as u64;
        self.iterations.1 = report.iterations;
        if report.repulsion {
            self.repulsion_steps += 1;
        }
        Ok(report.geometries)
    }

    /// Every step: the gap of every pair, the run's minimum updated, and whether a pair
    /// touches — crossing curves, or a gap below 1 % of a node spacing (the closest distance
    /// the near-singular rule is tested at). Cost O(M²) bounding boxes, O(N²) per near pair.
    fn monitor(&mut self, geoms: &[Geometry]) -> (Vec<(usize, usize, f64)>, Option<Failure>) {
        let refs: Vec<&Geometry> = geoms.iter().collect();
        let t = self.members[0].state().t;
        let mut touching = None;
        let mut gaps = Vec::new();
        for (i, j, g) in contact::all_gaps(&refs) {
            let h = geoms[i].length().max(geoms[j].length()) / geoms[i].len() as f64;
            let crossed = g.distance < 2.0 * h && contact::curves_cross(&geoms[i], &geoms[j]);
            let gap = if crossed { 0.0 } else { g.distance };
            if touching.is_none() && (crossed || gap < 0.01 * h) {
                touching = Some(Failure::Contact { a: i, b: j, t, gap });
            }
            if gap < self.min_gap.0 {
                self.min_gap = (gap, i, j, t);
            }
            gaps.push((i, j, gap));
        }
        (gaps, touching)
    }

    /// Measures every vesicle (advancing its angle unwrapping when `advance`) and hands the
    /// sample to the observer; `Err` with the status the run ends with.
    fn deliver(
        &mut self,
        geoms: &[Geometry],
        gaps: Vec<(usize, usize, f64)>,
        advance: bool,
        observer: &mut dyn SuspensionObserver,
    ) -> Result<(), Status> {
        let members: Vec<Sample> = self
            .members
            .iter_mut()
            .zip(geoms)
            .map(|(m, g)| {
                let angles = m.angles(g, advance);
                m.sample(g, angles)
            })
            .collect();
        let sample = SuspensionSample {
            members,
            gaps,
            iterations: self.iterations.1,
            shapes: geoms.iter().map(|g| (g.x.clone(), g.y.clone())).collect(),
        };
        match observer.observe(&sample) {
            Ok(true) => Ok(()),
            Ok(false) => Err(Status::Stopped("stopped by observer".into())),
            Err(e) => Err(Status::Failed(Failure::Observer(e.to_string()))),
        }
    }
}

/// The geometry of a vesicle's current nodes. Cost O(N log N).
fn current_geometry(m: &Simulation) -> Geometry {
    let s = m.state();
    Geometry::new(&s.x, &s.y, m.spectral())
}
