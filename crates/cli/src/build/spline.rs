//! The `spline` law of joint waypoints (`path.law.kind = "spline"`): its fields checked, the
//! knots placed (at the waypoints' times or by chord length), and the C² cubic spline of each
//! joint built through them.

use knotpath::profiles::Trajectory;
use knotpath::splines::{CubicBoundary, InterpolatingCubic};

use crate::fields::{FieldError, MIN_INTERVAL, finite};
use crate::job::{LawKind, LawSpec, SplineBoundary, SplineKnots};

/// A `spline` law's own fields, checked: its boundary and knot placement.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct SplineLaw {
    /// The end conditions.
    pub(super) boundary: SplineBoundary,
    /// Where the knots are.
    pub(super) knots: SplineKnots,
}

/// The spline fields of `law` (at `field`, `path.law`): for `kind = "spline"` its boundary
/// and knots (defaults not-a-knot, the waypoints' times); for any other kind nothing, and
/// every spline field is refused. End velocities are refused unless the boundary is
/// clamped.
pub(super) fn spline_law(field: &str, law: &LawSpec) -> Result<Option<SplineLaw>, FieldError> {
    let given = [
        ("boundary", law.boundary.is_some()),
        ("knots", law.knots.is_some()),
        ("start_velocity", law.start_velocity.is_some()),
        ("end_velocity", law.end_velocity.is_some()),
    ];
    if law.kind != LawKind::Spline {
        return match given.iter().find(|(_, given)| *given) {
            Some((name, _)) => Err(FieldError::new(
                format!("{field}.{name}"),
                format!("only a spline law (kind = \"spline\") has a `{name}`"),
            )),
            None => Ok(None),
        };
    }
    let boundary = law.boundary.unwrap_or_default();
    if boundary != SplineBoundary::Clamped
        && let Some((name, _)) = given[2..].iter().find(|(_, given)| *given)
    {
        return Err(FieldError::new(
            format!("{field}.{name}"),
            "only a clamped spline (boundary = \"clamped\") has end velocities",
        ));
    }
    Ok(Some(SplineLaw {
        boundary,
        knots: law.knots.unwrap_or_default(),
    }))
}

/// The knot times of chord-length placement: waypoint i at t0 + (tf − t0)·Lᵢ/L, with Lᵢ the
/// cumulative Euclidean joint-space distance from the first waypoint and L the whole. The
/// waypoints are finite and at least two.
///
/// # Errors
/// A waypoint at the same joint angles as the one before (`path.waypoints[i]`), or one so
/// near it that the two times are less than [`MIN_INTERVAL`] apart.
pub(super) fn chord_length_times(
    (t0, tf): (f64, f64),
    waypoints: &[Vec<f64>],
) -> Result<Vec<f64>, FieldError> {
    let mut cumulative = Vec::with_capacity(waypoints.len());
    cumulative.push(0.0);
    let mut total = 0.0;
    for (i, pair) in waypoints.windows(2).enumerate() {
        let distance = pair[0]
            .iter()
            .zip(&pair[1])
            .map(|(a, b)| (b - a) * (b - a))
            .sum::<f64>()
            .sqrt();
        if distance == 0.0 {
            return Err(FieldError::new(
                format!("path.waypoints[{}]", i + 1),
                format!(
                    "the same angles as waypoint {i}: chord-length knots need each waypoint apart from the one before"
                ),
            ));
        }
        total += distance;
        cumulative.push(total);
    }
    let last = cumulative.len() - 1;
    let times: Vec<f64> = cumulative
        .iter()
        .enumerate()
        .map(|(i, &length)| match i {
            0 => t0,
            i if i == last => tf,
            _ => t0 + (tf - t0) * (length / total),
        })
        .collect();
    for (i, pair) in times.windows(2).enumerate() {
        if pair[1] - pair[0] < MIN_INTERVAL {
            return Err(FieldError::new(
                format!("path.waypoints[{}]", i + 1),
                format!(
                    "chord-length knots put it {} s after waypoint {i}, less than {MIN_INTERVAL} s: move it further from that waypoint or give the path more time",
                    pair[1] - pair[0]
                ),
            ));
        }
    }
    Ok(times)
}

/// Each joint's velocity at one end of a clamped spline (`field` the law's `start_velocity`
/// or `end_velocity`): one finite number per joint, rad/s; at rest if not given.
fn end_velocities(
    field: &str,
    given: Option<&[f64]>,
    joints: usize,
) -> Result<Vec<f64>, FieldError> {
    let Some(velocities) = given else {
        return Ok(vec![0.0; joints]);
    };
    if velocities.len() != joints {
        return Err(FieldError::new(
            field,
            format!(
                "{} velocities given, the arm has {joints} joints: one per joint, rad/s",
                velocities.len()
            ),
        ));
    }
    for (j, &v) in velocities.iter().enumerate() {
        finite(&format!("{field}[{j}]"), v)?;
    }
    Ok(velocities.to_vec())
}

/// The C² cubic splines of `spline` through the checked `waypoints` at the knot `times`,
/// one per joint.
///
/// # Errors
/// A clamped boundary's velocities that are not one finite number per joint (named by
/// their field); the splines crate's refusal (on `path`), which checked waypoints and times
/// do not meet.
pub(super) fn build_spline(
    spline: SplineLaw,
    law: &LawSpec,
    times: &[f64],
    waypoints: &[Vec<f64>],
    joints: usize,
) -> Result<Trajectory<InterpolatingCubic>, FieldError> {
    let built = match spline.boundary {
        SplineBoundary::NotAKnot => {
            InterpolatingCubic::trajectory(times, waypoints, CubicBoundary::NotAKnot)
        }
        SplineBoundary::Natural => {
            InterpolatingCubic::trajectory(times, waypoints, CubicBoundary::Natural)
        }
        SplineBoundary::Clamped => {
            let start = end_velocities(
                "path.law.start_velocity",
                law.start_velocity.as_deref(),
                joints,
            )?;
            let end = end_velocities("path.law.end_velocity", law.end_velocity.as_deref(), joints)?;
            InterpolatingCubic::trajectory_clamped(times, waypoints, &start, &end)
        }
    };
    built.map_err(|e| FieldError::new("path", e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chord_length_spaces_the_times_by_joint_space_distance() {
        // Steps of 3, 4 and 5 rad (round a 3-4-5 triangle): cumulative 3, 7 and 12 of 12, so
        // the times 1 + 3 and 1 + 7 in [1, 13].
        let waypoints = vec![
            vec![0.0, 0.0],
            vec![3.0, 0.0],
            vec![3.0, 4.0],
            vec![0.0, 0.0],
        ];
        let times = chord_length_times((1.0, 13.0), &waypoints).unwrap();
        assert_eq!(times, [1.0, 4.0, 8.0, 13.0]);
    }

    #[test]
    fn coincident_waypoints_are_refused_by_index() {
        let waypoints = vec![vec![0.0, 1.0], vec![0.5, 1.0], vec![0.5, 1.0]];
        let e = chord_length_times((0.0, 1.0), &waypoints).unwrap_err();
        assert_eq!(e.field, "path.waypoints[2]");
        assert!(
            e.message.contains("the same angles as waypoint 1"),
            "{}",
            e.message
        );
    }
}
