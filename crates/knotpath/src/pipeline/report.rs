//! What the pipeline returns: the plan (knots, splines, tracking) and its report.

use std::fmt;

use knotpath_cartesian::{
    ApproximationReport, Deviation, DeviationReport, JointPeak, Knot, SingularityPass,
};
use knotpath_profiles::Trajectory;
use knotpath_splines::{Continuity, EndState, Peak, Stability};
#[cfg(feature = "tracking")]
use knotpath_tracking::{JointReport, Tracking};

use super::{JointSpline, OutputChecks, SplineChoice, TimedPath, TimingSummary};

/// A planned trajectory: the knots, one spline per joint through them, and (with motors) its
/// tracking.
#[derive(Debug, Clone)]
pub struct PlannedPath<J> {
    /// The knots the splines pass through (time, the path's pose, the joint vector).
    pub knots: Vec<Knot<J>>,
    /// The Cartesian stage's own report (segments, lines, polygon sides, deviations, the
    /// intervals it could not bring within the tolerances).
    pub approximation: ApproximationReport,
    /// One spline per joint, in joint order, on one clock: `splines[j]` is joint j's. On the
    /// path's own time law; with a time scaling, [`timed`](Self::timed) is what to send.
    pub splines: Trajectory<JointSpline>,
    /// The splines time-scaled, when [`Pipeline::time_scaling`](super::Pipeline::time_scaling)
    /// asked for it.
    pub timed: Option<TimedPath>,
    /// The (start, end) state each spline was built with.
    pub end_states: Vec<(EndState, EndState)>,
    /// What each stage achieved.
    pub report: PipelineReport,
    /// The motors' tracking, if motors were given.
    #[cfg(feature = "tracking")]
    pub tracking: Option<Tracking>,
}

impl<J: AsRef<[f64]>> PlannedPath<J> {
    /// The knot times, s.
    #[must_use]
    pub fn times(&self) -> Vec<f64> {
        self.knots.iter().map(|k| k.time).collect()
    }

    /// Joint `joint`'s value at every knot, rad.
    #[must_use]
    pub fn joint(&self, joint: usize) -> Vec<f64> {
        self.knots
            .iter()
            .map(|k| k.joints.as_ref()[joint])
            .collect()
    }
}

/// The report of a plan: one line per stage in its `Display`.
#[derive(Debug, Clone, PartialEq)]
pub struct PipelineReport {
    /// The spline method used.
    pub spline: SplineChoice,
    /// Whether the tolerances and limits were enforced or only measured.
    pub checks: OutputChecks,
    /// Constant-curvature segments of the path.
    pub segments: usize,
    /// Line segments of the polygon stage.
    pub lines: usize,
    /// Knots the splines pass through.
    pub knots: usize,
    /// Added at interval middles because the spline method needs more than the Cartesian
    /// stage gave.
    pub added_knots: usize,
    /// Knots the Cartesian stage gave, with those added for the method.
    pub cartesian_knots: usize,
    /// Whether the knots were placed anew, graded ([`GRADING_RATIO`](super::GRADING_RATIO):
    /// the quartic methods with enforced checks).
    pub graded: bool,
    /// Rounds of refinement for the splines' tolerance (0: the first fit held it, or the
    /// checks were not enforced).
    pub refinement_rounds: u32,
    /// The tolerances: position (m) and orientation (rad).
    pub tolerance: Deviation,
    /// Whether the arm controls orientation (otherwise orientation deviations are 0).
    pub oriented: bool,
    /// The joint-space lines' deviation at the knot intervals' midpoints (the thesis's test),
    /// over the Cartesian stage's knots (before any were added).
    pub midpoint_deviation: DeviationReport,
    /// The joint-space lines' deviation, densely sampled over the final knots (measured
    /// again when knots were added): within the tolerance unless `unmet` > 0.
    pub line_deviation: DeviationReport,
    /// Knot intervals the Cartesian stage could not bring within the tolerances.
    pub unmet: usize,
    /// The dense instants per knot interval of the splines' check.
    pub check_samples: usize,
    /// The splines' deviation from the path (forward kinematics at equal times) at every
    /// knot and `check_samples` instants of each knot interval.
    pub spline_deviation: DeviationReport,
    /// A bound on the splines' deviation between those samples (the sampled error vectors
    /// plus their curvature term): with enforced checks, within the tolerances.
    pub spline_bound: Deviation,
    /// For the quartic methods, the recursion's error growth over the final knots (both
    /// senses; the position sense is the flag); `None` for the reference.
    pub stability: Option<Stability>,
    /// The path's nearest approach to one of the arm's singularities, in the configuration
    /// held.
    pub nearest_singularity: Option<SingularityPass>,
    /// Instants at which the path's own joint motion was sampled (and the splines'
    /// acceleration beside it): [`PATH_MOTION_SAMPLES`](super::PATH_MOTION_SAMPLES) per knot
    /// interval and the knots.
    pub path_samples: usize,
    /// Per joint.
    pub joints: Vec<JointSummary>,
    /// The time scaling, when there was one.
    pub timing: Option<TimingSummary>,
}

