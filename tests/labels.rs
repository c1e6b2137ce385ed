//! Real-run label tests: the solver and the classifier together, on the paper's cases
//! (reduced area 0.6 everywhere).
//!
//! Each test asserts the labels the solver + classifier actually produce. Where that differs
//! from the paper, the test asserts the measured label and a comment gives the numbers, so the
//! disagreement stays visible and regression-protected. No threshold is changed here: every
//! verdict uses `classifier_context`, i.e. the defaults of `vesphase_classify::Thresholds`.
//!
//! # Early stop without a second simulation
//!
//! Every case is simulated once, to its full duration, while two classifiers watch it: a
//! [`ClassifyObserver`] with early stop (exactly the observer `vesphase run` uses) and one
//! without. The time at which the early-stop observer first answers `Ok(false)` is where an
//! early-stopped run would have ended, and its verdict then is that run's verdict; the plain
//! classifier's verdict at the end is the full run's. The solver is deterministic, so this is
//! equivalent to two runs (the early-stopped run sees the same samples up to its stop), at half
//! the cost. `shear_lambda6_tumbles` also checks that equivalence against a genuine
//! early-stopped run.
//!
//! Runtime: ≈ 200 s in release on the project's 2-core machine (tests on 2 threads, one core
//! busy with another simulation: 199.6 s measured), dominated by the N = 48 Taylor–Green
//! λ = 10 case (450 time units, 92–133 s) and the grid point λ = 100 (500 time units, 58–77 s);
//! each test prints its numbers (`-- --nocapture`).

mod common;
use common::label_cases::{assert_early_stop_agrees, opt, run_case};
use vesphase_classify::{Dynamics, Migration};
use vesphase_solver::{Scene, Simulation, Status};
use vesphase_sweep::run::ClassifyObserver;

fn shear_scene(lambda: f64, duration: f64) -> String {
    format!(
        r#"{{
  "flow": {{"kind": "shear"}}, "capillary": 2, "viscosity_ratio": {lambda},
  "vesicle": {{"reduced_area": 0.6, "center": [0, 0], "angle_deg": 45}},
  "duration": {duration},
  "resolution": {{"points": 32, "dt": 0.002, "order": 2}},
  "output": {{"every": 50}}
}}"#
    )
}

/// Shear, Ca = 2, λ = 2: tank-treading (the paper: tank-treading for λ < 4).
///
/// Duration 120, not 60: θ is steady at 0.2045 rad (11.7°) from t ≈ 12 on and α winds
/// steadily at ≈ 0.2 rad per time unit, but over 60 time units α turns only 0.99 of a turn over
/// the last half, one hundredth short of the classifier's one turn: a 60-unit run is labelled
/// `undetermined` on that knife edge. 120 units give ≈ 2 turns over the last half and let
/// tank-treading settle (bounded for ≥ `long_duration` = 100), so early stop has something to
/// save.
#[test]
fn shear_lambda2_tank_treads() {
    let c = run_case("shear λ=2", &shear_scene(2.0, 120.0));
    let v = &c.verdict_full;
    assert_eq!(c.status, Status::Completed);
    assert_eq!(v.dynamics, Dynamics::TankTreading, "{}", v.reason);
    // Shear has no reference point: migration is undetermined, always.
    assert_eq!(v.migration, Migration::Undetermined, "{}", v.reason);
    let incl = v.dynamics_report.inclination_deg.expect("inclination");
    // Measured 11.72° (printed to 0.01°). Resolution: the mean θ over the last half is
    // 11.716° at this N = 32, Δt = 2·10⁻³ and 11.701° at N = 64, Δt = 10⁻³ (docs/validation.md's
    // sweep, N = 48: 11.70°). Tolerance 0.05°: the 0.015° resolution difference, the 0.005°
    // rounding, a margin of 2.5×.
    assert!((incl - 11.72).abs() < 0.05, "inclination {incl}°");
    assert!(!v.dynamics_report.swinging, "{}", v.reason);
    let freq = v
        .dynamics_report
        .tank_treading_frequency
        .expect("frequency");
    // Measured 0.0327 turns per time unit (printed to 4 digits). Resolution: the α − θ winding
    // rate over the last half is 0.032976 at N = 32 and 0.032951 at N = 64, Δt = 10⁻³ (a
    // 2.4·10⁻⁵ difference). Tolerance 2·10⁻⁴: that difference and the 5·10⁻⁵ rounding with a
    // margin of 2.5×; the sign and size of the membrane's rotation are what is pinned.
    assert!((freq - 0.0327).abs() < 2e-4, "frequency {freq}");
    assert!(v.settled, "{}", v.reason);
    // Settles once tank-treading has held for 100 time units.
    let t = c
        .settled_at
        .expect("tank-treading settles within 120 time units");
    assert!((100.0..=110.0).contains(&t), "settled at {t}");
    assert_early_stop_agrees(&c);
}

