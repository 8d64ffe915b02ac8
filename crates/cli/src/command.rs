//! The command line: subcommands, their options, and what each prints and writes.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::build::{Motion, Request, build};
use crate::error::CliError;
use crate::examples::{SHIPPED, find};
use crate::export::{
    KNOTS_CSV, REPORT_TXT, Samples, TRAJECTORY_CSV, TRAJECTORY_JSON, instants, joint_trajectory,
    knots_csv, sample, trajectory_csv, write_all,
};
use crate::load::parse_job;
use crate::plan::{PlanError, Planned, check_reach, plan};
use crate::progress::{self, Stage};

/// The directory `plan` writes into when no `--out` is given: `knotpath-out/<job name>`.
pub const DEFAULT_OUT_ROOT: &str = "knotpath-out";

const EXIT_CODES: &str = "\
Exit codes: 0 success; 2 bad command line; 3 job unreadable or invalid (syntax, fields, \
values, an unreachable path); 4 the planner could not meet the job; 5 outputs could not be \
written. The job format: docs/cli.md.";

/// Plans robot-manipulator trajectories from TOML job files.
#[derive(Debug, Parser)]
#[command(name = "knotpath", version, about, after_help = EXIT_CODES)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Plan a job: print the report and write the trajectory (CSV, ROS-shaped JSON), the
    /// knot table (CSV) and the report, all or none.
    #[command(after_help = EXIT_CODES)]
    Plan {
        /// The job file (TOML).
        job: PathBuf,
        /// The output directory [default: knotpath-out/<job name>].
        #[arg(long, short)]
        out: Option<PathBuf>,
        /// Never draw progress (it is drawn only on a terminal, and only when a stage takes
        /// longer than a moment).
        #[arg(long)]
        no_progress: bool,
    },
    /// Validate a job without planning it: its syntax, fields and values, and that the arm
    /// reaches its path.
    #[command(after_help = EXIT_CODES)]
    Check {
        /// The job file (TOML).
        job: PathBuf,
    },
    /// List the shipped jobs, or print one.
    Examples {
        /// A shipped job's name: print its job file.
        name: Option<String>,
    },
}

