//! Small numerical helpers: least-squares fits, piecewise-linear integrals, angle wrapping.

use std::f64::consts::PI;

/// Wraps an angle to (−π/2, π/2] (an axis without a head).
pub(crate) fn wrap_half_turn(x: f64) -> f64 {
    let mut r = x - PI * (x / PI).round();
    if r <= -PI / 2.0 {
        r += PI;
    }
    r
}

/// Wraps an angle to (−π, π] (a material direction).
pub(crate) fn wrap_full_turn(x: f64) -> f64 {
    let mut r = x - 2.0 * PI * (x / (2.0 * PI)).round();
    if r <= -PI {
        r += 2.0 * PI;
    }
    r
}

/// Ordinary least-squares slope of y against t.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LineFit {
    pub slope: f64,
    /// Standard error of the slope, from the residual scatter (n − 2 degrees of freedom);
    /// infinite with fewer than three points.
    pub slope_stderr: f64,
}

pub(crate) fn fit_line(t: &[f64], y: &[f64]) -> Option<LineFit> {
    let n = t.len();
    if n < 2 || y.len() != n {
        return None;
    }
    let mean_t = t.iter().sum::<f64>() / n as f64;
    let mean_y = y.iter().sum::<f64>() / n as f64;
    let (mut sxx, mut sxy) = (0.0, 0.0);
    for (&ti, &yi) in t.iter().zip(y) {
        sxx += (ti - mean_t) * (ti - mean_t);
        sxy += (ti - mean_t) * (yi - mean_y);
    }
    if sxx <= 0.0 || !sxx.is_finite() {
        return None;
    }
    let slope = sxy / sxx;
    let slope_stderr = if n > 2 {
        let ss: f64 = t
            .iter()
            .zip(y)
            .map(|(&ti, &yi)| {
                let r = yi - mean_y - slope * (ti - mean_t);
                r * r
            })
            .sum();
        (ss / (n - 2) as f64 / sxx).sqrt()
    } else {
        f64::INFINITY
    };
    Some(LineFit {
        slope,
        slope_stderr,
    })
}

/// A least-squares line through a series whose residuals may be serially correlated (cycle
/// averages of d: a slow modulation spanning several cycles, or a relaxing transient, makes
/// neighbouring averages err alike, and the i.i.d. standard error then overstates the
/// evidence).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct TrendFit {
    pub slope: f64,
    /// Standard error of the slope corrected for lag-1 autocorrelation of the residuals:
    /// s² = Σ e² / (n_eff − 2) with n_eff = n (1 − r₁)/(1 + r₁), σ = √(s² / Sxx) (Santer et al.
    /// 2000, J. Geophys. Res. 105(D6) 7337, eqs. 4–6). Infinite when n_eff ≤ 2.
    pub slope_stderr: f64,
    /// The same without the correction (independent residuals, n − 2 degrees of freedom).
    pub slope_stderr_iid: f64,
    /// Lag-1 autocorrelation r₁ of the residuals, clamped to [0, 1): a negative r₁ (cycle
    /// averages alternating about the line) is not taken as extra evidence.
    pub lag1: f64,
    /// n_eff, the effective number of independent points.
    pub effective_points: f64,
}

/// [`TrendFit`] of y against t. `None` with fewer than two points or all t equal.
///
/// Cost O(n).
pub(crate) fn fit_trend(t: &[f64], y: &[f64]) -> Option<TrendFit> {
    let line = fit_line(t, y)?;
    let n = t.len();
    let mean_t = t.iter().sum::<f64>() / n as f64;
    let mean_y = y.iter().sum::<f64>() / n as f64;
    let sxx: f64 = t.iter().map(|&ti| (ti - mean_t) * (ti - mean_t)).sum();
    let e: Vec<f64> = t
        .iter()
        .zip(y)
        .map(|(&ti, &yi)| yi - mean_y - line.slope * (ti - mean_t))
        .collect();
    let ss: f64 = e.iter().map(|x| x * x).sum();
    let lag: f64 = e.windows(2).map(|w| w[0] * w[1]).sum();
    let lag1 = if ss > 0.0 {
        (lag / ss).clamp(0.0, 1.0 - 1e-12)
    } else {
        0.0
    };
    let effective_points = n as f64 * (1.0 - lag1) / (1.0 + lag1);
    let slope_stderr = if effective_points > 2.0 {
        (ss / (effective_points - 2.0) / sxx).sqrt()
    } else {
        f64::INFINITY
    };
    Some(TrendFit {
        slope: line.slope,
        slope_stderr,
        slope_stderr_iid: line.slope_stderr,
        lag1,
        effective_points,
    })
}