/// Shear, Ca = 2, λ = 6: tumbling, θ winding through several half-turns at a steady period.
#[test]
fn shear_lambda6_tumbles() {
    let scene_json = shear_scene(6.0, 60.0);
    let c = run_case("shear λ=6", &scene_json);
    let v = &c.verdict_full;
    assert_eq!(c.status, Status::Completed);
    assert_eq!(v.dynamics, Dynamics::Tumbling, "{}", v.reason);
    assert_eq!(v.migration, Migration::Undetermined, "{}", v.reason);
    // θ winds through ≈ 3.5 half-turns in 60 time units (measured 3.47).
    assert!(v.dynamics_report.theta_half_turns >= 3.0, "{}", v.reason);
    let period = v.dynamics_report.tumbling_period.expect("period");
    // Measured 15.51 (printed to 0.01). Resolution: the half-turns (θ through multiples of π,
    // interpolated) last 15.516, 15.506 at this N = 32, Δt = 2·10⁻³ and 15.521, 15.511 at
    // N = 64, Δt = 10⁻³ (5·10⁻³ apart). Tolerance 0.02: that, the 5·10⁻³ rounding, margin 2×.
    assert!((period - 15.51).abs() < 0.02, "period {period}");
    // Settles at three half-turns, well before the end (measured t = 46.9).
    let t = c.settled_at.expect("tumbling settles at three half-turns");
    assert!(t < c.scene.duration, "settled at {t}");
    assert_early_stop_agrees(&c);

    // The one-run equivalence, checked once against a genuine early-stopped run.
    let scene = Scene::from_json(&scene_json).unwrap();
    let mut sim = Simulation::new(&scene).unwrap();
    let mut early = ClassifyObserver::new(&scene, true);
    let outcome = sim.run(&mut early);
    assert!(
        matches!(outcome.status, Status::Stopped(_)),
        "{:?}",
        outcome.status
    );
    assert_eq!(outcome.t, t, "genuine early stop at a different time");
    assert_eq!(
        &early.classifier.verdict(),
        c.verdict_at_settle.as_ref().unwrap()
    );
    eprintln!(
        "[shear λ=6] genuine early-stopped run: stopped at t = {:.2}, same verdict",
        outcome.t
    );
}

