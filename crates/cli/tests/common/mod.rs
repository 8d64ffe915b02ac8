//! Running the `knotpath` binary and reading its CSV outputs.

#![allow(dead_code, reason = "each test file uses its own part")]

use std::path::{Path, PathBuf};
use std::process::Command;

/// What a run of the binary gave.
pub struct Run {
    /// The exit code (`None` if killed by a signal).
    pub code: Option<i32>,
    /// Standard output.
    pub stdout: String,
    /// Standard error.
    pub stderr: String,
}

/// Runs `knotpath` with `args` in `dir`; its standard error is a pipe, not a terminal, so
/// it draws no progress.
pub fn knotpath_in(dir: &Path, args: &[&str]) -> Run {
    let output = Command::new(env!("CARGO_BIN_EXE_knotpath"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the knotpath binary runs");
    Run {
        code: output.status.code(),
        stdout: String::from_utf8(output.stdout).expect("utf-8 stdout"),
        stderr: String::from_utf8(output.stderr).expect("utf-8 stderr"),
    }
}

/// Runs `knotpath` with `args` in a fresh temporary directory.
pub fn knotpath(args: &[&str]) -> Run {
    let dir = tempfile::tempdir().expect("temporary directory");
    knotpath_in(dir.path(), args)
}

/// A path in the repository.
pub fn repo_path(relative: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(relative)
}

/// A CSV of numbers: its header and rows.
pub fn csv(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("a header")
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|c| c.parse().unwrap_or_else(|e| panic!("{c:?}: {e}")))
                .collect()
        })
        .collect();
    (header, rows)
}

/// A valid job (Example 363's line, cubic, 10 s) that tests change one way each.
pub const EXAMPLE_363_LINE: &str = r#"[arm]
model = "planar-2r"
lengths = [0.25, 0.25]
elbow = "down"

[path]
kind = "line"
start = { position = [0.41122, 0.2636321464, 0.0] }
end = { position = [-0.028188, 0.37782549744, 0.0] }
law = { kind = "cubic", duration = 10.0 }

[tolerances]
position = 5e-4
"#;

/// The seconds of a report's `duration: D s` line.
pub fn duration_of(report: &str) -> f64 {
    report
        .lines()
        .find_map(|l| l.strip_prefix("duration: "))
        .and_then(|l| l.split(' ').next())
        .and_then(|d| d.parse().ok())
        .expect("a duration line")
}
