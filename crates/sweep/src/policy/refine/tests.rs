//! Refinement on synthetic outcomes: rounds halve brackets along λ, along Ca and along both;
//! undecided points are stepped over; the spec's axis field reads both forms.

use super::*;
use crate::spec::AxisRounding;
use vesphase_classify::{Dynamics, Migration};

const TWELVE: AxisRounding = AxisRounding::TwelveDigits;

fn grid(lambdas: &[f64]) -> Vec<Point> {
    let base = vesphase_solver::Scene::from_json(
        r#"{"flow": {"kind": "shear"}, "capillary": 2, "vesicle": {"reduced_area": 0.6, "center": [0, 0]}, "duration": 1}"#,
    )
    .unwrap();
    lambdas
        .iter()
        .map(|&l| {
            let mut scene = base.clone();
            scene.viscosity_ratio = l;
            grid_point(scene)
        })
        .collect()
}

fn grid_point(scene: vesphase_solver::Scene) -> Point {
    Point {
        key: scene_key(&scene),
        scene,
        start_index: 0,
        round: 0,
    }
}

/// Tank-treading below `critical`, tumbling above.
fn outcome(critical: f64) -> impl Fn(&Point) -> Option<Outcome> {
    move |p: &Point| {
        Some(Outcome {
            migration: Migration::Undetermined,
            dynamics: if p.scene.viscosity_ratio < critical {
                Dynamics::TankTreading
            } else {
                Dynamics::Tumbling
            },
            failed: false,
        })
    }
}

#[test]
fn rounds_halve_the_bracket_in_log_around_the_transition() {
    let refine = Refine {
        axis: RefineAxes(vec![RefineAxis::viscosity_ratio()]),
        levels: 4,
        labels: vec![Label::Dynamics],
    };
    let mut points = grid(&[2.0, 3.0, 4.0, 5.0]);
    let critical = 3.3;
    for round in 1..=4 {
        let new = next_round(&refine, &points, &outcome(critical), round, TWELVE).unwrap();
        assert_eq!(new.len(), 1, "one bracket, one new point a round");
        points.extend(new);
    }
    let line = &lines(&points, &RefineAxis::viscosity_ratio())[0];
    let below = line
        .iter()
        .map(|p| p.scene.viscosity_ratio)
        .filter(|&l| l < critical);
    let above = line
        .iter()
        .map(|p| p.scene.viscosity_ratio)
        .filter(|&l| l >= critical);
    let (lo, hi) = (
        below.fold(0.0, f64::max),
        above.fold(f64::INFINITY, f64::min),
    );
    // (4/3)^(1/16) = 1.0181: the bracket is 1.8 % wide after four rounds.
    assert!(
        (hi / lo - (4.0f64 / 3.0).powf(1.0 / 16.0)).abs() < 1e-12,
        "{lo} {hi}"
    );
    assert!(lo < critical && critical <= hi);
    // Not computable while a point is unfinished; nothing to add without a change.
    assert!(next_round(&refine, &points, &|_| None, 5, TWELVE).is_none());
    let flat = grid(&[2.0, 3.0]);
    assert!(
        next_round(&refine, &flat, &outcome(10.0), 1, TWELVE)
            .unwrap()
            .is_empty()
    );
    // An undetermined or failed end is no bracket.
    let undecided = |p: &Point| {
        Some(Outcome {
            migration: Migration::Undetermined,
            dynamics: if p.scene.viscosity_ratio < 2.5 {
                Dynamics::Undetermined
            } else {
                Dynamics::Tumbling
            },
            failed: false,
        })
    };
    assert!(
        next_round(&refine, &flat, &undecided, 1, TWELVE)
            .unwrap()
            .is_empty()
    );
}

#[test]
fn changes_step_over_undecided_points() {
    let (tt, tu) = (Some("tank_treading"), Some("tumbling"));
    assert_eq!(changes(&[tt, tt, tu]), vec![(1, 2, 0)]);
    assert_eq!(changes(&[tt, None, None, tu, tu]), vec![(0, 3, 2)]);
    assert_eq!(changes(&[None, tt, None, tt]), vec![]);
    assert_eq!(changes(&[tu, tt, None, tu]), vec![(0, 1, 0), (1, 3, 1)]);
}

