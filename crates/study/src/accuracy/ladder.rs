//! The ladder of resolutions, one rung's run, and its comparison with the reference rung
//! (`accuracy.csv`). Nothing here draws.

use crate::error::StudyError;
use serde::{Deserialize, Serialize};
use std::time::Instant;
use vesphase_classify::Verdict;
use vesphase_solver::{
    Observer, ObserverError, Preset, Resolution, Sample, Scene, Simulation, State, Status,
};
use vesphase_sweep::run::ClassifyObserver;
use vesphase_sweep::run::provenance::Build;
use vesphase_sweep::spec::scene_key;

/// One resolution of the ladder.
#[derive(Clone, Debug)]
pub struct Rung {
    /// `fast`, `balanced`, `accurate`, or `N48-tol1e-3-aids` and the like.
    pub name: String,
    pub resolution: Resolution,
}

/// The ladder: presets first, then N × tolerance × aids.
pub fn ladder(points: &[usize], tolerances: &[f64], max_dt: f64) -> Vec<Rung> {
    let mut rungs: Vec<Rung> = Preset::ALL
        .iter()
        .map(|p| Rung {
            name: p.name().to_string(),
            resolution: p.resolution(),
        })
        .collect();
    for &n in points {
        for &tol in tolerances {
            for aids in [true, false] {
                rungs.push(Rung {
                    name: format!("N{n}-tol{tol:e}-{}", if aids { "aids" } else { "plain" }),
                    resolution: Resolution {
                        preset: None,
                        points: n,
                        dt: max_dt,
                        tolerance: Some(tol),
                        order: 2,
                        area_length_correction: aids,
                        redistribute: aids,
                        redistribute_density: Default::default(),
                        redistribute_filter: true,
                        shape_filter: aids,
                        anti_alias: 1,
                        sbdf3_weight: None,
                        linear_solver: Default::default(),
                    },
                });
            }
        }
    }
    rungs
}

/// Fixed-step rungs: every N of `points` × step of `dts` × order of `orders`, named
/// `N32-dt1e-2-o2`. Orders 2 and 3 run with all aids (area/length correction, redistribution,
/// shape filter);
/// order 1 with the correction only — the setting of the authors' code (libinVes2D: first
/// order, fixed step, shape correction) whose step error the physics contract documents — so
/// the trade of order 1 against SBDF2 is read at equal cost per step.
pub fn step_rungs(points: &[usize], dts: &[f64], orders: &[u8]) -> Vec<Rung> {
    let mut rungs = Vec::new();
    for &n in points {
        for &order in orders {
            for &dt in dts {
                rungs.push(Rung {
                    name: format!("N{n}-dt{dt:e}-o{order}"),
                    resolution: Resolution {
                        preset: None,
                        points: n,
                        dt,
                        tolerance: None,
                        order,
                        area_length_correction: true,
                        redistribute: order >= 2,
                        redistribute_density: Default::default(),
                        redistribute_filter: true,
                        shape_filter: order >= 2,
                        anti_alias: 1,
                        sbdf3_weight: None,
                        linear_solver: Default::default(),
                    },
                });
            }
        }
    }
    rungs
}

