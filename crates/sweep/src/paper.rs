//! `vesphase figure NAME`: the paper's figures (Kabacaoglu & Lushi, *Cross-stream migration of
//! a vesicle in vortical flows*) regenerated from this project's own runs.
//!
//! Each figure names the runs it needs ([`RUNS`]); each run is one scene file
//! `<scenes>/<name>.json` (default `sweeps/paper/`, so a reader sees exactly what is
//! simulated) and one folder `<out>/runs/<name>/` written by the same code path as
//! `vesphase run` ([`crate::run::execute`]), plus the scene as `scene.json` so `vesphase
//! classify` works on it. A stored run is re-plotted, not re-simulated, unless `--rerun` is
//! given, its scene file has changed since, or it was stopped early and the figure now needs
//! the full time series. An interrupted run (Ctrl-C) resumes from its checkpoint. After the
//! figures, `<out>/summary.json` lists every stored run (name, scene file, status, final time,
//! labels, start and end dispersion, inclination or tumbling period) and one line per run of
//! this command is printed.

use crate::output::{write_bytes_atomic, write_json_atomic};
use crate::paper_plot::{self, RunData, Shape, TrajRow};
use crate::run::{CliError, PointSummary, RunOptions, execute, load_scene, prepare_output_dir};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use vesphase_solver::Scene;

/// A figure of `vesphase figure`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FigureName {
    /// Fig. 1 (a–d) at Ca = 17, and the same at Ca = 40.5 (fig1-ca40.5.svg).
    Fig1,
    /// Fig. 2: Taylor–Couette, λ = 1 and 10.
    Fig2,
    /// Fig. 3: dispersion and angles of the two Fig. 1 vesicles (Ca = 17).
    Fig3,
    /// Fig. 5: shear, Ca = 2, λ = 2 … 5.
    Fig5,
    /// The robustness runs of the paper's Discussion and Appendix.
    Robustness,
    /// Everything above.
    All,
}

/// One run of the paper's figures.
#[derive(Clone, Copy, Debug)]
pub struct RunDef {
    /// Run (and scene file) name.
    pub name: &'static str,
    /// Stop once the labels are settled. Off where the figure shows the whole time series.
    pub early_stop: bool,
    /// What the run is for.
    pub purpose: &'static str,
}

const fn def(name: &'static str, early_stop: bool, purpose: &'static str) -> RunDef {
    RunDef {
        name,
        early_stop,
        purpose,
    }
}

/// Every run, in report order.
pub const RUNS: &[RunDef] = &[
    // Fig. 1c / 3a-b: the whole 120 time units, as Fig. 3 plots d(t) and the angles over them.
    def(
        "tg-l1-ca17-edge",
        false,
        "Fig. 1c, 3a-b: λ = 1, Ca = 17, 0.12ℓ from the cell edge",
    ),
    def(
        "tg-l10-ca17-centre",
        true,
        "Fig. 1d, 3c-d: λ = 10, Ca = 17, 0.1ℓ from the vortex centre",
    ),
    // The paper's Ca is 17 in its text but 40.5 from the flow strength it quotes (spec).
    def(
        "tg-l1-ca40.5-edge",
        false,
        "Fig. 1c at the other reading of Ca (40.5)",
    ),
    def(
        "tg-l10-ca40.5-centre",
        true,
        "Fig. 1d at the other reading of Ca (40.5)",
    ),
    // Fig. 2: λ = 1 runs into the singular core of a/r, where it fails (expected); the figure
    // shows everything up to there, so no early stop.
    def(
        "tc-l1",
        false,
        "Fig. 2 top: Taylor–Couette, λ = 1 (fails at the core, expected)",
    ),
    def("tc-l10", true, "Fig. 2 bottom: Taylor–Couette, λ = 10"),
    def("shear-l2", true, "Fig. 5: shear, Ca = 2, λ = 2"),
    def("shear-l3", true, "Fig. 5: shear, Ca = 2, λ = 3"),
    def("shear-l4", true, "Fig. 5: shear, Ca = 2, λ = 4"),
    def("shear-l5", true, "Fig. 5: shear, Ca = 2, λ = 5"),
    def(
        "tg-l1-ca17-edge5pct",
        true,
        "Discussion: λ = 1 started 5 % of the vortex size from the edge",
    ),
    def(
        "tg-l10-ca17-centre5pct",
        true,
        "Discussion: λ = 10 started 5 % of the vortex size from the centre",
    ),
    def(
        "tg-l10-ca17-centre-dt2e-4",
        true,
        "Appendix: Fig. 1d with a 10× smaller largest time step",
    ),
];