#[test]
fn a_failed_point_inside_a_bracket_is_stepped_over_not_rerun() {
    let refine = Refine {
        axis: RefineAxes(vec![RefineAxis::viscosity_ratio()]),
        levels: 3,
        labels: vec![Label::Dynamics],
    };
    // Tank-treading below 5, tumbling above; the point at `failed` failed.
    let with_failure = |failed: f64| {
        move |p: &Point| {
            let mut o = outcome(5.0)(p)?;
            o.failed = p.scene.viscosity_ratio == failed;
            Some(o)
        }
    };
    // The failed point is the bracket's geometric midpoint (√(2·8) = 4): nothing to add,
    // and boundary.csv keeps the bracket [2, 8] with one undecided point inside.
    let points = grid(&[2.0, 4.0, 8.0]);
    let of = with_failure(4.0);
    assert!(
        next_round(&refine, &points, &of, 1, TWELVE)
            .unwrap()
            .is_empty()
    );
    let b = crate::tables::boundary::brackets(
        &points,
        &RefineAxis::viscosity_ratio(),
        &RefineAxis::capillary(),
        &[],
        &[Label::Dynamics],
        &of,
    );
    assert_eq!(b.len(), 1);
    assert_eq!(
        (b[0].low.0, b[0].high.0, b[0].undecided_between),
        (2.0, 8.0, 1)
    );
    assert_eq!(
        (b[0].low.1.name(), b[0].high.1.name()),
        ("tank_treading", "tumbling")
    );
    // Elsewhere in the bracket the midpoint is new, and is added.
    let points = grid(&[2.0, 3.0, 8.0]);
    let new = next_round(&refine, &points, &with_failure(3.0), 1, TWELVE).unwrap();
    assert_eq!(new.len(), 1);
    assert!((new[0].scene.viscosity_ratio - 4.0).abs() < 1e-12);
}

/// A (Ca, λ) grid of shear points.
fn plane(cas: &[f64], lambdas: &[f64]) -> Vec<Point> {
    let line = grid(lambdas);
    cas.iter()
        .flat_map(|&ca| {
            line.iter().map(move |p| {
                let mut scene = p.scene.clone();
                scene.capillary = Some(ca);
                grid_point(scene)
            })
        })
        .collect()
}

