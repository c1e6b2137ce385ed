//! Each subcommand as a call into `vesphase-sweep` or `vesphase-study`; what is printed.

use crate::args::{AccuracyArgs, Cli, Command, FigureArgs};
use crate::error::{CliError, EXIT_INTERRUPTED};
use crate::progress::{RunBar, SweepBars};
use std::path::{Path, PathBuf};
use vesphase_solver::Scene;
use vesphase_solver::scene::suspension::{SceneFile, SuspensionScene};
use vesphase_study::accuracy::plot::Metric;
use vesphase_study::accuracy::{
    self, Rung, RungResult, ladder, run_ladder, step_rungs, write_outputs,
};
use vesphase_study::paper::{self, FigureOptions};
use vesphase_sweep::plot::export::{Format, font_warning};
use vesphase_sweep::run::{
    PointSummary, RunOptions, classifier_context, execute, install_interrupt_handler, load_scene,
    prepare_output_dir,
};
use vesphase_sweep::schedule::{SweepArgs, run_sweep};

/// Exit code of `vesphase sweep` when every point finished but some failed (diverged): the
/// sweep ran to its end, the failures are recorded in their summaries. Other codes: 0 all
/// done, 1 a run or file operation failed, 2 bad input, 130 interrupted.
pub const EXIT_POINTS_FAILED: i32 = 3;

/// Writes `text` to stdout. A reader that went away (`vesphase classify DIR | head`) ends the
/// process quietly with exit 0, as a Unix filter does, instead of a panic.
fn print_out(text: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(0),
        Err(e) => {
            eprintln!("error: cannot write to stdout: {e}");
            std::process::exit(1);
        }
    }
}

/// Runs one subcommand.
pub fn dispatch(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Run {
            scene,
            out,
            force,
            no_early_stop,
        } => run_command(&scene, &out, force, no_early_stop),
        Command::Sweep {
            spec,
            results,
            jobs,
        } => sweep_command(spec, results, jobs),
        Command::Plot {
            dir,
            beside: Some(other),
            out: Some(out),
            format,
        } => plot_beside_command(&dir, &other, &out, &formats(&format)?),
        Command::Plot { dir, format, .. } => plot_command(&dir, &formats(&format)?),
        Command::Classify { dir } => classify_command(&dir),
        Command::Status { dir } => {
            print_out(&vesphase_sweep::status::status_report(&dir)?);
            Ok(())
        }
        Command::Accuracy(args) => accuracy_command(args),
        Command::Figure(a) => figure_command(a),
    }
}

/// `vesphase run` of a scene with several vesicles: the coupled run into `out`, then a line
/// per vesicle (its labels) and the smallest gap.
fn run_suspension_command(
    scene: &SuspensionScene,
    out: &Path,
    force: bool,
) -> Result<(), CliError> {
    prepare_output_dir(out, force)?;
    let result = vesphase_sweep::run::suspension::execute_suspension(scene, out);
    if out.join("summary.json").exists() {
        let figure = vesphase_sweep::plot::suspension_figure::render_suspension(out)
            .map_err(|e| CliError::input(format!("{}: {e}", out.display())))?;
        eprintln!("wrote {}", figure.display());
    }
    let s = result?;
    for v in &s.vesicles {
        eprintln!(
            "vesicle {} (λ = {}): migration {}, dynamics {}; max area error {:.2e}, max length error {:.2e}",
            v.vesicle,
            v.viscosity_ratio,
            v.migration,
            v.dynamics,
            v.max_area_error,
            v.max_length_error
        );
    }
    eprintln!(
        "{}: {} steps to t = {:.4} in {:.2} s; smallest gap {:.4} R (vesicles {} and {} at t = {:.3}); repulsion acted at {} steps; results in {}",
        s.status,
        s.steps,
        s.final_time,
        s.wall_seconds,
        s.min_gap.gap,
        s.min_gap.a,
        s.min_gap.b,
        s.min_gap.t,
        s.repulsion_steps,
        out.display()
    );
    Ok(())
}

