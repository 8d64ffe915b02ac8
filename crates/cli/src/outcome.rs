//! What planning gives back besides the trajectory: the knot table's rows, and why a plan
//! failed.

use nalgebra::{UnitQuaternion, Vector3};

use crate::fields::FieldError;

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
