//! The columns `summary.csv` adds for a sweep of crowds (points whose scene has a
//! `suspension`, [`crate::run::suspension::crowd`]): the ensemble's fractions, spreading, gaps and
//! contacts, then every class's fractions and drift. A table without crowds has none of them
//! (and is byte-identical to one made before crowds existed).

use crate::number::{show, show_opt as opt};
use crate::run::PointSummary;

/// The ensemble's columns, before the per-class ones.
const ENSEMBLE: [&str; 13] = [
    "vesicles",
    "fraction_inward",
    "fraction_outward",
    "fraction_none",
    "fraction_tumbling",
    "fraction_tank_treading",
    "separation_index",
    "final_msd",
    "diffusivity",
    "diffusivity_stderr",
    "msd_r_squared",
    "min_gap",
    "close_contacts",
];

/// Each class's columns, as `class<k>_<name>`.
const CLASS: [&str; 7] = [
    "viscosity_ratio",
    "count",
    "inward",
    "outward",
    "none",
    "drift_rate",
    "drift_rate_stderr",
];

/// The header and each row's values of the crowd columns; `None` when no row is a crowd.
pub fn crowd_columns(rows: &[&PointSummary]) -> Option<(Vec<String>, Vec<Vec<String>>)> {
    let classes = rows
        .iter()
        .filter_map(|s| s.crowd.as_ref())
        .map(|c| c.ensemble.classes.len())
        .max()?;
    let mut head: Vec<String> = ENSEMBLE.iter().map(|s| s.to_string()).collect();
    for k in 0..classes {
        head.extend(CLASS.iter().map(|c| format!("class{k}_{c}")));
    }
    let values = rows
        .iter()
        .map(|r| values(r, classes, head.len()))
        .collect();
    Some((head, values))
}

/// One row's crowd values (empty for a one-vesicle point).
fn values(row: &PointSummary, classes: usize, width: usize) -> Vec<String> {
    let Some(c) = row.crowd.as_ref() else {
        return vec![String::new(); width];
    };
    let e = &c.ensemble;
    let m = e.vesicles.max(1) as f64;
    // A fraction over every vesicle: the classes' fractions weighted by their counts.
    let all = |f: fn(&vesphase_classify::ensemble::ClassReport) -> f64| {
        show(e.classes.iter().map(|k| f(k) * k.count as f64).sum::<f64>() / m)
    };
    let sp = &e.spreading;
    let mut out = vec![
        e.vesicles.to_string(),
        all(|k| k.inward),
        all(|k| k.outward),
        all(|k| k.none),
        all(|k| k.tumbling),
        all(|k| k.tank_treading),
        opt(e.separation_index),
        opt(sp.final_msd),
        opt(sp.diffusivity),
        opt(sp.diffusivity_stderr),
        opt(sp.r_squared),
        show(c.min_gap.gap),
        c.close_contacts.to_string(),
    ];
    let lambdas = class_lambdas(row);
    for k in 0..classes {
        match e.classes.get(k) {
            Some(cl) => out.extend([
                opt(lambdas.get(k).copied()),
                cl.count.to_string(),
                show(cl.inward),
                show(cl.outward),
                show(cl.none),
                opt(cl.drift_rate),
                opt(cl.drift_rate_stderr),
            ]),
            None => out.extend(vec![String::new(); CLASS.len()]),
        }
    }
    out
}

/// Each class's λ: its own, or the scene's where it leaves it out.
fn class_lambdas(row: &PointSummary) -> Vec<f64> {
    let sc = &row.scene;
    sc.suspension
        .as_ref()
        .map(|g| {
            g.classes
                .iter()
                .map(|c| c.viscosity_ratio.unwrap_or(sc.viscosity_ratio))
                .collect()
        })
        .unwrap_or_default()
}
