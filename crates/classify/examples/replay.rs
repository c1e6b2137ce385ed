//! Replays a stored Taylor–Green `trajectory.csv` through the classifier as an early-stopped
//! run would see it (a verdict every 10 samples, as `vesphase run` asks), and prints where it
//! would have stopped, the labels then, and the labels of the whole series.
//!
//! `cargo run --release -p vesphase-classify --example replay -- DIR [VORTEX_SIZE [T_MAX]]`
//! (the start cell is the one holding the first centroid; vortex size 18 R by default; with
//! `T_MAX` only the samples up to it, as a run of that duration would have them).

use vesphase_classify::{Classifier, Context, FlowKind, Verdict, classify, read_trajectory};

fn line(v: &Verdict) -> String {
    let m = &v.migration_report;
    let d = &v.dynamics_report;
    let o = |x: Option<f64>| x.map_or("-".to_string(), |x| format!("{x:.5}"));
    format!(
        "{} {} centred {} | drift {} ± {} bound {} late {} n {} | H {:.3} α½ {:.2} over {:.1} incl {} swing {} period {}",
        v.migration,
        v.dynamics,
        o(v.centred),
        o(m.drift_rate),
        o(m.drift_rate_stderr),
        o(m.drift_bound),
        o(m.late_drift_rate),
        m.averaged_points,
        d.theta_half_turns,
        d.alpha_turns_last_half,
        d.analysed_duration,
        o(d.inclination_deg),
        o(d.swing_amplitude_deg),
        o(d.tumbling_period),
    )
}

fn main() {
    let mut args = std::env::args().skip(1);
    let dir = args.next().expect("DIR");
    let ell: f64 = args
        .next()
        .map_or(18.0, |s| s.parse().expect("vortex size"));
    let t_max: f64 = args
        .next()
        .map_or(f64::INFINITY, |s| s.parse().expect("t max"));
    let mut samples = read_trajectory(format!("{dir}/trajectory.csv")).expect("trajectory.csv");
    samples.retain(|s| s.t <= t_max);
    let s0 = samples[0];
    let cell = |x: f64| (x / ell).floor() * ell + 0.5 * ell;
    let ctx = Context::new(FlowKind::TaylorGreen {
        vortex_size: ell,
        cell_center: (cell(s0.cx), cell(s0.cy)),
    });
    let full = classify(&ctx, &samples);
    let mut c = Classifier::new(ctx);
    let mut stop = None;
    // Each label's time of decision: from then on (at every check) it equals the final label.
    let (mut mig_from, mut dyn_from) = (None, None);
    for (i, s) in samples.iter().enumerate() {
        c.push(*s);
        if (i + 1) % 10 == 0 {
            let v = c.verdict();
            if v.migration == full.migration {
                mig_from.get_or_insert(s.t);
            } else {
                mig_from = None;
            }
            if v.dynamics == full.dynamics {
                dyn_from.get_or_insert(s.t);
            } else {
                dyn_from = None;
            }
            if v.settled && stop.is_none() {
                stop = Some((s.t, v));
            }
        }
    }
    let o = |x: Option<f64>| x.map_or("-".to_string(), |x| format!("{x:.1}"));
    println!(
        "{dir}: migration {} from t = {}, dynamics {} from t = {}",
        full.migration,
        o(mig_from),
        full.dynamics,
        o(dyn_from)
    );
    let end = samples.last().map_or(0.0, |s| s.t);
    println!("{dir}: t_end {end:.1}");
    println!("  full:  {}", line(&full));
    match stop {
        Some((t, v)) => {
            let same = (v.migration, v.dynamics) == (full.migration, full.dynamics);
            println!(
                "  early: stop at t = {t:.1} ({}): {}",
                if same { "same" } else { "DIFFERENT" },
                line(&v)
            );
        }
        None => println!("  early: never settled"),
    }
    println!("  reason: {}", full.reason);
}
