//! From a parsed [`Job`] to a [`Request`] of the library's own objects, every value checked
//! and every refusal naming the job field it is about.

use std::fmt;

use knotpath::avoidance::{
    self, MAX_DURATION, MAX_VIA_POINTS, MIN_DURATION, MIN_SAMPLES, Mode, ModeChoice, Obstacle,
};
use knotpath::cartesian::{
    CartesianPath, CornerPath, LinePath, Settings, THESIS_CYCLOID_SCALE, THESIS_END_TIME,
    THESIS_START_TIME, THESIS_TOLERANCES, ThesisCycloid, Tolerances,
};
use knotpath::kinematics::{
    Arm, Elbow, Facing, JointLimits, PUMA560_ACCELERATION_LIMITS, PUMA560_VELOCITY_LIMITS,
    Planar2R, Puma560, Puma560Configuration, Puma560Dh, Puma560DhDimensions, Puma560Dimensions,
    Shoulder, Sir1, Sir1Configuration, Wrist,
};
use knotpath::pipeline::{
    EndStates, MIN_ENFORCED_CHECK_SAMPLES, OutputChecks, SPLINE_CHECK_SAMPLES, SplineChoice,
};
use knotpath::profiles::{ProfileError, SampleGrid, Sequence, Trajectory};
use knotpath::splines::ViaPointTrajectory;
use knotpath::tracking::{
    StepperMotor, TrackingError, TrackingSettings, check_settings, thesis_motors,
};
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion};

use crate::job::{
    ArmSpec, AvoidModeSpec, AvoidSpec, CornersSpec, ElbowSpec, EndsSpec, Exactly, FacingSpec, Job,
    JointsSpec, LawKind, LawSpec, LineSpec, MotorPresetSpec, ObstacleSpec, PathSpec, PoseSpec,
    PumaConfigurationSpec, ShoulderSpec, SplineMethodSpec, ThesisCycloidSpec, ToleranceSpec,
    TrackingSpec, WristSpec,
};
use crate::law::rest_to_rest;

/// The output rate when a job names none, Hz.
pub const DEFAULT_RATE: f64 = 100.0;

/// The most trajectory samples a job may export (rate × duration): 1 kHz for 16 minutes.
pub const MAX_SAMPLES: usize = 1_000_000;

/// The highest output rate, Hz: one sample a microsecond, so that every sample's
/// nanosecond `time_from_start` is distinct.
pub const MAX_RATE: f64 = 1e6;

/// The largest length or coordinate a job may give, m (beyond it squares and sums of the
/// geometry lose their meaning long before they overflow).
pub const MAX_LENGTH: f64 = 1e6;

/// The largest time or duration a job may give, s (11.6 days; f64 spaces microsecond
/// samples evenly well past it).
pub const MAX_TIME: f64 = 1e6;

/// The shortest duration of a law, a waypoint interval or a path, s.
pub const MIN_INTERVAL: f64 = 1e-6;

/// The most knots a job may allow (`tolerances.max_knots`): a plan near a million knots takes
/// minutes and gigabytes (815,535 knots: 4 min 26 s, 3.4 GB on two cores; every knot interval
/// is checked at `check_samples` instants); the library's own cap is far above
/// (`knotpath::cartesian::MAX_KNOTS`).
pub const MAX_JOB_KNOTS: usize = 1_000_000;

/// The most check instants per knot interval a job may ask for (`tolerances.check_samples`):
/// beyond it the bound between the samples does not change in any digit that matters.
pub const MAX_JOB_CHECK_SAMPLES: usize = 1024;

/// The smallest position (m) or orientation (rad) tolerance a job may give: a thousand times
/// the rounding of the forward kinematics of a metre-sized arm.
pub const MIN_TOLERANCE: f64 = 1e-12;

/// The largest joint limit a job may give, rad (about 160 turns).
pub const MAX_JOINT_ANGLE: f64 = 1e3;

/// The range of a velocity or acceleration limit a job may give (rad/s, rad/s²), besides
/// `inf` for none.
pub const RATE_LIMIT_RANGE: (f64, f64) = (1e-9, 1e9);

/// The longest job or joint name.
pub const MAX_NAME: usize = 64;

/// Column names of the knot table that a joint may not take.
pub const RESERVED_NAMES: [&str; 10] = [
    "index", "time", "x", "y", "z", "qw", "qx", "qy", "qz", "note",
];

/// Default orientation tolerance, rad, when `[tolerances]` gives only a position.
pub const DEFAULT_ORIENTATION_TOLERANCE: f64 = THESIS_TOLERANCES.orientation;

/// A job value that is refused, with the field it is about.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldError {
    /// The field, as a dotted path (`tolerances.position`).
    pub field: String,
    /// What is wrong, with the value.
    pub message: String,
}

impl FieldError {
    /// An error about `field`.
    pub fn new(field: impl Into<String>, message: impl fmt::Display) -> Self {
        Self {
            field: field.into(),
            message: message.to_string(),
        }
    }
}

impl fmt::Display for FieldError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invalid field `{}`: {}", self.field, self.message)
    }
}

impl std::error::Error for FieldError {}

/// `$body` with `$arm` bound to the arm of a [`BuiltArm`], whichever it is (and
/// `$configuration` to its configuration, in the second form).
macro_rules! each_arm {
    ($built:expr, $arm:ident => $body:expr) => {
        match $built {
            BuiltArm::Planar2R($arm, _) => $body,
            BuiltArm::Puma560($arm, _) => $body,
            BuiltArm::Puma560Dh($arm, _) => $body,
            BuiltArm::Sir1($arm, _) => $body,
        }
    };
    ($built:expr, ($arm:ident, $configuration:ident) => $body:expr) => {
        match $built {
            BuiltArm::Planar2R($arm, $configuration) => $body,
            BuiltArm::Puma560($arm, $configuration) => $body,
            BuiltArm::Puma560Dh($arm, $configuration) => $body,
            BuiltArm::Sir1($arm, $configuration) => $body,
        }
    };
}
pub(crate) use each_arm;

