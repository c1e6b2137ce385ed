//! Several vesicles in one flow (the suspension driver): far-apart vesicles follow their
//! single runs to within the interaction's size, two vesicles in shear pass each other as
//! Quaife & Biros (J. Comput. Phys. 274 (2014) 245, §4.1) report, and bad scenes are refused
//! naming the field. Release mode.

use vesphase_solver::scene::suspension::{SceneFile, SuspensionScene};
use vesphase_solver::suspension::{Suspension, SuspensionSample};
use vesphase_solver::{ObserverError, Sample, Scene, Simulation, State, Status};

fn suspension(text: &str) -> SuspensionScene {
    match SceneFile::from_json(text).unwrap() {
        SceneFile::Suspension(s) => s,
        SceneFile::Single(_) => panic!("one vesicle"),
    }
}

/// The last sample of each vesicle, and the run's smallest gap.
fn run(scene: &SuspensionScene) -> (Vec<Sample>, f64, Status) {
    let mut sim = Suspension::new(scene).unwrap();
    let mut last = Vec::new();
    let out = sim.run(&mut |s: &SuspensionSample| -> Result<bool, ObserverError> {
        last = s.members.clone();
        Ok(true)
    });
    (last, sim.min_gap().0, out.status)
}

fn single(scene: &Scene) -> Sample {
    let mut sim = Simulation::new(scene).unwrap();
    let mut last = None;
    let out = sim.run(&mut |s: &Sample, _: &State| {
        last = Some(s.clone());
        Ok(true)
    });
    assert_eq!(out.status, Status::Completed);
    last.unwrap()
}

/// Two vesicles `d` apart along the shear's flow direction: each one's centroid and angle
/// against its run alone.
fn far_apart_difference(d: f64) -> f64 {
    let text = format!(
        r#"{{ "flow": {{ "kind": "shear" }}, "capillary": 1, "duration": 4,
            "vesicles": [ {{ "reduced_area": 0.7, "center": [{a}, 0], "angle_deg": 60 }},
                          {{ "reduced_area": 0.7, "center": [{b}, 0], "angle_deg": 60 }} ],
            "resolution": {{ "points": 32, "dt": 0.01, "order": 2 }},
            "output": {{ "every": 400 }} }}"#,
        a = -d / 2.0,
        b = d / 2.0
    );
    let s = suspension(&text);
    let (pair, gap, status) = run(&s);
    assert_eq!(status, Status::Completed);
    assert!(gap > d - 4.0);
    let mut worst: f64 = 0.0;
    for (i, p) in pair.iter().enumerate() {
        let alone = single(&s.into_single(i));
        let dc = ((p.cx - alone.cx).powi(2) + (p.cy - alone.cy).powi(2)).sqrt();
        eprintln!("d = {d}: vesicle {i} off its single run by {dc:.3e} R");
        worst = worst.max(dc);
    }
    worst
}

#[test]
fn bad_suspension_scenes_name_their_field() {
    let base = |vesicles: &str| {
        format!(
            r#"{{ "flow": {{ "kind": "shear" }}, "capillary": 1, "duration": 1, "vesicles": {vesicles},
                "resolution": {{ "points": 32, "dt": 0.01, "order": 2 }} }}"#
        )
    };
    let err = |text: &str| SceneFile::from_json(text).unwrap_err();
    let e = err(&base("[]"));
    assert_eq!(e.field, "vesicles");
    assert!(e.message.contains("empty"), "{e}");
    let e = err(&base(
        r#"[{"reduced_area": 0.8, "center": [0, 0]}, {"reduced_area": 0.8, "center": [0.5, 0]}]"#,
    ));
    assert_eq!(e.field, "vesicles");
    assert!(
        e.message.contains("vesicles[0] and vesicles[1] overlap"),
        "{e}"
    );
    // Apart, but closer than the contact range (one node spacing, 0.2 R at N = 32).
    let e = err(&base(
        r#"[{"reduced_area": 1, "center": [0, 0]}, {"reduced_area": 1, "center": [2.05, 0]}]"#,
    ));
    assert!(e.message.contains("closer than the contact range"), "{e}");
    let e = err(&base(r#"[{"reduced_area": 1.5, "center": [0, 0]}]"#));
    assert_eq!(e.field, "vesicles[0].reduced_area");
    let both = r#"{ "flow": { "kind": "shear" }, "capillary": 1, "duration": 1,
        "vesicle": {"reduced_area": 0.8, "center": [0, 0]},
        "vesicles": [{"reduced_area": 0.8, "center": [0, 0]}] }"#;
    assert_eq!(err(both).field, "vesicles");
}

