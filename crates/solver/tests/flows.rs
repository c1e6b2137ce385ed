//! Whole runs in the flows no other test runs — extensional and Poiseuille — with exact or
//! published checks; the self-intersection failure path; a whole run with anti-aliasing.
//! Release mode; each test runs in about a second or less (measured runtimes in the comments).

use vesphase_solver::curve::geometry::Geometry;
use vesphase_solver::curve::spectral::Spectral;
use vesphase_solver::{Outcome, Sample, State, Status};

mod common;

/// Runs a scene; returns the outcome, every sample and the final state.
fn run(json: &str) -> (Outcome, Vec<Sample>, State) {
    common::run_json(json)
}

fn completed(json: &str) -> (Vec<Sample>, State) {
    let (outcome, rows, state) = run(json);
    assert_eq!(outcome.status, Status::Completed, "{outcome:?}");
    (rows, state)
}

/// The failure reason's text, for today's `Status::Failed(String)` and for a reason type
/// that implements `Display` with the same text. `None` when the run did not fail.
fn failure_text(status: &Status) -> Option<String> {
    match status {
        Status::Failed(reason) => Some(reason.to_string()),
        _ => None,
    }
}

/// The one place that knows how a self-intersection failure is worded.
fn is_self_intersection(text: &str) -> bool {
    text.contains("self-intersect")
}

fn extensional(nu: f64, center: (f64, f64), angle_deg: f64, dt: f64) -> String {
    format!(
        r#"{{"flow": {{"kind": "extensional"}}, "capillary": 1,
            "vesicle": {{"reduced_area": {nu}, "center": [{}, {}], "angle_deg": {angle_deg}}},
            "duration": 2, "resolution": {{"points": 32, "dt": {dt}, "order": 2,
            "area_length_correction": true}}, "output": {{"every": 100}}}}"#,
        center.0, center.1
    )
}

/// Extensional flow v∞ = γ̇(x, −y) is linear, v∞(x) = v∞(c) + A(x − c): the uniform part
/// translates the vesicle exactly (`validation.rs`), and the linear part about c deforms a
/// centrally symmetric shape centrally symmetrically, without moving its centroid. So the
/// centroid of an ellipse obeys ċ = A c exactly: c(t) = (x0 e^t, y0 e^{−t}) in the flow's time
/// unit 1/γ̇, whatever the shape does. (The same argument gives ċ = (γ̇ c_y, 0) in shear.)
///
/// The scheme's error in c is then its temporal error alone: measured (ν = 0.8, start (0.5, 2)
/// at 30°, N = 32, SBDF2, t = 2) the x error is 3.1·10⁻⁵, 8·10⁻⁶, 2·10⁻⁶ R at Δt = 2·10⁻³,
/// 10⁻³, 5·10⁻⁴: second order. Runtime 0.1 + 0.05 s.
#[test]
fn extension_moves_the_centroid_exactly_along_its_streamline() {
    let (x0, y0) = (0.5, 2.0);
    let exact = |t: f64| (x0 * t.exp(), y0 * (-t).exp());
    let error = |dt: f64| {
        let (rows, _) = completed(&extensional(0.8, (x0, y0), 30.0, dt));
        rows.iter()
            .map(|r| {
                let (x, y) = exact(r.t);
                (r.cx - x).hypot(r.cy - y)
            })
            .fold(0.0, f64::max)
    };
    let (coarse, fine) = (error(2e-3), error(1e-3));
    eprintln!("extension: centroid error {coarse:.2e} (Δt = 2e-3), {fine:.2e} (Δt = 1e-3)");
    // Second order: the error falls ≥ 3× per halving (measured 3.9×), and at Δt = 10⁻³ it is
    // below 10⁻⁵ R over a stretch of e² = 7.4 (measured 8·10⁻⁶).
    assert!(fine < 1e-5, "centroid error {fine:e} R");
    assert!(
        coarse > 3.0 * fine,
        "{coarse:e} -> {fine:e}: not second order"
    );
}

