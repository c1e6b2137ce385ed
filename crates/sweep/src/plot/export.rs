//! One drawing, three formats: every figure is drawn once, as SVG (plotters), and written
//! beside it as PDF and PNG from that same SVG, so the three can never disagree. LaTeX wants
//! PDF (vectors, real selectable text), slides and issue trackers want PNG; the SVG stays the
//! source and what the interactive page embeds.
//!
//! Pure Rust, no system library (no cairo, no Inkscape): usvg parses the SVG once, resvg
//! rasterises it (PNG at [`PNG_SCALE`] × the SVG's pixel size, on white), svg2pdf writes one
//! page the SVG's size at 96 px to the inch (1 px = 0.75 pt: an 820 × 760 px figure is a
//! 615 × 570 pt page) with the text as text, its glyphs subset from a system font.
//!
//! Fonts are the system's, loaded once per process ([`fonts`]); SVG's `sans-serif` (what every
//! figure here uses) is DejaVu Sans where installed, else Liberation Sans, else the first font
//! found. With no font at all the files are still written but carry no text: the command
//! says so once ([`font_warning`]).
//!
//! Point figures (`points/<key>/trajectory.svg`, thousands in a large sweep) stay SVG only:
//! they are seen in the page, and three formats would triple a sweep's last step.

use crate::atomic::write_derived_atomic;
use resvg::tiny_skia;
use resvg::usvg::{self, fontdb};
use std::io;
use std::path::Path;
use std::sync::{Arc, OnceLock};

/// Pixels of the PNG per pixel of the SVG: sharp on a high-density screen or a projector.
pub const PNG_SCALE: f32 = 2.0;

/// PDF points per SVG pixel (CSS: 96 px and 72 pt to the inch).
pub const PT_PER_PX: f32 = 0.75;

/// The sans-serif fonts wanted, best first.
const PREFERRED_SANS: [&str; 2] = ["DejaVu Sans", "Liberation Sans"];

/// What the files lack when the system has no font.
const NO_FONT: &str = "no system font found: the PNG and PDF carry no text; install a font (Debian: fonts-dejavu-core)";

/// A file format a figure is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// The drawing itself (`.svg`).
    Svg,
    /// Vector page with real text (`.pdf`), for LaTeX.
    Pdf,
    /// Raster at [`PNG_SCALE`] × (`.png`), for slides and issue trackers.
    Png,
}

impl Format {
    /// Every format, in the order they are written: what `--format` defaults to.
    pub const ALL: [Format; 3] = [Format::Svg, Format::Pdf, Format::Png];

    /// The allowed names, as an error message lists them.
    pub const NAMES: &'static str = "svg, pdf, png";

    /// Its name on the command line, which is also the file extension.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Svg => "svg",
            Format::Pdf => "pdf",
            Format::Png => "png",
        }
    }

    /// A comma-separated list (`"svg,pdf,png"`; case and spaces around names ignored, a
    /// repeated name kept once). An unknown or empty entry is refused with a message naming
    /// it and the allowed values (the caller adds the list and the flag). Cost: linear in the
    /// list.
    pub fn parse_list(list: &str) -> Result<Vec<Format>, String> {
        let mut formats = Vec::new();
        for name in list.split(',').map(str::trim) {
            let allowed = Format::NAMES;
            let known = Format::ALL
                .into_iter()
                .find(|f| f.extension().eq_ignore_ascii_case(name));
            match known {
                Some(f) if !formats.contains(&f) => formats.push(f),
                Some(_) => {}
                None if name.is_empty() => {
                    return Err(format!("an empty entry (allowed: {allowed})"));
                }
                None => return Err(format!("unknown format {name:?} (allowed: {allowed})")),
            }
        }
        Ok(formats)
    }
}

/// Writes the figure `svg` in each of `formats`: `svg_path` itself for [`Format::Svg`],
/// `svg_path.with_extension("pdf")` and `.png` beside it for the others; each file atomically
/// (a temporary name in the same folder, then a rename: a reader never sees half a file),
/// without an fsync, since a figure is drawn again from the tables whenever asked
/// ([`write_derived_atomic`]). A file of a format not asked for is left as it is.
///
/// Cost: the SVG's bytes for SVG; for PDF or PNG one parse of the SVG with its text laid out
/// (shared by both; the first call of the process also loads the system fonts, [`fonts`]),
/// then for the PDF the page and the subset fonts, for the PNG rasterising and encoding
/// 4 × the SVG's pixels. About 0.1–0.2 s a phase diagram in all (docs/outputs.md).
pub fn write_formats(svg_path: &Path, svg: &str, formats: &[Format]) -> io::Result<()> {
    if formats.contains(&Format::Svg) {
        write_derived_atomic(svg_path, svg.as_bytes())?;
    }
    let pdf = formats.contains(&Format::Pdf);
    let png = formats.contains(&Format::Png);
    if !pdf && !png {
        return Ok(());
    }
    let tree = parse(svg)?;
    if pdf {
        write_derived_atomic(&svg_path.with_extension("pdf"), &tree_to_pdf(&tree)?)?;
    }
    if png {
        write_derived_atomic(&svg_path.with_extension("png"), &tree_to_png(&tree)?)?;
    }
    Ok(())
}

