//! Rebuilding a sweep's tables from its settled, verified points: `summary.csv`, `timing.csv`
//! and `boundary.csv` at the sweep's root (every point, a column per axis beyond Ca and λ), and,
//! for a sweep with facet axes, the same per facet under `facets/<label>/` (the points of one
//! value of every facet axis: one map). Each file is written whole to a temporary name and
//! renamed, so a reader never sees half a table. The rows come from a process's [`Ledger`] of
//! verified, settled points: writing the tables reads no point's files, and costs
//! O(points) look-ups and O(rows) of CSV.

pub mod boundary;
pub mod crowd;
pub mod current;
pub mod summary;

use crate::folder::Ledger;
use crate::policy::refine;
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

/// Writes the tables (see the module docs) of the settled points of `points` that `ledger`
/// knows, in order; returns their summaries. [`Tables`] does the same for a process that
/// writes them many times over one set of points.
pub fn write_table(
    root: &Path,
    spec: &SweepSpec,
    points: &[Point],
    ledger: &Ledger,
) -> std::io::Result<Vec<PointSummary>> {
    Tables::new(spec, points)?.write(root, ledger)
}

/// The tables of one set of points, with what depends on the points alone worked out once:
/// the lines of neighbours along both map axes and each point's facet (a scene
/// serialisation each), so that each [`Tables::write`] costs O(points) look-ups and O(rows)
/// of CSV.
pub struct Tables<'a> {
    points: &'a [Point],
    /// The axes beyond Ca and λ (a column each).
    extra: Vec<String>,
    /// The facet axes.
    facet_paths: Vec<String>,
    /// The labels whose brackets are listed.
    labels: Vec<refine::Label>,
    /// (along, fixed, the lines along `along`) for both map axes.
    lines: Vec<(refine::RefineAxis, refine::RefineAxis, Vec<Vec<&'a Point>>)>,
    /// Each facet and the indices of its points (the one empty facet without facet axes).
    facets: Vec<(Facet, Vec<usize>)>,
}

impl<'a> Tables<'a> {
    /// The tables of `points` (a sweep's, in order). Cost: O(points) scene serialisations.
    pub fn new(spec: &SweepSpec, points: &'a [Point]) -> std::io::Result<Self> {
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
        let map = spec.map_axes();
        let (x, y) = (refine::RefineAxis(map.x), refine::RefineAxis(map.y));
        let lines = [(y.clone(), x.clone()), (x, y)]
            .into_iter()
            .map(|(along, fixed)| {
                let l = refine::lines(points, &along);
                (along, fixed, l)
            })
            .collect();
        let mut facets: Vec<(Facet, Vec<usize>)> = Vec::new();
        if !facet_paths.is_empty() {
            let of: Vec<Facet> = points
                .iter()
                .map(|p| Facet::of(&p.scene, &facet_paths))
                .collect();
            for facet in spec.facets().map_err(std::io::Error::other)? {
                let members = (0..points.len()).filter(|&i| of[i] == facet).collect();
                facets.push((facet, members));
            }
        }
        Ok(Self {
            points,
            extra,
            facet_paths,
            labels,
            lines,
            facets,
        })
    }

    /// Writes the tables of the points `ledger` knows settled (see the module docs); returns
    /// their summaries, in order.
    pub fn write(&self, root: &Path, ledger: &Ledger) -> std::io::Result<Vec<PointSummary>> {
        let outcome = |p: &Point| ledger.outcome(p);
        let brackets: Vec<boundary::LabelChange> = self
            .lines
            .iter()
            .flat_map(|(along, fixed, lines)| {
                boundary::brackets_of_lines(
                    lines,
                    along,
                    fixed,
                    &self.facet_paths,
                    &self.labels,
                    &outcome,
                )
            })
            .collect();
        let rows = finished_points(self.points, ledger);
        self.write_in(root, &rows, &brackets)?;
        for (facet, members) in &self.facets {
            let in_facet: Vec<summary::Row> = members
                .iter()
                .filter_map(|&i| row_of(&self.points[i], ledger))
                .collect();
            let facet_brackets: Vec<boundary::LabelChange> = brackets
                .iter()
                .filter(|b| b.facet == *facet)
                .cloned()
                .collect();
            self.write_in(&facet_dir(root, facet), &in_facet, &facet_brackets)?;
        }
        Ok(rows.into_iter().map(|r| r.summary).collect())
    }

    /// The three tables of `rows` and `brackets` in `dir`.
    fn write_in(
        &self,
        dir: &Path,
        rows: &[summary::Row],
        brackets: &[boundary::LabelChange],
    ) -> std::io::Result<()> {
        std::fs::create_dir_all(dir)?;
        write_bytes_atomic(
            &dir.join("summary.csv"),
            summary::summary_csv(rows, &self.extra)?.as_bytes(),
        )?;
        write_bytes_atomic(
            &dir.join("timing.csv"),
            summary::timing_csv(rows, &self.extra)?.as_bytes(),
        )?;
        write_bytes_atomic(
            &dir.join("boundary.csv"),
            boundary::boundary_csv(brackets, &self.facet_paths)?.as_bytes(),
        )
    }
}

/// A settled point's table row.
fn row_of(p: &Point, ledger: &Ledger) -> Option<summary::Row> {
    ledger.get(&p.key).map(|s| summary::Row {
        key: p.key.clone(),
        start: p.start_index,
        round: p.round,
        summary: s.clone(),
    })
}

/// The settled points' summaries, in order, as table rows.
pub fn finished_points(points: &[Point], ledger: &Ledger) -> Vec<summary::Row> {
    points.iter().filter_map(|p| row_of(p, ledger)).collect()
}
