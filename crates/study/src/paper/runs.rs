//! The paper's runs: which figure needs which run, and where each run's scene file is.

use std::path::{Path, PathBuf};

/// A figure of `vesphase figure`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FigureName {
    /// Fig. 1 (a–d) at Ca = 17, and the same at Ca = 40.5 (fig1-ca40.5.svg).
    Fig1,
    /// Fig. 2: Taylor–Couette, λ = 1 and 10.
    Fig2,
    /// Fig. 3: dispersion and angles of the two Fig. 1 vesicles (Ca = 17).
    Fig3,
    /// Fig. 5: shear, Ca = 2, λ = 2 … 5.
    Fig5,
    /// The robustness runs of the paper's Discussion and Appendix.
    Robustness,
    /// Everything above.
    All,
}

impl FigureName {
    /// Every name, in the order `vesphase figure --help` lists them.
    pub const ALL: [FigureName; 6] = [
        FigureName::Fig1,
        FigureName::Fig2,
        FigureName::Fig3,
        FigureName::Fig5,
        FigureName::Robustness,
        FigureName::All,
    ];
    /// The figure of a command-line name (`fig1` … `robustness`, `all`).
    pub fn from_name(name: &str) -> Option<FigureName> {
        Self::ALL.into_iter().find(|f| f.name() == name)
    }
    /// The figures this name stands for (All expands).
    pub fn expand(self) -> Vec<FigureName> {
        use FigureName::*;
        match self {
            All => vec![Fig1, Fig2, Fig3, Fig5, Robustness],
            f => vec![f],
        }
    }
    /// Its command-line name.
    pub fn name(self) -> &'static str {
        use FigureName::*;
        match self {
            Fig1 => "fig1",
            Fig2 => "fig2",
            Fig3 => "fig3",
            Fig5 => "fig5",
            Robustness => "robustness",
            All => "all",
        }
    }
    /// The runs it needs, in drawing order.
    pub fn runs(self) -> Vec<&'static str> {
        use FigureName::*;
        match self {
            Fig1 => vec![
                "tg-l1-ca17-edge",
                "tg-l10-ca17-centre",
                "tg-l1-ca40.5-edge",
                "tg-l10-ca40.5-centre",
            ],
            Fig2 => vec!["tc-l1", "tc-l10"],
            Fig3 => vec!["tg-l1-ca17-edge", "tg-l10-ca17-centre"],
            Fig5 => vec!["shear-l2", "shear-l3", "shear-l4", "shear-l5"],
            Robustness => vec![
                "tg-l1-ca17-edge5pct",
                "tg-l10-ca17-centre5pct",
                "tg-l10-ca17-centre-dt2e-4",
            ],
            All => {
                let mut v = Vec::new();
                for f in self.expand() {
                    for r in f.runs() {
                        if !v.contains(&r) {
                            v.push(r);
                        }
                    }
                }
                v
            }
        }
    }
}

/// One run of the paper's figures.
#[derive(Clone, Copy, Debug)]
pub struct RunDef {
    /// Run (and scene file) name.
    pub name: &'static str,
    /// Stop once the labels are settled. Off where the figure shows the whole time series.
    pub early_stop: bool,
    /// What the run is for.
    pub purpose: &'static str,
}

const fn def(name: &'static str, early_stop: bool, purpose: &'static str) -> RunDef {
    RunDef {
        name,
        early_stop,
        purpose,
    }
}

/// Every run, in report order.
pub const RUNS: &[RunDef] = &[
    // Fig. 1c / 3a-b: the whole 120 time units, as Fig. 3 plots d(t) and the angles over them.
    def(
        "tg-l1-ca17-edge",
        false,
        "Fig. 1c, 3a-b: λ = 1, Ca = 17, 0.12ℓ from the cell edge",
    ),
    def(
        "tg-l10-ca17-centre",
        true,
        "Fig. 1d, 3c-d: λ = 10, Ca = 17, 0.1ℓ from the vortex centre",
    ),
    // The paper's Ca is 17 in its text but 40.5 from the flow strength it quotes (spec).
    def(
        "tg-l1-ca40.5-edge",
        false,
        "Fig. 1c at the other reading of Ca (40.5)",
    ),
    def(
        "tg-l10-ca40.5-centre",
        true,
        "Fig. 1d at the other reading of Ca (40.5)",
    ),
    // Fig. 2: λ = 1 runs into the singular core of a/r, where it fails (expected); the figure
    // shows everything up to there, so no early stop.
    def(
        "tc-l1",
        false,
        "Fig. 2 top: Taylor–Couette, λ = 1 (fails at the core, expected)",
    ),
    def("tc-l10", true, "Fig. 2 bottom: Taylor–Couette, λ = 10"),
    def("shear-l2", true, "Fig. 5: shear, Ca = 2, λ = 2"),
    def("shear-l3", true, "Fig. 5: shear, Ca = 2, λ = 3"),
    def("shear-l4", true, "Fig. 5: shear, Ca = 2, λ = 4"),
    def("shear-l5", true, "Fig. 5: shear, Ca = 2, λ = 5"),
    def(
        "tg-l1-ca17-edge5pct",
        true,
        "Discussion: λ = 1 started 5 % of the vortex size from the edge",
    ),
    def(
        "tg-l10-ca17-centre5pct",
        true,
        "Discussion: λ = 10 started 5 % of the vortex size from the centre",
    ),
    def(
        "tg-l10-ca17-centre-dt2e-4",
        true,
        "Appendix: Fig. 1d with a 10× smaller largest time step",
    ),
];

pub(crate) fn run_def(name: &str) -> RunDef {
    *RUNS
        .iter()
        .find(|d| d.name == name)
        .expect("every figure's runs are in RUNS")
}

/// The scene file of run `name`.
pub fn scene_path(scenes: &Path, name: &str) -> PathBuf {
    scenes.join(format!("{name}.json"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use vesphase_sweep::run::load_scene;

    #[test]
    fn every_figure_run_is_defined_once_and_all_covers_them() {
        for (i, d) in RUNS.iter().enumerate() {
            assert!(RUNS[i + 1..].iter().all(|e| e.name != d.name), "{}", d.name);
        }
        let all = FigureName::All.runs();
        assert_eq!(all.len(), RUNS.len());
        for f in FigureName::All.expand() {
            for r in f.runs() {
                run_def(r);
            }
        }
    }

    #[test]
    fn every_run_has_a_valid_scene_file() {
        let scenes = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../sweeps/paper");
        for d in RUNS {
            let s = load_scene(&scene_path(&scenes, d.name))
                .map_err(|e| e.to_string())
                .unwrap();
            assert_eq!(s.vesicle.reduced_area, 0.6, "{}", d.name);
        }
    }
}
