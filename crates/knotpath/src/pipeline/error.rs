//! [`PipelineError`]: what can go wrong between a Cartesian path and a tracked trajectory.

use knotpath_cartesian::CartesianError;
use knotpath_splines::SplineError;
use thiserror::Error;

/// An error of the pipeline, naming the stage, the joint and the value where it applies.
#[derive(Debug, Error)]
pub enum PipelineError {
    /// The Cartesian stage refused the path, the tolerances or the settings, or the arm could
    /// not reach a pose (the error names the time).
    #[error("Cartesian approximation: {0}")]
    Cartesian(#[from] CartesianError),
    /// A joint's spline could not be built.
    #[error("spline of joint {}: {source}", joint + 1)]
    Spline {
        /// Joint index, from 0 (messages count joints from 1).
        joint: usize,
        /// What the splines crate said.
        source: SplineError,
    },
    /// `EndStates::Given` with a number of pairs other than the arm's joints.
    #[error("end states given for {given} joints, the arm has {joints}")]
    EndStateCount {
        /// The arm's joints.
        joints: usize,
        /// The pairs given.
        given: usize,
    },
    /// `EndStates::Path` could not take the path's joint motion at an end.
    #[error("the path's joint motion at its {end} (joint {}): {reason}", joint + 1)]
    EndState {
        /// Which end.
        end: super::PathEnd,
        /// Joint index, from 0 (messages count joints from 1).
        joint: usize,
        /// What went wrong.
        reason: super::EndStateFailure,
    },
    /// `EndStates::Path` on a path too short for its time: the stencils' samples, at the
    /// finest step the end's time can carry, would span more than `END_STATE_MAX_SPAN` of
    /// the duration.
    #[error(
        "the path ({duration} s) is too short to differentiate at its {end} ({time} s): its time cannot carry the steps; give the end states instead"
    )]
    TooShort {
        /// Which end.
        end: super::PathEnd,
        /// The end's time, s.
        time: f64,
        /// The path's duration, s.
        duration: f64,
    },
    /// A count outside its range (dense samples of the spline check).
    #[error("{name} must be {requirement}, got {value}")]
    OutOfRange {
        /// Which setting.
        name: &'static str,
        /// What it must be.
        requirement: &'static str,
        /// The value given.
        value: usize,
    },
    /// The tracking stage refused the splines, the motors or the settings (e.g. a number of
    /// motors other than the arm's joints).
    #[cfg(feature = "tracking")]
    #[error("tracking: {0}")]
    Tracking(#[from] knotpath_tracking::TrackingError),
}
