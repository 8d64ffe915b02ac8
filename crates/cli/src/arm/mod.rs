//! The job's arm as one value: [`BuiltArm`] holds any arm of the library, in its
//! configuration, behind the object-safe [`JobArm`]; the Cartesian checks (`reach`) and the
//! pipeline (`pipeline`) run through it, generic over the arm inside, so that nothing else
//! matches on the arm's kind.

mod pipeline;
mod reach;

use knotpath::timing::{TimeScaling, TimingOptions};
use std::any::Any;
use std::fmt::Debug;
use std::sync::Arc;

use knotpath::cartesian::{CartesianPath, Deviation, Settings, TaskTarget, Tolerances};
use knotpath::kinematics::{Arm, DynArm, JointLimits, KinematicsError, Sir1, joint_vector};
use knotpath::pipeline::{EndStates, OutputChecks, SplineChoice};
use knotpath::profiles::Trajectory;
use knotpath::tracking::{StepperMotor, TrackingSettings};
use nalgebra::Isometry3;

pub use reach::{RATE_SAMPLES, REACH_SAMPLES};

use crate::fields::FieldError;
use crate::job::ArmModel;
use crate::outcome::{KnotRow, PlanError};

/// A job's Cartesian path, of any kind (shared by threads: the export checks samples on
/// several).
pub type JobPath = Box<dyn CartesianPath + Send + Sync>;

/// A Cartesian path and how to approximate it.
pub struct CartesianRequest {
    /// The path.
    pub path: JobPath,
    /// The knot tolerances.
    pub tolerances: Tolerances,
    /// The Cartesian stage's settings.
    pub settings: Settings,
    /// The spline method.
    pub spline: SplineChoice,
    /// The end states.
    pub ends: EndStates,
    /// Whether the splines must hold the tolerances and the arm's limits.
    pub checks: OutputChecks,
    /// Dense instants per knot interval of the splines' check.
    pub check_samples: usize,
    /// The time scaling, if any (`[timing] mode = "optimal"`).
    pub timing: Option<TimingOptions>,
    /// The tool speed limit of the time scaling, m/s.
    pub tool_speed: Option<f64>,
}

/// What the pipeline gives for a Cartesian path.
pub struct CartesianPlan {
    /// One spline per joint, time-scaled where asked.
    pub profiles: Trajectory,
    /// The time scaling, if any: the path's own time τ(t) at each time of `profiles`.
    pub time_map: Option<TimeScaling>,
    /// The knot table.
    pub knots: Vec<KnotRow>,
    /// The pipeline's report.
    pub report: String,
}

/// Stepper motors and how they track.
pub type Motors = (Vec<StepperMotor>, TrackingSettings);

/// An arm in its configuration, as one object: what the command needs of any arm.
pub trait JobArm: Send + Sync {
    /// The arm itself (joints, limits, tool pose).
    fn arm(&self) -> &dyn DynArm;

    /// The configuration, as the library prints it (`Debug`), for messages.
    fn configuration_label(&self) -> String;

    /// How far the arm at joints `q` is from `pose` (the orientation 0 for an arm that
    /// reaches positions only); `None` for a joint vector of the wrong length.
    fn deviation(&self, pose: &Isometry3<f64>, q: &[f64]) -> Option<Deviation>;

    /// The checks of a Cartesian path before planning (`reach`).
    ///
    /// # Errors
    /// A [`FieldError`] on `path` saying where the arm cannot follow it.
    fn check_cartesian(&self, request: &CartesianRequest) -> Result<(), FieldError>;

    /// The pipeline on a Cartesian path (`pipeline`).
    ///
    /// # Errors
    /// The pipeline's failure, named by the job field it is about where there is one.
    fn plan_cartesian(
        &self,
        request: &CartesianRequest,
        motors: Option<&Motors>,
    ) -> Result<CartesianPlan, PlanError>;

    /// For a downcast to the arm's own type ([`BuiltArm::sir1`]).
    fn as_any(&self) -> &dyn Any;
}

