//! `boundary.csv`: where a label changes, along either map axis. For each axis, each line of
//! neighbours along it (fixed value of the other axis and of every facet axis, one start) and
//! each named label, every pair of consecutive
//! decided points whose values differ is one bracket `[low, high]` with the labels on its two
//! sides and the count of undecided points stepped over between them (see [`super::refine`]
//! for "decided"). After refinement these are the narrowest brackets.
//!
//! Written by [`boundary_csv`] from the [`LabelChange`]s [`brackets`] finds; read back as
//! [`Bracket`] rows by [`read_boundary_on`] for the phase diagram and the page.

use crate::policy::refine::{Decided, Label, Outcome, RefineAxis, changes, lines};
use crate::spec::Point;
use crate::spec::fields::{CAPILLARY, Facet, VISCOSITY_RATIO};
use std::io;
use std::path::Path;

/// One bracket.
#[derive(Clone, Debug, PartialEq)]
pub struct LabelChange {
    /// Axis the label changes along.
    pub axis: RefineAxis,
    /// The map's other axis, and its value on this line.
    pub fixed_axis: RefineAxis,
    /// Its value on this line.
    pub fixed_value: f64,
    /// The line's facet (its value of every facet axis; empty without facets).
    pub facet: Facet,
    /// Start index of the line.
    pub start: usize,
    /// The label.
    pub label: Label,
    /// Lower end along the axis, and the label there.
    pub low: (f64, Decided),
    /// Upper end, and the label there.
    pub high: (f64, Decided),
    /// Points between the ends whose label is not decided (failed, `undetermined` or not
    /// finished): 0 for a bracket of two neighbours.
    pub undecided_between: usize,
}

/// The brackets of `points` along `axis` (at fixed values of the map's other axis `fixed` and
/// of the facet axes `facet_paths`) for `labels`, given each point's outcome.
pub fn brackets(
    points: &[Point],
    axis: &RefineAxis,
    fixed: &RefineAxis,
    facet_paths: &[String],
    labels: &[Label],
    outcome: &dyn Fn(&Point) -> Option<Outcome>,
) -> Vec<LabelChange> {
    let lines = lines(points, axis);
    brackets_of_lines(&lines, axis, fixed, facet_paths, labels, outcome)
}

/// [`brackets`] of the lines along `axis` that [`lines`] made (computed once where the same
/// points' brackets are found many times). Cost O(points) outcomes.
pub fn brackets_of_lines(
    lines: &[Vec<&Point>],
    axis: &RefineAxis,
    fixed: &RefineAxis,
    facet_paths: &[String],
    labels: &[Label],
    outcome: &dyn Fn(&Point) -> Option<Outcome>,
) -> Vec<LabelChange> {
    let mut out = Vec::new();
    for line in lines {
        let outcomes: Vec<Option<Outcome>> = line.iter().map(|p| outcome(p)).collect();
        for &label in labels {
            let values: Vec<Option<Decided>> = outcomes
                .iter()
                .map(|o| o.as_ref().and_then(|o| o.decided(label)))
                .collect();
            for (i, j, between) in changes(&values) {
                out.push(LabelChange {
                    axis: axis.clone(),
                    fixed_axis: fixed.clone(),
                    fixed_value: fixed.value(line[i]),
                    facet: Facet::of(&line[i].scene, facet_paths),
                    start: line[i].start_index,
                    label,
                    low: (axis.value(line[i]), values[i].unwrap()),
                    high: (axis.value(line[j]), values[j].unwrap()),
                    undecided_between: between,
                });
            }
        }
    }
    out
}

/// `boundary.csv` text: `axis,fixed_axis,fixed_value,label,low,high,label_low,label_high,start,undecided_between`,
/// then a column per facet axis (named by its path, `facet_paths`) with the line's value.
pub fn boundary_csv(brackets: &[LabelChange], facet_paths: &[String]) -> std::io::Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut head: Vec<&str> = BOUNDARY_COLUMNS.to_vec();
    head.extend(facet_paths.iter().map(String::as_str));
    w.write_record(head)?;
    for b in brackets {
        let mut row = vec![
            b.axis.name().to_string(),
            b.fixed_axis.name().to_string(),
            crate::number::show(b.fixed_value),
            b.label.name().to_string(),
            crate::number::show(b.low.0),
            crate::number::show(b.high.0),
            b.low.1.name().to_string(),
            b.high.1.name().to_string(),
            b.start.to_string(),
            b.undecided_between.to_string(),
        ];
        row.extend(b.facet.0.iter().map(|(_, v)| crate::number::show(*v)));
        w.write_record(row)?;
    }
    String::from_utf8(w.into_inner().map_err(|e| e.into_error())?).map_err(std::io::Error::other)
}

