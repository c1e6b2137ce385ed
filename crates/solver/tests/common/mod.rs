//! What the solver's integration tests share.

use vesphase_solver::{ObserverError, Outcome, Sample, Scene, State};

/// Runs a scene given as JSON; its outcome, every sample and the final state.
pub fn run_json(json: &str) -> (Outcome, Vec<Sample>, State) {
    let scene = Scene::from_json(json).unwrap_or_else(|e| panic!("{e}"));
    let mut sim = vesphase_solver::Simulation::new(&scene).unwrap();
    let mut rows = Vec::new();
    let outcome = sim.run(
        &mut |s: &Sample, _: &State| -> Result<bool, ObserverError> {
            rows.push(s.clone());
            Ok(true)
        },
    );
    (outcome, rows, sim.state().clone())
}
