//! Running a [`Request`]: the reachability check, the planner for its kind of motion, and
//! what comes out of it (one profile per joint, the knot table, the report).

use std::fmt::Write as _;

use knotpath::avoidance::{Adjustment, plan_points};
use knotpath::cartesian::{
    CartesianError, CartesianPath, Deviation, JointPeak, NEAR_SINGULARITY, SINGULARITY_NOTE_MARGIN,
    SingularityPass, TaskTarget, approximate, knot_times, path_joint_motion, segment_by_curvature,
};
use knotpath::kinematics::{Arm, Planar2R, exceeds};
use knotpath::pipeline::{OutputChecks, Pipeline, PipelineError};
use knotpath::profiles::{Profile, Trajectory};
use knotpath::tracking::{StepperMotor, TrackingSettings, track};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use crate::build::{
    AvoidRequest, BuiltArm, CartesianRequest, FieldError, JointsRequest, Motion, Request,
};

/// Instants at which `check` and `plan` try the inverse kinematics along a Cartesian path
/// before planning (intervals; the ends included).
pub const REACH_SAMPLES: usize = 256;

/// Instants inside each of the [`REACH_SAMPLES`] intervals at which `check` and `plan` also
/// differentiate the path's inverse kinematics, for the joint rates it needs and its nearest
/// singularity (1,025 instants in all, and as many inside each interval of the Cartesian
/// stage's knots).
pub const RATE_SAMPLES: usize = 3;

/// One row of the knot table: a knot of a Cartesian path, a waypoint or a via point.
#[derive(Debug, Clone, PartialEq)]
pub struct KnotRow {
    /// Time, s.
    pub time: f64,
    /// The tip (tool) position, m.
    pub position: Vector3<f64>,
    /// The tip orientation.
    pub rotation: UnitQuaternion<f64>,
    /// The joint angles, rad.
    pub joints: Vec<f64>,
    /// What the planner did at this point (via points of an `avoid` path).
    pub note: Option<String>,
}

/// What every exported sample of a Cartesian path is checked against: the path itself, by
/// the arm's forward kinematics, within the tolerances.
pub struct PathCheck {
    /// The path.
    pub path: Box<dyn CartesianPath>,
    /// The arm.
    pub arm: BuiltArm,
    /// The tolerances: position (m) and, for an arm that controls it, orientation (rad).
    pub tolerance: Deviation,
}

impl PathCheck {
    /// How far the arm at joints `q` is from the path's pose at `t` (the orientation 0 for
    /// an arm that reaches positions only).
    #[must_use]
    pub fn deviation(&self, t: f64, q: &[f64]) -> Deviation {
        fn of<A: Arm>(arm: &A, q: &[f64], pose: &Isometry3<f64>) -> Deviation
        where
            A::Target: TaskTarget,
        {
            let mut joints = A::Joints::default();
            for (j, v) in joints.as_mut().iter_mut().zip(q) {
                *j = *v;
            }
            arm.forward(&joints).deviation(pose)
        }
        let pose = self.path.pose(t);
        crate::build::each_arm!(&self.arm, a => of(a, q, &pose))
    }
}

/// A planned job.
pub struct Planned {
    /// One profile per joint: position, velocity and acceleration at any time.
    pub profiles: Trajectory,
    /// For a Cartesian path whose tolerances are enforced, the check of every exported
    /// sample against it.
    pub path_check: Option<PathCheck>,
    /// The knot table.
    pub knots: Vec<KnotRow>,
    /// The report, one line per fact.
    pub report: String,
}

impl Planned {
    /// The trajectory's interval: the earliest start and the latest end of the joints.
    #[must_use]
    pub fn interval(&self) -> (f64, f64) {
        (self.profiles.start_time(), self.profiles.end_time())
    }
}

/// A planning failure: the job is valid but the planner could not meet it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PlanFailure {
    /// The stage that failed.
    pub stage: &'static str,
    /// The job field the failure is about, where one is (`path` for a path the arm cannot
    /// follow between the instants `check` tries).
    pub field: Option<&'static str>,
    /// Why.
    pub message: String,
}

