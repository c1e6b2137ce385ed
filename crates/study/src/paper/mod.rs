//! `vesphase figure NAME`: the paper's figures (Kabacaoglu & Lushi, *Cross-stream migration of
//! a vesicle in vortical flows*) regenerated from this project's own runs.
//!
//! Each figure names the runs it needs ([`RUNS`]); each run is one scene file
//! `<scenes>/<name>.json` (default `sweeps/paper/`, so a reader sees exactly what is
//! simulated) and one folder `<out>/runs/<name>/` written by the same code path as
//! `vesphase run` ([`vesphase_sweep::run::execute`]), plus the scene as `scene.json` so `vesphase
//! classify` works on it. A stored run is re-plotted, not re-simulated, unless `--rerun` is
//! given, its scene file has changed since, or it was stopped early and the figure now needs
//! the full time series. An interrupted run (Ctrl-C) resumes from its checkpoint. Each figure
//! is written as SVG, PDF and PNG side by side (`--format`, [`write_formats`]). After the
//! figures, `<out>/summary.json` lists every stored run (name, scene file, status, final time,
//! labels, start and end dispersion, inclination or tumbling period) and one line per run of
//! this command is printed.

pub mod data;
pub mod draw;
pub mod record;
pub mod runs;

pub use runs::{FigureName, RUNS, RunDef, scene_path};

use crate::error::StudyError;
use data::{RunData, load_run};
use record::{PaperSummary, RunRecord, one_line, record};
use runs::run_def;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use vesphase_solver::Scene;
use vesphase_sweep::SweepError;
use vesphase_sweep::atomic::{write_bytes_atomic, write_json_atomic};
use vesphase_sweep::plot::export::{Format, write_formats};
use vesphase_sweep::run::{
    PointSummary, ProgressFactory, RunOptions, execute, load_scene, prepare_output_dir,
};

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
    /// A progress display for each run simulated while only one runs at a time.
    pub progress: ProgressFactory,
    /// The formats each figure is written in (`--format`; the PDF and PNG beside the SVG).
    pub formats: Vec<Format>,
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

/// Runs `scene` into `dir` like `vesphase run` (resuming a checkpoint of the same scene).
/// A failed run is not an error here: its summary and rows are kept and plotted.
fn simulate(
    def: &RunDef,
    scene: &Scene,
    dir: &Path,
    progress: Option<ProgressFactory>,
) -> Result<(), StudyError> {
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
        write_bytes_atomic(&scene_json, text.as_bytes()).map_err(|source| StudyError::Write {
            path: scene_json.clone(),
            source,
        })?;
    }
    let mut bar = progress.map(|p| p(scene.duration));
    let mut extra: Vec<&mut dyn vesphase_solver::Observer> = Vec::new();
    if let Some(b) = bar.as_mut() {
        extra.push(b.observer());
    }
    let result = execute(
        scene,
        dir,
        RunOptions {
            resume,
            checkpoint_every: Some(20_000),
            early_stop: def.early_stop,
            extra,
            keep_final_state: None,
        },
    );
    if let Some(b) = &bar {
        b.finish();
    }
    match result {
        Ok(_) => Ok(()),
        // Failed with its summary written: plotted like any other run.
        Err(e @ SweepError::RunFailed { .. }) if dir.join("summary.json").exists() => {
            eprintln!("  {}: {e}", def.name);
            Ok(())
        }
        Err(e) => Err(e.into()),
    }
}

/// Where the figures go: the folder, the formats, and every file written so far.
struct Figures<'a> {
    out: &'a Path,
    formats: &'a [Format],
    written: Vec<PathBuf>,
}

impl Figures<'_> {
    /// The figure `svg` as `out/file` (an SVG's name) in each format.
    fn write(&mut self, file: &str, svg: &str) -> Result<(), StudyError> {
        let p = self.out.join(file);
        write_formats(&p, svg, self.formats).map_err(|source| StudyError::Write {
            path: p.clone(),
            source,
        })?;
        let files = self.formats.iter().map(|f| p.with_extension(f.extension()));
        self.written.extend(files);
        Ok(())
    }
}

/// Title prefix of every figure.
const SOURCE: &str = "vesphase, after Kabacaoglu & Lushi";

