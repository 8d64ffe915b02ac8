//! The splines time-scaled (knotpath-timing): the geometry kept, the fastest timing within
//! each joint's velocity and acceleration limits, the arm's or, with motors, the motors'.

use std::fmt;

use knotpath_profiles::{Limits, Trajectory};
use knotpath_timing::{
    Excess, Retimed, Smoothing, SpeedLimit, TimeScaling, TimingOptions, time_optimal_with,
};
#[cfg(feature = "tracking")]
use knotpath_tracking::{StepperMotor, TrackingSettings};

use super::{JointSpline, PipelineError};

/// The share of a motor's limits the time scaling leaves unused: it times the splines to
/// (1 − 10⁻³) of each motor's top speed and acceleration at the joint, so that the dense
/// check's slack and the tracker's rounding never meet a limit.
pub const MOTOR_LIMIT_MARGIN: f64 = 1e-3;

/// The share of the arm's own velocity and acceleration limits the time scaling leaves
/// unused (10⁻⁴): the law meets its limits within a relative slack of 10⁻⁶ at the checked
/// instants, and samples taken elsewhere (an export at its own rate) must not pass the arm's.
pub const ARM_LIMIT_MARGIN: f64 = 1e-4;

/// Where a time scaling's limits came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LimitSource {
    /// The arm's velocity and acceleration limits (less [`ARM_LIMIT_MARGIN`]).
    Arm,
    /// The motors' (less [`MOTOR_LIMIT_MARGIN`]), where lower than the arm's.
    Motors,
}

/// The splines time-scaled: the law and the trajectory in time.
#[derive(Debug, Clone)]
pub struct TimedPath {
    /// The time law s(t), its grid and report.
    pub scaling: TimeScaling,
    /// One joint per spline, each its spline at the path's own time τ(t)
    /// ([`TimeScaling::path_time`]).
    pub trajectory: Trajectory<Retimed<JointSpline>>,
}

/// What the time scaling did, for the report.
#[derive(Debug, Clone, PartialEq)]
pub struct TimingSummary {
    /// Per joint, the limits it timed to.
    pub limits: Vec<Limits>,
    /// Per joint, where they came from.
    pub sources: Vec<LimitSource>,
    /// The path's own duration, s (its Cartesian time law's).
    pub path_duration: f64,
    /// The time-scaled duration, s.
    pub duration: f64,
    /// The time-optimal grid law's duration before any jerk smoothing, s.
    pub optimal_duration: f64,
    /// Grid points.
    pub grid_points: usize,
    /// Refinement rounds.
    pub rounds: usize,
    /// The largest value over limit at the checked instants.
    pub worst: Option<Excess>,
    /// Per joint, the peak |jerk| at the checked instants, rad/s³.
    pub peak_jerk: Vec<f64>,
    /// Per joint, the largest step of the acceleration, rad/s² (0 when smoothed).
    pub acceleration_steps: Vec<f64>,
    /// The smoothing, when a jerk limit was given.
    pub smoothing: Option<Smoothing>,
}

impl fmt::Display for TimingSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "time scaling: {} s, time-optimal (the path's own {} s; {} grid points, {} refinement rounds{})",
            self.duration,
            self.path_duration,
            self.grid_points,
            self.rounds,
            match self.smoothing {
                Some(s) => format!(
                    ", smoothed over {:.4e} s and stretched {:.6} for the jerk, {:.4e} s longer than the optimum",
                    s.window,
                    s.stretch,
                    self.duration - self.optimal_duration
                ),
                None => String::new(),
            }
        )?;
        if let Some(w) = &self.worst {
            writeln!(
                f,
                "timing: largest value over limit {:.9} ({}, at {:.4} s)",
                w.ratio, w.bound, w.time
            )?;
        }
        for (j, (l, source)) in self.limits.iter().zip(&self.sources).enumerate() {
            writeln!(
                f,
                "timing joint {}: limits {:.4e} rad/s, {:.4e} rad/s^2 ({}); peak jerk {:.4e} rad/s^3, acceleration steps <= {:.4e} rad/s^2",
                j + 1,
                l.velocity,
                l.acceleration,
                match source {
                    LimitSource::Arm => "arm",
                    LimitSource::Motors => "motor",
                },
                self.peak_jerk[j],
                self.acceleration_steps[j]
            )?;
        }
        Ok(())
    }
}

