//! Reading the phase diagram's SVG back: its texts, its markers counted by ink, the markers
//! `summary.csv` expects, and the figure's fixed texts.

/// The text content of every `<text>` element (plotters writes it on the next line).
pub fn svg_texts(svg: &str) -> Vec<String> {
    let lines: Vec<&str> = svg.lines().collect();
    lines
        .windows(2)
        .filter(|w| w[0].starts_with("<text "))
        .map(|w| w[1].to_string())
        .collect()
}

/// The value of `name="…"` in one SVG element line.
pub fn attr<'s>(line: &'s str, name: &str) -> Option<&'s str> {
    let key = format!(" {name}=\"");
    let start = line.find(&key)? + key.len();
    let len = line[start..].find('"')?;
    Some(&line[start..start + len])
}

/// Data markers as (circles, triangles, squares, crosses), counted the way the phase diagram's own tests
/// do: one element per marker in an ink used by nothing else in the figure.
pub fn svg_markers(svg: &str) -> (usize, usize, usize, usize) {
    let count = |tag: &str, colour_attr: &str, ink: &str| {
        let open = format!("<{tag} ");
        let n = svg
            .lines()
            .filter(|l| l.starts_with(&open) && attr(l, colour_attr) == Some(ink))
            .count();
        assert_eq!(
            svg.matches(&format!("\"{ink}\"")).count(),
            n,
            "ink {ink} used outside the {tag} markers"
        );
        n
    };
    (
        count("circle", "fill", "#101011"),
        count("polygon", "fill", "#101012"),
        count("polyline", "stroke", "#101013"),
        count("polyline", "stroke", "#D7191C"),
    )
}

/// Markers the rows of a summary.csv call for, in the order of [`svg_markers`].
pub fn expected_markers(summary_csv: &str) -> (usize, usize, usize, usize) {
    let mut lines = summary_csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| header.iter().position(|h| *h == n).unwrap();
    let (dynamics, status) = (col("dynamics"), col("status"));
    let mut m = (0, 0, 0, 0);
    for l in lines {
        let r: Vec<&str> = l.split(',').collect();
        match (r[status], r[dynamics]) {
            ("failed", _) => m.3 += 1,
            (_, "tumbling") => m.0 += 1,
            (_, "tank_treading") => m.1 += 1,
            _ => m.2 += 1,
        }
    }
    m
}

pub fn assert_figure(svg: &str, title: &str) {
    assert!(svg.starts_with("<svg "), "{}", &svg[..80.min(svg.len())]);
    assert!(svg.trim_end().ends_with("</svg>"));
    let texts = svg_texts(svg);
    for want in ["capillary number Ca", "viscosity contrast λ", title] {
        assert!(texts.iter().any(|t| t == want), "missing text {want:?}");
    }
    for entry in [
        "inward",
        "outward",
        "no net migration",
        "undetermined or failed",
        "tumbling",
        "tank-treading",
        "dynamics undetermined",
        "failed run",
    ] {
        assert_eq!(
            texts.iter().filter(|t| *t == entry).count(),
            1,
            "legend entry {entry:?}"
        );
    }
}