/// The arm, built, in its configuration.
#[derive(Debug, Clone)]
pub enum BuiltArm {
    /// Planar 2R.
    Planar2R(Planar2R, Elbow),
    /// PUMA 560, the thesis's model.
    Puma560(Puma560, Puma560Configuration),
    /// PUMA 560, classic DH.
    Puma560Dh(Puma560Dh, Puma560Configuration),
    /// SIR-1.
    Sir1(Sir1, Sir1Configuration),
}

impl BuiltArm {
    /// Number of joints.
    #[must_use]
    pub fn joints(&self) -> usize {
        match self {
            Self::Planar2R(..) => Planar2R::JOINTS,
            Self::Puma560(..) => Puma560::JOINTS,
            Self::Puma560Dh(..) => Puma560Dh::JOINTS,
            Self::Sir1(..) => Sir1::JOINTS,
        }
    }

    /// The joint limits, one per joint.
    #[must_use]
    pub fn limits(&self) -> Vec<knotpath::kinematics::JointLimits> {
        each_arm!(self, a => Arm::limits(a).to_vec())
    }

    /// The velocity limits, rad/s, one per joint (infinite: none).
    #[must_use]
    pub fn velocity_limits(&self) -> Vec<f64> {
        each_arm!(self, a => Arm::velocity_limits(a).to_vec())
    }

    /// The acceleration limits, rad/s², one per joint (infinite: none).
    #[must_use]
    pub fn acceleration_limits(&self) -> Vec<f64> {
        each_arm!(self, a => Arm::acceleration_limits(a).to_vec())
    }

    /// Whether the arm reaches orientations as well as positions (the PUMA 560); the 2R and
    /// the SIR-1 reach positions only.
    #[must_use]
    pub fn oriented(&self) -> bool {
        matches!(self, Self::Puma560(..) | Self::Puma560Dh(..))
    }

    /// The model's name in a job.
    #[must_use]
    pub fn model(&self) -> &'static str {
        match self {
            Self::Planar2R(..) => "planar-2r",
            Self::Puma560(..) => "puma560",
            Self::Puma560Dh(..) => "puma560-dh",
            Self::Sir1(..) => "sir1",
        }
    }
}

/// A Cartesian path and how to approximate it.
pub struct CartesianRequest {
    /// The path.
    pub path: Box<dyn CartesianPath>,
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
}

/// Joint waypoints and the trajectory through them.
pub struct JointsRequest {
    /// The waypoints' times, s.
    pub times: Vec<f64>,
    /// The waypoints, rad.
    pub waypoints: Vec<Vec<f64>>,
    /// The law joining them.
    pub law: LawKind,
    /// One profile per joint.
    pub profiles: Trajectory,
}

/// A SIR-1 move around an obstacle.
#[derive(Debug, Clone)]
pub struct AvoidRequest {
    /// The start tip point, m.
    pub start: Point3<f64>,
    /// The goal tip point, m.
    pub goal: Point3<f64>,
    /// The obstacle.
    pub obstacle: Obstacle,
    /// The planner's settings.
    pub settings: avoidance::Settings,
}

/// What the job asks for.
pub enum Motion {
    /// A Cartesian path through the pipeline.
    Cartesian(CartesianRequest),
    /// Joint waypoints.
    Joints(JointsRequest),
    /// Obstacle avoidance (SIR-1).
    Avoid(AvoidRequest),
}

impl Motion {
    /// The motion's interval, s.
    #[must_use]
    pub fn interval(&self) -> (f64, f64) {
        match self {
            Self::Cartesian(c) => (c.path.start_time(), c.path.end_time()),
            Self::Joints(j) => (
                j.times.first().copied().unwrap_or(0.0),
                j.times.last().copied().unwrap_or(0.0),
            ),
            Self::Avoid(a) => (0.0, a.settings.duration),
        }
    }
}

/// A job, checked and built.
pub struct Request {
    /// The job's name.
    pub name: String,
    /// Its description.
    pub description: Option<String>,
    /// The arm.
    pub arm: BuiltArm,
    /// The path kind as the job names it.
    pub path_kind: &'static str,
    /// What to plan.
    pub motion: Motion,
    /// Motors and how to track.
    pub tracking: Option<(Vec<StepperMotor>, TrackingSettings)>,
    /// Samples per second of the export.
    pub rate: f64,
    /// The joints' names.
    pub joint_names: Vec<String>,
}

