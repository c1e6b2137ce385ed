//! Loading [`Sample`]s from a solver's `trajectory.csv`.
//!
//! Columns are found by header name, so added or reordered columns are fine. Cells are split
//! on commas (the solver writes plain numbers; quoted cells with commas inside are not
//! supported). An empty cell is `None` in an optional column (`dispersion`,
//! `theta_unwrapped`, `alpha_unwrapped`) and an error in a required one (`t`, `cx`, `cy`,
//! `area_error`). An incomplete final line without a trailing newline — what a run killed
//! mid-write, or a file read while the solver writes it, leaves — is skipped.

use crate::Sample;
use std::fmt;
use std::path::{Path, PathBuf};

/// Why a trajectory could not be loaded.
#[derive(Debug)]
pub enum TrajectoryError {
    /// The file could not be read.
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    /// No header line.
    Empty,
    /// The header lacks a column the classifier needs.
    MissingColumn(&'static str),
    /// A data line is malformed (`line` is 1-based, counting the header as line 1).
    BadLine { line: usize, message: String },
}

impl fmt::Display for TrajectoryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io { path, source } => write!(f, "cannot read {}: {source}", path.display()),
            Self::Empty => write!(f, "trajectory has no header line"),
            Self::MissingColumn(name) => write!(f, "trajectory header has no column `{name}`"),
            Self::BadLine { line, message } => write!(f, "trajectory line {line}: {message}"),
        }
    }
}

impl std::error::Error for TrajectoryError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

/// Reads and parses a `trajectory.csv` file.
pub fn read_trajectory(path: impl AsRef<Path>) -> Result<Vec<Sample>, TrajectoryError> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|source| TrajectoryError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_trajectory(&text)
}

const REQUIRED: [&str; 4] = ["t", "cx", "cy", "area_error"];
const OPTIONAL: [&str; 3] = ["dispersion", "theta_unwrapped", "alpha_unwrapped"];

/// Parses the text of a `trajectory.csv`.
pub fn parse_trajectory(text: &str) -> Result<Vec<Sample>, TrajectoryError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let complete = text.ends_with('\n');
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or(TrajectoryError::Empty)?;
    let names: Vec<&str> = header.split(',').map(clean).collect();
    let column = |name: &'static str| {
        names
            .iter()
            .position(|n| *n == name)
            .ok_or(TrajectoryError::MissingColumn(name))
    };
    let req = REQUIRED.map(column);
    let opt = OPTIONAL.map(column);
    let mut req_idx = [0usize; 4];
    let mut opt_idx = [0usize; 3];
    for (slot, r) in req_idx.iter_mut().zip(req) {
        *slot = r?;
    }
    for (slot, r) in opt_idx.iter_mut().zip(opt) {
        *slot = r?;
    }
    let rows: Vec<(usize, &str)> = lines.collect();
    let mut samples = Vec::with_capacity(rows.len());
    for (k, &(i, line)) in rows.iter().enumerate() {
        match parse_row(line, names.len(), &req_idx, &opt_idx) {
            Ok(s) => samples.push(s),
            Err(_) if k + 1 == rows.len() && !complete => break,
            Err(message) => {
                return Err(TrajectoryError::BadLine {
                    line: i + 1,
                    message,
                });
            }
        }
    }
    Ok(samples)
}

fn clean(cell: &str) -> &str {
    let c = cell.trim();
    c.strip_prefix('"')
        .and_then(|c| c.strip_suffix('"'))
        .unwrap_or(c)
}

