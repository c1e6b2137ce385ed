//! Issue #12: the Taylor–Green corner Ca = 80 at N = 48 (ℓ = 18, ν = 0.6, start (4.5, 9) at 90°,
//! SBDF2, area/length correction and redistribution on, fixed Δt = 10⁻³). Redistributing to
//! equal arclength made it fail at t = 3.49 with a 19 % length error (the resampled tips are not
//! resolved by 48 nodes: `redistribute` module docs); redistributing to the curvature density
//! it completes. Release mode.

use vesphase_solver::redistribute::Density;
use vesphase_solver::{Scene, Simulation, Status};

fn corner(lambda: f64, density: Density, filter: bool) -> Scene {
    let d = match density {
        Density::Arclength => "arclength",
        Density::Curvature => "curvature",
    };
    Scene::from_json(&format!(
        r#"{{"flow": {{"kind": "taylor_green", "vortex_size": 18}}, "capillary": 80,
            "viscosity_ratio": {lambda},
            "vesicle": {{"reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90}},
            "duration": 10, "resolution": {{"points": 48, "dt": 0.001, "order": 2,
            "area_length_correction": true, "redistribute": true,
            "redistribute_density": "{d}", "redistribute_filter": {filter}}}, "output": {{"every": 1000}}}}"#
    ))
    .unwrap()
}

/// Runs to the end; returns status, final time, the largest area and length errors (each
/// measured after the step's correction, i.e. what the run carries) and redistributions.
fn run(scene: &Scene) -> (Status, f64, f64, f64, u64) {
    let mut sim = Simulation::new(scene).unwrap();
    let t0 = std::time::Instant::now();
    let out = sim.run(&mut |_: &vesphase_solver::Sample, _: &vesphase_solver::State| Ok(true));
    let st = sim.state();
    eprintln!(
        "λ = {}: {:?} at t = {:.3}, max area/length error {:.1e}/{:.1e}, {} redistributions, {:.1} s",
        scene.viscosity_ratio,
        out.status,
        out.t,
        st.max_area_error,
        st.max_length_error,
        st.redistributions,
        t0.elapsed().as_secs_f64()
    );
    (
        out.status,
        out.t,
        st.max_area_error,
        st.max_length_error,
        st.redistributions,
    )
}

#[test]
fn ca80_corner_at_n48_completes_with_the_default_redistribution() {
    // λ = 1 (tank-treading: the redistribution fires every half turn), 3.73 and 26.8 (the
    // sweep's failing column and the issue's scene), 100 (the extremes test's hard corner).
    for lambda in [1.0, 3.73, 26.8, 100.0] {
        let (status, t, area, length, redistributions) =
            run(&corner(lambda, Density::Curvature, true));
        assert_eq!(status, Status::Completed, "λ = {lambda} stopped at t = {t}");
        // Measured: area and length errors ≤ 1.1e-12 at every λ (round-off after the
        // correction); the bound leaves room for other platforms' rounding and is 10⁸ below
        // the 5 % failure bound.
        assert!(
            area < 1e-10 && length < 1e-10,
            "λ = {lambda}: {area:e} / {length:e}"
        );
        // Measured: 11, 5, 1 and 0 redistributions: the test exercises them.
        if lambda < 30.0 {
            assert!(redistributions >= 1, "λ = {lambda}");
        }
    }
}

#[test]
fn the_two_halves_of_the_fix_are_each_needed() {
    // Equal arclength without the filter (the code before issue #12): the issue's failure,
    // measured t = 3.427 (area error 6.4; 3.491 and a 19 % length error when the correction ran
    // before the redistribution).
    let (status, t, _, _, _) = run(&corner(26.8, Density::Arclength, false));
    assert!(matches!(status, Status::Failed(_)), "{status:?}");
    assert!(t > 3.0 && t < 4.0, "failed at t = {t}");
    // The curvature density without the filter: λ = 1 completes, but the folds of 14
    // resamplings make the correction refuse and the length drifts (measured 2.5 %).
    let (status, _, _, length, _) = run(&corner(1.0, Density::Curvature, false));
    assert!(
        length > 1e-3 || matches!(status, Status::Failed(_)),
        "{status:?}, length error {length:e}"
    );
}
