//! Physical validation of the solver against results that hold exactly (translation, rigid
//! rotation of a circle), against its own refinement (temporal order, resolution-independent
//! tank-treading angle), and against the energetics of relaxation. Release mode: these run the
//! real time stepper for thousands of steps.

use vesphase_solver::curve::geometry::Geometry;
use vesphase_solver::curve::shape;
use vesphase_solver::curve::spectral::Spectral;
use vesphase_solver::stepping::stepper::Stepper;
use vesphase_solver::{ObserverError, Sample, Scene, Simulation, State, Status};

fn scene(json: &str) -> Scene {
    Scene::from_json(json).unwrap_or_else(|e| panic!("{e}"))
}

/// Runs a scene and returns every sample and the final state.
fn run(scene: &Scene) -> (Vec<Sample>, State) {
    let mut sim = Simulation::new(scene).unwrap();
    let mut rows = Vec::new();
    let outcome = sim.run(
        &mut |s: &Sample, _: &State| -> Result<bool, ObserverError> {
            rows.push(s.clone());
            Ok(true)
        },
    );
    assert_eq!(outcome.status, Status::Completed, "{outcome:?}");
    (rows, sim.state().clone())
}

#[test]
fn uniform_flow_translates_the_vesicle_for_any_viscosity_contrast() {
    // The step is linear in v∞: adding a uniform U to v∞ must shift X^{n+1} by exactly U Δt and
    // leave the tension unchanged, because P[const] = const (D[const] = −const/2) and B, Div
    // annihilate constants.
    let n = 48;
    let g = shape::ellipse_geometry(0.6, (1.0, 2.0), 0.4, n);
    let hist: Vec<f64> = g.x.iter().chain(&g.y).copied().collect();
    let (u, dt) = ((0.7, -1.3), 1e-2);
    for lambda in [1.0, 0.2, 4.0, 100.0] {
        let mut st = Stepper::new(n, lambda);
        let still = st.solve(&g, &hist, &vec![0.0; 2 * n], 1.0 / dt);
        let uniform: Vec<f64> = (0..2 * n).map(|i| if i < n { u.0 } else { u.1 }).collect();
        let moving = st.solve(&g, &hist, &uniform, 1.0 / dt);
        for j in 0..n {
            let (dx, dy) = (
                moving.position[j] - still.position[j],
                moving.position[n + j] - still.position[n + j],
            );
            let tol = 1e-12 * (1.0 + lambda);
            assert!(
                (dx - u.0 * dt).abs() < tol && (dy - u.1 * dt).abs() < tol,
                "λ = {lambda}, node {j}: ({dx}, {dy})"
            );
            assert!(
                (moving.tension[j] - still.tension[j]).abs() < 1e-7,
                "λ = {lambda}: tension changed"
            );
        }
    }
}

/// Final rotation rate of the marker and radial spread of a circle after `duration` in shear.
fn circle_in_shear(lambda: f64, dt: f64) -> (f64, f64) {
    let s = scene(&format!(
        r#"{{"flow": {{"kind": "shear"}}, "capillary": 1.0, "viscosity_ratio": {lambda},
            "vesicle": {{"reduced_area": 1.0, "center": [0.0, 0.0]}},
            "duration": 2, "resolution": {{"points": 32, "dt": {dt}}}, "output": {{"every": 100000}}}}"#
    ));
    let (rows, state) = run(&s);
    let last = rows.last().unwrap();
    let rate = (last.alpha_unwrapped.unwrap() - rows[0].alpha_unwrapped.unwrap()) / last.t;
    let g = Geometry::new(&state.x, &state.y, &Spectral::new(32));
    let (cx, cy) = g.centroid();
    let radii: Vec<f64> = (0..32)
        .map(|j| (state.x[j] - cx).hypot(state.y[j] - cy))
        .collect();
    let mean = radii.iter().sum::<f64>() / 32.0;
    (
        rate,
        radii.iter().map(|r| (r - mean).abs()).fold(0.0, f64::max) / mean,
    )
}

