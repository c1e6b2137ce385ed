//! Labels a vesicle trajectory from the solver's per-output-step measurements.
//!
//! Two labels, as in `shared/spec/physics.md` ("Classification"):
//!
//! - **migration** — [`Migration::Inward`], [`Migration::Outward`] or
//!   [`Migration::Undetermined`]: the trend of the *cycle-averaged* dispersion d (distance of
//!   the centre from the flow's reference point, in R), never of raw d, which oscillates within
//!   a tumble or an orbit around a vortex. In Taylor–Green, leaving the starting cell is
//!   decisively outward and sitting at the vortex centre decisively inward.
//! - **dynamics** — [`Dynamics::Tumbling`], [`Dynamics::TankTreading`] or
//!   [`Dynamics::Undetermined`]: whether the main-axis angle θ (an axis without a head, so
//!   modulo π) winds through half-turns, or stays bounded while the membrane marker angle α
//!   winds. Large bounded θ oscillations are tank-treading with the `swinging` flag.
//!
//! Too little data gives `Undetermined`, never a guess. Nothing here depends on the solver: a
//! [`Sample`] is one row of `trajectory.csv` ([`read_trajectory`] loads one).
//!
//! # Use
//!
//! ```
//! use vesphase_classify::{Classifier, Context, Dynamics, FlowKind, Sample, classify};
//!
//! // A tank-treading vesicle in shear: θ steady at 0.3 rad, the marker turning at 0.5 rad/time.
//! let samples: Vec<Sample> = (0..=2000)
//!     .map(|i| {
//!         let t = 0.1 * i as f64;
//!         Sample { t, dispersion: None, theta_unwrapped: Some(0.3), alpha_unwrapped: Some(-0.5 * t),
//!                  area_error: 0.0, cx: 0.0, cy: 0.0 }
//!     })
//!     .collect();
//! let context = Context::new(FlowKind::Shear);
//!
//! // Incrementally, stopping as soon as the labels can no longer change:
//! let mut classifier = Classifier::new(context);
//! for &s in &samples {
//!     classifier.push(s);
//!     if classifier.verdict().settled {
//!         break;
//!     }
//! }
//! let early = classifier.verdict();
//! assert_eq!(early.dynamics, Dynamics::TankTreading);
//! assert!((early.dynamics_report.inclination_deg.unwrap() - 17.19).abs() < 0.01);
//!
//! // Or in one go; the same as pushing everything and asking once.
//! assert_eq!(classify(&context, &samples).dynamics, early.dynamics);
//! ```
//!
//! [`Classifier::verdict`] and [`classify`] return a [`Verdict`]: both labels, `settled`, a
//! one-line `reason`, and a [`MigrationReport`] and [`DynamicsReport`] with the numbers
//! (drift rate ± standard error, start and end dispersion, tumbling period, tank-treading
//! frequency, inclination, swing amplitude). Everything serializes with serde; labels as
//! `"inward"`, `"outward"`, `"undetermined"`, `"tumbling"`, `"tank_treading"`.
//!
//! # Rules
//!
//! Samples with a time not after the previous one are dropped. From the first sample whose
//! area error exceeds `max_area_error` (or whose centroid is not finite) on, nothing counts.
//!
//! **Migration.** Taylor–Green first: the earliest of (a) the centroid leaving the start cell
//! (|cx − x_c| > ℓ/2 or |cy − y_c| > ℓ/2): outward; (b) d < `center_radius` continuously for
//! `center_dwell`, for a vesicle that started at d ≥ 2 `center_radius`: inward. Such an event
//! is decisive: the analysis stops at it, so the verdict is settled. Otherwise the trend:
//! 1. the residual of d about a least-squares quadratic is cut into cycles at its upward zero
//!    crossings, with hysteresis (it must come from below −h and go above +h, h = half its
//!    RMS) so that noise does not split cycles; a second pass repeats this on d minus its
//!    moving average over the median cycle length, which follows a curved trend;
//! 2. d is averaged over each whole cycle (piecewise-linear integral), which removes the
//!    oscillation; if d does not oscillate at all (RMS about the quadratic below
//!    `oscillation_floor`, or d monotone) it is averaged over 2 `min_cycles` equal blocks
//!    instead;
//! 3. a least-squares line through the averages gives the drift rate and its standard error;
//!    the label is inward / outward when |slope| > `significance` standard errors, the total
//!    drift (slope × the span the averages cover) is at least `min_drift`, the series covers
//!    at least `min_trend_duration`, and the drift persists: a line through the later half of
//!    the averages drifts the same way at no less than `persistence` times the whole rate (a
//!    start transient relaxing onto a steady orbit is not migration); otherwise undetermined.
//!    Shear has no reference point: migration is always undetermined there.
//!
//! **Dynamics.** On the samples with a defined frame (in Taylor–Green also outside the centre
//! disc d < `center_radius`, where the frame follows a vanishing v∞(c)), θ and α are stitched
//! across gaps keeping only their change modulo π and 2π. With H = (max θ − min θ)/π
//! completed half-turns and the analysed span T ≥ `min_dynamics_duration`:
//! tumbling if H ≥ 2 (the contract's "repeatedly"); tank-treading if H < 1, θ stays within a
//! quarter turn (π/2) over the last half of T and α winds through at least one turn (2π) over
//! that last half; otherwise undetermined. Tumbling
//! period: mean spacing of the first passages of θ through θ₀ ∓ kπ (after the first, which
//! may hold a start transient). Tank-treading: frequency = |slope of α| / 2π over the last half;
//! inclination = time mean of θ over the last half wrapped to (−90°, 90°]; swing amplitude =
//! √2 × RMS of θ about that mean; swinging when above `swing_amplitude_deg`.
//!
//! **Settled** (the run may stop: the labels can no longer change): a decisive migration event
//! or untrusted samples (later samples are ignored, so nothing can change); or both labels
//! final: migration final in shear (always undetermined) or when the trend is beyond
//! `settle_significance` standard errors with a total drift ≥ 2 `min_drift` over
//! ≥ 2 `min_cycles` averages and the later half's own slope beyond `significance` standard
//! errors; dynamics final when θ has wound through ≥ 3 half-turns (H only grows, and H ≥ 2 is
//! tumbling), or when tank-treading holds over T ≥ `long_duration`. The tank-treading and
//! trend rules are the heuristic part: they assume that a state held that long persists.
//!
//! # Thresholds ([`Thresholds::default`], lengths in R, times in the flow's time unit)
//!
//! | field | default | why |
//! |---|---|---|
//! | `min_dynamics_duration` | 10 | one membrane turn in shear takes 4π/γ̇ ≈ 12.6 (a circle turns at γ̇/2), the Taylor–Green core turns once per 2; below 10 the reorientation from the start angle (up to π/2) dominates θ |
//! | `long_duration` | 100 | two orbits near a Taylor–Green cell edge (≈ 50 each, spec): θ bounded that long while α winds (≈ 8 turns at 0.5 rad per time unit) is a steady state |
//! | `min_trend_duration` | 100 | the same two orbits: a shorter "trend" can be one orbit's excursion of d; the spec expects drifts near the edge to take hundreds of time units |
//! | `min_cycles` | 4 | four d-oscillations make one orbit near the edge (spec); four averages leave two degrees of freedom for the slope's error; settling needs 8 (two orbits) |
//! | `significance` | 3 | 3σ: a false call about once in 370 judgements if the averages scatter normally (more often with few averages: Student's t) |
//! | `settle_significance` | 5 | stopping the run is irreversible, so it needs a margin on the label's 3σ |
//! | `persistence` | 1/3 | a steady drift passes easily (its later half matches the whole), as does an accelerating one; an exponential approach passes until it has covered ~96 % of its way (window ≈ 3.2 decay times); a relaxation that has stopped fails |
//! | `min_drift` | 0.5 | half a vesicle radius: above what an uneven orbit leaves in cycle means (the spec's λ = 1 edge case swings 0.7 R peak to peak with no resolvable drift), small against the 9 R half-cell; settling needs 1 R |
//! | `oscillation_floor` | 0.02 | an oscillation of d this small (1/25 of `min_drift`) cannot bias averages; below it d is its own cycle average |
//! | `center_radius` | 0.5 | a quarter of the vesicle's own half-length (≈ 1.9 R at ν = 0.6), so the vesicle covers the centre; there v∞ ≈ γ̇ d is small and its direction, the frame of θ, turns with the centroid's position about the centre (those samples are left out of the dynamics); arrival is required from d ≥ 1 R so that a vesicle slowly leaving an unstable centre is not called inward |
//! | `center_dwell` | 10 | the vortex core turns at γ̇ = π rad per time unit: 10 time units are five turns spent at the centre, not a pass |
//! | `swing_amplitude_deg` | 10 | the issue's value: an order above the fraction of a degree that sampling noise puts on a resolved steady θ, and the amplitude is measured over whole swing cycles so a steady angle with noise reads ≪ 10° |
//! | `max_area_error` | 0.01 | a 1 % area change moves the reduced area ν = 4πA/L² by 1 % (0.006 at ν = 0.6): past that the run no longer models the vesicle it started as; with its correction on the solver keeps the error near 1e-14 |
//!
//! The defaults are the same for every flow but one ([`Thresholds::for_flow`]); a [`Context`]
//! carries its own [`Thresholds`] to change them.
//!
//! **Taylor–Couette** (`min_trend_duration` 20, `long_duration` 30). The two 100-time-unit
//! windows above are sized by the Taylor–Green orbit, along which the flow a vesicle sees
//! changes (flow-line curvature and strain vary around a cell), so d and θ swing once per
//! orbit and a state must be seen over two orbits. (a/r) e_θ is axisymmetric: along a circular
//! orbit the flow in the vesicle's frame is steady, d = r changes only by migration and θ is
//! steady once the start transient (the reorientation from the start angle,
//! `min_dynamics_duration` = 10) is over. The windows only need to cover that transient with a
//! margin: a trend over 20 (twice the transient) and a tank-treading state held for 30 (its
//! last half, 15, free of the transient, while α must still wind a full turn in it). The other
//! guards are unchanged: a 5σ slope over 8 block means, a total drift of 1 R, a later half
//! drifting the same way (which an exponential relaxation onto a steady radius fails).
//! Measured on the paper's Fig. 2 case (λ = 1, a = −40, start at 10 R; `tests/labels.rs`):
//! d falls smoothly from 10 R, inward and tank-treading, both settled by t ≈ 40, long before
//! the vesicle reaches the singular core of a/r at t ≈ 76.6.

