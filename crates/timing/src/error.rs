//! [`TimingError`]: every way a time-scaling problem can be wrong or infeasible.

use thiserror::Error;

use crate::bound::Bound;

/// What was wrong with a time-scaling problem, or why it has no solution, with the values.
///
/// Joints are counted from 0 in the fields and from 1 in the messages.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum TimingError {
    /// A number that must be finite is NaN or infinite.
    #[error("{what} must be finite, got {value}")]
    NonFinite {
        /// The quantity.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// A quantity that must be positive is zero, negative or NaN.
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
    /// A joint's velocity or acceleration limit is zero, negative or not finite.
    #[error("joint {}'s {what} limit must be positive and finite, got {value}", joint + 1)]
    BadLimit {
        /// The joint, from 0.
        joint: usize,
        /// "velocity" or "acceleration" (or "jerk").
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// Not one limit per joint.
    #[error("{what}: {given} given for a path of {joints} joints")]
    LengthMismatch {
        /// Which list.
        what: &'static str,
        /// How many were given.
        given: usize,
        /// The path's joint count.
        joints: usize,
    },
    /// Too few or too many grid points.
    #[error("the grid needs between {min} and {max} points, got {points}")]
    GridPoints {
        /// The points asked for.
        points: usize,
        /// The fewest allowed.
        min: usize,
        /// The most allowed.
        max: usize,
    },
    /// Too many check instants per stage.
    #[error("at most {max} check instants per stage, got {samples}")]
    CheckSamples {
        /// The instants asked for.
        samples: usize,
        /// The most allowed.
        max: usize,
    },
    /// The path takes no time (or a non-finite one) on its own clock, so it has no parameter.
    #[error(
        "the path runs from {start} s to {end} s on its own clock: it needs a positive, finite span"
    )]
    EmptyPath {
        /// Its start time, s.
        start: f64,
        /// Its end time, s.
        end: f64,
    },
    /// The path gave a NaN or infinite position or derivative.
    #[error("joint {}'s path is not finite at s = {s} (its own time {time} s)", joint + 1)]
    NonFinitePath {
        /// The joint, from 0.
        joint: usize,
        /// The path parameter in [0, 1].
        s: f64,
        /// The path's own time there, s.
        time: f64,
    },
    /// The path stands still inside its span (a rest in the middle or a cusp): no time law
    /// along it is time-optimal, and the geometry's direction is lost there.
    #[error(
        "the path stands still at s = {s} (its own time {time} s): its largest joint rate there is {speed:e} of the path's peak {peak:e} per unit of s; split it there or remove the rest"
    )]
    PathRests {
        /// The path parameter in (0, 1).
        s: f64,
        /// The path's own time there, s.
        time: f64,
        /// max over joints of |dq/ds| there, rad.
        speed: f64,
        /// The largest such value over the grid, rad.
        peak: f64,
    },
    /// The start speed asked for is beyond what the limits allow at the start, or beyond
    /// what lets the path still stop in time.
    #[error(
        "the path cannot start at {rate} times its own pace: the limits allow at most {max} (path speed {speed} per s, at most {max_speed})"
    )]
    InfeasibleStart {
        /// The start rate asked for (dτ/dt, τ the path's own clock).
        rate: f64,
        /// The largest feasible start rate.
        max: f64,
        /// The path speed ds/dt asked for, 1/s.
        speed: f64,
        /// The largest feasible ds/dt, 1/s.
        max_speed: f64,
    },
    /// The end speed asked for is beyond what the limits allow at the end.
    #[error(
        "the path cannot end at {rate} times its own pace: the limits allow at most {max} there"
    )]
    InfeasibleEnd {
        /// The end rate asked for.
        rate: f64,
        /// The largest rate the limits allow at the end.
        max: f64,
    },
    /// No path speed at a grid point lets the path reach its end within the limits (the
    /// controllable set is empty there), or the path cannot move there at all.
    #[error(
        "no path speed at s = {s} (its own time {time} s) lets the motion reach its end within the limits (bound by {bound})"
    )]
    Infeasible {
        /// The path parameter.
        s: f64,
        /// The path's own time there, s.
        time: f64,
        /// The constraint that closed the set, where known.
        bound: Bound,
    },
    /// After the refinement rounds, a limit is still exceeded between grid points by more
    /// than the slack.
    #[error(
        "{bound} is exceeded {ratio} times at t = {time} s (s = {s}) after {rounds} refinement rounds: use more grid points"
    )]
    LimitsNotMet {
        /// The limit.
        bound: Bound,
        /// Peak over limit.
        ratio: f64,
        /// The time of the peak, s.
        time: f64,
        /// The path parameter there.
        s: f64,
        /// Rounds done.
        rounds: usize,
    },
    /// A time scaling applied to a path whose span differs from the one it was found for.
    #[error(
        "the scaling was found for a path over [{expected_start}, {expected_end}] s, not [{start}, {end}] s"
    )]
    OtherSpan {
        /// The given path's start, s.
        start: f64,
        /// Its end, s.
        end: f64,
        /// The scaled path's start, s.
        expected_start: f64,
        /// Its end, s.
        expected_end: f64,
    },
    /// Smoothing (a jerk limit) needs the motion to start and end at rest.
    #[error(
        "a jerk limit needs a motion from rest to rest, got start rate {start} and end rate {end}"
    )]
    SmoothingNeedsRest {
        /// The start rate.
        start: f64,
        /// The end rate.
        end: f64,
    },
    /// The jerk limit could not be met within the smoothing rounds.
    #[error("joint {}'s jerk {jerk} rad/s^3 stays above its limit {limit} after smoothing over {window} s", joint + 1)]
    JerkNotMet {
        /// The joint, from 0.
        joint: usize,
        /// The peak jerk reached, rad/s³.
        jerk: f64,
        /// Its limit, rad/s³.
        limit: f64,
        /// The last window tried, s.
        window: f64,
    },
}

/// `value` if it is finite and positive.
pub(crate) fn positive(what: &'static str, value: f64) -> Result<f64, TimingError> {
    if !value.is_finite() {
        return Err(TimingError::NonFinite { what, value });
    }
    if value > 0.0 {
        Ok(value)
    } else {
        Err(TimingError::NotPositive { what, value })
    }
}

/// `value` if it is finite and not negative.
pub(crate) fn non_negative(what: &'static str, value: f64) -> Result<f64, TimingError> {
    if !value.is_finite() {
        return Err(TimingError::NonFinite { what, value });
    }
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(TimingError::Negative { what, value })
    }
}

/// A time scaling applied to a path other than the one it was found for.
pub(crate) fn other_path(joints: usize, expected: usize) -> TimingError {
    TimingError::LengthMismatch {
        what: "joints of the path the scaling is applied to",
        given: joints,
        joints: expected,
    }
}