#[test]
fn circle_in_shear_rotates_rigidly_at_half_the_shear_rate_in_the_limit() {
    // A circle cannot deform at fixed area and length, so it rotates at −γ̇/2. The linearised
    // constraint of the semi-implicit step (X^n_s · X^{n+1}_s = 1) does not see that: at an exact
    // circle the tension cannot cancel the straining part of v∞ and the first step deforms the
    // circle in Fourier mode 2. The identity therefore holds in the limit Δt → 0, not per step:
    // measured (order 1, N = 32, 2 time units) the rate error and the radial spread fall
    // ~8× and ~3× per 4× smaller Δt. This test pins both the limit and the rate of approach.
    for lambda in [1.0, 5.0, 50.0] {
        let (rate_coarse, spread_coarse) = circle_in_shear(lambda, 1e-3);
        let (rate_fine, spread_fine) = circle_in_shear(lambda, 2.5e-4);
        eprintln!(
            "λ = {lambda}: rate {rate_coarse:.8} -> {rate_fine:.8}, radial spread {spread_coarse:.2e} -> {spread_fine:.2e}"
        );
        let (e_coarse, e_fine) = ((rate_coarse + 0.5).abs(), (rate_fine + 0.5).abs());
        assert!(e_fine < 1e-4, "λ = {lambda}: rate {rate_fine}");
        assert!(
            e_fine < e_coarse / 3.0,
            "λ = {lambda}: rate error {e_coarse:e} -> {e_fine:e}"
        );
        assert!(
            spread_fine < 1e-3 && spread_fine < spread_coarse / 2.0,
            "λ = {lambda}: spread {spread_coarse:e} -> {spread_fine:e}"
        );
    }
}

/// Relaxation of a 3:1 ellipse in quiescent fluid for 3 time units at N = 64: bending energy
/// after every sample, and the last sample.
fn relax(dt: f64, order: u8, correction: bool) -> (Vec<f64>, Sample) {
    let g3 = {
        let n = 256;
        let t = vesphase_solver::curve::spectral::nodes(n);
        let x: Vec<f64> = t.iter().map(|&t| 3.0 * t.cos()).collect();
        let y: Vec<f64> = t.iter().map(|&t| t.sin()).collect();
        Geometry::new(&x, &y, &Spectral::new(n))
    };
    let nu = g3.reduced_area();
    let s = scene(&format!(
        r#"{{"flow": {{"kind": "quiescent"}}, "vesicle": {{"reduced_area": {nu}, "center": [0.0, 0.0], "angle_deg": 30}},
            "duration": 3, "resolution": {{"points": 64, "dt": {dt}, "order": {order}, "area_length_correction": {correction}}},
            "output": {{"every": {every}}}}}"#,
        every = (0.02 / dt).round() as usize
    ));
    let mut sim = Simulation::new(&s).unwrap();
    let sp = Spectral::new(64);
    let mut energies = Vec::new();
    let mut last = None;
    let outcome = sim.run(
        &mut |s: &Sample, st: &State| -> Result<bool, ObserverError> {
            energies.push(Geometry::new(&st.x, &st.y, &sp).bending_energy());
            last = Some(s.clone());
            Ok(true)
        },
    );
    assert_eq!(outcome.status, Status::Completed);
    (energies, last.unwrap())
}

#[test]
fn relaxing_ellipse_loses_bending_energy_monotonically_and_settles() {
    for (dt, order, correction, bound) in [(1e-4, 2, false, 1e-6), (1e-3, 1, true, 1e-12)] {
        let (energies, last) = relax(dt, order, correction);
        let m = energies.len();
        let increases = energies
            .windows(2)
            .filter(|w| w[1] > w[0] * (1.0 + 1e-12))
            .count();
        let tail_change = (energies[m - 2] - energies[m - 1]).abs() / energies[m - 1];
        eprintln!(
            "relaxation dt {dt:e} order {order} correction {correction}: E {:.6} -> {:.6}, area error {:.2e}, length error {:.2e}, last relative change {tail_change:.2e}",
            energies[0],
            energies[m - 1],
            last.area_error,
            last.length_error
        );
        assert_eq!(increases, 0, "bending energy rose {increases} times");
        assert!(energies[m - 1] < 0.8 * energies[0]);
        assert!(
            last.area_error < bound && last.length_error < bound,
            "{last:?}"
        );
        assert!(tail_change < 1e-6, "not settled: {tail_change:e}");
    }
}

/// Final nodes of a sheared ν = 0.6 vesicle after 1 time unit at N = 32.
fn sheared_shape(dt: f64, order: u8, shape_filter: bool) -> Vec<f64> {
    let s = scene(&format!(
        r#"{{"flow": {{"kind": "shear"}}, "capillary": 2.0, "vesicle": {{"reduced_area": 0.6, "center": [0.0, 0.0], "angle_deg": 60}},
            "duration": 1, "resolution": {{"points": 32, "dt": {dt}, "order": {order}, "redistribute": false,
            "shape_filter": {shape_filter}}}, "output": {{"every": 100000}}}}"#
    ));
    let (_, state) = run(&s);
    state.x.iter().chain(&state.y).copied().collect()
}

