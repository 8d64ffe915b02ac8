//! The pipeline on a Cartesian path, for an arm of any kind, and its failures in the job's
//! terms.

use knotpath::cartesian::{CartesianError, TaskTarget};
use knotpath::kinematics::Arm;
use knotpath::pipeline::{Pipeline, PipelineError};

use super::{CartesianPlan, CartesianRequest, Motors};
use crate::outcome::{KnotRow, PlanError, PlanFailure, failure};

/// The pipeline on a Cartesian path, with the motors if any; the knots carry the path's
/// orientation where the arm follows it, the arm's own tool orientation otherwise.
pub(super) fn plan<A>(
    arm: &A,
    configuration: A::Configuration,
    request: &CartesianRequest,
    tracking: Option<&Motors>,
) -> Result<CartesianPlan, PlanError>
where
    A: Arm,
    A::Target: TaskTarget,
{
    let mut pipeline = Pipeline::new(arm, configuration, &*request.path, request.tolerances)
        .settings(request.settings)
        .spline(request.spline)
        .end_states(request.ends.clone())
        .checks(request.checks)
        .check_samples(request.check_samples);
    if let Some((motors, settings)) = tracking {
        pipeline = pipeline.motors(motors, *settings);
    }
    if let Some(options) = &request.timing {
        pipeline = pipeline.time_scaling(options.clone());
        if let Some(limit) = request.tool_speed {
            pipeline = pipeline.tool_speed_limit(limit);
        }
    }
    let plan = pipeline.plan().map_err(|e| {
        let on = |stage, field| {
            PlanError::Failure(PlanFailure {
                stage,
                field: Some(field),
                message: e.to_string(),
            })
        };
        match &e {
            // The path, not the planner: the arm cannot follow it between the instants the
            // reach check tried, or it stops where it must move.
            PipelineError::Cartesian(
                CartesianError::Kinematics { .. }
                | CartesianError::JointJump { .. }
                | CartesianError::Stationary { .. }
                | CartesianError::NonFinitePath { .. }
                | CartesianError::OffPlane { .. },
            ) => on("the knot placement", "path"),
            // The path itself, found between the instants the check tries.
            PipelineError::NearSingularity { .. } => on("the pipeline", "path"),
            PipelineError::Cartesian(
                CartesianError::TooManyKnots { .. } | CartesianError::KnotCapReached { .. },
            ) => on("the pipeline", "tolerances.max_knots"),
            PipelineError::ToleranceNotMet { .. } => on("the pipeline", "tolerances"),
            PipelineError::Timing(_) | PipelineError::NoRateLimit { .. } => {
                on("the time scaling", "timing")
            }
            _ => failure("the pipeline", e),
        }
    })?;
    let knots = plan
        .knots
        .iter()
        .map(|k| KnotRow {
            time: k.time,
            position: k.pose.translation.vector,
            // The path's orientation where the arm follows it; a position-only arm's own.
            rotation: if A::Target::ORIENTED {
                k.pose.rotation
            } else {
                arm.tool_pose(&k.joints).rotation
            },
            joints: k.joints.as_ref().to_vec(),
            note: None,
        })
        .collect();
    let report = plan.report.to_string();
    let (profiles, time_map) = match plan.timed {
        Some(timed) => (timed.trajectory.into_boxed(), Some(timed.scaling)),
        None => (plan.splines.into_boxed(), None),
    };
    Ok(CartesianPlan {
        profiles,
        time_map,
        knots,
        report,
    })
}