/// The one warning of a command that writes `formats`: that the system has no font, so its
/// PDFs and PNGs have no text; `None` when it has one or only SVG is written. The command
/// prints it once, however many figures it wrote. Cost: loads the fonts if not yet loaded.
pub fn font_warning(formats: &[Format]) -> Option<&'static str> {
    let rendered = formats.iter().any(|f| *f != Format::Svg);
    (rendered && fonts().family.is_none()).then_some(NO_FONT)
}

/// The PDF of `svg`: one page of its size in pt (1 px = [`PT_PER_PX`] pt), vectors and real
/// text. Cost: a parse with text layout, then the page and the fonts' subsets (milliseconds
/// for a phase diagram).
pub fn pdf_bytes(svg: &str) -> io::Result<Vec<u8>> {
    tree_to_pdf(&parse(svg)?)
}

/// The PNG of `svg`: [`PNG_SCALE`] × its pixel size, on white. Cost: a parse with text
/// layout, then rasterising and encoding 4 × its pixels (tens of milliseconds for a phase
/// diagram).
pub fn png_bytes(svg: &str) -> io::Result<Vec<u8>> {
    tree_to_png(&parse(svg)?)
}

/// The system's fonts, loaded once per process, and the family used for `sans-serif`
/// (`None`: the system has no font).
pub struct Fonts {
    /// Every system font (shared by every parse: no copy).
    pub db: Arc<fontdb::Database>,
    /// The family `sans-serif` and unstyled text resolve to.
    pub family: Option<String>,
}

/// The process's fonts: loaded on first use from the system's font folders (fontconfig's
/// list on Linux), `sans-serif` set to DejaVu Sans, else Liberation Sans, else the first
/// font. Cost: the first call scans the font folders and reads each font's tables (tens of
/// milliseconds for a few dozen fonts); later calls nothing.
pub fn fonts() -> &'static Fonts {
    static FONTS: OnceLock<Fonts> = OnceLock::new();
    FONTS.get_or_init(|| {
        let mut db = fontdb::Database::new();
        db.load_system_fonts();
        let has = |name: &str| {
            db.faces()
                .any(|f| f.families.iter().any(|(n, _)| n == name))
        };
        let family = PREFERRED_SANS
            .into_iter()
            .find(|n| has(n))
            .map(String::from)
            .or_else(|| db.faces().find_map(|f| Some(f.families.first()?.0.clone())));
        if let Some(f) = &family {
            db.set_sans_serif_family(f.clone());
        }
        Fonts {
            db: Arc::new(db),
            family,
        }
    })
}

/// `svg` parsed, its text laid out with the process's fonts.
fn parse(svg: &str) -> io::Result<usvg::Tree> {
    let fonts = fonts();
    let mut options = usvg::Options {
        fontdb: fonts.db.clone(),
        ..usvg::Options::default()
    };
    if let Some(f) = &fonts.family {
        // Text without a font-family of its own (usvg's default is Times New Roman).
        options.font_family = f.clone();
    }
    usvg::Tree::from_str(svg, &options)
        .map_err(|e| io::Error::other(format!("cannot read the figure's SVG: {e}")))
}

fn tree_to_pdf(tree: &usvg::Tree) -> io::Result<Vec<u8>> {
    // 96 dpi: svg2pdf maps a user unit to 72 / dpi pt, here 0.75.
    let page = svg2pdf::PageOptions {
        dpi: 72.0 / PT_PER_PX,
    };
    svg2pdf::to_pdf(tree, svg2pdf::ConversionOptions::default(), page)
        .map_err(|e| io::Error::other(format!("cannot write the figure's PDF: {e}")))
}

fn tree_to_png(tree: &usvg::Tree) -> io::Result<Vec<u8>> {
    let size = tree.size();
    let (w, h) = (
        (size.width() * PNG_SCALE).round() as u32,
        (size.height() * PNG_SCALE).round() as u32,
    );
    let mut pixmap = tiny_skia::Pixmap::new(w, h)
        .ok_or_else(|| io::Error::other(format!("a figure of {w} × {h} px cannot be drawn")))?;
    // Opaque: a transparent PNG shows black axes on a dark slide or tracker theme.
    pixmap.fill(tiny_skia::Color::WHITE);
    let scale = tiny_skia::Transform::from_scale(PNG_SCALE, PNG_SCALE);
    resvg::render(tree, scale, &mut pixmap.as_mut());
    pixmap
        .encode_png()
        .map_err(|e| io::Error::other(format!("cannot encode the figure's PNG: {e}")))
}

#[cfg(test)]
mod tests;