#[test]
fn a_one_vesicle_list_is_the_single_scene_bit_for_bit() {
    let text = r#"{ "flow": { "kind": "shear" }, "capillary": 2, "duration": 1,
        "vesicles": [{"reduced_area": 0.7, "center": [0, 0], "angle_deg": 30, "viscosity_ratio": 3}],
        "resolution": { "points": 32, "dt": 0.01, "order": 2 } }"#;
    let SceneFile::Single(one) = SceneFile::from_json(text).unwrap() else {
        panic!("a one-vesicle list is a single scene")
    };
    let plain = Scene::from_json(
        r#"{ "flow": { "kind": "shear" }, "capillary": 2, "duration": 1, "viscosity_ratio": 3,
        "vesicle": {"reduced_area": 0.7, "center": [0, 0], "angle_deg": 30},
        "resolution": { "points": 32, "dt": 0.01, "order": 2 } }"#,
    )
    .unwrap();
    assert_eq!(one, plain);
    let (a, b) = (single(&one), single(&plain));
    assert_eq!((a.cx.to_bits(), a.theta), (b.cx.to_bits(), b.theta));
}

#[test]
fn vesicles_1000_apart_follow_their_single_runs_to_within_a_stresslet() {
    // A force-free vesicle in shear disturbs the flow as a stresslet, whose velocity decays as
    // 1/r in 2D: the other vesicle's drift from its single run is O(γ̇ R² T / d).
    let (near, far) = (far_apart_difference(1000.0), far_apart_difference(2000.0));
    let t = 4.0;
    assert!(near < t / 1000.0, "{near:e} above γ̇ R² T / d");
    assert!(near > 0.0, "no interaction at all");
    let ratio = near / far;
    assert!(
        (ratio - 2.0).abs() < 0.3,
        "not 1/d: {near:e} / {far:e} = {ratio}"
    );
}

/// Quaife & Biros 2014 §4.1: two vertical ν = 0.65 ellipses at (−4, 0.1) and (0, 0) in shear
/// (y, 0) with κ_b = 0.1, i.e. Ca = 10, to t = 12. Returns (min gap, its time, final gap,
/// final lateral separation Δy).
fn shear_pass(nu: f64, lambda: f64, n: usize, dt: f64) -> (f64, f64, f64, f64) {
    let text = format!(
        r#"{{ "flow": {{ "kind": "shear" }}, "capillary": 10, "duration": 12,
            "vesicles": [ {{ "reduced_area": {nu}, "center": [-4, 0.1], "angle_deg": 90, "viscosity_ratio": {lambda} }},
                          {{ "reduced_area": {nu}, "center": [0, 0], "angle_deg": 90, "viscosity_ratio": {lambda} }} ],
            "resolution": {{ "points": {n}, "dt": {dt}, "order": 2 }},
            "output": {{ "every": 10 }} }}"#
    );
    let s = suspension(&text);
    let mut sim = Suspension::new(&s).unwrap();
    let mut last: Option<SuspensionSample> = None;
    let mut min = (f64::INFINITY, 0.0);
    let out = sim.run(&mut |s: &SuspensionSample| -> Result<bool, ObserverError> {
        let g = s.min_gap().unwrap().0;
        if g < min.0 {
            min = (g, s.members[0].t);
        }
        last = Some(s.clone());
        Ok(true)
    });
    assert_eq!(
        out.status,
        Status::Completed,
        "ν = {nu}, λ = {lambda}, N = {n}"
    );
    let last = last.unwrap();
    let dy = (last.members[0].cy - last.members[1].cy).abs();
    let gap = last.min_gap().unwrap().0;
    eprintln!(
        "ν = {nu}, λ = {lambda}, N = {n}, Δt = {dt}: min gap {:.4} at t = {:.2}, final gap {gap:.4}, Δy {dy:.4}, repulsion steps {}, GMRES {} its",
        min.0,
        min.1,
        sim.repulsion_steps(),
        sim.krylov_iterations()
    );
    (min.0, min.1, gap, dy)
}

