//! Cost of one time step, and where it goes. `cargo bench -p vesphase-solver --bench step`
//! (`-- --quick` for a short run).
//!
//! Single-threaded (faer `Par::Seq`). Two tables, both from one run, so their ratios are
//! meaningful on a shared machine:
//! 1. the direct solve's phases, each timed inside the same step, many steps in a row (medians);
//! 2. whole steps of a real run (`Simulation::step`: the solve, the checks, the filter, the
//!    correction, the measures) with `linear_solver` `direct` and `gmres`, run in alternating
//!    blocks of 100 steps from the same start so the machine's load falls on both alike; the
//!    median block, and the iterations and refactorisations of `gmres`;
//! 3. whole steps of SBDF2, SBDF3 and their mean (`order` 2, 3, and 3 with `sbdf3_weight`
//!    0.5; `gmres`), the same way: the longer history costs O(N) a step, the solve is the same.

use std::time::Instant;
use vesphase_solver::Simulation;
use vesphase_solver::curve::shape::ellipse_geometry;
use vesphase_solver::stepping::stepper::Stepper;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

/// A Taylor–Green scene of the paper's grid (vortex ℓ = 18 R, start (4.5, 9), 90°) at `balanced`
/// with N and λ set, Ca = 1.7.
fn scene(n: usize, lambda: f64, solver: &str) -> vesphase_solver::Scene {
    scene_of_scheme(n, lambda, solver, (2, 1.0))
}

/// [`scene`] with the order and SBDF3's weight θ set (θ < 1: a blend, order 3 only).
fn scene_of_scheme(
    n: usize,
    lambda: f64,
    solver: &str,
    (order, theta): (u8, f64),
) -> vesphase_solver::Scene {
    let blend = if theta < 1.0 {
        format!(r#", "sbdf3_weight": {theta}"#)
    } else {
        String::new()
    };
    let json = format!(
        r#"{{"flow": {{"kind": "taylor_green", "vortex_size": 18}},
            "vesicle": {{"reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90}},
            "duration": 500, "capillary": 1.7, "viscosity_ratio": {lambda},
            "resolution": {{"preset": "balanced", "points": {n}, "linear_solver": "{solver}",
                "order": {order}{blend}}},
            "output": {{"every": 100}}}}"#
    );
    serde_json::from_str(&json).expect("bench scene")
}

/// Steps every simulation 200 times: past the start's stiff relaxation, into the orbit's
/// steady stepping.
fn warm_up(sims: &mut [Simulation]) {
    for sim in sims {
        for _ in 0..200 {
            sim.step().expect("warm-up step");
        }
    }
}

/// Median seconds per step of each simulation over `blocks` rounds of 100 steps each, the
/// simulations taking turns so that the machine's load falls on all alike.
fn alternating_blocks(sims: &mut [Simulation], blocks: usize) -> Vec<f64> {
    let mut times = vec![Vec::new(); sims.len()];
    for _ in 0..blocks {
        for (k, sim) in sims.iter_mut().enumerate() {
            let t0 = Instant::now();
            for _ in 0..100 {
                sim.step().expect("step");
            }
            times[k].push(t0.elapsed().as_secs_f64() / 100.0);
        }
    }
    times.into_iter().map(median).collect()
}

/// Whole steps, direct against gmres: median µs per step over alternating blocks.
fn whole_steps(quick: bool) {
    println!();
    println!(
        "| N | λ | direct step (ms) | gmres step (ms) | ratio | GMRES iterations per solve | LU refactorisations per 100 steps |"
    );
    println!("|---|---|---|---|---|---|---|");
    let blocks = if quick { 6 } else { 30 };
    for n in [48, 64, 96] {
        for lambda in [1.0, 10.0] {
            let mut sims: Vec<Simulation> = ["direct", "gmres"]
                .iter()
                .map(|s| Simulation::new(&scene(n, lambda, s)).expect("scene"))
                .collect();
            warm_up(&mut sims);
            let (it0, lu0) = (
                sims[1].state().krylov_iterations,
                sims[1].state().direct_solves,
            );
            let start = sims[1].state().step + sims[1].state().rejected_steps;
            let medians = alternating_blocks(&mut sims, blocks);
            let st = sims[1].state();
            let solves = (st.step + st.rejected_steps - start) as f64;
            let lu = (st.direct_solves - lu0) as f64;
            let iterations = (st.krylov_iterations - it0) as f64 / (solves - lu);
            let (d, g) = (medians[0], medians[1]);
            println!(
                "| {n} | {lambda} | {:.3} | {:.3} | {:.2} | {iterations:.2} | {:.1} |",
                d * 1e3,
                g * 1e3,
                d / g,
                100.0 * lu / solves
            );
        }
    }
}

/// Whole steps, SBDF2 against SBDF3 and their mean (`gmres`): median ms per step over
/// alternating blocks of 100 steps from the same start, after 200 warm-up steps.
fn schemes(quick: bool) {
    println!();
    println!(
        "| N | λ | SBDF2 step (ms) | SBDF3 (ms) | mean θ = 1/2 (ms) | SBDF3 / SBDF2 | mean / SBDF2 |"
    );
    println!("|---|---|---|---|---|---|---|");
    let blocks = if quick { 6 } else { 30 };
    for n in [32, 48, 64, 96] {
        for lambda in [1.0, 10.0] {
            let mut sims: Vec<Simulation> = [(2, 1.0), (3, 1.0), (3, 0.5)]
                .iter()
                .map(|&s| Simulation::new(&scene_of_scheme(n, lambda, "gmres", s)).expect("scene"))
                .collect();
            warm_up(&mut sims);
            let m = alternating_blocks(&mut sims, blocks);
            let (two, three, mean) = (m[0], m[1], m[2]);
            println!(
                "| {n} | {lambda} | {:.3} | {:.3} | {:.3} | {:.2} | {:.2} |",
                two * 1e3,
                three * 1e3,
                mean * 1e3,
                three / two,
                mean / two
            );
        }
    }
    println!();
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    whole_steps(quick);
    schemes(quick);
    println!(
        "| N | λ | anti_alias | step (ms) | layer kernels S, D (ms) | operators B, S·B, S·T (ms) | LU + solve (ms) |"
    );
    println!("|---|---|---|---|---|---|---|");
    for n in [32, 48, 64, 96, 128] {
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
