//! Stability at the edges of the parameter space: the corners
//! Ca ∈ {10⁻², 80} × λ ∈ {1, 100} × ν ∈ {0.6, 0.95}, in shear and in Taylor–Green, at the
//! `balanced` preset, each for 10 time units. Release mode.

use vesphase_solver::{ObserverError, Sample, Scene, Simulation, State, Status};

struct Corner {
    flow: &'static str,
    ca: f64,
    lambda: f64,
    nu: f64,
}

fn scene_of(c: &Corner, resolution: &str) -> Scene {
    let (flow, center) = match c.flow {
        "shear" => (r#"{"kind": "shear"}"#, "[0, 0]"),
        // A quarter cell from the vortex centre, the phase diagram's start.
        _ => (
            r#"{"kind": "taylor_green", "vortex_size": 18}"#,
            "[4.5, 9.0]",
        ),
    };
    Scene::from_json(&format!(
        r#"{{"flow": {flow}, "capillary": {}, "viscosity_ratio": {},
            "vesicle": {{"reduced_area": {}, "center": {center}, "angle_deg": 90}},
            "duration": 10, "resolution": {resolution}, "output": {{"every": 50}}}}"#,
        c.ca, c.lambda, c.nu
    ))
    .unwrap_or_else(|e| panic!("{e}"))
}

/// Runs; returns the status, the largest area and length error, steps and rejections.
fn run(scene: &Scene) -> (Status, f64, f64, u64, u64) {
    let mut sim = Simulation::new(scene).unwrap();
    let mut finite = true;
    let outcome = sim.run(
        &mut |s: &Sample, _: &State| -> Result<bool, ObserverError> {
            finite &= s.cx.is_finite() && s.cy.is_finite() && s.area_error.is_finite();
            Ok(true)
        },
    );
    assert!(finite, "a sample was not finite");
    let st = sim.state();
    (
        outcome.status,
        st.max_area_error,
        st.max_length_error,
        st.step,
        st.rejected_steps,
    )
}

/// Every corner at `balanced`, N = 48. The hardest, Taylor–Green Ca = 80, λ = 100, ν = 0.6,
/// needs the curvature density and the filter (`redistribute` module docs; docs/corner.md
/// shows it failing with equal arclength).
#[test]
fn every_corner_of_the_parameter_space_runs_at_the_balanced_preset() {
    let mut failures = Vec::new();
    for flow in ["shear", "taylor_green"] {
        for ca in [0.01, 80.0] {
            for lambda in [1.0, 100.0] {
                for nu in [0.6, 0.95] {
                    let c = Corner {
                        flow,
                        ca,
                        lambda,
                        nu,
                    };
                    let resolution = r#"{"preset": "balanced"}"#;
                    let (status, area, length, steps, rejected) = run(&scene_of(&c, resolution));
                    eprintln!(
                        "{flow:>12} Ca {ca:>5} λ {lambda:>5} ν {nu:.2}: {status:?}, {steps} steps \
                         ({rejected} rejected), area error {area:.1e}, length error {length:.1e}"
                    );
                    // The classifier trusts samples up to a 1 % area error; the correction
                    // keeps resolved runs near 1e-12.
                    if status != Status::Completed || area > 1e-2 || length > 1e-2 {
                        failures.push(format!("{flow} Ca {ca} λ {lambda} ν {nu}: {status:?}"));
                    }
                }
            }
        }
    }
    assert!(failures.is_empty(), "failed corners: {failures:?}");
}

/// A nearly rigid membrane (Ca = 10⁻²): the bending time scale is 100 × shorter than the
/// flow's, and an explicit treatment of bending would need Δt ≲ h³ (κ-units) ≈ 8·10⁻³ κ-units
/// = 8·10⁻⁵ flow units at N = 48 (h = L/N ≈ 0.2 R). The semi-implicit step runs stably at 600
/// times that, a fixed Δt = 0.05, with bounded (if poor: a few %) area and length errors; the
/// adaptive `balanced` run shrinks its step only through the start transient (the start
/// ellipse relaxing) and then runs at its largest step with errors below 10⁻⁶: the step is
/// limited by accuracy, not by stability. (Not shown: an explicit-bending step diverging; the
/// solver has none.)
#[test]
fn stiff_membrane_is_stable_far_beyond_the_explicit_bending_limit() {
    for lambda in [1.0, 100.0] {
        let c = Corner {
            flow: "shear",
            ca: 0.01,
            lambda,
            nu: 0.6,
        };
        let (status, area, length, steps, _) = run(&scene_of(
            &c,
            r#"{"points": 48, "dt": 0.05, "order": 2, "area_length_correction": true}"#,
        ));
        eprintln!(
            "Ca 0.01 λ {lambda}: fixed Δt = 0.05: {status:?} after {steps} steps, area error {area:.1e}, length error {length:.1e}"
        );
        assert_eq!(status, Status::Completed);
        assert!(
            area < 5e-2 && length < 5e-2,
            "area {area:e}, length {length:e}"
        );
        let (status, area, length, steps, rejected) =
            run(&scene_of(&c, r#"{"preset": "balanced"}"#));
        let at_largest = 10.0 / vesphase_solver::Preset::Balanced.resolution().dt;
        eprintln!(
            "Ca 0.01 λ {lambda}: balanced: {status:?} after {steps} steps ({rejected} rejected; {at_largest} at the largest step), area error {area:.1e}, length error {length:.1e}"
        );
        assert_eq!(status, Status::Completed);
        assert!(
            area < 1e-6 && length < 1e-6,
            "area {area:e}, length {length:e}"
        );
        // The start transient's extra steps: measured 160 of 2,000 at λ = 1 with Δt ≤ 5e-3.
        assert!((steps as f64) < 1.1 * at_largest, "{steps} steps");
    }
}
