//! Reading user JSON (sweep specs, scenes) so that every error names its field: type errors
//! and out-of-range numbers by their JSON path (`base.resolution.points`, `capillary[2]`),
//! syntax errors (`NaN`, a cut-off file) by the line, column and the key they follow.

use serde::de::DeserializeOwned;
use vesphase_solver::SceneError;

/// Parses `text` as `T`; the error's field is the JSON path of the failing value (`root` for a
/// failure at the top, e.g. a missing field of the top-level object).
///
/// Cost: one pass over the text, as `serde_json::from_str`.
pub fn parse<T: DeserializeOwned>(text: &str, root: &str) -> Result<T, SceneError> {
    let mut de = serde_json::Deserializer::from_str(text);
    let at_root = |inner: serde_json::Error| SceneError {
        field: syntax_key(text, &inner).unwrap_or_else(|| root.to_string()),
        message: describe(&inner),
    };
    let value: T = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        if path == "." || path.is_empty() {
            at_root(inner)
        } else {
            let mut message = describe(&inner);
            if message.starts_with("trailing characters") {
                message = format!("holds more elements than it takes ({message})");
            }
            SceneError {
                field: path,
                message,
            }
        }
    })?;
    // Trailing characters after the value.
    de.end().map_err(at_root)?;
    Ok(value)
}

/// The message, with a hint where serde_json's is cryptic to a user.
fn describe(e: &serde_json::Error) -> String {
    let m = e.to_string();
    if m.starts_with("number out of range") {
        return format!("{m} (numbers must be finite: at most about 1.8e308)");
    }
    if e.is_syntax() && (m.starts_with("expected value") || m.starts_with("invalid number")) {
        return format!("{m} (JSON has no NaN or Infinity; numbers must be finite)");
    }
    m
}

/// For an error with no path (a syntax error): the last `"key":` before the error's position,
/// so a `NaN` after `"capillary":` is reported as `capillary`.
fn syntax_key(text: &str, e: &serde_json::Error) -> Option<String> {
    if e.line() == 0 {
        return None;
    }
    let offset: usize = text
        .split_inclusive('\n')
        .take(e.line() - 1)
        .map(str::len)
        .sum::<usize>()
        + e.column().saturating_sub(1);
    let before = &text[..offset.min(text.len())];
    let colon = before.rfind(':')?;
    let head = before[..colon].trim_end();
    let key = head.strip_suffix('"')?;
    let start = key.rfind('"')?;
    Some(key[start + 1..].to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Deserialize, Debug)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Inner {
        points: usize,
        center: [f64; 2],
    }

    #[derive(serde::Deserialize, Debug)]
    #[serde(deny_unknown_fields)]
    #[allow(dead_code)]
    struct Outer {
        capillary: f64,
        resolution: Inner,
    }

    fn field_of(text: &str) -> String {
        parse::<Outer>(text, "spec").unwrap_err().field
    }

    #[test]
    fn type_and_range_errors_name_their_path() {
        let ok = r#"{"capillary": 2, "resolution": {"points": 24, "center": [0, 1]}}"#;
        assert!(parse::<Outer>(ok, "spec").is_ok());
        assert_eq!(
            field_of(r#"{"capillary": "2", "resolution": {"points": 24, "center": [0, 1]}}"#),
            "capillary"
        );
        assert_eq!(
            field_of(r#"{"capillary": 1e400, "resolution": {"points": 24, "center": [0, 1]}}"#),
            "capillary"
        );
        assert_eq!(
            field_of(r#"{"capillary": 2, "resolution": {"points": 24.5, "center": [0, 1]}}"#),
            "resolution.points"
        );
        assert_eq!(
            field_of(r#"{"capillary": 2, "resolution": {"points": 24, "center": [0, 1, 2]}}"#),
            "resolution.center"
        );
        // A huge array is refused at its third element, not parsed to its end.
        let long = format!(
            r#"{{"capillary": 2, "resolution": {{"points": 24, "center": [{}]}}}}"#,
            vec!["0.5"; 1_000_000].join(",")
        );
        assert_eq!(field_of(&long), "resolution.center");
        let e = parse::<Outer>(
            r#"{"capillary": NaN, "resolution": {"points": 24, "center": [0, 1]}}"#,
            "spec",
        )
        .unwrap_err();
        assert_eq!(e.field, "capillary");
        assert!(e.message.contains("NaN"), "{}", e.message);
    }
}
