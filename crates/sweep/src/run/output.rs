//! What a run leaves on disk: `trajectory.csv` (one row per sample), `shapes.csv` (node
//! coordinates per sample, long format) and `summary.json`. Files are written as the run goes
//! (a crash keeps every row so far) and the summary is written to a temporary name and renamed.

use super::digest::{Digest, Digesting, Hasher};
use serde::Serialize;
use std::cell::RefCell;
use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::Path;
use std::rc::Rc;
use vesphase_solver::{Observer, ObserverError, Sample, State};

/// The files a run directory holds; an existing directory with any of them is a result.
pub const RUN_FILES: [&str; 3] = ["trajectory.csv", "shapes.csv", "summary.json"];

/// One row of `trajectory.csv`. Angles in radians; empty cells where undefined (no reference
/// point, or no orientation frame at a vortex centre).
#[derive(Serialize)]
struct TrajectoryRow {
    t: f64,
    cx: f64,
    cy: f64,
    dispersion: Option<f64>,
    theta: Option<f64>,
    theta_unwrapped: Option<f64>,
    alpha_unwrapped: Option<f64>,
    area_error: f64,
    length_error: f64,
    flow_curvature: Option<f64>,
    mean_tension: f64,
    reduced_area: f64,
    dt: f64,
    step: u64,
}

impl From<&Sample> for TrajectoryRow {
    fn from(s: &Sample) -> Self {
        Self {
            t: s.t,
            cx: s.cx,
            cy: s.cy,
            dispersion: s.dispersion,
            theta: s.theta,
            theta_unwrapped: s.theta_unwrapped,
            alpha_unwrapped: s.alpha_unwrapped,
            area_error: s.area_error,
            length_error: s.length_error,
            flow_curvature: s.flow_curvature,
            mean_tension: s.mean_tension,
            reduced_area: s.reduced_area,
            dt: s.dt,
            step: s.step,
        }
    }
}

/// Observer that streams `trajectory.csv` and `shapes.csv`, keeping the digest of each.
pub struct RunWriter {
    trajectory: csv::Writer<BufWriter<Digesting<File>>>,
    shapes: BufWriter<Digesting<File>>,
    digests: Outputs<Rc<RefCell<Hasher>>>,
    /// Rows written.
    pub rows: usize,
}

/// The two output files' digests (or anything else kept per file).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, serde::Deserialize)]
pub struct Outputs<T> {
    /// `trajectory.csv`.
    pub trajectory: T,
    /// `shapes.csv`.
    pub shapes: T,
}

impl RunWriter {
    /// Creates (truncates) both files in `dir`. With `resume`, continues the existing files,
    /// whose content must be exactly the given digests (checked by the caller; the files were
    /// cut back to them), and writes no header.
    pub fn create(dir: &Path, resume: Option<Outputs<Digest>>) -> io::Result<Self> {
        let open = |name: &str, from: Option<Digest>| -> io::Result<Digesting<File>> {
            let path = dir.join(name);
            Ok(match from {
                // The hash goes on from the file's verified prefix, read once more.
                Some(d) => match Hasher::of_prefix(&path, d.bytes)? {
                    Some((h, _)) if h.digest() == d => {
                        Digesting::new(File::options().append(true).open(&path)?, h)
                    }
                    _ => {
                        return Err(io::Error::other(format!(
                            "{}: does not begin with the {} bytes its checkpoint records",
                            path.display(),
                            d.bytes
                        )));
                    }
                },
                None => Digesting::new(File::create(&path)?, Hasher::default()),
            })
        };
        let traj = open("trajectory.csv", resume.map(|r| r.trajectory))?;
        let shp = open("shapes.csv", resume.map(|r| r.shapes))?;
        let digests = Outputs {
            trajectory: traj.hasher(),
            shapes: shp.hasher(),
        };
        let trajectory = csv::WriterBuilder::new()
            .has_headers(resume.is_none())
            .from_writer(BufWriter::new(traj));
        let mut shapes = BufWriter::new(shp);
        if resume.is_none() {
            writeln!(shapes, "t,node,x,y")?;
        }
        Ok(Self {
            trajectory,
            shapes,
            digests,
            rows: 0,
        })
    }

    /// Flushes both files to the OS.
    pub fn flush(&mut self) -> io::Result<()> {
        self.trajectory.flush()?;
        self.shapes.flush()
    }

    /// The digests of what has reached the files so far (after [`RunWriter::flush`]: all).
    pub fn digests(&self) -> Outputs<Digest> {
        Outputs {
            trajectory: self.digests.trajectory.borrow().digest(),
            shapes: self.digests.shapes.borrow().digest(),
        }
    }

    /// Shared handles on the digests, for an observer that records them (the checkpointer).
    pub fn digest_handles(&self) -> Outputs<Rc<RefCell<Hasher>>> {
        Outputs {
            trajectory: Rc::clone(&self.digests.trajectory),
            shapes: Rc::clone(&self.digests.shapes),
        }
    }
}

impl Observer for RunWriter {
    fn observe(&mut self, sample: &Sample, state: &State) -> Result<bool, ObserverError> {
        self.trajectory.serialize(TrajectoryRow::from(sample))?;
        for (j, (x, y)) in state.x.iter().zip(&state.y).enumerate() {
            writeln!(self.shapes, "{},{j},{x},{y}", sample.t)?;
        }
        self.rows += 1;
        // Flush each row: a killed run keeps everything it computed.
        self.flush()?;
        Ok(true)
    }
}
