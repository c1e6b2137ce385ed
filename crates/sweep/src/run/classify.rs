//! The classifier fed while the simulation runs: the solver's samples in the classifier's
//! terms, and the early stop once the labels are settled.

use vesphase_classify::{Classifier, Context, FlowKind};
use vesphase_solver::flows::Reference;
use vesphase_solver::{Flow, FlowSpec, Observer, ObserverError, Sample, Scene, State};

/// The classifier's view of a scene's flow.
pub fn classifier_context(scene: &Scene) -> Context {
    let start = (scene.vesicle.center[0], scene.vesicle.center[1]);
    let flow = Flow::new(&scene.flow, scene.capillary_or_zero(), start);
    let kind = match (&scene.flow, flow.reference) {
        (FlowSpec::Shear, _) => FlowKind::Shear,
        (FlowSpec::TaylorGreen { vortex_size }, Reference::Point(x, y)) => FlowKind::TaylorGreen {
            vortex_size: *vortex_size,
            cell_center: (x, y),
        },
        (FlowSpec::TaylorCouette { .. }, _) => FlowKind::TaylorCouette,
        _ => FlowKind::Other,
    };
    Context::new(kind)
}

/// The classifier's sample of a solver sample.
pub fn classifier_sample(s: &Sample) -> vesphase_classify::Sample {
    vesphase_classify::Sample {
        t: s.t,
        dispersion: s.dispersion,
        theta_unwrapped: s.theta_unwrapped,
        alpha_unwrapped: s.alpha_unwrapped,
        area_error: s.area_error,
        cx: s.cx,
        cy: s.cy,
    }
}

/// Observer feeding the classifier; with early stop it ends the run once the labels are
/// settled. The verdict is asked for every `check_every` samples (it costs O(samples)).
pub struct ClassifyObserver {
    /// The incremental classifier.
    pub classifier: Classifier,
    early_stop: bool,
    pub(crate) pushed: usize,
    settled_reason: Option<String>,
}

impl ClassifyObserver {
    /// A fresh classifier for `scene`.
    pub fn new(scene: &Scene, early_stop: bool) -> Self {
        Self {
            classifier: Classifier::new(classifier_context(scene)),
            early_stop,
            pushed: 0,
            settled_reason: None,
        }
    }
}

const CHECK_EVERY: usize = 10;

impl Observer for ClassifyObserver {
    fn observe(&mut self, sample: &Sample, _: &State) -> Result<bool, ObserverError> {
        self.classifier.push(classifier_sample(sample));
        self.pushed += 1;
        if self.early_stop && self.pushed % CHECK_EVERY == 0 {
            let v = self.classifier.verdict();
            if v.settled {
                self.settled_reason = Some(format!("labels settled: {}", v.reason));
                return Ok(false);
            }
        }
        Ok(true)
    }

    fn stop_reason(&self) -> Option<String> {
        self.settled_reason.clone()
    }
}
