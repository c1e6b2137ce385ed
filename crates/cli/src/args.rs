//! The command line's definitions: every subcommand, its arguments and their help.

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;
use vesphase_study::paper::FigureName;

/// vesphase: a 2D vesicle in Taylor–Green, shear and Taylor–Couette Stokes flows.
#[derive(Parser)]
#[command(name = "vesphase", version = vesphase_sweep::run::provenance::CURRENT_LABEL, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand)]
pub enum Command {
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
    /// Regenerate phase-diagram.svg (and .pdf, .png: --format) of a sweep from its stored
    /// results (no simulation).
    Plot {
        /// The sweep's results folder, e.g. results/tg-phase-quick.
        dir: PathBuf,
        /// Instead: draw DIR's map beside this sweep's (same kind of grid, e.g. other
        /// numerics) into --out as one figure; nothing is written into either folder.
        #[arg(long, requires = "out")]
        beside: Option<PathBuf>,
        /// The side-by-side SVG's path (with --beside); its PDF and PNG beside it (--format).
        #[arg(long, requires = "beside")]
        out: Option<PathBuf>,
        #[arg(long, value_name = "LIST", default_value = FORMATS, help = FORMAT_HELP)]
        format: String,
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
    /// (and PDFs, PNGs: --format) and write --out/summary.json.
    Figure(FigureArgs),
}

/// `vesphase figure` arguments.
#[derive(Args)]
pub struct FigureArgs {
    /// Which figure: fig1 (also fig1-ca40.5.svg), fig2, fig3, fig5, robustness, or all.
    #[arg(value_parser = figure_name())]
    pub name: FigureName,
    /// Output folder: the SVGs, summary.json, and the runs under runs/NAME/.
    #[arg(long, default_value = "results/paper")]
    pub out: PathBuf,
    /// Folder of the runs' scene files, SCENES/NAME.json.
    #[arg(long, default_value = "sweeps/paper")]
    pub scenes: PathBuf,
    /// Re-simulate every run of the figure, even those already stored.
    #[arg(long)]
    pub rerun: bool,
    /// Runs simulated at once (one core each).
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    #[arg(long, value_name = "LIST", default_value = FORMATS, help = FORMAT_HELP)]
    pub format: String,
}

/// `--format`'s default: every figure in every format.
const FORMATS: &str = "svg,pdf,png";

/// `--format`'s help, the same for `plot` and `figure`.
const FORMAT_HELP: &str = "Formats of each figure, comma-separated: svg (the drawing), pdf (its \
    size at 1 px = 0.75 pt, real text: for LaTeX), png (2 x its pixels, on white: for slides), \
    written side by side (fig2.svg, fig2.pdf, fig2.png). Point figures stay SVG only";

/// `vesphase accuracy` arguments.
#[derive(Args)]
pub struct AccuracyArgs {
    /// Scene file (JSON); its resolution is replaced by each rung's.
    pub scene: PathBuf,
    /// Output directory.
    #[arg(long)]
    pub out: PathBuf,
    /// Node counts of the ladder.
    #[arg(long, value_delimiter = ',', default_values_t = [16, 32, 64])]
    pub points: Vec<usize>,
    /// Adaptive tolerances of the ladder.
    #[arg(long, value_delimiter = ',', default_values_t = [1e-2, 1e-3, 1e-4])]
    pub tolerances: Vec<f64>,
    /// Largest time step of the ladder's rungs (time units); presets keep their own.
    #[arg(long, default_value_t = 5e-3)]
    pub max_dt: f64,
    /// Simulated time instead of the scene's duration.
    #[arg(long)]
    pub duration: Option<f64>,
    /// Fixed-step rungs at these steps (time units), each at every N of --step-points and
    /// every order of --orders (order 1: correction only; orders 2 and 3: correction,
    /// redistribution and the shape filter). None by default.
    #[arg(long, value_delimiter = ',')]
    pub fixed_dt: Vec<f64>,
    /// Node counts of the fixed-step rungs.
    #[arg(long, value_delimiter = ',', default_values_t = [32])]
    pub step_points: Vec<usize>,
    /// Orders of the fixed-step rungs (any of 1, 2, 3).
    #[arg(long, value_delimiter = ',', default_values_t = [1, 2])]
    pub orders: Vec<u8>,
    /// Leave out the N × tolerance × aids rungs (keep the presets and the fixed-step rungs).
    #[arg(long)]
    pub no_grid: bool,
    /// The reference rung (default: the `accurate` preset).
    #[arg(long, default_value = "accurate")]
    pub reference: String,
    /// Rungs run at once (one core each); default 1, so wall times are one core's alone.
    #[arg(long, default_value_t = 1)]
    pub jobs: usize,
    /// Overwrite an earlier accuracy.csv in --out.
    #[arg(long)]
    pub force: bool,
    /// Redraw accuracy.csv and accuracy.svg from the accuracy.json in --out (no simulation).
    #[arg(long)]
    pub replot: bool,
}

/// The figure names as clap's possible values (listed in `--help` and in its errors).
fn figure_name() -> impl clap::builder::TypedValueParser<Value = FigureName> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(FigureName::ALL.map(|f| f.name()))
        .map(|s: String| FigureName::from_name(&s).expect("a possible value is a figure name"))
}
