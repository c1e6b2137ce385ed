//! The marks of the phase diagram, one encoding per label:
//!
//! * **migration** by the cell's fill — inward blue, outward orange, no net migration
//!   reddish purple (the Okabe–Ito colours, told apart with every common colour-vision
//!   deficiency), undetermined or failed light grey;
//! * **dynamics** by the marker's shape — tumbling a filled circle, tank-treading a filled
//!   triangle, undetermined a hollow diamond; a failed run is a red `×` instead;
//! * a ring around the marker of a point that ended at the vortex centre;
//! * the boundaries as lines: migration solid black, dynamics dashed vermilion over it, so
//!   each stays visible where they coincide.
//!
//! Each data mark is drawn in an ink nothing else uses, and its legend glyph in a twin ink one
//! step up ([`legend_twin`]), so the SVG can be audited by colour: every plot ink has its
//! twin in the legend ([`MARK_CLASSES`]), and the page can take the data marks out by ink and
//! draw them again as interactive elements.

use plotters::prelude::*;

/// A light tint of `c`: `c` mixed with white at `alpha`, opaque, so neighbouring cells meet
/// without a seam.
const fn tint(c: RGBColor, alpha_pct: u32) -> RGBColor {
    const fn mix(x: u8, alpha_pct: u32) -> u8 {
        (255 - (255 - x as u32) * alpha_pct / 100) as u8
    }
    RGBColor(
        mix(c.0, alpha_pct),
        mix(c.1, alpha_pct),
        mix(c.2, alpha_pct),
    )
}

/// Okabe–Ito blue, orange, reddish purple, vermilion.
const BLUE: RGBColor = RGBColor(0x00, 0x72, 0xB2);
const ORANGE: RGBColor = RGBColor(0xE6, 0x9F, 0x00);
const PURPLE: RGBColor = RGBColor(0xCC, 0x79, 0xA7);
const VERMILION: RGBColor = RGBColor(0xD5, 0x5E, 0x00);

/// Cell fills: inward, outward, no net migration, undetermined or failed.
pub const CELL_INKS: [RGBColor; 4] = [
    tint(BLUE, 40),
    tint(ORANGE, 45),
    tint(PURPLE, 45),
    RGBColor(0xE4, 0xE4, 0xE4),
];

// Data-marker inks: used by nothing else in the figure (see the module docs).
pub(super) const INK_TUMBLING: RGBColor = RGBColor(0x10, 0x10, 0x11);

pub(super) const INK_TANK_TREADING: RGBColor = RGBColor(0x10, 0x10, 0x12);

pub(super) const INK_UNDETERMINED: RGBColor = RGBColor(0x10, 0x10, 0x13);

pub(super) const INK_FAILED: RGBColor = RGBColor(0xD7, 0x19, 0x1C);

/// Ring of a centred point (not a marker: the page keeps it).
pub const INK_CENTRED: RGBColor = RGBColor(0x10, 0x10, 0x14);

/// Boundary inks, migration then dynamics (the page draws its own boundary over the map and
/// drops these).
pub const BOUNDARY_INKS: [RGBColor; 2] = [RGBColor(0x11, 0x11, 0x11), VERMILION];

/// Boundary widths (px) and the dynamics dash (px on, px off): the dashed line over the solid
/// one leaves both visible where the two boundaries run together.
pub const BOUNDARY_WIDTH: [u32; 2] = [4, 3];
/// Dash of the dynamics boundary: on, off (px).
pub const DYNAMICS_DASH: (u32, u32) = (7, 5);

/// The four data-marker inks (tumbling, tank-treading, undetermined, failed): an overlay that
/// redraws the markers (the HTML page) drops the SVG elements drawn in these.
pub const MARKER_INKS: [RGBColor; 4] = [
    INK_TUMBLING,
    INK_TANK_TREADING,
    INK_UNDETERMINED,
    INK_FAILED,
];

/// Every class of mark the plot draws, with the ink it is drawn in: the legend draws each in
/// [`legend_twin`] of it (the cells in their own ink: the page keeps them).
pub const MARK_CLASSES: [(&str, RGBColor); 11] = [
    ("inward cell", CELL_INKS[0]),
    ("outward cell", CELL_INKS[1]),
    ("no-net-migration cell", CELL_INKS[2]),
    ("undetermined or failed cell", CELL_INKS[3]),
    ("tumbling marker", INK_TUMBLING),
    ("tank-treading marker", INK_TANK_TREADING),
    ("dynamics-undetermined marker", INK_UNDETERMINED),
    ("failed marker", INK_FAILED),
    ("centred ring", INK_CENTRED),
    ("migration boundary", BOUNDARY_INKS[0]),
    ("dynamics boundary", BOUNDARY_INKS[1]),
];

/// The legend's ink for a mark drawn in `ink`: the same for a cell, else one red step up
/// (no plot ink has a red channel that a twin's could take: the markers' are 0x10).
pub fn legend_twin(ink: RGBColor) -> RGBColor {
    if CELL_INKS.contains(&ink) {
        ink
    } else {
        RGBColor(ink.0 + 1, ink.1, ink.2)
    }
}

/// What a plotted point contributes to its cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Region {
    Inward,
    Outward,
    NoMigration,
    Neutral,
}

pub(super) fn region_ink(r: Region) -> RGBColor {
    match r {
        Region::Inward => CELL_INKS[0],
        Region::Outward => CELL_INKS[1],
        Region::NoMigration => CELL_INKS[2],
        Region::Neutral => CELL_INKS[3],
    }
}

/// Marker geometry in pixels about the point, at full size (`s` = 1; a dense map shrinks
/// them to fit its spacing).
pub(super) fn circle_marker<C: Color>(ink: &C, s: f64) -> Circle<(i32, i32), i32> {
    Circle::new((0, 0), px(5.0, s), ink.filled())
}

pub(super) fn triangle_marker<C: Color>(ink: &C, s: f64) -> Polygon<(i32, i32)> {
    let pts = [(0.0, -7.0), (6.0, 4.0), (-6.0, 4.0)];
    Polygon::new(
        pts.iter()
            .map(|&(x, y)| (px(x, s), px(y, s)))
            .collect::<Vec<_>>(),
        ink.filled(),
    )
}

/// Hollow diamond as one polyline starting and ending at the top (no visible seam).
pub(super) fn diamond_marker<C: Color>(ink: &C, s: f64) -> PathElement<(i32, i32)> {
    let h = px(6.0, s);
    PathElement::new(
        vec![(0, -h), (h, 0), (0, h), (-h, 0), (0, -h)],
        ink.stroke_width(2),
    )
}

/// `×` as one polyline: one diagonal, back to the centre, the other diagonal.
pub(super) fn cross_marker<C: Color>(ink: &C, s: f64) -> PathElement<(i32, i32)> {
    let h = px(6.0, s).max(2);
    PathElement::new(
        vec![(-h, -h), (h, h), (0, 0), (-h, h), (h, -h)],
        ink.stroke_width(if s < 0.7 { 2 } else { 3 }),
    )
}

/// A tumbling point on a map too dense for shapes: a dot of 1 px radius.
pub(super) fn dot<C: Color>(ink: &C) -> Circle<(i32, i32), i32> {
    Circle::new((0, 0), 1, ink.filled())
}

/// The ring around a centred point's marker.
pub(super) fn ring<C: Color>(ink: &C, s: f64) -> Circle<(i32, i32), i32> {
    Circle::new((0, 0), px(9.0, s), ink.stroke_width(2))
}

fn px(v: f64, s: f64) -> i32 {
    (v * s).round() as i32
}