/// Observed orders log2(e(Δt)/e(Δt/2)) of the self-convergence errors
/// e(Δt) = max|X_Δt − X_{Δt/2}| over Δt = 10⁻³ … 1.25·10⁻⁴.
fn observed_orders(order: u8, shape_filter: bool) -> (f64, f64) {
    let dts = [1e-3, 5e-4, 2.5e-4, 1.25e-4];
    let shapes: Vec<Vec<f64>> = dts
        .iter()
        .map(|&dt| sheared_shape(dt, order, shape_filter))
        .collect();
    let diff = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(p, q)| (p - q).abs())
            .fold(0.0, f64::max)
    };
    let e1 = diff(&shapes[0], &shapes[1]);
    let e2 = diff(&shapes[1], &shapes[2]);
    let e3 = diff(&shapes[2], &shapes[3]);
    let (p1, p2) = ((e1 / e2).log2(), (e2 / e3).log2());
    eprintln!(
        "order {order}, shape filter {shape_filter}: self-convergence errors {e1:.3e} {e2:.3e} {e3:.3e}, observed orders {p1:.3} {p2:.3}"
    );
    (p1, p2)
}

#[test]
fn observed_temporal_orders_are_one_and_two() {
    // Self-convergence of the time steppers alone. Redistribution is off: it is triggered by
    // a threshold, at different steps for each Δt. So is the shape filter, a split step that
    // is first order in the modes it damps (tested below).
    for (order, expected) in [(1u8, 1.0), (2u8, 2.0)] {
        let (p1, p2) = observed_orders(order, false);
        // Measured: order 1 gives 0.99, 0.99; order 2 gives 1.66, 1.81, still rising towards 2
        // (the first step is first order and the early shape transient is stiff).
        let tolerance = if order == 1 { 0.05 } else { 0.25 };
        assert!(
            (p2 - expected).abs() < tolerance,
            "order {order}: observed {p1}, {p2}"
        );
        assert!(
            order == 1 || p2 > p1,
            "order 2 is not approaching its asymptote: {p1}, {p2}"
        );
    }
}

#[test]
fn the_shape_filter_keeps_sbdf2_converging_faster_than_first_order() {
    // The filter is scaled with Δt (`filter::smooth`), so the run converges as Δt → 0. Its
    // split step is first order in the damped modes, which at N = 32 hold part of the shape:
    // measured 1.63, 1.73 (against 1.66, 1.81 without it). A filter of fixed strength per step
    // does not converge at all (measured 0.41, 0.11).
    let (p1, p2) = observed_orders(2, true);
    assert!(p2 > 1.5 && p2 > p1, "observed {p1}, {p2}");
}

/// Mean inclination θ (degrees) over the last third of a 30-unit shear run, its spread there,
/// and the total winding of α.
fn tank_treading(points: usize, dt: f64) -> (f64, f64, f64) {
    let s = scene(&format!(
        r#"{{"flow": {{"kind": "shear"}}, "capillary": 2.0, "viscosity_ratio": 1.0,
            "vesicle": {{"reduced_area": 0.6, "center": [0.0, 0.0], "angle_deg": 45}},
            "duration": 30, "resolution": {{"points": {points}, "dt": {dt}, "order": 2}}, "output": {{"every": {every}}}}}"#,
        every = (0.1 / dt).round() as usize
    ));
    let (rows, _) = run(&s);
    let tail: Vec<f64> = rows
        .iter()
        .filter(|r| r.t >= 20.0)
        .map(|r| r.theta.unwrap().to_degrees())
        .collect();
    let mean = tail.iter().sum::<f64>() / tail.len() as f64;
    let spread = tail.iter().map(|t| (t - mean).abs()).fold(0.0, f64::max);
    let winding = rows.last().unwrap().alpha_unwrapped.unwrap() - rows[0].alpha_unwrapped.unwrap();
    (mean, spread, winding)
}

