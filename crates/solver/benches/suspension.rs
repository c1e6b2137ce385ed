//! Cost of one coupled step against the number of vesicles M, at N = 32 and 48:
//! `cargo bench -p vesphase-solver --bench suspension` (`-- --quick`: fewer steps).
//!
//! M vesicles (ν = 0.65, λ = 1 and 4 alternating) on a square lattice of spacing 4 R in
//! Taylor–Green cells of 18 R, Ca = 1, SBDF2 at a fixed Δt = 2·10⁻³, single-threaded. Each row
//! is the median step of a run, with the median one-vesicle step of today's `Simulation` in the
//! same run for the ratio; and the GMRES iterations per coupled solve.

use std::time::Instant;
use vesphase_solver::Simulation;
use vesphase_solver::scene::suspension::{SceneFile, SuspensionScene};
use vesphase_solver::suspension::Suspension;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

/// M vesicles, four to a row, rows of four per 18 R cell.
fn scene(m: usize, n: usize) -> SuspensionScene {
    let vesicles: Vec<String> = (0..m)
        .map(|k| {
            let (cell, slot) = (k / 16, k % 16);
            let x = 18.0 * cell as f64 + 3.0 + 4.0 * (slot % 4) as f64;
            let y = 3.0 + 4.0 * (slot / 4) as f64;
            let lambda = if k % 2 == 0 { 1.0 } else { 4.0 };
            format!(
                r#"{{"reduced_area": 0.65, "center": [{x}, {y}], "angle_deg": 45, "viscosity_ratio": {lambda}}}"#
            )
        })
        .collect();
    let text = format!(
        r#"{{"flow": {{"kind": "taylor_green", "vortex_size": 18}}, "capillary": 1, "duration": 10,
            "vesicles": [{}], "resolution": {{"points": {n}, "dt": 0.002, "order": 2}}}}"#,
        vesicles.join(",")
    );
    let value: serde_json::Value = serde_json::from_str(&text).unwrap();
    match SceneFile::from_json(&text) {
        Ok(SceneFile::Suspension(s)) => s,
        _ => serde_json::from_value(value).expect("a one-vesicle suspension scene"),
    }
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let steps = if quick { 4 } else { 12 };
    println!(
        "| N | M | coupled step (ms) | per vesicle (ms) | × one vesicle alone | GMRES iterations per step |"
    );
    println!("|---|---|---|---|---|---|");
    for n in [32, 48] {
        let alone = {
            let s = scene(1, n);
            let mut sim = Simulation::new(&s.into_single(0)).unwrap();
            let times: Vec<f64> = (0..steps)
                .map(|_| {
                    let t = Instant::now();
                    sim.step().unwrap();
                    t.elapsed().as_secs_f64()
                })
                .collect();
            median(times)
        };
        for m in [1, 2, 4, 9, 16, 32] {
            let s = scene(m, n);
            let mut sus = Suspension::new(&s).unwrap();
            let times: Vec<f64> = (0..steps)
                .map(|_| {
                    let t = Instant::now();
                    sus.step().unwrap();
                    t.elapsed().as_secs_f64()
                })
                .collect();
            let step = median(times);
            println!(
                "| {n} | {m} | {:.2} | {:.2} | {:.1} | {:.1} |",
                1e3 * step,
                1e3 * step / m as f64,
                step / alone,
                sus.krylov_iterations() as f64 / steps as f64
            );
        }
    }
}
