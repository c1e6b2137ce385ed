//! The generator: the same seed gives the same vesicles bit for bit, the area fraction is
//! exact and every start clears its neighbours, the class counts round by largest remainder,
//! and an unreachable fraction is refused naming its field.

use super::*;

fn generator(count: usize, area_fraction: f64, seed: u64) -> Generator {
    Generator {
        count,
        area_fraction,
        seed,
        center: Some([9.0, 9.0]),
        min_gap: 0.5,
        classes: default_classes(),
    }
}

fn members(g: &Generator) -> Vec<Placement> {
    g.generate(32, 1.7, ContactOverrides::default())
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_same_seed_gives_the_same_scene_bit_for_bit() {
    let g = generator(12, 0.1, 7);
    let (a, b) = (members(&g), members(&g));
    let bits = |m: &[Placement]| -> Vec<u64> {
        m.iter()
            .flat_map(|v| [v.center[0], v.center[1], v.angle_deg])
            .map(f64::to_bits)
            .collect()
    };
    assert_eq!(bits(&a), bits(&b));
    assert_ne!(bits(&a), bits(&members(&generator(12, 0.1, 8))));
}

#[test]
fn the_fraction_is_exact_and_every_start_clears_its_neighbours() {
    let g = generator(16, 0.12, 3);
    let m = members(&g);
    assert_eq!(m.len(), 16);
    // Exact: M π / L² = φ by the choice of L.
    let phi = 16.0 * std::f64::consts::PI / (g.side() * g.side());
    assert!((phi - 0.12).abs() < 1e-15, "{phi}");
    let sp = Spectral::new(64);
    let shapes: Vec<Geometry> = m
        .iter()
        .map(|v| {
            let (x, y) = shape::ellipse(
                v.reduced_area,
                (v.center[0], v.center[1]),
                v.angle_deg.to_radians(),
                64,
            );
            Geometry::new(&x, &y, &sp)
        })
        .collect();
    let half = 0.5 * g.side();
    for s in &shapes {
        assert!(s.x.iter().all(|x| (x - 9.0).abs() <= half + 1e-12));
        assert!(s.y.iter().all(|y| (y - 9.0).abs() <= half + 1e-12));
    }
    // Placed at N = 32, checked at N = 64: the gap is the curves', not the nodes'.
    let mut smallest = f64::INFINITY;
    for i in 0..shapes.len() {
        for j in i + 1..shapes.len() {
            assert!(!contact::curves_cross(&shapes[i], &shapes[j]));
            smallest = smallest.min(contact::pair_gap(&shapes[i], &shapes[j]).distance);
        }
    }
    assert!(smallest >= 0.5 - 0.01, "smallest gap {smallest}");
}

#[test]
fn class_counts_round_by_largest_remainder() {
    let mut g = generator(7, 0.05, 1);
    g.classes = vec![
        Class {
            fraction: 0.5,
            viscosity_ratio: Some(1.0),
            reduced_area: Some(0.6),
        },
        Class {
            fraction: 0.5,
            viscosity_ratio: Some(10.0),
            reduced_area: Some(0.6),
        },
    ];
    // 3.5 and 3.5: the tie goes to the earlier class.
    assert_eq!(g.class_counts(), vec![4, 3]);
    let m = members(&g);
    assert_eq!(m.iter().filter(|v| v.viscosity_ratio == 10.0).count(), 3);
    g.count = 10;
    g.classes[0].fraction = 0.26;
    g.classes[1].fraction = 0.74;
    assert_eq!(g.class_counts(), vec![3, 7]);
}

#[test]
fn an_unreachable_fraction_is_refused_naming_its_field() {
    // Ten ν = 0.6 ellipses with half-radius gaps cannot cover 45 % of a square by RSA.
    let err = generator(10, 0.45, 1)
        .generate(32, 1.7, ContactOverrides::default())
        .unwrap_err();
    assert_eq!(err.field, "suspension.area_fraction", "{err}");
    assert!(err.message.contains("not reachable"), "{err}");
    let err = generator(4, 0.6, 1).validate().unwrap_err();
    assert_eq!(err.field, "suspension.area_fraction");
    let mut g = generator(4, 0.1, 1);
    g.classes[0].fraction = 0.9;
    assert_eq!(g.validate().unwrap_err().field, "suspension.classes");
    g.classes[0].fraction = 1.0;
    g.classes[0].reduced_area = Some(0.0);
    assert_eq!(
        g.validate().unwrap_err().field,
        "suspension.classes[0].reduced_area"
    );
}
