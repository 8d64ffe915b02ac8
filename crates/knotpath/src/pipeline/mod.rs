//! The thesis's pipeline as one call: a Cartesian path and an arm → knot points within the
//! tolerances (knotpath-cartesian) → one spline per joint through them (knotpath-splines) →
//! optionally, the splines tracked by stepper motors (knotpath-tracking, with the `tracking`
//! feature) → one [`PlannedPath`] with its [`PipelineReport`].
//!
//! The report says what each stage achieved, measured rather than assumed: the knots'
//! deviation bounds (at the midpoints and densely along the joint-space lines between the
//! knots, which the Cartesian stage guarantees), the deviation of the **splines** from the
//! path (the forward kinematics of the splines against the path at equal times, densely; the
//! splines pass through the knots but bulge between them, so this one is measured, not
//! guaranteed), each joint's continuity at the breakpoints, its exact peak velocity and
//! acceleration, its deviation from the chords between the knots (the thesis's tracking
//! error), and each motor's tracking report.
//!
//! ```
//! use knotpath::cartesian::{GraphCurve, Tolerances, affine};
//! use knotpath::kinematics::{Elbow, Planar2R};
//! use knotpath::pipeline::{Pipeline, SplineChoice};
//! use knotpath::profiles::Polynomial;
//! use nalgebra::UnitQuaternion;
//!
//! // The slides' Example 363: a 2R tip along a line, rest to rest in 10 s.
//! let x = Polynomial::rest_to_rest_cubic(0.0, 10.0, 0.41122, -0.028188)?;
//! let path = GraphCurve::planar(x, affine(-0.25988, 0.3705), UnitQuaternion::identity())?;
//! let arm = Planar2R::new(0.25, 0.25)?;
//! // 0.5 mm; the segmentation's knobs are derived from the path (Settings::default()).
//! let tolerances = Tolerances::new(5e-4, 1.0);
//! let plan = Pipeline::new(&arm, Elbow::Down, &path, tolerances)
//!     .spline(SplineChoice::Reference)
//!     .plan()?;
//! assert!(plan.report.line_deviation.position <= 5e-4);
//! assert!(plan.report.joints.iter().all(|j| j.continuity.acceleration.value.abs() < 1e-9));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod ends;
mod error;
mod grading;
mod limits;
mod many;
mod report;
mod spline;
mod timing;

pub use ends::{
    END_STATE_AGREEMENT, END_STATE_CONDITION, END_STATE_MAX_SPAN, END_STATE_STEP, EndStateFailure,
    EndStates, PathEnd,
};
pub use error::{PipelineError, Quantity, RefinementLimit};
pub use grading::GRADING_RATIO;
pub use limits::LIMIT_SLACK;
pub use many::plan_many;
pub use report::{JointSummary, PipelineReport, PlannedPath};
pub use spline::{JointCursor, JointSpline, SplineChoice};
#[cfg(feature = "tracking")]
pub use timing::motor_rate_limits;
pub use timing::{
    ARM_LIMIT_MARGIN, LimitSource, MOTOR_LIMIT_MARGIN, TimedPath, TimingSummary, timing_limits,
};

use knotpath_cartesian::{
    CartesianError, CartesianPath, Deviation, JointPeak, Knot, Settings, SingularityPass,
    TaskTarget, Tolerances, TrajectoryCheck, approximate, check_trajectory, dense_deviation,
    knot_at, knot_joint, knot_times, path_joint_motion_with,
};
use knotpath_kinematics::Arm;
use knotpath_profiles::{Profile, Trajectory};
use knotpath_splines::Peak;
use knotpath_timing::TimingOptions;
#[cfg(feature = "tracking")]
use knotpath_tracking::{StepperMotor, TrackingSettings, track};

/// The dense instants per knot interval at which the splines' deviation from the path is
/// measured, by default.
pub const SPLINE_CHECK_SAMPLES: usize = 64;