#[test]
fn two_vesicles_in_shear_pass_as_quaife_and_biros_report() {
    // QB's minimum distances (the data of their figure "f:shear:reducedAreas", first order):
    // 0.4405, 0.3948 ("ν = 0.65", λ = 1, 4) and 0.1871, 0.1896 ("ν = 0.99"); their shapes
    // measure ν = 0.658 and 0.985 (4πA/L² of the plotted curves), which is what is run here.
    // Their N and Δt are not stated and their first- and second-order gaps differ by up to
    // 2.2 %; ours are 2.8–5.5 % below theirs, all on the same side, while our own N = 32 → 64
    // and Δt = 0.02 → 0.01 move the minimum by < 0.5 % (docs/many-vesicles.md): agreement is
    // asked to 7 %.
    let published = [
        (0.658, 1.0, 0.4405),
        (0.658, 4.0, 0.3948),
        (0.985, 1.0, 0.1871),
        (0.985, 4.0, 0.1896),
    ];
    let mut ours = Vec::new();
    for (nu, lambda, qb) in published {
        let (min, _, fin, _) = shear_pass(nu, lambda, 32, 0.02);
        assert!(
            ((min - qb) / qb).abs() < 0.06,
            "ν = {nu}, λ = {lambda}: {min} against {qb}"
        );
        ours.push((min, fin));
    }
    // Higher λ brings them closer at ν = 0.658 (at the closest approach and after it); higher
    // ν brings them closer; at ν = 0.985 λ matters little at the closest approach (QB: 0.1871
    // against 0.1896, λ = 4 marginally farther, as here) but λ = 4 ends closer.
    assert!(ours[1].0 < ours[0].0 && ours[1].1 < ours[0].1);
    assert!(ours[2].0 < ours[0].0 && ours[3].0 < ours[1].0);
    assert!(ours[3].1 < ours[2].1);
    // Converged: the finer run's closest approach within 0.5 %.
    let (fine, ..) = shear_pass(0.658, 4.0, 64, 0.01);
    assert!(
        ((fine - ours[1].0) / fine).abs() < 5e-3,
        "{fine} against {}",
        ours[1].0
    );
}

#[test]
#[ignore]
fn shear_pass_table() {
    for (nu, lambda) in [(0.65, 1.0), (0.65, 4.0), (0.99, 1.0), (0.99, 4.0)] {
        for (n, dt) in [(32, 0.02), (32, 0.01), (64, 0.01)] {
            shear_pass(nu, lambda, n, dt);
        }
    }
}

#[test]
#[ignore]
fn shear_pass_measured_shapes() {
    for (nu, lambda) in [(0.658, 1.0), (0.658, 4.0), (0.985, 1.0), (0.985, 4.0)] {
        shear_pass(nu, lambda, 32, 0.02);
    }
}

/// Quaife & Biros 2014 §4.2 (Table 4): nine ν = 0.65 vesicles in one Taylor–Green cell,
/// (sin x cos y, −cos x sin y) on (0, π)², κ_b = 0.1, vesicle radius R = 0.29976, long axes at
/// 135°, centres (π/4, π/2, 3π/4) + offsets row by row (their `ex5_taylorGreen.m`). In the
/// project's units lengths are ÷ R: vortex size π/R = 10.4804, Ca = R³/κ_b = 0.26935, and their
/// time (1/γ̇) is ÷ π in the project's π/γ̇: t = 5 → 1.59155, Δt = 2·10⁻² → 6.3662·10⁻³.
fn nine_in_taylor_green(aids: bool, range: f64) -> (f64, f64, f64, Status) {
    let r = 0.29976_f64;
    let pi = std::f64::consts::PI;
    let sx = [0.02, -0.01, -0.014, 0.12, 0.04, -0.08, 0.08, 0.02, -0.06];
    let sy = [-0.02, -0.03, -0.011, 0.04, 0.02, 0.02, 0.03, 0.06, -0.02];
    let mut vesicles = Vec::new();
    for k in 0..9 {
        let (col, row) = (k % 3, k / 3);
        let x = (pi / 4.0) * (col as f64 + 1.0) + sx[k];
        let y = (pi / 4.0) * (row as f64 + 1.0) + sy[k];
        vesicles.push(format!(
            r#"{{ "reduced_area": 0.65, "center": [{}, {}], "angle_deg": 135 }}"#,
            x / r,
            y / r
        ));
    }
    let resolution = if aids {
        // `balanced`'s N and aids (correction, filter, redistribution) at a fixed Δt under
        // its 5·10⁻³ cap: half the anchor's step.
        r#""points": 48, "dt": 0.0031831, "order": 2, "area_length_correction": true"#.to_string()
    } else {
        r#""points": 32, "dt": 0.0063662, "order": 2, "area_length_correction": false, "redistribute": false, "shape_filter": false"#.to_string()
    };
    let text = format!(
        r#"{{ "flow": {{ "kind": "taylor_green", "vortex_size": {} }}, "capillary": {},
            "duration": 1.59155, "vesicles": [{}], "resolution": {{ {resolution} }},
            "contact": {{ "range": {range} }}, "output": {{ "every": 25 }} }}"#,
        pi / r,
        r * r * r / 0.1,
        vesicles.join(", ")
    );
    let s = suspension(&text);
    let mut sim = Suspension::new(&s).unwrap();
    let out = sim.run(&mut |_: &SuspensionSample| -> Result<bool, ObserverError> { Ok(true) });
    let area = sim
        .members()
        .iter()
        .map(|m| m.state().max_area_error)
        .fold(0.0, f64::max);
    let length = sim
        .members()
        .iter()
        .map(|m| m.state().max_length_error)
        .fold(0.0, f64::max);
    eprintln!(
        "nine in Taylor–Green (aids {aids}): {:?} at t = {:.4}, area error {area:.3e}, length error {length:.3e}, min gap {:.4} (vesicles {} and {} at t = {:.3}), repulsion steps {}, GMRES {} its",
        out.status,
        out.t,
        sim.min_gap().0,
        sim.min_gap().1,
        sim.min_gap().2,
        sim.min_gap().3,
        sim.repulsion_steps(),
        sim.krylov_iterations()
    );
    (area, length, sim.min_gap().0, out.status)
}

