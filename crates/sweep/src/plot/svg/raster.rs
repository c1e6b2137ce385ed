//! Raster images inside an SVG: a field map is a PNG (encoded by the `png` crate, embedded
//! as base64) put in place of a placeholder rectangle; an SVG of one rectangle per pixel would
//! be megabytes.

use super::hex;
use plotters::prelude::*;

/// A field map rendered as an RGB raster, to be put in place of its placeholder rectangle
/// (see [`embed_rasters`]): an SVG of one rectangle per grid cell would be megabytes.
pub struct Raster {
    /// The placeholder's fill, unique in the figure.
    pub placeholder: RGBColor,
    /// The PNG file, base64-encoded.
    pub png_base64: String,
}

/// A PNG file (8-bit RGB, compressed by the `png` crate) of a `width` × `height` image whose
/// pixels are `rgb`, row by row from the top, three bytes each.
///
/// # Panics
/// If `rgb` does not hold `width` × `height` × 3 bytes, or a side is 0 or above `u32::MAX`.
pub fn png_rgb(width: usize, height: usize, rgb: &[u8]) -> Vec<u8> {
    let side = |n: usize| u32::try_from(n).expect("png_rgb: a side above u32::MAX");
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, side(width), side(height));
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    // Encoding into memory fails only on a size that does not match the data.
    let mut writer = encoder
        .write_header()
        .expect("png_rgb: width and height must be > 0");
    writer
        .write_image_data(rgb)
        .expect("png_rgb: rgb must hold width × height × 3 bytes");
    writer.finish().expect("png_rgb: writing to memory");
    out
}

/// Standard base64 with padding (RFC 4648), as a `data:` URI needs.
pub fn base64(bytes: &[u8]) -> String {
    use base64::Engine as _;
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

/// Replaces each raster's placeholder `<rect>` with an `<image>` of the same box.
pub fn embed_rasters(svg: String, rasters: &[Raster]) -> String {
    let mut out = String::with_capacity(svg.len());
    for line in svg.split_inclusive('\n') {
        let hit = rasters.iter().find(|r| {
            line.starts_with("<rect ") && line.contains(&format!("fill=\"{}\"", hex(r.placeholder)))
        });
        match hit {
            Some(r) => {
                let attr = |name: &str| {
                    let key = format!(" {name}=\"");
                    line.find(&key).and_then(|i| {
                        let rest = &line[i + key.len()..];
                        rest.find('"').map(|j| rest[..j].to_string())
                    })
                };
                let (x, y, w, h) = (attr("x"), attr("y"), attr("width"), attr("height"));
                out.push_str(&format!(
                    "<image x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" preserveAspectRatio=\"none\" href=\"data:image/png;base64,{}\"/>\n",
                    x.unwrap_or_default(),
                    y.unwrap_or_default(),
                    w.unwrap_or_default(),
                    h.unwrap_or_default(),
                    r.png_base64
                ));
            }
            None => out.push_str(line),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    const PLACEHOLDERS: [RGBColor; 1] = [RGBColor(0x01, 0x02, 0x03)];

    /// Decodes a PNG with the `png` crate: (width, height, RGB bytes).
    fn decode(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
        let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
            .read_info()
            .unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!(info.color_type, png::ColorType::Rgb);
        assert_eq!(info.bit_depth, png::BitDepth::Eight);
        buf.truncate(info.buffer_size());
        (info.width, info.height, buf)
    }

    #[test]
    fn base64_pads_like_rfc_4648() {
        assert_eq!(base64(b"Man"), "TWFu");
        assert_eq!(base64(b"Ma"), "TWE=");
        assert_eq!(base64(b"M"), "TQ==");
        assert_eq!(base64(b""), "");
    }

    #[test]
    fn png_decodes_to_its_pixels() {
        let png = png_rgb(2, 1, &[255, 0, 0, 0, 0, 255]);
        assert_eq!(&png[..8], &[0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A]);
        assert_eq!(decode(&png), (2, 1, vec![255, 0, 0, 0, 0, 255]));
        // A field-map-sized image, rows kept apart and in order, compressed.
        let (w, h) = (180, 120);
        let rgb: Vec<u8> = (0..w * h)
            .flat_map(|i| [(i % w) as u8, (i / w) as u8, ((i * 7) % 251) as u8])
            .collect();
        let png = png_rgb(w, h, &rgb);
        assert!(
            png.len() < rgb.len(),
            "{} bytes for {}",
            png.len(),
            rgb.len()
        );
        let (dw, dh, pixels) = decode(&png);
        assert_eq!((dw, dh), (w as u32, h as u32));
        assert_eq!(pixels, rgb);
        assert_eq!(
            &pixels[3 * (w * 5 + 7)..][..3],
            &[7, 5, ((5 * w + 7) * 7 % 251) as u8]
        );
    }

    #[test]
    fn a_raster_replaces_its_placeholder() {
        let svg = format!(
            "<svg>\n<rect x=\"3\" y=\"4\" width=\"5\" height=\"6\" opacity=\"1\" fill=\"{}\" stroke=\"none\"/>\n</svg>\n",
            hex(PLACEHOLDERS[0])
        );
        let out = embed_rasters(
            svg,
            &[Raster {
                placeholder: PLACEHOLDERS[0],
                png_base64: "QQ==".into(),
            }],
        );
        assert!(
            out.contains("<image x=\"3\" y=\"4\" width=\"5\" height=\"6\""),
            "{out}"
        );
        assert!(!out.contains("<rect"));
    }
}
