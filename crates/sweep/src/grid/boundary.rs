//! `boundary.csv`: where a label changes, along either axis. For each axis, each line of
//! neighbours along it (fixed value of the other axis, one start) and each named label, every pair of consecutive
//! decided points whose values differ is one bracket `[low, high]` with the labels on its two
//! sides and the count of undecided points stepped over between them (see [`super::refine`]
//! for "decided"). After refinement these are the narrowest brackets.

use super::point::Point;
use super::refine::{Label, Outcome, RefineAxis, changes, lines};

/// One bracket.
#[derive(Clone, Debug, PartialEq)]
pub struct Bracket {
    /// Axis the label changes along.
    pub axis: RefineAxis,
    /// Value of the other axis.
    pub fixed_value: f64,
    /// Start index of the line.
    pub start: usize,
    /// The label.
    pub label: Label,
    /// Lower end along the axis, and the label there.
    pub low: (f64, String),
    /// Upper end, and the label there.
    pub high: (f64, String),
    /// Points between the ends whose label is not decided (failed, `undetermined` or not
    /// finished): 0 for a bracket of two neighbours.
    pub undecided_between: usize,
}

/// The brackets of `points` along `axis` for `labels`, given each point's outcome.
pub fn brackets(
    points: &[Point],
    axis: RefineAxis,
    labels: &[Label],
    outcome: &dyn Fn(&Point) -> Option<Outcome>,
) -> Vec<Bracket> {
    let mut out = Vec::new();
    for line in lines(points, axis) {
        let outcomes: Vec<Option<Outcome>> = line.iter().map(|p| outcome(p)).collect();
        for &label in labels {
            let values: Vec<Option<&str>> = outcomes
                .iter()
                .map(|o| o.as_ref().and_then(|o| o.decided(label)))
                .collect();
            for (i, j, between) in changes(&values) {
                out.push(Bracket {
                    axis,
                    fixed_value: axis.other().value(line[i]),
                    start: line[i].start_index,
                    label,
                    low: (axis.value(line[i]), values[i].unwrap().to_string()),
                    high: (axis.value(line[j]), values[j].unwrap().to_string()),
                    undecided_between: between,
                });
            }
        }
    }
    out
}

/// `boundary.csv` text: `axis,fixed_axis,fixed_value,label,low,high,label_low,label_high,start,undecided_between`.
pub fn boundary_csv(brackets: &[Bracket]) -> std::io::Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(crate::plot::boundary::BOUNDARY_COLUMNS)?;
    for b in brackets {
        w.write_record([
            b.axis.name().to_string(),
            b.axis.other().name().to_string(),
            b.fixed_value.to_string(),
            b.label.name().to_string(),
            b.low.0.to_string(),
            b.high.0.to_string(),
            b.low.1.clone(),
            b.high.1.clone(),
            b.start.to_string(),
            b.undecided_between.to_string(),
        ])?;
    }
    String::from_utf8(w.into_inner().map_err(|e| e.into_error())?).map_err(std::io::Error::other)
}
