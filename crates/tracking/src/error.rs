//! [`TrackingError`]: every way the input to the tracker can be wrong.

use thiserror::Error;

/// What was wrong with a motor, a setting or a trajectory, and with which value.
///
/// A trajectory the motor cannot follow is **not** an error: the tracker follows it as closely
/// as the limits allow and says so in its [`crate::JointReport`].
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum TrackingError {
    /// A number that must be finite is NaN or infinite.
    #[error("{what} must be finite, got {value}")]
    NonFinite {
        /// The quantity.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// A quantity that must be positive is zero or negative.
    #[error("{what} must be positive, got {value}")]
    NotPositive {
        /// The quantity.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// A quantity that must not be negative is negative.
    #[error("{what} must not be negative, got {value}")]
    Negative {
        /// The quantity.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// Motor figures that are each valid but combine into a zero, subnormal or infinite
    /// quantity (a gear ratio of 1e308 makes the resolution underflow).
    #[error("the motor's {what} is {value}, not a normal positive number")]
    Degenerate {
        /// The derived quantity.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// A profile's position is too far from zero to count in steps exactly (beyond 2⁵³
    /// steps).
    #[error(
        "joint {}'s profile is at {position} rad at t = {time} s, {steps} steps: beyond the 2^53 steps that count exactly",
        joint + 1
    )]
    OutOfRange {
        /// The joint, from 0 (messages count joints from 1).
        joint: usize,
        /// The time, s.
        time: f64,
        /// The position, rad.
        position: f64,
        /// The position in steps.
        steps: f64,
    },
    /// The step times are too far from zero for f64 to space them evenly: the rounding unit
    /// of the largest |time| exceeds a millionth of the step period.
    #[error(
        "step times up to {time} s cannot be spaced {period} s apart to a millionth of the period in f64; shift the profiles' time origin"
    )]
    ImpreciseTimes {
        /// The latest step time, s.
        time: f64,
        /// The step period, s.
        period: f64,
    },
    /// No joint to track.
    #[error("no joint to track: give at least one profile and one motor")]
    NoJoints,
    /// Profiles and motors are not paired one to one.
    #[error("{profiles} profiles but {motors} motors: give one motor per joint")]
    LengthMismatch {
        /// Number of profiles.
        profiles: usize,
        /// Number of motors.
        motors: usize,
    },
    /// The step period is shorter than a motor's shortest pulse interval, so even one pulse per
    /// step time would exceed its maximum pulse rate.
    #[error(
        "step period {period} s is shorter than joint {}'s shortest pulse interval {minimum} s (1 / maximum pulse rate)",
        joint + 1
    )]
    StepPeriodTooShort {
        /// The step period asked for.
        period: f64,
        /// 1 / the motor's maximum pulse rate.
        minimum: f64,
        /// The joint, from 0 (messages count from 1), whose motor sets the minimum.
        joint: usize,
    },
    /// The trajectory and the settle time together last no time at all.
    #[error("nothing to track: the profiles and the settle time span {span} s")]
    EmptySpan {
        /// End minus start of the tracked span.
        span: f64,
    },
    /// The span needs more step times, summed over the joints, than the tracker accepts.
    #[error(
        "{span} s at a step period of {period} s for {joints} joints needs {step_times} step times, more than the limit {limit}"
    )]
    TooManySteps {
        /// The tracked span, s.
        span: f64,
        /// The step period, s.
        period: f64,
        /// The number of joints.
        joints: usize,
        /// Step times needed, summed over the joints.
        step_times: f64,
        /// [`crate::MAX_STEP_TIMES`].
        limit: u64,
    },
    /// A profile gave a NaN or infinite position, or a non-finite start or end time.
    #[error("joint {}'s profile is not finite at t = {time} s (value {value})", joint + 1)]
    NonFiniteProfile {
        /// The joint, from 0 (messages count joints from 1).
        joint: usize,
        /// The time asked, s.
        time: f64,
        /// What the profile gave.
        value: f64,
    },
}

/// Finite and > 0.
pub(crate) fn positive(what: &'static str, value: f64) -> Result<f64, TrackingError> {
    if !value.is_finite() {
        return Err(TrackingError::NonFinite { what, value });
    }
    if value <= 0.0 {
        return Err(TrackingError::NotPositive { what, value });
    }
    Ok(value)
}

/// Finite and >= 0.
pub(crate) fn non_negative(what: &'static str, value: f64) -> Result<f64, TrackingError> {
    if !value.is_finite() {
        return Err(TrackingError::NonFinite { what, value });
    }
    if value < 0.0 {
        return Err(TrackingError::Negative { what, value });
    }
    Ok(value)
}
