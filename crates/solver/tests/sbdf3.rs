//! The third-order scheme (`"order": 3`, variable-step SBDF3): its convergence order measured
//! on a self-convergence ladder (against SBDF2's), its stability under the controller's changing steps, and a
//! checkpoint resuming it bit for bit (its history is two steps deep).

use vesphase_solver::{Observer, ObserverError, Sample, Scene, Simulation, State, Status};

/// Taylor–Green, Ca = 1.7, λ = 10 from the paper's start, with SBDF3's weight θ against SBDF2's
/// (`sbdf3_weight`, order 3 only; 1 leaves it out): the vesicle orbits, turns and
/// deforms, every term of the step at work. Aids off, so the ladder sees the scheme alone.
fn orbit_blend(order: u8, dt: f64, duration: f64, theta: f64) -> String {
    let blend = if theta < 1.0 {
        format!(r#", "sbdf3_weight": {theta}"#)
    } else {
        String::new()
    };
    format!(
        r#"{{"flow": {{"kind": "taylor_green", "vortex_size": 18}}, "capillary": 1.7,
            "viscosity_ratio": 10, "vesicle": {{"reduced_area": 0.6, "center": [4.5, 9.0],
            "angle_deg": 90}}, "duration": {duration}, "resolution": {{"points": 32,
            "dt": {dt}, "order": {order}, "redistribute": false, "shape_filter": false{blend}}},
            "output": {{"every": 1000000}}}}"#
    )
}

/// The order and SBDF3's weight θ (1 but for a blend of order 3).
type Scheme = (u8, f64);

/// The nodes (x, y) of a fine run at every step, and its final state.
type History = (Vec<(Vec<f64>, Vec<f64>)>, State);

/// The nodes of a fine run (SBDF3, Δt = `h`) at every step up to `t0`: the history the ladder's
/// rungs start from, so that no rung carries the lower-order start of a fresh run (its first
/// step is first order, its second SBDF2: a fixed-step ladder from t = 0 would measure those).
fn history((order, theta): Scheme, h: f64, t0: f64) -> History {
    let json = orbit_blend(order, h, t0, theta).replace("1000000", "1");
    let scene = Scene::from_json(&json).unwrap();
    let mut sim = Simulation::new(&scene).unwrap();
    let mut nodes = Vec::new();
    sim.run(
        &mut |_: &Sample, s: &State| -> Result<bool, ObserverError> {
            nodes.push((s.x.clone(), s.y.clone()));
            Ok(true)
        },
    );
    (nodes, sim.state().clone())
}

