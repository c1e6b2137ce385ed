//! The drift of a long Taylor–Green run, window by window: does it persist, decay or change
//! sign? Prints, as Markdown table rows, the migration label and drift rate ± corrected
//! standard error of the run truncated at each horizon (what a run of that duration would
//! report), then the rate over each successive window of `WINDOW` time units on its own.
//!
//! `cargo run --release -p vesphase-classify --example windows -- DIR [WINDOW [HORIZONS]]`
//! (window 500 by default; horizons a comma list, default 500,1000,2000,5000; vortex size 18 R,
//! the start cell the one holding the first centroid).

use vesphase_classify::{Context, FlowKind, Sample, Verdict, classify, read_trajectory};

fn rate(v: &Verdict) -> String {
    let m = &v.migration_report;
    match (m.drift_rate, m.drift_rate_stderr) {
        (Some(r), Some(e)) => format!("{r:+.2e} ± {e:.1e} ({:.0}σ)", r.abs() / e),
        _ => "–".into(),
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let dir = args.next().expect("DIR");
    let window: f64 = args.next().map_or(500.0, |s| s.parse().expect("window"));
    let horizons: Vec<f64> = args
        .next()
        .unwrap_or_else(|| "500,1000,2000,5000".into())
        .split(',')
        .map(|s| s.parse().expect("horizon"))
        .collect();
    let samples = read_trajectory(format!("{dir}/trajectory.csv")).expect("trajectory.csv");
    let ell = 18.0;
    let s0 = samples[0];
    let cell = |x: f64| (x / ell).floor() * ell + 0.5 * ell;
    let ctx = Context::new(FlowKind::TaylorGreen {
        vortex_size: ell,
        cell_center: (cell(s0.cx), cell(s0.cy)),
    });
    let last = samples.last().map_or(0.0, |s| s.t);
    let upto = |t1: f64| -> Vec<Sample> { samples.iter().copied().filter(|s| s.t <= t1).collect() };
    println!("{dir} (to t = {last:.1})");
    println!("| horizon | label | drift rate (R per time unit) | later half | d at end |");
    println!("|---|---|---|---|---|");
    for &h in horizons.iter().filter(|&&h| h <= last + 1e-9) {
        let v = classify(&ctx, &upto(h));
        let m = &v.migration_report;
        println!(
            "| {h} | {} | {} | {} | {} |",
            v.migration,
            rate(&v),
            m.late_drift_rate
                .map_or("–".into(), |r| format!("{r:+.2e}")),
            m.end_dispersion.map_or("–".into(), |d| format!("{d:.3}")),
        );
    }
    println!("\n| window | drift rate (R per time unit) | mean d |");
    println!("|---|---|---|");
    let mut t0 = 0.0;
    while t0 + window <= last + 1e-9 {
        let w: Vec<Sample> = samples
            .iter()
            .copied()
            .filter(|s| s.t >= t0 && s.t <= t0 + window)
            .collect();
        let v = classify(&ctx, &w);
        let mean = w.iter().filter_map(|s| s.dispersion).sum::<f64>() / w.len().max(1) as f64;
        println!("| {t0}–{} | {} | {mean:.3} |", t0 + window, rate(&v));
        t0 += window;
    }
}
