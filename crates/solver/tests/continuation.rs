//! `Simulation::run_until`: a run continued past its duration. At a fixed step the run to the
//! duration and on to the new end is the run that went to the new end in one go, bit for bit;
//! with adaptive stepping the continuation keeps the scene's error budget (ε per scene
//! duration), so it steps at the rate the run did, not at a budget spread over the new end,
//! and lands on the new end exactly.

use vesphase_solver::{Observer, ObserverError, Sample, Scene, Simulation, State, Status};

struct Quiet;

impl Observer for Quiet {
    fn observe(&mut self, _: &Sample, _: &State) -> Result<bool, ObserverError> {
        Ok(true)
    }
}

fn scene(duration: f64, resolution: &str) -> Scene {
    Scene::from_json(&format!(
        r#"{{"flow": {{"kind": "shear"}}, "capillary": 2, "viscosity_ratio": 3,
            "vesicle": {{"reduced_area": 0.6, "center": [0, 0], "angle_deg": 45}},
            "duration": {duration}, "resolution": {resolution}, "output": {{"every": 50}}}}"#
    ))
    .unwrap()
}

#[test]
fn a_fixed_step_run_continued_past_its_duration_is_the_longer_run_bit_for_bit() {
    let res = r#"{"points": 24, "dt": 0.004, "order": 2}"#;
    let mut whole = Simulation::new(&scene(4.0, res)).unwrap();
    assert_eq!(whole.run(&mut Quiet).status, Status::Completed);
    let mut continued = Simulation::new(&scene(2.0, res)).unwrap();
    assert_eq!(continued.run(&mut Quiet).status, Status::Completed);
    assert_eq!(continued.state().step, 500);
    continued.run_until(4.0);
    assert_eq!((continued.end(), continued.total_steps()), (4.0, 1000));
    let out = continued.run(&mut Quiet);
    assert_eq!((out.status, out.steps), (Status::Completed, 1000));
    assert_eq!(continued.state().x, whole.state().x);
    assert_eq!(continued.state().y, whole.state().y);
    assert_eq!(continued.state().t, 4.0);
    // An end before the duration is the duration.
    continued.run_until(1.0);
    assert_eq!(continued.end(), 2.0);
}

#[test]
fn an_adaptive_continuation_keeps_the_scenes_error_budget_and_lands_on_its_end() {
    let res = r#"{"points": 32, "tolerance": 1e-3, "dt": 0.01, "order": 2, "area_length_correction": true}"#;
    let mut continued = Simulation::new(&scene(2.0, res)).unwrap();
    assert_eq!(continued.run(&mut Quiet).status, Status::Completed);
    assert_eq!(
        continued.state().t,
        2.0,
        "the last step is cut to land on the duration"
    );
    continued.run_until(4.0);
    // The budget is ε per scene duration (2), not spread over the new end (4).
    let budget = |sim: &Simulation| sim.numerics().adaptive.expect("adaptive").duration;
    assert_eq!(budget(&continued), 2.0);
    assert_eq!(continued.run(&mut Quiet).status, Status::Completed);
    assert_eq!(continued.state().t, 4.0, "and on the new end");
    assert_eq!(budget(&Simulation::new(&scene(4.0, res)).unwrap()), 4.0);
}
