//! Progress on a terminal: a bar per run in simulated time, and for a sweep an overall bar
//! with one bar per running point. Without a terminal a run prints nothing and a sweep logs a
//! line every 10 s (logs and CI stay readable).

use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::collections::HashMap;
use std::io::IsTerminal;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};
use vesphase_solver::{Observer, ObserverError, Sample, State};
use vesphase_sweep::run::RunProgress;
use vesphase_sweep::{schedule::Reporter, spec::Point};

/// Observer that moves a bar in simulated time.
pub struct RunBar {
    bar: Option<ProgressBar>,
}

impl RunBar {
    /// A bar up to `duration` (flow time units) if stderr is a terminal, otherwise nothing.
    pub fn new(duration: f64) -> Self {
        if !std::io::stderr().is_terminal() {
            return Self { bar: None };
        }
        let bar = ProgressBar::with_draw_target(
            Some((duration * 1000.0).ceil() as u64),
            ProgressDrawTarget::stderr(),
        );
        bar.set_style(
            ProgressStyle::with_template("{spinner} t = {msg} [{bar:40}] {percent}% ETA {eta}")
                .unwrap()
                .progress_chars("=> "),
        );
        Self { bar: Some(bar) }
    }

    /// [`RunBar::new`] boxed, as the studies ask for a run's display.
    pub fn boxed(duration: f64) -> Box<dyn RunProgress> {
        Box::new(Self::new(duration))
    }

    /// Clears the bar.
    pub fn finish(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

impl Observer for RunBar {
    fn observe(&mut self, sample: &Sample, _: &State) -> Result<bool, ObserverError> {
        if let Some(b) = &self.bar {
            b.set_position((sample.t * 1000.0) as u64);
            b.set_message(format!("{:.2}", sample.t));
        }
        Ok(true)
    }
}

impl RunProgress for RunBar {
    fn observer(&mut self) -> &mut dyn Observer {
        self
    }
    fn finish(&self) {
        RunBar::finish(self);
    }
}

/// Progress of a sweep: indicatif bars on a terminal, a log line every 10 s otherwise.
pub struct SweepBars {
    multi: Option<MultiProgress>,
    overall: Mutex<Option<ProgressBar>>,
    total: AtomicUsize,
    done: AtomicUsize,
    last_log: Mutex<Instant>,
    /// Running points by key: label, bar (terminal only), last time reached.
    running: Mutex<HashMap<String, (String, Option<ProgressBar>, f64)>>,
}

impl SweepBars {
    /// Bars if stderr is a terminal, log lines otherwise.
    pub fn new() -> Self {
        let multi = std::io::stderr()
            .is_terminal()
            .then(|| MultiProgress::with_draw_target(ProgressDrawTarget::stderr()));
        Self {
            multi,
            overall: Mutex::new(None),
            total: AtomicUsize::new(0),
            done: AtomicUsize::new(0),
            last_log: Mutex::new(Instant::now()),
            running: Mutex::new(HashMap::new()),
        }
    }

    /// Without a terminal: every 10 s, one line with the running points and their times.
    fn tick(&self) {
        if self.multi.is_some() {
            return;
        }
        let mut last = self.last_log.lock().unwrap();
        if last.elapsed() < Duration::from_secs(10) {
            return;
        }
        *last = Instant::now();
        let mut running: Vec<(String, f64)> = self
            .running
            .lock()
            .unwrap()
            .values()
            .map(|(l, _, t)| (l.clone(), *t))
            .collect();
        running.sort_by(|a, b| a.0.cmp(&b.0));
        let running: Vec<String> = running
            .iter()
            .map(|(l, t)| format!("{l} at t = {t:.1}"))
            .collect();
        eprintln!(
            "sweep: {}/{} points done; running: {}",
            self.done.load(Ordering::Relaxed),
            self.total.load(Ordering::Relaxed),
            running.join("; ")
        );
    }
}

impl Reporter for SweepBars {
    fn begin(&self, total: usize, done: usize) {
        self.total.store(total, Ordering::Relaxed);
        self.done.store(done, Ordering::Relaxed);
        if let Some(m) = &self.multi {
            let b = m.add(ProgressBar::new(total as u64));
            b.set_style(
                ProgressStyle::with_template(
                    "points {pos}/{len} [{bar:30}] elapsed {elapsed} ETA {eta}",
                )
                .unwrap()
                .progress_chars("=> "),
            );
            b.set_position(done as u64);
            *self.overall.lock().unwrap() = Some(b);
        }
    }

    fn grown(&self, total: usize) {
        self.total.store(total, Ordering::Relaxed);
        if let Some(b) = &*self.overall.lock().unwrap() {
            b.set_length(total as u64);
        }
    }

    fn started(&self, p: &Point) {
        let label = format!(
            "Ca = {:.4}, λ = {:.4}{} [{}]",
            p.scene.capillary_or_zero(),
            p.scene.viscosity_ratio,
            p.crowd_note(),
            p.key
        );
        let bar = self.multi.as_ref().map(|m| {
            let b = m.add(ProgressBar::new((p.scene.duration * 100.0).ceil() as u64));
            b.set_style(
                ProgressStyle::with_template("  {prefix} t = {msg} [{bar:20}]")
                    .unwrap()
                    .progress_chars("=> "),
            );
            b.set_prefix(label.clone());
            b
        });
        self.running
            .lock()
            .unwrap()
            .insert(p.key.clone(), (label, bar, 0.0));
    }

    fn advanced(&self, p: &Point, t: f64) {
        if let Some(entry) = self.running.lock().unwrap().get_mut(&p.key) {
            entry.2 = t;
            if let Some(b) = &entry.1 {
                b.set_position((t * 100.0) as u64);
                b.set_message(format!("{t:.1}"));
            }
        }
        self.tick();
    }

    fn finished(&self, p: &Point) {
        if let Some((_, Some(bar), _)) = self.running.lock().unwrap().remove(&p.key) {
            bar.finish_and_clear();
        }
    }

    fn point_done(&self) {
        let d = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        match &*self.overall.lock().unwrap() {
            Some(b) => b.set_position(d as u64),
            None => self.log(&format!(
                "{d}/{} points done",
                self.total.load(Ordering::Relaxed)
            )),
        }
    }

    fn log(&self, line: &str) {
        match &self.multi {
            Some(m) => {
                let _ = m.println(line);
            }
            None => eprintln!("sweep: {line}"),
        }
    }

    fn end(&self) {
        if let Some(b) = &*self.overall.lock().unwrap() {
            b.finish_and_clear();
        }
    }
}