/// Draws figure `f` from loaded runs into `figures`.
fn draw(f: FigureName, loaded: &[RunData], figures: &mut Figures) -> Result<(), StudyError> {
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
                let svg = draw::fig1::fig1(
                    &format!("Fig. 1 ({SOURCE}): a vesicle in Taylor–Green vortices, Ca = {ca}"),
                    get(a),
                    get(b),
                );
                figures.write(file, &svg)?;
            }
        }
        FigureName::Fig2 => {
            let runs: Vec<&RunData> = f.runs().into_iter().map(get).collect();
            let svg = draw::series::fig2(
                &format!("Fig. 2 ({SOURCE}): vesicles in Taylor–Couette flow, a = −40, r0 = 10 R"),
                &runs,
            );
            figures.write("fig2.svg", &svg)?;
        }
        FigureName::Fig3 => {
            let runs: Vec<&RunData> = f.runs().into_iter().map(get).collect();
            let svg = draw::series::fig3(
                &format!("Fig. 3 ({SOURCE}): dispersion and angles of the Fig. 1 vesicles"),
                &runs,
            );
            figures.write("fig3.svg", &svg)?;
        }
        FigureName::Fig5 => {
            let runs: Vec<&RunData> = f.runs().into_iter().map(get).collect();
            let svg = draw::series::fig5(
                &format!("Fig. 5 ({SOURCE}): shear flow, Ca = 2, ν = 0.6, λ = 2 … 5"),
                &runs,
            );
            figures.write("fig5.svg", &svg)?;
        }
        FigureName::Robustness => {
            let runs: Vec<&RunData> = f.runs().into_iter().map(get).collect();
            let svg = draw::series::robustness(
                &format!("Robustness ({SOURCE}): dispersion d(t), Ca = 17"),
                &runs,
            );
            figures.write("robustness.svg", &svg)?;
        }
        FigureName::All => unreachable!("expanded before drawing"),
    }
    Ok(())
}

/// A run to simulate: its definition, its scene, and why it must run.
type Todo = (RunDef, Scene, String);

/// `vesphase figure`: check every scene, simulate what is missing, draw, write
/// `summary.json`; returns the one-line report of each of this command's runs.
pub fn figure_command(opts: &FigureOptions) -> Result<Vec<String>, StudyError> {
    if opts.jobs == 0 {
        return Err(StudyError::NoJobs);
    }
    let runs_dir = opts.out.join("runs");
    let names = opts.name.runs();
    let todo = plan(opts, &names, &runs_dir)?;
    if !todo.is_empty() {
        simulate_all(opts, &todo, &runs_dir)?;
    }
    let mut loaded: Vec<RunData> = Vec::new();
    for name in &names {
        loaded.push(load_run(name, &runs_dir.join(name))?);
    }
    let mut figures = Figures {
        out: &opts.out,
        formats: &opts.formats,
        written: Vec::new(),
    };
    for f in opts.name.expand() {
        draw(f, &loaded, &mut figures)?;
    }
    let records = summary_records(opts, &loaded, &runs_dir);
    let summary_path = write_summary(&opts.out, &records)?;
    let lines = records
        .iter()
        .filter(|r| names.contains(&r.name.as_str()))
        .map(one_line)
        .collect();
    for p in &figures.written {
        eprintln!("wrote {}", p.display());
    }
    eprintln!("wrote {}", summary_path.display());
    Ok(lines)
}

/// Reads and checks every scene of `names` before anything is simulated: the runs that must
/// run, with their scenes and why. A run that must run needs its scene file; a stored run
/// whose file is missing is re-plotted, with a note.
fn plan(opts: &FigureOptions, names: &[&str], runs_dir: &Path) -> Result<Vec<Todo>, StudyError> {
    let mut todo = Vec::new();
    for name in names {
        let def = run_def(name);
        let path = scene_path(&opts.scenes, name);
        let scene = if path.exists() {
            Some(load_scene(&path)?)
        } else {
            None
        };
        let Some(why) = needs_run(&def, &runs_dir.join(name), scene.as_ref(), opts.rerun) else {
            if scene.is_none() {
                eprintln!(
                    "note: {}: missing; re-plotting the stored run {name}",
                    path.display()
                );
            }
            continue;
        };
        let Some(scene) = scene else {
            return Err(StudyError::MissingScene {
                path,
                run: name.to_string(),
                why,
            });
        };
        for w in scene.warnings() {
            eprintln!("warning: {}: {w}", path.display());
        }
        todo.push((def, scene, why));
    }
    Ok(todo)
}

