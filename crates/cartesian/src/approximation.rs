//! The whole approximation: segments, line segments, knots, deviations.

use std::f64::consts::PI;

use knotpath_kinematics::Arm;

use crate::error::{CartesianError, increasing, interval};
use crate::knots::{DeviationReport, Knot, Problem, knot_joint, knot_times};
use crate::options::{KnotCheck, SegmentationTolerances, Settings, Tolerances};
use crate::path::CartesianPath;
use crate::polygon::{LineSegment, approximate_segment, min_polygon_sides};
use crate::segmentation::{PathSegment, segments};
use crate::target::TaskTarget;

/// The knot table and the report of one approximation.
#[derive(Debug, Clone, PartialEq)]
pub struct Approximation<J> {
    /// The knots, in time order: the first at t0, the last at tf.
    pub knots: Vec<Knot<J>>,
    /// What was found on the way.
    pub report: ApproximationReport,
}

impl<J: AsRef<[f64]>> Approximation<J> {
    /// The knot times, s.
    #[must_use]
    pub fn times(&self) -> Vec<f64> {
        knot_times(&self.knots)
    }

    /// One joint's angle at every knot, rad (the values a joint spline interpolates).
    /// Empty for a joint the arm does not have.
    #[must_use]
    pub fn joint(&self, joint: usize) -> Vec<f64> {
        knot_joint(&self.knots, joint)
    }
}

/// The report of an approximation.
#[derive(Debug, Clone, PartialEq)]
pub struct ApproximationReport {
    /// ε1, E and ε2 as used: given in [`Settings::segmentation`] or derived from the path
    /// (`None` from [`knots_on_lines`], which does not segment).
    pub segmentation: Option<SegmentationTolerances>,
    /// The path segments of nearly constant curvature (section 3.2).
    pub segments: Vec<PathSegment>,
    /// The line segments approximating them (section 3.3).
    pub lines: Vec<LineSegment>,
    /// N* of eq (17).
    pub sides: usize,
    /// θ* = π/N*, rad.
    pub target_angle: f64,
    /// Knots after the thesis's midpoint procedure (section 3.4).
    pub midpoint_knots: usize,
    /// Knots in the final table (more than `midpoint_knots` when the dense check refined).
    pub knots: usize,
    /// The largest joint-midpoint deviation over the final knot intervals: what the thesis
    /// checks.
    pub midpoint: DeviationReport,
    /// The largest deviation over the final knot intervals, sampled densely
    /// ([`Settings::dense_samples`] interior instants each): the true one, to the sampling.
    pub dense: DeviationReport,
    /// Knot intervals that still miss a bound after the bisection cap, (start, end) times.
    pub unmet: Vec<(f64, f64)>,
    /// Whether the arm controls orientation (otherwise orientation deviations are 0).
    pub orientation_controlled: bool,
    /// The check the knots were built to.
    pub check: KnotCheck,
}

impl ApproximationReport {
    /// Lines whose search hit [`Settings::max_line_iterations`].
    #[must_use]
    pub fn capped_lines(&self) -> usize {
        self.lines.iter().filter(|l| l.capped).count()
    }
}

/// Approximates `path` by knot points in the joint space of `arm`, holding `configuration`
/// along the path: the thesis's chapter 3 (segments of nearly constant curvature, line
/// segments by the corrected angle criterion, knots by the joint-space midpoint test), then,
/// with [`KnotCheck::Dense`], halving every interval whose densely sampled deviation exceeds a
/// bound.
///
/// The deviation at time t compares the forward kinematics of the joint-space line between
/// the knots around t with the path's pose at t: where the arm is at t against where the path
/// says it should be at t (a bound on the distance to the path's curve as well).
///
/// # Errors
/// Bad tolerances or settings; a path with an empty interval; a curvature or tangent the
/// algorithm needs that is undefined (naming its time); a knot the arm cannot reach or
/// reaches only singularly in the configuration held, naming its time; a joint that would
/// turn the long way round; more knots than the cap.
pub fn approximate<A, P>(
    arm: &A,
    configuration: A::Configuration,
    path: &P,
    tolerances: &Tolerances,
    settings: &Settings,
) -> Result<Approximation<A::Joints>, CartesianError>
where
    A: Arm,
    A::Target: TaskTarget,
    P: CartesianPath + ?Sized,
{
    check_inputs(path, tolerances, settings)?;
    let segmentation = settings.segmentation.resolve(path)?;
    let sides = min_polygon_sides(segmentation.polygon_area)?;
    let target_angle = PI / sides as f64;
    let segments = segments(path, segmentation.curvature, settings.divisor)?;
    let mut lines = Vec::new();
    for (index, s) in segments.iter().enumerate() {
        approximate_segment(
            path,
            (index, s.start, s.end),
            target_angle,
            segmentation.angle,
            f64::from(settings.divisor),
            (settings.max_line_iterations, settings.max_knots),
            &mut lines,
        )?;
    }

    let mut plan = knot_stage(
        arm,
        configuration,
        path,
        &line_ends(&lines),
        tolerances,
        settings,
    )?;
    plan.report.segmentation = Some(segmentation);
    plan.report.segments = segments;
    plan.report.lines = lines;
    plan.report.sides = sides;
    plan.report.target_angle = target_angle;
    Ok(plan)
}