/// One joint's part of the report.
#[derive(Debug, Clone, PartialEq)]
pub struct JointSummary {
    /// The state its spline starts in.
    pub start: EndState,
    /// The state its spline ends in.
    pub end: EndState,
    /// The largest jumps at the breakpoints (q, q′, q″, q‴).
    pub continuity: Continuity,
    /// Peak velocity, rad/s, exact.
    pub peak_velocity: Peak,
    /// Peak acceleration, rad/s², exact.
    pub peak_acceleration: Peak,
    /// The spline's largest |q̈| at the path motion's instants, rad/s².
    pub sampled_peak_acceleration: JointPeak,
    /// The path's own largest |q̇| at the same instants (its inverse kinematics
    /// differentiated), rad/s.
    pub path_peak_velocity: JointPeak,
    /// The path's own largest |q̈| at the same instants, rad/s².
    pub path_peak_acceleration: JointPeak,
    /// The spline's largest |q̈| over the path's, at the same instants: how much the spline
    /// adds to the acceleration the path itself needs (1 for a spline that follows the path's
    /// own joint motion).
    pub acceleration_ratio: f64,
    /// The arm's velocity limit for this joint, rad/s (infinite: none).
    pub velocity_limit: f64,
    /// The arm's acceleration limit for this joint, rad/s² (infinite: none).
    pub acceleration_limit: f64,
    /// The thesis's tracking error ∫ (Q − L)² dt against the chords, rad² s.
    pub spline_error: f64,
    /// The motor's tracking report, if motors were given.
    #[cfg(feature = "tracking")]
    pub motor: Option<JointReport>,
}

