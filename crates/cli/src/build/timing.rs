//! The job's `[timing]` table: the time scaling's options, checked.

use knotpath::timing::{MAX_GRID_POINTS, TimingOptions};

use crate::fields::FieldError;
use crate::job::{TimingMode, TimingSpec};

/// The tool speed limit `spec` asks for, m/s, checked: positive and finite.
///
/// # Errors
/// A [`FieldError`] on `timing.tool_speed`.
pub(super) fn build_tool_speed(spec: Option<&TimingSpec>) -> Result<Option<f64>, FieldError> {
    match spec.and_then(|s| s.tool_speed) {
        Some(v) if v.is_finite() && v > 0.0 => Ok(Some(v)),
        Some(v) => Err(FieldError::new(
            "timing.tool_speed",
            format!("must be positive and finite (m/s), got {v}"),
        )),
        None => Ok(None),
    }
}

/// The time scaling `spec` asks for, `None` for the path's own time law.
///
/// # Errors
/// A [`FieldError`] on `timing.…` for grid points out of range, jerk limits not one per
/// joint or not positive, or options given with `mode = "keep"`.
pub(super) fn build_timing(
    spec: Option<&TimingSpec>,
    joints: usize,
) -> Result<Option<TimingOptions>, FieldError> {
    let Some(spec) = spec else {
        return Ok(None);
    };
    if spec.mode.unwrap_or_default() == TimingMode::Keep {
        for (field, given) in [
            ("timing.grid_points", spec.grid_points.is_some()),
            ("timing.jerk_limits", spec.jerk_limits.is_some()),
            ("timing.tool_speed", spec.tool_speed.is_some()),
        ] {
            if given {
                return Err(FieldError::new(
                    field,
                    "only with mode = \"optimal\" (mode \"keep\" keeps the path's own time law)",
                ));
            }
        }
        return Ok(None);
    }
    let mut options = TimingOptions::default();
    if let Some(points) = spec.grid_points {
        if !(2..=MAX_GRID_POINTS).contains(&points) {
            return Err(FieldError::new(
                "timing.grid_points",
                format!("must be from 2 to {MAX_GRID_POINTS}, got {points}"),
            ));
        }
        options.grid_points = points;
    }
    if let Some(jerk) = &spec.jerk_limits {
        if jerk.len() != joints {
            return Err(FieldError::new(
                "timing.jerk_limits",
                format!(
                    "{} given, the arm has {joints} joints: one per joint",
                    jerk.len()
                ),
            ));
        }
        if let Some((j, value)) = jerk
            .iter()
            .enumerate()
            .find(|(_, v)| !(v.is_finite() && **v > 0.0))
        {
            return Err(FieldError::new(
                "timing.jerk_limits",
                format!(
                    "joint {}'s must be positive and finite (rad/s^3), got {value}",
                    j + 1
                ),
            ));
        }
        options.jerk_limits = Some(jerk.clone());
    }
    Ok(Some(options))
}
