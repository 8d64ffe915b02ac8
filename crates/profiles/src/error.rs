//! The crate's error type and the input checks that produce it.

use thiserror::Error;

/// Everything that can be wrong with the input of a profile constructor.
///
/// Each variant names the offending value, so the message alone says what to fix.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ProfileError {
    /// A number that must be finite was NaN or infinite.
    #[error("{name} must be finite, got {value}")]
    NonFinite {
        /// Which argument or field.
        name: &'static str,
        /// The value given.
        value: f64,
    },

    /// The end time is not after the start time.
    #[error("end time tf = {tf} must be after start time t0 = {t0}")]
    EmptyInterval {
        /// Start time given.
        t0: f64,
        /// End time given.
        tf: f64,
    },

    /// A quantity that must be positive was zero or negative.
    #[error("{name} must be positive, got {value}")]
    NotPositive {
        /// Which argument.
        name: &'static str,
        /// The value given.
        value: f64,
    },

    /// A polynomial cannot be built from this many conditions or coefficients (at most
    /// [`MAX_DEGREE`](crate::MAX_DEGREE) + 1).
    #[error("a polynomial takes between {min} and {max} conditions (or coefficients), got {given}")]
    ConditionCount {
        /// Conditions given.
        given: usize,
        /// Fewest accepted.
        min: usize,
        /// Most accepted.
        max: usize,
    },

    /// Two conditions fix the same derivative at the same time.
    #[error("conditions {first} and {second} both fix derivative {derivative} at t = {time}")]
    RepeatedCondition {
        /// Index of the first of the pair.
        first: usize,
        /// Index of the second of the pair.
        second: usize,
        /// The derivative order both fix.
        derivative: usize,
        /// The time both fix it at.
        time: f64,
    },

    /// The conditions do not determine a unique polynomial, or determine it only
    /// with a precision too poor to trust.
    #[error(
        "the conditions do not determine the polynomial: condition number {condition_number:.3e} exceeds {limit:.1e}"
    )]
    IllConditioned {
        /// Estimated 2-norm condition number of the (scaled) system; infinite when singular.
        condition_number: f64,
        /// The largest condition number accepted.
        limit: f64,
    },

    /// Sample times are not strictly increasing.
    #[error("sample times must increase strictly: t[{index}] = {time} follows {previous}")]
    UnorderedTimes {
        /// Index of the sample out of order.
        index: usize,
        /// Its time.
        time: f64,
        /// The time before it.
        previous: f64,
    },

    /// Too few samples or terms for what was asked.
    #[error("{what} needs at least {needed}, got {given}")]
    TooFew {
        /// What was short.
        what: &'static str,
        /// The least that works.
        needed: usize,
        /// What was given.
        given: usize,
    },

    /// Two arrays that must have the same length do not.
    #[error("{what}: expected length {expected}, got {given}")]
    LengthMismatch {
        /// Which array.
        what: &'static str,
        /// The length required.
        expected: usize,
        /// The length given.
        given: usize,
    },

    /// A blend (acceleration phase) is longer than half the motion.
    #[error("blend time {blend} is longer than half the duration; the longest feasible is {max}")]
    BlendTooLong {
        /// Blend time asked for.
        blend: f64,
        /// Longest blend that fits (half the duration).
        max: f64,
    },

    /// A velocity or acceleration limit is too small for the motion in the time given.
    #[error(
        "{name} limit {limit} is infeasible for this motion; the smallest feasible value is {minimum}"
    )]
    LimitInfeasible {
        /// Which limit: "velocity" or "acceleration".
        name: &'static str,
        /// The limit given.
        limit: f64,
        /// The smallest limit that makes the motion feasible (the infimum for a
        /// velocity limit, which must exceed it).
        minimum: f64,
    },

    /// The profiles of a multi-joint motion do not share one time interval.
    #[error("joint {} runs over [{t0}, {tf}], not the common [{common_t0}, {common_tf}]", joint + 1)]
    IntervalMismatch {
        /// Joint index.
        joint: usize,
        /// Its start time.
        t0: f64,
        /// Its end time.
        tf: f64,
        /// The common start time.
        common_t0: f64,
        /// The common end time.
        common_tf: f64,
    },

    /// A segment of a sequence does not start where the segment before it ends.
    #[error("segments[{index}] starts at {start}, not where segments[{}] ends ({previous_end})", index.saturating_sub(1))]
    NotConsecutive {
        /// Index of the segment (at least 1).
        index: usize,
        /// Its start time.
        start: f64,
        /// The end time of the segment before it.
        previous_end: f64,
    },
}

/// Checks that `value` is finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, ProfileError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ProfileError::NonFinite { name, value })
    }
}

/// Checks that every value of a slice is finite.
pub(crate) fn all_finite(name: &'static str, values: &[f64]) -> Result<(), ProfileError> {
    values.iter().try_for_each(|&v| finite(name, v).map(drop))
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, ProfileError> {
    finite(name, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(ProfileError::NotPositive { name, value })
    }
}

/// Checks a time interval: both ends finite and `tf > t0`. Returns the duration.
pub(crate) fn interval(t0: f64, tf: f64) -> Result<f64, ProfileError> {
    finite("t0", t0)?;
    finite("tf", tf)?;
    let duration = tf - t0;
    if duration > 0.0 {
        Ok(duration)
    } else {
        Err(ProfileError::EmptyInterval { t0, tf })
    }
}

/// Checks a motion's ends: a valid interval and finite start and end values. Returns the
/// duration tf − t0.
pub(crate) fn endpoints(t0: f64, tf: f64, q0: f64, qf: f64) -> Result<f64, ProfileError> {
    let duration = interval(t0, tf)?;
    finite("q0", q0)?;
    finite("qf", qf)?;
    Ok(duration)
}

/// Checks a set of samples (t_i, q_i): at least `needed` of them (`what` names the use), as
/// many values as times, times finite and strictly increasing, values finite.
pub(crate) fn samples(
    what: &'static str,
    times: &[f64],
    values: &[f64],
    needed: usize,
) -> Result<(), ProfileError> {
    if times.len() < needed {
        return Err(ProfileError::TooFew {
            what,
            needed,
            given: times.len(),
        });
    }
    if values.len() != times.len() {
        return Err(ProfileError::LengthMismatch {
            what: "sample values",
            expected: times.len(),
            given: values.len(),
        });
    }
    increasing(times)?;
    all_finite("sample value", values)
}

/// Checks that times are finite and strictly increasing.
pub(crate) fn increasing(times: &[f64]) -> Result<(), ProfileError> {
    all_finite("sample time", times)?;
    for (index, pair) in times.windows(2).enumerate() {
        if pair[1] <= pair[0] {
            return Err(ProfileError::UnorderedTimes {
                index: index + 1,
                time: pair[1],
                previous: pair[0],
            });
        }
    }
    Ok(())
}
