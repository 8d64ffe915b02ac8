//! What planning gives back besides the trajectory (the knot table's rows), why a plan
//! failed, and the slack within which the planned trajectory is held to its limits.

use nalgebra::{UnitQuaternion, Vector3};

use crate::fields::FieldError;

/// How far past a joint limit a sample may be and still pass, rad: the rounding of a law
/// that ends exactly on the limit (a quintic to π on a one-turn joint ends 4e-16 past it).
/// The pipeline's own (`knotpath::pipeline::LIMIT_SLACK`).
pub const LIMIT_SLACK: f64 = knotpath::pipeline::LIMIT_SLACK;

/// How far past a velocity or acceleration limit, relatively, a sample may be and still pass:
/// rounding only (the pipeline keeps the splines' exact peaks within the limits).
pub const RATE_SLACK: f64 = 1e-12;

/// How far past a tolerance, relatively, a sample's deviation from the path may be and still
/// pass: the rounding of the forward kinematics (the pipeline keeps a bound between its own
/// samples within the tolerances).
pub const DEVIATION_SLACK: f64 = 1e-9;

/// One row of the knot table: a knot of a Cartesian path, a waypoint or a via point.
#[derive(Debug, Clone, PartialEq)]
pub struct KnotRow {
    /// Time, s.
    pub time: f64,
    /// The tip (tool) position, m.
    pub position: Vector3<f64>,
    /// The tip orientation.
    pub rotation: UnitQuaternion<f64>,
    /// The joint angles, rad.
    pub joints: Vec<f64>,
    /// What the planner did at this point (via points of an `avoid` path).
    pub note: Option<String>,
}

/// A planning failure: the job is valid but the planner could not meet it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PlanFailure {
    /// The stage that failed.
    pub stage: &'static str,
    /// The job field the failure is about, where one is (`path` for a path the arm cannot
    /// follow between the instants `check` tries).
    pub field: Option<&'static str>,
    /// Why.
    pub message: String,
}

impl std::fmt::Display for PlanFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.field {
            Some(field) => write!(
                f,
                "{} failed on field `{field}`: {}",
                self.stage, self.message
            ),
            None => write!(f, "{} failed: {}", self.stage, self.message),
        }
    }
}

impl std::error::Error for PlanFailure {}

/// Why a request did not plan.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PlanError {
    /// A value the checks before planning refuse (an unreachable path).
    Field(FieldError),
    /// The planner failed.
    Failure(PlanFailure),
}

impl std::fmt::Display for PlanError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Field(e) => e.fmt(f),
            Self::Failure(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for PlanError {}

impl From<FieldError> for PlanError {
    fn from(e: FieldError) -> Self {
        Self::Field(e)
    }
}

pub(crate) fn failure(stage: &'static str, e: impl std::fmt::Display) -> PlanError {
    PlanError::Failure(PlanFailure {
        stage,
        field: None,
        message: e.to_string(),
    })
}