/// The fewest dense instants per knot interval with [`OutputChecks::Enforce`]: the bound
/// between the samples assumes the error is smooth on their spacing.
pub const MIN_ENFORCED_CHECK_SAMPLES: usize = 16;

/// The interior instants per knot interval at which the path's own joint motion (its inverse
/// kinematics differentiated) is compared with the splines' (at most the check's own): its
/// acceleration varies on the scale of the knot spacing, so 16 instants per interval see
/// its peak to within (π/17)²/2 ≈ 2 % of its curvature term, at a quarter of the cost of 64.
pub const PATH_MOTION_SAMPLES: usize = 16;

/// The most dense instants per knot interval for the splines' deviation.
pub const MAX_SPLINE_CHECK_SAMPLES: usize = 100_000;

/// Whether the plan must hold what it promises or only report it.
///
/// With the `serde` feature: `"enforce"`, `"report"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "kebab-case")
)]
pub enum OutputChecks {
    /// What is handed to the robot holds the request (the default):
    /// - the **splines** stay within the position and orientation tolerances along the whole
    ///   path (their densely measured deviation, with its bound between the samples):
    ///   where a knot interval exceeds, knots are added on the path and the splines fitted
    ///   again, until none does, or [`PipelineError::ToleranceNotMet`] says where and by how
    ///   much;
    /// - for the quartic methods the knots are graded ([`GRADING_RATIO`]), so that their
    ///   recursion never amplifies an error's effect on the position;
    /// - the path keeps [`NEAR_SINGULARITY`](knotpath_cartesian::NEAR_SINGULARITY) away from the arm's singularities
    ///   ([`PipelineError::NearSingularity`]), and each joint's spline stays inside its
    ///   position range and its velocity and acceleration limits
    ///   ([`PipelineError::LimitExceeded`]).
    #[default]
    Enforce,
    /// Everything is measured and reported, nothing is enforced: the knots are the Cartesian
    /// stage's, and the splines are fitted once. The thesis's results are reproduced this way.
    Report,
}

/// A planning request: what to plan and how; [`plan`](Self::plan) runs it.
///
/// Built with [`new`](Self::new) and refined by its setters, each of which returns the
/// request: the spline method (default the least-jerk reference), the end states (default the
/// path's own motion), the output checks (default enforced), the Cartesian stage's settings,
/// the dense check of the splines and, with the `tracking` feature, the motors.
#[derive(Debug, Clone)]
pub struct Pipeline<'a, A: Arm, P: ?Sized> {
    arm: &'a A,
    configuration: A::Configuration,
    path: &'a P,
    tolerances: Tolerances,
    settings: Settings,
    spline: SplineChoice,
    end_states: EndStates,
    checks: OutputChecks,
    check_samples: usize,
    timing: Option<TimingOptions>,
    tool_speed: Option<f64>,
    #[cfg(feature = "tracking")]
    motors: Option<(Vec<StepperMotor>, TrackingSettings)>,
}

/// The splines through one knot table and their check.
struct Fitted {
    splines: Vec<JointSpline>,
    check: TrajectoryCheck,
}

