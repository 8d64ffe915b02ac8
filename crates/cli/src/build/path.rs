//! The `[path]` table (and `[obstacle]`) → the motion: a Cartesian path, joint waypoints
//! with their laws, or a SIR-1 move around an obstacle.

use knotpath::avoidance::{
    self, MAX_DURATION, MAX_VIA_POINTS, MIN_DURATION, MIN_SAMPLES, ModeChoice, Obstacle,
};
use knotpath::cartesian::thesis::{THESIS_CYCLOID_SCALE, THESIS_END_TIME, THESIS_START_TIME};
use knotpath::cartesian::{CornerPath, LinePath, ThesisCycloid};
use knotpath::profiles::{Profile, ProfileError, Sequence, Trajectory};
use knotpath::splines::ViaPointTrajectory;
use nalgebra::{Isometry3, Translation3, UnitQuaternion};

use super::spline::{build_spline, chord_length_times, spline_law};
use crate::arm::{BuiltArm, JobPath};
use crate::fields::{
    FieldError, MAX_LENGTH, MAX_TIME, MIN_INTERVAL, duration, finite, increasing, instant, length,
    one_per, point,
};
use crate::job::{
    AvoidSpec, CornersSpec, Exactly, JointsSpec, LawKind, LawSpec, LineSpec, ObstacleSpec,
    PoseSpec, SplineKnots, ThesisCycloidSpec,
};
use crate::law::rest_to_rest;
use crate::request::{AvoidRequest, JointsRequest};

fn rotation(field: &str, rpy: Option<&Exactly<f64, 3>>) -> Result<UnitQuaternion<f64>, FieldError> {
    let [r, p, y] = rpy.map_or([0.0; 3], |a| a.0);
    for (i, v) in [r, p, y].into_iter().enumerate() {
        finite(&format!("{field}[{i}]"), v)?;
    }
    Ok(UnitQuaternion::from_euler_angles(r, p, y))
}

pub(super) fn pose(field: &str, spec: &PoseSpec) -> Result<Isometry3<f64>, FieldError> {
    let p = point(&format!("{field}.position"), &spec.position)?;
    Ok(Isometry3::from_parts(
        Translation3::from(p.coords),
        rotation(&format!("{field}.rpy"), spec.rpy.as_ref())?,
    ))
}

/// The blend of a trapezoidal law (required) or nothing (refused for the other laws).
pub(super) fn blend(field: &str, law: &LawSpec) -> Result<f64, FieldError> {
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

pub(super) fn build_line(spec: &LineSpec) -> Result<JobPath, FieldError> {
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
    spline_law(field, law)?;
    let profile = rest_to_rest(law.kind, (t0, t0 + duration), (0.0, 1.0), blend)
        .map_err(|e| FieldError::new(field, e))?
        .ok_or_else(|| {
            FieldError::new(
                format!("{field}.kind"),
                format!(
                    "{} joins joint waypoints; a line takes cubic, quintic, harmonic, cycloid or trapezoidal",
                    law.kind.tag()
                ),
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

pub(super) fn build_corners(spec: &CornersSpec) -> Result<JobPath, FieldError> {
    let points = spec
        .points
        .iter()
        .enumerate()
        .map(|(i, p)| point(&format!("path.points[{i}]"), p))
        .collect::<Result<Vec<_>, _>>()?;
    one_per(
        "path.times",
        spec.times.len(),
        ("times", "time"),
        spec.points.len(),
        ("points", "point"),
    )?;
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

pub(super) fn build_cycloid(spec: &ThesisCycloidSpec) -> Result<JobPath, FieldError> {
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

pub(super) fn build_joints(spec: &JointsSpec, arm: &BuiltArm) -> Result<JointsRequest, FieldError> {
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
    let spline = spline_law("path.law", law)?;
    let chord_length = spline.is_some_and(|s| s.knots == SplineKnots::ChordLength);
    if chord_length {
        if spec.times.len() != 2 {
            return Err(FieldError::new(
                "path.times",
                format!(
                    "with knots = \"chord-length\" give the start and end times only, [t0, t_last], got {} times: the waypoints' times follow from their joint-space distances",
                    spec.times.len()
                ),
            ));
        }
        if spec.waypoints.len() < 2 {
            return Err(FieldError::new(
                "path.waypoints",
                format!("needs at least 2 waypoints, got {}", spec.waypoints.len()),
            ));
        }
    } else {
        if spec.times.len() < 2 {
            return Err(FieldError::new(
                "path.times",
                format!("needs at least 2 times, got {}", spec.times.len()),
            ));
        }
        one_per(
            "path.waypoints",
            spec.waypoints.len(),
            ("waypoints", "waypoint"),
            spec.times.len(),
            ("times", "time"),
        )?;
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
        arm.check_joints(waypoint)
            .map_err(|e| FieldError::new(field, e))?;
    }
    let times = if chord_length {
        chord_length_times((spec.times[0], spec.times[1]), &spec.waypoints)?
    } else {
        spec.times.clone()
    };
    let profiles = if let Some(spline) = spline {
        build_spline(spline, law, &times, &spec.waypoints, joints)?.into_boxed()
    } else if law.kind == LawKind::ViaCubic {
        let trajectory = ViaPointTrajectory::with_heuristic(&spec.times, &spec.waypoints)
            .map_err(|e| FieldError::new("path", e))?;
        trajectory.into_trajectory().into_boxed()
    } else {
        let mut profiles: Vec<Box<dyn Profile + Send + Sync>> = Vec::with_capacity(joints);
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
        times,
        waypoints: spec.waypoints.clone(),
        law: law.kind,
        profiles,
    })
}

pub(super) fn build_avoid(
    spec: &AvoidSpec,
    obstacle: Option<&ObstacleSpec>,
    arm: &BuiltArm,
) -> Result<AvoidRequest, FieldError> {
    if arm.sir1().is_none() {
        return Err(FieldError::new(
            "path.kind",
            format!(
                "an `avoid` path plans for the SIR-1 arm only (arm.model = {})",
                arm.model().tag()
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
        mode: spec.mode.unwrap_or(ModeChoice::Auto),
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
