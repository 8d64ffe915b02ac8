//! The command line: subcommands, their options, and what each prints and writes.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::batch::plan_jobs;
use crate::build::build;
use crate::error::CliError;
use crate::examples::{SHIPPED, find};
use crate::request::{Motion, Request};
use knotpath::kinematics::JointLimits;

use crate::export::{
    KNOTS_CSV, REPORT_TXT, SampleSummary, Staging, StreamError, TRAJECTORY_CSV, TRAJECTORY_JSON,
    Trajectory, stream_trajectory, write_knots,
};
use crate::load::parse_job;
use crate::plan::{JobPlan, PlanError, PlanFailure, check_reach, plan};
use crate::progress::{self, Stage};

/// The directory `plan` writes into when no `--out` is given: `knotpath-out/<job name>`.
pub const DEFAULT_OUT_ROOT: &str = "knotpath-out";

const EXIT_CODES: &str = "\
Exit codes: 0 success; 2 bad command line; 3 job unreadable or invalid (syntax, fields, \
values, an unreachable path); 4 the planner could not meet the job; 5 outputs could not be \
written. With several jobs, the highest of theirs. The job format: docs/cli.md.";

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
    /// Plan jobs: for each, print the report and write the trajectory (CSV, ROS-shaped
    /// JSON), the knot table (CSV) and the report, all or none. Several jobs are planned in
    /// parallel, each into its own directory, their reports printed in the order given.
    #[command(after_help = EXIT_CODES)]
    Plan {
        /// The job files (TOML), one or more.
        #[arg(required = true)]
        jobs: Vec<PathBuf>,
        /// The output directory [default: knotpath-out/<job name>]. With several jobs, the
        /// directory each job's goes under, as <out>/<job name> [default: knotpath-out].
        // The help text is the doc comment as written; `<job name>` is not HTML.
        #[allow(rustdoc::invalid_html_tags)]
        #[arg(long, short)]
        out: Option<PathBuf>,
        /// Never draw progress (it is drawn only on a terminal, only when a stage takes
        /// longer than a moment, and never with several jobs).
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
    let code = run(&cli, &mut std::io::stdout().lock(), &mut std::io::stderr());
    ExitCode::from(code)
}

/// Runs a parsed command: prints what it prints to `stdout` and each error, as
/// `error: …`, to `stderr`, and returns the exit code (0, or the
/// [`exit_code`](CliError::exit_code) of the error; with several jobs, the highest of
/// theirs).
pub fn run(cli: &Cli, stdout: &mut dyn std::io::Write, stderr: &mut dyn std::io::Write) -> u8 {
    let result = match &cli.command {
        Command::Plan {
            jobs,
            out,
            no_progress,
        } => match jobs.as_slice() {
            [job] => plan_command(job, out.as_deref(), !no_progress && progress::enabled()),
            _ => return plan_jobs(jobs, out.as_deref(), stdout, stderr),
        },
        Command::Check { job } => check_command(job),
        Command::Examples { name } => examples_command(name.as_deref()),
    };
    print(result, stdout, stderr)
}

/// Prints a command's (or a job's) outcome; returns its exit code. A closed output is no
/// reason to fail what was done.
pub(crate) fn print(
    result: Result<String, CliError>,
    stdout: &mut dyn std::io::Write,
    stderr: &mut dyn std::io::Write,
) -> u8 {
    match result {
        Ok(out) => {
            let _ = stdout
                .write_all(out.as_bytes())
                .and_then(|()| stdout.flush());
            0
        }
        Err(e) => {
            let _ = writeln!(stderr, "error: {e}").and_then(|()| stderr.flush());
            e.exit_code()
        }
    }
}

