//! A job, checked and built: the library's own objects for each kind of motion.

use knotpath::avoidance::{self, Obstacle};
use knotpath::profiles::Trajectory;
use knotpath::timing::TimingOptions;
use nalgebra::Point3;

pub use crate::arm::CartesianRequest;
use crate::arm::{BuiltArm, Motors};
use crate::job::LawKind;

/// Joint waypoints and the trajectory through them.
pub struct JointsRequest {
    /// The waypoints' times, s.
    pub times: Vec<f64>,
    /// The waypoints, rad.
    pub waypoints: Vec<Vec<f64>>,
    /// The law joining them.
    pub law: LawKind,
    /// One profile per joint.
    pub profiles: Trajectory,
}

/// A SIR-1 move around an obstacle.
#[derive(Debug, Clone)]
pub struct AvoidRequest {
    /// The start tip point, m.
    pub start: Point3<f64>,
    /// The goal tip point, m.
    pub goal: Point3<f64>,
    /// The obstacle.
    pub obstacle: Obstacle,
    /// The planner's settings.
    pub settings: avoidance::Settings,
}

/// What the job asks for.
pub enum Motion {
    /// A Cartesian path through the pipeline.
    Cartesian(CartesianRequest),
    /// Joint waypoints.
    Joints(JointsRequest),
    /// Obstacle avoidance (SIR-1).
    Avoid(AvoidRequest),
}

impl Motion {
    /// The motion's interval, s.
    #[must_use]
    pub fn interval(&self) -> (f64, f64) {
        match self {
            Self::Cartesian(c) => (c.path.start_time(), c.path.end_time()),
            Self::Joints(j) => (
                j.times.first().copied().unwrap_or(0.0),
                j.times.last().copied().unwrap_or(0.0),
            ),
            Self::Avoid(a) => (0.0, a.settings.duration),
        }
    }
}

/// A job, checked and built.
pub struct Request {
    /// The job's name.
    pub name: String,
    /// Its description.
    pub description: Option<String>,
    /// The arm.
    pub arm: BuiltArm,
    /// The path kind as the job names it.
    pub path_kind: &'static str,
    /// What to plan.
    pub motion: Motion,
    /// Motors and how to track.
    pub tracking: Option<Motors>,
    /// The time scaling, when `[timing]` asks for `mode = "optimal"`.
    pub timing: Option<TimingOptions>,
    /// Samples per second of the export.
    pub rate: f64,
    /// The joints' names.
    pub joint_names: Vec<String>,
}
