//! Synthetic trajectories with known answers, and the early-stop property on each: the
//! generators and the early-stop check here, the cases by what they test beside it.

mod dynamics;
mod migration;
mod series;

use crate::*;
use std::f64::consts::PI;

/// Deterministic noise in [−1, 1] (xorshift).
pub(super) struct Noise(pub(super) u64);

impl Noise {
    pub(super) fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

pub(super) const CELL: (f64, f64) = (9.0, 9.0);
pub(super) const ELL: f64 = 18.0;

pub(super) fn tg() -> Context {
    Context::new(FlowKind::TaylorGreen {
        vortex_size: ELL,
        cell_center: CELL,
    })
}

pub(super) fn shear() -> Context {
    Context::new(FlowKind::Shear)
}

/// Shear samples every `dt` over [0, duration]: θ and α from closures.
pub(super) fn shear_series(
    duration: f64,
    dt: f64,
    theta: impl Fn(f64) -> f64,
    alpha: impl Fn(f64) -> f64,
) -> Vec<Sample> {
    let n = (duration / dt).round() as usize;
    (0..=n)
        .map(|i| {
            let t = i as f64 * dt;
            Sample {
                t,
                dispersion: None,
                theta_unwrapped: Some(theta(t)),
                alpha_unwrapped: Some(alpha(t)),
                area_error: 1e-12,
                cx: t,
                cy: 0.0,
            }
        })
        .collect()
}

/// Taylor–Green samples: the centre orbits the cell centre once per 50 time units at
/// distance d(t) plus uniform noise of ±`noise` R; the vesicle tank-treads (θ ≈ 0.25 with a
/// small swing, α winding at 0.8 rad/time).
pub(super) fn tg_series(
    duration: f64,
    dt: f64,
    d: impl Fn(f64) -> f64,
    noise: f64,
    seed: u64,
) -> Vec<Sample> {
    let amplitude = noise;
    let mut noise = Noise(seed);
    let n = (duration / dt).round() as usize;
    (0..=n)
        .map(|i| {
            let t = i as f64 * dt;
            let di = d(t) + amplitude * noise.next();
            let phi = 2.0 * PI * t / 50.0;
            Sample {
                t,
                dispersion: Some(di),
                theta_unwrapped: Some(
                    0.25 + 0.03 * (2.0 * PI * t / 12.5).sin() + 0.005 * noise.next(),
                ),
                alpha_unwrapped: Some(0.8 * t),
                area_error: 1e-10,
                cx: CELL.0 + di * phi.cos(),
                cy: CELL.1 + di * phi.sin(),
            }
        })
        .collect()
}

/// Feeds samples one by one, stops at the first settled verdict, and checks its labels equal
/// the full series' labels. Returns (time of the early stop, early verdict, full verdict).
pub(super) fn early_stop(ctx: &Context, samples: &[Sample]) -> (Option<f64>, Verdict, Verdict) {
    let full = classify(ctx, samples);
    let mut c = Classifier::new(*ctx);
    for s in samples {
        c.push(*s);
        let v = c.verdict();
        if v.settled {
            assert_eq!(
                (v.migration, v.dynamics),
                (full.migration, full.dynamics),
                "early stop at t = {} disagrees with the full run:\nearly: {}\nfull: {}",
                s.t,
                v.reason,
                full.reason
            );
            return (Some(s.t), v, full);
        }
    }
    let v = c.verdict();
    assert_eq!(v, full, "pushing everything must equal classify");
    (None, v, full)
}
