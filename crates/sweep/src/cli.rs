//! The `vesphase` command line: `run`, `sweep`, `plot`, `classify`, `status`, `accuracy`,
//! `figure`.

use crate::run::{
    CliError, PointSummary, RunOptions, classifier_context, execute, install_interrupt_handler,
    load_scene, prepare_output_dir,
};
use crate::sweep::{SweepArgs, run_sweep};
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// vesphase: a 2D vesicle in Taylor–Green, shear and Taylor–Couette Stokes flows.
#[derive(Parser)]
#[command(name = "vesphase", version, about)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run one scene and write trajectory.csv, shapes.csv and summary.json into --out.
    Run {
        /// Scene file (JSON).
        scene: PathBuf,
        /// Output directory.
        #[arg(long)]
        out: PathBuf,
        /// Overwrite an earlier result in --out.
        #[arg(long)]
        force: bool,
        /// Simulate the whole duration even when the labels are settled earlier.
        #[arg(long)]
        no_early_stop: bool,
    },
    /// Launch a (Ca, λ) sweep, or resume it: finished points are kept, interrupted ones continue
    /// from their checkpoint, new points of an edited grid are added.
    Sweep {
        /// Sweep file (JSON).
        spec: PathBuf,
        /// Parent folder of the sweep's results folder.
        #[arg(long, default_value = "results")]
        results: PathBuf,
        /// Points run at once (one core each); default: all cores.
        #[arg(long)]
        jobs: Option<usize>,
    },
    /// Regenerate phase-diagram.svg of a sweep from its stored results (no simulation).
    Plot {
        /// The sweep's results folder, e.g. results/tg-phase-quick.
        dir: PathBuf,
    },
    /// Relabel a finished run from its trajectory.csv (no simulation); prints the verdict.
    Classify {
        /// A run directory (holding scene.json or summary.json, and trajectory.csv).
        dir: PathBuf,
    },
    /// Show where a sweep stands: points done, running (claiming host, claim age; stale claims
    /// flagged), failed and pending (reads the results folder only).
    Status {
        /// The sweep's results folder, e.g. results/tg-phase-quick, or the --results folder.
        dir: PathBuf,
    },
    /// Measure speed against accuracy: run a scene on a ladder of resolutions (the presets,
    /// and N × tolerance × aids on/off) against the finest, and write accuracy.csv,
    /// accuracy.json and accuracy.svg into --out.
    Accuracy(AccuracyArgs),
    /// Regenerate a figure of the paper under --out (default results/paper): simulate the runs
    /// it needs that --out/runs does not hold yet (scenes from --scenes), then draw the SVGs
    /// and write --out/summary.json.
    Figure(FigureArgs),
}

/// Parses the arguments and runs the command; returns the process exit code.
pub fn main() -> i32 {
    let cli = Cli::parse();
    match dispatch(cli) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error: {}", e.message);
            e.code
        }
    }
}

