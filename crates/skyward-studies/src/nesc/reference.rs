//! The NESC reference trajectories (`shared/data/nesc/Atmos_NN_*/Atmos_NN_sim_KK.csv.gz`):
//! gzipped CSV (flate2), columns by header name, first occurrence (sim 05 repeats
//! `feVelocity_ft_s_Z`), rows put on the 0.1-s grid (spec §7.4 step 1).

use std::io::Read;
use std::path::{Path, PathBuf};

use crate::nesc::error::NescError;

/// Grid spacing of the comparison, s.
pub const GRID_S: f64 = 0.1;

/// One tool's trajectory for one case.
#[derive(Debug, Clone, PartialEq)]
pub struct ToolRun {
    /// Tool number (the `KK` of `sim_KK`).
    pub sim: u32,
    /// Column names, in file order.
    pub columns: Vec<String>,
    /// Rows: (grid index k for t = k·0.1 s, values in column order).
    pub rows: Vec<(usize, Vec<f64>)>,
}

impl ToolRun {
    /// Index of the first column with this name.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|c| c == name)
    }

    /// Parses a CSV text (`path` names it in errors).
    ///
    /// # Errors
    /// [`NescError::Reference`] for an empty file, a row of the wrong length or a number that
    /// does not parse.
    pub fn parse(text: &str, sim: u32, path: &Path) -> Result<Self, NescError> {
        let bad = |problem: String| NescError::Reference {
            path: path.to_path_buf(),
            problem,
        };
        let mut lines = text.lines();
        let header = lines.next().ok_or_else(|| bad("empty file".into()))?;
        let columns: Vec<String> = header.split(',').map(|c| c.trim().to_owned()).collect();
        let t_col = columns
            .iter()
            .position(|c| c == "time")
            .ok_or_else(|| bad("no `time` column".into()))?;
        let mut rows = Vec::new();
        for (n, line) in lines.enumerate() {
            if line.trim().is_empty() {
                continue;
            }
            let values = line
                .split(',')
                .map(|v| v.trim().parse::<f64>())
                .collect::<Result<Vec<f64>, _>>()
                .map_err(|e| bad(format!("line {}: {e}", n + 2)))?;
            if values.len() != columns.len() {
                return Err(bad(format!(
                    "line {}: {} values for {} columns",
                    n + 2,
                    values.len(),
                    columns.len()
                )));
            }
            let t = values[t_col];
            let k = (t / GRID_S).round();
            if k >= 0.0 && (t - k * GRID_S).abs() < 0.005 {
                rows.push((k as usize, values));
            }
        }
        Ok(Self { sim, columns, rows })
    }

    /// Reads a `.csv.gz` file.
    ///
    /// # Errors
    /// [`NescError::Reference`] if it cannot be read or decompressed, or as [`ToolRun::parse`].
    pub fn load(path: &Path, sim: u32) -> Result<Self, NescError> {
        let bad = |problem: String| NescError::Reference {
            path: path.to_path_buf(),
            problem,
        };
        let file = std::fs::File::open(path).map_err(|e| bad(e.to_string()))?;
        let mut text = String::new();
        flate2::read::GzDecoder::new(file)
            .take(64 * 1024 * 1024)
            .read_to_string(&mut text)
            .map_err(|e| bad(format!("cannot decompress: {e}")))?;
        Self::parse(&text, sim, path)
    }
}

/// The folder of case `case` in `data_dir` (`Atmos_NN_*`), if present.
pub fn case_dir(data_dir: &Path, case: u32) -> Option<PathBuf> {
    let prefix = format!("Atmos_{case:02}_");
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(data_dir)
        .ok()?
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| {
            p.is_dir()
                && p.file_name()
                    .and_then(|n| n.to_str())
                    .is_some_and(|n| n.starts_with(&prefix))
        })
        .collect();
    dirs.sort();
    dirs.into_iter().next()
}

/// Every tool's trajectory of case `case` (sorted by tool number); empty when the case has no
/// reference data in `data_dir`.
///
/// # Errors
/// A file that cannot be read.
pub fn load_case(data_dir: &Path, case: u32) -> Result<Vec<ToolRun>, NescError> {
    let Some(dir) = case_dir(data_dir, case) else {
        return Ok(Vec::new());
    };
    let prefix = format!("Atmos_{case:02}_sim_");
    let mut runs = Vec::new();
    let entries = std::fs::read_dir(&dir).map_err(|e| NescError::Reference {
        path: dir.clone(),
        problem: e.to_string(),
    })?;
    for e in entries.filter_map(Result::ok) {
        let path = e.path();
        let Some(name) = path.file_name().and_then(|n| n.to_str()) else {
            continue;
        };
        let Some(sim) = name
            .strip_prefix(&prefix)
            .and_then(|r| r.strip_suffix(".csv.gz"))
            .and_then(|s| s.parse::<u32>().ok())
        else {
            continue;
        };
        runs.push(ToolRun::load(&path, sim)?);
    }
    runs.sort_by_key(|r| r.sim);
    Ok(runs)
}

/// The NESC data folder: the repository's bundled copy `data/nesc` (the tools' trajectories
/// and the vehicle files, copied unchanged from `shared/data/nesc`, see its `PROVENANCE.md`),
/// else the first ancestor of the repository root with `shared/data/nesc`.
pub fn default_data_dir() -> PathBuf {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let repo = repo.canonicalize().unwrap_or(repo);
    let bundled = repo.join("data/nesc");
    if bundled.join("Atmos_01_DroppedSphere").is_dir() {
        return bundled;
    }
    repo.ancestors()
        .map(|a| a.join("shared/data/nesc"))
        .find(|p| p.is_dir())
        .unwrap_or_else(|| repo.join("../shared/data/nesc"))
}
