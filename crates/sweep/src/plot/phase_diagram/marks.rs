//! The marks of the phase diagram: region colours, marker glyphs and their inks (each data
//! mark in an ink nothing else uses, so the SVG can be audited by colour), the ring of a
//! centred point and the boundary inks.

use plotters::prelude::*;

pub(super) const INWARD: RGBColor = RGBColor(0x7B, 0x32, 0x94);

pub(super) const OUTWARD: RGBColor = RGBColor(0x00, 0x88, 0x37);

pub(super) const NEUTRAL: RGBColor = RGBColor(0xA0, 0xA0, 0xA0);

pub(super) const NO_MIGRATION: RGBColor = RGBColor(0xE6, 0xA8, 0x17);

pub(super) const REGION_ALPHA: f64 = 0.32;

pub(super) const NEUTRAL_ALPHA: f64 = 0.15;

// Data-marker inks: used by nothing else in the figure (see the module docs).
pub(super) const INK_TUMBLING: RGBColor = RGBColor(0x10, 0x10, 0x11);

pub(super) const INK_TANK_TREADING: RGBColor = RGBColor(0x10, 0x10, 0x12);

pub(super) const INK_UNDETERMINED: RGBColor = RGBColor(0x10, 0x10, 0x13);

pub(super) const INK_FAILED: RGBColor = RGBColor(0xD7, 0x19, 0x1C);

/// Ring of a centred point (not a marker: the page keeps it).
pub const INK_CENTRED: RGBColor = RGBColor(0x10, 0x10, 0x14);

/// Boundary inks, migration then dynamics (the page draws its own boundary over the map and
/// drops these).
pub const BOUNDARY_INKS: [RGBColor; 2] = [RGBColor(0xE6, 0x61, 0x01), RGBColor(0x1F, 0x5F, 0xA8)];

/// The four data-marker inks (tumbling, tank-treading, undetermined, failed): an overlay that
/// redraws the markers (the HTML page) drops the SVG elements drawn in these.
pub const MARKER_INKS: [RGBColor; 4] = [
    INK_TUMBLING,
    INK_TANK_TREADING,
    INK_UNDETERMINED,
    INK_FAILED,
];

// Legend glyph inks.
pub(super) const LEGEND_INK: RGBColor = RGBColor(0x00, 0x00, 0x00);

pub(super) const LEGEND_RED: RGBColor = RGBColor(0xD7, 0x19, 0x1D);

/// What a plotted point contributes to its region cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Region {
    Inward,
    Outward,
    NoMigration,
    Neutral,
}

pub(super) fn region_style(r: Region) -> ShapeStyle {
    match r {
        Region::Inward => INWARD.mix(REGION_ALPHA).filled(),
        Region::Outward => OUTWARD.mix(REGION_ALPHA).filled(),
        Region::NoMigration => NO_MIGRATION.mix(REGION_ALPHA).filled(),
        Region::Neutral => NEUTRAL.mix(NEUTRAL_ALPHA).filled(),
    }
}

// Marker geometry in pixels, relative to the point.
pub(super) const CIRCLE_R: i32 = 5;

pub(super) const TRIANGLE: [(i32, i32); 3] = [(0, -7), (6, 4), (-6, 4)];

pub(super) const SQUARE_H: i32 = 5;

pub(super) const CROSS_H: i32 = 6;

pub(super) fn circle_marker<C: Color>(ink: &C) -> Circle<(i32, i32), i32> {
    Circle::new((0, 0), CIRCLE_R, ink.filled())
}

pub(super) fn triangle_marker<C: Color>(ink: &C) -> Polygon<(i32, i32)> {
    Polygon::new(TRIANGLE.to_vec(), ink.filled())
}

/// Hollow square as one polyline starting and ending mid-edge (no visible seam).
pub(super) fn square_marker<C: Color>(ink: &C) -> PathElement<(i32, i32)> {
    let h = SQUARE_H;
    PathElement::new(
        vec![(0, -h), (h, -h), (h, h), (-h, h), (-h, -h), (0, -h)],
        ink.stroke_width(2),
    )
}

/// `×` as one polyline: one diagonal, back to the centre, the other diagonal.
pub(super) fn cross_marker<C: Color>(ink: &C) -> PathElement<(i32, i32)> {
    let h = CROSS_H;
    PathElement::new(
        vec![(-h, -h), (h, h), (0, 0), (-h, h), (h, -h)],
        ink.stroke_width(3),
    )
}

/// The ring around a centred point's marker.
pub(super) fn ring<C: Color>(ink: &C) -> Circle<(i32, i32), i32> {
    Circle::new((0, 0), 9, ink.stroke_width(2))
}

/// Legend inks of the boundary lines: one blue step off the drawn ones, so the drawn lines
/// stay countable by ink.
pub(super) fn legend_boundary_ink(k: usize) -> RGBColor {
    let c = BOUNDARY_INKS[k];
    RGBColor(c.0, c.1, c.2 ^ 1)
}
