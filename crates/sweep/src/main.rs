fn main() {
    std::process::exit(vesphase_sweep::cli::main());
}
