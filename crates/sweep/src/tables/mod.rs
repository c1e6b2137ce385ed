//! Rebuilding a sweep's tables from its settled, verified points: `summary.csv`, `timing.csv`
//! and `boundary.csv` at the sweep's root (every point, a column per axis beyond Ca and λ), and,
//! for a sweep with facet axes, the same per facet under `facets/<label>/` (the points of one
//! value of every facet axis: one map). Each file is written whole to a temporary name and
//! renamed, so a reader never sees half a table.

pub mod boundary;
pub mod current;
pub mod summary;

use crate::folder::{is_settled, standing};
use crate::policy::refine;
use crate::run::stored;
use crate::spec::SweepSpec;
use crate::spec::fields::{self, Facet};

use crate::atomic::write_bytes_atomic;
use crate::run::PointSummary;
use crate::spec::Point;
use std::path::{Path, PathBuf};

/// `facets/<label>/` of a facet.
pub fn facet_dir(root: &Path, facet: &Facet) -> PathBuf {
    root.join("facets").join(facet.label())
}

/// Rebuilds the tables (see the module docs) from every settled, verified point, in order;
/// returns their summaries.
pub fn write_table(
    root: &Path,
    spec: &SweepSpec,
    points: &[Point],
) -> std::io::Result<Vec<PointSummary>> {
    let rows = finished_points(root, spec, points);
    let axes = spec.axes_values().map_err(std::io::Error::other)?;
    let facet_paths = spec.facet_paths(&axes);
    let extra: Vec<String> = axes
        .iter()
        .map(|a| a.path.clone())
        .filter(|p| p != fields::CAPILLARY && p != fields::VISCOSITY_RATIO)
        .collect();
    // Brackets along both map axes (a refined one's narrowed, the other's at the grid's
    // spacing), for the refined labels, or both without refinement.
    let labels = match &spec.refine {
        Some(r) => r.labels.clone(),
        None => vec![refine::Label::Migration, refine::Label::Dynamics],
    };
    let outcome = |p: &Point| {
        rows.iter()
            .find(|r| r.key == p.key)
            .map(|r| refine::Outcome::of(&r.summary))
    };
    let map = spec.map_axes();
    let (x, y) = (refine::RefineAxis(map.x), refine::RefineAxis(map.y));
    let brackets: Vec<boundary::LabelChange> = [(&y, &x), (&x, &y)]
        .into_iter()
        .flat_map(|(along, fixed)| {
            boundary::brackets(points, along, fixed, &facet_paths, &labels, &outcome)
        })
        .collect();
    let write = |dir: &Path, rows: &[summary::Row], brackets: &[boundary::LabelChange]| {
        std::fs::create_dir_all(dir)?;
        write_bytes_atomic(
            &dir.join("summary.csv"),
            summary::summary_csv(rows, &extra)?.as_bytes(),
        )?;
        write_bytes_atomic(
            &dir.join("timing.csv"),
            summary::timing_csv(rows, &extra)?.as_bytes(),
        )?;
        write_bytes_atomic(
            &dir.join("boundary.csv"),
            boundary::boundary_csv(brackets, &facet_paths)?.as_bytes(),
        )
    };
    write(root, &rows, &brackets)?;
    if !facet_paths.is_empty() {
        for facet in spec.facets().map_err(std::io::Error::other)? {
            let in_facet: Vec<summary::Row> = rows
                .iter()
                .filter(|r| facet.holds(&r.summary.scene))
                .cloned()
                .collect();
            let facet_brackets: Vec<boundary::LabelChange> = brackets
                .iter()
                .filter(|b| b.facet == facet)
                .cloned()
                .collect();
            write(&facet_dir(root, &facet), &in_facet, &facet_brackets)?;
        }
    }
    Ok(rows.into_iter().map(|r| r.summary).collect())
}

/// The settled points' summaries, in order, as table rows.
pub fn finished_points(root: &Path, spec: &SweepSpec, points: &[Point]) -> Vec<summary::Row> {
    points
        .iter()
        .filter_map(|p| {
            let c = standing(root, p, spec);
            if !is_settled(&c) {
                return None;
            }
            match c.stored {
                stored::Stored::Finished(s) => Some(summary::Row {
                    key: p.key.clone(),
                    start: p.start_index,
                    round: p.round,
                    summary: *s,
                }),
                _ => None,
            }
        })
        .collect()
}