impl FigureName {
    /// The figures this name stands for (All expands).
    pub fn expand(self) -> Vec<FigureName> {
        use FigureName::*;
        match self {
            All => vec![Fig1, Fig2, Fig3, Fig5, Robustness],
            f => vec![f],
        }
    }
    /// Its command-line name.
    pub fn name(self) -> &'static str {
        use FigureName::*;
        match self {
            Fig1 => "fig1",
            Fig2 => "fig2",
            Fig3 => "fig3",
            Fig5 => "fig5",
            Robustness => "robustness",
            All => "all",
        }
    }
    /// The runs it needs, in drawing order.
    pub fn runs(self) -> Vec<&'static str> {
        use FigureName::*;
        match self {
            Fig1 => vec![
                "tg-l1-ca17-edge",
                "tg-l10-ca17-centre",
                "tg-l1-ca40.5-edge",
                "tg-l10-ca40.5-centre",
            ],
            Fig2 => vec!["tc-l1", "tc-l10"],
            Fig3 => vec!["tg-l1-ca17-edge", "tg-l10-ca17-centre"],
            Fig5 => vec!["shear-l2", "shear-l3", "shear-l4", "shear-l5"],
            Robustness => vec![
                "tg-l1-ca17-edge5pct",
                "tg-l10-ca17-centre5pct",
                "tg-l10-ca17-centre-dt2e-4",
            ],
            All => {
                let mut v = Vec::new();
                for f in self.expand() {
                    for r in f.runs() {
                        if !v.contains(&r) {
                            v.push(r);
                        }
                    }
                }
                v
            }
        }
    }
}

fn run_def(name: &str) -> RunDef {
    *RUNS
        .iter()
        .find(|d| d.name == name)
        .expect("every figure's runs are in RUNS")
}

/// Options of `vesphase figure`.
pub struct FigureOptions {
    /// Which figure.
    pub name: FigureName,
    /// Output folder (SVGs, summary.json, runs/).
    pub out: PathBuf,
    /// Folder of the scene files.
    pub scenes: PathBuf,
    /// Re-simulate even stored runs.
    pub rerun: bool,
    /// Runs simulated at once.
    pub jobs: usize,
}

/// Why a run must be simulated, or `None` if its stored result is reused.
fn needs_run(def: &RunDef, dir: &Path, scene: Option<&Scene>, rerun: bool) -> Option<String> {
    if rerun {
        return Some("--rerun".into());
    }
    let Some(stored) = read_summary(dir) else {
        return Some("not stored yet".into());
    };
    if let Some(scene) = scene {
        if &stored.scene != scene {
            return Some("its scene file changed since it was run".into());
        }
    }
    if !def.early_stop && stored.stopped_early {
        return Some("it was stopped early and the figure needs the whole run".into());
    }
    None
}

fn read_summary(dir: &Path) -> Option<PointSummary> {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).ok()?).ok()
}

/// The scene file of run `name`.
pub fn scene_path(scenes: &Path, name: &str) -> PathBuf {
    scenes.join(format!("{name}.json"))
}

/// Runs `scene` into `dir` like `vesphase run` (resuming a checkpoint of the same scene).
/// A failed run is not an error here: its summary and rows are kept and plotted.
fn simulate(def: &RunDef, scene: &Scene, dir: &Path, progress: bool) -> Result<(), CliError> {
    let scene_json = dir.join("scene.json");
    let same_scene = std::fs::read_to_string(&scene_json)
        .ok()
        .and_then(|t| Scene::from_json(&t).ok())
        .is_some_and(|s| &s == scene);
    let resume =
        same_scene && dir.join("checkpoint.json").exists() && !dir.join("summary.json").exists();
    if !resume {
        prepare_output_dir(dir, true)?;
        let _ = std::fs::remove_file(dir.join("checkpoint.json"));
        let text = serde_json::to_string_pretty(scene).unwrap_or_default() + "\n";
        write_bytes_atomic(&scene_json, text.as_bytes())
            .map_err(|e| CliError::failed(format!("{}: {e}", scene_json.display())))?;
    }
    let mut bar = crate::progress::RunProgress::new(scene.duration);
    let mut extra: Vec<&mut dyn vesphase_solver::Observer> = Vec::new();
    if progress {
        extra.push(&mut bar);
    }
    let result = execute(
        scene,
        dir,
        RunOptions {
            resume,
            checkpoint_every: Some(20_000),
            early_stop: def.early_stop,
            extra,
        },
    );
    bar.finish();
    match result {
        Ok(_) => Ok(()),
        // Failed with its summary written (exit code 1): plotted like any other run.
        Err(e) if e.code == 1 && dir.join("summary.json").exists() => {
            eprintln!("  {}: {}", def.name, e.message);
            Ok(())
        }
        Err(e) => Err(e),
    }
}

