//! The three formats of one small drawing, and the `--format` list.

use super::*;

/// 200 × 100 px: a filled rectangle on the left, text on the right.
const SVG: &str = r##"<svg width="200" height="100" viewBox="0 0 200 100" xmlns="http://www.w3.org/2000/svg">
<rect x="10" y="10" width="40" height="40" fill="#3060c0"/>
<text x="80" y="60" font-family="sans-serif" font-size="24" fill="#000000">λ = 1</text>
</svg>"##;

/// A PNG's width and its RGBA pixels.
fn decode(bytes: &[u8]) -> (u32, Vec<[u8; 4]>) {
    let mut reader = png::Decoder::new(io::Cursor::new(bytes))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgba);
    buf.truncate(info.buffer_size());
    let px = buf.chunks(4).map(|c| c.try_into().unwrap()).collect();
    (info.width, px)
}

#[test]
fn the_png_is_twice_the_svg_and_carries_the_rectangle_and_the_text() {
    let (w, px) = decode(&png_bytes(SVG).unwrap());
    assert_eq!((w, px.len()), (400, 400 * 200));
    assert!(px.iter().all(|p| p[3] == 255), "the background is opaque");
    // Pixels not white in the columns from `from` on.
    let ink = |from: u32| {
        let columns = px.iter().enumerate().filter(|(i, _)| *i as u32 % w >= from);
        columns.filter(|(_, p)| p[..3] != [255; 3]).count()
    };
    assert!(ink(0) > 0);
    // The text alone (right of the rectangle) has ink, where the system has a font.
    assert!(ink(140) > 0 || fonts().family.is_none());
}

#[test]
fn the_pdf_page_is_the_svg_size_in_points() {
    let pdf = pdf_bytes(SVG).unwrap();
    assert!(pdf.starts_with(b"%PDF-"));
    // svg2pdf compresses content streams only: the page dictionary is plain text.
    let text = String::from_utf8_lossy(&pdf);
    let media = text
        .split("/MediaBox [")
        .nth(1)
        .and_then(|m| m.split(']').next());
    let nums: Vec<f32> = media
        .unwrap()
        .split_whitespace()
        .map(|n| n.parse().unwrap())
        .collect();
    assert_eq!(nums, [0.0, 0.0, 200.0 * PT_PER_PX, 100.0 * PT_PER_PX]);
    if fonts().family.is_some() {
        assert!(text.contains("/FontFile2"), "the text is embedded as text");
    }
}

/// A field map is a PNG inside the SVG (`plot::svg::raster`): both exports must draw it
/// (resvg's `raster-images`, svg2pdf's `image`; without them it is dropped silently).
#[test]
fn an_embedded_png_is_drawn_in_both() {
    use base64::Engine;
    let red = r##"<svg width="2" height="2" xmlns="http://www.w3.org/2000/svg"><rect width="2" height="2" fill="#ff0000"/></svg>"##;
    let data = base64::engine::general_purpose::STANDARD.encode(png_bytes(red).unwrap());
    let svg = format!(
        r#"<svg width="100" height="50" xmlns="http://www.w3.org/2000/svg"><image width="50" height="50" preserveAspectRatio="none" href="data:image/png;base64,{data}"/></svg>"#
    );
    let (_, px) = decode(&png_bytes(&svg).unwrap());
    assert!(px.iter().filter(|p| p[..3] == [255, 0, 0]).count() > 4000);
    let pdf = pdf_bytes(&svg).unwrap();
    assert!(String::from_utf8_lossy(&pdf).contains("/Subtype /Image"));
}

#[test]
fn write_formats_writes_the_asked_files_beside_the_svg() {
    let dir = std::env::temp_dir().join(format!("vesphase-export-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("figure.svg");
    write_formats(&svg, SVG, &[Format::Pdf]).unwrap();
    assert!(!svg.exists() && !dir.join("figure.png").exists());
    let pdf = std::fs::read(dir.join("figure.pdf")).unwrap();
    assert!(pdf.starts_with(b"%PDF-"));
    write_formats(&svg, SVG, &Format::ALL).unwrap();
    assert_eq!(std::fs::read_to_string(&svg).unwrap(), SVG);
    assert!(dir.join("figure.png").exists());
    // Nothing left under a temporary name.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 3);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_format_list_is_parsed_and_a_bad_entry_named() {
    assert_eq!(Format::parse_list("svg,pdf,png").unwrap(), Format::ALL);
    assert_eq!(Format::parse_list(" PDF , pdf").unwrap(), vec![Format::Pdf]);
    let e = Format::parse_list("svg,bmp").unwrap_err();
    assert!(e.contains("\"bmp\"") && e.contains("svg, pdf, png"), "{e}");
    let e = Format::parse_list("svg,,png").unwrap_err();
    assert!(
        e.contains("empty entry") && e.contains("svg, pdf, png"),
        "{e}"
    );
    assert!(Format::parse_list("").is_err());
}

#[test]
fn only_svg_needs_no_font() {
    assert_eq!(font_warning(&[Format::Svg]), None);
    let expected = fonts().family.is_none().then_some(NO_FONT);
    assert_eq!(font_warning(&Format::ALL), expected);
}
