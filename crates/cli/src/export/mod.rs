//! The exports: the joint trajectory sampled at the output rate and streamed to CSV and to
//! JSON shaped like a ROS `trajectory_msgs/JointTrajectory`, the knot table (CSV), and the
//! staging that puts them all in place or none.

mod staging;
mod stream;
mod text;

use std::io;

use knotpath::kinematics::JointLimits;
use knotpath::profiles::SampleGrid;
use serde::Serialize;

pub use self::staging::Staging;
pub use self::stream::{BLOCK, BLOCKS_PER_THREAD, stream_trajectory, write_knots};
use crate::plan::PathCheck;

/// The trajectory's file names in the output directory.
pub const TRAJECTORY_CSV: &str = "trajectory.csv";
/// The ROS-shaped JSON trajectory.
pub const TRAJECTORY_JSON: &str = "trajectory.json";
/// The knot table.
pub const KNOTS_CSV: &str = "knots.csv";
/// The report, as printed.
pub const REPORT_TXT: &str = "report.txt";

/// A ROS 2 `builtin_interfaces/Duration`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Duration {
    /// Whole seconds.
    pub sec: i32,
    /// Nanoseconds, 0 to 999 999 999.
    pub nanosec: u32,
}

impl Duration {
    /// The duration nearest `seconds` (clamped to 0 and to `i32::MAX` s), to the nanosecond.
    #[must_use]
    pub fn from_seconds(seconds: f64) -> Self {
        let nanoseconds = (seconds.max(0.0) * 1e9)
            .round()
            .min(f64::from(i32::MAX) * 1e9);
        // Exact conversions: 0 ≤ nanoseconds ≤ 2^31 · 1e9 < 2^63.
        let total = nanoseconds as u64;
        Self {
            sec: i32::try_from(total / 1_000_000_000).unwrap_or(i32::MAX),
            nanosec: u32::try_from(total % 1_000_000_000).unwrap_or(0),
        }
    }
}

/// A `std_msgs/Header`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Header {
    /// Zero: the trajectory starts when it is sent.
    pub stamp: Duration,
    /// The frame of the joints' parent (empty: the robot's base).
    pub frame_id: String,
}

/// A `trajectory_msgs/JointTrajectoryPoint`: the shape of each point of `trajectory.json`,
/// as serde_json serializes it ([`stream_trajectory`] prints the same text itself).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JointTrajectoryPoint<'a> {
    /// Joint angles, rad.
    pub positions: &'a [f64],
    /// Joint rates, rad/s.
    pub velocities: &'a [f64],
    /// Joint accelerations, rad/s².
    pub accelerations: &'a [f64],
    /// Empty: no efforts are planned.
    pub effort: &'a [f64],
    /// Time from the trajectory's start.
    pub time_from_start: Duration,
}

/// What is sampled and against which limits.
pub struct Trajectory<'a> {
    /// The joints' names.
    pub names: &'a [String],
    /// One profile per joint.
    pub profiles: &'a knotpath::profiles::Trajectory,
    /// The arm's joint limits, one per joint.
    pub limits: &'a [JointLimits],
    /// The arm's velocity limits, rad/s, one per joint (infinite: none).
    pub velocity_limits: &'a [f64],
    /// The arm's acceleration limits, rad/s², one per joint (infinite: none).
    pub acceleration_limits: &'a [f64],
    /// For a Cartesian path with enforced tolerances: every sample's forward kinematics
    /// against the path.
    pub path_check: Option<&'a PathCheck>,
    /// The instants sampled: from the first to the last at the output rate.
    pub grid: SampleGrid,
}

/// One joint over the samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointRange {
    /// Smallest angle, rad.
    pub lowest: f64,
    /// Largest angle, rad.
    pub highest: f64,
    /// Largest |q̇|, rad/s.
    pub max_velocity: f64,
    /// Largest |q̈|, rad/s².
    pub max_acceleration: f64,
}

/// What the samples held.
#[derive(Debug, Clone, PartialEq)]
pub struct SampleSummary {
    /// Number of samples.
    pub samples: usize,
    /// The first and last instants, s.
    pub span: (f64, f64),
    /// Per joint.
    pub joints: Vec<JointRange>,
}

pub use crate::outcome::{DEVIATION_SLACK, LIMIT_SLACK, RATE_SLACK};

/// Why a trajectory could not be exported.
#[derive(Debug)]
pub enum StreamError {
    /// Writing a file failed.
    Io {
        /// Which file.
        file: &'static str,
        /// The error.
        source: io::Error,
    },
    /// A sample is NaN or infinite.
    NotFinite {
        /// Joint, from 0.
        joint: usize,
        /// Time, s.
        time: f64,
    },
    /// A sample is outside the joint's limits.
    OutOfLimits {
        /// Joint, from 0.
        joint: usize,
        /// Time, s.
        time: f64,
        /// The angle, rad.
        value: f64,
        /// The limits.
        limits: JointLimits,
    },
    /// A sample's velocity or acceleration is beyond the joint's limit.
    RateLimit {
        /// Joint, from 0.
        joint: usize,
        /// Time, s.
        time: f64,
        /// "velocity" or "acceleration".
        quantity: &'static str,
        /// The value, rad/s or rad/s².
        value: f64,
        /// The limit.
        limit: f64,
    },
    /// A sample's forward kinematics leaves the path by more than the tolerance.
    OffPath {
        /// Time, s.
        time: f64,
        /// Its deviation: position (m), orientation (rad).
        deviation: knotpath::cartesian::Deviation,
        /// The tolerances.
        tolerance: knotpath::cartesian::Deviation,
    },
}

impl std::fmt::Display for StreamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Io { file, source } => write!(f, "{file}: {source}"),
            Self::NotFinite { joint, time } => write!(
                f,
                "joint {}'s trajectory is not finite at t = {time} s",
                joint + 1
            ),
            Self::OutOfLimits {
                joint,
                time,
                value,
                limits,
            } => write!(
                f,
                "joint {} reaches {value} rad at t = {time} s, outside its limits [{}, {}] rad",
                joint + 1,
                limits.lower,
                limits.upper
            ),
            Self::RateLimit {
                joint,
                time,
                quantity,
                value,
                limit,
            } => write!(
                f,
                "joint {}'s {quantity} is {value} at t = {time} s, beyond its limit of {limit} ({})",
                joint + 1,
                if *quantity == "velocity" {
                    "rad/s"
                } else {
                    "rad/s^2"
                }
            ),
            Self::OffPath {
                time,
                deviation,
                tolerance,
            } => {
                write!(
                    f,
                    "the sample at t = {time} s leaves the path by {:e} m (tolerance {:e} m)",
                    deviation.position, tolerance.position
                )?;
                if tolerance.orientation.is_finite() {
                    write!(
                        f,
                        " and {:e} rad (tolerance {:e} rad)",
                        deviation.orientation, tolerance.orientation
                    )?;
                }
                Ok(())
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn durations_split_seconds_and_nanoseconds() {
        assert_eq!(
            Duration::from_seconds(1.25),
            Duration {
                sec: 1,
                nanosec: 250_000_000
            }
        );
        assert_eq!(
            Duration::from_seconds(0.99),
            Duration {
                sec: 0,
                nanosec: 990_000_000
            }
        );
        assert_eq!(
            Duration::from_seconds(-1.0),
            Duration { sec: 0, nanosec: 0 }
        );
    }
}
