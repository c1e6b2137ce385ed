//! Labels a vesicle trajectory from the solver's per-output-step measurements.
//!
//! Two labels, as in `shared/spec/physics.md` ("Classification"), and one fact:
//!
//! - **migration** — [`Migration::Inward`], [`Migration::Outward`], [`Migration::None`] or
//!   [`Migration::Undetermined`]: the trend of the *cycle-averaged* dispersion d (distance of
//!   the centre from the flow's reference point, in R), never of raw d, which oscillates within
//!   a tumble or an orbit around a vortex. In Taylor–Green, leaving the starting cell is
//!   decisively outward and sitting at the vortex centre decisively inward. `none` is a bound,
//!   not an absence of evidence: the drift is shown to be smaller than a stated rate
//!   ([`MigrationReport::drift_bound`]).
//! - **dynamics** — [`Dynamics::Tumbling`], [`Dynamics::TankTreading`] or
//!   [`Dynamics::Undetermined`]: whether the main-axis angle θ (an axis without a head, so
//!   modulo π) winds through half-turns, or stays bounded while the membrane marker angle α
//!   winds. Large bounded θ oscillations are tank-treading with the `swinging` flag. In
//!   Taylor–Green it is the regime *while the vesicle orbits* the vortex centre: judged on the
//!   samples before the orbit ends ([`DynamicsReport::orbit_ended_at`]), final from then on.
//! - **centred** — [`Verdict::centred`]: in Taylor–Green, the time the vesicle reached the
//!   vortex centre and stayed there, co-rotating with the core. Near the centre the strain
//!   that drives tank-treading vanishes and α stops winding; that is a fact about where the
//!   vesicle went, not a regime, so it never makes the dynamics `undetermined`.
//!
//! For a crowd (several vesicles in one flow), [`ensemble::ensemble`] labels the ensemble from
//! every vesicle's verdict and samples: fractions per class, the mean drift with its σ over
//! vesicles and time, the majority dynamics, the separation of two classes, the spreading.
//!
//! `undetermined` means "could not decide within the samples given" (the scene's duration, or
//! for dynamics the orbit), never a guess. Nothing here depends on the solver: a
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
//! frequency, inclination, swing amplitude, membrane turns, end of the orbit, drift bound), and
//! `centred`. Everything serializes with serde; labels as `"inward"`, `"outward"`, `"none"`,
//! `"undetermined"`, `"tumbling"`, `"tank_treading"`, and `Display` gives the same names.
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
//! 3. a least-squares line through the averages gives the **drift rate** b (R per time unit)
//!    and its standard error σ, corrected for serially correlated averages: neighbouring
//!    cycle averages err alike (a modulation spanning several cycles, a relaxing transient,
//!    the orbit's own unevenness), and counted as independent they overstate the evidence
//!    (measured on synthetic AR(1) wander with ρ = 0.8: the independent σ is 3.3 × too small).
//!    The residuals' lag-1 autocorrelation r₁ shrinks the n averages to
//!    n_eff = n (1 − r₁)/(1 + r₁) independent ones, and σ² = Σe²/(n_eff − 2)/Sxx (Santer et al.
//!    2000, *J. Geophys. Res.* 105, 7337: the standard correction for trend significance in an
//!    autocorrelated series; it needs no bandwidth choice, which a few dozen averages cannot
//!    support). The report keeps the uncorrected σ beside it;
//! 4. the label is **inward / outward** when the drift is *significant* (|b| > `significance`
//!    σ), *faster than the rate threshold* (the resolution's `drift_floor`, or the user's
//!    `negligible_rate` if larger) and *persistent* (a line through the later half of the
//!    averages drifts the same way at no less than `persistence` × |b|), over a series of at
//!    least `min_trend_duration`; however slow: a migration of 10⁻⁴ R per time unit is a
//!    migration, and the rate says how slow;
//! 5. a significant drift that is not persistent is a **relaxation** (onto an orbit), judged on
//!    its later half; otherwise the whole window is judged. The label is **none** when the
//!    judged drift is not significant, or not faster than the rate threshold, over averages
//!    spanning at least `no_drift_duration` (the whole window's, for a relaxation too) and
//!    resting on at least `min_cycles` effectively independent averages: `none` states its bound
//!    |b| + `significance` σ ([`MigrationReport::drift_bound`]), never "exactly zero";
//!    otherwise undetermined (a relaxation still drifting, too short a span, or too few
//!    independent averages to bound: a smooth curve through them, as an accelerating drift
//!    draws, reads as autocorrelation), the reason says which. A monotone d (no oscillation,
//!    block means) keeps the independent-residual σ: its direction is not in doubt.
//!
//! Shear has no reference point: migration is always undetermined there.
//!
//! **Dynamics.** In Taylor–Green only the orbit counts: the samples before the first one with
//! d < `orbit_radius` after the vesicle has been at d ≥ 2 `orbit_radius` (an arrival from
//! outside; a vesicle started nearer the centre than that orbits until it is centred, and the
//! samples in the centre disc never count). Once the orbit has ended the label is final, so
//! it is decided before the vesicle reaches the centre. On those samples with a defined frame
//! (in Taylor–Green also outside the centre
//! disc d < `center_radius`, where the frame follows a vanishing v∞(c)), θ and α are stitched
//! across gaps keeping only their change modulo π and 2π. With H = (max θ − min θ)/π
//! completed half-turns and the analysed span T ≥ `min_dynamics_duration`:
//! tumbling if H ≥ 2 (the contract's "repeatedly"); tank-treading if H < 1, θ stays within a
//! quarter turn (π/2) over the last half of T and the membrane winds: α − θ (the marker
//! relative to the main axis, constant under a rigid rotation) changes by at least
//! `min_membrane_turns` turns from `min_dynamics_duration` after the first analysed sample (the
//! start transient) to the last; otherwise undetermined. (The one-turn window was the last half of
//! T; on a Taylor–Green orbit that spirals in, the strain and with it the membrane's rate fall
//! along the orbit, so the last half is its weakest part: on the Fig. 1c case α turns 0.76 in
//! the last half of the orbit and 2.31 after the transient, θ within 0.12 half-turns.) Tumbling
//! period: mean spacing of the first passages of θ through θ₀ ∓ kπ (after the first, which
//! may hold a start transient). Tank-treading: frequency = |slope of α| / 2π over the last half;
//! inclination = time mean of θ over the last half wrapped to (−90°, 90°]; swing amplitude =
//! √2 × RMS of θ about that mean; swinging when above `swing_amplitude_deg`.
//!
//! **Settled** (the run may stop: the labels and `centred` can no longer change): a decisive
//! migration event or untrusted samples (later samples are ignored, so nothing can change); or
//! both labels final, except that in Taylor–Green an `inward` vesicle whose orbit has ended
//! settles only when it is centred (the decisive event), so that an early-stopped run of a
//! vesicle that came within `orbit_radius` says when it reached the centre (measured: 50–70
//! time units after the orbit ends; a vesicle that never gets there runs to the end of the
//! scene). A slow inward drift still orbiting (λ = 7.2, Ca = 6.1 on the grid: −0.0022 R per time
//! unit at d ≈ 4 R) settles on its trend, and so does a tank-treader whose trend and
//! `long_duration` both hold before its orbit ends: those early-stopped runs end before any
//! centring. Final labels: migration final in shear (always undetermined), or for a migration
//! when |b| > `settle_significance` σ, |b| − `significance` σ is still above the rate
//! threshold, the later half's own slope is beyond `significance` of its σ in the same sense,
//! over ≥ 2 `min_cycles` averages spanning `min_settle_duration` (or sooner once the averages
//! have drifted `settle_drift`); or for `none` when it holds over averages spanning
//! ≥ 2 `no_drift_duration` and the later half shows no resolved drift either; dynamics final when θ has wound through
//! ≥ 3 half-turns (H only grows, and H ≥ 2 is tumbling), when tank-treading holds over
//! T ≥ `long_duration`, or (Taylor–Green) when the orbit has ended, whatever the label then.
//! The tank-treading, trend and `none` rules are the heuristic part: they assume that a state
//! held that long persists; the real-run replays of the crate's `replay` example check it
//! (early-stopped labels equal the full run's on every point measured).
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
//! | `persistence` | 1/2 | a steady drift passes easily (its later half matches the whole), as does an accelerating one; an exponential relaxation passes only while the window is under 2.35 decay times (later half / whole = 0.56 at 2, 0.40 at 3), and a relaxation that has stopped fails |
//! | `drift_floor` | 1e-5 | the `balanced` preset's measured floor: the largest difference between the rate at `balanced` and at a finer resolution over the same window on the slow points of the paper's grid (docs/rates.md); a rate not above it is not resolved |
//! | `negligible_rate` | 0 | off: a user who calls slower drifts negligible sets it (a vesicle at 10⁻⁴ R per time unit takes 45,000 time units to cross the 4.5 R to a cell edge); the threshold in force is reported with every label |
//! | `min_settle_duration` | 200 | a slow migration may stop the run only after four orbits near the cell edge (the long runs of docs/rates.md: no slow drift changed sign after t = 200) |
//! | `settle_drift` | 1 | or sooner once the cycle averages have moved a vesicle radius: a drift that large is no orbit's unevenness |
//! | `min_early_settle_duration` | 200 | off (equal to `min_settle_duration`): below it, a drift more significant than the O'Brien–Fleming boundary z ≥ 5 (200/T)^{3/2} settles over a span T ≥ this ([`Thresholds::settle_span`]); replayed on the paper sweep a floor of 100 saved 11 % of the time simulated and changed one label (docs/speed-accuracy.md) |
//! | `no_drift_duration` | 200 | twice `min_trend_duration` (four orbits near the cell edge): a `none` must cover more than the shortest window a trend is called on; it settles over 400 |
//! | `oscillation_floor` | 0.02 | an oscillation of d this small (1/25 of half a radius) cannot bias averages; below it d is its own cycle average |
//! | `center_radius` | 0.5 | a quarter of the vesicle's own half-length (≈ 1.9 R at ν = 0.6), so the vesicle covers the centre; there v∞ ≈ γ̇ d is small and its direction, the frame of θ, turns with the centroid's position about the centre (those samples are left out of the dynamics); arrival is required from d ≥ 1 R so that a vesicle slowly leaving an unstable centre is not called inward |
//! | `orbit_radius` | 2 | the vesicle's half-length at ν = 0.6 (≈ 1.9 R): inside it the vesicle covers the vortex centre and turns with the core instead of orbiting it (α stops winding: measured on λ = 1, Ca = 6.1 from 4.5 R, |dα/dt| falls from 0.1–0.2 rad per time unit at d = 2.8–4.5 R to 0.04 at 1.9–2.8 R, 0.011 at 1.5–1.9 R and 0.003 at 1.2–1.5 R, while θ stays within 0.03 rad); the hysteresis (an arrival from 2 `orbit_radius`) keeps a vesicle started near the centre and oscillating about 2 R orbiting |
//! | `min_membrane_turns` | 0.5 | α − θ stays constant under a rigid rotation, so a tumbling or rigidly turning body keeps it within noise (the Fig. 1d vesicle, locked after its flip: 0.04 turns); half a turn has carried every material point half way round the membrane relative to the axis, membrane motion no noise makes. A full turn was the standard when only the last half of T was looked at; on a Taylor–Green orbit that spirals in from a quarter cell (λ ≤ 1.93), the orbit lasts 47–74 time units and the membrane turns 0.58–0.83 times on it, with θ bounded |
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
//! guards are unchanged: a 5σ slope over 8 block means, a later half drifting the same way
//! (which an exponential relaxation onto a steady radius fails).
//! `none` keeps its Taylor–Green span (200, settling over 400): no Taylor–Couette case has
//! been measured that runs that long without reaching the core.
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
//! | Taylor–Green, Ca = 17, λ = 10, 0.1ℓ from the centre (Fig. 1d) | N = 48, Δt = 1e-3 | inward, centred at t = 189.9; dynamics undetermined (one flip of θ, 1.004 half-turns, then a locked orientation with the membrane still: α 0.04 turns over the last half): the paper's outward + tumbling does not survive refinement (N = 32, 48, 64; Δt down to 2e-4) |
//! | Taylor–Green, λ = 1, 0.12ℓ from the edge (Fig. 1c), Ca = 17, 200 time units | N = 32, Δt = 1e-3: d(100) = 1.355 R (earlier N = 64, Δt = 5e-4: 1.340 R) | inward (−0.072 ± 0.0003 R per time unit), tank-treading on the orbit (ended t = 82.55; membrane 2.31 turns, θ within 0.12 half-turns, 18.0°), centred at t = 132.60; both labels final at t = 100.45, settled at the centring, t = 142.95 |
//! | the same, Ca = 40.5 | N = 32: d(100) = 1.547 R (N = 64: 1.531 R) | inward, tank-treading (orbit ended t = 87.25; 2.35 turns, 18.2°), centred at t = 139.05; settled at t = 149.45 |
//! | grid point λ = 100, Ca = 0.1304, 500 time units | balanced (N = 48) | outward (1.2e-4 R per time unit, 55σ, the later half the same), tumbling; settled at t ≈ 210 |
//!
//! Early stop saves 28.5 % / 25.3 % of the Fig. 1c case's 200 time units (it waits for the
//! centring), 55 % on the Fig. 1d case, 51 % on the Fig. 2 case.
//!
//! What the labels are on the paper's phase-diagram grid, and what its slow tumbling vesicles do
//! over ten times its horizon, is measured in the manual (`docs/labels.md`, `docs/rates.md`).

mod classifier;
mod dynamics;
pub mod ensemble;
mod migration;
mod sample;
mod stats;
mod trajectory_csv;

#[cfg(test)]
mod tests;

pub use classifier::{Classifier, Verdict, classify};
pub use dynamics::{Dynamics, DynamicsReport};
pub use migration::{Migration, MigrationReport};
pub use sample::{Context, DRIFT_FLOOR, FlowKind, Sample, Thresholds};
pub use trajectory_csv::{TrajectoryError, parse_trajectory, read_trajectory};
