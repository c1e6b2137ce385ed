//! Each subcommand as a call into `vesphase-sweep` or `vesphase-study`; what is printed.

use crate::args::{AccuracyArgs, Cli, Command};
use crate::progress::{RunBar, SweepBars};
use vesphase_study::accuracy::plot::Metric;
use vesphase_study::accuracy::{self, RungResult, ladder, run_ladder, step_rungs, write_outputs};
use vesphase_study::paper::{self, FigureOptions};
use vesphase_sweep::error::CliError;
use vesphase_sweep::grid::{SweepArgs, run_sweep};
use vesphase_sweep::run::{
    PointSummary, RunOptions, classifier_context, execute, install_interrupt_handler, load_scene,
    prepare_output_dir,
};

pub fn dispatch(cli: Cli) -> Result<(), CliError> {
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
            let mut progress = RunBar::new(scene.duration);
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
            let r = run_sweep(
                &SweepArgs {
                    spec_path: spec,
                    results,
                    jobs,
                },
                &SweepBars::new(),
            )?;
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
            let out = vesphase_sweep::grid::render_figure(&dir)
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
        Command::Status { dir } => vesphase_sweep::grid::status::print_status(&dir),
        Command::Accuracy(args) => accuracy_command(args),
        Command::Figure(a) => paper::figure_command(&FigureOptions {
            name: a.name,
            out: a.out,
            scenes: a.scenes,
            rerun: a.rerun,
            jobs: a.jobs,
            progress: RunBar::boxed,
        }),
    }
}

fn accuracy_command(a: AccuracyArgs) -> Result<(), CliError> {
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
        vesphase_solver::FlowSpec::Shear => Metric::Inclination,
        _ => Metric::Dispersion,
    };
    let title = format!(
        "{}: speed against accuracy",
        a.scene
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default()
    );
    if a.replot {
        let results = accuracy::read_results(&a.out)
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
    let mut rungs = if a.no_grid {
        ladder(&[], &[], a.max_dt)
    } else {
        ladder(&a.points, &a.tolerances, a.max_dt)
    };
    rungs.extend(step_rungs(&a.step_points, &a.fixed_dt, &a.orders));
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
    let report = |r: &RungResult| {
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