/// Taylor–Couette as in the paper's Fig. 2 (λ = 1): a = −40 at r0 = 10 (Ca = 0.8 there).
///
/// The paper: inward migration and tank-treading. Measured here, agreeing:
/// - d falls monotonically (every one of the ~300 samples) from 10 R to 7.70 R at t = 50,
///   5.40 R at t = 70, 3.7 R at t = 75, and the migration accelerates into the singular core
///   of a/r: at t ≈ 76.6 the vesicle (half-length ≈ 1.9 R) reaches r ≈ 1.2 R, straddles the
///   singularity and the run fails (length error 6.5–7.5 % in one step). Converged: N = 64 with
///   dt = 0.0025, and N = 32 with the area/length correction, give d(50) = 7.700 and fail at
///   t = 76.58–76.59 the same way.
/// - θ stays at −0.33 rad (−19°) until the core while α winds: tank-treading.
/// - With the Taylor–Couette windows (`Thresholds::for_flow`: a steady flow along the orbit),
///   both labels settle well before the core, so early stop ends the run cleanly, with the
///   labels of the full (failing) run.
#[test]
fn taylor_couette_fig2_lambda1() {
    let c = run_case(
        "Taylor–Couette λ=1",
        r#"{
  "flow": {"kind": "taylor_couette", "clockwise": true}, "capillary": 0.8, "viscosity_ratio": 1,
  "vesicle": {"reduced_area": 0.6, "center": [10, 0], "angle_deg": 90},
  "duration": 300,
  "resolution": {"points": 32, "dt": 0.005, "order": 2},
  "output": {"every": 50}
}"#,
    );
    let v = &c.verdict_full;
    // The full run fails when the vesicle reaches the singular core at t ≈ 76.6.
    assert!(
        matches!(c.status, Status::Failed(_)),
        "expected the run to reach the core and fail: {:?}",
        c.status
    );
    assert!((70.0..85.0).contains(&c.final_t), "failed at {}", c.final_t);
    // The physics: d decreases at every sample, from 10 R to below 2 R.
    let d: Vec<f64> = c.samples.iter().map(|s| s.dispersion.unwrap()).collect();
    assert!(
        d.windows(2).all(|w| w[1] < w[0]),
        "d is not monotonically decreasing"
    );
    assert!(
        (c.d_at(50.0) - 7.70).abs() < 0.05,
        "d(50) = {}",
        c.d_at(50.0)
    );
    assert!(d[d.len() - 1] < 2.0, "final d {}", d[d.len() - 1]);
    eprintln!(
        "[Taylor–Couette λ=1] d(0) = {:.3}, d(25) = {:.3}, d(50) = {:.3}, d(70) = {:.3}, \
         d(end) = {:.3}; area error of the last (failing step's) sample {:.2e}",
        d[0],
        c.d_at(25.0),
        c.d_at(50.0),
        c.d_at(70.0),
        d[d.len() - 1],
        c.samples[c.samples.len() - 1].area_error
    );
    assert_eq!(v.migration, Migration::Inward, "{}", v.reason);
    assert_eq!(v.dynamics, Dynamics::TankTreading, "{}", v.reason);
    let incl = v.dynamics_report.inclination_deg.unwrap();
    assert!((-30.0..-10.0).contains(&incl), "inclination {incl}°");
    assert_early_stop_agrees(&c);
    // Early stop saves at least half of what the full run simulates: the full run ends at the
    // core (t ≈ 76.6), not at the scene's 300.
    let settled = c.settled_at.expect("never settled");
    let saving = 1.0 - settled / c.final_t;
    eprintln!(
        "[Taylor–Couette λ=1] settled at t = {settled:.2}: saves {:.1} % of the full run's \
         {:.2} time units ({:.1} % of the scene's {})",
        100.0 * saving,
        c.final_t,
        100.0 * (1.0 - settled / c.scene.duration),
        c.scene.duration
    );
    assert!(
        saving >= 0.5,
        "early stop saves only {:.1} %",
        100.0 * saving
    );
}

fn taylor_green_scene(
    ca: f64,
    lambda: f64,
    center: [f64; 2],
    points: usize,
    dt: f64,
    duration: f64,
) -> String {
    format!(
        r#"{{
  "flow": {{"kind": "taylor_green", "vortex_size": 18}}, "capillary": {ca}, "viscosity_ratio": {lambda},
  "vesicle": {{"reduced_area": 0.6, "center": [{}, {}], "angle_deg": 90}},
  "duration": {duration},
  "resolution": {{"points": {points}, "dt": {dt}, "order": 2, "area_length_correction": true}},
  "output": {{"every": 50}}
}}"#,
        center[0], center[1]
    )
}

