//! Cost of one time step, and where it goes. `cargo bench -p vesphase-solver --bench step`.
//!
//! Single-threaded (faer `Par::Seq`). Each phase is timed inside the same step, many steps in a
//! row, and the medians are reported: all figures come from one run, so their ratios are
//! meaningful on a shared machine.

use std::time::Instant;
use vesphase_solver::shape::ellipse_geometry;
use vesphase_solver::stepper::Stepper;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    println!(
        "| N | λ | anti_alias | step (ms) | layer kernels S, D (ms) | operators B, S·B, S·T (ms) | LU + solve (ms) |"
    );
    println!("|---|---|---|---|---|---|---|");
    for n in [32, 64, 96, 128] {
        let steps = if quick { 50 } else { (200_000 / n).min(2000) };
        // anti_alias 2 (the products of the geometry on 2N points) at λ = 10 only: it does not
        // touch the layer kernels or the LU, so one λ shows its cost.
        for (lambda, rate) in [(1.0, 1), (10.0, 1), (10.0, 2)] {
            let g = ellipse_geometry(0.6, (0.0, 0.0), 0.3, n);
            let hist: Vec<f64> = g.x.iter().chain(&g.y).copied().collect();
            let vinf: Vec<f64> = g.y.iter().copied().chain(vec![0.0; n]).collect();
            let mut st = Stepper::with_antialias(n, lambda, rate);
            let (mut layers, mut system, mut lu, mut total) = (vec![], vec![], vec![], vec![]);
            for _ in 0..steps {
                let t0 = Instant::now();
                st.assemble_layers(&g);
                let t1 = Instant::now();
                st.assemble_system(&g, &hist, &vinf, 1e3);
                let t2 = Instant::now();
                std::hint::black_box(st.factor_and_solve());
                let t3 = Instant::now();
                layers.push((t1 - t0).as_secs_f64());
                system.push((t2 - t1).as_secs_f64());
                lu.push((t3 - t2).as_secs_f64());
                total.push((t3 - t0).as_secs_f64());
            }
            let ms = |v: Vec<f64>| format!("{:.3}", median(v) * 1e3);
            println!(
                "| {n} | {lambda} | {rate} | {} | {} | {} | {} |",
                ms(total),
                ms(layers),
                ms(system),
                ms(lu)
            );
        }
    }
}