/// Checks a job and builds its objects. `default_name` names a job without a `name`.
///
/// # Errors
/// The first refused value, named by its field.
pub fn build(job: &Job, default_name: &str) -> Result<Request, FieldError> {
    let name = match &job.name {
        Some(name) => check_name(name).map_err(|m| FieldError::new("name", m))?,
        None => check_name(default_name).map_err(|m| {
            FieldError::new(
                "name",
                format!("missing, and the job file's name does not make one: {m}"),
            )
        })?,
    };
    let configured = matches!(
        job.path,
        PathSpec::Line(_) | PathSpec::Corners(_) | PathSpec::ThesisCycloid(_)
    );
    let arm = build_arm(&job.arm, configured)?;
    if !arm.oriented() {
        position_only(job, arm.model())?;
    }
    let joints = arm.joints();
    let (path_kind, motion) = match &job.path {
        PathSpec::Line(line) => (
            "line",
            Motion::Cartesian(cartesian(job, build_line(line)?)?),
        ),
        PathSpec::Corners(corners) => (
            "corners",
            Motion::Cartesian(cartesian(job, build_corners(corners)?)?),
        ),
        PathSpec::ThesisCycloid(cycloid) => (
            "thesis-cycloid",
            Motion::Cartesian(cartesian(job, build_cycloid(cycloid)?)?),
        ),
        PathSpec::Joints(spec) => {
            not_for(job, "joints")?;
            ("joints", Motion::Joints(build_joints(spec, &arm)?))
        }
        PathSpec::Avoid(spec) => {
            not_for(job, "avoid")?;
            (
                "avoid",
                Motion::Avoid(build_avoid(spec, job.obstacle.as_ref(), &arm)?),
            )
        }
    };
    if job.obstacle.is_some() && !matches!(motion, Motion::Avoid(_)) {
        return Err(FieldError::new(
            "obstacle",
            format!("only an `avoid` path plans around an obstacle (path.kind = {path_kind})"),
        ));
    }
    let (t0, tf) = motion.interval();
    let tracking = job
        .tracking
        .as_ref()
        .map(|t| build_tracking(t, &arm, (t0, tf)))
        .transpose()?;
    let rate = match job.output.rate {
        Some(rate) if rate.is_finite() && rate > 0.0 && rate <= MAX_RATE => rate,
        Some(rate) => {
            return Err(FieldError::new(
                "output.rate",
                format!("must be above 0 and at most {MAX_RATE} Hz, got {rate}"),
            ));
        }
        None => DEFAULT_RATE,
    };
    let samples = SampleGrid::new(t0, tf, rate)
        .map_err(|e| FieldError::new("output.rate", e))?
        .count();
    if samples > MAX_SAMPLES {
        return Err(FieldError::new(
            "output.rate",
            format!(
                "{rate} Hz over [{t0}, {tf}] s gives {samples} samples, more than {MAX_SAMPLES}"
            ),
        ));
    }
    let joint_names = match &job.output.joint_names {
        Some(names) => check_joint_names(names, joints)?,
        None => (1..=joints).map(|j| format!("joint{j}")).collect(),
    };
    Ok(Request {
        name,
        description: job.description.clone(),
        arm,
        path_kind,
        motion,
        tracking,
        rate,
        joint_names,
    })
}

/// A name used as a directory: letters, digits, `-`, `_` and `.`, not starting with `.`, at
/// most [`MAX_NAME`] characters.
fn check_name(name: &str) -> Result<String, String> {
    let fine = !name.is_empty()
        && name.len() <= MAX_NAME
        && !name.starts_with('.')
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.'));
    if fine {
        Ok(name.to_owned())
    } else {
        Err(format!(
            "{name:?} is not a usable name: 1 to {MAX_NAME} letters, digits, '-', '_' and '.', not starting with '.'"
        ))
    }
}

fn check_joint_names(names: &[String], joints: usize) -> Result<Vec<String>, FieldError> {
    let field = "output.joint_names";
    if names.len() != joints {
        return Err(FieldError::new(
            field,
            format!("{} names given, the arm has {joints} joints", names.len()),
        ));
    }
    for (i, name) in names.iter().enumerate() {
        let fine = !name.is_empty()
            && name.len() <= MAX_NAME
            && name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.' | '/'));
        if !fine {
            return Err(FieldError::new(
                format!("{field}[{i}]"),
                format!(
                    "{name:?}: a joint name holds 1 to {MAX_NAME} letters, digits, '-', '_', '.' and '/'"
                ),
            ));
        }
        if RESERVED_NAMES.contains(&name.as_str()) {
            return Err(FieldError::new(
                format!("{field}[{i}]"),
                format!("{name:?} is a column of the knot table; name the joint otherwise"),
            ));
        }
        if names[..i].contains(name) {
            return Err(FieldError::new(
                format!("{field}[{i}]"),
                format!("{name:?} is named twice"),
            ));
        }
    }
    Ok(names.to_vec())
}

/// A finite number.
fn finite(field: &str, value: f64) -> Result<f64, FieldError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(FieldError::new(
            field,
            format!("must be a finite number, got {value}"),
        ))
    }
}

/// A finite number above zero.
fn positive(field: &str, value: f64) -> Result<f64, FieldError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(FieldError::new(
            field,
            format!("must be a finite number above 0, got {value}"),
        ))
    }
}

/// A coordinate: finite, at most [`MAX_LENGTH`] in size.
fn coordinate(field: &str, value: f64) -> Result<f64, FieldError> {
    if value.is_finite() && value.abs() <= MAX_LENGTH {
        Ok(value)
    } else {
        Err(FieldError::new(
            field,
            format!("must be a finite number of metres, at most {MAX_LENGTH} in size, got {value}"),
        ))
    }
}

/// A length: above zero and at most [`MAX_LENGTH`].
fn length(field: &str, value: f64) -> Result<f64, FieldError> {
    if value.is_finite() && value > 0.0 && value <= MAX_LENGTH {
        Ok(value)
    } else {
        Err(FieldError::new(
            field,
            format!("must be a length above 0 and at most {MAX_LENGTH} m, got {value}"),
        ))
    }
}

/// A point of three coordinates.
fn point(field: &str, p: &Exactly<f64, 3>) -> Result<Point3<f64>, FieldError> {
    for (i, &v) in p.0.iter().enumerate() {
        coordinate(&format!("{field}[{i}]"), v)?;
    }
    Ok(Point3::from(p.0))
}

/// An instant: finite, at most [`MAX_TIME`] in size.
fn instant(field: &str, value: f64) -> Result<f64, FieldError> {
    if value.is_finite() && value.abs() <= MAX_TIME {
        Ok(value)
    } else {
        Err(FieldError::new(
            field,
            format!("must be a finite time, at most {MAX_TIME} s in size, got {value}"),
        ))
    }
}

