//! The two linear solves of the implicit step on whole runs (issue "speed"): the preconditioned
//! GMRES default against the direct LU reference, and a resumed GMRES run against an
//! uninterrupted one. Release mode.

use vesphase_solver::{Scene, Simulation};

/// A Taylor–Green point of the paper's grid at `balanced` with the given linear solver, or
/// (`fixed`) at `balanced`'s numerics with the fixed step Δt = 5·10⁻³ instead of the adaptive
/// one, so that two runs take the same steps.
fn scene(ca: f64, lambda: f64, solver: &str) -> Scene {
    scene_with(ca, lambda, solver, false)
}

fn scene_with(ca: f64, lambda: f64, solver: &str, fixed: bool) -> Scene {
    let resolution = if fixed {
        format!(
            r#"{{"points": 48, "dt": 5e-3, "order": 2, "area_length_correction": true, "linear_solver": "{solver}"}}"#
        )
    } else {
        format!(r#"{{"preset": "balanced", "linear_solver": "{solver}"}}"#)
    };
    Scene::from_json(&format!(
        r#"{{"flow": {{"kind": "taylor_green", "vortex_size": 18}}, "capillary": {ca},
            "viscosity_ratio": {lambda},
            "vesicle": {{"reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90}},
            "duration": 500, "resolution": {resolution},
            "output": {{"every": 100}}}}"#
    ))
    .unwrap_or_else(|e| panic!("{e}"))
}

fn max_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn gmres_steps_follow_the_direct_ones_far_below_a_steps_error() {
    // 1500 fixed steps (7.5 time units, through the start's relaxation) at a tank-treading and
    // a tumbling point. The step's own error at this Δt is ~5·10⁻³ R in position after 30
    // time units (docs/speed-accuracy.md); the two solves must agree to 10⁻⁸ R.
    for (ca, lambda) in [(1.7, 1.0), (1.7, 26.83)] {
        let mut d = Simulation::new(&scene_with(ca, lambda, "direct", true)).unwrap();
        let mut g = Simulation::new(&scene_with(ca, lambda, "gmres", true)).unwrap();
        for _ in 0..1500 {
            d.step().unwrap();
            g.step().unwrap();
        }
        let (sd, sg) = (d.state(), g.state());
        let dx = max_diff(&sd.x, &sg.x).max(max_diff(&sd.y, &sg.y));
        let dt = (sd.t - sg.t).abs();
        let dsigma = max_diff(&sd.tension, &sg.tension);
        eprintln!(
            "Ca = {ca}, λ = {lambda}: after 1500 steps (t = {:.3}) |ΔX| = {dx:.1e}, |Δσ| = {dsigma:.1e}; gmres: {} LU, {} iterations; direct: {} LU",
            sd.t, sg.direct_solves, sg.krylov_iterations, sd.direct_solves
        );
        assert!(dx < 1e-8, "Ca = {ca}, λ = {lambda}: |ΔX| = {dx:e}");
        assert_eq!(dt, 0.0);
        // The iterative run factorised a few per cent of its steps, the direct one every solve.
        assert!(sd.direct_solves >= 1500);
        assert!(
            sg.direct_solves < 150,
            "{} refactorisations",
            sg.direct_solves
        );
        assert!(sg.krylov_iterations > 0 && sd.krylov_iterations == 0);
    }
}

#[test]
fn a_gmres_run_resumed_from_its_state_continues_bit_for_bit() {
    // The anchor is part of the state: resuming rebuilds its factors and the iterates are the
    // same. Stop at a step whose anchor is several steps old, so the resume has to rebuild it.
    let scene = scene(6.1, 7.2, "gmres");
    let mut whole = Simulation::new(&scene).unwrap();
    let mut saved = None;
    for k in 0..900 {
        if k == 600 {
            let st = whole.state().clone();
            assert!(st.anchor.as_ref().is_some_and(|a| !a.stale));
            saved = Some(st);
        }
        whole.step().unwrap();
    }
    let saved = saved.unwrap();
    let json = serde_json::to_string(&saved).unwrap();
    let mut resumed = Simulation::resume(&scene, serde_json::from_str(&json).unwrap()).unwrap();
    for _ in 600..900 {
        resumed.step().unwrap();
    }
    let (a, b) = (whole.state(), resumed.state());
    assert_eq!(a.x, b.x);
    assert_eq!(a.y, b.y);
    assert_eq!(a.tension, b.tension);
    assert_eq!(a.t, b.t);
    assert_eq!(a.krylov_iterations, b.krylov_iterations);
    // The resume's one extra LU is the anchor's rebuild, not counted as a solve.
    assert_eq!(a.direct_solves, b.direct_solves);
}
