//! `vesphase`: the command line of vesphase. It runs one scene, launches and resumes (Ca, λ)
//! sweeps, redraws their phase diagrams, relabels stored runs, reports where a sweep stands,
//! regenerates the paper's figures and measures speed against accuracy. Each subcommand is one
//! call into a library: `vesphase-sweep` (run, sweep, plot, status) or `vesphase-study`
//! (figure, accuracy), with `vesphase-classify` for `classify`.
//!
//! ```sh
//! vesphase run sweeps/scenes/tg-lambda1-ca17.json --out results/one   # one scene
//! vesphase sweep sweeps/tg-phase-quick.json --jobs 4                  # results/tg-phase-quick/
//! vesphase status results/tg-phase-quick                              # done, running, failed
//! vesphase plot results/tg-phase-quick                                # redraw from stored results
//! vesphase classify results/one                                       # the verdict as JSON
//! vesphase figure fig2                                                # results/paper/fig2.svg
//! vesphase accuracy sweeps/scenes/shear-lambda1-ca2.json --out results/accuracy/shear
//! ```
//!
//! `vesphase --help` and `vesphase COMMAND --help` list every option. A sweep interrupted by
//! Ctrl-C, or killed, resumes where it stopped when the same command is run again.
//!
//! Exit codes: 0 done; 1 a run or a file operation failed; 2 bad input (a missing or malformed
//! file, a value out of range, a folder that would be overwritten); 3 a sweep ran to its end
//! but some points failed ([`commands::EXIT_POINTS_FAILED`]); 130 interrupted by Ctrl-C. The
//! libraries return their own error types; [`error`] alone turns them into the message line
//! (`error: …` on stderr) and the code.
//!
//! Inside: the definitions in [`args`], each subcommand and what it prints in [`commands`],
//! the mapping from errors to exit codes in [`error`], progress bars in [`progress`].

mod args;
mod commands;
mod error;
mod progress;

use clap::Parser;

fn main() {
    let cli = args::Cli::parse();
    let code = match commands::dispatch(cli) {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("error: {}", e.message);
            e.code
        }
    };
    std::process::exit(code);
}