/// An arm of the library and its configuration: the one implementation of [`JobArm`].
#[derive(Debug, Clone)]
pub struct Configured<A: Arm> {
    /// The arm.
    pub arm: A,
    /// Its configuration.
    pub configuration: A::Configuration,
}

impl<A> JobArm for Configured<A>
where
    A: Arm + Debug + Send + Sync + 'static,
    A::Target: TaskTarget,
    A::Configuration: Send + Sync,
{
    fn arm(&self) -> &dyn DynArm {
        &self.arm
    }

    fn configuration_label(&self) -> String {
        format!("{:?}", self.configuration)
    }

    fn deviation(&self, pose: &Isometry3<f64>, q: &[f64]) -> Option<Deviation> {
        let joints = joint_vector::<A>(q).ok()?;
        Some(self.arm.forward(&joints).deviation(pose))
    }

    fn check_cartesian(&self, request: &CartesianRequest) -> Result<(), FieldError> {
        reach::check(&self.arm, self.configuration, request)
    }

    fn plan_cartesian(
        &self,
        request: &CartesianRequest,
        motors: Option<&Motors>,
    ) -> Result<CartesianPlan, PlanError> {
        pipeline::plan(&self.arm, self.configuration, request, motors)
    }

    fn as_any(&self) -> &dyn Any {
        self
    }
}

/// The job's arm, built, in its configuration.
#[derive(Clone)]
pub struct BuiltArm {
    model: ArmModel,
    arm: Arc<dyn JobArm>,
}

impl Debug for BuiltArm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BuiltArm")
            .field("model", &self.model)
            .field("arm", self.arm.arm())
            .field("configuration", &self.arm.configuration_label())
            .finish()
    }
}

impl BuiltArm {
    /// `arm` in `configuration`, as the job's `model`.
    pub fn new<A>(model: ArmModel, arm: A, configuration: A::Configuration) -> Self
    where
        A: Arm + Debug + Send + Sync + 'static,
        A::Target: TaskTarget,
        A::Configuration: Send + Sync,
    {
        Self {
            model,
            arm: Arc::new(Configured { arm, configuration }),
        }
    }

    /// The arm as one object.
    #[must_use]
    pub fn object(&self) -> &Arc<dyn JobArm> {
        &self.arm
    }

    /// The model as the job names it.
    #[must_use]
    pub fn model(&self) -> ArmModel {
        self.model
    }

    /// Number of joints.
    #[must_use]
    pub fn joints(&self) -> usize {
        self.arm.arm().joint_count()
    }

    /// The joint limits, one per joint.
    #[must_use]
    pub fn limits(&self) -> Vec<JointLimits> {
        self.arm.arm().joint_limits().to_vec()
    }

    /// The velocity limits, rad/s, one per joint (infinite: none).
    #[must_use]
    pub fn velocity_limits(&self) -> Vec<f64> {
        self.arm.arm().joint_velocity_limits().to_vec()
    }

    /// The acceleration limits, rad/s², one per joint (infinite: none).
    #[must_use]
    pub fn acceleration_limits(&self) -> Vec<f64> {
        self.arm.arm().joint_acceleration_limits().to_vec()
    }

    /// Whether the arm reaches orientations as well as positions (the PUMA 560); the 2R and
    /// the SIR-1 reach positions only.
    #[must_use]
    pub fn oriented(&self) -> bool {
        self.arm.arm().orients_tool()
    }

    /// The tool pose at joints `q`.
    ///
    /// # Errors
    /// A joint vector of the wrong length.
    pub fn tool_pose(&self, q: &[f64]) -> Result<Isometry3<f64>, KinematicsError> {
        self.arm.arm().tool_pose_of(q)
    }

    /// Checks a joint vector against the arm: its length, each angle finite and inside its
    /// limits.
    ///
    /// # Errors
    /// The first offending angle.
    pub fn check_joints(&self, q: &[f64]) -> Result<(), KinematicsError> {
        self.arm.arm().check_joint_values(q)
    }

    /// The SIR-1, if that is the arm.
    #[must_use]
    pub fn sir1(&self) -> Option<&Sir1> {
        self.arm
            .as_any()
            .downcast_ref::<Configured<Sir1>>()
            .map(|c| &c.arm)
    }
}
