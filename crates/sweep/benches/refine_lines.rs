//! What refinement's bookkeeping costs against a sweep's size: `cargo bench -p vesphase-sweep
//! --bench refine_lines` (`-- --quick` for fewer repetitions).
//!
//! For square Ca–λ grids of 1,000 (32 × 32 = 1,024) and 10,000 (100 × 100) points, medians of
//! repeated runs of
//! 1. `refine::lines` along both axes (a scene serialisation a point, a hash look-up each);
//! 2. `refine::next_round` with both labels refined along both axes, on outcomes that change
//!    label halfway along every line (one bracket a line per label);
//! 3. `tables::Tables::new`, the per-round set-up of the tables (both axes' lines).
//!
//! printed with the cost per point: linear in the points when the per-point cost stays put.

use std::time::Instant;
use vesphase_classify::{Dynamics, Migration};
use vesphase_sweep::policy::refine::{self, Outcome, RefineAxis};
use vesphase_sweep::spec::{Point, SweepSpec};
use vesphase_sweep::tables::Tables;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn spec(side: usize) -> (SweepSpec, Vec<Point>) {
    SweepSpec::from_json(&format!(
        r#"{{ "name": "bench", "base": {{ "flow": {{"kind": "taylor_green", "vortex_size": 18}},
          "vesicle": {{"reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90}},
          "duration": 0.2, "resolution": {{"preset": "fast"}} }},
          "capillary": {{"min": 0.1, "max": 10, "count": {side}}},
          "viscosity_ratio": {{"min": 1, "max": 100, "count": {side}}},
          "refine": {{"axis": ["viscosity_ratio", "capillary"], "levels": 1, "labels": ["migration", "dynamics"]}} }}"#
    ))
    .expect("a valid sweep")
}

/// Inward and tank-treading below the middle of both ranges, outward and tumbling above.
fn outcome(p: &Point) -> Option<Outcome> {
    let (ca, lam) = (p.scene.capillary_or_zero(), p.scene.viscosity_ratio);
    Some(Outcome {
        migration: if ca < 1.0 {
            Migration::Inward
        } else {
            Migration::Outward
        },
        dynamics: if lam < 10.0 {
            Dynamics::TankTreading
        } else {
            Dynamics::Tumbling
        },
        failed: false,
    })
}

fn time(reps: usize, mut f: impl FnMut() -> usize) -> (f64, usize) {
    let mut out = 0;
    let v = (0..reps)
        .map(|_| {
            let t = Instant::now();
            out = f();
            t.elapsed().as_secs_f64()
        })
        .collect();
    (median(v), out)
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let reps = if quick { 5 } else { 21 };
    println!("| points | what | median (ms) | per point (µs) | result |");
    println!("|---|---|---|---|---|");
    for side in [32, 100] {
        let (spec, points) = spec(side);
        let n = points.len();
        let row = |what: &str, (s, out): (f64, usize), unit: &str| {
            println!(
                "| {n} | {what} | {:.2} | {:.2} | {out} {unit} |",
                s * 1e3,
                s * 1e6 / n as f64
            )
        };
        let axes = [RefineAxis::viscosity_ratio(), RefineAxis::capillary()];
        row(
            "`refine::lines`, both axes",
            time(reps, || {
                axes.iter().map(|a| refine::lines(&points, a).len()).sum()
            }),
            "lines",
        );
        let r = spec.refine.clone().expect("the spec refines");
        row(
            "`refine::next_round`",
            time(reps, || {
                refine::next_round(&r, &points, &outcome, 1, Default::default())
                    .expect("every point has an outcome")
                    .len()
            }),
            "points added",
        );
        row(
            "`Tables::new`",
            time(reps, || {
                Tables::new(&spec, &points).expect("tables");
                1
            }),
            "",
        );
    }
}