/// Simulates the runs of `todo` on up to `opts.jobs` threads (Ctrl-C checkpoints them); the
/// first error stops the threads from taking more runs and is returned.
fn simulate_all(opts: &FigureOptions, todo: &[Todo], runs_dir: &Path) -> Result<(), StudyError> {
    vesphase_sweep::run::install_interrupt_handler();
    std::fs::create_dir_all(runs_dir).map_err(|source| StudyError::Create {
        path: runs_dir.to_path_buf(),
        source,
    })?;
    let jobs = opts.jobs.min(todo.len());
    eprintln!(
        "figure {}: simulating {} run(s), {} at a time",
        opts.name.name(),
        todo.len(),
        jobs
    );
    // A progress bar only while one run is simulated at a time (bars of parallel runs mix).
    let progress = (jobs == 1).then_some(opts.progress);
    let queue = Mutex::new(todo.iter().collect::<std::collections::VecDeque<_>>());
    let first_error: Mutex<Option<StudyError>> = Mutex::new(None);
    std::thread::scope(|s| {
        for _ in 0..jobs {
            s.spawn(|| {
                while first_error.lock().unwrap().is_none() {
                    let Some(next) = queue.lock().unwrap().pop_front() else {
                        return;
                    };
                    if let Err(e) = simulate_reported(next, runs_dir, progress) {
                        first_error.lock().unwrap().get_or_insert(e);
                        return;
                    }
                }
            });
        }
    });
    match first_error.into_inner().unwrap() {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

/// [`simulate`] of one run into `runs_dir/<name>`, saying why it runs and how long it took.
fn simulate_reported(
    (def, scene, why): &Todo,
    runs_dir: &Path,
    progress: Option<ProgressFactory>,
) -> Result<(), StudyError> {
    eprintln!(
        "  {}: simulating ({why}; early stop {})",
        def.name,
        if def.early_stop { "on" } else { "off" }
    );
    let start = std::time::Instant::now();
    simulate(def, scene, &runs_dir.join(def.name), progress)?;
    eprintln!(
        "  {}: done in {:.1} s",
        def.name,
        start.elapsed().as_secs_f64()
    );
    Ok(())
}

/// A record of every stored run, not only this command's (`loaded`): the others are read
/// back from `runs_dir`, and one that cannot be read is left out with a note.
fn summary_records(opts: &FigureOptions, loaded: &[RunData], runs_dir: &Path) -> Vec<RunRecord> {
    let mut records = Vec::new();
    for def in RUNS {
        let dir = runs_dir.join(def.name);
        let run = if let Some(r) = loaded.iter().find(|r| r.name == def.name) {
            r.clone()
        } else if dir.join("summary.json").exists() {
            match load_run(def.name, &dir) {
                Ok(r) => r,
                Err(e) => {
                    eprintln!("note: left out of summary.json: {e}");
                    continue;
                }
            }
        } else {
            continue;
        };
        records.push(record(def, &scene_path(&opts.scenes, def.name), &run));
    }
    records
}

/// Writes `<out>/summary.json`: the records, Fig. 5's critical-λ bracket where all its runs
/// are recorded, and the SVGs in `out`; returns its path.
fn write_summary(out: &Path, records: &[RunRecord]) -> Result<PathBuf, StudyError> {
    let shear: Vec<(f64, &str)> = records
        .iter()
        .filter(|r| FigureName::Fig5.runs().contains(&r.name.as_str()))
        .map(|r| (r.viscosity_ratio, r.dynamics.as_str()))
        .collect();
    let fig5_critical_lambda = (shear.len() == FigureName::Fig5.runs().len())
        .then(|| data::critical_bracket(&shear))
        .flatten()
        .map(|(a, b)| [a, b]);
    let summary_path = out.join("summary.json");
    write_json_atomic(
        &summary_path,
        &PaperSummary {
            runs: records.to_vec(),
            fig5_critical_lambda,
            figures: svg_files(out),
        },
    )
    .map_err(|source| StudyError::Write {
        path: summary_path.clone(),
        source,
    })?;
    Ok(summary_path)
}

/// The names of the SVG files in `out`, sorted.
fn svg_files(out: &Path) -> Vec<String> {
    let mut figures: Vec<String> = std::fs::read_dir(out)
        .map(|d| {
            d.filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| n.ends_with(".svg"))
                .collect()
        })
        .unwrap_or_default();
    figures.sort();
    figures
}
