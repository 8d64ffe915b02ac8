//! A refused job value ([`FieldError`], naming its field), the bounds a job's numbers must
//! keep, and the checks that apply them.

use std::fmt;

use nalgebra::Point3;

use crate::job::Exactly;

/// The largest length or coordinate a job may give, m (beyond it squares and sums of the
/// geometry lose their meaning long before they overflow).
pub const MAX_LENGTH: f64 = 1e6;

/// The largest time or duration a job may give, s (11.6 days; f64 spaces microsecond
/// samples evenly well past it).
pub const MAX_TIME: f64 = 1e6;

/// The shortest duration of a law, a waypoint interval or a path, s.
pub const MIN_INTERVAL: f64 = 1e-6;

/// The smallest position (m) or orientation (rad) tolerance a job may give: a thousand times
/// the rounding of the forward kinematics of a metre-sized arm.
pub const MIN_TOLERANCE: f64 = 1e-12;

/// A job value that is refused, with the field it is about.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldError {
    /// The field, as a dotted path (`tolerances.position`).
    pub field: String,
    /// What is wrong, with the value.
    pub message: String,
}

impl FieldError {
    /// An error about `field`.
    pub fn new(field: impl Into<String>, message: impl fmt::Display) -> Self {
        Self {
            field: field.into(),
            message: message.to_string(),
        }
    }
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invalid field `{}`: {}", self.field, self.message)
    }
}

impl std::error::Error for FieldError {}

/// `value` if it is `fine`, else the refusal of `field`: "must be `must`, got `value`".
fn accept(field: &str, value: f64, fine: bool, must: impl fmt::Display) -> Result<f64, FieldError> {
    if fine {
        Ok(value)
    } else {
        Err(FieldError::new(
            field,
            format!("must be {must}, got {value}"),
        ))
    }
}

/// `given` items of one list for `expected` of another (their plurals and singulars in
/// `what` and `per`), or the refusal of `field`: "3 times for 4 points: one time per point".
pub(crate) fn one_per(
    field: &str,
    given: usize,
    (what, one): (&str, &str),
    expected: usize,
    (per, each): (&str, &str),
) -> Result<(), FieldError> {
    if given == expected {
        Ok(())
    } else {
        Err(FieldError::new(
            field,
            format!("{given} {what} for {expected} {per}: one {one} per {each}"),
        ))
    }
}

/// A finite number.
pub(crate) fn finite(field: &str, value: f64) -> Result<f64, FieldError> {
    accept(field, value, value.is_finite(), "a finite number")
}

/// A finite number above zero.
pub(crate) fn positive(field: &str, value: f64) -> Result<f64, FieldError> {
    accept(
        field,
        value,
        value.is_finite() && value > 0.0,
        "a finite number above 0",
    )
}

/// A coordinate: finite, at most [`MAX_LENGTH`] in size.
pub(crate) fn coordinate(field: &str, value: f64) -> Result<f64, FieldError> {
    accept(
        field,
        value,
        value.is_finite() && value.abs() <= MAX_LENGTH,
        format_args!("a finite number of metres, at most {MAX_LENGTH} in size"),
    )
}

/// A length: above zero and at most [`MAX_LENGTH`].
pub(crate) fn length(field: &str, value: f64) -> Result<f64, FieldError> {
    accept(
        field,
        value,
        value.is_finite() && value > 0.0 && value <= MAX_LENGTH,
        format_args!("a length above 0 and at most {MAX_LENGTH} m"),
    )
}

/// A point of three coordinates.
pub(crate) fn point(field: &str, p: &Exactly<f64, 3>) -> Result<Point3<f64>, FieldError> {
    for (i, &v) in p.0.iter().enumerate() {
        coordinate(&format!("{field}[{i}]"), v)?;
    }
    Ok(Point3::from(p.0))
}

/// An instant: finite, at most [`MAX_TIME`] in size.
pub(crate) fn instant(field: &str, value: f64) -> Result<f64, FieldError> {
    accept(
        field,
        value,
        value.is_finite() && value.abs() <= MAX_TIME,
        format_args!("a finite time, at most {MAX_TIME} s in size"),
    )
}

/// A duration: from [`MIN_INTERVAL`] to [`MAX_TIME`].
pub(crate) fn duration(field: &str, value: f64) -> Result<f64, FieldError> {
    accept(
        field,
        value,
        value.is_finite() && (MIN_INTERVAL..=MAX_TIME).contains(&value),
        format_args!("a duration from {MIN_INTERVAL} to {MAX_TIME} s"),
    )
}

/// Times that increase by at least [`MIN_INTERVAL`], each an [`instant`].
pub(crate) fn increasing(field: &str, times: &[f64]) -> Result<(), FieldError> {
    for (i, &t) in times.iter().enumerate() {
        instant(&format!("{field}[{i}]"), t)?;
        if i > 0 && t - times[i - 1] < MIN_INTERVAL {
            return Err(FieldError::new(
                format!("{field}[{i}]"),
                format!(
                    "times must increase by at least {MIN_INTERVAL} s: {t} after {}",
                    times[i - 1]
                ),
            ));
        }
    }
    Ok(())
}

/// A position or orientation tolerance: at least [`MIN_TOLERANCE`] and finite.
pub(crate) fn resolvable(field: &str, unit: &str, value: f64) -> Result<f64, FieldError> {
    let value = positive(field, value)?;
    if value < MIN_TOLERANCE {
        return Err(FieldError::new(
            field,
            format!(
                "must be at least {MIN_TOLERANCE:e} {unit}, got {value:e}: below that the forward kinematics' own rounding decides"
            ),
        ));
    }
    Ok(value)
}
