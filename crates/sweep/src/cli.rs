//! The `vesphase` command line: `run`, `sweep`, `plot`, `classify`.

use crate::run::{
    CliError, PointSummary, RunOptions, classifier_context, execute, install_interrupt_handler,
    load_scene, prepare_output_dir,
};
use crate::sweep::{SweepArgs, run_sweep};
use clap::{Parser, Subcommand};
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
    }
}