/// Taylor–Green, Ca = 17, λ = 10, started 0.1ℓ from the vortex centre (the paper's Fig. 1d).
///
/// DISAGREES WITH THE PAPER, which reports outward migration and tumbling. Our refinement study
/// (N = 32 and 64, dt = 1e-3 and 5e-4, agreeing to 1 %) and this N = 48 run show instead:
/// d rises from 1.80 R to 2.63 R at t ≈ 32 during one flip, then falls steadily (1.27 R at
/// t = 80, 0.72 R at t = 150) and enters the centre disc d < 0.5 R at t ≈ 190; it stays there
/// (crosses the centre at t ≈ 290 and sits at d ≈ 0.25 R up to t = 450). θ turns through one
/// half-turn (0 → −π, most of it in the first ~40 time units, approaching −π slowly) and then
/// stays aligned: no repeated tumbling.
///
/// The classifier says `inward` (decisive: at the centre for 10 time units, t ≈ 200), centred
/// at t = 189.9, and `undetermined` dynamics: θ spans 1.004–1.005 half-turns (−3.155 rad at
/// most) over the 190 time units before the centre — one flip, not the contract's "winds
/// through π … repeatedly", which the classifier reads as two half-turns; after the flip the
/// orientation locks and the membrane does not move (α 0.04 turns over the last half): not
/// tank-treading either. Neither regime within the duration: `undetermined` is the honest
/// label for "one flip, then locked co-rotation", which the two labels have no name for. (An earlier rule also accepted one half-turn over 100
/// time units and called this `tumbling`, with a meaningless "period" of ≈ 153, the time to
/// first pass −π; it was aligned with the contract's definition, not with this case.)
///
/// Early stop: duration 450 (not 200) so that the settled verdict (t ≈ 200) comes before
/// half of it; the early-stopped run simulates ≈ 44–45 % of the duration.
/// (Ranges: two solver versions of the same day, before and after a change of its
/// redistribution policy; the labels did not change.)
#[test]
fn taylor_green_fig1d_lambda10_near_centre() {
    let c = run_case(
        "Taylor–Green λ=10 centre",
        &taylor_green_scene(17.0, 10.0, [7.2, 9.0], 48, 0.001, 450.0),
    );
    let v = &c.verdict_full;
    assert_eq!(c.status, Status::Completed);
    eprintln!(
        "[Taylor–Green λ=10 centre] d(0) = {:.3}, d(32) = {:.3}, d(100) = {:.3}, d(150) = {:.3}, \
         d(200) = {:.3}, d(300) = {:.3}, d(end) = {:.3}; θ(40) = {:.3}, θ(150) = {:.3}",
        c.d_at(0.0),
        c.d_at(32.0),
        c.d_at(100.0),
        c.d_at(150.0),
        c.d_at(200.0),
        c.d_at(300.0),
        c.d_at(c.final_t),
        c.at(40.0).theta_unwrapped.unwrap(),
        c.at(150.0).theta_unwrapped.unwrap()
    );
    // Inward (the paper: outward); the vesicle never leaves its cell.
    assert_eq!(v.migration, Migration::Inward, "{}", v.reason);
    assert!(!v.migration_report.left_start_cell);
    let arrived = v
        .migration_report
        .reached_center_at
        .expect("reached centre");
    assert!(
        (170.0..220.0).contains(&arrived),
        "reached centre at {arrived}"
    );
    // Centred is the same fact, on the verdict; started at 1.8 R (inside 2 `orbit_radius`),
    // the vesicle orbits until then, so no orbit end cuts the dynamics earlier.
    assert_eq!(v.centred, Some(arrived));
    assert_eq!(v.dynamics_report.orbit_ended_at, None);
    assert!(c.d_at(200.0) < 0.5 && c.d_at(c.final_t) < 0.5);
    // One flip, then locked: not tumbling (which needs θ to wind repeatedly), not tank-treading.
    assert_eq!(v.dynamics, Dynamics::Undetermined, "{}", v.reason);
    let h = v.dynamics_report.theta_half_turns;
    assert!((1.0..1.05).contains(&h), "θ half-turns {h}");
    assert_eq!(v.dynamics_report.tumbling_period, None);
    // Settled at the decisive centre event, before half of the duration.
    assert!(v.settled, "{}", v.reason);
    let t = c.settled_at.expect("settles at the centre event");
    assert!(
        c.early_fraction() <= 0.5,
        "early stop at t = {t} is {:.1} % of the duration",
        100.0 * c.early_fraction()
    );
    assert_early_stop_agrees(&c);
}