//!
//! # Labels on the paper's cases (measured; pinned in `tests/labels.rs`)
//!
//! | case | resolution | labels |
//! |---|---|---|
//! | shear, Ca = 2, λ = 2 | N = 32, Δt = 2e-3 | tank-treading, 11.70° |
//! | shear, Ca = 2, λ = 6 | N = 32, Δt = 2e-3 | tumbling |
//! | Taylor–Couette, a = −40, r0 = 10 R, λ = 1 (Fig. 2) | N = 32, Δt = 5e-3 | inward, tank-treading, −19.5°; settled at t = 37.25 |
//! | Taylor–Green, Ca = 17, λ = 10, 0.1ℓ from the centre (Fig. 1d) | N = 48, Δt = 1e-3 | inward (at the centre from t ≈ 190), dynamics undetermined (one flip of θ): the paper's outward + tumbling does not survive refinement (N = 32, 48, 64; Δt down to 2e-4) |
//! | Taylor–Green, λ = 1, 0.12ℓ from the edge (Fig. 1c), Ca = 17 | N = 32, Δt = 1e-3: d(100) = 1.348 R; N = 64, Δt = 5e-4: d(100) = 1.340 R | inward, dynamics undetermined at both (θ bounded, but α stops winding near the centre, where the vesicle co-rotates with the vortex core) |
//! | the same, Ca = 40.5 | N = 32: d(100) = 1.547 R; N = 64: 1.531 R | inward, undetermined at both |
//!
//! The Fig. 1c case, open in the spec, is settled here: the same labels at both resolutions and
//! both readings of Ca. It never settles early (its dynamics label never becomes final), so early
//! stop saves nothing there; on the Fig. 1d case it saves 55 %, on the Fig. 2 case 51 % of the
//! full run.

mod classifier;
mod dynamics;
mod migration;
mod sample;
mod stats;
mod trajectory_csv;

#[cfg(test)]
mod tests;

pub use classifier::{Classifier, Verdict, classify};
pub use dynamics::{Dynamics, DynamicsReport};
pub use migration::{Migration, MigrationReport};
pub use sample::{Context, FlowKind, Sample, Thresholds};
pub use trajectory_csv::{TrajectoryError, parse_trajectory, read_trajectory};
