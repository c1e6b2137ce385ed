//! Numbers pinned against published values and against this solver's own convergence studies,
//! each with the source of its number and the reason for its tolerance. Release mode; every
//! test here runs in about a second or less on the project's 2-core machine (measured runtimes
//! in each test's comment). `cargo test --release -p vesphase-solver --test published --
//! --ignored --nocapture` reruns the convergence ladders the tolerances come from.

use vesphase_solver::{Sample, Status};

mod common;

/// Runs a scene to completion and returns every sample.
fn run(json: &str) -> Vec<Sample> {
    let (outcome, rows, _) = common::run_json(json);
    assert_eq!(outcome.status, Status::Completed, "{outcome:?}");
    rows
}

// ---------------------------------------------------------------------------------------------
// Shear inclination at ν = 0.66 against Quaife & Biros's low-resolution study.
//
// Source: B. Quaife, G. Biros, "Low resolution simulations of 2D vesicle suspensions" (draft,
// bioflume/ves2d, docs/papers/lowResolution/), figure f:exactInclineAngle ("The inclination
// angle of a single vesicle in a shear flow using N = 64 points and an adaptive time step size
// with a tolerance of 1e-4"), its data in figs/inclineAngles.tikz: β = 3.677e-1 at viscosity
// contrast 1, 1.681e-1 at 3, 3.853e-2 at 4 (critical contrast ≈ 4.1). The run was stopped
// "when the rate of change of the inclination angle stagnates near 1e-4"; a commented-out
// paragraph of the same results.tex gives 3.6780e-1 for contrast 1 at tolerance 1e-5 on an
// over-refined grid.
//
// Its parameters: the group's ν = 0.66 shear setup (Quaife & Biros, "High-order adaptive time
// stepping for vesicle suspensions with viscosity contrast", Procedia IUTAM 2015, §5, source in
// docs/papers/sdcViscosity/): initial shape (cos θ, 3 sin θ), v∞ = (y, 0), i.e. a 3:1 ellipse,
// ν = 0.66306, R = √3. The bending modulus is not printed; ves2d's shear examples use
// κ = 0.1, which makes Ca = γ̇R³/κ = 10·3√3 = 51.96. This is an inference, and it is
// identified by the numbers: at κ = 0.1 this solver reproduces all three published values to
// their 4 digits (below), at κ = 1 (Ca = 5.196) it gives 0.36299, 0.14359 and a tumbling
// vesicle at contrast 4 (N = 64, Δt = 2·10⁻³, 100 time units). The inclination depends on Ca
// here (λ = 3: 0.1160 at Ca = 1, 0.1525 at 10, 0.1688 at 100, 0.1709 at 1000), so the match
// is not a coincidence of a Ca-independent number.
//
// Our convergence (SBDF2, area/length correction, θ the mean over the last 10 % of the run):
//   λ = 1: N = 32, Δt = 5e-3: 0.367509; N = 48, 5e-3, 30 units: 0.367706;
//          N = 64, 2e-3, 100 units: 0.367712; N = 96, 1e-3, 100 units: 0.367712.
//   λ = 3: 0.167555; 0.168045; 0.168043; 0.168044 (same ladder).
//   λ = 4: the approach is slow next to the critical contrast: N = 48, 5e-3: 0.047668 at 30
//          units, 0.039231 at 60, 0.038387 at 150, 0.038389 at 300; N = 64, 2e-3: 0.038522
//          at 100 units (still moving, ±1.8·10⁻⁵), 0.038485 at 150 (±7·10⁻⁷).
// So N = 48 is within 10⁻⁵ rad of the converged value at λ = 1 and 3, and N = 32 is not
// (2·10⁻⁴, 5·10⁻⁴): the tests run N = 48. At λ = 4, N = 48 is 1.0·10⁻⁴ below N = 64.
//
// Tolerance 2·10⁻⁴ rad: the source's own spread (its tolerance-10⁻⁴ figure gives 0.3677 where
// its tolerance-10⁻⁵ reference gives 0.36780, i.e. 10⁻⁴; its stopping rule leaves β moving at
// ~10⁻⁴) twice, plus its 4-digit rounding (5·10⁻⁵ at λ = 1, 3; 5·10⁻⁶ at λ = 4), plus our
// N = 48 error (≤ 10⁻⁵). Measured differences: 6.2·10⁻⁶ (λ = 1), 5.5·10⁻⁵ (λ = 3).
// At λ = 4 the tolerance is 2.5·10⁻⁴: the same 10⁻⁴ of the source plus our N = 48 error
// there (1.0·10⁻⁴); measured difference 1.4·10⁻⁴ (N = 64: 4.5·10⁻⁵).
// ---------------------------------------------------------------------------------------------