#[test]
fn refinement_along_capillary_and_both_axes_halves_each_bracket_along_its_own_axis() {
    // Tumbling above the line λ = 3 Ca (a boundary crossing both axes).
    let of = |p: &Point| {
        Some(Outcome {
            migration: Migration::Undetermined,
            dynamics: if p.scene.viscosity_ratio > 3.0 * p.scene.capillary_or_zero() {
                Dynamics::Tumbling
            } else {
                Dynamics::TankTreading
            },
            failed: false,
        })
    };
    let both = Refine {
        axis: RefineAxes(vec![RefineAxis::capillary(), RefineAxis::viscosity_ratio()]),
        levels: 3,
        labels: vec![Label::Dynamics],
    };
    let mut points = plane(&[1.0, 4.0], &[1.0, 16.0]);
    for round in 1..=3 {
        points.extend(next_round(&both, &points, &of, round, TWELVE).unwrap());
    }
    // Every bracket along either axis holds the line λ = 3 Ca; those along λ on the grid's
    // lines (Ca = 1, critical 3; Ca = 4, critical 12) are 16^(1/8) wide.
    let (ca, lambda) = (RefineAxis::capillary(), RefineAxis::viscosity_ratio());
    let along = |axis: &RefineAxis, fixed: &RefineAxis| {
        crate::tables::boundary::brackets(&points, axis, fixed, &[], &[Label::Dynamics], &of)
    };
    let by_lambda = along(&lambda, &ca);
    for br in &by_lambda {
        let critical = 3.0 * br.fixed_value;
        assert!(br.low.0 < critical && critical <= br.high.0, "{br:?}");
        if br.fixed_value == 1.0 || br.fixed_value == 4.0 {
            assert!(
                // Each midpoint rounded to 12 significant digits: ≤ 5·10⁻¹² relative each.
                (br.high.0 / br.low.0 - 16f64.powf(0.125)).abs() < 2e-11,
                "{br:?}"
            );
        }
    }
    assert_eq!(
        by_lambda
            .iter()
            .filter(|b| b.fixed_value == 1.0 || b.fixed_value == 4.0)
            .count(),
        2
    );
    // The round-1 points at λ = 4 (midpoint of [1, 16] on both lines) make a line along
    // Ca whose change (tumbling at Ca = 1, not at 4) is refined towards Ca = 4/3.
    let by_ca = along(&ca, &lambda);
    assert!(!by_ca.is_empty());
    for br in &by_ca {
        let critical = br.fixed_value / 3.0;
        assert!(br.low.0 < critical && critical <= br.high.0, "{br:?}");
        assert_eq!(br.low.1.name(), "tumbling", "{br:?}");
    }
    // Along Ca alone: the change at λ = 8 between Ca = 1 (tumbling: 8 > 3) and Ca = 4 (not:
    // 8 ≤ 12) is halved towards Ca = 8/3; nothing is added along λ.
    let along_ca = Refine {
        axis: RefineAxes(vec![RefineAxis::capillary()]),
        levels: 4,
        labels: vec![Label::Dynamics],
    };
    let mut points = plane(&[1.0, 4.0], &[8.0]);
    for round in 1..=4 {
        let new = next_round(&along_ca, &points, &of, round, TWELVE).unwrap();
        assert_eq!(new.len(), 1, "one bracket along Ca, one point a round");
        assert_eq!(new[0].scene.viscosity_ratio, 8.0);
        points.extend(new);
    }
    let b = crate::tables::boundary::brackets(
        &points,
        &RefineAxis::capillary(),
        &RefineAxis::viscosity_ratio(),
        &[],
        &[Label::Dynamics],
        &of,
    );
    assert_eq!(b.len(), 1, "{b:?}");
    let (lo, hi) = (b[0].low.0, b[0].high.0);
    assert!(lo < 8.0 / 3.0 && 8.0 / 3.0 <= hi, "[{lo}, {hi}]");
    assert!(
        (hi / lo - 4f64.powf(1.0 / 16.0)).abs() < 2e-11, // midpoints to 12 digits
        "[{lo}, {hi}]"
    );
    assert_eq!(
        (b[0].low.1.name(), b[0].high.1.name()),
        ("tumbling", "tank_treading")
    );
}

#[test]
fn the_axis_field_reads_a_name_or_a_list_and_writes_one_name_back_as_a_name() {
    let one: Refine =
        serde_json::from_str(r#"{"axis": "viscosity_ratio", "levels": 2, "labels": ["dynamics"]}"#)
            .unwrap();
    assert_eq!(one.axis.0, [RefineAxis::viscosity_ratio()]);
    assert!(
        serde_json::to_string(&one)
            .unwrap()
            .contains(r#""axis":"viscosity_ratio""#)
    );
    let two: Refine = serde_json::from_str(
        r#"{"axes": ["capillary", "viscosity_ratio"], "levels": 2, "labels": ["dynamics"]}"#,
    )
    .unwrap();
    assert_eq!(
        two.axis.0,
        [RefineAxis::capillary(), RefineAxis::viscosity_ratio()]
    );
    let twice = Refine {
        axis: RefineAxes(vec![RefineAxis::capillary(), RefineAxis::capillary()]),
        ..two.clone()
    };
    assert_eq!(twice.validate().unwrap_err().field, "refine.axis");
    assert!(
        serde_json::from_str::<Refine>(r#"{"axis": 2, "levels": 2, "labels": ["dynamics"]}"#)
            .is_err()
    );
    // A path that is no axis of the map is refused by the sweep, naming refine.axis.
    let spec = r#"{"name": "t", "base": {"flow": {"kind": "shear"}, "vesicle": {"reduced_area": 0.6,
        "center": [0, 0]}, "duration": 1, "resolution": {"points": 16, "dt": 0.01}},
        "capillary": [1], "viscosity_ratio": [1, 2],
        "refine": {"axis": "ca", "levels": 2, "labels": ["dynamics"]}}"#;
    let e = crate::spec::SweepSpec::from_json(spec).unwrap_err();
    assert_eq!(e.field, "refine.axis", "{e}");
    assert!(
        e.message.contains("\"ca\" is not an axis of the map"),
        "{e}"
    );
}