/// Each joint's velocity and acceleration limits for a time scaling: the arm's
/// (`velocity`, `acceleration`, one per joint or none) less [`ARM_LIMIT_MARGIN`], or the
/// motors' (`motors`, from [`motor_rate_limits`]) where lower; and where each came from.
///
/// # Errors
/// [`PipelineError::NoRateLimit`] for a joint with neither.
///
/// ```
/// use knotpath::pipeline::{ARM_LIMIT_MARGIN, LimitSource, timing_limits};
/// use knotpath::profiles::Limits;
/// let motor = [Limits { velocity: 5.0, acceleration: 0.2 }];
/// let (limits, sources) = timing_limits(&[1.0], &[2.0], 1, Some(&motor))?;
/// assert_eq!(limits[0].velocity, 1.0 - ARM_LIMIT_MARGIN);
/// assert_eq!(limits[0].acceleration, 0.2);
/// assert_eq!(sources, [LimitSource::Motors]);
/// # Ok::<(), knotpath::pipeline::PipelineError>(())
/// ```
pub fn timing_limits(
    velocity: &[f64],
    acceleration: &[f64],
    joints: usize,
    motors: Option<&[Limits]>,
) -> Result<(Vec<Limits>, Vec<LimitSource>), PipelineError> {
    let keep = 1.0 - ARM_LIMIT_MARGIN;
    let mut limits = Vec::with_capacity(joints);
    let mut sources = Vec::with_capacity(joints);
    for joint in 0..joints {
        let v = velocity.get(joint).map(|v| keep * v);
        let a = acceleration.get(joint).map(|a| keep * a);
        let (v, a, source) = match motors.and_then(|m| m.get(joint)) {
            Some(m) => (
                Some(v.map_or(m.velocity, |v| v.min(m.velocity))),
                Some(a.map_or(m.acceleration, |a| a.min(m.acceleration))),
                if v.is_none_or(|v| m.velocity < v) || a.is_none_or(|a| m.acceleration < a) {
                    LimitSource::Motors
                } else {
                    LimitSource::Arm
                },
            ),
            None => (v, a, LimitSource::Arm),
        };
        let (Some(velocity), Some(acceleration)) = (v, a) else {
            return Err(PipelineError::NoRateLimit { joint });
        };
        limits.push(Limits {
            velocity,
            acceleration,
        });
        sources.push(source);
    }
    Ok((limits, sources))
}

/// Each motor's joint speed and acceleration limits at the tracker's step period
/// ([`knotpath_tracking::joint_limits`]), less [`MOTOR_LIMIT_MARGIN`]: within them the tracker
/// follows a profile that starts at its own speed on the nearest step at every step time.
///
/// # Errors
/// The tracker's own, for no motor or a step period the motors cannot keep.
#[cfg(feature = "tracking")]
pub fn motor_rate_limits(
    motors: &[StepperMotor],
    settings: &TrackingSettings,
) -> Result<Vec<Limits>, knotpath_tracking::TrackingError> {
    let keep = 1.0 - MOTOR_LIMIT_MARGIN;
    Ok(knotpath_tracking::joint_limits(motors, settings)?
        .into_iter()
        .map(|l| Limits {
            velocity: keep * l.velocity,
            acceleration: keep * l.acceleration,
        })
        .collect())
}

/// The splines time-scaled within `limits`, their breakpoints on the grid (the quartics'
/// third derivative jumps there: the acceleration has a kink).
pub(crate) fn scale(
    splines: &Trajectory<JointSpline>,
    limits: &[Limits],
    speeds: &[SpeedLimit<'_>],
    options: &TimingOptions,
) -> Result<TimedPath, PipelineError> {
    let mut breakpoints: Vec<f64> = splines
        .iter()
        .flat_map(|s| s.times().iter().copied())
        .collect();
    breakpoints.sort_by(f64::total_cmp);
    breakpoints.dedup();
    let scaling = time_optimal_with(splines, limits, &breakpoints, speeds, options)?;
    let trajectory = scaling.apply(splines.clone())?;
    Ok(TimedPath {
        scaling,
        trajectory,
    })
}

impl TimingSummary {
    /// The summary of `scaling`, found within `limits` (from `sources`) for a path of
    /// `path_duration` s on its own clock.
    #[must_use]
    pub fn new(
        scaling: &TimeScaling,
        limits: Vec<Limits>,
        sources: Vec<LimitSource>,
        path_duration: f64,
    ) -> Self {
        let report = scaling.report();
        Self {
            limits,
            sources,
            path_duration,
            duration: report.duration,
            optimal_duration: report.optimal_duration,
            grid_points: report.grid.len(),
            rounds: report.rounds,
            worst: report.worst,
            peak_jerk: report.jerk.peak.clone(),
            acceleration_steps: report.jerk.acceleration_steps.clone(),
            smoothing: report.jerk.smoothing,
        }
    }
}