/// Reads a stored run's three files.
pub fn load_run(name: &str, dir: &Path) -> Result<RunData, CliError> {
    let bad =
        |p: &Path, e: &dyn std::fmt::Display| CliError::input(format!("{}: {e}", p.display()));
    let sp = dir.join("summary.json");
    let text = std::fs::read_to_string(&sp).map_err(|e| bad(&sp, &e))?;
    let summary: PointSummary = serde_json::from_str(&text).map_err(|e| bad(&sp, &e))?;
    let tp = dir.join("trajectory.csv");
    let mut reader = csv::Reader::from_path(&tp).map_err(|e| bad(&tp, &e))?;
    let rows: Vec<TrajRow> = reader
        .deserialize()
        .collect::<Result<_, _>>()
        .map_err(|e| bad(&tp, &e))?;
    if rows.is_empty() {
        return Err(CliError::input(format!("{}: no rows", tp.display())));
    }
    let shp = dir.join("shapes.csv");
    let text = std::fs::read_to_string(&shp).map_err(|e| bad(&shp, &e))?;
    let shapes = parse_shapes(&text).map_err(|e| bad(&shp, &e))?;
    if shapes.is_empty() {
        return Err(CliError::input(format!("{}: no shapes", shp.display())));
    }
    Ok(RunData {
        name: name.to_string(),
        summary,
        rows,
        shapes,
    })
}

/// `shapes.csv` (`t,node,x,y`, one block of nodes per output time) as shapes in time order.
pub fn parse_shapes(text: &str) -> Result<Vec<Shape>, String> {
    let mut shapes: Vec<Shape> = Vec::new();
    let mut last_t = "";
    for (i, line) in text.lines().enumerate() {
        if i == 0 {
            if line.trim() != "t,node,x,y" {
                return Err(format!("header {line:?}, expected t,node,x,y"));
            }
            continue;
        }
        if line.is_empty() {
            continue;
        }
        let mut f = line.split(',');
        let (Some(t), Some(_), Some(x), Some(y)) = (f.next(), f.next(), f.next(), f.next()) else {
            return Err(format!("line {}: expected 4 fields", i + 1));
        };
        let num = |s: &str| {
            s.parse::<f64>()
                .map_err(|e| format!("line {}: {e} in {s:?}", i + 1))
        };
        if t != last_t || shapes.is_empty() {
            shapes.push(Shape {
                t: num(t)?,
                x: Vec::new(),
                y: Vec::new(),
            });
            last_t = t;
        }
        let s = shapes.last_mut().expect("pushed above");
        s.x.push(num(x)?);
        s.y.push(num(y)?);
    }
    Ok(shapes)
}

/// One run in `<out>/summary.json`.
#[derive(Clone, Debug, Serialize)]
pub struct RunRecord {
    /// Run name.
    pub name: String,
    /// What it is for.
    pub purpose: String,
    /// Figures that draw it.
    pub figures: Vec<String>,
    /// Its scene file.
    pub scene_file: String,
    /// Whether it may stop once its labels are settled.
    pub early_stop: bool,
    /// Flow kind.
    pub flow: String,
    /// Ca.
    pub capillary: f64,
    /// λ.
    pub viscosity_ratio: f64,
    /// Start centre (R).
    pub start: [f64; 2],
    /// Requested duration.
    pub duration: f64,
    /// Membrane nodes.
    pub points: usize,
    /// Largest (or fixed) time step.
    pub max_dt: f64,
    /// `completed`, `stopped` or `failed`.
    pub status: String,
    /// Why it stopped or failed.
    pub reason: Option<String>,
    /// Final simulated time.
    pub final_time: f64,
    /// Time steps.
    pub steps: u64,
    /// Mean step (final time / steps).
    pub mean_dt: f64,
    /// Wall seconds of the time loop.
    pub wall_seconds: f64,
    /// Migration label.
    pub migration: String,
    /// Dynamics label.
    pub dynamics: String,
    /// Dispersion at t = 0 (R).
    pub start_dispersion: Option<f64>,
    /// Dispersion at the last output (R).
    pub end_dispersion: Option<f64>,
    /// Largest dispersion over the run (R).
    pub max_dispersion: Option<f64>,
    /// Mean inclination, tank-treading (degrees).
    pub mean_inclination_deg: Option<f64>,
    /// Half-turn period of θ, tumbling.
    pub tumbling_period: Option<f64>,
    /// Membrane turns per time unit, tank-treading.
    pub tank_treading_frequency: Option<f64>,
    /// Trend of the cycle-averaged dispersion (R per time unit).
    pub drift_rate: Option<f64>,
    /// Largest relative area error.
    pub max_area_error: f64,
    /// Largest relative length error.
    pub max_length_error: f64,
}

