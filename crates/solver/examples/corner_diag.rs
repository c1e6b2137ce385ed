//! Diagnostic of the Taylor–Green corners (docs/corner.md): runs a corner scene and prints, per redistribution
//! and every `every` steps, the shape's high-mode energy, spacing ratio and area/length errors.
//! `cargo run --release -p vesphase-solver --example corner_diag -- CA LAMBDA N DT REDIST [T] [EXTRA_JSON]`
use vesphase_solver::curve::spectral::Spectral;
use vesphase_solver::{Geometry, Scene, Simulation};

/// Fraction of the shape's non-mean Fourier energy in |k| ≥ N/4, and in the top 4 modes.
fn high_modes(x: &[f64], y: &[f64], sp: &Spectral) -> (f64, f64) {
    let n = x.len();
    let (cx, cy) = (sp.coefficients(x), sp.coefficients(y));
    let (mut tot, mut hi, mut top) = (0.0, 0.0, 0.0);
    for j in 1..n {
        let k = sp.wavenumber(j).abs() as usize;
        let e = cx[j].norm_sqr() + cy[j].norm_sqr();
        tot += e;
        if k >= n / 4 {
            hi += e;
        }
        if k + 4 > n / 2 {
            top += e;
        }
    }
    (hi / tot, top / tot)
}

fn ratio(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for j in 0..n {
        let d = (x[(j + 1) % n] - x[j]).hypot(y[(j + 1) % n] - y[j]);
        lo = lo.min(d);
        hi = hi.max(d);
    }
    hi / lo
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let ca: f64 = a[1].parse().unwrap();
    let lambda: f64 = a[2].parse().unwrap();
    let n: usize = a[3].parse().unwrap();
    let dt: f64 = a[4].parse().unwrap();
    let redist: bool = a[5].parse().unwrap();
    let t_end: f64 = a.get(6).map(|s| s.parse().unwrap()).unwrap_or(10.0);
    let extra = a.get(7).cloned().unwrap_or_default();
    let every: u64 = std::env::var("EVERY")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(500);
    let scene = Scene::from_json(&format!(
        r#"{{"flow": {{"kind": "taylor_green", "vortex_size": 18}}, "capillary": {ca}, "viscosity_ratio": {lambda},
        "vesicle": {{"reduced_area": 0.6, "center": [4.5, 9.0], "angle_deg": 90}}, "duration": {t_end},
        "resolution": {{"points": {n}, "dt": {dt}, "order": 2, "area_length_correction": true, "redistribute": {redist}{extra}}},
        "output": {{"every": 100}}}}"#
    ))
    .unwrap();
    let mut sim = Simulation::new(&scene).unwrap();
    let sp = Spectral::new(n);
    let t0 = std::time::Instant::now();
    let mut last_r = 0;
    while !sim.finished() {
        let (px, py) = (sim.state().x.clone(), sim.state().y.clone());
        let before = high_modes(&px, &py, &sp);
        let rb = ratio(&px, &py);
        let res = sim.step();
        let st = sim.state();
        let g = Geometry::new(&st.x, &st.y, &sp);
        let ae = g.area() / st.area0 - 1.0;
        let le = g.length() / st.length0 - 1.0;
        let hm = high_modes(&st.x, &st.y, &sp);
        let redistributed = st.redistributions != last_r;
        last_r = st.redistributions;
        if redistributed || st.step % every == 0 || res.is_err() {
            println!(
                "{} t={:.3} {} hi {:.2e}->{:.2e} top {:.2e}->{:.2e} ratio {:.2}->{:.2} area {:+.1e} length {:+.1e} refused {} maxc {:.1}",
                st.step,
                st.t,
                if redistributed { "R" } else { " " },
                before.0,
                hm.0,
                before.1,
                hm.1,
                rb,
                ratio(&st.x, &st.y),
                ae,
                le,
                st.corrections_refused,
                g.curvature.iter().fold(0.0f64, |m, c| m.max(c.abs()))
            );
        }
        if std::env::var("SPEC")
            .map(|v| v.split(',').any(|x| x.parse::<u64>().ok() == Some(st.step)))
            .unwrap_or(false)
        {
            let (cx, cy) = (sp.coefficients(&st.x), sp.coefficients(&st.y));
            let mut line = String::new();
            for k in 12..=n / 2 {
                let e = cx[k].norm_sqr()
                    + cy[k].norm_sqr()
                    + if k < n / 2 {
                        cx[n - k].norm_sqr() + cy[n - k].norm_sqr()
                    } else {
                        0.0
                    };
                line += &format!(" {k}:{:.1e}", e);
            }
            let w: Vec<f64> = (0..n).map(|j| g.speed[j]).collect();
            let cw = sp.coefficients(&w);
            let mut l2 = String::new();
            for k in 16..=n / 2 {
                l2 += &format!(" {k}:{:.1e}", cw[k].norm());
            }
            println!("  spectrum step {}:{line}\n  speed spectrum:{l2}", st.step);
        }
        if let Err(e) = res {
            println!("FAILED: {e}");
            break;
        }
    }
    let st = sim.state();
    println!(
        "done t={:.3} steps {} redistributions {} refused {} max area {:.1e} length {:.1e} wall {:.1}s",
        st.t,
        st.step,
        st.redistributions,
        st.corrections_refused,
        st.max_area_error,
        st.max_length_error,
        t0.elapsed().as_secs_f64()
    );
}
