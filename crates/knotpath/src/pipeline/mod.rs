//! The thesis's pipeline as one call: a Cartesian path and an arm → knot points within the
//! tolerances (knotpath-cartesian) → one spline per joint through them (knotpath-splines) →
//! optionally, the splines tracked by stepper motors (knotpath-tracking, with the `tracking`
//! feature) → one [`PipelinePlan`] with its [`PipelineReport`].
//!
//! The report says what each stage achieved, measured rather than assumed: the knots'
//! deviation bounds (at the midpoints and densely along the joint-space lines between the
//! knots, which the Cartesian stage guarantees), the deviation of the **splines** from the
//! path (the forward kinematics of the splines against the path at equal times, densely; the
//! splines pass through the knots but bulge between them, so this one is measured, not
//! guaranteed), each joint's continuity at the breakpoints, its exact peak velocity and
//! acceleration, the thesis's tracking error of the spline against the chords, and each
//! motor's tracking report.
//!
//! ```
//! use knotpath::cartesian::{GraphCurve, Tolerances, affine};
//! use knotpath::kinematics::{Elbow, Planar2R};
//! use knotpath::pipeline::{Pipeline, SplineChoice};
//! use knotpath::profiles::Polynomial;
//! use nalgebra::UnitQuaternion;
//!
//! // The slides' Example 363: a 2R tip along a line, rest to rest in 10 s.
//! let x = Polynomial::cubic(0.0, 10.0, 0.41122, -0.028188, 0.0, 0.0)?;
//! let path = GraphCurve::planar(x, affine(-0.25988, 0.3705), UnitQuaternion::identity())?;
//! let arm = Planar2R::new(0.25, 0.25)?;
//! let tolerances = Tolerances { curvature: 1.0, polygon_area: 0.01, angle: 0.01,
//!                               position: 5e-4, orientation: 1.0 };
//! let plan = Pipeline::new(&arm, Elbow::Down, &path, tolerances)
//!     .spline(SplineChoice::Reference)
//!     .plan()?;
//! assert!(plan.report.line_deviation.position <= 5e-4);
//! assert!(plan.report.joints.iter().all(|j| j.continuity.acceleration.value.abs() < 1e-9));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod ends;
mod error;
mod report;
mod spline;

pub use ends::{
    END_STATE_AGREEMENT, END_STATE_MAX_SPAN, END_STATE_STEP, EndStateFailure, EndStates, PathEnd,
};
pub use error::PipelineError;
pub use report::{JointSummary, PipelinePlan, PipelineReport};
pub use spline::{JointSpline, SplineChoice};

use knotpath_cartesian::{
    CartesianError, CartesianPath, Deviation, Knot, Settings, TaskTarget, Tolerances, approximate,
    dense_deviation, knot_at, knot_joint, knot_times, trajectory_deviation,
};
use knotpath_kinematics::Arm;
use knotpath_profiles::Profile;
#[cfg(feature = "tracking")]
use knotpath_tracking::{StepperMotor, TrackingSettings, track};

/// The dense instants per knot interval at which the splines' deviation from the path is
/// measured, by default.
pub const SPLINE_CHECK_SAMPLES: usize = 64;

/// The most dense instants per knot interval for the splines' deviation.
pub const MAX_SPLINE_CHECK_SAMPLES: usize = 100_000;