fn record(def: &RunDef, scene_file: &Path, run: &RunData) -> RunRecord {
    let s = &run.summary;
    let d: Vec<f64> = run.rows.iter().filter_map(|r| r.dispersion).collect();
    let figures = FigureName::All
        .expand()
        .into_iter()
        .filter(|f| f.runs().contains(&def.name))
        .map(|f| f.name().to_string())
        .collect();
    RunRecord {
        name: def.name.into(),
        purpose: def.purpose.into(),
        figures,
        scene_file: scene_file.display().to_string(),
        early_stop: def.early_stop,
        flow: s.scene.flow.kind().into(),
        capillary: s.scene.capillary_or_zero(),
        viscosity_ratio: s.scene.viscosity_ratio,
        start: s.scene.vesicle.center,
        duration: s.scene.duration,
        points: s.scene.resolution.points,
        max_dt: s.scene.resolution.dt,
        status: s.status.clone(),
        reason: s.reason.clone(),
        final_time: s.final_time,
        steps: s.steps,
        mean_dt: s.final_time / (s.steps.max(1) as f64),
        wall_seconds: s.wall_seconds,
        migration: s.migration.clone(),
        dynamics: s.dynamics.clone(),
        start_dispersion: d.first().copied(),
        end_dispersion: d.last().copied(),
        max_dispersion: d.iter().copied().reduce(f64::max),
        mean_inclination_deg: s.mean_inclination_deg,
        tumbling_period: s.tumbling_period,
        tank_treading_frequency: s.tank_treading_frequency,
        drift_rate: s.drift_rate,
        max_area_error: s.max_area_error,
        max_length_error: s.max_length_error,
    }
}

/// One line per run: name, status and time, labels, dispersion, the dynamics' number.
fn one_line(r: &RunRecord) -> String {
    let mut parts = vec![format!(
        "{:<26} {:<9} t = {:>5.1} of {:<4} {}, {}",
        r.name,
        r.status,
        r.final_time,
        paper_plot::num(r.duration),
        r.migration,
        r.dynamics
    )];
    if let (Some(a), Some(b)) = (r.start_dispersion, r.end_dispersion) {
        parts.push(format!("d {a:.2} → {b:.2} R"));
    }
    if let Some(i) = r.mean_inclination_deg {
        parts.push(format!("inclination {i:.2}°"));
    }
    if let Some(p) = r.tumbling_period {
        parts.push(format!("half-turn period {p:.2}"));
    }
    parts.join("; ")
}

/// `<out>/summary.json`.
#[derive(Serialize)]
struct PaperSummary {
    /// Every stored run of [`RUNS`].
    runs: Vec<RunRecord>,
    /// Fig. 5's critical-λ bracket, when its runs are stored.
    fig5_critical_lambda: Option<[f64; 2]>,
    /// SVGs in the folder.
    figures: Vec<String>,
}

fn write_svg(
    out: &Path,
    file: &str,
    svg: &str,
    written: &mut Vec<PathBuf>,
) -> Result<(), CliError> {
    let p = out.join(file);
    write_bytes_atomic(&p, svg.as_bytes())
        .map_err(|e| CliError::failed(format!("{}: {e}", p.display())))?;
    written.push(p);
    Ok(())
}

/// Title prefix of every figure.
const SOURCE: &str = "vesphase, after Kabacaoglu & Lushi";

