//! The `vesphase` command line.

use crate::run::{CliError, load_scene, prepare_output_dir, run_scene};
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
        Command::Run { scene, out, force } => {
            let scene = load_scene(&scene)?;
            prepare_output_dir(&out, force)?;
            let s = run_scene(&scene, &out)?;
            eprintln!(
                "{}: {} steps to t = {:.4} in {:.2} s ({:.0} steps/s), max area error {:.2e}, max length error {:.2e}",
                s.status,
                s.steps,
                s.final_time,
                s.wall_seconds,
                s.steps_per_second,
                s.max_area_error,
                s.max_length_error
            );
            Ok(())
        }
    }
}
