//! End-to-end: the command line as a user meets it — a sweep with failed points escalates them
//! (N = 16 → 64 → 96), finishes the others and exits 3, its last line says where the results and the figure are; Ctrl-C on
//! `vesphase run` ends it like a failure (summary `interrupted`, outputs kept, classifiable);
//! printing into a closed pipe ends quietly.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

mod common;
use common::{scratch, vesphase};

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// At N = 16 and Δt = 0.05 (SBDF2 with area/length correction, the shape filter off), Ca = 80
/// with λ = 1 completes its 3 time units and λ = 100 fails (area error above 5 % at t ≈ 1.35).
/// The filter off, because with it this point runs on (issue #12), and the test needs a point
/// that fails at every N of the ladder.
const FAILING: &str = r#"{ "name": "mixed",
  "base": {"flow": {"kind": "taylor_green"}, "vesicle": {"reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90},
    "duration": 3, "resolution": {"points": 16, "dt": 0.05, "order": 2, "area_length_correction": true,
    "shape_filter": false}, "output": {"every": 1}},
  "capillary": [80], "viscosity_ratio": [1, 100], "early_stop": false }"#;

#[test]
fn a_sweep_with_failed_points_finishes_the_rest_and_exits_3() {
    let dir = scratch("failing-sweep");
    let spec = dir.join("spec.json");
    std::fs::write(&spec, FAILING).unwrap();
    let results = dir.join("results");
    let o = vesphase(&[
        "sweep",
        spec.to_str().unwrap(),
        "--results",
        results.to_str().unwrap(),
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(3), "{err}");
    assert!(
        err.contains("sweep: 2 points, 0 already done, 1 run now, 1 failed"),
        "{err}"
    );
    assert!(err.contains("1 of 2 points failed"), "{err}");
    let root = results.join("mixed");
    let last = err
        .lines()
        .rfind(|l| l.starts_with("results: "))
        .unwrap_or_default();
    // Per label, the settled points decided (the failed one is not counted), the failed
    // count, and the table, figure and page.
    assert!(
        last.starts_with("results: migration decided at ")
            && last.contains(" of 1") | last.contains(" all 1;"),
        "{last}"
    );
    assert!(
        last.ends_with(&format!(
            "; 1 failed; {}, {}, {}",
            root.join("summary.csv").display(),
            root.join("phase-diagram.svg").display(),
            root.join("phase-diagram.html").display()
        )),
        "{last}"
    );
    let csv = std::fs::read_to_string(root.join("summary.csv")).unwrap();
    assert_eq!(
        csv.lines().count(),
        3,
        "both points are in the table: {csv}"
    );
    assert!(
        csv.contains(",failed,") && csv.contains(",completed,"),
        "{csv}"
    );
    // The failure climbed the escalation ladder (16 → 64 → 96) before it was recorded: the
    // table says it failed at N = 96; the earlier attempts are kept.
    let failed_row = csv.lines().find(|l| l.contains(",failed,")).unwrap();
    // (`points`, `round`, then `build`.)
    assert!(failed_row.contains(",96,0,"), "{failed_row}");
    assert_eq!(
        err.matches("rerun from its start at the next N").count(),
        2,
        "{err}"
    );
    let key = failed_row.split(',').next().unwrap();
    for n in [16, 64] {
        let s = root
            .join("points")
            .join(key)
            .join(format!("escalated/n{n}/summary.json"));
        assert!(s.exists(), "{}", s.display());
    }
    // Nothing is left to do: the same command again runs nothing and still says 3.
    let again = vesphase(&[
        "sweep",
        spec.to_str().unwrap(),
        "--results",
        results.to_str().unwrap(),
    ]);
    assert_eq!(again.status.code(), Some(3), "{}", stderr(&again));
    assert!(
        stderr(&again).contains("2 already done, 0 run now, 1 failed"),
        "{}",
        stderr(&again)
    );
}

const LONG_RUN: &str = r#"{
  "flow": {"kind": "shear"}, "capillary": 2, "viscosity_ratio": 1,
  "vesicle": {"reduced_area": 0.6, "center": [0, 0], "angle_deg": 45},
  "duration": 1000, "resolution": {"points": 16, "dt": 0.002, "order": 2}, "output": {"every": 20}
}"#;

fn rows(path: &Path) -> usize {
    std::fs::read_to_string(path)
        .map(|t| t.lines().count())
        .unwrap_or(0)
}