/// A planning request: what to plan and how; [`plan`](Self::plan) runs it.
///
/// Built with [`new`](Self::new) and refined by its setters, each of which returns the
/// request: the spline method (default Procedure 1), the end states (default the path's own
/// motion), the Cartesian stage's settings, the dense check of the splines and, with the
/// `tracking` feature, the motors.
#[derive(Debug, Clone)]
pub struct Pipeline<'a, A: Arm, P: ?Sized> {
    arm: &'a A,
    configuration: A::Configuration,
    path: &'a P,
    tolerances: Tolerances,
    settings: Settings,
    spline: SplineChoice,
    end_states: EndStates,
    check_samples: usize,
    #[cfg(feature = "tracking")]
    motors: Option<(Vec<StepperMotor>, TrackingSettings)>,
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
            check_samples: SPLINE_CHECK_SAMPLES,
            #[cfg(feature = "tracking")]
            motors: None,
        }
    }

    /// The Cartesian stage's settings (knot search, dense check, caps).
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

    /// The dense instants per knot interval at which the splines are checked against the
    /// path (default [`SPLINE_CHECK_SAMPLES`]).
    #[must_use]
    pub fn check_samples(mut self, samples: usize) -> Self {
        self.check_samples = samples;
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
    /// 1. The Cartesian stage ([`approximate`]): knots within the tolerances. Intervals it
    ///    could not bring within them (a bisection cap reached) do not make the plan fail:
    ///    the report counts them (`unmet`) and the deviations show by how much. If it gives
    ///    fewer knots than the spline method needs, knots are added at the middles of the
    ///    longest intervals (the path's own poses, within `Settings::max_knots`), and the
    ///    joint-space lines are measured again on the final knots.
    /// 2. The end states ([`EndStates`]).
    /// 3. A spline per joint through the knots.
    /// 4. The splines' deviation from the path (dense, [`trajectory_deviation`]), each
    ///    joint's continuity, peaks and tracking error.
    /// 5. With motors: [`track`].
    ///
    /// # Errors
    /// [`PipelineError`]: the stage that failed, with its own error.
    pub fn plan(&self) -> Result<PipelinePlan<A::Joints>, PipelineError> {
        if self.check_samples == 0 || self.check_samples > MAX_SPLINE_CHECK_SAMPLES {
            return Err(PipelineError::OutOfRange {
                name: "spline check samples",
                requirement: "from 1 to MAX_SPLINE_CHECK_SAMPLES (100000)",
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
        let joints = A::Joints::default().as_ref().len();
        let end_states =
            self.end_states
                .resolve(self.arm, self.configuration, self.path, &knots, joints)?;

        let times = knot_times(&knots);
        let splines = (0..joints)
            .map(|j| {
                let values = knot_joint(&knots, j);
                let (start, end) = end_states[j];
                self.spline
                    .fit(&times, &values, start, end)
                    .map_err(|source| PipelineError::Spline { joint: j, source })
            })
            .collect::<Result<Vec<_>, _>>()?;

        let spline_deviation =
            trajectory_deviation(self.arm, self.path, &times, self.check_samples, |t, q| {
                for (q, s) in q.as_mut().iter_mut().zip(&splines) {
                    *q = s.position(t);
                }
            })?;

        #[cfg(feature = "tracking")]
        let tracking = match &self.motors {
            Some((motors, settings)) => Some(track(&splines, motors, settings)?),
            None => None,
        };

        let summaries = splines
            .iter()
            .zip(&end_states)
            .enumerate()
            .map(|(_j, (s, &(start, end)))| JointSummary {
                start,
                end,
                continuity: s.continuity(),
                peak_velocity: s.peak(1),
                peak_acceleration: s.peak(2),
                spline_error: s.tracking_error().total,
                #[cfg(feature = "tracking")]
                motor: tracking.as_ref().map(|t| t.joints[_j].report),
            })
            .collect();

        let mut cartesian = approximation.report;
        if added_knots > 0 {
            cartesian.dense =
                dense_deviation(self.arm, self.path, &knots, self.settings.dense_samples)?;
        }
        let report = PipelineReport {
            spline: self.spline,
            segments: cartesian.segments.len(),
            lines: cartesian.lines.len(),
            knots: knots.len(),
            added_knots,
            tolerance: Deviation {
                position: self.tolerances.position,
                orientation: self.tolerances.orientation,
            },
            oriented: cartesian.orientation_controlled,
            midpoint_deviation: cartesian.midpoint,
            line_deviation: cartesian.dense,
            unmet: cartesian.unmet.len(),
            spline_deviation,
            joints: summaries,
        };
        Ok(PipelinePlan {
            knots,
            approximation: cartesian,
            splines,
            end_states,
            report,
            #[cfg(feature = "tracking")]
            tracking,
        })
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
