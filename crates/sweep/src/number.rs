//! Numbers as people write them: 12 significant digits, no float noise.
//!
//! `exp(ln 0.01)` is `0.010000000000000004` and a sum of 4,109 steps of 0.1 is
//! `410.90000000000003`; a user filtering `summary.csv` for `Ca == 0.01` or reading a progress
//! line should see `0.01` and `410.9`. So every value a sweep generates (a log range's values,
//! a refinement's midpoints: `spec::range`, `policy::refine`) is rounded to
//! [`DIGITS`] significant digits before it enters a scene, and every number a table or a
//! message prints is shown through [`show`]. Twelve digits keep every measured quantity far
//! beyond its σ (a drift rate's σ is 10⁻³ of it at best) while dropping the last bits that
//! floating point adds.

/// Significant digits kept.
pub const DIGITS: usize = 12;

/// `x` rounded to [`DIGITS`] significant digits (the nearest double to that decimal):
/// `round(0.010000000000000004) == 0.01`. Non-finite values pass through. Cost: one
/// formatting and one parse.
pub fn round(x: f64) -> f64 {
    if !x.is_finite() || x == 0.0 {
        return x;
    }
    format!("{:.*e}", DIGITS - 1, x)
        .parse()
        .expect("a formatted finite double parses")
}

/// `x` as text, rounded to [`DIGITS`] significant digits and printed in the shortest form that
/// reads back as that rounded value: `0.01`, `410.9`, `0.0000274312439678`.
pub fn show(x: f64) -> String {
    round(x).to_string()
}

/// [`show`], or the empty string for `None` (a table's empty cell).
pub fn show_opt(x: Option<f64>) -> String {
    x.map(show).unwrap_or_default()
}

/// Whether `text` (a number as some table or message printed it) carries float noise: it
/// names more than [`DIGITS`] significant digits, and rounding it to [`DIGITS`] changes it.
/// `0.010000000000000004` and `410.90000000000003` do; `0.01`, `3.43332001828` and
/// `20.2500971104` do not. Text that is not a number has none.
pub fn is_noisy(text: &str) -> bool {
    let Ok(x) = text.trim().parse::<f64>() else {
        return false;
    };
    let mantissa = text.trim().split(['e', 'E']).next().unwrap_or("");
    let digits: String = mantissa.chars().filter(|c| c.is_ascii_digit()).collect();
    let significant = digits.trim_start_matches('0').trim_end_matches('0').len();
    significant > DIGITS && round(x).to_string() != text.trim()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rounding_drops_the_noise_of_log_spacing_and_sums() {
        // exp(ln 0.01) is one ulp-scale error away from 0.01 (IEEE 754: exp, ln correctly
        // rounded to within an ulp), as is a sum of tenths.
        let noisy = (0.01f64).ln().exp();
        assert_eq!(noisy.to_string(), "0.010000000000000004");
        assert_eq!(show(noisy), "0.01");
        let t: f64 = (0..4109).map(|_| 0.1).sum();
        assert_ne!(t.to_string(), "410.9");
        assert_eq!(show(t), "410.9");
        // A midpoint keeps exactly 12 significant digits: √(3.16227766017 · 3.72759372031).
        assert_eq!(show(3.4333200182819943), "3.43332001828");
        assert_eq!(show(2.743124396784163e-5), "0.0000274312439678");
        assert_eq!(show(-1.5), "-1.5");
        assert_eq!(show(0.0), "0");
        assert_eq!(show(100.0), "100");
    }

    #[test]
    fn rounding_is_idempotent_and_within_half_a_unit_of_the_twelfth_digit() {
        for &x in &[
            0.1 + 0.2,
            1.0 / 3.0,
            80.0f64.ln().exp(),
            6.02e23,
            1.2580860740011262e-14,
        ] {
            let r = round(x);
            assert_eq!(round(r).to_bits(), r.to_bits());
            assert!(((r - x) / x).abs() <= 0.5e-11, "{x} → {r}");
        }
    }

    #[test]
    fn noise_is_told_from_measured_digits() {
        for noisy in [
            "0.010000000000000004",
            "410.90000000000003",
            "0.30000000000000004",
        ] {
            assert!(is_noisy(noisy), "{noisy}");
        }
        for clean in [
            "0.01",
            "410.9",
            "3.43332001828",
            "1",
            "inward",
            "",
            "1e-5",
            "20.2500971104",
        ] {
            assert!(!is_noisy(clean), "{clean}");
        }
        // A measured value printed at full precision names more digits than are kept.
        assert!(is_noisy("20.250097110364162"));
    }
}
