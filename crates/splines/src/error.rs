//! The crate's error type and the input checks that produce it.

use thiserror::Error;

/// Everything that can be wrong with the input of a spline constructor.
///
/// Each variant names the offending index and value, so the message alone says what to fix.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SplineError {
    /// A knot time, knot value, per-knot velocity or per-joint end velocity was NaN or
    /// infinite.
    #[error("{name}[{index}] must be finite, got {value}")]
    NonFiniteKnot {
        /// Which sequence: `"times"`, `"values"`, `"velocities"`, `"start_velocities"`,
        /// `"end_velocities"`.
        name: &'static str,
        /// Position in the sequence.
        index: usize,
        /// The value given.
        value: f64,
    },

    /// A scalar input (an end velocity or acceleration) was NaN or infinite.
    #[error("{name} must be finite, got {value}")]
    NonFinite {
        /// Which argument.
        name: &'static str,
        /// The value given.
        value: f64,
    },

    /// Fewer knots than the method needs.
    #[error("{method} needs at least {needed} knots, got {given}")]
    TooFewKnots {
        /// The constructor.
        method: &'static str,
        /// Fewest knots it accepts.
        needed: usize,
        /// Knots given.
        given: usize,
    },

    /// Two sequences that must have one entry per knot differ in length.
    #[error("{name} has {given} entries, expected {expected} (one per knot time)")]
    LengthMismatch {
        /// The sequence that does not fit, e.g. `"values"`.
        name: &'static str,
        /// Number of knot times.
        expected: usize,
        /// Entries given.
        given: usize,
    },

    /// The waypoint of one knot has a different number of joints than the first waypoint.
    #[error("waypoint {index} has {given} joints, waypoint 0 has {expected}")]
    JointCountMismatch {
        /// The waypoint (knot) index.
        index: usize,
        /// Joints of waypoint 0.
        expected: usize,
        /// Joints of this waypoint.
        given: usize,
    },

    /// A sequence with one entry per joint (the end velocities of a multi-joint trajectory)
    /// has a different length than the waypoints have joints.
    #[error("{name} has {given} entries, the waypoints have {joints} joints (one per joint)")]
    JointLengthMismatch {
        /// The sequence, e.g. `"start_velocities"`.
        name: &'static str,
        /// Joints of the waypoints.
        joints: usize,
        /// Entries given.
        given: usize,
    },

    /// The waypoints of a multi-joint trajectory have no joints.
    #[error("the waypoints have no joints")]
    NoJoints,

    /// Knot times must increase strictly: `times[index]` is not after `times[index - 1]`.
    #[error("times must increase strictly: times[{index}] = {value} is not after times[{}] = {previous}", index - 1)]
    UnorderedTimes {
        /// Index of the offending time (at least 1).
        index: usize,
        /// The time before it.
        previous: f64,
        /// The offending time.
        value: f64,
    },

    /// The linear system of a constructor could not be solved (a singular matrix); carries
    /// the solver's reason.
    #[error("{method}: the linear system is singular ({reason})")]
    Singular {
        /// The constructor.
        method: &'static str,
        /// What the solver reported.
        reason: String,
    },
}

/// `value` is finite, or the error naming it.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, SplineError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(SplineError::NonFinite { name, value })
    }
}

/// Every entry is finite, or the error naming the first that is not.
pub(crate) fn all_finite(name: &'static str, values: &[f64]) -> Result<(), SplineError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(SplineError::NonFiniteKnot {
            name,
            index,
            value: values[index],
        }),
        None => Ok(()),
    }
}

/// `given` entries for `expected` knots, or the error naming the sequence.
pub(crate) fn same_length(
    name: &'static str,
    expected: usize,
    given: usize,
) -> Result<(), SplineError> {
    if expected == given {
        Ok(())
    } else {
        Err(SplineError::LengthMismatch {
            name,
            expected,
            given,
        })
    }
}

/// The checks every constructor makes on its knots: at least `needed` of them, one value per
/// time, all finite, times strictly increasing.
pub(crate) fn check_knots(
    method: &'static str,
    needed: usize,
    times: &[f64],
    values: &[f64],
) -> Result<(), SplineError> {
    if times.len() < needed {
        return Err(SplineError::TooFewKnots {
            method,
            needed,
            given: times.len(),
        });
    }
    same_length("values", times.len(), values.len())?;
    all_finite("times", times)?;
    all_finite("values", values)?;
    match times.windows(2).position(|w| w[1] <= w[0]) {
        Some(i) => Err(SplineError::UnorderedTimes {
            index: i + 1,
            previous: times[i],
            value: times[i + 1],
        }),
        None => Ok(()),
    }
}
