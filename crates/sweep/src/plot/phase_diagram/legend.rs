//! The legend strip right of the map: one row per class of mark the figure draws, each glyph
//! in its mark's legend twin ink ([`super::marks::legend_twin`]), so that a test can check
//! from the SVG alone that every mark drawn has its entry.

use super::marks::*;
use super::{Kind, LEGEND_WIDTH};
use crate::plot::svg::FONT;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// One legend row's glyph.
#[derive(Clone, Copy)]
enum Glyph {
    Cell(usize),
    Circle,
    Triangle,
    Diamond,
    Ring,
    Dot,
    Cross,
    Boundary(usize),
    Note,
}

/// What the figure drew, for its legend.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Drawn {
    /// Boundary lines drawn: migration, dynamics.
    pub boundary: [bool; 2],
    /// Marker scale (1 full size; 0: left out, the points too dense).
    pub marker_scale: f64,
}

/// The rows of a figure of `kind` that drew `drawn`.
fn rows(kind: Kind, drawn: Drawn) -> Vec<(Glyph, &'static str)> {
    let mut rows = Vec::new();
    if kind == Kind::Labels {
        rows.extend([
            (Glyph::Cell(0), "inward"),
            (Glyph::Cell(1), "outward"),
            (Glyph::Cell(2), "no net migration"),
            (Glyph::Cell(3), "undetermined or failed"),
        ]);
        if drawn.marker_scale > 0.0 {
            rows.extend([
                (Glyph::Circle, "tumbling"),
                (Glyph::Triangle, "tank-treading"),
                (Glyph::Diamond, "dynamics undetermined"),
                (Glyph::Ring, "ended at the centre"),
            ]);
        } else {
            rows.extend([
                (Glyph::Dot, "tumbling: a dot each"),
                (Glyph::Note, "no mark: tank-treading or"),
                (Glyph::Note, "undetermined (too dense"),
                (Glyph::Note, "for shapes)"),
            ]);
        }
    } else {
        rows.push((Glyph::Cell(3), "no rate fitted"));
    }
    rows.push((Glyph::Cross, "failed run"));
    for (k, label) in ["migration boundary", "dynamics boundary"]
        .iter()
        .enumerate()
    {
        if drawn.boundary[k] {
            rows.push((Glyph::Boundary(k), label));
        }
    }
    rows
}

/// The legend of a figure of `kind` that drew `drawn`, in pixel coordinates of the strip;
/// the rate figure's colour bar below it.
pub(super) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    kind: Kind,
    drawn: Drawn,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (x0, y0, row_h) = (8, 20, 30);
    let rows = rows(kind, drawn);
    let (w, h) = (LEGEND_WIDTH as i32 - 22, row_h * rows.len() as i32 + 14);
    area.draw(&Rectangle::new(
        [(x0, y0), (x0 + w, y0 + h)],
        RGBColor(0x60, 0x60, 0x60).stroke_width(1),
    ))?;
    let font = (FONT, 17).into_font();
    let gx = x0 + 20; // glyph centre
    for (i, (glyph, label)) in rows.iter().enumerate() {
        let cy = y0 + 7 + row_h * i as i32 + row_h / 2;
        draw_glyph(area, *glyph, (gx, cy))?;
        let x = if matches!(glyph, Glyph::Note) {
            x0 + 8
        } else {
            gx + 20
        };
        area.draw(&Text::new(
            *label,
            (x, cy),
            font.color(&BLACK).pos(Pos::new(HPos::Left, VPos::Center)),
        ))?;
    }
    if kind == Kind::Rates {
        super::rate_scale::draw_colour_bar(area, x0 + 2, y0 + h + 24)?;
    }
    Ok(())
}

/// One glyph centred at `(gx, cy)`, in the legend twin of its mark's ink.
fn draw_glyph<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    glyph: Glyph,
    (gx, cy): (i32, i32),
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let at = |dy: i32| EmptyElement::at((gx, cy + dy));
    match glyph {
        Glyph::Cell(k) => area.draw(&Rectangle::new(
            [(gx - 10, cy - 8), (gx + 10, cy + 8)],
            legend_twin(CELL_INKS[k]).filled(),
        )),
        Glyph::Circle => area.draw(&(at(0) + circle_marker(&legend_twin(INK_TUMBLING), 1.0))),
        Glyph::Triangle => {
            area.draw(&(at(1) + triangle_marker(&legend_twin(INK_TANK_TREADING), 1.0)))
        }
        Glyph::Diamond => area.draw(&(at(0) + diamond_marker(&legend_twin(INK_UNDETERMINED), 1.0))),
        Glyph::Ring => {
            area.draw(&(at(0) + circle_marker(&legend_twin(INK_TUMBLING), 1.0)))?;
            area.draw(&(at(0) + ring(&legend_twin(INK_CENTRED), 1.0)))
        }
        Glyph::Dot => area.draw(&(at(0) + dot(&legend_twin(INK_TUMBLING)))),
        Glyph::Cross => area.draw(&(at(0) + cross_marker(&legend_twin(INK_FAILED), 1.0))),
        Glyph::Boundary(k) => {
            let ink = legend_twin(BOUNDARY_INKS[k]);
            let line = vec![(gx - 12, cy), (gx + 12, cy)];
            let style = ink.stroke_width(BOUNDARY_WIDTH[k]);
            if k == 1 {
                let (on, off) = DYNAMICS_DASH;
                area.draw(&plotters::element::DashedPathElement::new(
                    line, on as i32, off as i32, style,
                ))
            } else {
                area.draw(&PathElement::new(line, style))
            }
        }
        Glyph::Note => Ok(()),
    }
}