/// Reduced area of the 3:1 ellipse (cos θ, 3 sin θ): 4πA/L², A = 3π.
const NU_3_TO_1: f64 = 0.6630556877959263;
/// Ca = γ̇R³/κ with γ̇ = 1, R = √3 (area 3π), κ = 0.1.
const CA_KAPPA_TENTH: f64 = 51.96152422706632;

/// Mean inclination θ (rad, from the flow direction) over the last tenth of the run, and its
/// largest deviation from that mean there.
fn inclination(lambda: f64, points: usize, dt: f64, duration: f64) -> (f64, f64) {
    let rows = run(&format!(
        r#"{{"flow": {{"kind": "shear"}}, "capillary": {CA_KAPPA_TENTH}, "viscosity_ratio": {lambda},
            "vesicle": {{"reduced_area": {NU_3_TO_1}, "center": [0, 0], "angle_deg": 90}},
            "duration": {duration}, "resolution": {{"points": {points}, "dt": {dt}, "order": 2,
            "area_length_correction": true}}, "output": {{"every": 20}}}}"#
    ));
    let tail: Vec<f64> = rows
        .iter()
        .filter(|r| r.t >= 0.9 * duration)
        .map(|r| r.theta.expect("shear always has a frame"))
        .collect();
    let mean = tail.iter().sum::<f64>() / tail.len() as f64;
    let spread = tail.iter().map(|t| (t - mean).abs()).fold(0.0, f64::max);
    (mean, spread)
}

#[test]
fn shear_inclination_matches_the_low_resolution_study_at_nu_066() {
    // Measured runtime: 0.4 s each for λ = 1 and 3 (30 time units, 6,000 steps).
    for (lambda, published) in [(1.0, 0.3677), (3.0, 0.1681)] {
        let (theta, spread) = inclination(lambda, 48, 5e-3, 30.0);
        eprintln!(
            "λ = {lambda}: θ = {theta:.6} rad (±{spread:.1e}), published {published}, difference {:.1e}",
            theta - published
        );
        // Settled: the spread over the last 3 time units is below the tolerance's tenth
        // (measured 1.5·10⁻⁶ and 1.2·10⁻⁵).
        assert!(spread < 2e-5, "λ = {lambda}: θ not settled, ±{spread:e}");
        assert!(
            (theta - published).abs() < 2e-4,
            "λ = {lambda}: θ = {theta} rad against the published {published}"
        );
    }
}

#[test]
fn shear_inclination_next_to_the_critical_contrast_matches_the_low_resolution_study() {
    // λ = 4, just below the source's critical contrast ≈ 4.1: published β = 3.853·10⁻². The
    // approach to the steady angle is slow here (N = 48: 0.0477 at 30 time units, 0.0392 at
    // 60, 0.03839 at 150 and 300), so the run is 150 time units; measured runtime 1.9 s.
    let (theta, spread) = inclination(4.0, 48, 5e-3, 150.0);
    eprintln!("λ = 4: θ = {theta:.6} rad (±{spread:.1e}), published 0.03853");
    // It tank-treads (θ bounded and positive) and has settled to well within the tolerance.
    assert!(spread < 5e-5, "θ not settled, ±{spread:e}");
    assert!(
        (theta - 0.03853).abs() < 2.5e-4,
        "θ = {theta} rad against the published 0.03853"
    );
}