/// The columns of `boundary.csv`, in order: along `axis` at `fixed_axis` = `fixed_value`,
/// `label` changes from `label_low` (at `low`) to `label_high` (at `high`); `start` is the
/// index of the start the line of points belongs to; `undecided_between` counts the points
/// between `low` and `high` whose label is not decided (a run failed at the top of its
/// escalation ladder): the change lies in the bracket, but no point inside tells where. The
/// readers need the first eight (a file without the last two still draws).
pub const BOUNDARY_COLUMNS: [&str; 10] = [
    "axis",
    "fixed_axis",
    "fixed_value",
    "label",
    "low",
    "high",
    "label_low",
    "label_high",
    "start",
    "undecided_between",
];

/// One row of `boundary.csv`: along `axis` at `fixed_axis` = `fixed_value`, `label` changes
/// from `label_low` (at `low`) to `label_high` (at `high`).
#[derive(Debug, Clone, PartialEq)]
pub struct Bracket {
    /// The axis the label changes along (`viscosity_ratio` or `capillary`).
    pub axis: String,
    /// The other axis.
    pub fixed_axis: String,
    /// Its value on this line.
    pub fixed_value: f64,
    /// The label.
    pub label: Label,
    /// Lower end along `axis`.
    pub low: f64,
    /// Upper end along `axis`.
    pub high: f64,
    /// The label at `low`.
    pub label_low: Decided,
    /// The label at `high`.
    pub label_high: Decided,
    /// The start the line belongs to (0 where the file has no `start` column).
    pub start: usize,
    /// Whether `axis` is the map's y axis (the bracket is vertical); else it is its x axis.
    pub along_y: bool,
}

impl Bracket {
    /// (x, y) of the two ends on the map.
    pub fn ends(&self) -> Option<((f64, f64), (f64, f64))> {
        Some(if self.along_y {
            ((self.fixed_value, self.low), (self.fixed_value, self.high))
        } else {
            ((self.low, self.fixed_value), (self.high, self.fixed_value))
        })
    }
}

/// `boundary.csv` of a map over Ca and λ ([`read_boundary_on`] with the default axes).
pub fn read_boundary(path: &Path) -> io::Result<Vec<Bracket>> {
    read_boundary_on(path, (CAPILLARY, VISCOSITY_RATIO))
}

/// `boundary.csv` by column name, the brackets along one axis of the map over `(x, y)` (paths) at a fixed
/// value of the other (rows along other axes are left out); no file, no brackets. Rows with a
/// bad number are skipped.
pub fn read_boundary_on(path: &Path, (x, y): (&str, &str)) -> io::Result<Vec<Bracket>> {
    if !path.exists() {
        return Ok(Vec::new());
    }
    let mut r = csv::Reader::from_path(path).map_err(io::Error::other)?;
    let h = r.headers().map_err(io::Error::other)?.clone();
    let col = |n: &str| {
        h.iter()
            .position(|c| c == n)
            .ok_or_else(|| io::Error::other(format!("{}: no column {n}", path.display())))
    };
    let c: Vec<usize> = BOUNDARY_COLUMNS[..8]
        .iter()
        .map(|n| col(n))
        .collect::<io::Result<_>>()?;
    let start = h.iter().position(|c| c == "start");
    let mut out = Vec::new();
    for rec in r.records() {
        let rec = rec.map_err(io::Error::other)?;
        let s = |i: usize| rec.get(c[i]).unwrap_or("").trim().to_string();
        let f = |i: usize| {
            s(i).parse::<f64>()
                .ok()
                .filter(|v| v.is_finite() && *v > 0.0)
        };
        let (Some(fixed_value), Some(low), Some(high)) = (f(2), f(4), f(5)) else {
            continue;
        };
        let along_y = match (s(0), s(1)) {
            (a, b) if a == y && b == x => true,
            (a, b) if a == x && b == y => false,
            _ => continue,
        };
        // A row whose labels this build does not know is not drawn.
        let Some(label) = Label::parse(&s(3)) else {
            continue;
        };
        let (Some(label_low), Some(label_high)) =
            (Decided::parse(label, &s(6)), Decided::parse(label, &s(7)))
        else {
            continue;
        };
        out.push(Bracket {
            axis: s(0),
            fixed_axis: s(1),
            fixed_value,
            label,
            low,
            high,
            label_low,
            label_high,
            start: start
                .and_then(|i| rec.get(i))
                .and_then(|v| v.trim().parse().ok())
                .unwrap_or(0),
            along_y,
        });
    }
    Ok(out)
}
