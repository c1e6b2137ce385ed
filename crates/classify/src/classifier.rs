//! The incremental [`Classifier`] and the batch [`classify`].

use crate::dynamics::{self, Dynamics, DynamicsReport};
use crate::migration::{self, Migration, MigrationReport};
use crate::sample::{Context, FlowKind, Sample};
use serde::Serialize;

/// The classification of a (possibly still running) trajectory.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Verdict {
    pub migration: Migration,
    pub dynamics: Dynamics,
    /// Neither label nor `centred` can change any more under the rules, whatever samples
    /// follow: the run may stop. (In Taylor–Green an inward vesicle whose orbit has ended is
    /// settled only once centred, so that an early-stopped run reports when it reached the
    /// centre.)
    pub settled: bool,
    /// One line: both reasons and, where settled, why.
    pub reason: String,
    /// Taylor–Green: time the vesicle reached the vortex centre and stayed there (entered the
    /// disc d < `center_radius` and stayed `center_dwell`), co-rotating with the core; the
    /// migration is then inward. `None` if it did not (yet).
    pub centred: Option<f64>,
    pub migration_report: MigrationReport,
    pub dynamics_report: DynamicsReport,
    /// Samples pushed (accepted ones; see `ignored_samples`).
    pub samples: usize,
    /// Samples dropped because their time was not after the previous one's (a resumed run
    /// repeating rows) or not finite.
    pub ignored_samples: usize,
    /// Time of the last sample the labels rest on, where later samples no longer count (a
    /// decisive migration event, or untrusted samples); `None` while every sample counts.
    pub analysis_end: Option<f64>,
    /// Time of the first sample whose area error exceeded the threshold (or whose centroid
    /// was not finite); it and all later samples are ignored.
    pub unreliable_from: Option<f64>,
}

/// Incremental classifier: push samples as the run produces them, ask for a verdict at any
/// time. `verdict()` re-analyses every sample, O(n): about 1 ms at 10⁴ samples (measured on
/// the project's 2-core machine), so asking after every output sample costs O(n²) over a run
/// — fine up to ~10⁴ samples; ask every few samples beyond that.
#[derive(Clone, Debug)]
pub struct Classifier {
    context: Context,
    samples: Vec<Sample>,
    ignored: usize,
}

impl Classifier {
    pub fn new(context: Context) -> Self {
        Self {
            context,
            samples: Vec::new(),
            ignored: 0,
        }
    }

    /// Appends a sample. A sample whose time is not finite or not after the previous sample's
    /// is ignored (and counted in [`Verdict::ignored_samples`]).
    pub fn push(&mut self, sample: Sample) {
        let later = self.samples.last().is_none_or(|last| sample.t > last.t);
        if sample.t.is_finite() && later {
            self.samples.push(sample);
        } else {
            self.ignored += 1;
        }
    }

    /// The accepted samples so far.
    pub fn samples(&self) -> &[Sample] {
        &self.samples
    }

    pub fn context(&self) -> &Context {
        &self.context
    }

    /// The labels under the rules of the crate documentation, from all samples so far.
    pub fn verdict(&self) -> Verdict {
        let ctx = &self.context;
        let th = &ctx.thresholds;
        let all = &self.samples[..];
        let trusted =
            |s: &Sample| s.area_error <= th.max_area_error && s.cx.is_finite() && s.cy.is_finite();
        let bad = all.iter().position(|s| !trusted(s));
        let unreliable_from = bad.map(|i| all[i].t);
        let mut window = &all[..bad.unwrap_or(all.len())];
        let decisive = migration::decisive_event(ctx, window);
        if let Some(ev) = decisive {
            window = &window[..=ev.index()];
        }
        let frozen = decisive.is_some() || unreliable_from.is_some();
        let analysis_end = if frozen {
            window.last().map(|s| s.t)
        } else {
            None
        };
        let mig = migration::analyse(ctx, window, decisive);
        let dy = dynamics::analyse(ctx, window);
        // Taylor–Green: an inward vesicle whose orbit has ended (within `orbit_radius` of the
        // centre) but that is not yet centred is about to be: `centred` is still open and the
        // run goes on until it is (a decisive event) or the duration ends. A slow inward drift
        // still orbiting settles on its trend as before.
        let centring_open = matches!(ctx.flow, FlowKind::TaylorGreen { .. })
            && mig.label == Migration::Inward
            && decisive.is_none()
            && dy.report.orbit_ended_at.is_some();
        let settled = frozen || (mig.is_final && dy.is_final && !centring_open);
        let why = match (decisive.is_some(), unreliable_from) {
            (true, _) => "settled: decisive migration event, later samples ignored".to_string(),
            (false, Some(t)) => format!(
                "settled: area error above {} from t = {t:.3} on, later samples ignored",
                th.max_area_error
            ),
            _ if settled => "settled: both labels final".to_string(),
            _ if mig.is_final && dy.is_final => {
                "not settled: both labels final, inward and the orbit over but not yet centred"
                    .to_string()
            }
            _ => "not settled".to_string(),
        };
        let reason = if all.is_empty() {
            "no samples".to_string()
        } else {
            format!(
                "migration {}: {}; dynamics {}: {}; {why}",
                mig.label, mig.report.reason, dy.label, dy.report.reason
            )
        };
        Verdict {
            migration: mig.label,
            dynamics: dy.label,
            settled,
            reason,
            centred: mig.report.reached_center_at,
            migration_report: mig.report,
            dynamics_report: dy.report,
            samples: all.len(),
            ignored_samples: self.ignored,
            analysis_end,
            unreliable_from,
        }
    }
}

/// Classifies a whole series: the same as pushing every sample into a
/// [`Classifier`] and asking for its verdict.
pub fn classify(context: &Context, samples: &[Sample]) -> Verdict {
    let mut c = Classifier::new(*context);
    for &s in samples {
        c.push(s);
    }
    c.verdict()
}