fn dispatch(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Run {
            scene,
            out,
            force,
            no_early_stop,
        } => {
            let scene = load_scene(&scene)?;
            for w in scene.warnings() {
                eprintln!("warning: {w}");
            }
            prepare_output_dir(&out, force)?;
            let mut progress = crate::progress::RunProgress::new(scene.duration);
            let result = execute(
                &scene,
                &out,
                RunOptions {
                    resume: false,
                    checkpoint_every: None,
                    early_stop: !no_early_stop,
                    extra: vec![&mut progress],
                },
            );
            progress.finish();
            let s = result?;
            eprintln!(
                "{}: {} steps to t = {:.4} in {:.2} s ({:.0} steps/s); migration {}, dynamics {}; max area error {:.2e}, max length error {:.2e}",
                s.status,
                s.steps,
                s.final_time,
                s.wall_seconds,
                s.steps_per_second,
                s.migration,
                s.dynamics,
                s.max_area_error,
                s.max_length_error
            );
            if let Some(r) = &s.reason {
                eprintln!("  {r}");
            }
            Ok(())
        }
        Command::Sweep {
            spec,
            results,
            jobs,
        } => {
            install_interrupt_handler();
            let jobs = jobs.unwrap_or_else(|| {
                std::thread::available_parallelism()
                    .map(|n| n.get())
                    .unwrap_or(1)
            });
            if jobs == 0 {
                return Err(CliError::input("--jobs: must be >= 1, got 0"));
            }
            let r = run_sweep(&SweepArgs {
                spec_path: spec,
                results,
                jobs,
            })?;
            eprintln!(
                "sweep: {} points, {} already done, {} run now, {} failed",
                r.total, r.already_done, r.ran, r.failed
            );
            if r.interrupted {
                return Err(CliError {
                    message: "interrupted; run the same command again to resume".into(),
                    code: 130,
                });
            }
            Ok(())
        }
        Command::Plot { dir } => {
            let out = crate::figure::render_from_results(&dir)
                .map_err(|e| CliError::input(format!("{}: {e}", dir.display())))?;
            eprintln!("wrote {}", out.display());
            Ok(())
        }
        Command::Classify { dir } => {
            let scene = if dir.join("scene.json").exists() {
                load_scene(&dir.join("scene.json"))?
            } else {
                let text = std::fs::read_to_string(dir.join("summary.json")).map_err(|e| {
                    CliError::input(format!(
                        "{}: no scene.json or summary.json: {e}",
                        dir.display()
                    ))
                })?;
                let s: PointSummary = serde_json::from_str(&text).map_err(|e| {
                    CliError::input(format!("{}: {e}", dir.join("summary.json").display()))
                })?;
                s.scene
            };
            let samples = vesphase_classify::read_trajectory(dir.join("trajectory.csv"))
                .map_err(|e| CliError::input(format!("{}: {e}", dir.display())))?;
            let verdict = vesphase_classify::classify(&classifier_context(&scene), &samples);
            println!(
                "{}",
                serde_json::to_string_pretty(&verdict).unwrap_or_default()
            );
            Ok(())
        }
        Command::Status { dir } => crate::status::print_status(&dir),
        Command::Accuracy(args) => accuracy(args),
        Command::Figure(a) => crate::paper::figure_command(&crate::paper::FigureOptions {
            name: a.name,
            out: a.out,
            scenes: a.scenes,
            rerun: a.rerun,
            jobs: a.jobs,
        }),
    }
}

/// `vesphase figure` arguments.
#[derive(Args)]
struct FigureArgs {
    /// Which figure: fig1 (also fig1-ca40.5.svg), fig2, fig3, fig5, robustness, or all.
    #[arg(value_enum)]
    name: crate::paper::FigureName,
    /// Output folder: the SVGs, summary.json, and the runs under runs/<run-name>/.
    #[arg(long, default_value = "results/paper")]
    out: PathBuf,
    /// Folder of the runs' scene files, <scenes>/<run-name>.json.
    #[arg(long, default_value = "sweeps/paper")]
    scenes: PathBuf,
    /// Re-simulate every run of the figure, even those already stored.
    #[arg(long)]
    rerun: bool,
    /// Runs simulated at once (one core each).
    #[arg(long, default_value_t = 1)]
    jobs: usize,
}

/// `vesphase accuracy` arguments.
#[derive(Args)]
struct AccuracyArgs {
    /// Scene file (JSON); its resolution is replaced by each rung's.
    scene: PathBuf,
    /// Output directory.
    #[arg(long)]
    out: PathBuf,
    /// Node counts of the ladder.
    #[arg(long, value_delimiter = ',', default_values_t = [16, 32, 64])]
    points: Vec<usize>,
    /// Adaptive tolerances of the ladder.
    #[arg(long, value_delimiter = ',', default_values_t = [1e-2, 1e-3, 1e-4])]
    tolerances: Vec<f64>,
    /// Largest time step of the ladder's rungs (time units); presets keep their own.
    #[arg(long, default_value_t = 5e-3)]
    max_dt: f64,
    /// Simulated time instead of the scene's duration.
    #[arg(long)]
    duration: Option<f64>,
    /// The reference rung (default: the `accurate` preset).
    #[arg(long, default_value = "accurate")]
    reference: String,
    /// Rungs run at once (one core each); default 1, so wall times are one core's alone.
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    /// Overwrite an earlier accuracy.csv in --out.
    #[arg(long)]
    force: bool,
    /// Redraw accuracy.csv and accuracy.svg from the accuracy.json in --out (no simulation).
    #[arg(long)]
    replot: bool,
}