/// A duration: from [`MIN_INTERVAL`] to [`MAX_TIME`].
fn duration(field: &str, value: f64) -> Result<f64, FieldError> {
    if value.is_finite() && (MIN_INTERVAL..=MAX_TIME).contains(&value) {
        Ok(value)
    } else {
        Err(FieldError::new(
            field,
            format!("must be a duration from {MIN_INTERVAL} to {MAX_TIME} s, got {value}"),
        ))
    }
}

/// Times that increase by at least [`MIN_INTERVAL`], each an [`instant`].
fn increasing(field: &str, times: &[f64]) -> Result<(), FieldError> {
    for (i, &t) in times.iter().enumerate() {
        instant(&format!("{field}[{i}]"), t)?;
        if i > 0 && t - times[i - 1] < MIN_INTERVAL {
            return Err(FieldError::new(
                format!("{field}[{i}]"),
                format!(
                    "times must increase by at least {MIN_INTERVAL} s: {t} after {}",
                    times[i - 1]
                ),
            ));
        }
    }
    Ok(())
}

fn elbow(spec: ElbowSpec) -> Elbow {
    match spec {
        ElbowSpec::Up => Elbow::Up,
        ElbowSpec::Down => Elbow::Down,
    }
}

/// `arm` with the `[arm]` table `spec`'s `limits`, `velocity_limits` and
/// `acceleration_limits` where given (every arm type has the same three `with_…` methods).
macro_rules! with_job_limits {
    ($arm:expr, $spec:expr) => {{
        let mut arm = $arm;
        if let Some(limits) = joint_limits(&$spec.limits)? {
            arm = arm
                .with_limits(limits)
                .map_err(|e| FieldError::new("arm.limits", e))?;
        }
        if let Some(v) = rate_limits("arm.velocity_limits", &$spec.velocity_limits)? {
            arm = arm
                .with_velocity_limits(v)
                .map_err(|e| FieldError::new("arm.velocity_limits", e))?;
        }
        if let Some(a) = rate_limits("arm.acceleration_limits", &$spec.acceleration_limits)? {
            arm = arm
                .with_acceleration_limits(a)
                .map_err(|e| FieldError::new("arm.acceleration_limits", e))?;
        }
        arm
    }};
}

/// The arm; `configured` says whether the path needs a configuration (a Cartesian path) or
/// must not be given one (joint waypoints, an `avoid` path).
fn build_arm(spec: &ArmSpec, configured: bool) -> Result<BuiltArm, FieldError> {
    /// The configuration, required or refused.
    fn usage<T: Copy>(
        field: &str,
        given: Option<T>,
        configured: bool,
    ) -> Result<Option<T>, FieldError> {
        match (given, configured) {
            (None, true) => Err(FieldError::new(
                field,
                "missing: a Cartesian path is followed in one arm configuration; name it",
            )),
            (Some(_), false) => Err(FieldError::new(
                field,
                "not used: joint waypoints fix the configuration themselves, and an `avoid` path chooses its own",
            )),
            (given, _) => Ok(given),
        }
    }
    match spec {
        ArmSpec::Planar2R(s) => {
            let [l1, l2] = s.lengths.0;
            length("arm.lengths[0]", l1)?;
            length("arm.lengths[1]", l2)?;
            let mut arm = Planar2R::new(l1, l2).map_err(|e| FieldError::new("arm.lengths", e))?;
            let elbow = usage("arm.elbow", s.elbow, configured)?.map_or(Elbow::default(), elbow);
            arm = with_job_limits!(arm, s);
            Ok(BuiltArm::Planar2R(arm, elbow))
        }
        ArmSpec::Puma560(s) => {
            let standard = Puma560::standard();
            let arm = match s.dimensions {
                None => standard,
                Some(d) => {
                    for (name, v) in [
                        ("l0", d.l0),
                        ("l1", d.l1),
                        ("l2", d.l2),
                        ("l3", d.l3),
                        ("l4", d.l4),
                        ("d1", d.d1),
                        ("d2", d.d2),
                    ] {
                        coordinate(&format!("arm.dimensions.{name}"), v)?;
                    }
                    // Other lengths, the same joints: the PUMA 560's ranges and rates.
                    Puma560::new(Puma560Dimensions {
                        l0: d.l0,
                        l1: d.l1,
                        l2: d.l2,
                        l3: d.l3,
                        l4: d.l4,
                        d1: d.d1,
                        d2: d.d2,
                    })
                    .and_then(|a| a.with_limits(six_limits(&standard)))
                    .and_then(|a| a.with_velocity_limits(PUMA560_VELOCITY_LIMITS))
                    .and_then(|a| a.with_acceleration_limits(PUMA560_ACCELERATION_LIMITS))
                    .map_err(|e| FieldError::new("arm.dimensions", e))?
                }
            };
            let mut arm = if s.one_turn_limits {
                if s.limits.is_some() {
                    return Err(FieldError::new(
                        "arm.limits",
                        "give either `one_turn_limits = true` or `limits`, not both",
                    ));
                }
                arm.with_one_turn_limits()
            } else {
                arm
            };
            arm = with_job_limits!(arm, s);
            let configuration = usage("arm.configuration", s.configuration, configured)?;
            Ok(BuiltArm::Puma560(
                arm,
                puma_configuration(configuration.as_ref())?,
            ))
        }
        ArmSpec::Puma560Dh(s) => {
            let dimensions = match s.dimensions {
                None => Puma560DhDimensions::CLASSIC,
                Some(d) => {
                    for (name, v) in [
                        ("d1", d.d1),
                        ("a2", d.a2),
                        ("d3", d.d3),
                        ("a3", d.a3),
                        ("d4", d.d4),
                        ("d6", d.d6),
                    ] {
                        coordinate(&format!("arm.dimensions.{name}"), v)?;
                    }
                    Puma560DhDimensions {
                        d1: d.d1,
                        a2: d.a2,
                        d3: d.d3,
                        a3: d.a3,
                        d4: d.d4,
                        d6: d.d6,
                    }
                }
            };
            // The classic arm's joint ranges and rates, whatever its lengths.
            let classic = Puma560Dh::classic();
            let mut arm = Puma560Dh::new(dimensions)
                .and_then(|a| a.with_limits(six_limits(&classic)))
                .and_then(|a| a.with_velocity_limits(PUMA560_VELOCITY_LIMITS))
                .and_then(|a| a.with_acceleration_limits(PUMA560_ACCELERATION_LIMITS))
                .map_err(|e| FieldError::new("arm.dimensions", e))?;
            arm = with_job_limits!(arm, s);
            let configuration = usage("arm.configuration", s.configuration, configured)?;
            Ok(BuiltArm::Puma560Dh(
                arm,
                puma_configuration(configuration.as_ref())?,
            ))
        }
        ArmSpec::Sir1(s) => {
            length("arm.d1", s.d1)?;
            length("arm.a2", s.a2)?;
            length("arm.a3", s.a3)?;
            let mut arm = Sir1::new(s.d1, s.a2, s.a3).map_err(|e| FieldError::new("arm", e))?;
            arm = with_job_limits!(arm, s);
            let configuration = usage("arm.configuration", s.configuration, configured)?
                .map_or_else(Sir1Configuration::default, |c| {
                    Sir1Configuration::new(
                        match c.facing {
                            FacingSpec::Front => Facing::Front,
                            FacingSpec::Back => Facing::Back,
                        },
                        elbow(c.elbow),
                    )
                });
            Ok(BuiltArm::Sir1(arm, configuration))
        }
    }
}

