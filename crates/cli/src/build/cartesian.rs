//! `[tolerances]` and `[spline]` → how a Cartesian path is approximated and checked.

use knotpath::cartesian::thesis::THESIS_TOLERANCES;
use knotpath::cartesian::{Segmentation, Settings, Tolerances};
use knotpath::pipeline::{
    EndStates, MIN_ENFORCED_CHECK_SAMPLES, OutputChecks, SPLINE_CHECK_SAMPLES, SplineChoice,
};

use crate::arm::{CartesianRequest, JobPath};
use crate::fields::{FieldError, positive, resolvable};
use crate::job::{Job, ToleranceSpec};

/// The most knots a job may allow (`tolerances.max_knots`): a plan near a million knots takes
/// minutes and gigabytes (815,535 knots: 4 min 26 s, 3.4 GB on two cores; every knot interval
/// is checked at `check_samples` instants); the library's own cap is far above
/// (`knotpath::cartesian::MAX_KNOTS`).
pub const MAX_JOB_KNOTS: usize = 1_000_000;

/// The most check instants per knot interval a job may ask for (`tolerances.check_samples`):
/// beyond it the bound between the samples does not change in any digit that matters.
pub const MAX_JOB_CHECK_SAMPLES: usize = 1024;

/// Default orientation tolerance, rad, when `[tolerances]` gives only a position.
pub const DEFAULT_ORIENTATION_TOLERANCE: f64 = THESIS_TOLERANCES.orientation;

pub(super) fn cartesian(job: &Job, path: JobPath) -> Result<CartesianRequest, FieldError> {
    let Some(spec) = &job.tolerances else {
        return Err(FieldError::new(
            "tolerances",
            "missing: a Cartesian path needs [tolerances] with at least `position` (m)",
        ));
    };
    let (tolerances, settings) = tolerances(spec)?;
    let spline = job.spline.clone().unwrap_or(crate::job::SplineSpec {
        method: None,
        ends: None,
    });
    let checks = match spec.enforce {
        Some(false) => OutputChecks::Report,
        Some(true) | None => OutputChecks::Enforce,
    };
    let least = match checks {
        OutputChecks::Enforce => MIN_ENFORCED_CHECK_SAMPLES,
        OutputChecks::Report => 1,
    };
    let check_samples = match spec.check_samples {
        None => SPLINE_CHECK_SAMPLES,
        Some(n) if (least..=MAX_JOB_CHECK_SAMPLES).contains(&n) => n,
        Some(n) => {
            return Err(FieldError::new(
                "tolerances.check_samples",
                format!(
                    "must be from {least} to {MAX_JOB_CHECK_SAMPLES}{}, got {n}",
                    if checks == OutputChecks::Enforce {
                        " with enforced tolerances"
                    } else {
                        ""
                    }
                ),
            ));
        }
    };
    Ok(CartesianRequest {
        path,
        tolerances,
        settings,
        spline: spline.method.unwrap_or(SplineChoice::Reference),
        ends: spline.ends.unwrap_or(EndStates::Path),
        checks,
        check_samples,
        timing: None,
        tool_speed: None,
    })
}

fn tolerances(spec: &ToleranceSpec) -> Result<(Tolerances, Settings), FieldError> {
    let tolerances = Tolerances::new(
        resolvable("tolerances.position", "m", spec.position)?,
        resolvable(
            "tolerances.orientation",
            "rad",
            spec.orientation.unwrap_or(DEFAULT_ORIENTATION_TOLERANCE),
        )?,
    );
    // Left out, each is derived from the path's own length (`Segmentation`'s defaults).
    let given = |field, value: Option<f64>| value.map(|v| positive(field, v)).transpose();
    let segmentation = Segmentation {
        curvature: given("tolerances.curvature", spec.curvature)?,
        polygon_area: given("tolerances.polygon_area", spec.polygon_area)?,
        angle: given("tolerances.angle", spec.angle)?,
    };
    if let Some(area) = segmentation.polygon_area
        && area >= 1.0
    {
        return Err(FieldError::new(
            "tolerances.polygon_area",
            format!("must be below 1, got {area}"),
        ));
    }
    let mut settings = Settings {
        segmentation,
        ..Settings::default()
    };
    if let Some(max) = spec.max_knots {
        if !(2..=MAX_JOB_KNOTS).contains(&max) {
            return Err(FieldError::new(
                "tolerances.max_knots",
                format!("must be from 2 to {MAX_JOB_KNOTS}, got {max}"),
            ));
        }
        settings.max_knots = max;
    }
    tolerances
        .check()
        .map_err(|e| FieldError::new("tolerances", e))?;
    settings
        .check()
        .map_err(|e| FieldError::new("tolerances", e))?;
    Ok((tolerances, settings))
}
