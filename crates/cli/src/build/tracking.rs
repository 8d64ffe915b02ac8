//! The `[tracking]` table → stepper motors and how they track.

use knotpath::tracking::table_iv::thesis_motors;
use knotpath::tracking::{StepperMotor, TrackingError, TrackingSettings, check_settings};

use crate::arm::{BuiltArm, Motors};
use crate::fields::{FieldError, MAX_TIME, duration, positive};
use crate::job::{MotorPresetSpec, TrackingSpec};

pub(super) fn build_tracking(
    spec: &TrackingSpec,
    arm: &BuiltArm,
    (t0, tf): (f64, f64),
) -> Result<Motors, FieldError> {
    let joints = arm.joints();
    let motors = match (&spec.preset, &spec.motor) {
        (Some(MotorPresetSpec::Thesis), None) => {
            if joints != 6 {
                return Err(FieldError::new(
                    "tracking.preset",
                    format!(
                        "the thesis's motors drive the PUMA 560's six joints; the arm has {joints}"
                    ),
                ));
            }
            thesis_motors().to_vec()
        }
        (None, Some(list)) => {
            if list.len() != joints {
                return Err(FieldError::new(
                    "tracking.motor",
                    format!("{} motors given, the arm has {joints} joints", list.len()),
                ));
            }
            list.iter()
                .enumerate()
                .map(|(i, m)| {
                    let field = |name: &str| format!("tracking.motor[{i}].{name}");
                    if m.steps_per_revolution == 0 {
                        return Err(FieldError::new(
                            field("steps_per_revolution"),
                            "must be at least 1, got 0",
                        ));
                    }
                    positive(&field("max_speed"), m.max_speed)?;
                    positive(&field("max_acceleration"), m.max_acceleration)?;
                    positive(&field("max_pulse_rate"), m.max_pulse_rate)?;
                    positive(&field("gear_ratio"), m.gear_ratio)?;
                    StepperMotor::from_parameters(*m)
                        .map_err(|e| FieldError::new(format!("tracking.motor[{i}]"), e))
                })
                .collect::<Result<_, _>>()?
        }
        _ => {
            return Err(FieldError::new(
                "tracking",
                "give `preset = \"thesis\"` or one [[tracking.motor]] per joint, not both or neither",
            ));
        }
    };
    let mut settings = TrackingSettings::default();
    if let Some(period) = spec.step_period {
        settings.step_period = Some(duration("tracking.step_period", period)?);
    }
    if let Some(settle) = spec.settle_time {
        if !(settle.is_finite() && (0.0..=MAX_TIME).contains(&settle)) {
            return Err(FieldError::new(
                "tracking.settle_time",
                format!("must be a time from 0 to {MAX_TIME} s, got {settle}"),
            ));
        }
        settings.settle_time = settle;
    }
    if let Some(look_ahead) = spec.look_ahead {
        if !(look_ahead.is_finite() && (0.0..=MAX_TIME).contains(&look_ahead)) {
            return Err(FieldError::new(
                "tracking.look_ahead",
                format!("must be a time from 0 to {MAX_TIME} s, got {look_ahead}"),
            ));
        }
        settings.look_ahead = Some(look_ahead);
    }
    check_settings(&motors, &settings, t0, tf).map_err(|e| {
        let field = match e {
            TrackingError::StepPeriodTooShort { .. } => "tracking.step_period",
            _ => "tracking",
        };
        FieldError::new(field, e)
    })?;
    Ok((motors, settings))
}
