//! The record of a run continued past its scene's duration (a sweep's extension, see
//! `policy::extend`): kept in the checkpoint while the continuation runs, so a resumed run knows
//! where it ends, and copied into `summary.json`, so the result says how far it went and why.

use serde::{Deserialize, Serialize};

/// A run that reached its scene's duration with a label undetermined, continued from its last
/// state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Extension {
    /// Where the run was when it was continued: the scene's duration.
    pub from: f64,
    /// The end of the continuation (the spec's `extend_up_to` times the duration); early stop
    /// may end it before.
    pub until: f64,
    /// Why: the labels undetermined at `from`, with the classifier's reasons.
    pub reason: String,
    /// Wall-clock seconds of the run up to `from`: the continuation cost the rest.
    pub wall_seconds_before: f64,
}