impl std::fmt::Display for PlanFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.field {
            Some(field) => write!(
                f,
                "{} failed on field `{field}`: {}",
                self.stage, self.message
            ),
            None => write!(f, "{} failed: {}", self.stage, self.message),
        }
    }
}

impl std::error::Error for PlanFailure {}

/// Why a request did not plan.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PlanError {
    /// A value the checks before planning refuse (an unreachable path).
    Field(FieldError),
    /// The planner failed.
    Failure(PlanFailure),
}

impl std::fmt::Display for PlanError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Field(e) => e.fmt(f),
            Self::Failure(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for PlanError {}

impl From<FieldError> for PlanError {
    fn from(e: FieldError) -> Self {
        Self::Field(e)
    }
}

fn failure(stage: &'static str, e: impl std::fmt::Display) -> PlanError {
    PlanError::Failure(PlanFailure {
        stage,
        field: None,
        message: e.to_string(),
    })
}

/// The checks `knotpath check` makes beyond the job's values: that the arm reaches a
/// Cartesian path at [`REACH_SAMPLES`] + 1 instants in its configuration, and the ends of an
/// `avoid` path in some configuration.
///
/// # Errors
/// A [`FieldError`] on `path` saying where the arm cannot reach.
pub fn check_reach(request: &Request) -> Result<(), FieldError> {
    match &request.motion {
        Motion::Cartesian(c) => {
            // The segmentation needs the curvature on its grid (a stationary point there, such
            // as the cycloid's cusp at t = 0, leaves it undefined).
            segment_by_curvature(&*c.path, c.tolerances.curvature, c.settings.divisor)
                .map_err(|e| FieldError::new("path", e))?;
            crate::build::each_arm!(&request.arm, (a, configuration) => {
                let configuration = *configuration;
                reach(a, configuration, &*c.path, &knot_instants(a, configuration, c))?;
                // The path's own joint motion at its ends, as the plan takes it.
                c.ends
                    .for_path(a, configuration, &*c.path)
                    .map(|_| ())
                    .map_err(|e| {
                        FieldError::new(
                            "path",
                            format!(
                                "{e} (in a job: move the path's end away from the singularity or the corner, or set [spline] ends = \"rest\" where the path starts and ends at rest)"
                            ),
                        )
                    })
            })
        }
        // The waypoints' limits were checked when the request was built; their laws' rates
        // are checked at the instants the export samples.
        Motion::Joints(j) => law_rates(&request.arm, &j.profiles, request.rate),
        Motion::Avoid(request_avoid) => match &request.arm {
            BuiltArm::Sir1(arm, _) => {
                for (field, point) in [
                    ("path.start", request_avoid.start),
                    ("path.goal", request_avoid.goal),
                ] {
                    if arm.inverse_all(&point).is_empty() {
                        let e = arm
                            .inverse(&point, Default::default())
                            .err()
                            .map_or_else(|| "no solution".to_owned(), |e| e.to_string());
                        return Err(FieldError::new(
                            field,
                            format!(
                                "the arm cannot reach ({}, {}, {}) m: {e}",
                                point.x, point.y, point.z
                            ),
                        ));
                    }
                }
                Ok(())
            }
            _ => Err(FieldError::new(
                "path.kind",
                "an `avoid` path needs the SIR-1 arm",
            )),
        },
    }
}

/// The laws of joint waypoints against the arm's velocity and acceleration limits, at the
/// instants the export will sample.
fn law_rates(arm: &BuiltArm, profiles: &Trajectory, rate: f64) -> Result<(), FieldError> {
    let (velocity, acceleration) = (arm.velocity_limits(), arm.acceleration_limits());
    let grid = profiles
        .sample_grid(rate)
        .map_err(|e| FieldError::new("output.rate", e))?;
    for t in grid.instants() {
        for (j, p) in profiles.iter().enumerate() {
            let s = p.state(t);
            for (name, value, limit) in [
                ("velocity", s.velocity, velocity.get(j)),
                ("acceleration", s.acceleration, acceleration.get(j)),
            ] {
                if let Some(&limit) = limit
                    && exceeds(value.abs(), limit * (1.0 + crate::export::RATE_SLACK))
                {
                    return Err(FieldError::new(
                        "path.law",
                        format!(
                            "joint {}'s {name} reaches {value} at t = {t} s, beyond its limit of {limit} (rad/s, rad/s^2): give the waypoints more time",
                            j + 1
                        ),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// The times of the knots the Cartesian stage places, as `plan` will place them: dense where
/// the path's joint motion bends (a short corner blend, say, which the [`REACH_SAMPLES`] grid
/// may step over). Empty where the stage fails: `plan` reports that failure (exit code 4).
fn knot_instants<A>(arm: &A, configuration: A::Configuration, c: &CartesianRequest) -> Vec<f64>
where
    A: Arm,
    A::Target: TaskTarget,
{
    approximate(arm, configuration, &*c.path, &c.tolerances, &c.settings)
        .map(|a| knot_times(&a.knots))
        .unwrap_or_default()
}

/// The sorted union of two sorted lists of instants, each instant once.
fn merge_instants(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut all: Vec<f64> = a.iter().chain(b).copied().collect();
    all.sort_by(f64::total_cmp);
    all.dedup();
    all
}

/// Tries the inverse kinematics at the [`REACH_SAMPLES`] + 1 instants, then the path's joint
/// motion ([`rates`]) on those instants merged with the Cartesian stage's `knots`.
fn reach<A>(
    arm: &A,
    configuration: A::Configuration,
    path: &dyn CartesianPath,
    knots: &[f64],
) -> Result<(), FieldError>
where
    A: Arm,
    A::Target: TaskTarget,
{
    let times = reach_times(path);
    for &t in &times {
        let pose = path.pose(t);
        let p = pose.translation.vector;
        let target = A::Target::from_pose(&pose, t).map_err(|e| FieldError::new("path", e))?;
        arm.inverse(&target, configuration).map_err(|e| {
            FieldError::new(
                "path",
                format!(
                    "the arm cannot reach the path at t = {t} s, position ({:.6}, {:.6}, {:.6}) m, in the configuration {configuration:?}: {e}{}",
                    p.x,
                    p.y,
                    p.z,
                    pose_singularity_note(arm, &target),
                ),
            )
        })?;
    }
    rates(arm, configuration, path, &merge_instants(&times, knots))
}

/// "; the pose there is at the … singularity (margin …)" where some solution of the inverse
/// kinematics at `target` has a margin below [`SINGULARITY_NOTE_MARGIN`]: there the inverse
/// kinematics' choice of the free joints (θ4 at the wrist's, say) may be what leaves a limit.
fn pose_singularity_note<A: Arm>(arm: &A, target: &A::Target) -> String {
    arm.inverse_all(target)
        .iter()
        .filter_map(|q| arm.singularity_margins(q).nearest())
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .filter(|&(_, margin)| margin < SINGULARITY_NOTE_MARGIN)
        .map_or_else(String::new, |(singularity, margin)| {
            format!(
                "; the pose there is {} the {} singularity (margin {margin:.3e}): move the path away from it",
                if margin < NEAR_SINGULARITY {
                    "at"
                } else {
                    "near"
                },
                singularity.name()
            )
        })
}

/// The [`REACH_SAMPLES`] + 1 instants at which the reach is tried, the path's ends included.
fn reach_times(path: &dyn CartesianPath) -> Vec<f64> {
    let (t0, tf) = (path.start_time(), path.end_time());
    (0..=REACH_SAMPLES)
        .map(|k| {
            if k == REACH_SAMPLES {
                tf
            } else {
                t0 + (tf - t0) * (k as f64 / REACH_SAMPLES as f64)
            }
        })
        .collect()
}

/// The joint motion the path needs (its inverse kinematics differentiated at `times`, and
/// at [`RATE_SAMPLES`] instants inside each of their intervals): refused where it passes through or
/// within [`NEAR_SINGULARITY`] of a singularity, or needs a joint velocity or acceleration
/// beyond the arm's limits (no spline that follows the path can keep within them).
fn rates<A>(
    arm: &A,
    configuration: A::Configuration,
    path: &dyn CartesianPath,
    times: &[f64],
) -> Result<(), FieldError>
where
    A: Arm,
    A::Target: TaskTarget,
{
    let motion = path_joint_motion(arm, configuration, path, times, RATE_SAMPLES)
        .map_err(|e| FieldError::new("path", e))?;
    let nearest = motion.nearest_singularity();
    if let Some(pass) = nearest.filter(SingularityPass::is_near) {
        return Err(FieldError::new(
            "path",
            format!(
                "the path passes {} the {} singularity at t = {} s (margin {:.3e}, below {NEAR_SINGULARITY}): it would need {}; move it away from the singularity",
                if pass.margin == 0.0 {
                    "through"
                } else {
                    "near"
                },
                pass.singularity.name(),
                pass.time,
                pass.margin,
                rates_needed(&motion.velocity),
            ),
        ));
    }
    if let Some(jump) = motion.jump {
        return Err(FieldError::new("path", jump.error()));
    }
    let note = nearest.filter(|p| p.margin < SINGULARITY_NOTE_MARGIN);
    for (name, unit, peaks, limits) in [
        (
            "a velocity of",
            "rad/s",
            &motion.velocity,
            arm.velocity_limits(),
        ),
        (
            "an acceleration of",
            "rad/s^2",
            &motion.acceleration,
            arm.acceleration_limits(),
        ),
    ] {
        for (j, (peak, &limit)) in peaks.iter().zip(limits).enumerate() {
            if exceeds(peak.value.abs(), limit) {
                return Err(FieldError::new(
                    "path",
                    format!(
                        "the path needs joint {} at {name} {} {unit} at t = {} s, beyond its limit of {limit} {unit}{}: slow the path's time law or move it",
                        j + 1,
                        peak.value,
                        peak.time,
                        singularity_note(note),
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// "joint 1 at … rad/s at t = … s, …" for every joint.
fn rates_needed(peaks: &[JointPeak]) -> String {
    peaks
        .iter()
        .enumerate()
        .map(|(j, p)| {
            format!(
                "joint {} at {:.4e} rad/s (t = {} s)",
                j + 1,
                p.value,
                p.time
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// "; it passes near the … singularity …" where one is near.
fn singularity_note(pass: Option<SingularityPass>) -> String {
    pass.map_or_else(String::new, |p| {
        format!(
            "; it passes near the {} singularity at t = {} s (margin {:.3e})",
            p.singularity.name(),
            p.time,
            p.margin
        )
    })
}

/// Plans a request.
///
/// # Errors
/// [`PlanError::Field`] for a path the arm cannot reach, [`PlanError::Failure`] for a stage
/// that failed.
pub fn plan(request: Request) -> Result<Planned, PlanError> {
    check_reach(&request)?;
    let tracking = request.tracking.as_ref();
    let arm = &request.arm;
    match request.motion {
        Motion::Cartesian(c) => {
            crate::build::each_arm!(arm, (a, k) => plan_cartesian(a, *k, c, tracking, arm))
        }
        Motion::Joints(j) => plan_joints(&request.arm, j, tracking),
        Motion::Avoid(a) => match &request.arm {
            BuiltArm::Sir1(arm, _) => plan_avoid(arm, &a, tracking),
            _ => Err(FieldError::new("path.kind", "an `avoid` path needs the SIR-1 arm").into()),
        },
    }
}

/// The pipeline on a Cartesian path; `built` is the same arm, for the tip orientation of a
/// position-only arm's knots.
fn plan_cartesian<A>(
    arm: &A,
    configuration: A::Configuration,
    request: CartesianRequest,
    tracking: Option<&(Vec<StepperMotor>, TrackingSettings)>,
    built: &BuiltArm,
) -> Result<Planned, PlanError>
where
    A: Arm,
    A::Target: TaskTarget,
{
    let mut pipeline = Pipeline::new(arm, configuration, &*request.path, request.tolerances)
        .settings(request.settings)
        .spline(request.spline)
        .end_states(request.ends.clone())
        .checks(request.checks)
        .check_samples(request.check_samples);
    if let Some((motors, settings)) = tracking {
        pipeline = pipeline.motors(motors, *settings);
    }
    let plan = pipeline.plan().map_err(|e| match e {
        // The path, not the planner: the arm cannot follow it between the instants the
        // reach check tried, or it stops where it must move.
        PipelineError::Cartesian(
            e @ (CartesianError::Kinematics { .. }
            | CartesianError::JointJump { .. }
            | CartesianError::Stationary { .. }
            | CartesianError::NonFinitePath { .. }
            | CartesianError::OffPlane { .. }),
        ) => PlanError::Failure(PlanFailure {
            stage: "the knot placement",
            field: Some("path"),
            message: e.to_string(),
        }),
        // The path itself, found between the instants the check tries.
        e @ PipelineError::NearSingularity { .. } => PlanError::Failure(PlanFailure {
            stage: "the pipeline",
            field: Some("path"),
            message: e.to_string(),
        }),
        e @ PipelineError::Cartesian(
            CartesianError::TooManyKnots { .. } | CartesianError::KnotCapReached { .. },
        ) => PlanError::Failure(PlanFailure {
            stage: "the pipeline",
            field: Some("tolerances.max_knots"),
            message: e.to_string(),
        }),
        e @ PipelineError::ToleranceNotMet { .. } => PlanError::Failure(PlanFailure {
            stage: "the pipeline",
            field: Some("tolerances"),
            message: e.to_string(),
        }),
        e => failure("the pipeline", e),
    })?;
    let knots = plan
        .knots
        .iter()
        .map(|k| KnotRow {
            time: k.time,
            position: k.pose.translation.vector,
            // The path's orientation where the arm follows it; a position-only arm's own.
            rotation: if A::Target::ORIENTED {
                k.pose.rotation
            } else {
                tip_pose(built, k.joints.as_ref()).rotation
            },
            joints: k.joints.as_ref().to_vec(),
            note: None,
        })
        .collect();
    let report = plan.report.to_string();
    let path_check = (request.checks == OutputChecks::Enforce).then(|| PathCheck {
        path: request.path,
        arm: built.clone(),
        tolerance: Deviation {
            position: request.tolerances.position,
            orientation: if A::Target::ORIENTED {
                request.tolerances.orientation
            } else {
                f64::INFINITY
            },
        },
    });
    Ok(Planned {
        profiles: plan.splines.into_boxed(),
        path_check,
        knots,
        report,
    })
}

/// The tip pose of joint vector `q`.
fn tip_pose(arm: &BuiltArm, q: &[f64]) -> Isometry3<f64> {
    fn joints<const N: usize>(q: &[f64]) -> [f64; N] {
        let mut out = [0.0; N];
        for (o, v) in out.iter_mut().zip(q) {
            *o = *v;
        }
        out
    }
    match arm {
        BuiltArm::Planar2R(a, _) => planar_pose(a, &joints(q)),
        BuiltArm::Puma560(a, _) => a.forward(&joints(q)),
        BuiltArm::Puma560Dh(a, _) => Arm::forward(a, &joints(q)),
        BuiltArm::Sir1(a, _) => a.tip_frame(&joints(q)),
    }
}

fn planar_pose(arm: &Planar2R, q: &[f64; 2]) -> Isometry3<f64> {
    let pose = arm.pose(q);
    Isometry3::from_parts(
        Translation3::new(pose.translation.x, pose.translation.y, 0.0),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), pose.rotation.angle()),
    )
}

fn plan_joints(
    arm: &BuiltArm,
    request: JointsRequest,
    tracking: Option<&(Vec<StepperMotor>, TrackingSettings)>,
) -> Result<Planned, PlanError> {
    let knots = request
        .times
        .iter()
        .zip(&request.waypoints)
        .map(|(&time, q)| {
            let pose = tip_pose(arm, q);
            KnotRow {
                time,
                position: pose.translation.vector,
                rotation: pose.rotation,
                joints: q.clone(),
                note: None,
            }
        })
        .collect();
    let mut report = String::new();
    let (t0, tf) = (
        request.times.first().copied().unwrap_or(0.0),
        request.times.last().copied().unwrap_or(0.0),
    );
    let _ = writeln!(
        report,
        "joint waypoints: {} waypoints over [{t0}, {tf}] s, law {:?}",
        request.waypoints.len(),
        request.law
    );
    track_into(&mut report, &request.profiles, tracking)?;
    Ok(Planned {
        profiles: request.profiles,
        path_check: None,
        knots,
        report,
    })
}

fn plan_avoid(
    arm: &knotpath::kinematics::Sir1,
    request: &AvoidRequest,
    tracking: Option<&(Vec<StepperMotor>, TrackingSettings)>,
) -> Result<Planned, PlanError> {
    let plan = plan_points(
        arm,
        &request.obstacle,
        &request.start,
        &request.goal,
        &request.settings,
    )
    .map_err(|e| failure("obstacle avoidance", e))?;
    let knots = plan
        .via_points
        .iter()
        .map(|v| {
            let pose = arm.tip_frame(&v.joints);
            KnotRow {
                time: v.time,
                position: pose.translation.vector,
                rotation: pose.rotation,
                joints: v.joints.to_vec(),
                note: Some(
                    match v.adjustment {
                        Adjustment::Kept => "kept",
                        Adjustment::Around => "around",
                        Adjustment::Over { .. } => "over",
                    }
                    .to_owned(),
                ),
            }
        })
        .collect();
    let mut report = String::new();
    let _ = writeln!(
        report,
        "obstacle avoidance: mode {}, {} via points{}, configurations {}",
        plan.mode.map_or_else(
            || "none (the straight path is clear)".to_owned(),
            |m| m.to_string()
        ),
        plan.via_points.len(),
        if plan.held {
            ", one raised pose held"
        } else {
            ""
        },
        plan.configurations.map_or_else(
            || "as given".to_owned(),
            |[s, g]| format!("{} to {}", sir1_configuration(s), sir1_configuration(g)),
        ),
    );
    let (link, straight) = plan.straight.min_sphere();
    let _ = writeln!(
        report,
        "straight path: nearest the sphere {:.6} m (link {}) at t = {:.6} s",
        straight.value,
        link + 1,
        straight.time
    );
    let _ = writeln!(report, "planned path: {}", plan.verification);
    let profiles = plan.trajectory.trajectory().clone().into_boxed();
    track_into(&mut report, &profiles, tracking)?;
    Ok(Planned {
        profiles,
        path_check: None,
        knots,
        report,
    })
}

fn sir1_configuration(c: knotpath::kinematics::Sir1Configuration) -> String {
    use knotpath::kinematics::{Elbow, Facing};
    let facing = match c.facing {
        Facing::Front => "front",
        Facing::Back => "back",
    };
    let elbow = match c.elbow {
        Elbow::Up => "elbow up",
        Elbow::Down => "elbow down",
    };
    format!("{facing}, {elbow}")
}

/// Tracks `profiles` with the motors, if any, and adds one line per joint to the report.
fn track_into(
    report: &mut String,
    profiles: &Trajectory,
    tracking: Option<&(Vec<StepperMotor>, TrackingSettings)>,
) -> Result<(), PlanError> {
    let Some((motors, settings)) = tracking else {
        return Ok(());
    };
    let tracked = track(profiles.joints(), motors, settings).map_err(|e| failure("tracking", e))?;
    for (j, joint) in tracked.joints.iter().enumerate() {
        let _ = writeln!(report, "motor {}: {}", j + 1, joint.report);
    }
    Ok(())
}