/// Residuals of a least-squares quadratic in t (t centred and scaled to [−1, 1] for
/// conditioning). `None` with fewer than four points.
pub(crate) fn quadratic_residuals(t: &[f64], y: &[f64]) -> Option<Vec<f64>> {
    let n = t.len();
    if n < 4 {
        return None;
    }
    let (t0, t1) = (t[0], t[n - 1]);
    let mid = 0.5 * (t0 + t1);
    let half = 0.5 * (t1 - t0);
    if half <= 0.0 {
        return None;
    }
    // Normal equations for the basis 1, u, u².
    let mut a = [[0.0f64; 3]; 3];
    let mut b = [0.0f64; 3];
    for (&ti, &yi) in t.iter().zip(y) {
        let u = (ti - mid) / half;
        let p = [1.0, u, u * u];
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] += p[i] * p[j];
            }
            b[i] += p[i] * yi;
        }
    }
    let c = solve3(a, b)?;
    Some(
        t.iter()
            .zip(y)
            .map(|(&ti, &yi)| {
                let u = (ti - mid) / half;
                yi - (c[0] + c[1] * u + c[2] * u * u)
            })
            .collect(),
    )
}

/// Gaussian elimination with partial pivoting on a 3×3 system.
fn solve3(mut a: [[f64; 3]; 3], mut b: [f64; 3]) -> Option<[f64; 3]> {
    for col in 0..3 {
        let piv = (col..3).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[piv][col].abs() < 1e-300 {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        let pivot = a[col];
        for row in col + 1..3 {
            let f = a[row][col] / pivot[col];
            for (x, p) in a[row][col..].iter_mut().zip(&pivot[col..]) {
                *x -= f * p;
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = [0.0; 3];
    for row in (0..3).rev() {
        let mut s = b[row];
        for k in row + 1..3 {
            s -= a[row][k] * x[k];
        }
        x[row] = s / a[row][row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// Running integral of the piecewise-linear interpolant of (t, y): integrals over any
/// [a, b] ⊂ [t₀, t_last] in O(log n).
pub(crate) struct Primitive<'a> {
    t: &'a [f64],
    y: &'a [f64],
    cum: Vec<f64>,
}

impl<'a> Primitive<'a> {
    pub fn new(t: &'a [f64], y: &'a [f64]) -> Self {
        let mut cum = Vec::with_capacity(t.len());
        let mut acc = 0.0;
        cum.push(0.0);
        for i in 1..t.len() {
            acc += 0.5 * (y[i - 1] + y[i]) * (t[i] - t[i - 1]);
            cum.push(acc);
        }
        Self { t, y, cum }
    }

    /// ∫ from t₀ to x (x clamped to the data).
    fn at(&self, x: f64) -> f64 {
        let (t, y) = (self.t, self.y);
        let n = t.len();
        if x <= t[0] {
            return 0.0;
        }
        if x >= t[n - 1] {
            return self.cum[n - 1];
        }
        let i = t.partition_point(|&ti| ti <= x); // t[i-1] <= x < t[i]
        let w = (x - t[i - 1]) / (t[i] - t[i - 1]);
        let yx = y[i - 1] + w * (y[i] - y[i - 1]);
        self.cum[i - 1] + 0.5 * (y[i - 1] + yx) * (x - t[i - 1])
    }

    /// Mean of y over [a, b].
    pub fn mean(&self, a: f64, b: f64) -> f64 {
        (self.at(b) - self.at(a)) / (b - a)
    }
}

/// Time-weighted (trapezoidal) mean and standard deviation of samples.
pub(crate) fn weighted_mean_std(t: &[f64], y: &[f64]) -> (f64, f64) {
    let n = t.len();
    if n == 1 {
        return (y[0], 0.0);
    }
    let weight = |i: usize| {
        let lo = if i == 0 {
            t[0]
        } else {
            0.5 * (t[i - 1] + t[i])
        };
        let hi = if i == n - 1 {
            t[n - 1]
        } else {
            0.5 * (t[i] + t[i + 1])
        };
        hi - lo
    };
    let total = t[n - 1] - t[0];
    let mean = (0..n).map(|i| weight(i) * y[i]).sum::<f64>() / total;
    let var = (0..n)
        .map(|i| weight(i) * (y[i] - mean) * (y[i] - mean))
        .sum::<f64>()
        / total;
    (mean, var.max(0.0).sqrt())
}

/// Times of upward zero crossings of r, with hysteresis: a crossing counts only when r came
/// from below −h and goes on above +h (h = half the RMS of r), so noise riding on an
/// oscillation does not split its cycles. The time is the interpolated zero just before
/// r > +h.
pub(crate) fn upward_crossings(t: &[f64], r: &[f64]) -> Vec<f64> {
    let rms = (r.iter().map(|x| x * x).sum::<f64>() / r.len() as f64).sqrt();
    let h = 0.5 * rms;
    let mut out = Vec::new();
    let mut armed = false;
    let mut candidate: Option<f64> = None;
    for i in 0..r.len() {
        if r[i] < -h {
            armed = true;
            candidate = None;
        } else if armed {
            if i > 0 && r[i - 1] < 0.0 && r[i] >= 0.0 {
                let w = -r[i - 1] / (r[i] - r[i - 1]);
                candidate = Some(t[i - 1] + w * (t[i] - t[i - 1]));
            }
            if r[i] > h {
                if let Some(c) = candidate {
                    out.push(c);
                }
                armed = false;
                candidate = None;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wraps_angles() {
        assert!((wrap_half_turn(PI / 2.0) - PI / 2.0).abs() < 1e-12);
        assert!((wrap_half_turn(-PI / 2.0) - PI / 2.0).abs() < 1e-12);
        assert!((wrap_half_turn(3.0 * PI + 0.3) - 0.3).abs() < 1e-12);
        assert!((wrap_full_turn(2.0 * PI + 0.5) - 0.5).abs() < 1e-12);
        assert!((wrap_full_turn(-PI) - PI).abs() < 1e-12);
    }

    #[test]
    fn fits_and_integrates() {
        let t: Vec<f64> = (0..101).map(|i| i as f64 * 0.1).collect();
        let y: Vec<f64> = t.iter().map(|&x| 2.0 - 0.5 * x).collect();
        let fit = fit_line(&t, &y).unwrap();
        assert!((fit.slope + 0.5).abs() < 1e-12);
        assert!(fit.slope_stderr < 1e-10);
        // Mean of 2 − x/2 over [0, 10] is −0.5; over [0.05, 3.33], exact for a line.
        let p = Primitive::new(&t, &y);
        assert!((p.mean(0.0, 10.0) + 0.5).abs() < 1e-10);
        let (a, b) = (0.05, 3.33);
        let exact = 2.0 - 0.25 * (a + b);
        assert!((p.mean(a, b) - exact).abs() < 1e-12);
        let q: Vec<f64> = t.iter().map(|&x| 1.0 + x - 0.3 * x * x).collect();
        let r = quadratic_residuals(&t, &q).unwrap();
        assert!(r.iter().all(|v| v.abs() < 1e-9));
        let (m, s) = weighted_mean_std(&t, &vec![3.0; t.len()]);
        assert!((m - 3.0).abs() < 1e-12 && s < 1e-12);
    }
}
