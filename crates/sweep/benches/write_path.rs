//! What the output checksums cost on a run's write path. `cargo bench -p vesphase-sweep --bench
//! write_path` (`-- --quick` for a short run).
//!
//! Two tables from one run, so their ratios hold on a shared machine:
//! 1. hashing alone: SHA-256 (`run::digest::Hasher`) against the FNV-1a it replaced, over one
//!    output sample's bytes at N = 48 (a `trajectory.csv` row and 48 `shapes.csv` rows), medians
//!    of many repetitions in alternating blocks;
//! 2. a real run at `balanced`, N = 48 (the paper's grid, Ca = 1.7, λ = 1): the writer's cost per
//!    sample (both files, flushed, hashed) against the steps between two samples (`output.every`
//!    = 100), medians.

use std::time::Instant;
use vesphase_solver::{Observer, ObserverError, Sample, Simulation, State};
use vesphase_sweep::run::digest::{Hasher, fnv1a};
use vesphase_sweep::run::output::RunWriter;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    v[v.len() / 2]
}

/// One sample's bytes as the writer writes them at N = 48.
fn sample_bytes() -> Vec<u8> {
    let mut out = String::from(
        "101.5,4.512345678901234,9.012345678901234,4.512345678901234,1.2345678901234567,7.234567890123456,12.34567890123456,1.2e-7,3.4e-8,0.0123456789,12.345678901234,0.6000001234,0.0123,10150\n",
    );
    for j in 0..48 {
        out.push_str(&format!(
            "101.5,{j},{:.16},{:.16}\n",
            4.5 + (j as f64).cos(),
            9.0 + (j as f64).sin()
        ));
    }
    out.into_bytes()
}

fn hashing(quick: bool) {
    let bytes = sample_bytes();
    let reps = if quick { 200 } else { 2000 };
    let (mut sha, mut fnv) = (Vec::new(), Vec::new());
    let mut sink = 0u64;
    for _ in 0..(if quick { 10 } else { 40 }) {
        let t = Instant::now();
        let mut h = Hasher::default();
        for _ in 0..reps {
            h.update(&bytes);
        }
        sink ^= h.digest().bytes;
        sha.push(t.elapsed().as_secs_f64() / reps as f64);
        let t = Instant::now();
        let mut f = 0xcbf2_9ce4_8422_2325u64;
        for _ in 0..reps {
            f = fnv1a(f, &bytes);
        }
        sink ^= f;
        fnv.push(t.elapsed().as_secs_f64() / reps as f64);
    }
    let (s, f) = (median(sha), median(fnv));
    println!(
        "| checksum | µs per sample ({} bytes) | ns per byte |",
        bytes.len()
    );
    println!("|---|---|---|");
    println!(
        "| SHA-256 | {:.2} | {:.2} |",
        s * 1e6,
        s * 1e9 / bytes.len() as f64
    );
    println!(
        "| FNV-1a | {:.2} | {:.2} |",
        f * 1e6,
        f * 1e9 / bytes.len() as f64
    );
    println!("(SHA-256 / FNV-1a = {:.2}; {sink:x})", s / f);
}

/// The writer inside a real run, timed per sample; the steps between samples timed too.
struct Timed {
    writer: RunWriter,
    write: Vec<f64>,
    between: Vec<f64>,
    last: Instant,
}

impl Observer for Timed {
    fn observe(&mut self, s: &Sample, st: &State) -> Result<bool, ObserverError> {
        let t = Instant::now();
        self.between.push((t - self.last).as_secs_f64());
        let r = self.writer.observe(s, st);
        self.write.push(t.elapsed().as_secs_f64());
        self.last = Instant::now();
        r
    }
}

fn write_path(quick: bool) {
    let duration = if quick { 20 } else { 100 };
    let scene: vesphase_solver::Scene = serde_json::from_str(&format!(
        r#"{{"flow": {{"kind": "taylor_green", "vortex_size": 18}},
            "vesicle": {{"reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90}},
            "duration": {duration}, "capillary": 1.7, "viscosity_ratio": 1,
            "resolution": {{"preset": "balanced"}}, "output": {{"every": 100}}}}"#
    ))
    .expect("bench scene");
    let dir = std::env::temp_dir().join(format!("vesphase-write-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut timed = Timed {
        writer: RunWriter::create(&dir, None).unwrap(),
        write: Vec::new(),
        between: Vec::new(),
        last: Instant::now(),
    };
    let mut sim = Simulation::new(&scene).unwrap();
    sim.run(&mut timed);
    let (w, b) = (
        median(timed.write[1..].to_vec()),
        median(timed.between[1..].to_vec()),
    );
    println!();
    println!("| N = 48, balanced, every 100 steps | median (µs) |");
    println!("|---|---|");
    println!(
        "| writing one sample (both files, flushed, SHA-256) | {:.1} |",
        w * 1e6
    );
    println!("| the steps between two samples | {:.1} |", b * 1e6);
    println!(
        "(writing / stepping = {:.4}, over {} samples)",
        w / b,
        timed.write.len()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    hashing(quick);
    write_path(quick);
}