/// A crowd of four vesicles at area fraction `phi` (seed 1).
fn crowd(phi: f64) -> Point {
    let text = format!(
        r#"{{"flow": {{"kind": "taylor_green", "vortex_size": 18}}, "capillary": 1.7,
            "vesicle": {{"reduced_area": 0.6, "center": [9, 9]}},
            "suspension": {{"count": 4, "area_fraction": {phi}, "seed": 1}},
            "duration": 1, "resolution": {{"points": 16, "dt": 0.01, "order": 2}}}}"#
    );
    grid_point(vesphase_solver::Scene::from_json(&text).unwrap())
}

#[test]
fn a_crowds_area_fraction_is_refined_like_any_axis() {
    // Inward below φ = 0.07, outward above: the bracket (0.04, 0.08) gets its geometric
    // mean √(0.04 · 0.08) = 0.05657 as a crowd point, then (0.05657, 0.08) gets 0.06727.
    let refine = Refine {
        axis: RefineAxes(vec![RefineAxis("suspension.area_fraction".into())]),
        levels: 2,
        labels: vec![Label::Migration],
    };
    let phi = |p: &Point| p.scene.suspension.as_ref().unwrap().area_fraction;
    let by_phi = |p: &Point| {
        Some(Outcome {
            migration: if phi(p) < 0.07 {
                Migration::Inward
            } else {
                Migration::Outward
            },
            dynamics: Dynamics::Undetermined,
            failed: false,
        })
    };
    let mut points: Vec<Point> = [0.01, 0.04, 0.08, 0.15].map(crowd).to_vec();
    for (round, want) in [(1, 0.04f64 * 0.08), (2, 0.04f64.sqrt() * 0.08f64.powf(1.5))] {
        let new = next_round(&refine, &points, &by_phi, round, TWELVE).unwrap();
        assert_eq!(new.len(), 1, "round {round}: {new:?}");
        let got = phi(&new[0]);
        assert!(
            (got / want.sqrt() - 1.0).abs() < 1e-11,
            "{got} vs {}",
            want.sqrt()
        );
        assert_eq!(new[0].scene.suspension.as_ref().unwrap().count, 4);
        assert!(new[0].scene.crowd().unwrap().is_some());
        points.extend(new);
    }
}

#[test]
fn refinement_along_a_count_or_a_seed_is_refused() {
    let spec = |refine: &str| {
        format!(
            r#"{{"name": "t", "base": {{"flow": {{"kind": "taylor_green", "vortex_size": 18}},
            "capillary": 1.7, "vesicle": {{"reduced_area": 0.6, "center": [9, 9]}},
            "suspension": {{"count": 4, "area_fraction": 0.05, "seed": 1}}, "duration": 1,
            "resolution": {{"points": 16, "dt": 0.01, "order": 2}}}},
          "viscosity_ratio": [1, 10], "axes": {{"suspension.count": [2, 4]}},
          "map": {{"x": "suspension.count", "y": "viscosity_ratio"}}{refine}}}"#
        )
    };
    let refined =
        spec(r#", "refine": {"axis": "suspension.count", "levels": 1, "labels": ["migration"]}"#);
    let e = crate::spec::SweepSpec::from_json(&refined).unwrap_err();
    assert_eq!(e.field, "refine.axis", "{e}");
    assert!(e.message.contains("whole number"), "{e}");
    // Without refinement the count axis expands into whole counts, Ca-major (count across).
    let (_, points) = crate::spec::SweepSpec::from_json(&spec("")).unwrap();
    let counts: Vec<usize> = points
        .iter()
        .map(|p| p.scene.suspension.as_ref().unwrap().count)
        .collect();
    assert_eq!(counts, vec![2, 2, 4, 4]);
    // A count of 2.5 is refused naming the axis.
    let half = spec("").replace("[2, 4]", "[2, 2.5]");
    let e = crate::spec::SweepSpec::from_json(&half).unwrap_err();
    assert_eq!(e.field, "axes.suspension.count", "{e}");
}