/// `arm.limits`: one finite [lower, upper] pair per joint, lower below upper, in rad.
fn joint_limits<const N: usize>(
    spec: &Option<Vec<Exactly<f64, 2>>>,
) -> Result<Option<[JointLimits; N]>, FieldError> {
    let Some(pairs) = spec else {
        return Ok(None);
    };
    if pairs.len() != N {
        return Err(FieldError::new(
            "arm.limits",
            format!(
                "{} pairs given, the arm has {N} joints: one [lower, upper] per joint",
                pairs.len()
            ),
        ));
    }
    let mut limits = [JointLimits::FULL_TURN; N];
    for (i, (slot, Exactly([lower, upper]))) in limits.iter_mut().zip(pairs).enumerate() {
        let field = format!("arm.limits[{i}]");
        let bounded = |x: f64| x.is_finite() && x.abs() <= MAX_JOINT_ANGLE;
        if !(bounded(*lower) && bounded(*upper) && lower < upper) {
            return Err(FieldError::new(
                field,
                format!(
                    "must be angles in rad of at most {MAX_JOINT_ANGLE} in size, the lower below the upper, got [{lower}, {upper}]"
                ),
            ));
        }
        *slot = JointLimits::new(*lower, *upper);
    }
    Ok(Some(limits))
}

/// `arm.velocity_limits` or `arm.acceleration_limits`: one value above 0 per joint (`inf`
/// for none).
fn rate_limits<const N: usize>(
    field: &str,
    spec: &Option<Vec<f64>>,
) -> Result<Option<[f64; N]>, FieldError> {
    let Some(values) = spec else {
        return Ok(None);
    };
    if values.len() != N {
        return Err(FieldError::new(
            field,
            format!("{} values given, the arm has {N} joints", values.len()),
        ));
    }
    let mut limits = [f64::INFINITY; N];
    for (i, (slot, &v)) in limits.iter_mut().zip(values).enumerate() {
        let (least, most) = RATE_LIMIT_RANGE;
        if !(v == f64::INFINITY || (least..=most).contains(&v)) {
            return Err(FieldError::new(
                format!("{field}[{i}]"),
                format!("must be from {least:e} to {most:e} (inf for none), got {v:e}"),
            ));
        }
        *slot = v;
    }
    Ok(Some(limits))
}

/// A six-joint arm's joint limits.
fn six_limits<A: Arm>(arm: &A) -> [JointLimits; 6] {
    let mut limits = [JointLimits::FULL_TURN; 6];
    for (slot, l) in limits.iter_mut().zip(arm.limits()) {
        *slot = *l;
    }
    limits
}

/// The PUMA's configuration; `None` (waypoints) the default, never used.
fn puma_configuration(
    spec: Option<&PumaConfigurationSpec>,
) -> Result<Puma560Configuration, FieldError> {
    let field = "arm.configuration";
    let Some(spec) = spec else {
        return Ok(Puma560Configuration::default());
    };
    match spec.k {
        Some(Exactly([k1, k2, k3])) => {
            if spec.shoulder.is_some() || spec.elbow.is_some() || spec.wrist.is_some() {
                return Err(FieldError::new(
                    field,
                    "give either k = [k1, k2, k3] or the names shoulder, elbow, wrist, not both",
                ));
            }
            Puma560Configuration::from_k(k1, k2, k3)
                .map_err(|e| FieldError::new(format!("{field}.k"), e))
        }
        None => {
            let default = Puma560Configuration::default();
            Ok(Puma560Configuration::new(
                spec.shoulder.map_or(default.shoulder, |s| match s {
                    ShoulderSpec::Left => Shoulder::Left,
                    ShoulderSpec::Right => Shoulder::Right,
                }),
                spec.elbow.map_or(default.elbow, elbow),
                spec.wrist.map_or(default.wrist, |w| match w {
                    WristSpec::NoFlip => Wrist::NoFlip,
                    WristSpec::Flip => Wrist::Flip,
                }),
            ))
        }
    }
}

