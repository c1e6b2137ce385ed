//! `output.interval`: samples at exact multiples of a time interval, whatever the adaptive
//! step does (the step is cut to land on each), and every k-th step of a fixed one.

use vesphase_solver::{Observer, ObserverError, Sample, Scene, Simulation, State, Status};

struct Times(Vec<(f64, f64)>);

impl Observer for Times {
    fn observe(&mut self, s: &Sample, _: &State) -> Result<bool, ObserverError> {
        self.0.push((s.t, s.dt));
        Ok(true)
    }
}

fn scene(resolution: &str, interval: f64) -> Scene {
    Scene::from_json(&format!(
        r#"{{"flow": {{"kind": "taylor_green"}}, "capillary": 17, "viscosity_ratio": 1,
            "vesicle": {{"reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90}},
            "duration": 3, "resolution": {resolution}, "output": {{"every": 7, "interval": {interval}}}}}"#
    ))
    .unwrap()
}

#[test]
fn adaptive_rows_land_on_exact_multiples_of_the_interval() {
    let s = scene(
        r#"{"points": 32, "tolerance": 1e-3, "dt": 0.01, "order": 2, "area_length_correction": true}"#,
        0.25,
    );
    let mut sim = Simulation::new(&s).unwrap();
    let mut times = Times(Vec::new());
    let out = sim.run(&mut times);
    assert_eq!(out.status, Status::Completed);
    let t: Vec<f64> = times.0.iter().map(|r| r.0).collect();
    assert_eq!(t.len(), 13, "t = 0, 0.25, …, 3: {t:?}");
    for (k, &tk) in t.iter().enumerate() {
        assert!((tk - 0.25 * k as f64).abs() < 1e-12, "row {k} at t = {tk}");
    }
    // The steps between stay near the controller's: no sliver steps at the multiples
    // (SBDF2's step ratio must stay below 1 + √2).
    let smallest = times.0[1..]
        .iter()
        .map(|r| r.1)
        .fold(f64::INFINITY, f64::min);
    assert!(smallest > 1e-3, "a sliver step of {smallest}");
    eprintln!(
        "adaptive: {} steps, 13 rows, smallest delivered step {smallest:.2e}",
        out.steps
    );
}

#[test]
fn a_fixed_step_writes_every_kth_step_and_must_divide_the_interval() {
    let s = scene(r#"{"points": 16, "dt": 0.01, "order": 2}"#, 0.05);
    let mut sim = Simulation::new(&s).unwrap();
    let mut times = Times(Vec::new());
    assert_eq!(sim.run(&mut times).status, Status::Completed);
    assert_eq!(times.0.len(), 61, "t = 0, 0.05, …, 3");
    for (k, r) in times.0.iter().enumerate() {
        assert!(
            (r.0 - 0.05 * k as f64).abs() < 1e-12,
            "row {k} at t = {}",
            r.0
        );
    }
    let bad = Scene::from_json(
        r#"{"flow": {"kind": "shear"}, "capillary": 1, "vesicle": {"reduced_area": 0.6, "center": [0, 0]},
            "duration": 1, "resolution": {"points": 16, "dt": 0.01}, "output": {"interval": 0.025}}"#,
    )
    .unwrap_err();
    assert_eq!(bad.field, "output.interval");
    assert!(
        bad.message
            .contains("whole multiple of resolution.dt = 0.01"),
        "{bad}"
    );
}