/// The end times of the lines, after the path's start.
fn line_ends(lines: &[LineSegment]) -> Vec<f64> {
    lines.iter().map(|l| l.end).collect()
}

/// The knot stage of [`approximate`] alone (the thesis's section 3.4 and the dense check), on
/// line segments given by their end times `line_ends` (increasing, the last one the path's
/// end; the first line starts at the path's start). For callers with their own division of
/// the path. The report's segments and lines are empty, `sides` is 0 and `segmentation`
/// `None` ([`Settings::segmentation`] is not used).
///
/// # Errors
/// As [`approximate`], and line ends that are not increasing, not after the path's start or
/// do not end at the path's end.
pub fn knots_on_lines<A, P>(
    arm: &A,
    configuration: A::Configuration,
    path: &P,
    line_ends: &[f64],
    tolerances: &Tolerances,
    settings: &Settings,
) -> Result<Approximation<A::Joints>, CartesianError>
where
    A: Arm,
    A::Target: TaskTarget,
    P: CartesianPath + ?Sized,
{
    check_inputs(path, tolerances, settings)?;
    let (t0, tf) = (path.start_time(), path.end_time());
    increasing("line ends", line_ends)?;
    match (line_ends.first(), line_ends.last()) {
        (Some(&first), Some(&last)) if first > t0 && last == tf => {}
        (Some(&first), Some(_)) if first <= t0 => {
            return Err(CartesianError::OutOfRange {
                name: "first line end",
                requirement: "after the path's start time",
                value: first,
            });
        }
        (_, last) => {
            return Err(CartesianError::OutOfRange {
                name: "last line end",
                requirement: "equal to the path's end time",
                value: last.copied().unwrap_or(f64::NAN),
            });
        }
    }
    knot_stage(arm, configuration, path, line_ends, tolerances, settings)
}

/// The tolerances, the settings and the path's interval.
fn check_inputs<P: CartesianPath + ?Sized>(
    path: &P,
    tolerances: &Tolerances,
    settings: &Settings,
) -> Result<(), CartesianError> {
    tolerances.check()?;
    settings.check()?;
    interval("path", path.start_time(), path.end_time())
}

/// The knot stage on checked input: the thesis's procedure along each line, then the dense
/// measure (and, with [`KnotCheck::Dense`], the refinement).
fn knot_stage<A, P>(
    arm: &A,
    configuration: A::Configuration,
    path: &P,
    line_ends: &[f64],
    tolerances: &Tolerances,
    settings: &Settings,
) -> Result<Approximation<A::Joints>, CartesianError>
where
    A: Arm,
    A::Target: TaskTarget,
    P: CartesianPath + ?Sized,
{
    let problem = Problem {
        arm,
        configuration,
        path,
        position: tolerances.position,
        orientation: tolerances.orientation,
    };
    let mut unmet = Vec::new();
    let mut knots = vec![problem.knot(path.start_time(), None)?];
    for &end in line_ends {
        problem.thesis_knots(
            end,
            settings.search,
            settings.max_bisections,
            settings.max_knots,
            &mut knots,
            &mut unmet,
        )?;
    }
    let midpoint_knots = knots.len();
    let (knots, measured) = match settings.check {
        KnotCheck::Midpoint => {
            let measured = problem.measure(&knots, settings.dense_samples);
            (knots, measured)
        }
        KnotCheck::Dense => {
            unmet.clear();
            problem.refine(
                &knots,
                settings.dense_samples,
                settings.max_bisections,
                settings.max_knots,
                &mut unmet,
            )?
        }
    };
    Ok(Approximation {
        report: ApproximationReport {
            segmentation: None,
            segments: Vec::new(),
            lines: Vec::new(),
            sides: 0,
            target_angle: 0.0,
            midpoint_knots,
            knots: knots.len(),
            midpoint: measured.midpoint,
            dense: measured.dense,
            unmet,
            orientation_controlled: <A::Target as TaskTarget>::ORIENTED,
            check: settings.check,
        },
        knots,
    })
}