#[test]
fn ctrl_c_ends_a_run_like_a_failure_with_its_summary() {
    let dir = scratch("interrupted-run");
    let scene = dir.join("scene.json");
    std::fs::write(&scene, LONG_RUN).unwrap();
    let out = dir.join("out");
    let child = Command::new(env!("CARGO_BIN_EXE_vesphase"))
        .args([
            "run",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while rows(&out.join("trajectory.csv")) < 50 {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "the run wrote no rows"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
    let int = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(int.success());
    let o = child.wait_with_output().unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(130), "{err}");
    assert!(
        err.contains("interrupted at t = ") && err.contains("summary.json kept"),
        "{err}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["status"], "interrupted");
    let t = summary["final_time"].as_f64().unwrap();
    assert!(t > 0.0 && t < 1000.0, "{t}");
    // Every step up to the interruption has its row, and the run is classifiable.
    let steps = summary["steps"].as_u64().unwrap();
    assert_eq!(
        rows(&out.join("trajectory.csv")) as u64 - 1,
        steps / 20 + 1,
        "{steps} steps"
    );
    let c = vesphase(&["classify", out.to_str().unwrap()]);
    assert!(c.status.success(), "{}", stderr(&c));
    let verdict: serde_json::Value = serde_json::from_slice(&c.stdout).unwrap();
    // Shear has no reference point, so migration is `undetermined` however far the run got
    // (docs/labels.md); the dynamics label depends on where the interruption landed and is
    // not asserted, but it is one of the three labels.
    assert_eq!(verdict["migration"], "undetermined", "{verdict}");
    let dynamics = verdict["dynamics"].as_str().unwrap_or_default();
    assert!(
        ["tank_treading", "tumbling", "undetermined"].contains(&dynamics),
        "{verdict}"
    );
    // Like a failed run, it is a result: kept unless --force.
    let again = vesphase(&[
        "run",
        scene.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(again.status.code(), Some(2), "{}", stderr(&again));
    assert!(stderr(&again).contains("--force"), "{}", stderr(&again));
}

#[test]
fn printing_into_a_closed_pipe_ends_quietly() {
    let dir = scratch("closed-pipe");
    let scene = dir.join("scene.json");
    std::fs::write(
        &scene,
        LONG_RUN.replace("\"duration\": 1000", "\"duration\": 2"),
    )
    .unwrap();
    let out = dir.join("out");
    let o = vesphase(&[
        "run",
        scene.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // `vesphase classify DIR | head -c 0`: the reader is gone before anything is written.
    let mut child = Command::new(env!("CARGO_BIN_EXE_vesphase"))
        .args(["classify", out.to_str().unwrap()])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.is_empty(), "nothing is said: {err}");
}

/// `vesphase plot` on a sweep folder before its first point finishes (spec.json, no
/// summary.csv yet): it says so, draws the empty map and page, and exits 0.
#[test]
fn plotting_a_sweep_with_no_finished_point_draws_the_empty_map() {
    let dir = scratch("plot-empty");
    std::fs::write(dir.join("spec.json"), common::TINY_SWEEP).unwrap();
    let o = vesphase(&["plot", dir.to_str().unwrap()]);
    let err = stderr(&o);
    eprintln!("{err}");
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(
        err.contains(&format!(
            "no point has finished yet (0 of {}",
            common::TINY_POINTS
        )),
        "{err}"
    );
    let svg = std::fs::read_to_string(dir.join("phase-diagram.svg")).unwrap();
    assert!(svg.contains("tiny (0 points)"), "title");
    // No data marker: none of the marker inks appears.
    for ink in ["#101011", "#101012", "#101013", "#D7191C"] {
        assert!(!svg.contains(ink), "marker ink {ink} in an empty map");
    }
    // The page says the same, and shows no data either.
    let page = std::fs::read_to_string(dir.join("phase-diagram.html")).unwrap();
    let title = format!("{} (0 points), reduced area ν = 0.60", common::TINY_NAME);
    assert!(
        page.contains(&format!("<title>{title}</title>")),
        "page title"
    );
    assert!(page.contains(&format!("<h1>{title}</h1>")), "page heading");
    // No point marker (each point is a `<g class="pt">`, as `plot/html/tests.rs` counts them).
    assert_eq!(
        page.matches("<g class=\"pt\"").count(),
        0,
        "a point on an empty page"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