// ---------------------------------------------------------------------------------------------
// Tumbling half-period at the paper's Fig. 5, λ = 5 (shear, ν = 0.6, Ca = 2).
//
// The paper (Fig. 5 and its appendix) shows only that λ = 5 tumbles; it gives no period, and no
// independent code's value is at hand. The number is therefore this solver's converged value,
// and the tolerance is its convergence study (SBDF2 with area/length correction, start at 45°,
// half-turns timed by linear interpolation of θ_unwrapped through multiples of π, the mean
// of the 3 half-turns after the first crossing, output at every step):
//   N = 32, Δt = 5e-3: 17.73206;  N = 48, 5e-3: 17.73936;  N = 48, 2.5e-3: 17.73925;
//   N = 64, 2e-3: 17.73930;  N = 96, 1e-3: 17.73928.
// docs/validation.md's shear sweep (N = 48) reports 17.7 to its 3 digits.
// Tolerance 2·10⁻³ around the N = 96 reference 17.7393: the N = 48 run is 8·10⁻⁵ from it
// (a 25-fold margin for other platforms' rounding), and the N = 32 error (7.2·10⁻³) is 3.6×
// the tolerance, so a resolution regression of that size fails.
// ---------------------------------------------------------------------------------------------

/// Times at which θ_unwrapped passes through a multiple of π (main axis along the flow),
/// linearly interpolated between samples.
fn half_turn_times(rows: &[Sample]) -> Vec<f64> {
    let pi = std::f64::consts::PI;
    let mut times = Vec::new();
    for w in rows.windows(2) {
        let (Some(a), Some(b)) = (w[0].theta_unwrapped, w[1].theta_unwrapped) else {
            continue;
        };
        let (ka, kb) = ((a / pi).floor(), (b / pi).floor());
        if ka != kb {
            // θ decreases in this shear (clockwise rotation); the crossed multiple is the
            // larger floor.
            let level = ka.max(kb) * pi;
            let f = (level - a) / (b - a);
            times.push(w[0].t + f * (w[1].t - w[0].t));
        }
    }
    times
}

/// Mean half-period over the half-turns after the first crossing, and the number of them.
fn fig5_half_period(points: usize, dt: f64) -> (f64, usize) {
    let rows = run(&format!(
        r#"{{"flow": {{"kind": "shear"}}, "capillary": 2, "viscosity_ratio": 5,
            "vesicle": {{"reduced_area": 0.6, "center": [0, 0], "angle_deg": 45}},
            "duration": 62, "resolution": {{"points": {points}, "dt": {dt}, "order": 2,
            "area_length_correction": true}}, "output": {{"every": 1}}}}"#
    ));
    let times = half_turn_times(&rows);
    let periods: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    (
        periods.iter().sum::<f64>() / periods.len().max(1) as f64,
        periods.len(),
    )
}

#[test]
fn fig5_lambda5_tumbling_half_period_is_its_converged_value() {
    // Measured runtime 0.9 s (N = 48, 12,400 steps).
    let (half, count) = fig5_half_period(48, 5e-3);
    eprintln!("Fig. 5, λ = 5: half-period {half:.4} over {count} half-turns");
    assert_eq!(count, 3, "three full half-turns in 62 time units");
    assert!((half - 17.7393).abs() < 2e-3, "half-period {half}");
}

/// The convergence ladders the tolerances above come from (`--ignored --nocapture`; about
/// 2 minutes on one core).
#[test]
#[ignore]
fn convergence_ladders() {
    for lambda in [1.0, 3.0, 4.0] {
        for (n, dt, duration) in [
            (32, 5e-3, 30.0),
            (48, 5e-3, 30.0),
            (48, 5e-3, 150.0),
            (64, 2e-3, 100.0),
            (64, 2e-3, 150.0),
            (96, 1e-3, 100.0),
        ] {
            let (theta, spread) = inclination(lambda, n, dt, duration);
            eprintln!(
                "inclination λ = {lambda}, N = {n}, Δt = {dt:e}, {duration} units: {theta:.6} (±{spread:.1e})"
            );
        }
    }
    for (n, dt) in [(32, 5e-3), (48, 5e-3), (48, 2.5e-3), (64, 2e-3), (96, 1e-3)] {
        let (half, count) = fig5_half_period(n, dt);
        eprintln!("Fig. 5 λ = 5, N = {n}, Δt = {dt:e}: half-period {half:.5} ({count} half-turns)");
    }
}