fn rotation(field: &str, rpy: Option<&Exactly<f64, 3>>) -> Result<UnitQuaternion<f64>, FieldError> {
    let [r, p, y] = rpy.map_or([0.0; 3], |a| a.0);
    for (i, v) in [r, p, y].into_iter().enumerate() {
        finite(&format!("{field}[{i}]"), v)?;
    }
    Ok(UnitQuaternion::from_euler_angles(r, p, y))
}

fn pose(field: &str, spec: &PoseSpec) -> Result<Isometry3<f64>, FieldError> {
    let p = point(&format!("{field}.position"), &spec.position)?;
    Ok(Isometry3::from_parts(
        Translation3::from(p.coords),
        rotation(&format!("{field}.rpy"), spec.rpy.as_ref())?,
    ))
}

/// The blend of a trapezoidal law (required) or nothing (refused for the other laws).
fn blend(field: &str, law: &LawSpec) -> Result<f64, FieldError> {
    match (law.kind, law.blend) {
        (LawKind::Trapezoidal, Some(b)) if b > 0.0 && b <= 0.5 => Ok(b),
        (LawKind::Trapezoidal, Some(b)) => Err(FieldError::new(
            format!("{field}.blend"),
            format!("must be a fraction of the duration in (0, 0.5], got {b}"),
        )),
        (LawKind::Trapezoidal, None) => Err(FieldError::new(
            format!("{field}.blend"),
            "missing: a trapezoidal law needs its blend, a fraction of the duration in (0, 0.5]",
        )),
        (_, Some(_)) => Err(FieldError::new(
            format!("{field}.blend"),
            "only a trapezoidal law has a blend",
        )),
        (_, None) => Ok(0.0),
    }
}

fn build_line(spec: &LineSpec) -> Result<Box<dyn CartesianPath>, FieldError> {
    let field = "path.law";
    let law = &spec.law;
    let duration = match law.duration {
        Some(d) => duration(&format!("{field}.duration"), d)?,
        None => {
            return Err(FieldError::new(
                format!("{field}.duration"),
                "missing: a line's time law needs its duration, s",
            ));
        }
    };
    let t0 = instant(
        &format!("{field}.start_time"),
        law.start_time.unwrap_or(0.0),
    )?;
    let blend = blend(field, law)?;
    let profile = rest_to_rest(law.kind, (t0, t0 + duration), (0.0, 1.0), blend)
        .map_err(|e| FieldError::new(field, e))?
        .ok_or_else(|| {
            FieldError::new(
                format!("{field}.kind"),
                "via-cubic joins joint waypoints; a line takes cubic, quintic, harmonic, cycloid or trapezoidal",
            )
        })?;
    let path = LinePath::new(
        pose("path.start", &spec.start)?,
        pose("path.end", &spec.end)?,
        profile,
    )
    .map_err(|e| FieldError::new("path", e))?;
    Ok(Box::new(path))
}

fn build_corners(spec: &CornersSpec) -> Result<Box<dyn CartesianPath>, FieldError> {
    let points = spec
        .points
        .iter()
        .enumerate()
        .map(|(i, p)| point(&format!("path.points[{i}]"), p))
        .collect::<Result<Vec<_>, _>>()?;
    if spec.times.len() != spec.points.len() {
        return Err(FieldError::new(
            "path.times",
            format!(
                "{} times for {} points: one time per point",
                spec.times.len(),
                spec.points.len()
            ),
        ));
    }
    increasing("path.times", &spec.times)?;
    if spec.half_width.is_nan() || spec.half_width <= 0.0 || spec.half_width > MAX_TIME {
        return Err(FieldError::new(
            "path.half_width",
            format!(
                "must be a time above 0 and at most {MAX_TIME} s, got {}",
                spec.half_width
            ),
        ));
    }
    let path = CornerPath::new(
        &points,
        &spec.times,
        spec.half_width,
        rotation("path.rpy", spec.rpy.as_ref())?,
    )
    .map_err(|e| FieldError::new("path", e))?;
    Ok(Box::new(path))
}

fn build_cycloid(spec: &ThesisCycloidSpec) -> Result<Box<dyn CartesianPath>, FieldError> {
    let scale = length("path.scale", spec.scale.unwrap_or(THESIS_CYCLOID_SCALE))?;
    let start = instant(
        "path.start_time",
        spec.start_time.unwrap_or(THESIS_START_TIME),
    )?;
    let end = instant("path.end_time", spec.end_time.unwrap_or(THESIS_END_TIME))?;
    if end - start < MIN_INTERVAL {
        return Err(FieldError::new(
            "path.end_time",
            format!("must be at least {MIN_INTERVAL} s after the start time {start}, got {end}"),
        ));
    }
    let path =
        ThesisCycloid::with_scale(scale, start, end).map_err(|e| FieldError::new("path", e))?;
    Ok(Box::new(path))
}

/// Refuses orientations given to an arm that reaches positions only.
fn position_only(job: &Job, model: &str) -> Result<(), FieldError> {
    let mut given = Vec::new();
    match &job.path {
        PathSpec::Line(l) => {
            if l.start.rpy.is_some() {
                given.push("path.start.rpy");
            }
            if l.end.rpy.is_some() {
                given.push("path.end.rpy");
            }
        }
        PathSpec::Corners(c) if c.rpy.is_some() => given.push("path.rpy"),
        _ => {}
    }
    if job
        .tolerances
        .as_ref()
        .is_some_and(|t| t.orientation.is_some())
    {
        given.push("tolerances.orientation");
    }
    match given.first() {
        Some(field) => Err(FieldError::new(
            *field,
            format!("the {model} arm reaches positions only: an orientation is not followed"),
        )),
        None => Ok(()),
    }
}

