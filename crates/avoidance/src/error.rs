//! The crate's error type, the reasons a mode can fail, and the input checks.

use std::fmt;

use knotpath_kinematics::KinematicsError;
use knotpath_splines::SplineError;
use thiserror::Error;

use crate::mode::Mode;

/// Which end of a motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum End {
    /// The initial point P0.
    Start,
    /// The final point Pf.
    Goal,
}

impl fmt::Display for End {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Start => "start",
            Self::Goal => "goal",
        })
    }
}

/// Why one mode of the planner found no path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Failure {
    /// Mode 1 (around): within one stretch where the arm comes within the margin of the
    /// sphere, the straight path's θ1 crosses the obstacle's azimuth, so no change of θ1
    /// alone can keep the arm beside the sphere.
    CrossesAzimuth {
        /// A time (s) inside the stretch where the crossing happens.
        time: f64,
    },
    /// Mode 1 (around): the sphere, grown by the margin, reaches the base axis (D ≤ R + margin),
    /// so no plane of the arm misses it.
    MarginReachesAxis {
        /// D, the distance of the sphere's centre from the base z axis (m).
        distance: f64,
        /// R + margin (m).
        radius: f64,
    },
    /// An adjusted via point or the fitted trajectory leaves a joint's limits.
    JointLimit {
        /// Joint index, from 0.
        joint: usize,
        /// The angle (rad).
        value: f64,
        /// When (s).
        time: f64,
    },
    /// Mode 0 (over): a link starts inside the grown sphere's circle, so no turn of it clears
    /// (an internal safeguard: link 2 is cleared first, which clears the elbow).
    Inside {
        /// The link (2 or 3).
        link: usize,
        /// When (s).
        time: f64,
    },
    /// The fitted trajectory or a clearance along it is not finite (an overflow of extreme
    /// input), so nothing can be certified.
    NotFinite {
        /// Refinement rounds done.
        refinements: usize,
    },
    /// The fitted trajectory still comes closer to the sphere than allowed after the
    /// planner's refinements (the adjusted via points jump from one side of the obstacle to
    /// the other, or the splines between them cut it).
    Collides {
        /// The certified lower bound on the clearance to the sphere (m; negative is inside).
        clearance: f64,
        /// Where the least sampled clearance is (s).
        time: f64,
        /// Refinement rounds done.
        refinements: usize,
    },
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Self::CrossesAzimuth { time } => write!(
                f,
                "θ1 crosses the obstacle's azimuth at t = {time} s while the arm is within the \
                 margin of the sphere"
            ),
            Self::MarginReachesAxis { distance, radius } => write!(
                f,
                "the sphere grown by the margin (radius {radius} m) reaches the base axis \
                 (centre {distance} m from it)"
            ),
            Self::JointLimit { joint, value, time } => write!(
                f,
                "θ{} would be {value} rad at t = {time} s, outside its limits",
                joint + 1
            ),
            Self::Inside { link, time } => {
                write!(f, "link {link} starts inside the sphere at t = {time} s")
            }
            Self::NotFinite { refinements } => write!(
                f,
                "the trajectory is not finite (overflow) after {refinements} refinements"
            ),
            Self::Collides {
                clearance,
                time,
                refinements,
            } => write!(
                f,
                "the trajectory's certified clearance is only {clearance} m (least sampled at \
                 t = {time} s) after {refinements} refinements"
            ),
        }
    }
}

/// Everything that can make an avoidance call fail.
///
/// Each variant names the offending value, so the message alone says what to fix.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum AvoidanceError {
    /// A number that must be finite was NaN or infinite.
    #[error("{name} must be finite, got {value}")]
    NonFinite {
        /// Which argument or component.
        name: &'static str,
        /// The value given.
        value: f64,
    },

    /// A value that must be positive was not.
    #[error("{name} must be positive, got {value}")]
    NotPositive {
        /// Which argument.
        name: &'static str,
        /// The value given.
        value: f64,
    },

    /// A value that must be non-negative was negative.
    #[error("{name} must be non-negative, got {value}")]
    Negative {
        /// Which argument.
        name: &'static str,
        /// The value given.
        value: f64,
    },

    /// A count above its maximum.
    #[error("{name} must be at most {limit}, got {given}")]
    TooMany {
        /// Which count.
        name: &'static str,
        /// Largest value accepted.
        limit: usize,
        /// Value given.
        given: usize,
    },

    /// A value outside the range the arithmetic can carry.
    #[error("{name} must be within [{lower:e}, {upper:e}], got {value:e}")]
    OutOfRange {
        /// Which argument.
        name: &'static str,
        /// Smallest value accepted.
        lower: f64,
        /// Largest value accepted.
        upper: f64,
        /// The value given.
        value: f64,
    },

    /// A count below its minimum.
    #[error("{name} must be at least {needed}, got {given}")]
    TooFew {
        /// Which count.
        name: &'static str,
        /// Smallest value accepted.
        needed: usize,
        /// Value given.
        given: usize,
    },

    /// A trajectory handed to the check does not have the arm's three joints.
    #[error("the trajectory has {given} joints, the SIR-1 arm 3")]
    JointCount {
        /// Joints of the trajectory.
        given: usize,
    },

    /// D ≤ R: the sphere reaches the base z axis, so every plane of the arm cuts it and the
    /// paper's ranges do not exist ("the obstacle would be too large to be avoided").
    #[error(
        "the sphere (radius {radius} m) reaches the base axis: its centre is only {distance} m \
         from it"
    )]
    SphereAroundAxis {
        /// D, the distance of the centre from the base z axis (m).
        distance: f64,
        /// R (m).
        radius: f64,
    },

    /// The arm at the start or goal already cuts the sphere: the obstacle swallows it.
    #[error("the arm at the {end} cuts the sphere: link {link} is {} m inside it", -clearance)]
    Blocked {
        /// Start or goal.
        end: End,
        /// The link (1 base–shoulder, 2 upper arm, 3 forearm) deepest inside.
        link: usize,
        /// Its clearance (m, negative).
        clearance: f64,
    },

    /// The inverse kinematics of the start or goal point failed.
    #[error("the {end} point: {source}")]
    Kinematics {
        /// Start or goal.
        end: End,
        /// The kinematics error.
        source: KinematicsError,
    },

    /// The one mode asked for found no path.
    #[error("mode {mode} found no path: {failure}")]
    CannotPass {
        /// The mode.
        mode: Mode,
        /// Why.
        failure: Failure,
    },

    /// Neither mode found a path: the arm cannot pass either way.
    #[error("no avoiding path: going around, {around}; going over, {over}")]
    NoPath {
        /// Why mode 1 (around, by θ1) failed.
        around: Failure,
        /// Why mode 0 (over, by θ2 and θ3) failed.
        over: Failure,
    },

    /// The via-point splines refused their input (an internal invariant; reported, never
    /// unwrapped).
    #[error("via-point splines: {0}")]
    Spline(#[from] SplineError),
}

/// `value`, if finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, AvoidanceError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(AvoidanceError::NonFinite { name, value })
    }
}

/// `value`, if finite and positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, AvoidanceError> {
    if finite(name, value)? > 0.0 {
        Ok(value)
    } else {
        Err(AvoidanceError::NotPositive { name, value })
    }
}

/// `value`, if finite and non-negative.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64, AvoidanceError> {
    if finite(name, value)? >= 0.0 {
        Ok(value)
    } else {
        Err(AvoidanceError::Negative { name, value })
    }
}