/// Centred at the origin (the flow's stagnation point) with its axis at 0°, the vesicle and
/// the flow share both mirror symmetries x → −x and y → −y, so the centroid stays at the
/// origin: exactly, to round-off. Measured max |c| over 2 time units: 8·10⁻¹⁵ R (ν = 0.8),
/// 7·10⁻¹⁶ R (ν = 0.95).
///
/// Not asserted: the circle itself (ν = 1). Its centroid drifts by 10⁻⁸ … 7·10⁻⁵ R over the
/// same 2 time units, erratically in N and Δt (N = 32/64, Δt = 2e-3, 1e-3, 5e-4, direct solver,
/// filter off), i.e. round-off amplified by the degenerate inextensibility constraint at an
/// exact circle (docs/validation.md, "Note on the circle"), not a discretisation error with
/// a limit a tolerance could be derived from.
#[test]
fn a_centred_vesicle_stays_at_the_stagnation_point_of_extension() {
    for nu in [0.8, 0.95] {
        let (rows, _) = completed(&extensional(nu, (0.0, 0.0), 0.0, 1e-3));
        let drift = rows.iter().map(|r| r.cx.hypot(r.cy)).fold(0.0, f64::max);
        eprintln!("extension, ν = {nu}, centred: max |c| = {drift:.1e}");
        assert!(
            drift < 1e-12,
            "ν = {nu}: centroid left the origin by {drift:e}"
        );
    }
}

fn poiseuille(y0: f64, points: usize, dt: f64) -> String {
    format!(
        r#"{{"flow": {{"kind": "poiseuille", "half_width": 4}}, "capillary": 10,
            "vesicle": {{"reduced_area": 0.7, "center": [0, {y0}], "angle_deg": 0}},
            "duration": 60, "resolution": {{"points": {points}, "dt": {dt}, "order": 2,
            "area_length_correction": true}}, "output": {{"every": 200}}}}"#
    )
}

/// Unbounded Poiseuille flow U(1 − y²/w², 0), w = 4 R, Ca = 10 (γ̇ = 2U/w), ν = 0.7, λ = 1,
/// started 2 R off the centreline with its axis along the flow.
///
/// Published: a 2D vesicle in unbounded Poiseuille flow migrates to the centreline (Kaoui,
/// Ristow, Cantat, Misbah & Zimmermann, Phys. Rev. E 77, 021903 (2008): the lateral velocity
/// points to the centre at every distance for λ = 1). A qualitative result, so the test pins
/// what it says — |c_y| falls at every sample — and this solver's converged distance covered.
/// Exact: the flow is even in y, so the run started at −y0 is the mirror image of the one at
/// +y0: c_y(t) → −c_y(t), θ → −θ (to round-off; the node order is mirrored).
///
/// Convergence of c_y(60) (start 2): N = 32, Δt = 5e-3: 1.82051; N = 32, 2.5e-3: 1.82049;
/// N = 48, 5e-3: 1.82180; N = 64, 2e-3: 1.82182 (`poiseuille_ladder`). Runtime 0.4 s per run.
#[test]
fn poiseuille_vesicle_migrates_to_the_centreline_and_mirrors_exactly() {
    let (above, _) = completed(&poiseuille(2.0, 32, 5e-3));
    let (below, _) = completed(&poiseuille(-2.0, 32, 5e-3));
    let last = above.last().unwrap();
    eprintln!(
        "Poiseuille: c_y {:.6} -> {:.6} in {} time units, θ = {:.4}",
        above[0].cy,
        last.cy,
        last.t,
        last.theta.unwrap()
    );
    // Towards the centreline at every sample (every 1 time unit), never across it.
    for w in above.windows(2) {
        assert!(
            w[1].cy < w[0].cy && w[1].cy > 0.0,
            "c_y {} -> {} at t = {}",
            w[0].cy,
            w[1].cy,
            w[1].t
        );
    }
    // The distance covered: 0.17949 R in 60 time units at N = 32; converged (N = 64) 0.17818.
    // Tolerance 3·10⁻³ R around the converged value: N = 32's error (1.3·10⁻³ R) with a
    // margin of 2.3×; the migration itself is 60 times the tolerance.
    let covered = 2.0 - last.cy;
    assert!(
        (covered - 0.17818).abs() < 3e-3,
        "covered {covered} R towards the centreline"
    );
    // The mirror run, sample by sample.
    assert_eq!(above.len(), below.len());
    for (a, b) in above.iter().zip(&below) {
        assert!(
            (a.cy + b.cy).abs() < 1e-9 && (a.cx - b.cx).abs() < 1e-9,
            "t = {}: ({}, {}) against ({}, {})",
            a.t,
            a.cx,
            a.cy,
            b.cx,
            b.cy
        );
        assert!(
            (a.theta.unwrap() + b.theta.unwrap()).abs() < 1e-9,
            "t = {}",
            a.t
        );
    }
}

