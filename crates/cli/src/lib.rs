//! # knotpath-cli
//!
//! The `knotpath` command: plan a manipulator trajectory from a TOML job file, without
//! writing Rust.
//!
//! - `knotpath plan JOB.toml [--out DIR]` reads the job (the arm and its dimensions and
//!   configuration; a Cartesian path, joint waypoints or a SIR-1 move around an obstacle; the
//!   time law, tolerances, spline method, optional motors and the output rate), runs the
//!   planner, prints the report and writes `trajectory.csv`, `trajectory.json` (shaped like a
//!   ROS `trajectory_msgs/JointTrajectory`), `knots.csv` and `report.txt`, all or none.
//!   `knotpath plan A.toml B.toml … [--out ROOT]` plans several jobs in parallel, each into
//!   `ROOT/<job name>`, their reports printed in the order given.
//! - `knotpath check JOB.toml` validates a job without planning it.
//! - `knotpath examples [NAME]` lists the shipped jobs, or prints one.
//!
//! The job format is in `docs/cli.md`; [`job`] holds its data model. As a library the crate
//! offers the same steps: [`parse_job`], [`build`](build::build), [`plan`](plan::plan) and
//! the [`export`] writers.
//!
//! ```
//! use knotpath_cli::{build::build, parse_job, plan::plan};
//!
//! let job = parse_job(r#"
//!     [arm]
//!     model = "planar-2r"
//!     lengths = [1.0, 1.0]
//!
//!     [path]
//!     kind = "joints"
//!     times = [0.0, 2.0]
//!     waypoints = [[0.0, 0.5], [1.0, -0.5]]
//!     law = { kind = "quintic" }
//! "#)?;
//! let planned = plan(build(&job, "move")?)?;
//! assert_eq!(planned.interval(), (0.0, 2.0));
//! assert!((planned.profiles[0].position(1.0) - 0.5).abs() < 1e-15); // half way at half time
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod arm;
mod batch;
pub mod build;
mod command;
pub mod error;
pub mod examples;
pub mod export;
pub mod fields;
pub mod job;
pub mod law;
pub mod load;
pub mod outcome;
pub mod plan;
pub mod progress;
pub mod request;

pub use command::{Cli, Command, OUTPUT_FILES, Rendered, main, render_text, run};
pub use error::CliError;
pub use load::{Location, ParseError, parse_job};