#[test]
fn nine_vesicles_in_taylor_green_at_the_anchors_settings() {
    // The anchor's errors at t = 5 (their units), second order, N = 32, Δt = 2·10⁻²,
    // semi-implicit, no correction: 5.25·10⁻⁴ (area), 3.98·10⁻³ (length). Measured here
    // 4.97·10⁻⁴ and 4.70·10⁻³: the same scheme's error, with another quadrature of the
    // near interactions (docs/many-vesicles.md), so within a factor 2 either way.
    let contact_range = 0.5; // the closest starts are 0.134 R apart, under one node spacing
    let (area, length, gap, status) = nine_in_taylor_green(false, contact_range);
    assert_eq!(status, Status::Completed, "the nine must not touch");
    assert!(
        (0.5..2.0).contains(&(area / 5.25e-4)),
        "area error {area:e}"
    );
    assert!(
        (0.5..2.0).contains(&(length / 3.98e-3)),
        "length error {length:e}"
    );
    assert!(gap > 0.1, "min gap {gap}");
}

#[test]
#[ignore]
fn nine_vesicles_with_the_balanced_aids() {
    // 1 min: N = 48, correction, filter and redistribution at Δt = 3.2·10⁻³.
    let (area, length, _, status) = nine_in_taylor_green(true, 0.5);
    assert_eq!(status, Status::Completed);
    assert!(area < 1e-10 && length < 1e-10);
}

/// GMRES iterations of one coupled step against the gap of two ν = 0.65 ellipses side by side
/// in shear (Ca = 1, λ = 1 and 4), N = 32 and 64: the docs' iteration table.
#[test]
#[ignore]
fn iterations_against_separation() {
    for n in [32, 64] {
        for lambda in [1.0, 4.0] {
            for gap in [4.0, 1.0, 0.5, 0.25] {
                // Long axes vertical: semi-minor axis b of a ν = 0.65 ellipse of area π.
                let b = 0.5743;
                let text = format!(
                    r#"{{ "flow": {{ "kind": "shear" }}, "capillary": 1, "duration": 0.01,
                    "vesicles": [ {{ "reduced_area": 0.65, "center": [0, 0], "angle_deg": 90, "viscosity_ratio": {lambda} }},
                                  {{ "reduced_area": 0.65, "center": [{}, 0], "angle_deg": 90, "viscosity_ratio": {lambda} }} ],
                    "resolution": {{ "points": {n}, "dt": 0.01, "order": 1 }},
                    "contact": {{ "range": 0.5 }} }}"#,
                    2.0 * b + gap
                );
                let s = suspension(&text);
                let mut sim = Suspension::new(&s).unwrap();
                sim.step().unwrap();
                println!("| {n} | {lambda} | {gap} | {} |", sim.krylov_iterations());
            }
        }
    }
}
