//! Running a [`Request`]: the reachability check, the planner for its kind of motion, and
//! what comes out of it (one profile per joint, the knot table, the report).

use std::fmt::Write as _;
use std::sync::Arc;

use knotpath::avoidance::{Adjustment, plan_points};
use knotpath::cartesian::{CartesianPath, Deviation};
use knotpath::kinematics::{Arm, exceeds};
use knotpath::pipeline::OutputChecks;
use knotpath::pipeline::{TimingSummary, motor_rate_limits, timing_limits};
use knotpath::profiles::Trajectory;
use knotpath::timing::{TimeScaling, TimingOptions, time_optimal_with};
use knotpath::tracking::track;

use crate::arm::{BuiltArm, JobArm, JobPath, Motors};
pub use crate::arm::{RATE_SAMPLES, REACH_SAMPLES};
use crate::fields::FieldError;
pub use crate::outcome::{KnotRow, PlanError, PlanFailure};
use crate::outcome::{RATE_SLACK, failure};
use crate::request::{AvoidRequest, JointsRequest, Motion, Request};

/// What every exported sample of a Cartesian path is checked against: the path itself, by
/// the arm's forward kinematics, within the tolerances.
pub struct PathCheck {
    /// The path.
    pub path: JobPath,
    /// The arm, in its configuration.
    pub arm: Arc<dyn JobArm>,
    /// The tolerances: position (m) and, for an arm that controls it, orientation (rad).
    pub tolerance: Deviation,
    /// With a time scaling, the path's own time at each time of the trajectory: the
    /// deviation is measured against the path at the same path parameter.
    pub time_map: Option<TimeScaling>,
}

impl PathCheck {
    /// How far the arm at joints `q` is from the path's pose at `t` (the orientation 0 for
    /// an arm that reaches positions only).
    #[must_use]
    pub fn deviation(&self, t: f64, q: &[f64]) -> Deviation {
        let tau = self.time_map.as_ref().map_or(t, |m| m.path_time(t));
        let pose = self.path.pose(tau);
        self.arm.deviation(&pose, q).unwrap_or(Deviation {
            position: f64::NAN,
            orientation: f64::NAN,
        })
    }
}