/// Taylor–Green, λ = 1, started near the cell edge (0.12ℓ from it, the paper's Fig. 1c), at the
/// spec's two readings of the paper's Ca: 17 and 40.5.
///
/// The paper: inward migration and tank-treading. Measured (N = 32, dt = 1e-3, correction on;
/// earlier runs at N = 64, dt = 5e-4 agree), over 200 time units (the scene was 120; it now
/// runs on to see the centre):
/// - d falls from 6.84 R to 1.35 R at t = 100 (Ca = 17; Ca = 40.5: 1.55 R), a steady inward
///   trend (−0.072 ± 0.0003 R per time unit over 81 cycle averages at Ca = 17, −0.068 ± 0.0003
///   over 85 at Ca = 40.5, settled at t = 100.45); the orbit ends (d < 2 R) at t = 82.55
///   (87.25) and the vesicle is centred (d < 0.5 R for 10 time units) at t = 132.60 (139.05):
///   `inward`, as in the paper. It does not stay exactly there: at t = 200 d is back at
///   0.99 R (0.62 R), the slow wandering about the core seen on the grid too.
/// - On the orbit θ stays within 0.12 half-turns (inclination 18.0° / 18.2°, swing 0.8°)
///   while the membrane (α − θ) winds 2.31 (2.35) turns after the start transient:
///   `tank_treading`, as in the paper. α slows as the strain fades towards the centre (0.76 /
///   0.65 turns over the orbit's last half, which is why the earlier last-half rule called it
///   `undetermined`), and stops once the vesicle co-rotates with the core: `centred`.
/// - Both labels are final at t = 100.45, but the early-stopped run goes on until the vesicle
///   is centred (settled at t = 142.95 / 149.45, saving 28.5 % / 25.3 % of the 200), with the same labels and centring time.
#[test]
fn taylor_green_fig1c_lambda1_near_edge() {
    let mut cases = Vec::new();
    for ca in [17.0, 40.5] {
        let c = run_case(
            &format!("Taylor–Green λ=1 edge Ca={ca}"),
            &taylor_green_scene(ca, 1.0, [2.16, 9.0], 32, 0.001, 200.0),
        );
        let v = &c.verdict_full;
        let d = &v.dynamics_report;
        eprintln!(
            "[{}] d(0) = {:.3}, d(50) = {:.3}, d(100) = {:.3}, d(end) = {:.3}; θ(100) = {:.3}; \
             membrane turns {:.3}; early-stopped run: centred {}",
            c.name,
            c.d_at(0.0),
            c.d_at(50.0),
            c.d_at(100.0),
            c.d_at(c.final_t),
            c.at(100.0).theta_unwrapped.unwrap(),
            d.membrane_turns,
            opt(c.verdict_early.centred, 2)
        );
        assert_eq!(c.status, Status::Completed);
        assert_eq!(v.migration, Migration::Inward, "{}", v.reason);
        assert!(!v.migration_report.left_start_cell);
        assert!(c.d_at(100.0) < 2.0, "d(100) = {}", c.d_at(100.0));
        // The orbit ends (d < 2 R) before the centre; the dynamics rests on it.
        let orbit_end = d.orbit_ended_at.expect("orbit ends");
        let centred = v.centred.expect("reaches the centre within 200");
        assert!(
            orbit_end < centred,
            "orbit end {orbit_end}, centred {centred}"
        );
        // Measured: orbit end 82.55 / 87.25, centred 132.60 / 139.05 (Ca = 17 / 40.5).
        assert!(
            (75.0..95.0).contains(&orbit_end),
            "orbit ended at {orbit_end}"
        );
        assert!((120.0..150.0).contains(&centred), "centred at {centred}");
        // Tank-treading on the orbit: θ within 0.12 half-turns while the membrane goes round
        // 2.31 / 2.35 times after the start transient (α only 0.76 / 0.65 turns in the orbit's
        // last half, where the strain has faded).
        assert_eq!(v.dynamics, Dynamics::TankTreading, "{}", v.reason);
        assert!((1.5..3.5).contains(&d.membrane_turns), "{}", v.reason);
        let incl = d.inclination_deg.expect("inclination");
        assert!((10.0..25.0).contains(&incl), "inclination {incl}°");
        assert!(!d.swinging, "{}", v.reason);
        // Both labels are final at t = 100.45 (the orbit over, the inward trend settled), but an
        // inward vesicle settles only once centred: the early-stopped run ends 10 time units
        // (`center_dwell`) after the arrival and reports it.
        let t = c.settled_at.expect("settles");
        assert!(
            (t - centred - 10.0).abs() < 0.5,
            "settled at {t}, centred at {centred}"
        );
        assert_eq!(c.verdict_early.centred, Some(centred));
        assert!(d.theta_half_turns < 0.5, "{}", v.reason);
        assert!(v.settled, "{}", v.reason);
        assert_early_stop_agrees(&c);
        cases.push(c);
    }
    // The paper's Ca is uncertain between 17 and 40.5: both give the same labels.
    assert_eq!(
        (
            cases[0].verdict_full.migration,
            cases[0].verdict_full.dynamics
        ),
        (
            cases[1].verdict_full.migration,
            cases[1].verdict_full.dynamics
        )
    );
}

