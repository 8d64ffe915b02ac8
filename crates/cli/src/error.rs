//! The command's errors and their exit codes.

use std::io;
use std::path::PathBuf;

use crate::build::FieldError;
use crate::load::ParseError;
use crate::plan::PlanFailure;

/// Exit code of an invalid command line (clap's own).
pub const EXIT_USAGE: u8 = 2;
/// Exit code of a job that cannot be read or is not valid (syntax, fields, values, an
/// unreachable path).
pub const EXIT_INVALID_JOB: u8 = 3;
/// Exit code of a valid job the planner could not meet.
pub const EXIT_PLAN_FAILED: u8 = 4;
/// Exit code of outputs that could not be written.
pub const EXIT_WRITE_FAILED: u8 = 5;

/// Why a command failed.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The job file could not be read.
    #[error("{path}: cannot read the job: {source}")]
    Read {
        /// The job file.
        path: PathBuf,
        /// The I/O error.
        source: io::Error,
    },
    /// The job is not valid TOML or does not fit the job's fields.
    #[error("{path}: {source}")]
    Parse {
        /// The job file.
        path: PathBuf,
        /// The parse error.
        source: ParseError,
    },
    /// A job value is refused.
    #[error("{path}: {source}")]
    Field {
        /// The job file.
        path: PathBuf,
        /// The refusal.
        source: FieldError,
    },
    /// The planner failed.
    #[error("{path}: {source}")]
    Plan {
        /// The job file.
        path: PathBuf,
        /// The failure.
        source: PlanFailure,
    },
    /// An output could not be written (nothing was left behind).
    #[error("cannot write {path}: {source} (no output was written)")]
    Write {
        /// The file or directory.
        path: PathBuf,
        /// The I/O error.
        source: io::Error,
    },
    /// Two jobs of one `plan` would write into the same directory.
    #[error(
        "{first} and {second} would both write into {dir}: with several jobs each is written to <out>/<job name>; give them different names (`name = ...`)"
    )]
    SameOutput {
        /// The first job file.
        first: PathBuf,
        /// The later one.
        second: PathBuf,
        /// Their directory.
        dir: PathBuf,
    },
    /// No shipped job has the name.
    #[error("no shipped job is named {name:?}; `knotpath examples` lists them")]
    UnknownExample {
        /// The name asked for.
        name: String,
    },
}

impl CliError {
    /// The process exit code for this error.
    #[must_use]
    pub fn exit_code(&self) -> u8 {
        match self {
            Self::Read { .. } | Self::Parse { .. } | Self::Field { .. } => EXIT_INVALID_JOB,
            Self::UnknownExample { .. } | Self::SameOutput { .. } => EXIT_USAGE,
            Self::Plan { .. } => EXIT_PLAN_FAILED,
            Self::Write { .. } => EXIT_WRITE_FAILED,
        }
    }
}