/// `vesphase run`: one scene into `out`, a progress bar while it runs, then one line of how
/// it ended (and why, where a reason was given).
fn run_command(scene: &Path, out: &Path, force: bool, no_early_stop: bool) -> Result<(), CliError> {
    let scene = match vesphase_sweep::run::load_scene_file(scene)? {
        SceneFile::Single(s) => s,
        SceneFile::Suspension(s) => return run_suspension_command(&s, out, force),
    };
    for w in scene.warnings() {
        eprintln!("warning: {w}");
    }
    prepare_output_dir(out, force)?;
    // Ctrl-C ends the run like a failure: summary (status `interrupted`) and outputs kept.
    install_interrupt_handler();
    let mut progress = RunBar::new(scene.duration);
    let result = execute(
        &scene,
        out,
        RunOptions {
            resume: false,
            checkpoint_every: None,
            early_stop: !no_early_stop,
            extra: vec![&mut progress],
            keep_final_state: None,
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

/// The last line of a finished sweep: per label how many points are decided and how many not
/// (with what gives those time to settle), how many failed, and where the table, the figure
/// and the page are.
fn last_words(r: &vesphase_sweep::schedule::SweepReport) -> String {
    let settled = r.total.saturating_sub(r.failed);
    let label = |name: &str, undecided: usize| match undecided {
        0 => format!("{name} decided at all {settled}"),
        u => format!(
            "{name} decided at {} of {settled}, undetermined at {u}",
            settled - u
        ),
    };
    let advice = if r.undecided_migration + r.undecided_dynamics == 0 {
        String::new()
    } else if r.extend_up_to > 1.0 {
        format!(
            " (they ran up to {} × the duration: a longer \"duration\" or a larger \"extend_up_to\" gives them more time)",
            r.extend_up_to
        )
    } else {
        " (extension is off, \"extend_up_to\": 1: a larger one, or a longer \"duration\", gives them more time)".into()
    };
    let root = r.root.display();
    let figures = match &r.figure {
        Some(f) => format!(
            ", {}, {}",
            f.display(),
            r.root.join(vesphase_sweep::plot::html::PAGE).display()
        ),
        None => String::new(),
    };
    format!(
        "results: {}; {}{advice}; {} failed; {root}/summary.csv{figures}",
        label("migration", r.undecided_migration),
        label("dynamics", r.undecided_dynamics),
        r.failed,
    )
}

/// `vesphase sweep`: runs (or resumes) the sweep on `jobs` cores (default all), then says
/// what it did and where the results are; interrupted and failed points end it with their
/// own exit codes.
fn sweep_command(spec: PathBuf, results: PathBuf, jobs: Option<usize>) -> Result<(), CliError> {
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
    let damaged = if r.damaged > 0 {
        format!(", {} found damaged and rerun", r.damaged)
    } else {
        String::new()
    };
    let resumed = if r.resumed > 0 {
        format!(" ({} continued from a checkpoint)", r.resumed)
    } else {
        String::new()
    };
    eprintln!(
        "sweep: {} points, {} already done, {} run now{resumed}, {} failed{damaged}",
        r.total, r.already_done, r.ran, r.failed
    );
    if r.interrupted {
        return Err(CliError {
            message: format!(
                "interrupted; run the same command again to resume (results so far in {})",
                r.root.display()
            ),
            code: EXIT_INTERRUPTED,
        });
    }
    eprintln!("{}", last_words(&r));
    warn_fonts(&Format::ALL);
    if r.failed > 0 {
        return Err(CliError {
            message: format!(
                "{} of {} points failed (their summaries say why; `vesphase status {}` lists them)",
                r.failed,
                r.total,
                r.root.display()
            ),
            code: EXIT_POINTS_FAILED,
        });
    }
    Ok(())
}

/// `--format LIST` as formats; a bad list is bad input (exit 2) that names the flag.
fn formats(list: &str) -> Result<Vec<Format>, CliError> {
    Format::parse_list(list).map_err(|e| CliError::input(format!("--format {list:?}: {e}")))
}

/// Says, once for the whole command, that its PDFs and PNGs carry no text when the system
/// has no font.
fn warn_fonts(formats: &[Format]) {
    if let Some(w) = font_warning(formats) {
        eprintln!("warning: {w}");
    }
}

/// The files written for a figure at `svg` in `formats`: `a.svg, a.pdf, a.png`.
fn written(svg: &Path, formats: &[Format]) -> String {
    let files: Vec<String> = formats
        .iter()
        .map(|f| svg.with_extension(f.extension()).display().to_string())
        .collect();
    files.join(", ")
}

/// `vesphase plot DIR --beside OTHER --out FILE`: the two maps side by side into one figure.
fn plot_beside_command(
    dir: &Path,
    other: &Path,
    out: &Path,
    formats: &[Format],
) -> Result<(), CliError> {
    vesphase_sweep::plot::folder::render_side_by_side(dir, other, out, formats).map_err(|e| {
        CliError::input(format!("{} beside {}: {e}", dir.display(), other.display()))
    })?;
    eprintln!("wrote {}", written(out, formats));
    warn_fonts(formats);
    Ok(())
}

/// `vesphase plot DIR`: the figure and the page again from the stored results; a sweep with
/// no finished point yet is said to be one, and its empty map drawn.
fn plot_command(dir: &Path, formats: &[Format]) -> Result<(), CliError> {
    if dir.join("gaps.csv").exists() && dir.join("summary.json").exists() {
        let figure = vesphase_sweep::plot::suspension_figure::render_suspension(dir)
            .map_err(|e| CliError::input(format!("{}: {e}", dir.display())))?;
        eprintln!("wrote {}", figure.display());
        return Ok(());
    }
    if dir.join("spec.json").exists() && !dir.join("summary.csv").exists() {
        let total = std::fs::read_to_string(dir.join("spec.json"))
            .ok()
            .and_then(|t| vesphase_sweep::spec::SweepSpec::from_json(&t).ok())
            .map_or("?".to_string(), |(_, points)| points.len().to_string());
        eprintln!(
            "no point has finished yet (0 of {total}; `vesphase status {}` lists the running ones): drawing the empty map",
            dir.display()
        );
    }
    let out = vesphase_sweep::plot::folder::render_figure(dir, formats)
        .map_err(|e| CliError::input(format!("{}: {e}", dir.display())))?;
    eprintln!(
        "wrote {} and {}",
        written(&out, formats),
        out.with_file_name(vesphase_sweep::plot::html::PAGE)
            .display()
    );
    warn_fonts(formats);
    Ok(())
}

/// `vesphase classify DIR`: the verdict on the stored trajectory, as JSON on stdout.
fn classify_command(dir: &Path) -> Result<(), CliError> {
    let scene = stored_scene(dir)?;
    let samples = vesphase_classify::read_trajectory(dir.join("trajectory.csv"))
        .map_err(|e| CliError::input(format!("{}: {e}", dir.display())))?;
    let verdict = vesphase_classify::classify(&classifier_context(&scene), &samples);
    print_out(&(serde_json::to_string_pretty(&verdict).unwrap_or_default() + "\n"));
    Ok(())
}

/// The scene a run directory was run with: its `scene.json`, else the scene in its
/// `summary.json`.
fn stored_scene(dir: &Path) -> Result<Scene, CliError> {
    if dir.join("scene.json").exists() {
        return Ok(load_scene(&dir.join("scene.json"))?);
    }
    let text = std::fs::read_to_string(dir.join("summary.json")).map_err(|e| {
        CliError::input(format!(
            "{}: no scene.json or summary.json: {e}",
            dir.display()
        ))
    })?;
    let s: PointSummary = serde_json::from_str(&text)
        .map_err(|e| CliError::input(format!("{}: {e}", dir.join("summary.json").display())))?;
    Ok(s.scene)
}

/// `vesphase figure`: the paper's figure (simulating what is missing), a line per run on
/// stdout.
fn figure_command(a: FigureArgs) -> Result<(), CliError> {
    let formats = formats(&a.format)?;
    let lines = paper::figure_command(&FigureOptions {
        name: a.name,
        out: a.out,
        scenes: a.scenes,
        rerun: a.rerun,
        jobs: a.jobs,
        progress: RunBar::boxed,
        formats: formats.clone(),
    })?;
    warn_fonts(&formats);
    print_out(&lines.iter().map(|l| format!("{l}\n")).collect::<String>());
    Ok(())
}

/// `vesphase accuracy`: the scene as the flags set it, then either its stored ladder redrawn
/// (`--replot`) or the ladder run and written.
fn accuracy_command(a: AccuracyArgs) -> Result<(), CliError> {
    let scene = accuracy_scene(&a)?;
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
        return replot_accuracy(&a, &scene, &title, metric);
    }
    run_accuracy(&a, &scene, &title, metric)
}

/// The scene of `vesphase accuracy` with `--duration` applied, after checking the flags that
/// do not depend on the rungs (`--duration`, `--jobs`, `--max-dt`).
fn accuracy_scene(a: &AccuracyArgs) -> Result<Scene, CliError> {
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
    Ok(scene)
}

/// `--replot`: accuracy.csv and accuracy.svg again from the rungs stored in `--out`, against
/// the `--reference` rung among them (no simulation).
fn replot_accuracy(
    a: &AccuracyArgs,
    scene: &Scene,
    title: &str,
    metric: Metric,
) -> Result<(), CliError> {
    let (stored, results) = accuracy::read_results(&a.out)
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
    let source = stored.unwrap_or(accuracy::Source {
        scene_file: a.scene.display().to_string(),
        duration: scene.duration,
    });
    write_outputs(&a.out, &source, &results, &reference, title, metric)
        .map_err(|e| CliError::failed(format!("{}: {e}", a.out.display())))?;
    eprintln!("redrew {}/accuracy.csv, accuracy.svg", a.out.display());
    Ok(())
}

/// The ladder the flags ask for (the presets, the N × tolerance × aids grid unless
/// `--no-grid`, the fixed-step rungs), every rung checked to be a valid scene and the
/// reference among them, before anything is simulated.
fn accuracy_rungs(a: &AccuracyArgs, scene: &Scene) -> Result<Vec<Rung>, CliError> {
    let mut rungs = if a.no_grid {
        ladder(&[], &[], a.max_dt)
    } else {
        ladder(&a.points, &a.tolerances, a.max_dt)
    };
    rungs.extend(step_rungs(&a.step_points, &a.fixed_dt, &a.orders));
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
    Ok(rungs)
}

/// Runs the ladder (`--jobs` rungs at once, a line per finished rung) and writes
/// accuracy.csv, accuracy.json and accuracy.svg into `--out`, which must not hold an earlier
/// ladder unless `--force`.
fn run_accuracy(
    a: &AccuracyArgs,
    scene: &Scene,
    title: &str,
    metric: Metric,
) -> Result<(), CliError> {
    let rungs = accuracy_rungs(a, scene)?;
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
    let results = run_ladder(scene, &rungs, a.jobs, &report)?;
    let reference = results
        .iter()
        .find(|r| r.name == a.reference)
        .expect("the reference rung was checked to exist")
        .clone();
    let source = accuracy::Source {
        scene_file: a.scene.display().to_string(),
        duration: scene.duration,
    };
    write_outputs(&a.out, &source, &results, &reference, title, metric)
        .map_err(|e| CliError::failed(format!("{}: {e}", a.out.display())))?;
    eprintln!(
        "wrote {}/accuracy.csv, accuracy.json, accuracy.svg",
        a.out.display()
    );
    Ok(())
}