/// Draws figure `f` from loaded runs into `out`.
fn draw(
    f: FigureName,
    loaded: &[RunData],
    out: &Path,
    written: &mut Vec<PathBuf>,
) -> Result<(), CliError> {
    let get = |n: &str| -> &RunData {
        loaded
            .iter()
            .find(|r| r.name == n)
            .expect("every figure's runs were loaded")
    };
    match f {
        FigureName::Fig1 => {
            for (ca, file, (a, b)) in [
                ("17", "fig1.svg", ("tg-l1-ca17-edge", "tg-l10-ca17-centre")),
                (
                    "40.5",
                    "fig1-ca40.5.svg",
                    ("tg-l1-ca40.5-edge", "tg-l10-ca40.5-centre"),
                ),
            ] {
                let svg = paper_plot::fig1(
                    &format!("Fig. 1 ({SOURCE}): a vesicle in Taylor–Green vortices, Ca = {ca}"),
                    get(a),
                    get(b),
                );
                write_svg(out, file, &svg, written)?;
            }
        }
        FigureName::Fig2 => {
            let runs: Vec<&RunData> = f.runs().into_iter().map(get).collect();
            let svg = crate::paper_series::fig2(
                &format!("Fig. 2 ({SOURCE}): vesicles in Taylor–Couette flow, a = −40, r0 = 10 R"),
                &runs,
            );
            write_svg(out, "fig2.svg", &svg, written)?;
        }
        FigureName::Fig3 => {
            let runs: Vec<&RunData> = f.runs().into_iter().map(get).collect();
            let svg = crate::paper_series::fig3(
                &format!("Fig. 3 ({SOURCE}): dispersion and angles of the Fig. 1 vesicles"),
                &runs,
            );
            write_svg(out, "fig3.svg", &svg, written)?;
        }
        FigureName::Fig5 => {
            let runs: Vec<&RunData> = f.runs().into_iter().map(get).collect();
            let svg = crate::paper_series::fig5(
                &format!("Fig. 5 ({SOURCE}): shear flow, Ca = 2, ν = 0.6, λ = 2 … 5"),
                &runs,
            );
            write_svg(out, "fig5.svg", &svg, written)?;
        }
        FigureName::Robustness => {
            let runs: Vec<&RunData> = f.runs().into_iter().map(get).collect();
            let svg = crate::paper_series::robustness(
                &format!("Robustness ({SOURCE}): dispersion d(t), Ca = 17"),
                &runs,
            );
            write_svg(out, "robustness.svg", &svg, written)?;
        }
        FigureName::All => unreachable!("expanded before drawing"),
    }
    Ok(())
}