/// The centroid and the inclination θ at t = `t1` of a fixed-step run of step `dt` started at
/// `t0` from the fine history (sampled every `h`): what the labels are made of, and
/// independent of where the nodes sit along the membrane.
fn final_measures(
    (order, theta): Scheme,
    dt: f64,
    (t0, t1): (f64, f64),
    fine: &History,
    h: f64,
) -> [f64; 3] {
    let (nodes, last) = fine;
    let back = |k: usize| nodes[nodes.len() - 1 - k * (dt / h).round() as usize].clone();
    let (x, y) = back(0);
    let state = State {
        step: (t0 / dt).round() as u64,
        t: t0,
        x,
        y,
        previous: Some(back(1)),
        previous2: (order == 3).then(|| back(2)),
        last_dt: dt,
        dt_before_last: if order == 3 { dt } else { 0.0 },
        anchor: None,
        ..last.clone()
    };
    let scene = Scene::from_json(&orbit_blend(order, dt, t1, theta)).unwrap();
    let mut sim = Simulation::resume(&scene, state).unwrap();
    let mut rows = Vec::new();
    let outcome = sim.run(
        &mut |s: &Sample, _: &State| -> Result<bool, ObserverError> {
            rows.push(s.clone());
            Ok(true)
        },
    );
    assert_eq!(outcome.status, Status::Completed);
    let last = rows.last().expect("the last step is sampled");
    [
        last.cx,
        last.cy,
        last.theta_unwrapped.expect("θ is defined off the centre"),
    ]
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The observed order log2(|m_h − m_{h/2}| / |m_{h/2} − m_{h/4}|) of the measures at t = 3
/// on a ladder h = 0.04, 0.02, 0.01 from t = 1 (Richardson's self-convergence estimate: no
/// reference needed).
fn observed_order(scheme: Scheme) -> f64 {
    let (t0, t1, h) = (1.0, 3.0, 0.02);
    let fine = history(scheme, h / 8.0, t0);
    let m: Vec<[f64; 3]> = [h, h / 2.0, h / 4.0]
        .iter()
        .map(|&dt| final_measures(scheme, dt, (t0, t1), &fine, h / 8.0))
        .collect();
    let (e1, e2) = (max_diff(&m[0], &m[1]), max_diff(&m[1], &m[2]));
    eprintln!("{scheme:?}: {e1:e} {e2:e}");
    (e1 / e2).log2()
}

#[test]
fn sbdf3_converges_at_third_order_and_sbdf2_at_second() {
    // The schemes' formal orders are 3 and 2; a ±0.4 band takes the pre-asymptotic part of
    // a three-rung ladder (SBDF2 reads 1.54 on the coarser ladder h = 0.04 … 0.01).
    // Measured: 3.00 and 1.83 (errors 2.4e-3 → 3.0e-4 and 1.0e-2 → 2.9e-3 at h = 0.02 → 0.01).
    let p3 = observed_order((3, 1.0));
    let p2 = observed_order((2, 1.0));
    let mean = observed_order((3, 0.5));
    eprintln!("observed orders: SBDF3 {p3}, SBDF2 {p2}, their mean {mean}");
    assert!((p3 - 3.0).abs() < 0.4, "SBDF3 observed order {p3}");
    assert!((p2 - 2.0).abs() < 0.4, "SBDF2 observed order {p2}");
    // Their mean (θ = 1/2) is second order (measured 2.00; errors 6.5e-3 → 1.6e-3).
    assert!((mean - 2.0).abs() < 0.4, "θ = 1/2 observed order {mean}");
}

/// Keeps the state at step `at`.
struct StopAt {
    at: u64,
    kept: Option<State>,
}

impl Observer for StopAt {
    fn observe(&mut self, _: &Sample, state: &State) -> Result<bool, ObserverError> {
        if state.step == self.at {
            self.kept = Some(state.clone());
            return Ok(false);
        }
        Ok(true)
    }
}

/// An adaptive third-order run (the controller grows and cuts the step: its ratios are the
/// variable-step formula's test), its balanced aids on.
fn adaptive_scene() -> Scene {
    Scene::from_json(
        r#"{"flow": {"kind": "taylor_green", "vortex_size": 18}, "capillary": 1.7,
            "viscosity_ratio": 10, "vesicle": {"reduced_area": 0.6, "center": [4.5, 9.0],
            "angle_deg": 90}, "duration": 20,
            "resolution": {"preset": "balanced", "order": 3}, "output": {"every": 100}}"#,
    )
    .unwrap()
}

#[test]
fn an_adaptive_sbdf3_run_is_stable_and_resumes_bit_for_bit_from_a_checkpoint() {
    let scene = adaptive_scene();
    let mut whole = Simulation::new(&scene).unwrap();
    let mut steps = Vec::new();
    let end = whole.run(
        &mut |_: &Sample, s: &State| -> Result<bool, ObserverError> {
            steps.push(s.last_dt);
            Ok(true)
        },
    );
    assert_eq!(end.status, Status::Completed);
    let done = whole.state().clone();
    // Stable: area and length at their start values to the correction's tolerance, and the
    // controller took steps of changing size (the smallest and largest sampled steps, after
    // the first, differ by more than 2 ×).
    assert!(done.max_area_error < 1e-9 && done.max_length_error < 1e-9);
    assert!(done.previous2.is_some() && done.dt_before_last > 0.0);
    let sampled = &steps[2..];
    let (lo, hi) = sampled
        .iter()
        .fold((f64::MAX, 0.0_f64), |(l, h), &d| (l.min(d), h.max(d)));
    assert!(hi / lo > 2.0, "steps {lo} … {hi}");

    // Stopped at step 300 (an output), serialised as a checkpoint is, resumed: the same end.
    let mut first = Simulation::new(&scene).unwrap();
    let mut stop = StopAt {
        at: 300,
        kept: None,
    };
    first.run(&mut stop);
    let json = serde_json::to_string(&stop.kept.expect("step 300 is an output")).unwrap();
    let state: State = serde_json::from_str(&json).unwrap();
    let mut resumed = Simulation::resume(&scene, state).unwrap();
    let end = resumed.run(&mut |_: &Sample, _: &State| -> Result<bool, ObserverError> { Ok(true) });
    assert_eq!(end.status, Status::Completed);
    let r = resumed.state();
    assert_eq!(r.step, done.step);
    assert_eq!(r.t.to_bits(), done.t.to_bits());
    assert!(
        r.x.iter()
            .zip(&done.x)
            .all(|(a, b)| a.to_bits() == b.to_bits())
    );
    assert!(
        r.y.iter()
            .zip(&done.y)
            .all(|(a, b)| a.to_bits() == b.to_bits())
    );
}