/// Runs the command line of this process.
#[must_use]
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(&cli) {
        Ok(out) => {
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}

/// Runs a parsed command; returns what it prints on success.
///
/// # Errors
/// [`CliError`], whose [`exit_code`](CliError::exit_code) the process exits with.
pub fn run(cli: &Cli) -> Result<String, CliError> {
    match &cli.command {
        Command::Plan {
            job,
            out,
            no_progress,
        } => plan_command(job, out.as_deref(), !no_progress && progress::enabled()),
        Command::Check { job } => check_command(job),
        Command::Examples { name } => examples_command(name.as_deref()),
    }
}

/// Reads, parses and builds a job.
fn load(path: &Path) -> Result<Request, CliError> {
    let text = std::fs::read_to_string(path).map_err(|source| CliError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    load_text(&text, path)
}

/// Parses and builds a job's text; `path` names it in errors and gives the default name.
fn load_text(text: &str, path: &Path) -> Result<Request, CliError> {
    let job = parse_job(text).map_err(|source| CliError::Parse {
        path: path.to_path_buf(),
        source,
    })?;
    let stem = path
        .file_stem()
        .map_or_else(|| "job".to_owned(), |s| s.to_string_lossy().into_owned());
    build(&job, &stem).map_err(|source| CliError::Field {
        path: path.to_path_buf(),
        source,
    })
}

/// One line saying what a request is.
fn summary(request: &Request) -> String {
    let mut line = format!(
        "job {}: arm {} ({} joints), path {}",
        request.name,
        request.arm.model(),
        request.arm.joints(),
        request.path_kind
    );
    match &request.motion {
        Motion::Cartesian(c) => {
            let _ = write!(
                line,
                " over [{}, {}] s, tolerance {} m / {} rad, spline {:?}, ends {:?}",
                c.path.start_time(),
                c.path.end_time(),
                c.tolerances.position,
                c.tolerances.orientation,
                c.spline,
                c.ends
            );
        }
        Motion::Joints(j) => {
            let _ = write!(line, ", {} waypoints, law {:?}", j.waypoints.len(), j.law);
        }
        Motion::Avoid(a) => {
            let _ = write!(
                line,
                " from {:?} to {:?} in {} s",
                a.start.coords.as_slice(),
                a.goal.coords.as_slice(),
                a.settings.duration
            );
        }
    }
    if let Some((motors, _)) = &request.tracking {
        let _ = write!(line, ", {} motors", motors.len());
    }
    let _ = write!(line, ", output {} Hz", request.rate);
    line
}

fn check_command(path: &Path) -> Result<String, CliError> {
    let request = load(path)?;
    check_reach(&request).map_err(|source| CliError::Field {
        path: path.to_path_buf(),
        source,
    })?;
    Ok(format!("ok: {}\n", summary(&request)))
}

fn plan_command(path: &Path, out: Option<&Path>, show: bool) -> Result<String, CliError> {
    let request = load(path)?;
    let dir = out.map_or_else(
        || Path::new(DEFAULT_OUT_ROOT).join(&request.name),
        Path::to_path_buf,
    );
    let rendered = render(request, path, show)?;
    let files: Vec<(&str, &[u8])> = rendered
        .files
        .iter()
        .map(|(n, s)| (*n, s.as_bytes()))
        .collect();
    Stage::spin("writing", show, || write_all(&dir, &files))
        .map_err(|(path, source)| CliError::Write { path, source })?;
    let mut printed = rendered.report;
    let _ = writeln!(
        printed,
        "wrote {} ({} samples), {}, {} ({} knots), {}",
        dir.join(TRAJECTORY_CSV).display(),
        rendered.samples,
        dir.join(TRAJECTORY_JSON).display(),
        dir.join(KNOTS_CSV).display(),
        rendered.knots,
        dir.join(REPORT_TXT).display(),
    );
    Ok(printed)
}

/// A planned job's outputs, in memory, before anything is written.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Rendered {
    /// The report (also the contents of `report.txt`).
    pub report: String,
    /// Each output file's name and contents.
    pub files: [(&'static str, String); 4],
    /// Trajectory samples.
    pub samples: usize,
    /// Knot table rows.
    pub knots: usize,
}

/// Plans a job's text and renders its outputs, writing nothing: what `plan` does before it
/// writes. `path` names the job in errors and gives its default name; `show` allows progress.
///
/// # Errors
/// As `plan`: an invalid job, an unreachable path, a planning failure.
pub fn render_text(text: &str, path: &Path, show: bool) -> Result<Rendered, CliError> {
    render(load_text(text, path)?, path, show)
}

fn render(request: Request, path: &Path, show: bool) -> Result<Rendered, CliError> {
    let head = summary(&request);
    let (names, rate) = (request.joint_names.clone(), request.rate);
    let planned: Planned =
        Stage::spin("planning", show, || plan(request)).map_err(|e| match e {
            PlanError::Field(source) => CliError::Field {
                path: path.to_path_buf(),
                source,
            },
            PlanError::Failure(source) => CliError::Plan {
                path: path.to_path_buf(),
                source,
            },
        })?;
    let (t0, tf) = planned.interval();
    let times = instants(t0, tf, rate).map_err(|samples| CliError::TooManySamples {
        path: path.to_path_buf(),
        samples,
        max: crate::build::MAX_SAMPLES,
    })?;
    let mut stage = Stage::start("sampling", Some(times.len() as u64), show);
    let samples = sample(&planned.profiles, &times, || stage.tick());
    stage.finish();

    let mut report = format!("{head}\n{}", planned.report);
    if !report.ends_with('\n') {
        report.push('\n');
    }
    report.push_str(&sampled_summary(&names, &samples, rate));
    let json = Stage::spin("rendering", show, || {
        serde_json::to_string_pretty(&joint_trajectory(&names, &samples))
    })
    .map_err(|e| CliError::Write {
        path: PathBuf::from(TRAJECTORY_JSON),
        source: std::io::Error::other(e),
    })?;
    Ok(Rendered {
        files: [
            (TRAJECTORY_CSV, trajectory_csv(&names, &samples)),
            (TRAJECTORY_JSON, json),
            (KNOTS_CSV, knots_csv(&names, &planned.knots)),
            (REPORT_TXT, report.clone()),
        ],
        report,
        samples: samples.times.len(),
        knots: planned.knots.len(),
    })
}

/// Per joint: the range and the largest |q̇| and |q̈| at the exported instants.
fn sampled_summary(names: &[String], samples: &Samples, rate: f64) -> String {
    let mut out = format!(
        "export: {} samples at {rate} Hz over [{}, {}] s\n",
        samples.times.len(),
        samples.times.first().copied().unwrap_or(0.0),
        samples.times.last().copied().unwrap_or(0.0),
    );
    for (j, name) in names.iter().enumerate() {
        let column = || samples.states.iter().filter_map(move |s| s.get(j));
        let (lo, hi) = column().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
            (lo.min(s.position), hi.max(s.position))
        });
        let v = column().map(|s| s.velocity.abs()).fold(0.0, f64::max);
        let a = column().map(|s| s.acceleration.abs()).fold(0.0, f64::max);
        let _ = writeln!(
            out,
            "  {name}: q in [{lo:.6}, {hi:.6}] rad, max |qdot| {v:.6} rad/s, max |qddot| {a:.6} rad/s² (at the samples)"
        );
    }
    out
}

fn examples_command(name: Option<&str>) -> Result<String, CliError> {
    if let Some(name) = name {
        return find(name)
            .map(|job| job.text.to_owned())
            .ok_or_else(|| CliError::UnknownExample {
                name: name.to_owned(),
            });
    }
    let mut out = String::from("Shipped jobs (`knotpath examples NAME` prints one):\n");
    for job in &SHIPPED {
        let description = parse_job(job.text)
            .ok()
            .and_then(|j| j.description)
            .unwrap_or_default();
        let _ = writeln!(out, "  {:<18} {}  ({})", job.name, description, job.path);
    }
    Ok(out)
}