#[test]
fn shear_tank_treading_angle_is_resolution_independent() {
    let (coarse, spread_c, wind_c) = tank_treading(48, 2e-3);
    let (fine, spread_f, wind_f) = tank_treading(64, 1e-3);
    eprintln!(
        "tank-treading inclination: N = 48, Δt = 2e-3: {coarse:.4}° (±{spread_c:.1e}); N = 64, Δt = 1e-3: {fine:.4}° (±{spread_f:.1e}); α winds {wind_c:.2} / {wind_f:.2} rad"
    );
    // Measured 18.5727° (N = 48, Δt = 2·10⁻³) and 18.5745° (N = 64, Δt = 10⁻³): 1.8·10⁻³°
    // apart. The value is this solver's own (ν = 0.6, Ca = 2 has no published 4-digit angle; the
    // published ν = 0.66 angles are pinned in `published.rs`). Tolerance 0.01° around the
    // N = 64 value: the N = 48 difference with a margin of 5×.
    assert!((coarse - fine).abs() < 0.01, "{coarse}° vs {fine}°");
    assert!((fine - 18.5745).abs() < 0.01, "inclination {fine}°");
    assert!(spread_f < 0.05, "θ has not settled: ±{spread_f}°");
    // α winds clockwise, more than a full turn in 30 time units, alike at both resolutions.
    assert!(
        wind_f < -2.0 * std::f64::consts::PI && (wind_f - wind_c).abs() < 0.01,
        "{wind_c} vs {wind_f}"
    );
}

/// Steps, rejected steps and the final max(area error, length error) of a run.
fn error_and_steps(json: &str) -> (u64, u64, f64) {
    let s = scene(json);
    let (rows, state) = run(&s);
    let last = rows.last().unwrap();
    assert!((last.t - s.duration).abs() < 1e-12, "ended at {}", last.t);
    (
        state.step,
        state.rejected_steps,
        last.area_error.max(last.length_error),
    )
}

#[test]
fn adaptive_stepping_meets_its_tolerance_with_fewer_steps_than_a_fixed_step() {
    // Relaxation of a ν = 0.6 ellipse (3 time units, N = 64) and tank-treading in shear
    // (Ca = 2, 30 time units, N = 48); SBDF2 without the area/length correction, so the
    // errors are the scheme's own.
    let relax = |res: &str| {
        format!(
            r#"{{"flow": {{"kind": "quiescent"}}, "vesicle": {{"reduced_area": 0.6, "center": [0, 0], "angle_deg": 30}},
                "duration": 3, "resolution": {{"points": 64, "order": 2, {res}}}, "output": {{"every": 10}}}}"#
        )
    };
    let shear = |res: &str| {
        format!(
            r#"{{"flow": {{"kind": "shear"}}, "capillary": 2, "vesicle": {{"reduced_area": 0.6, "center": [0, 0], "angle_deg": 45}},
                "duration": 30, "resolution": {{"points": 48, "order": 2, {res}}}, "output": {{"every": 10}}}}"#
        )
    };
    let cases = [
        (
            "relaxation",
            relax(r#""tolerance": 1e-4, "dt": 0.05"#),
            relax(r#""dt": 1e-3"#),
            1e-4,
        ),
        (
            "shear",
            shear(r#""tolerance": 1e-5, "dt": 0.05"#),
            shear(r#""dt": 1e-3"#),
            1e-5,
        ),
    ];
    for (name, adaptive, fixed, tol) in cases {
        let (steps_a, rejected, err_a) = error_and_steps(&adaptive);
        let (steps_f, _, err_f) = error_and_steps(&fixed);
        eprintln!(
            "{name}: tolerance {tol:e}: {steps_a} steps ({rejected} rejected), error {err_a:.2e}; \
             fixed Δt = 1e-3: {steps_f} steps, error {err_f:.2e}"
        );
        // Measured: relaxation 142 steps (5 rejected), 1.6e-5 against 3000 steps, 7.0e-5;
        // shear 2478 steps (8 rejected), 8.3e-6 against 30000 steps, 2.8e-5. "Within a small
        // factor": each step is held to its share of the tolerance, and the steps the
        // controller cannot control (round-off floor, stiff start; see `adaptive`) may add.
        assert!(
            err_a <= 2.0 * tol,
            "{name}: error {err_a:e} above twice the tolerance {tol:e}"
        );
        assert!(
            err_a > 1e-3 * tol,
            "{name}: error {err_a:e}: the step is far too small"
        );
        assert!(err_a <= err_f, "{name}: less accurate than the fixed step");
        assert!(
            5 * steps_a < steps_f,
            "{name}: {steps_a} adaptive steps, {steps_f} fixed"
        );
    }
}