impl<'a, A, P> Pipeline<'a, A, P>
where
    A: Arm,
    A::Target: TaskTarget,
    P: CartesianPath + ?Sized,
{
    /// A request to follow `path` with `arm` in `configuration` within `tolerances`.
    #[must_use]
    pub fn new(
        arm: &'a A,
        configuration: A::Configuration,
        path: &'a P,
        tolerances: Tolerances,
    ) -> Self {
        Self {
            arm,
            configuration,
            path,
            tolerances,
            settings: Settings::default(),
            spline: SplineChoice::default(),
            end_states: EndStates::default(),
            checks: OutputChecks::default(),
            check_samples: SPLINE_CHECK_SAMPLES,
            timing: None,
            tool_speed: None,
            #[cfg(feature = "tracking")]
            motors: None,
        }
    }

    /// The Cartesian stage's settings (the segmentation's ε1, E and ε2, derived from the path
    /// unless given; knot search, dense check, caps; `max_knots` and `max_bisections` also cap
    /// the refinement for the splines' tolerance).
    #[must_use]
    pub fn settings(mut self, settings: Settings) -> Self {
        self.settings = settings;
        self
    }

    /// How each joint's knots are joined.
    #[must_use]
    pub fn spline(mut self, choice: SplineChoice) -> Self {
        self.spline = choice;
        self
    }

    /// The joints' states at the ends of the path.
    #[must_use]
    pub fn end_states(mut self, end_states: EndStates) -> Self {
        self.end_states = end_states;
        self
    }

    /// Whether the tolerances and limits are enforced on the splines (the default) or only
    /// reported.
    #[must_use]
    pub fn checks(mut self, checks: OutputChecks) -> Self {
        self.checks = checks;
        self
    }

    /// The dense instants per knot interval at which the splines are checked against the
    /// path (default [`SPLINE_CHECK_SAMPLES`]; at least [`MIN_ENFORCED_CHECK_SAMPLES`] when
    /// the checks are enforced).
    #[must_use]
    pub fn check_samples(mut self, samples: usize) -> Self {
        self.check_samples = samples;
        self
    }

    /// Time-scale the splines: keep their geometry and give them the time-optimal timing
    /// (knotpath-timing's TOPP-RA) within each joint's velocity and acceleration limits, the
    /// arm's or, with [`motors`](Self::motors), the motors' (less [`MOTOR_LIMIT_MARGIN`])
    /// where lower. The tolerances still hold: the time-scaled trajectory is each spline at
    /// the path's own time τ(t), and the splines' deviation is measured at equal path times.
    /// The splines themselves are then not held to the rate limits (their own timing is
    /// replaced); their position limits are.
    #[must_use]
    pub fn time_scaling(mut self, options: TimingOptions) -> Self {
        self.timing = Some(options);
        self
    }

    /// With [`time_scaling`](Self::time_scaling), also keep the tool's speed within `limit`,
    /// m/s: the speed of the splines' tool (their forward kinematics, by a central difference
    /// of 10⁻⁶ of the span in the path's own time), times the pace dτ/dt.
    #[must_use]
    pub fn tool_speed_limit(mut self, limit: f64) -> Self {
        self.tool_speed = Some(limit);
        self
    }

    /// Track the splines with one motor per joint (in joint order).
    #[cfg(feature = "tracking")]
    #[must_use]
    pub fn motors(mut self, motors: &[StepperMotor], settings: TrackingSettings) -> Self {
        self.motors = Some((motors.to_vec(), settings));
        self
    }

    /// Runs the pipeline.
    ///
    /// 1. The Cartesian stage ([`approximate`]): knots within the tolerances along the
    ///    joint-space lines. If it gives fewer knots than the spline method needs, knots are
    ///    added at the middles of the longest intervals (the path's own poses, within
    ///    `Settings::max_knots`).
    /// 2. The end states ([`EndStates`]).
    /// 3. A spline per joint through the knots, and their deviation from the path, densely
    ///    (`check_samples` instants per knot interval, with a bound between them).
    /// 4. With [`OutputChecks::Enforce`]: for the quartic methods the knots are first placed
    ///    anew, graded ([`GRADING_RATIO`]); then, while a knot interval's bound exceeds a
    ///    tolerance, the knots there are refined (halved, or for the quartic methods graded
    ///    anew around the halved ones) and the splines fitted again, at most
    ///    `Settings::max_bisections` rounds and `Settings::max_knots` knots.
    /// 5. The path's own joint motion at [`PATH_MOTION_SAMPLES`] instants per knot interval
    ///    (its inverse kinematics differentiated), the splines' acceleration at the same
    ///    instants, and the path's nearest singularity; each joint's continuity, peaks,
    ///    tracking error; with [`OutputChecks::Enforce`], the singularity margin and every
    ///    joint's limits are checked.
    /// 6. With motors: [`track`].
    ///
    /// # Errors
    /// [`PipelineError`]: the stage that failed, with its own error; with
    /// [`OutputChecks::Enforce`] also a tolerance that cannot be met within the caps, a path
    /// through or near a singularity, or a spline beyond a joint's limits.
    pub fn plan(&self) -> Result<PlannedPath<A::Joints>, PipelineError> {
        let least = match self.checks {
            OutputChecks::Enforce => MIN_ENFORCED_CHECK_SAMPLES,
            OutputChecks::Report => 1,
        };
        if self.check_samples < least || self.check_samples > MAX_SPLINE_CHECK_SAMPLES {
            return Err(PipelineError::OutOfRange {
                name: "spline check samples",
                requirement: match self.checks {
                    OutputChecks::Enforce => {
                        "from MIN_ENFORCED_CHECK_SAMPLES (16) to MAX_SPLINE_CHECK_SAMPLES (100000) with enforced checks"
                    }
                    OutputChecks::Report => "from 1 to MAX_SPLINE_CHECK_SAMPLES (100000)",
                },
                value: self.check_samples,
            });
        }
        let approximation = approximate(
            self.arm,
            self.configuration,
            self.path,
            &self.tolerances,
            &self.settings,
        )?;
        let mut knots = approximation.knots;
        let added_knots = self.add_knots(&mut knots)?;
        let cartesian_knots = knots.len();
        let joints = A::Joints::default().as_ref().len();
        let end_states =
            self.end_states
                .resolve(self.arm, self.configuration, self.path, &knots, joints)?;

        let enforce = self.checks == OutputChecks::Enforce;
        let graded = enforce && self.spline.is_quartic();
        if graded {
            let demand: Vec<f64> = knots.windows(2).map(|w| w[1].time - w[0].time).collect();
            knots = self.regrade(&knots, &demand)?;
        }
        let mut rounds = 0;
        let fitted = loop {
            let fitted = self.fit(&knots, &end_states)?;
            if !enforce {
                break fitted;
            }
            let failing: Vec<usize> = fitted
                .check
                .intervals
                .iter()
                .enumerate()
                .filter(|(_, i)| !self.within(i.bound))
                .map(|(k, _)| k)
                .collect();
            if failing.is_empty() {
                break fitted;
            }
            let refined = if rounds == self.settings.max_bisections {
                None
            } else {
                self.refine(&knots, &failing)?
            };
            match refined {
                Some(next) => knots = next,
                None => {
                    let limit = if rounds == self.settings.max_bisections {
                        RefinementLimit::Rounds {
                            max: self.settings.max_bisections,
                        }
                    } else {
                        RefinementLimit::Knots {
                            max: self.settings.max_knots,
                        }
                    };
                    return Err(self.tolerance_not_met(&fitted.check, knots.len(), limit));
                }
            }
            rounds += 1;
        };
        let Fitted { splines, check } = fitted;
        let times = knot_times(&knots);

        // The path's own joint motion at the check's instants, beside the splines'.
        let mut sampled_acceleration = vec![JointPeak::default(); joints];
        let mut cursors: Vec<JointCursor<'_>> = splines.iter().map(JointSpline::cursor).collect();
        let motion = path_joint_motion_with(
            self.arm,
            self.configuration,
            self.path,
            &times,
            self.check_samples.min(PATH_MOTION_SAMPLES),
            |state| {
                for (peak, cursor) in sampled_acceleration.iter_mut().zip(&mut cursors) {
                    let a = cursor.state(state.time).acceleration;
                    if a.abs() > peak.value.abs() || (a.is_nan() && !peak.value.is_nan()) {
                        *peak = JointPeak {
                            value: a,
                            time: state.time,
                        };
                    }
                }
            },
        )?;
        drop(cursors);
        // Each joint's exact peak velocity and acceleration, for the limits and the report.
        let peaks: Vec<[Peak; 2]> = splines.iter().map(|s| [s.peak(1), s.peak(2)]).collect();
        let nearest_singularity = motion.nearest_singularity();
        if enforce {
            if let Some(pass) = nearest_singularity.filter(SingularityPass::is_near) {
                return Err(PipelineError::NearSingularity {
                    pass,
                    rates: motion.velocity.clone(),
                });
            }
            if let Some(jump) = motion.jump {
                return Err(jump.error().into());
            }
            limits::check(self.arm, &splines, &peaks, &motion, self.timing.is_none())?;
        }

        let splines = Trajectory::new(splines).map_err(|_| PipelineError::NoJoints)?;
        let timed = match &self.timing {
            Some(options) => {
                #[cfg(feature = "tracking")]
                let motors = self
                    .motors
                    .as_ref()
                    .map(|(m, settings)| motor_rate_limits(m, settings))
                    .transpose()?;
                #[cfg(not(feature = "tracking"))]
                let motors: Option<Vec<knotpath_profiles::Limits>> = None;
                let (limits, sources) = timing_limits(
                    self.arm.velocity_limits(),
                    self.arm.acceleration_limits(),
                    joints,
                    motors.as_deref(),
                )?;
                let (start, end) = (splines.start_time(), splines.end_time());
                let h = 1e-6 * (end - start);
                let tool = |t: f64| {
                    let mut q = A::Joints::default();
                    for (x, s) in q.as_mut().iter_mut().zip(splines.iter()) {
                        *x = s.position(t);
                    }
                    self.arm.tool_pose(&q).translation.vector
                };
                let rate = |tau: f64| {
                    let (a, b) = ((tau - h).max(start), (tau + h).min(end));
                    ((tool(b) - tool(a)) / (b - a)).norm()
                };
                let tool = self
                    .tool_speed
                    .map(|limit| knotpath_timing::SpeedLimit { limit, rate: &rate });
                let timed = timing::scale(&splines, &limits, tool.as_slice(), options)?;
                let summary =
                    TimingSummary::new(&timed.scaling, limits, sources, splines.duration());
                Some((timed, summary))
            }
            None => None,
        };

        #[cfg(feature = "tracking")]
        let tracking = match (&self.motors, &timed) {
            (Some((motors, settings)), Some((timed, _))) => {
                Some(track(timed.trajectory.joints(), motors, settings)?)
            }
            (Some((motors, settings)), None) => Some(track(splines.joints(), motors, settings)?),
            (None, _) => None,
        };

        let summaries = splines
            .iter()
            .zip(&end_states)
            .enumerate()
            .map(|(j, (s, &(start, end)))| {
                let path_acceleration = motion.acceleration[j];
                JointSummary {
                    start,
                    end,
                    continuity: s.continuity(),
                    peak_velocity: peaks[j][0],
                    peak_acceleration: peaks[j][1],
                    sampled_peak_acceleration: sampled_acceleration[j],
                    path_peak_velocity: motion.velocity[j],
                    path_peak_acceleration: path_acceleration,
                    acceleration_ratio: sampled_acceleration[j].value.abs()
                        / path_acceleration.value.abs(),
                    velocity_limit: limit_of(self.arm.velocity_limits(), j),
                    acceleration_limit: limit_of(self.arm.acceleration_limits(), j),
                    spline_error: s.chord_deviation().total,
                    #[cfg(feature = "tracking")]
                    motor: tracking.as_ref().map(|t| t.joints[j].report),
                }
            })
            .collect();

        let mut cartesian = approximation.report;
        if added_knots > 0 || knots.len() != cartesian_knots || graded {
            cartesian.dense =
                dense_deviation(self.arm, self.path, &knots, self.settings.dense_samples)?;
        }
        let report = PipelineReport {
            spline: self.spline,
            checks: self.checks,
            segments: cartesian.segments.len(),
            lines: cartesian.lines.len(),
            knots: knots.len(),
            added_knots,
            cartesian_knots,
            graded,
            refinement_rounds: rounds,
            tolerance: Deviation {
                position: self.tolerances.position,
                orientation: self.tolerances.orientation,
            },
            oriented: cartesian.orientation_controlled,
            midpoint_deviation: cartesian.midpoint,
            line_deviation: cartesian.dense,
            unmet: cartesian.unmet.len(),
            check_samples: self.check_samples,
            spline_deviation: check.report,
            spline_bound: check.bound,
            stability: splines.joints().first().and_then(JointSpline::stability),
            nearest_singularity,
            path_samples: motion.samples,
            joints: summaries,
            timing: timed.as_ref().map(|(_, summary)| summary.clone()),
        };
        Ok(PlannedPath {
            knots,
            approximation: cartesian,
            splines,
            timed: timed.map(|(timed, _)| timed),
            end_states,
            report,
            #[cfg(feature = "tracking")]
            tracking,
        })
    }

    /// Whether a deviation is within the tolerances (the orientation only for arms that
    /// control it).
    fn within(&self, d: Deviation) -> bool {
        d.position <= self.tolerances.position
            && (!<A::Target as TaskTarget>::ORIENTED
                || d.orientation <= self.tolerances.orientation)
    }

    /// One spline per joint through `knots`, and their dense check against the path.
    fn fit(
        &self,
        knots: &[Knot<A::Joints>],
        end_states: &[(knotpath_splines::EndState, knotpath_splines::EndState)],
    ) -> Result<Fitted, PipelineError> {
        let times = knot_times(knots);
        let splines = end_states
            .iter()
            .enumerate()
            .map(|(j, &(start, end))| {
                self.spline
                    .fit(&times, &knot_joint(knots, j), start, end)
                    .map_err(|source| PipelineError::Spline { joint: j, source })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let mut cursors: Vec<JointCursor<'_>> = splines.iter().map(JointSpline::cursor).collect();
        let check = check_trajectory(self.arm, self.path, &times, self.check_samples, |t, q| {
            for (q, s) in q.as_mut().iter_mut().zip(&mut cursors) {
                *q = s.position(t);
            }
        })?;
        drop(cursors);
        Ok(Fitted { splines, check })
    }

    /// The next table for the intervals `failing`: each halved (the reference, by inserting
    /// its midpoint; the quartic methods, by grading anew around the halved requests).
    /// `None` when it would pass `Settings::max_knots`.
    fn refine(
        &self,
        knots: &[Knot<A::Joints>],
        failing: &[usize],
    ) -> Result<Option<Vec<Knot<A::Joints>>>, PipelineError> {
        if self.spline.is_quartic() {
            let mut demand: Vec<f64> = knots.windows(2).map(|w| w[1].time - w[0].time).collect();
            for &k in failing {
                demand[k] *= 0.5;
            }
            let times: Vec<f64> = knots.iter().map(|k| k.time).collect();
            let next = grading::graded_times(&times, &demand, GRADING_RATIO, 2);
            if next.len() > self.settings.max_knots {
                return Ok(None);
            }
            return self.knots_at(knots, &next).map(Some);
        }
        if knots.len() + failing.len() > self.settings.max_knots {
            return Ok(None);
        }
        let mut next = Vec::with_capacity(knots.len() + failing.len());
        let mut failing = failing.iter().peekable();
        for (k, knot) in knots.iter().enumerate() {
            next.push(*knot);
            if failing.next_if(|&&f| f == k).is_some() {
                let right = &knots[k + 1];
                let t = 0.5 * (knot.time + right.time);
                if t > knot.time && t < right.time {
                    let middle = knot_at(
                        self.arm,
                        self.configuration,
                        self.path,
                        t,
                        Some(&knot.joints),
                    )?;
                    next.push(middle);
                }
            }
        }
        Ok(Some(next))
    }

    /// Knots placed anew, graded, for the requested sizes `demand` per interval of `knots`.
    fn regrade(
        &self,
        knots: &[Knot<A::Joints>],
        demand: &[f64],
    ) -> Result<Vec<Knot<A::Joints>>, PipelineError> {
        let times: Vec<f64> = knots.iter().map(|k| k.time).collect();
        let next =
            grading::graded_times(&times, demand, GRADING_RATIO, self.spline.min_knots() - 1);
        if next.len() > self.settings.max_knots {
            return Err(CartesianError::TooManyKnots {
                max: self.settings.max_knots,
            }
            .into());
        }
        self.knots_at(knots, &next)
    }

    /// The knots at `times` (from the first to the last of `knots`, which are kept as they
    /// are), each next to the one before; a joint turning by more than half a turn between
    /// two is an error.
    fn knots_at(
        &self,
        knots: &[Knot<A::Joints>],
        times: &[f64],
    ) -> Result<Vec<Knot<A::Joints>>, PipelineError> {
        let (first, last) = (knots[0], knots[knots.len() - 1]);
        let mut out = Vec::with_capacity(times.len());
        out.push(first);
        for &t in &times[1..times.len() - 1] {
            let near = out[out.len() - 1].joints;
            out.push(knot_at(
                self.arm,
                self.configuration,
                self.path,
                t,
                Some(&near),
            )?);
        }
        out.push(last);
        for w in out.windows(2) {
            for (joint, (&from, &to)) in w[0]
                .joints
                .as_ref()
                .iter()
                .zip(w[1].joints.as_ref())
                .enumerate()
            {
                if (to - from).abs() > std::f64::consts::PI {
                    return Err(CartesianError::JointJump {
                        joint,
                        from,
                        to,
                        start: w[0].time,
                        end: w[1].time,
                    }
                    .into());
                }
            }
        }
        Ok(out)
    }

    /// The error for a tolerance the refinement could not meet: the interval whose bound
    /// exceeds its tolerance by the largest factor.
    fn tolerance_not_met(
        &self,
        check: &TrajectoryCheck,
        knots: usize,
        limit: RefinementLimit,
    ) -> PipelineError {
        let oriented = <A::Target as TaskTarget>::ORIENTED;
        let excess = |d: Deviation| {
            let p = d.position / self.tolerances.position;
            let o = if oriented {
                d.orientation / self.tolerances.orientation
            } else {
                0.0
            };
            (p.max(o), p >= o)
        };
        let worst = check
            .intervals
            .iter()
            .max_by(|a, b| excess(a.bound).0.total_cmp(&excess(b.bound).0));
        let (time, deviation) = worst.map_or((self.path.start_time(), Deviation::default()), |i| {
            let by_position = excess(i.bound).1;
            (
                if by_position {
                    i.position_time
                } else {
                    i.orientation_time
                },
                i.bound,
            )
        });
        PipelineError::ToleranceNotMet {
            time,
            deviation,
            tolerance: Deviation {
                position: self.tolerances.position,
                orientation: self.tolerances.orientation,
            },
            oriented,
            knots,
            limit,
        }
    }

    /// Adds knots at the middles of the longest intervals until the spline method has
    /// enough; returns how many.
    fn add_knots(&self, knots: &mut Vec<Knot<A::Joints>>) -> Result<usize, PipelineError> {
        let mut added = 0;
        while knots.len() < self.spline.min_knots() {
            if knots.len() >= self.settings.max_knots {
                return Err(CartesianError::TooManyKnots {
                    max: self.settings.max_knots,
                }
                .into());
            }
            let i = (1..knots.len())
                .max_by(|&a, &b| {
                    let h = |i: usize| knots[i].time - knots[i - 1].time;
                    h(a).total_cmp(&h(b))
                })
                .unwrap_or(1);
            let (left, right) = (&knots[i - 1], &knots[i]);
            let t = 0.5 * (left.time + right.time);
            let knot = knot_at(
                self.arm,
                self.configuration,
                self.path,
                t,
                Some(&left.joints),
            )?;
            knots.insert(i, knot);
            added += 1;
        }
        Ok(added)
    }
}

/// Limit `joint` of a list of limits, infinite where the list has none.
fn limit_of(limits: &[f64], joint: usize) -> f64 {
    limits.get(joint).copied().unwrap_or(f64::INFINITY)
}
