//! Replays every stored Taylor–Green point of a sweep through the classifier as an
//! early-stopped run would see it (a verdict every 10 samples, as a run asks) under a chosen
//! sequential-settling floor, and compares where it would stop, its labels and its drift rate
//! with the point's stored summary.
//!
//! `cargo run --release -p vesphase-classify --example settle_sweep -- POINTS_DIR FLOOR`
//! (POINTS_DIR holds one folder per point with `trajectory.csv` and `summary.json`; FLOOR is
//! `min_early_settle_duration`, e.g. 100; 200 reproduces the stored rule). The runs stopped
//! where the stored rule settled them, so a floor below 200 can only stop them earlier: the
//! replay sees every sample such a run would have.

use vesphase_classify::{Classifier, Context, FlowKind, Thresholds, read_trajectory};

/// The stored verdict of one point: labels, rate, its σ and the final time.
struct Stored {
    labels: (String, String),
    rate: Option<f64>,
    stderr: Option<f64>,
    t_end: f64,
}

fn stored(dir: &std::path::Path) -> Option<Stored> {
    let text = std::fs::read_to_string(dir.join("summary.json")).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    let label = |k: &str| v[k].as_str().map(str::to_string);
    Some(Stored {
        labels: (label("migration")?, label("dynamics")?),
        rate: v["drift_rate"].as_f64(),
        stderr: v["drift_rate_stderr"].as_f64(),
        t_end: v["final_time"].as_f64()?,
    })
}

fn main() {
    let mut args = std::env::args().skip(1);
    let root = args.next().expect("POINTS_DIR");
    let floor: f64 = args.next().map_or(200.0, |s| s.parse().expect("FLOOR"));
    let mut dirs: Vec<_> = std::fs::read_dir(&root)
        .expect("POINTS_DIR")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("trajectory.csv").exists())
        .collect();
    dirs.sort();
    let (mut t_old, mut t_new, mut changed, mut beyond) = (0.0, 0.0, 0, 0);
    for dir in &dirs {
        let Some(old) = stored(dir) else { continue };
        let samples = read_trajectory(dir.join("trajectory.csv")).expect("trajectory.csv");
        let s0 = samples[0];
        let ell = 18.0;
        let cell = |x: f64| (x / ell).floor() * ell + 0.5 * ell;
        let mut ctx = Context::new(FlowKind::TaylorGreen {
            vortex_size: ell,
            cell_center: (cell(s0.cx), cell(s0.cy)),
        });
        ctx.thresholds = Thresholds {
            min_early_settle_duration: floor,
            ..ctx.thresholds
        };
        let mut c = Classifier::new(ctx);
        let mut stop = None;
        for (i, s) in samples.iter().enumerate() {
            c.push(*s);
            if (i + 1) % 10 == 0 || i + 1 == samples.len() {
                let v = c.verdict();
                if v.settled || i + 1 == samples.len() {
                    stop = Some((s.t, v));
                    break;
                }
            }
        }
        let (t, v) = stop.expect("samples");
        let labels = (v.migration.to_string(), v.dynamics.to_string());
        let rate = v.migration_report.drift_rate;
        let se = v.migration_report.drift_rate_stderr;
        let shift = match (rate, old.rate, se, old.stderr) {
            (Some(a), Some(b), Some(s1), Some(s2)) => Some((a - b).abs() / s1.max(s2)),
            _ => None,
        };
        let same = labels == old.labels;
        changed += usize::from(!same);
        let far =
            shift.is_some_and(|s| s > 3.0) && (rate.unwrap() - old.rate.unwrap()).abs() > 1e-5;
        beyond += usize::from(far);
        t_old += old.t_end;
        t_new += t;
        let o = |x: Option<f64>| x.map_or("-".into(), |x| format!("{x:.3e}"));
        println!(
            "{} {:>8.1} -> {:>8.1} {}/{} {} {} ± {} (was {}) shift {}σ",
            dir.file_name().unwrap().to_string_lossy(),
            old.t_end,
            t,
            labels.0,
            labels.1,
            if same { "same" } else { "CHANGED" },
            o(rate),
            o(se),
            o(old.rate),
            shift.map_or("-".into(), |s| format!("{s:.2}")),
        );
    }
    println!(
        "{} points; time units {t_old:.0} -> {t_new:.0} ({:.2} x); labels changed {changed}; rates beyond 3σ and 1e-5: {beyond}",
        dirs.len(),
        t_old / t_new
    );
}