impl fmt::Display for PipelineReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let deviation = |f: &mut fmt::Formatter<'_>, name: &str, d: &DeviationReport| {
            write!(
                f,
                "{name}: {:.3e} m at {:.4} s",
                d.position, d.position_time
            )?;
            if self.oriented {
                write!(
                    f,
                    ", {:.3e} rad at {:.4} s",
                    d.orientation, d.orientation_time
                )?;
            }
            writeln!(f, " ({} samples)", d.samples)
        };
        writeln!(
            f,
            "{} segments, {} lines, {} knots ({} added), spline {:?}, checks {:?}",
            self.segments, self.lines, self.knots, self.added_knots, self.spline, self.checks
        )?;
        if self.knots != self.cartesian_knots || self.graded {
            writeln!(
                f,
                "knots for the splines: {} from the Cartesian stage's {}{}, {} refinement rounds",
                self.knots,
                self.cartesian_knots,
                if self.graded {
                    format!(", graded (ratio <= {})", super::GRADING_RATIO)
                } else {
                    String::new()
                },
                self.refinement_rounds
            )?;
        }
        write!(f, "tolerance {:.3e} m", self.tolerance.position)?;
        if self.oriented {
            write!(f, ", {:.3e} rad", self.tolerance.orientation)?;
        }
        writeln!(f, "; intervals not met: {}", self.unmet)?;
        deviation(f, "knot midpoints", &self.midpoint_deviation)?;
        deviation(f, "joint-space lines", &self.line_deviation)?;
        deviation(f, "splines", &self.spline_deviation)?;
        write!(
            f,
            "splines between the samples: <= {:.3e} m",
            self.spline_bound.position
        )?;
        if self.oriented {
            write!(f, ", <= {:.3e} rad", self.spline_bound.orientation)?;
        }
        writeln!(f, " ({} instants per knot interval)", self.check_samples)?;
        if let Some(s) = &self.stability {
            writeln!(
                f,
                "quartic recursion: largest interval ratio {:.4} at piece {}; position growth {:.4} per knot (threshold ratio {:.4}), amplification {:.3e}{}; velocity growth {:.4} (threshold {:.4}), amplification {:.3e}",
                s.max_ratio,
                s.max_ratio_piece,
                s.position.factor,
                s.position.threshold,
                s.position.amplification,
                if s.flagged() { " FLAGGED" } else { "" },
                s.velocity.factor,
                s.velocity.threshold,
                s.velocity.amplification
            )?;
        }
        if let Some(s) = &self.nearest_singularity {
            write!(
                f,
                "nearest singularity: {} at {:.4} s, margin {:.3e} ({} path samples)",
                s.singularity.name(),
                s.time,
                s.margin,
                self.path_samples
            )?;
            if s.margin < knotpath_cartesian::SINGULARITY_NOTE_MARGIN {
                // Rates there are about 1/margin times those of the motion far from it.
                write!(
                    f,
                    "; NEAR: the joint rates there are about {:.0} times those far from it (the path's peaks below)",
                    1.0 / s.margin
                )?;
            }
            writeln!(f)?;
        }
        for (j, joint) in self.joints.iter().enumerate() {
            write!(
                f,
                "joint {}: |q'| {:.4e} rad/s at {:.4} s, |q''| {:.4e} rad/s^2 at {:.4} s; jumps q {:.1e}, q' {:.1e}, q'' {:.1e}, q''' {:.3e}; error {:.4e} rad^2 s",
                j + 1,
                joint.peak_velocity.value.abs(),
                joint.peak_velocity.time,
                joint.peak_acceleration.value.abs(),
                joint.peak_acceleration.time,
                joint.continuity.position.value.abs(),
                joint.continuity.velocity.value.abs(),
                joint.continuity.acceleration.value.abs(),
                joint.continuity.jerk.value.abs(),
                joint.spline_error
            )?;
            write!(
                f,
                "\n  path: |q'| {:.4e} rad/s, |q''| {:.4e} rad/s^2 at {:.4} s; spline |q''| {:.4e} at the same instants, ratio {:.3}",
                joint.path_peak_velocity.value.abs(),
                joint.path_peak_acceleration.value.abs(),
                joint.path_peak_acceleration.time,
                joint.sampled_peak_acceleration.value.abs(),
                joint.acceleration_ratio
            )?;
            if joint.velocity_limit.is_finite() || joint.acceleration_limit.is_finite() {
                write!(
                    f,
                    "; limits {:.4e} rad/s, {:.4e} rad/s^2",
                    joint.velocity_limit, joint.acceleration_limit
                )?;
            }
            #[cfg(feature = "tracking")]
            if let Some(motor) = &joint.motor {
                write!(f, "\n  motor: {motor}")?;
            }
            writeln!(f)?;
        }
        if let Some(timing) = &self.timing {
            write!(f, "{timing}")?;
        }
        Ok(())
    }
}
