//! The harness of `labels.rs`: a scene run once, seen by an early-stop classifier and a plain
//! one side by side, with the report each case prints and the early-stop agreement check.

use std::time::Instant;
use vesphase_classify::{Sample as ClassSample, Verdict};
use vesphase_solver::{Observer, ObserverError, Sample, Scene, Simulation, State, Status};
use vesphase_sweep::run::ClassifyObserver;

/// One simulated case, seen by an early-stop classifier and a plain one.
pub struct Case {
    pub name: String,
    pub scene: Scene,
    /// The plain classifier's verdict after the whole run.
    pub verdict_full: Verdict,
    /// Time of the sample at which the early-stop observer stopped the run (labels settled);
    /// `None` if it never did.
    pub settled_at: Option<f64>,
    /// The early-stop observer's verdict when it stopped the run.
    pub verdict_at_settle: Option<Verdict>,
    /// What an early-stopped run ends with: `verdict_at_settle`, or, if it never settled,
    /// the early-stop observer's verdict after every sample.
    pub verdict_early: Verdict,
    /// How the full run ended, and when.
    pub status: Status,
    pub final_t: f64,
    pub steps: u64,
    pub wall_seconds: f64,
    pub max_area_error: f64,
    pub max_length_error: f64,
    pub corrections_refused: u64,
    /// Every sample of the full run, as the classifier sees it.
    pub samples: Vec<ClassSample>,
}

impl Case {
    /// Fraction of the scene's duration an early-stopped run simulates.
    pub fn early_fraction(&self) -> f64 {
        self.settled_at.unwrap_or(self.final_t) / self.scene.duration
    }

    /// The sample nearest to time `t`.
    pub fn at(&self, t: f64) -> &ClassSample {
        self.samples
            .iter()
            .min_by(|a, b| (a.t - t).abs().total_cmp(&(b.t - t).abs()))
            .expect("no samples")
    }

    pub fn d_at(&self, t: f64) -> f64 {
        let s = self.at(t);
        s.dispersion.expect("no dispersion")
    }
}

/// Feeds both classifiers; never stops the run itself.
pub struct Dual {
    pub early: ClassifyObserver,
    pub plain: ClassifyObserver,
    pub settled_at: Option<f64>,
    pub verdict_at_settle: Option<Verdict>,
}

impl Observer for Dual {
    fn observe(&mut self, sample: &Sample, state: &State) -> Result<bool, ObserverError> {
        self.plain.observe(sample, state)?;
        // An early-stopped run ends at the first `Ok(false)`: the early observer sees nothing
        // after it.
        if self.settled_at.is_none() && !self.early.observe(sample, state)? {
            self.settled_at = Some(sample.t);
            self.verdict_at_settle = Some(self.early.classifier.verdict());
        }
        Ok(true)
    }
}

pub fn opt(x: Option<f64>, digits: usize) -> String {
    x.map_or("-".into(), |v| format!("{v:.digits$}"))
}

pub fn run_case(name: &str, scene_json: &str) -> Case {
    let scene = Scene::from_json(scene_json).expect("valid scene");
    let mut sim = Simulation::new(&scene).expect("simulation");
    let mut dual = Dual {
        early: ClassifyObserver::new(&scene, true),
        plain: ClassifyObserver::new(&scene, false),
        settled_at: None,
        verdict_at_settle: None,
    };
    let start = Instant::now();
    let outcome = sim.run(&mut dual);
    let wall_seconds = start.elapsed().as_secs_f64();
    let verdict_full = dual.plain.classifier.verdict();
    let verdict_early = dual
        .verdict_at_settle
        .clone()
        .unwrap_or_else(|| dual.early.classifier.verdict());
    let state = sim.state();
    let case = Case {
        name: name.to_string(),
        scene: scene.clone(),
        verdict_full,
        settled_at: dual.settled_at,
        verdict_at_settle: dual.verdict_at_settle,
        verdict_early,
        status: outcome.status,
        final_t: outcome.t,
        steps: outcome.steps,
        wall_seconds,
        max_area_error: state.max_area_error,
        max_length_error: state.max_length_error,
        corrections_refused: state.corrections_refused,
        samples: dual.plain.classifier.samples().to_vec(),
    };
    report(&case);
    case
}

pub fn report(c: &Case) {
    let v = &c.verdict_full;
    let m = &v.migration_report;
    let d = &v.dynamics_report;
    eprintln!(
        "[{}] status {:?}, t = {:.2} of {} ({} steps) in {:.1} s ({:.0} steps/s); \
         max area error {:.2e}, length error {:.2e}, corrections refused {}",
        c.name,
        c.status,
        c.final_t,
        c.scene.duration,
        c.steps,
        c.wall_seconds,
        c.steps as f64 / c.wall_seconds.max(1e-9),
        c.max_area_error,
        c.max_length_error,
        c.corrections_refused
    );
    eprintln!(
        "[{}] full run: migration {}, dynamics {}, settled {}",
        c.name, v.migration, v.dynamics, v.settled
    );
    eprintln!(
        "[{}]   d {} -> {} R; drift {} ± {} R/time unit (late {}), total {} R, {} averages, \
         reached centre at {}",
        c.name,
        opt(m.start_dispersion, 3),
        opt(m.end_dispersion, 3),
        opt(m.drift_rate, 5),
        opt(m.drift_rate_stderr, 5),
        opt(m.late_drift_rate, 5),
        opt(m.total_drift, 3),
        m.averaged_points,
        opt(m.reached_center_at, 2)
    );
    eprintln!(
        "[{}]   θ half-turns {:.3} over {:.1} time units; α turns (last half) {:.2}; \
         tumbling period {}; inclination {}°; tank-treading frequency {}; swing {}°",
        c.name,
        d.theta_half_turns,
        d.analysed_duration,
        d.alpha_turns_last_half,
        opt(d.tumbling_period, 2),
        opt(d.inclination_deg, 2),
        opt(d.tank_treading_frequency, 4),
        opt(d.swing_amplitude_deg, 2)
    );
    eprintln!(
        "[{}]   drift bound {} R/time unit; centred at {}; orbit ended at {}",
        c.name,
        opt(m.drift_bound, 5),
        opt(v.centred, 2),
        opt(d.orbit_ended_at, 2)
    );
    eprintln!("[{}]   reason: {}", c.name, v.reason);
    match c.settled_at {
        Some(t) => eprintln!(
            "[{}] early stop at t = {t:.2}: migration {}, dynamics {}; simulates {:.1} % of the \
             duration, saving {:.1} %",
            c.name,
            c.verdict_early.migration,
            c.verdict_early.dynamics,
            100.0 * c.early_fraction(),
            100.0 * (1.0 - c.early_fraction())
        ),
        None => eprintln!(
            "[{}] early stop: never settled, the early-stop run runs to t = {:.2} (saving 0 %)",
            c.name, c.final_t
        ),
    }
}

/// The early-stopped run gives the same labels as the full run.
pub fn assert_early_stop_agrees(c: &Case) {
    assert_eq!(
        (c.verdict_early.migration, c.verdict_early.dynamics),
        (c.verdict_full.migration, c.verdict_full.dynamics),
        "[{}] early stop changed the labels: early {}, full {}",
        c.name,
        c.verdict_early.reason,
        c.verdict_full.reason
    );
    if let Some(v) = &c.verdict_at_settle {
        assert!(v.settled, "[{}] stopped on an unsettled verdict", c.name);
    }
}
