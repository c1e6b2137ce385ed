//! Ticks of a logarithmic axis: decades with 2…9 minor lines when at least three decades fall
//! inside, else the 1, 2, 5 × 10^k sequence, or on less than a decade every m × 10^k; labels as
//! plain decimals.

/// `m · 10^k`, computed so that the result is the double nearest to the exact value
/// (dividing by an exact power of ten instead of multiplying by an inexact one).
pub fn nice(m: u32, k: i32) -> f64 {
    if k >= 0 {
        m as f64 * 10f64.powi(k)
    } else {
        m as f64 / 10f64.powi(-k)
    }
}

/// All `m · 10^k` with `m` in `mantissas` that lie in `[lo, hi]` (with a hair of tolerance).
pub fn ticks_with(lo: f64, hi: f64, mantissas: &[u32]) -> Vec<f64> {
    let (k0, k1) = (lo.log10().floor() as i32 - 1, hi.log10().ceil() as i32 + 1);
    let (lo_t, hi_t) = (lo * (1.0 - 1e-9), hi * (1.0 + 1e-9));
    (k0..=k1)
        .flat_map(|k| mantissas.iter().map(move |&m| nice(m, k)))
        .filter(|&v| v >= lo_t && v <= hi_t)
        .collect()
}

/// Labelled ticks and light grid lines of a log axis (see the module docs).
pub fn log_ticks(lo: f64, hi: f64) -> (Vec<f64>, Vec<f64>) {
    let decades = ticks_with(lo, hi, &[1]);
    let coarse = ticks_with(lo, hi, &[1, 2, 5]);
    if decades.len() >= 3 {
        (decades, ticks_with(lo, hi, &[2, 3, 4, 5, 6, 7, 8, 9]))
    } else if coarse.len() >= 3 {
        (coarse, ticks_with(lo, hi, &[3, 4, 6, 7, 8, 9]))
    } else {
        // Less than a decade (ν from 0.46 to 1.2): every m · 10^k is labelled.
        (ticks_with(lo, hi, &[1, 2, 3, 4, 5, 6, 7, 8, 9]), Vec::new())
    }
}

/// Tick label: a plain decimal with at most six significant digits (`0.01`, `2.5`, `100`).
pub fn format_tick(v: f64) -> String {
    let rounded: f64 = format!("{v:.5e}").parse().unwrap_or(v);
    let a = rounded.abs();
    if a != 0.0 && !(1e-4..1e6).contains(&a) {
        format!("{rounded:e}")
    } else {
        format!("{rounded}")
    }
}

/// The grid's own values as an axis' ticks, where they read as a user wrote them: 2 to 12
/// values in `[lo, hi]`, neighbours at least 8 % of the axis apart, each at most four
/// significant digits (a λ list of 2, 3, 5, 8 is
/// ticked at 2, 3, 5 and 8, not at the decades' 2 and 5 alone). `None` where they do not
/// (a log range's 0.0361064…), and the axis keeps [`log_ticks`].
pub fn grid_ticks(values: &[f64], lo: f64, hi: f64) -> Option<Vec<f64>> {
    let inside: Vec<f64> = values
        .iter()
        .copied()
        .filter(|v| *v >= lo && *v <= hi)
        .collect();
    let short = |v: f64| format!("{v:.3e}").parse::<f64>().is_ok_and(|r| r == v);
    // Neighbours at least 8 % of the axis apart (≈ 40 px of the map): labels do not collide.
    let span = (hi / lo).log10();
    let apart = inside
        .windows(2)
        .all(|w| (w[1] / w[0]).log10() >= 0.08 * span);
    ((2..=12).contains(&inside.len()) && apart && inside.iter().all(|&v| short(v)))
        .then_some(inside)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_short_list_is_ticked_at_its_values_and_a_log_range_at_decades() {
        assert_eq!(
            grid_ticks(&[2.0, 3.0, 5.0, 8.0], 1.0, 10.0),
            Some(vec![2.0, 3.0, 5.0, 8.0])
        );
        assert_eq!(grid_ticks(&[0.01, 0.0361064078764, 0.13], 0.005, 1.0), None);
        assert_eq!(grid_ticks(&[4.0], 1.0, 10.0), None, "one value is no axis");
        // ν from 0.6 to 0.9 by 0.05: 0.85 and 0.9 would be 30 px apart.
        let nu = [0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9];
        assert_eq!(grid_ticks(&nu, 0.6 / 1.3, 0.9 * 1.3), None);
        let many: Vec<f64> = (1..=13).map(f64::from).collect();
        assert_eq!(grid_ticks(&many, 0.5, 20.0), None);
    }
}
