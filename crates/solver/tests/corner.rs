//! Issue #12: the Taylor–Green corner Ca = 80 at N = 48 (ℓ = 18, ν = 0.6, start (4.5, 9) at 90°,
//! SBDF2, area/length correction and redistribution on, fixed Δt = 10⁻³). Redistributing to
//! equal arclength made it fail at t = 3.49 with a 19 % length error (the resampled tips are not
//! resolved by 48 nodes: `redistribute` module docs); redistributing to the curvature density
//! it completes. Release mode.

use vesphase_solver::curve::redistribute::Density;
use vesphase_solver::{Scene, Simulation, Status};

/// The corner scene; `shape_filter` off gives the behaviour these fixes were measured in
/// (before the per-step filter, `corner_fold_*` below).
fn corner(lambda: f64, density: Density, filter: bool, shape_filter: bool) -> Scene {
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
            "redistribute_density": "{d}", "redistribute_filter": {filter},
            "shape_filter": {shape_filter}}}, "output": {{"every": 1000}}}}"#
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
            run(&corner(lambda, Density::Curvature, true, true));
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
    // Equal arclength without the filter fails (docs/corner.md has its failure time): the
    // curvature density and the filter are what carry the corner through.
    let (status, t, _, _, _) = run(&corner(26.8, Density::Arclength, false, false));
    assert!(matches!(status, Status::Failed(_)), "{status:?} at t = {t}");
    // The curvature density without the filter, at λ = 1: before the redistribution guard its
    // 14 resamplings left folds the correction refused, and the length drifted 2.5 %. The guard
    // (a resampling the correction cannot restore is not taken) keeps it at round-off, at the
    // price of fewer resamplings (measured 5, against 11 with the filter), so the filter is what
    // keeps the nodes where the density wants them.
    let (status, _, _, length, unfiltered) = run(&corner(1.0, Density::Curvature, false, false));
    assert_eq!(status, Status::Completed);
    assert!(length < 1e-10, "length error {length:e}");
    let (_, _, _, _, filtered) = run(&corner(1.0, Density::Curvature, true, false));
    assert!(
        unfiltered < filtered,
        "{unfiltered} against {filtered} redistributions"
    );
}

/// The sweep's point Ca = 80, λ = 7.2 at `balanced` (N = 48, adaptive), run until t = `until`
/// (the duration stays the sweep's 500, on which the step controller's budget depends).
fn fold(shape_filter: bool, until: f64) -> (Status, f64, u64) {
    let scene = Scene::from_json(&format!(
        r#"{{"flow": {{"kind": "taylor_green", "vortex_size": 18}}, "capillary": 80,
            "viscosity_ratio": 7.196856730011521,
            "vesicle": {{"reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90}},
            "duration": 500, "resolution": {{"preset": "balanced", "shape_filter": {shape_filter}}},
            "output": {{"every": 100}}}}"#
    ))
    .unwrap();
    let mut sim = Simulation::new(&scene).unwrap();
    let out =
        sim.run(&mut |s: &vesphase_solver::Sample, _: &vesphase_solver::State| Ok(s.t < until));
    eprintln!(
        "shape filter {shape_filter}: {:?} at t = {:.3}, {} corrections refused",
        out.status,
        out.t,
        sim.state().corrections_refused
    );
    (out.status, out.t, sim.state().corrections_refused)
}

#[test]
fn corner_fold_runs_past_its_zig_zag_with_the_shape_filter() {
    // Without the per-step filter the folding membrane grows an odd–even zig-zag and the run
    // fails before t = 30 (docs/corner.md has when and how).
    let (status, t, _) = fold(false, 30.0);
    assert!(matches!(status, Status::Failed(_)), "{status:?} at t = {t}");
    // With it the same point runs on (it completes its 500 time units: docs/corner.md, "The shape
    // filter"); 30 time units are three times past the failure, with no correction refused.
    let (status, t, refused) = fold(true, 30.0);
    assert!(
        matches!(status, Status::Stopped(_)),
        "{status:?} at t = {t}"
    );
    assert!(t >= 30.0, "stopped at t = {t}");
    assert_eq!(refused, 0);
}