#[test]
#[ignore]
fn poiseuille_ladder() {
    for (n, dt) in [(32, 5e-3), (32, 2.5e-3), (48, 5e-3), (64, 2e-3)] {
        let (rows, _) = completed(&poiseuille(2.0, n, dt));
        eprintln!(
            "Poiseuille N = {n}, Δt = {dt:e}: c_y(60) = {:.6}",
            rows.last().unwrap().cy
        );
    }
}

/// A membrane that crosses itself ends the run as `failed`, with the reason saying so, the
/// failing step's sample delivered last, and the state it failed in kept: a ν = 0.3 vesicle at
/// Taylor–Green Ca = 80 with 16 nodes, a fixed Δt = 0.05 and none of the aids (shape filter,
/// redistribution) folds through itself at t = 3.75 (step 75; measured). The area/length
/// correction is on, so neither the area nor the length bound fires first: the crossing is
/// caught by the self-intersection check, which a sample every step (`output.every` = 1) runs
/// after every step. Runtime ≪ 0.1 s.
#[test]
fn a_self_intersecting_membrane_fails_the_run_with_its_reason() {
    let (outcome, rows, state) = run(
        r#"{"flow": {"kind": "taylor_green", "vortex_size": 18}, "capillary": 80,
            "vesicle": {"reduced_area": 0.3, "center": [4.5, 9.0], "angle_deg": 90},
            "duration": 5, "resolution": {"points": 16, "dt": 0.05, "order": 2,
            "area_length_correction": true, "redistribute": false, "shape_filter": false},
            "output": {"every": 1}}"#,
    );
    let text = failure_text(&outcome.status).unwrap_or_else(|| panic!("{outcome:?}"));
    eprintln!("{text}; {} samples", rows.len());
    assert!(is_self_intersection(&text), "{text}");
    assert!(outcome.t < 5.0, "failed at the end? t = {}", outcome.t);
    // The failing step's sample is the last one delivered, at the failure's time and step.
    let last = rows.last().unwrap();
    assert_eq!((last.t, last.step), (outcome.t, outcome.steps));
    assert_eq!(
        rows.len() as u64,
        outcome.steps + 1,
        "one sample per step and t = 0"
    );
    // The kept state is the crossed membrane; the sample before it was checked and was not.
    let g = Geometry::new(&state.x, &state.y, &Spectral::new(16));
    assert!(g.self_intersects());
    assert!(
        last.area_error < 5e-2 && last.length_error < 5e-2,
        "{last:?}"
    );
}

/// A whole run with anti-aliasing (`anti_alias` = 2: the implicit step's geometry products on
/// 2N points): the published ν = 0.66, λ = 1 inclination of `published.rs` (Quaife & Biros,
/// 0.3677 rad; same scene, N = 48, 30 time units). At N = 48 the shape is resolved, so
/// anti-aliasing may change θ only by the aliasing error of the products, which is below the
/// N = 48 spatial error (≤ 10⁻⁵ rad against N = 96, `published.rs`). Runtime 0.4 + 0.6 s.
#[test]
fn a_whole_run_with_anti_aliasing_gives_the_published_inclination() {
    let scene = |anti_alias: u32| {
        format!(
            r#"{{"flow": {{"kind": "shear"}}, "capillary": 51.96152422706632, "viscosity_ratio": 1,
                "vesicle": {{"reduced_area": 0.6630556877959263, "center": [0, 0], "angle_deg": 90}},
                "duration": 30, "resolution": {{"points": 48, "dt": 0.005, "order": 2,
                "area_length_correction": true, "anti_alias": {anti_alias}}}, "output": {{"every": 20}}}}"#
        )
    };
    let mean_tail = |rows: &[Sample]| {
        let tail: Vec<f64> = rows
            .iter()
            .filter(|r| r.t >= 27.0)
            .map(|r| r.theta.unwrap())
            .collect();
        tail.iter().sum::<f64>() / tail.len() as f64
    };
    let (plain, _) = completed(&scene(1));
    let (aliased, state) = completed(&scene(2));
    let (p, a) = (mean_tail(&plain), mean_tail(&aliased));
    eprintln!("anti_alias 1: θ = {p:.7}; anti_alias 2: θ = {a:.7} (published 0.3677)");
    // Measured: 0.3677062 without, 0.3677068 with (a change of 6·10⁻⁷ rad).
    assert!((a - 0.3677).abs() < 2e-4, "θ = {a}");
    assert!((a - p).abs() < 1e-5, "anti-aliasing moved θ by {:e}", a - p);
    assert!(state.max_area_error < 1e-10 && state.max_length_error < 1e-10);
}