/// `vesphase figure`: simulate what is missing, draw, write `summary.json`.
pub fn figure_command(opts: &FigureOptions) -> Result<(), CliError> {
    if opts.jobs == 0 {
        return Err(CliError::input("--jobs: must be >= 1, got 0"));
    }
    let runs_dir = opts.out.join("runs");
    let names = opts.name.runs();
    // Read and check every scene before simulating anything.
    let mut todo: Vec<(RunDef, Scene, String)> = Vec::new();
    for name in &names {
        let def = run_def(name);
        let path = scene_path(&opts.scenes, name);
        let dir = runs_dir.join(name);
        let scene = if path.exists() {
            Some(load_scene(&path)?)
        } else {
            None
        };
        if let Some(why) = needs_run(&def, &dir, scene.as_ref(), opts.rerun) {
            let Some(scene) = scene else {
                return Err(CliError::input(format!(
                    "{}: cannot read the scene of run {name} ({why}); pass --scenes DIR",
                    path.display()
                )));
            };
            for w in scene.warnings() {
                eprintln!("warning: {}: {w}", path.display());
            }
            todo.push((def, scene, why));
        } else if scene.is_none() {
            eprintln!(
                "note: {}: missing; re-plotting the stored run {name}",
                path.display()
            );
        }
    }
    if !todo.is_empty() {
        crate::run::install_interrupt_handler();
        std::fs::create_dir_all(&runs_dir)
            .map_err(|e| CliError::input(format!("{}: cannot create: {e}", runs_dir.display())))?;
        let jobs = opts.jobs.min(todo.len());
        eprintln!(
            "figure {}: simulating {} run(s), {} at a time",
            opts.name.name(),
            todo.len(),
            jobs
        );
        let queue = Mutex::new(todo.iter().collect::<std::collections::VecDeque<_>>());
        let first_error: Mutex<Option<CliError>> = Mutex::new(None);
        std::thread::scope(|s| {
            for _ in 0..jobs {
                s.spawn(|| {
                    loop {
                        if first_error.lock().unwrap().is_some() {
                            return;
                        }
                        let Some((def, scene, why)) = queue.lock().unwrap().pop_front() else {
                            return;
                        };
                        let dir = runs_dir.join(def.name);
                        eprintln!(
                            "  {}: simulating ({why}; early stop {})",
                            def.name,
                            if def.early_stop { "on" } else { "off" }
                        );
                        let start = std::time::Instant::now();
                        match simulate(def, scene, &dir, jobs == 1) {
                            Ok(()) => eprintln!(
                                "  {}: done in {:.1} s",
                                def.name,
                                start.elapsed().as_secs_f64()
                            ),
                            Err(e) => {
                                first_error.lock().unwrap().get_or_insert(e);
                                return;
                            }
                        }
                    }
                });
            }
        });
        if let Some(e) = first_error.into_inner().unwrap() {
            return Err(e);
        }
    }
    // Load every run of this command, then draw.
    let mut loaded: Vec<RunData> = Vec::new();
    for name in &names {
        loaded.push(load_run(name, &runs_dir.join(name))?);
    }
    let mut written = Vec::new();
    for f in opts.name.expand() {
        draw(f, &loaded, &opts.out, &mut written)?;
    }
    // summary.json covers every stored run, not only this command's.
    let mut records = Vec::new();
    for def in RUNS {
        let dir = runs_dir.join(def.name);
        let run = if let Some(r) = loaded.iter().find(|r| r.name == def.name) {
            r.clone()
        } else if dir.join("summary.json").exists() {
            match load_run(def.name, &dir) {
                Ok(r) => r,
                Err(e) => {
                    eprintln!("note: left out of summary.json: {}", e.message);
                    continue;
                }
            }
        } else {
            continue;
        };
        records.push(record(def, &scene_path(&opts.scenes, def.name), &run));
    }
    let shear: Vec<(f64, &str)> = records
        .iter()
        .filter(|r| FigureName::Fig5.runs().contains(&r.name.as_str()))
        .map(|r| (r.viscosity_ratio, r.dynamics.as_str()))
        .collect();
    let fig5_critical_lambda = (shear.len() == FigureName::Fig5.runs().len())
        .then(|| crate::paper_series::critical_bracket(&shear))
        .flatten()
        .map(|(a, b)| [a, b]);
    let mut figures: Vec<String> = std::fs::read_dir(&opts.out)
        .map(|d| {
            d.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| n.ends_with(".svg"))
                .collect()
        })
        .unwrap_or_default();
    figures.sort();
    let summary_path = opts.out.join("summary.json");
    write_json_atomic(
        &summary_path,
        &PaperSummary {
            runs: records.clone(),
            fig5_critical_lambda,
            figures,
        },
    )
    .map_err(|e| CliError::failed(format!("{}: {e}", summary_path.display())))?;
    for r in records.iter().filter(|r| names.contains(&r.name.as_str())) {
        println!("{}", one_line(r));
    }
    for p in &written {
        eprintln!("wrote {}", p.display());
    }
    eprintln!("wrote {}", summary_path.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_figure_run_is_defined_once_and_all_covers_them() {
        for (i, d) in RUNS.iter().enumerate() {
            assert!(RUNS[i + 1..].iter().all(|e| e.name != d.name), "{}", d.name);
        }
        let all = FigureName::All.runs();
        assert_eq!(all.len(), RUNS.len());
        for f in FigureName::All.expand() {
            for r in f.runs() {
                run_def(r);
            }
        }
    }

    #[test]
    fn every_run_has_a_valid_scene_file() {
        let scenes = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../sweeps/paper");
        for d in RUNS {
            let s = load_scene(&scene_path(&scenes, d.name))
                .map_err(|e| e.message)
                .unwrap();
            assert_eq!(s.vesicle.reduced_area, 0.6, "{}", d.name);
        }
    }

    #[test]
    fn shapes_group_by_time() {
        let s = parse_shapes("t,node,x,y\n0,0,1,2\n0,1,3,4\n0.5,0,5,6\n0.5,1,7,8\n").unwrap();
        assert_eq!(s.len(), 2);
        assert_eq!(s[1].t, 0.5);
        assert_eq!(s[1].x, vec![5.0, 7.0]);
        assert!(parse_shapes("x\n").is_err());
    }
}
