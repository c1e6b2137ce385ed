//! `boundary.csv`: where a label changes along the refined axis. For each line of neighbours
//! (fixed value of the other axis, one start) and each named label, every adjacent pair whose
//! decided values differ is one bracket `[low, high]` with the labels on its two sides (see
//! [`super::refine`] for "decided"). After refinement these are the narrowest brackets.

use super::point::Point;
use super::refine::{Label, Outcome, RefineAxis, lines};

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
        for &label in labels {
            for w in line.windows(2) {
                let (oa, ob) = (outcome(w[0]), outcome(w[1]));
                let (Some(oa), Some(ob)) = (oa, ob) else {
                    continue;
                };
                if let (Some(x), Some(y)) = (oa.decided(label), ob.decided(label)) {
                    if x != y {
                        out.push(Bracket {
                            axis,
                            fixed_value: axis.other().value(w[0]),
                            start: w[0].start_index,
                            label,
                            low: (axis.value(w[0]), x.to_string()),
                            high: (axis.value(w[1]), y.to_string()),
                        });
                    }
                }
            }
        }
    }
    out
}

/// `boundary.csv` text: `axis,fixed_axis,fixed_value,label,low,high,label_low,label_high,start`.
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
        ])?;
    }
    String::from_utf8(w.into_inner().map_err(|e| e.into_error())?).map_err(std::io::Error::other)
}