fn parse_row(
    line: &str,
    width: usize,
    req: &[usize; 4],
    opt: &[usize; 3],
) -> Result<Sample, String> {
    let cells: Vec<&str> = line.split(',').map(clean).collect();
    if cells.len() != width {
        return Err(format!(
            "expected {width} fields as in the header, found {}",
            cells.len()
        ));
    }
    let number = |col: usize, name: &str| -> Result<f64, String> {
        cells[col]
            .parse::<f64>()
            .map_err(|_| format!("column `{name}`: cannot parse {:?} as a number", cells[col]))
    };
    let mut r = [0.0; 4];
    for (k, (&col, name)) in req.iter().zip(REQUIRED).enumerate() {
        if cells[col].is_empty() {
            return Err(format!("column `{name}` is empty"));
        }
        r[k] = number(col, name)?;
    }
    if !r[0].is_finite() {
        return Err(format!("column `t` is not finite: {}", r[0]));
    }
    let mut o = [None; 3];
    for (k, (&col, name)) in opt.iter().zip(OPTIONAL).enumerate() {
        if !cells[col].is_empty() {
            o[k] = Some(number(col, name)?).filter(|v| v.is_finite());
        }
    }
    Ok(Sample {
        t: r[0],
        cx: r[1],
        cy: r[2],
        area_error: r[3],
        dispersion: o[0],
        theta_unwrapped: o[1],
        alpha_unwrapped: o[2],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str = "t,cx,cy,dispersion,theta,theta_unwrapped,alpha_unwrapped,area_error,length_error,flow_curvature,mean_tension,reduced_area,dt,step";

    #[test]
    fn parses_solver_rows_with_empty_cells() {
        let text = format!(
            "{HEADER}\n\
             0.0,7.2,9.0,1.8,0.1,0.1,-3.04,0.0,0.0,0.53,0.0,0.6,0.001,0\n\
             0.1,9.0,9.0,0.0,,,,1e-15,2e-15,,-9.0,0.6,0.001,100\n"
        );
        let s = parse_trajectory(&text).unwrap();
        assert_eq!(s.len(), 2);
        assert_eq!(s[0].t, 0.0);
        assert_eq!(s[0].cx, 7.2);
        assert_eq!(s[0].dispersion, Some(1.8));
        assert_eq!(s[0].theta_unwrapped, Some(0.1));
        assert_eq!(s[0].alpha_unwrapped, Some(-3.04));
        assert_eq!(s[1].theta_unwrapped, None);
        assert_eq!(s[1].alpha_unwrapped, None);
        assert_eq!(s[1].area_error, 1e-15);
    }

    #[test]
    fn selects_columns_by_name() {
        let text = "extra,area_error,alpha_unwrapped,theta_unwrapped,dispersion,cy,cx,t\n\
                    x,0.5,3.0,2.0,1.0,-1.0,4.0,7.5\r\n";
        let s = parse_trajectory(text).unwrap();
        assert_eq!(
            s,
            vec![Sample {
                t: 7.5,
                cx: 4.0,
                cy: -1.0,
                dispersion: Some(1.0),
                theta_unwrapped: Some(2.0),
                alpha_unwrapped: Some(3.0),
                area_error: 0.5,
            }]
        );
    }

    #[test]
    fn names_missing_column_and_bad_line() {
        let err = parse_trajectory("t,cx,cy,dispersion,theta_unwrapped,area_error\n").unwrap_err();
        assert!(matches!(
            err,
            TrajectoryError::MissingColumn("alpha_unwrapped")
        ));
        assert!(err.to_string().contains("alpha_unwrapped"));

        let text = format!(
            "{HEADER}\n\
             0.0,7.2,9.0,1.8,0.1,0.1,-3.04,0.0,0.0,0.53,0.0,0.6,0.001,0\n\
             0.1,7.2,abc,1.8,0.1,0.1,-3.04,0.0,0.0,0.53,0.0,0.6,0.001,0\n"
        );
        let err = parse_trajectory(&text).unwrap_err();
        eprintln!("bad line error: {err}");
        match &err {
            TrajectoryError::BadLine { line, message } => {
                assert_eq!(*line, 3);
                assert!(message.contains("cy"), "{message}");
            }
            other => panic!("unexpected {other:?}"),
        }
        let short = format!("{HEADER}\n0.0,1.0\n");
        assert!(matches!(
            parse_trajectory(&short),
            Err(TrajectoryError::BadLine { line: 2, .. })
        ));
        let empty_t =
            format!("{HEADER}\n,7.2,9.0,1.8,0.1,0.1,-3.04,0.0,0.0,0.53,0.0,0.6,0.001,0\n");
        assert!(
            parse_trajectory(&empty_t)
                .unwrap_err()
                .to_string()
                .contains("`t` is empty")
        );
        assert!(matches!(parse_trajectory(""), Err(TrajectoryError::Empty)));
    }

    #[test]
    fn skips_incomplete_last_line_only() {
        let text = format!(
            "{HEADER}\n\
             0.0,7.2,9.0,1.8,0.1,0.1,-3.04,0.0,0.0,0.53,0.0,0.6,0.001,0\n\
             0.1,7.3,9.0,1."
        );
        assert_eq!(parse_trajectory(&text).unwrap().len(), 1);
        let io = read_trajectory("/nonexistent/trajectory.csv").unwrap_err();
        assert!(io.to_string().contains("/nonexistent/trajectory.csv"));
    }
}