/// A point of the Taylor–Green phase-diagram grid (`sweeps/tg-phase-paper.json`: start a quarter
/// cell from the vortex centre, balanced preset N = 48) at λ = 100, Ca = 0.1304: the vesicle
/// tumbles (one half-turn per ≈ 11.2 time units) on an orbit whose cycle-averaged d creeps
/// outward at 1.2e-4 R per time unit, 55 corrected standard errors from zero and twelve times the
/// drift floor, the same over the later half: a slow outward migration (0.06 R over 500 time
/// units, under the earlier 0.5 R threshold it was `none`). It settles at 5σ once its cycle
/// averages span `min_settle_duration` (t ≈ 210), so the early-stopped run ends there with the
/// same labels. docs/rates.md: the neighbouring λ = 26.8 point keeps this rate over 3000 time
/// units and at `accurate`.
#[test]
fn taylor_green_grid_lambda100_tumbles_and_creeps_outward() {
    let c = run_case(
        "Taylor–Green grid λ=100 Ca=0.13",
        r#"{
  "flow": {"kind": "taylor_green", "vortex_size": 18}, "capillary": 0.1304, "viscosity_ratio": 100,
  "vesicle": {"reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90},
  "duration": 500,
  "resolution": {"preset": "balanced"},
  "output": {"every": 100}
}"#,
    );
    let v = &c.verdict_full;
    let m = &v.migration_report;
    assert_eq!(c.status, Status::Completed);
    assert_eq!(v.migration, Migration::Outward, "{}", v.reason);
    assert_eq!(v.dynamics, Dynamics::Tumbling, "{}", v.reason);
    assert_eq!(v.centred, None);
    // Measured 1.18e-4 ± 2e-6 (55σ) at t ≈ 210; over the whole 500, 1.18e-4.
    let rate = m.drift_rate.expect("rate");
    assert!((0.9e-4..1.5e-4).contains(&rate), "drift rate {rate}");
    assert!(m.drift_sigmas.unwrap() > 10.0, "{}", v.reason);
    assert!(rate > 5.0 * m.rate_threshold, "{}", v.reason);
    let late = m.late_drift_rate.unwrap();
    assert!(
        (0.5 * rate..2.0 * rate).contains(&late),
        "later half {late}"
    );
    assert!(m.total_drift.unwrap().abs() < 0.2, "{}", v.reason);
    let h = v.dynamics_report.theta_half_turns;
    assert!((40.0..50.0).contains(&h), "θ half-turns {h}");
    let t = c.settled_at.expect("settles before the end");
    assert!((200.0..260.0).contains(&t), "settled at {t}");
    assert_early_stop_agrees(&c);
}