fn accuracy(a: AccuracyArgs) -> Result<(), CliError> {
    use crate::accuracy::{ladder, run_ladder, write_outputs};
    let mut scene = load_scene(&a.scene)?;
    for w in scene.warnings() {
        eprintln!("warning: {w}");
    }
    if let Some(d) = a.duration {
        if !(d > 0.0 && d.is_finite()) {
            return Err(CliError::input(format!("--duration: must be > 0, got {d}")));
        }
        scene.duration = d;
    }
    if a.jobs == 0 {
        return Err(CliError::input("--jobs: must be >= 1, got 0"));
    }
    if !(a.max_dt > 0.0 && a.max_dt <= scene.duration) {
        return Err(CliError::input(format!(
            "--max-dt: must be in (0, duration = {}], got {}",
            scene.duration, a.max_dt
        )));
    }
    // Shear has no reference point: the centre stays put, the inclination tells.
    let metric = match scene.flow {
        vesphase_solver::FlowSpec::Shear => crate::accuracy_plot::Metric::Inclination,
        _ => crate::accuracy_plot::Metric::Dispersion,
    };
    let title = format!(
        "{}: speed against accuracy",
        a.scene
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default()
    );
    if a.replot {
        let results = crate::accuracy::read_results(&a.out)
            .map_err(|e| CliError::input(format!("{}/accuracy.json: {e}", a.out.display())))?;
        let reference = results
            .iter()
            .find(|r| r.name == a.reference)
            .ok_or_else(|| {
                CliError::input(format!(
                    "--reference: no rung named {:?} in {}/accuracy.json",
                    a.reference,
                    a.out.display()
                ))
            })?
            .clone();
        write_outputs(&a.out, &results, &reference, &title, metric)
            .map_err(|e| CliError::failed(format!("{}: {e}", a.out.display())))?;
        eprintln!("redrew {}/accuracy.csv, accuracy.svg", a.out.display());
        return Ok(());
    }
    let rungs = ladder(&a.points, &a.tolerances, a.max_dt);
    // Every rung must be a valid scene: check them all before simulating any.
    for r in &rungs {
        let mut s = scene.clone();
        s.resolution = r.resolution.clone();
        s.validate()
            .map_err(|e| CliError::input(format!("rung {}: {e}", r.name)))?;
    }
    if !rungs.iter().any(|r| r.name == a.reference) {
        let names: Vec<&str> = rungs.iter().map(|r| r.name.as_str()).collect();
        return Err(CliError::input(format!(
            "--reference: no rung named {:?}; rungs: {}",
            a.reference,
            names.join(", ")
        )));
    }
    if a.out.join("accuracy.csv").exists() && !a.force {
        return Err(CliError::input(format!(
            "{}: already holds accuracy.csv; pass --force to overwrite it",
            a.out.display()
        )));
    }
    eprintln!(
        "accuracy: {} rungs of {} ({} time units), {} at a time",
        rungs.len(),
        a.scene.display(),
        scene.duration,
        a.jobs
    );
    let report = |r: &crate::accuracy::RungResult| {
        eprintln!(
            "  {:<22} {:>9} steps {:>8.2} s  {}  {} / {}",
            r.name, r.steps, r.wall_seconds, r.status, r.migration, r.dynamics
        )
    };
    let results = run_ladder(&scene, &rungs, a.jobs, &report).map_err(CliError::failed)?;
    let reference = results
        .iter()
        .find(|r| r.name == a.reference)
        .expect("the reference rung was checked to exist")
        .clone();
    write_outputs(&a.out, &results, &reference, &title, metric)
        .map_err(|e| CliError::failed(format!("{}: {e}", a.out.display())))?;
    eprintln!(
        "wrote {}/accuracy.csv, accuracy.json, accuracy.svg",
        a.out.display()
    );
    Ok(())
}