/// What one rung measured.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RungResult {
    pub name: String,
    pub points: usize,
    pub tolerance: Option<f64>,
    pub max_dt: f64,
    /// Time-stepping order (1, 2 or 3); 2 in results written before it was recorded.
    #[serde(default = "two")]
    pub order: u8,
    pub aids: bool,
    /// `completed` or `failed: why`.
    pub status: String,
    pub steps: u64,
    pub rejected_steps: u64,
    pub wall_seconds: f64,
    /// Where an early-stopped run would have ended (time units), and its wall seconds.
    pub settle_time: Option<f64>,
    pub settle_wall_seconds: Option<f64>,
    pub max_area_error: f64,
    pub max_length_error: f64,
    pub final_time: f64,
    pub final_center: (f64, f64),
    /// Distance from the flow's reference point at the end (R); `None` in shear.
    #[serde(default)]
    pub final_dispersion: Option<f64>,
    /// θ at the end (degrees, wrapped to (−90°, 90°]); `None` where the frame is undefined.
    #[serde(default)]
    pub final_angle_deg: Option<f64>,
    pub migration: String,
    pub dynamics: String,
    /// The labels an early-stopped run ends with.
    pub early_migration: String,
    pub early_dynamics: String,
    pub inclination_deg: Option<f64>,
    pub tumbling_period: Option<f64>,
    /// The resolution the rung ran at, in full (absent in results written before provenance).
    #[serde(default)]
    pub resolution: Option<Resolution>,
    /// The key of the scene the rung ran ([`vesphase_sweep::spec::scene_key`]): the
    /// staleness check compares it with what today's code makes of the scene file.
    #[serde(default)]
    pub scene_key: Option<String>,
    /// The build that ran the rung.
    #[serde(default)]
    pub build: Option<Build>,
}

fn two() -> u8 {
    2
}

/// Feeds an early-stop classifier (to find where a run would have stopped) and a plain one;
/// never stops the run.
struct Watch {
    early: ClassifyObserver,
    plain: ClassifyObserver,
    start: Instant,
    settled: Option<(f64, f64, Verdict)>,
    last: Option<(f64, f64, f64, Option<f64>, Option<f64>)>,
}

impl Observer for Watch {
    fn observe(&mut self, sample: &Sample, state: &State) -> Result<bool, ObserverError> {
        self.plain.observe(sample, state)?;
        if self.settled.is_none() && !self.early.observe(sample, state)? {
            let wall = self.start.elapsed().as_secs_f64();
            self.settled = Some((sample.t, wall, self.early.classifier.verdict()));
        }
        self.last = Some((
            sample.t,
            sample.cx,
            sample.cy,
            sample.dispersion,
            sample.theta,
        ));
        Ok(true)
    }
}

/// Runs `scene` at `rung` to its full duration, watching where an early stop would have
/// ended it, and records the cost, the final state and both runs' labels. Cost: the
/// simulation's.
pub fn run_rung(scene: &Scene, rung: &Rung) -> RungResult {
    let mut scene = scene.clone();
    scene.resolution = rung.resolution.clone();
    let mut result = unrun(&scene, rung);
    let mut sim = match Simulation::new(&scene) {
        Ok(s) => s,
        Err(e) => {
            result.status = format!("failed: {e}");
            return result;
        }
    };
    let mut watch = Watch {
        early: ClassifyObserver::new(&scene, true),
        plain: ClassifyObserver::new(&scene, false),
        start: Instant::now(),
        settled: None,
        last: None,
    };
    let outcome = sim.run(&mut watch);
    result.wall_seconds = watch.start.elapsed().as_secs_f64();
    record_outcome(
        &mut result,
        &outcome.status,
        outcome.steps,
        sim.state(),
        &watch,
    );
    record_labels(&mut result, &watch);
    result
}

/// The result of `rung` on `scene` (its resolution already the rung's) before it runs: the
/// rung's resolution and provenance, no steps, no final state, every label undetermined.
fn unrun(scene: &Scene, rung: &Rung) -> RungResult {
    let r = &rung.resolution;
    RungResult {
        name: rung.name.clone(),
        points: r.points,
        tolerance: r.tolerance,
        max_dt: r.dt,
        order: r.order,
        aids: r.area_length_correction && r.redistribute,
        status: String::new(),
        steps: 0,
        rejected_steps: 0,
        wall_seconds: 0.0,
        settle_time: None,
        settle_wall_seconds: None,
        max_area_error: f64::NAN,
        max_length_error: f64::NAN,
        final_time: 0.0,
        final_center: (f64::NAN, f64::NAN),
        final_dispersion: None,
        final_angle_deg: None,
        migration: "undetermined".into(),
        dynamics: "undetermined".into(),
        early_migration: "undetermined".into(),
        early_dynamics: "undetermined".into(),
        inclination_deg: None,
        tumbling_period: None,
        resolution: Some(rung.resolution.clone()),
        scene_key: Some(scene_key(scene)),
        build: Some(Build::current()),
    }
}

