//! End-to-end: refinement of the regime boundary. The shear sweep of `sweeps/shear-refine.json`
//! (ν = 0.6, Ca = 2, λ = 2, 3, 4, 5, N = 32, four rounds on the dynamics label) must bracket
//! the tank-treading/tumbling transition to within 0.1 in λ, inside the paper's (3, 4) (Fig. 5);
//! a refining sweep killed mid-refinement resumes to the same points, and its `summary.csv` and
//! `boundary.csv` are byte-identical to the uninterrupted run's.

use std::path::{Path, PathBuf};

use std::sync::OnceLock;
use std::time::Instant;

mod common;
use common::{kill_when, read, resume_to_the_same_results, scratch, spawn_sweep, sweep};

fn spec() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../sweeps/shear-refine.json")
        .to_str()
        .unwrap()
        .to_string()
}

/// The uninterrupted refining sweep (shared by the tests).
fn reference() -> &'static Path {
    static REF: OnceLock<PathBuf> = OnceLock::new();
    REF.get_or_init(|| {
        let dir = scratch("refine-reference");
        let t = Instant::now();
        let o = sweep(&spec(), &dir, 2);
        let err = String::from_utf8_lossy(&o.stderr).into_owned();
        assert_eq!(o.status.code(), Some(0), "{err}");
        eprintln!("refining shear sweep: {:.1} s", t.elapsed().as_secs_f64());
        assert_eq!(
            err.matches("refinement: 1 points added").count(),
            4,
            "{err}"
        );
        dir.join("shear-refine")
    })
}

/// (low, high, label_low, label_high) of each `boundary.csv` row.
fn brackets(root: &Path) -> Vec<(f64, f64, String, String)> {
    let text = String::from_utf8(read(&root.join("boundary.csv"))).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some(
            "axis,fixed_axis,fixed_value,label,low,high,label_low,label_high,start,undecided_between"
        )
    );
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            assert_eq!(
                &f[..4],
                ["viscosity_ratio", "capillary", "2", "dynamics"],
                "{l}"
            );
            assert_eq!(f[9], "0", "no undecided point inside a shear bracket: {l}");
            (
                f[4].parse().unwrap(),
                f[5].parse().unwrap(),
                f[6].into(),
                f[7].into(),
            )
        })
        .collect()
}

#[test]
fn refinement_brackets_the_shear_transition_within_a_tenth() {
    let root = reference();
    let b = brackets(root);
    assert_eq!(b.len(), 1, "one transition: {b:?}");
    let (low, high, below, above) = &b[0];
    eprintln!("critical λ in [{low:.4}, {high:.4}]: {below} below, {above} above");
    assert_eq!(
        (below.as_str(), above.as_str()),
        ("tank_treading", "tumbling")
    );
    assert!(
        high - low < 0.1,
        "bracket [{low}, {high}] is {} wide",
        high - low
    );
    assert!(
        *low > 3.0 && *high < 4.0,
        "outside the paper's (3, 4): [{low}, {high}]"
    );
    // 4 grid points and 4 rounds of one point each, every one settled and labelled.
    let csv = String::from_utf8(read(&root.join("summary.csv"))).unwrap();
    let round = csv
        .lines()
        .next()
        .unwrap()
        .split(',')
        .position(|c| c == "round")
        .expect("a round column");
    let rounds: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(round).unwrap())
        .collect();
    assert_eq!(rounds, ["0", "0", "0", "0", "1", "2", "3", "4"], "{csv}");
    assert!(!csv.contains(",undetermined,undetermined,"), "{csv}");
}

#[test]
fn a_refining_sweep_killed_mid_refinement_resumes_to_the_same_points() {
    let reference = reference();
    let dir = scratch("refine-killed");
    let root = dir.join("shear-refine");
    let mut child = spawn_sweep(&spec(), &dir, 2, None);
    // Kill once the first refinement rounds have run (6 of the 8 points in the table).
    kill_when(&mut child, "six finished points", || {
        std::fs::read_to_string(root.join("summary.csv"))
            .map(|t| t.lines().count().saturating_sub(1))
            .unwrap_or(0)
            >= 6
    });
    resume_to_the_same_results(&spec(), &dir, &root, reference);
}
