//! `vesphase`: the command line of vesphase. Definitions in [`args`], each subcommand a call
//! into `vesphase-sweep` or `vesphase-study` in [`commands`], progress bars in [`progress`].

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