/// How the run ended: its status (a stopped run counts as failed: nothing stops a rung but
/// a failure), steps, errors, and the last sample's time, centre, dispersion and angle.
fn record_outcome(
    result: &mut RungResult,
    status: &Status,
    steps: u64,
    state: &State,
    watch: &Watch,
) {
    result.status = match status {
        Status::Completed => "completed".into(),
        Status::Stopped(r) => format!("failed: {r}"),
        Status::Failed(f) => format!("failed: {f}"),
    };
    result.steps = steps;
    result.rejected_steps = state.rejected_steps;
    result.max_area_error = state.max_area_error;
    result.max_length_error = state.max_length_error;
    if let Some((t, cx, cy, d, theta)) = watch.last {
        result.final_time = t;
        result.final_center = (cx, cy);
        result.final_dispersion = d;
        result.final_angle_deg = theta.map(f64::to_degrees);
    }
}

/// The labels of the full run, and those an early-stopped run would have ended with (where
/// it would have stopped, and its wall seconds there; the full run's where it never would).
fn record_labels(result: &mut RungResult, watch: &Watch) {
    let full = watch.plain.classifier.verdict();
    result.migration = full.migration.to_string();
    result.dynamics = full.dynamics.to_string();
    result.inclination_deg = full.dynamics_report.inclination_deg;
    result.tumbling_period = full.dynamics_report.tumbling_period;
    let early = match &watch.settled {
        Some((t, wall, v)) => {
            result.settle_time = Some(*t);
            result.settle_wall_seconds = Some(*wall);
            v.clone()
        }
        None => full,
    };
    result.early_migration = early.migration.to_string();
    result.early_dynamics = early.dynamics.to_string();
}

/// A rung's errors against the reference.
#[derive(Clone, Debug, Serialize)]
pub struct Comparison {
    /// |c − c_ref| at the common final time (R); `None` if either run failed.
    pub center_error: Option<f64>,
    /// |d − d_ref| at the common final time (R): blind to the phase of an orbit about the
    /// reference point, which `center_error` is not.
    pub dispersion_error: Option<f64>,
    pub inclination_error_deg: Option<f64>,
    pub tumbling_period_error: Option<f64>,
    /// |θ − θ_ref| at the common final time (degrees, modulo 180°: the axis has no head).
    pub final_angle_error_deg: Option<f64>,
    /// Both labels of the full run equal the reference's.
    pub labels_match: bool,
    /// Both labels of the early-stopped run equal the reference's full-run labels.
    pub early_labels_match: bool,
}

pub fn compare(r: &RungResult, reference: &RungResult) -> Comparison {
    let ok = |x: &RungResult| x.status == "completed";
    let diff = |a: Option<f64>, b: Option<f64>| a.zip(b).map(|(a, b)| (a - b).abs());
    Comparison {
        center_error: (ok(r) && ok(reference)).then(|| {
            (r.final_center.0 - reference.final_center.0)
                .hypot(r.final_center.1 - reference.final_center.1)
        }),
        dispersion_error: if ok(r) && ok(reference) {
            diff(r.final_dispersion, reference.final_dispersion)
        } else {
            None
        },
        inclination_error_deg: diff(r.inclination_deg, reference.inclination_deg),
        tumbling_period_error: diff(r.tumbling_period, reference.tumbling_period),
        final_angle_error_deg: if ok(r) && ok(reference) {
            diff(r.final_angle_deg, reference.final_angle_deg).map(|e| e.min(180.0 - e))
        } else {
            None
        },
        labels_match: r.migration == reference.migration && r.dynamics == reference.dynamics,
        early_labels_match: r.early_migration == reference.migration
            && r.early_dynamics == reference.dynamics,
    }
}