/// A planned job.
pub struct JobPlan {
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

impl JobPlan {
    /// The trajectory's interval: the earliest start and the latest end of the joints.
    #[must_use]
    pub fn interval(&self) -> (f64, f64) {
        (self.profiles.start_time(), self.profiles.end_time())
    }
}

/// The checks `knotpath check` makes beyond the job's values: that the arm reaches a
/// Cartesian path at [`REACH_SAMPLES`] + 1 instants in its configuration, and the ends of an
/// `avoid` path in some configuration.
///
/// # Errors
/// A [`FieldError`] on `path` saying where the arm cannot reach.
pub fn check_reach(request: &Request) -> Result<(), FieldError> {
    match &request.motion {
        Motion::Cartesian(c) => request.arm.object().check_cartesian(c),
        // The waypoints' limits were checked when the request was built; their laws' rates
        // are checked at the instants the export samples.
        // Time-scaled, the waypoints' own law is replaced: its rates are not the export's.
        Motion::Joints(_) if request.timing.is_some() => Ok(()),
        Motion::Joints(j) => law_rates(&request.arm, &j.profiles, request.rate),
        Motion::Avoid(request_avoid) => match request.arm.sir1() {
            Some(arm) => {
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
            None => Err(FieldError::new(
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
                    && exceeds(value.abs(), limit * (1.0 + RATE_SLACK))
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

/// Plans a request.
///
/// # Errors
/// [`PlanError::Field`] for a path the arm cannot reach, [`PlanError::Failure`] for a stage
/// that failed.
pub fn plan(request: Request) -> Result<JobPlan, PlanError> {
    let tracking = request.tracking.as_ref();
    let timing = request.timing.as_ref();
    let arm = &request.arm;
    if !matches!(request.motion, Motion::Cartesian(_)) {
        check_reach(&request)?;
    }
    let mut plan = match request.motion {
        Motion::Cartesian(c) => {
            // The path's checks (`check_reach`'s) and its plan at once (rayon's pool), as
            // neither needs the other: the checks' refusal, if any, is what is reported.
            let (checked, planned) = rayon::join(
                || arm.object().check_cartesian(&c),
                || arm.object().plan_cartesian(&c, tracking),
            );
            checked?;
            let planned = planned?;
            let path_check = (c.checks == OutputChecks::Enforce).then(|| PathCheck {
                path: c.path,
                arm: Arc::clone(arm.object()),
                tolerance: Deviation {
                    position: c.tolerances.position,
                    orientation: if arm.oriented() {
                        c.tolerances.orientation
                    } else {
                        f64::INFINITY
                    },
                },
                time_map: planned.time_map,
            });
            JobPlan {
                profiles: planned.profiles,
                path_check,
                knots: planned.knots,
                report: planned.report,
            }
        }
        Motion::Joints(j) => plan_joints(arm, j, tracking, timing)?,
        Motion::Avoid(a) => match arm.sir1() {
            Some(sir1) => plan_avoid(arm, sir1, &a, tracking, timing)?,
            None => {
                return Err(
                    FieldError::new("path.kind", "an `avoid` path needs the SIR-1 arm").into(),
                );
            }
        },
    };
    if timing.is_some() {
        // The time-scaled motion has its own span: the export's cap, again.
        let (t0, tf) = plan.interval();
        let samples = knotpath::profiles::SampleGrid::new(t0, tf, request.rate)
            .map_err(|e| FieldError::new("output.rate", e))?
            .count();
        if samples > crate::build::MAX_SAMPLES {
            return Err(FieldError::new(
                "output.rate",
                format!(
                    "{} Hz over the time-scaled [{t0}, {tf}] s gives {samples} samples, more than {}",
                    request.rate,
                    crate::build::MAX_SAMPLES
                ),
            )
            .into());
        }
    }
    let _ = writeln!(
        plan.report,
        "duration: {} s ({})",
        plan.profiles.duration(),
        if timing.is_some() {
            "time-optimal within the limits"
        } else {
            "the path's own time law"
        }
    );
    Ok(plan)
}

/// `profiles` time-scaled within the arm's velocity and acceleration limits, the motors'
/// where lower ([`timing_limits`]), with the summary in the report. `breakpoints` are the times where the law's pieces join (the waypoints'),
/// put on the grid.
fn time_scaled(
    arm: &BuiltArm,
    profiles: Trajectory,
    breakpoints: &[f64],
    options: &TimingOptions,
    tracking: Option<&Motors>,
    report: &mut String,
) -> Result<Trajectory, PlanError> {
    let motors = tracking
        .map(|(motors, settings)| motor_rate_limits(motors, settings))
        .transpose()
        .map_err(|e| failure("the time scaling", e))?;
    let (limits, sources) = timing_limits(
        &arm.velocity_limits(),
        &arm.acceleration_limits(),
        profiles.len(),
        motors.as_deref(),
    )
    .map_err(|e| {
        FieldError::new(
            "timing.mode",
            format!("{e} (the arm gives none; add [tracking] motors)"),
        )
    })?;
    let scaling =
        time_optimal_with(&profiles, &limits, breakpoints, &[], options).map_err(|e| {
            PlanError::Failure(PlanFailure {
                stage: "the time scaling",
                field: Some("timing"),
                message: e.to_string(),
            })
        })?;
    let summary = TimingSummary::new(&scaling, limits, sources, profiles.duration());
    let _ = write!(report, "{summary}");
    let timed = scaling
        .apply(profiles)
        .map_err(|e| failure("the time scaling", e))?;
    Ok(timed.into_boxed())
}

fn plan_joints(
    arm: &BuiltArm,
    request: JointsRequest,
    tracking: Option<&Motors>,
    timing: Option<&TimingOptions>,
) -> Result<JobPlan, PlanError> {
    let knots = request
        .times
        .iter()
        .zip(&request.waypoints)
        .map(|(&time, q)| {
            let pose = arm
                .tool_pose(q)
                .map_err(|e| FieldError::new("path.waypoints", e))?;
            Ok(KnotRow {
                time,
                position: pose.translation.vector,
                rotation: pose.rotation,
                joints: q.clone(),
                note: None,
            })
        })
        .collect::<Result<_, FieldError>>()?;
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
    let profiles = match timing {
        Some(options) => time_scaled(
            arm,
            request.profiles,
            &request.times,
            options,
            tracking,
            &mut report,
        )?,
        None => request.profiles,
    };
    track_into(&mut report, &profiles, tracking)?;
    Ok(JobPlan {
        profiles,
        path_check: None,
        knots,
        report,
    })
}

fn plan_avoid(
    built: &BuiltArm,
    arm: &knotpath::kinematics::Sir1,
    request: &AvoidRequest,
    tracking: Option<&Motors>,
    timing: Option<&TimingOptions>,
) -> Result<JobPlan, PlanError> {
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
    let mut profiles = plan.trajectory.trajectory().clone().into_boxed();
    if let Some(options) = timing {
        let times: Vec<f64> = plan.via_points.iter().map(|v| v.time).collect();
        profiles = time_scaled(built, profiles, &times, options, tracking, &mut report)?;
    }
    track_into(&mut report, &profiles, tracking)?;
    Ok(JobPlan {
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
    tracking: Option<&Motors>,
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