/// Refuses the Cartesian stage's tables on a path kind that has no Cartesian stage.
fn not_for(job: &Job, kind: &str) -> Result<(), FieldError> {
    for (field, given) in [
        ("tolerances", job.tolerances.is_some()),
        ("spline", job.spline.is_some()),
    ] {
        if given {
            return Err(FieldError::new(
                field,
                format!("a `{kind}` path has no Cartesian stage: remove [{field}]"),
            ));
        }
    }
    Ok(())
}

fn cartesian(job: &Job, path: Box<dyn CartesianPath>) -> Result<CartesianRequest, FieldError> {
    let Some(spec) = &job.tolerances else {
        return Err(FieldError::new(
            "tolerances",
            "missing: a Cartesian path needs [tolerances] with at least `position` (m)",
        ));
    };
    let (tolerances, settings) = tolerances(spec)?;
    let spline = job.spline.unwrap_or(crate::job::SplineSpec {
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
        spline: match spline.method.unwrap_or(SplineMethodSpec::Reference) {
            SplineMethodSpec::Procedure1 => SplineChoice::Procedure1,
            SplineMethodSpec::Procedure2 => SplineChoice::Procedure2,
            SplineMethodSpec::Reference => SplineChoice::Reference,
        },
        ends: match spline.ends.unwrap_or(EndsSpec::Path) {
            EndsSpec::Path => EndStates::Path,
            EndsSpec::Rest => EndStates::Rest,
        },
        checks,
        check_samples,
    })
}

/// A position or orientation tolerance: at least [`MIN_TOLERANCE`] and finite.
fn resolvable(field: &str, unit: &str, value: f64) -> Result<f64, FieldError> {
    let value = positive(field, value)?;
    if value < MIN_TOLERANCE {
        return Err(FieldError::new(
            field,
            format!(
                "must be at least {MIN_TOLERANCE:e} {unit}, got {value:e}: below that the forward kinematics' own rounding decides"
            ),
        ));
    }
    Ok(value)
}