/// Runs every rung on a pool of `jobs` threads; results in ladder order (the work, and so
/// every number but the wall times, does not depend on `jobs`).
pub fn run_ladder(
    scene: &Scene,
    rungs: &[Rung],
    jobs: usize,
    on_done: &(dyn Fn(&RungResult) + Sync),
) -> Result<Vec<RungResult>, StudyError> {
    use rayon::prelude::*;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(StudyError::Threads)?;
    // Most expensive first (N³ per step), so the pool ends together.
    let mut order: Vec<usize> = (0..rungs.len()).collect();
    order.sort_by_key(|&i| std::cmp::Reverse(rungs[i].resolution.points));
    let mut done: Vec<(usize, RungResult)> = pool.install(|| {
        order
            .par_iter()
            .map(|&i| {
                let r = run_rung(scene, &rungs[i]);
                on_done(&r);
                (i, r)
            })
            .collect()
    });
    done.sort_by_key(|(i, _)| *i);
    Ok(done.into_iter().map(|(_, r)| r).collect())
}

fn opt(x: Option<f64>) -> String {
    x.map_or(String::new(), |v| format!("{v:.6e}"))
}

/// `accuracy.csv`: one row per rung, reference included.
pub fn accuracy_csv(results: &[RungResult], reference: &RungResult) -> std::io::Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "rung",
        "points",
        "tolerance",
        "max_dt",
        "order",
        "aids",
        "status",
        "steps",
        "rejected_steps",
        "wall_seconds",
        "settle_time",
        "settle_wall_seconds",
        "max_area_error",
        "max_length_error",
        "center_error",
        "dispersion_error",
        "inclination_error_deg",
        "tumbling_period_error",
        "final_dispersion",
        "final_angle_deg",
        "final_angle_error_deg",
        "migration",
        "dynamics",
        "labels_match",
        "early_labels_match",
    ])?;
    for r in results {
        let c = compare(r, reference);
        w.write_record([
            r.name.clone(),
            r.points.to_string(),
            opt(r.tolerance),
            format!("{:e}", r.max_dt),
            r.order.to_string(),
            if r.aids { "on" } else { "off" }.to_string(),
            r.status.clone(),
            r.steps.to_string(),
            r.rejected_steps.to_string(),
            format!("{:.3}", r.wall_seconds),
            opt(r.settle_time),
            r.settle_wall_seconds
                .map_or(String::new(), |v| format!("{v:.3}")),
            format!("{:.3e}", r.max_area_error),
            format!("{:.3e}", r.max_length_error),
            opt(c.center_error),
            opt(c.dispersion_error),
            opt(c.inclination_error_deg),
            opt(c.tumbling_period_error),
            opt(r.final_dispersion),
            opt(r.final_angle_deg),
            opt(c.final_angle_error_deg),
            r.migration.clone(),
            r.dynamics.clone(),
            c.labels_match.to_string(),
            c.early_labels_match.to_string(),
        ])?;
    }
    let bytes = w.into_inner().map_err(|e| e.into_error())?;
    Ok(String::from_utf8(bytes).expect("csv of UTF-8 fields is UTF-8"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ladder_has_presets_then_every_combination() {
        let l = ladder(&[16, 32], &[1e-2, 1e-3, 1e-4], 5e-3);
        assert_eq!(l.len(), 3 + 2 * 3 * 2);
        assert_eq!(l[0].name, "fast");
        assert_eq!(l[2].resolution, Preset::Accurate.resolution());
        assert_eq!(l[3].name, "N16-tol1e-2-aids");
        assert!(l[3].resolution.area_length_correction && l[3].resolution.redistribute);
        assert!(!l[4].resolution.area_length_correction && !l[4].resolution.redistribute);
        assert_eq!(l[3].resolution.dt, 5e-3);
        let s = step_rungs(&[32], &[1e-3, 1e-2], &[1, 2]);
        assert_eq!(s.len(), 4);
        assert_eq!(s[0].name, "N32-dt1e-3-o1");
        assert!(s[0].resolution.tolerance.is_none() && s[0].resolution.order == 1);
        assert!(s[0].resolution.area_length_correction && !s[0].resolution.redistribute);
        assert!(s[3].resolution.redistribute && s[3].resolution.order == 2);
    }
}
