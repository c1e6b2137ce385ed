//! Raster images inside an SVG: a field map is a PNG (written here without a compression
//! library) put in place of a placeholder rectangle; an SVG of one rectangle per pixel would be
//! megabytes.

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

/// A PNG (8-bit RGB, no filtering) with the image data in stored (uncompressed) deflate
/// blocks: no compression library needed, and a 180² map is under 100 kB.
pub fn png_rgb(width: usize, height: usize, rgb: &[u8]) -> Vec<u8> {
    fn crc32(bytes: &[u8]) -> u32 {
        let mut c = 0xFFFF_FFFFu32;
        for &b in bytes {
            c ^= b as u32;
            for _ in 0..8 {
                c = if c & 1 != 0 {
                    0xEDB8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
        }
        !c
    }
    fn chunk(out: &mut Vec<u8>, kind: &[u8; 4], data: &[u8]) {
        out.extend_from_slice(&(data.len() as u32).to_be_bytes());
        let mut body = kind.to_vec();
        body.extend_from_slice(data);
        out.extend_from_slice(&body);
        out.extend_from_slice(&crc32(&body).to_be_bytes());
    }
    // Scanlines, each led by filter type 0.
    let mut raw = Vec::with_capacity(height * (1 + 3 * width));
    for r in 0..height {
        raw.push(0);
        raw.extend_from_slice(&rgb[r * 3 * width..(r + 1) * 3 * width]);
    }
    let mut z = vec![0x78, 0x01];
    let blocks: Vec<&[u8]> = raw.chunks(65_535).collect();
    for (i, b) in blocks.iter().enumerate() {
        z.push(u8::from(i + 1 == blocks.len()));
        z.extend_from_slice(&(b.len() as u16).to_le_bytes());
        z.extend_from_slice(&(!(b.len() as u16)).to_le_bytes());
        z.extend_from_slice(b);
    }
    let (mut a, mut b) = (1u32, 0u32);
    for &x in &raw {
        a = (a + x as u32) % 65_521;
        b = (b + a) % 65_521;
    }
    z.extend_from_slice(&((b << 16) | a).to_be_bytes());
    let mut out = vec![0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A];
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&(width as u32).to_be_bytes());
    ihdr.extend_from_slice(&(height as u32).to_be_bytes());
    ihdr.extend_from_slice(&[8, 2, 0, 0, 0]);
    chunk(&mut out, b"IHDR", &ihdr);
    chunk(&mut out, b"IDAT", &z);
    chunk(&mut out, b"IEND", &[]);
    out
}

/// Standard base64 with padding.
pub fn base64(bytes: &[u8]) -> String {
    const T: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for c in bytes.chunks(3) {
        let n = (c[0] as u32) << 16
            | (*c.get(1).unwrap_or(&0) as u32) << 8
            | *c.get(2).unwrap_or(&0) as u32;
        for k in 0..4 {
            if k <= c.len() {
                s.push(T[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                s.push('=');
            }
        }
    }
    s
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

    #[test]
    fn png_and_base64_are_well_formed() {
        assert_eq!(base64(b"Man"), "TWFu");
        assert_eq!(base64(b"Ma"), "TWE=");
        assert_eq!(base64(b"M"), "TQ==");
        let png = png_rgb(2, 1, &[255, 0, 0, 0, 0, 255]);
        assert_eq!(&png[..8], &[0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A]);
        // IHDR's CRC is the one every 2×1 8-bit RGB PNG carries.
        assert_eq!(&png[12..16], b"IHDR");
        assert_eq!(&png[29..33], &[0x7B, 0x40, 0xE8, 0xDD]);
        assert!(png.ends_with(&[0x49, 0x45, 0x4E, 0x44, 0xAE, 0x42, 0x60, 0x82]));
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