/// Reads, parses and builds a job.
pub(crate) fn load(path: &Path) -> Result<Request, CliError> {
    let text = std::fs::read_to_string(path).map_err(|source| CliError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    load_text(&text, path)
}

/// Parses and builds a job's text; `path` names it in errors and gives the default name.
fn load_text(text: &str, path: &Path) -> Result<Request, CliError> {
    let mut job = parse_job(text).map_err(|source| CliError::Parse {
        path: path.to_path_buf(),
        source,
    })?;
    job.resolve_files(path.parent().unwrap_or(Path::new("")));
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
                " over [{}, {}] s, tolerance {} m",
                c.path.start_time(),
                c.path.end_time(),
                c.tolerances.position,
            );
            // A position-only arm has no orientation tolerance to state.
            if request.arm.oriented() {
                let _ = write!(line, " / {} rad", c.tolerances.orientation);
            }
            let _ = write!(
                line,
                ", spline {:?}, ends {:?}, tolerances {}",
                c.spline,
                c.ends,
                match c.checks {
                    knotpath::pipeline::OutputChecks::Enforce => "enforced",
                    knotpath::pipeline::OutputChecks::Report => "reported only",
                }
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
    plan_into(request, path, &dir, show)
}

/// Plans a built request and writes its outputs into `dir`, all or none; returns what
/// `plan` prints for it.
pub(crate) fn plan_into(
    request: Request,
    path: &Path,
    dir: &Path,
    show: bool,
) -> Result<String, CliError> {
    let job = plan_request(request, path, show)?;
    let write = |(path, source)| CliError::Write { path, source };
    let mut staging = Staging::begin(dir, &OUTPUT_FILES).map_err(write)?;
    let rendered = render(&job, path, dir, show, |name| staging.create(name))?;
    Stage::spin("writing", show, || staging.commit()).map_err(write)?;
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

/// The files `plan` writes.
pub const OUTPUT_FILES: [&str; 4] = [TRAJECTORY_CSV, TRAJECTORY_JSON, KNOTS_CSV, REPORT_TXT];

/// What `plan` printed and wrote.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Rendered {
    /// The report (also the contents of `report.txt`).
    pub report: String,
    /// Trajectory samples written.
    pub samples: usize,
    /// Knot table rows written.
    pub knots: usize,
}

/// A planned request and what its export needs.
struct ExportJob {
    head: String,
    planned: JobPlan,
    names: Vec<String>,
    limits: Vec<JointLimits>,
    velocity_limits: Vec<f64>,
    acceleration_limits: Vec<f64>,
    rate: f64,
}

fn plan_request(request: Request, path: &Path, show: bool) -> Result<ExportJob, CliError> {
    let head = summary(&request);
    let (names, rate, limits) = (
        request.joint_names.clone(),
        request.rate,
        request.arm.limits(),
    );
    let (velocity_limits, acceleration_limits) = (
        request.arm.velocity_limits(),
        request.arm.acceleration_limits(),
    );
    let planned = Stage::spin("planning", show, || plan(request)).map_err(|e| match e {
        PlanError::Field(source) => CliError::Field {
            path: path.to_path_buf(),
            source,
        },
        PlanError::Failure(source) => CliError::Plan {
            path: path.to_path_buf(),
            source,
        },
    })?;
    Ok(ExportJob {
        head,
        planned,
        names,
        limits,
        velocity_limits,
        acceleration_limits,
        rate,
    })
}

/// Plans a job's text and writes its outputs to sinks: everything `plan` does but the files
/// (for measuring it). `path` names the job in errors and gives its default name.
///
/// # Errors
/// As `plan`: an invalid job, an unreachable path, a planning failure.
pub fn render_text(text: &str, path: &Path) -> Result<Rendered, CliError> {
    let job = plan_request(load_text(text, path)?, path, false)?;
    render(&job, path, Path::new("(sink)"), false, |_| {
        Ok(std::io::sink())
    })
}

/// Streams the trajectory, then writes the knot table and the report, each to the writer
/// `open` gives for its file name.
fn render<W: std::io::Write>(
    job: &ExportJob,
    path: &Path,
    dir: &Path,
    show: bool,
    mut open: impl FnMut(&str) -> Result<W, (PathBuf, std::io::Error)>,
) -> Result<Rendered, CliError> {
    let write = |(path, source)| CliError::Write { path, source };
    let io = |name: &'static str| {
        move |source| CliError::Write {
            path: dir.join(name),
            source,
        }
    };
    // The rate and the interval were checked when the job was built.
    let grid = job
        .planned
        .profiles
        .sample_grid(job.rate)
        .map_err(|e| CliError::Plan {
            path: path.to_path_buf(),
            source: PlanFailure {
                stage: "sampling",
                field: Some("output.rate"),
                message: e.to_string(),
            },
        })?;
    let trajectory = Trajectory {
        names: &job.names,
        profiles: &job.planned.profiles,
        limits: &job.limits,
        velocity_limits: &job.velocity_limits,
        acceleration_limits: &job.acceleration_limits,
        path_check: job.planned.path_check.as_ref(),
        grid,
    };
    let count = grid.count();
    let (mut csv, mut json) = (
        open(TRAJECTORY_CSV).map_err(write)?,
        open(TRAJECTORY_JSON).map_err(write)?,
    );
    let mut stage = Stage::start("sampling and writing", Some(count as u64), show);
    let streamed = stream_trajectory(&trajectory, &mut csv, &mut json, || stage.tick());
    stage.finish();
    let summary = streamed.map_err(|e| match e {
        StreamError::Io { file, source } => CliError::Write {
            path: dir.join(file),
            source,
        },
        other => CliError::Plan {
            path: path.to_path_buf(),
            source: PlanFailure {
                stage: "the trajectory's check",
                field: None,
                message: other.to_string(),
            },
        },
    })?;
    csv.flush().map_err(io(TRAJECTORY_CSV))?;
    json.flush().map_err(io(TRAJECTORY_JSON))?;
    let mut knots = open(KNOTS_CSV).map_err(write)?;
    write_knots(&mut knots, &job.names, &job.planned.knots).map_err(io(KNOTS_CSV))?;
    knots.flush().map_err(io(KNOTS_CSV))?;

    let mut report = format!("{}\n{}", job.head, job.planned.report);
    if !report.ends_with('\n') {
        report.push('\n');
    }
    report.push_str(&sampled_summary(&job.names, &summary, job.rate));
    let mut file = open(REPORT_TXT).map_err(write)?;
    file.write_all(report.as_bytes())
        .and_then(|()| file.flush())
        .map_err(io(REPORT_TXT))?;
    Ok(Rendered {
        report,
        samples: summary.samples,
        knots: job.planned.knots.len(),
    })
}

/// Per joint: the range and the largest |q̇| and |q̈| at the exported instants.
fn sampled_summary(names: &[String], summary: &SampleSummary, rate: f64) -> String {
    let mut out = format!(
        "export: {} samples at {rate} Hz over [{}, {}] s\n",
        summary.samples, summary.span.0, summary.span.1,
    );
    for (name, r) in names.iter().zip(&summary.joints) {
        let _ = writeln!(
            out,
            "  {name}: q in [{:.6}, {:.6}] rad, max |qdot| {:.6} rad/s, max |qddot| {:.6} rad/s² (at the samples)",
            r.lowest, r.highest, r.max_velocity, r.max_acceleration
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