fn tolerances(spec: &ToleranceSpec) -> Result<(Tolerances, Settings), FieldError> {
    let tolerances = Tolerances {
        position: resolvable("tolerances.position", "m", spec.position)?,
        orientation: resolvable(
            "tolerances.orientation",
            "rad",
            spec.orientation.unwrap_or(DEFAULT_ORIENTATION_TOLERANCE),
        )?,
        curvature: positive(
            "tolerances.curvature",
            spec.curvature.unwrap_or(THESIS_TOLERANCES.curvature),
        )?,
        polygon_area: positive(
            "tolerances.polygon_area",
            spec.polygon_area.unwrap_or(THESIS_TOLERANCES.polygon_area),
        )?,
        angle: positive(
            "tolerances.angle",
            spec.angle.unwrap_or(THESIS_TOLERANCES.angle),
        )?,
    };
    if tolerances.polygon_area >= 1.0 {
        return Err(FieldError::new(
            "tolerances.polygon_area",
            format!("must be below 1, got {}", tolerances.polygon_area),
        ));
    }
    let mut settings = Settings::default();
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

fn build_joints(spec: &JointsSpec, arm: &BuiltArm) -> Result<JointsRequest, FieldError> {
    let joints = arm.joints();
    let law = &spec.law;
    for (name, given) in [
        ("duration", law.duration.is_some()),
        ("start_time", law.start_time.is_some()),
    ] {
        if given {
            return Err(FieldError::new(
                format!("path.law.{name}"),
                "joint waypoints take their times from `path.times`",
            ));
        }
    }
    let blend = blend("path.law", law)?;
    if spec.times.len() < 2 {
        return Err(FieldError::new(
            "path.times",
            format!("needs at least 2 times, got {}", spec.times.len()),
        ));
    }
    if spec.waypoints.len() != spec.times.len() {
        return Err(FieldError::new(
            "path.waypoints",
            format!(
                "{} waypoints for {} times: one waypoint per time",
                spec.waypoints.len(),
                spec.times.len()
            ),
        ));
    }
    increasing("path.times", &spec.times)?;
    for (i, waypoint) in spec.waypoints.iter().enumerate() {
        let field = format!("path.waypoints[{i}]");
        if waypoint.len() != joints {
            return Err(FieldError::new(
                field,
                format!(
                    "{} angles given, the arm has {joints} joints",
                    waypoint.len()
                ),
            ));
        }
        for (j, &q) in waypoint.iter().enumerate() {
            finite(&format!("{field}[{j}]"), q)?;
        }
        check_limits(arm, waypoint).map_err(|e| FieldError::new(field, e))?;
    }
    let profiles = if law.kind == LawKind::ViaCubic {
        let trajectory = ViaPointTrajectory::with_heuristic(&spec.times, &spec.waypoints)
            .map_err(|e| FieldError::new("path", e))?;
        trajectory.into_trajectory().into_boxed()
    } else {
        let mut profiles: Vec<Box<dyn knotpath::profiles::Profile + Send + Sync>> =
            Vec::with_capacity(joints);
        for j in 0..joints {
            let mut segments = Vec::with_capacity(spec.times.len() - 1);
            for (i, w) in spec.times.windows(2).enumerate() {
                let q = (spec.waypoints[i][j], spec.waypoints[i + 1][j]);
                let segment = rest_to_rest(law.kind, (w[0], w[1]), q, blend)
                    .map_err(|e| FieldError::new("path.law", e))?
                    .ok_or_else(|| FieldError::new("path.law.kind", "not a rest-to-rest law"))?;
                segments.push(segment);
            }
            let stops = Sequence::new(segments).map_err(|e| match e {
                ProfileError::TooFew { .. } => {
                    FieldError::new("path.times", "needs at least 2 times")
                }
                e => FieldError::new("path.times", e),
            })?;
            profiles.push(Box::new(stops));
        }
        Trajectory::new(profiles).map_err(|e| FieldError::new("path.waypoints", e))?
    };
    Ok(JointsRequest {
        times: spec.times.clone(),
        waypoints: spec.waypoints.clone(),
        law: law.kind,
        profiles,
    })
}

/// Checks a waypoint against the arm's joint limits.
fn check_limits(arm: &BuiltArm, q: &[f64]) -> Result<(), knotpath::kinematics::KinematicsError> {
    fn check<A: Arm>(arm: &A, q: &[f64]) -> Result<(), knotpath::kinematics::KinematicsError> {
        let mut joints = A::Joints::default();
        joints.as_mut().copy_from_slice(q);
        arm.check_joints(&joints)
    }
    match arm {
        BuiltArm::Planar2R(a, _) => check(a, q),
        BuiltArm::Puma560(a, _) => check(a, q),
        BuiltArm::Puma560Dh(a, _) => check(a, q),
        BuiltArm::Sir1(a, _) => check(a, q),
    }
}

fn build_avoid(
    spec: &AvoidSpec,
    obstacle: Option<&ObstacleSpec>,
    arm: &BuiltArm,
) -> Result<AvoidRequest, FieldError> {
    if !matches!(arm, BuiltArm::Sir1(..)) {
        return Err(FieldError::new(
            "path.kind",
            format!(
                "an `avoid` path plans for the SIR-1 arm only (arm.model = {})",
                arm.model()
            ),
        ));
    }
    let Some(obstacle) = obstacle else {
        return Err(FieldError::new(
            "obstacle",
            "missing: an `avoid` path needs [obstacle] (distance and radius, or centre and edge)",
        ));
    };
    let start = point("path.start", &spec.start)?;
    let goal = point("path.goal", &spec.goal)?;
    let defaults = avoidance::Settings::default();
    let duration = spec.duration.unwrap_or(defaults.duration);
    if !(MIN_DURATION..=MAX_DURATION).contains(&duration) {
        return Err(FieldError::new(
            "path.duration",
            format!("must be from {MIN_DURATION} to {MAX_DURATION} s, got {duration}"),
        ));
    }
    let samples = spec.samples.unwrap_or(defaults.samples);
    if !(MIN_SAMPLES..=MAX_VIA_POINTS).contains(&samples) {
        return Err(FieldError::new(
            "path.samples",
            format!("must be from {MIN_SAMPLES} to {MAX_VIA_POINTS}, got {samples}"),
        ));
    }
    let margin = spec
        .margin
        .map(|m| {
            if m.is_finite() && (0.0..=MAX_LENGTH).contains(&m) {
                Ok(m)
            } else {
                Err(FieldError::new(
                    "path.margin",
                    format!("must be a length from 0 to {MAX_LENGTH} m, got {m}"),
                ))
            }
        })
        .transpose()?;
    let settings = avoidance::Settings {
        mode: match spec.mode.unwrap_or(AvoidModeSpec::Auto) {
            AvoidModeSpec::Auto => ModeChoice::Auto,
            AvoidModeSpec::Around => ModeChoice::Only(Mode::Around),
            AvoidModeSpec::Over => ModeChoice::Only(Mode::Over),
        },
        duration,
        samples,
        margin,
        ..defaults
    };
    Ok(AvoidRequest {
        start,
        goal,
        obstacle: build_obstacle(obstacle)?,
        settings,
    })
}

fn build_obstacle(spec: &ObstacleSpec) -> Result<Obstacle, FieldError> {
    let obstacle = match (spec.distance, spec.radius, spec.centre.as_ref(), spec.edge) {
        (Some(d), Some(r), None, None) => {
            length("obstacle.distance", d)?;
            length("obstacle.radius", r)?;
            Obstacle::paper(d, r).map_err(|e| FieldError::new("obstacle", e))?
        }
        (None, None, Some(c), Some(e)) => {
            let centre = point("obstacle.centre", c)?;
            length("obstacle.edge", e)?;
            let cube =
                avoidance::Cube::new(centre, e).map_err(|e| FieldError::new("obstacle", e))?;
            Obstacle::new(cube)
        }
        _ => {
            return Err(FieldError::new(
                "obstacle",
                "give `distance` and `radius` (the paper's placement) or `centre` and `edge` (the cube), not a mix",
            ));
        }
    };
    let sphere = obstacle.sphere();
    if sphere.axis_distance() <= sphere.radius {
        return Err(FieldError::new(
            "obstacle",
            format!(
                "the sphere (radius {} m) reaches the arm's base axis ({} m from it): the planner goes around or over a sphere beside the axis only",
                sphere.radius,
                sphere.axis_distance()
            ),
        ));
    }
    Ok(obstacle)
}

fn build_tracking(
    spec: &TrackingSpec,
    arm: &BuiltArm,
    (t0, tf): (f64, f64),
) -> Result<(Vec<StepperMotor>, TrackingSettings), FieldError> {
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
                    positive(&field("gear_ratio"), m.gear_ratio.unwrap_or(1.0))?;
                    StepperMotor::new(
                        m.steps_per_revolution,
                        m.max_speed,
                        m.max_acceleration,
                        m.max_pulse_rate,
                        m.gear_ratio.unwrap_or(1.0),
                    )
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
    check_settings(&motors, &settings, t0, tf).map_err(|e| {
        let field = match e {
            TrackingError::StepPeriodTooShort { .. } => "tracking.step_period",
            _ => "tracking",
        };
        FieldError::new(field, e)
    })?;
    Ok((motors, settings))
}
