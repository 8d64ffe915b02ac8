//! What the pipeline returns: the plan (knots, splines, tracking) and its report.

use std::fmt;

use knotpath_cartesian::{ApproximationReport, Deviation, DeviationReport, Knot};
use knotpath_splines::{Continuity, EndState, Peak};
#[cfg(feature = "tracking")]
use knotpath_tracking::{JointReport, Tracking};

use super::{JointSpline, SplineChoice};

/// A planned trajectory: the knots, one spline per joint through them, and (with motors) its
/// tracking.
#[derive(Debug, Clone)]
pub struct PipelinePlan<J> {
    /// The knots the splines pass through (time, the path's pose, the joint vector).
    pub knots: Vec<Knot<J>>,
    /// The Cartesian stage's own report (segments, lines, polygon sides, deviations, the
    /// intervals it could not bring within the tolerances).
    pub approximation: ApproximationReport,
    /// One spline per joint, in joint order.
    pub splines: Vec<JointSpline>,
    /// The (start, end) state each spline was built with.
    pub end_states: Vec<(EndState, EndState)>,
    /// What each stage achieved.
    pub report: PipelineReport,
    /// The motors' tracking, if motors were given.
    #[cfg(feature = "tracking")]
    pub tracking: Option<Tracking>,
}

impl<J: AsRef<[f64]>> PipelinePlan<J> {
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
    /// Constant-curvature segments of the path.
    pub segments: usize,
    /// Line segments of the polygon stage.
    pub lines: usize,
    /// Knots the splines pass through.
    pub knots: usize,
    /// Of them, added at interval middles because the spline method needs more than the
    /// Cartesian stage gave.
    pub added_knots: usize,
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
    /// The splines' deviation from the path (forward kinematics at equal times, densely
    /// sampled): measured, not guaranteed.
    pub spline_deviation: DeviationReport,
    /// Per joint.
    pub joints: Vec<JointSummary>,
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
            "{} segments, {} lines, {} knots ({} added), spline {:?}",
            self.segments, self.lines, self.knots, self.added_knots, self.spline
        )?;
        write!(f, "tolerance {:.3e} m", self.tolerance.position)?;
        if self.oriented {
            write!(f, ", {:.3e} rad", self.tolerance.orientation)?;
        }
        writeln!(f, "; intervals not met: {}", self.unmet)?;
        deviation(f, "knot midpoints", &self.midpoint_deviation)?;
        deviation(f, "joint-space lines", &self.line_deviation)?;
        deviation(f, "splines", &self.spline_deviation)?;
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
            #[cfg(feature = "tracking")]
            if let Some(motor) = &joint.motor {
                write!(f, "\n  motor: {motor}")?;
            }
            writeln!(f)?;
        }
        Ok(())
    }
}
