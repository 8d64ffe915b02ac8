//! The arm's limits checked on the splines: each joint's exact position range against its
//! joint limits, its exact peak velocity and acceleration against its velocity and
//! acceleration limits.

use knotpath_cartesian::{JointPeak, PathJointMotion, SINGULARITY_NOTE_MARGIN};
use knotpath_kinematics::{Arm, exceeds};

use super::{JointSpline, PipelineError, Quantity};

/// How far past a joint's position limit a spline may reach and still pass, rad: the
/// rounding of a spline through a knot that lies on the limit.
pub const LIMIT_SLACK: f64 = 1e-9;

/// The first joint (in order position, velocity, acceleration within each joint) whose spline
/// passes one of `arm`'s limits, as [`PipelineError::LimitExceeded`], with the path's own
/// need (`motion`) where it passes the limit too, and the nearest singularity where it is
/// near. The velocity and acceleration only with `rates` (a time-scaled plan replaces the
/// splines' own timing), from `peaks` (each joint's exact peak velocity and acceleration).
pub(crate) fn check<A: Arm>(
    arm: &A,
    splines: &[JointSpline],
    peaks: &[[knotpath_splines::Peak; 2]],
    motion: &PathJointMotion,
    rates: bool,
) -> Result<(), PipelineError> {
    let singularity = motion
        .nearest_singularity()
        .filter(|s| s.margin < SINGULARITY_NOTE_MARGIN);
    let exceeded = |joint, quantity, peak: knotpath_splines::Peak, limit: f64, path| {
        PipelineError::LimitExceeded {
            joint,
            quantity,
            time: peak.time,
            value: peak.value,
            limit,
            path,
            singularity,
        }
    };
    for (joint, (spline, peaks)) in splines.iter().zip(peaks).enumerate() {
        if let Some(limits) = arm.limits().get(joint) {
            let (low, high) = spline.range(0);
            if exceeds(-low.value, -(limits.lower - LIMIT_SLACK)) {
                return Err(exceeded(joint, Quantity::Position, low, limits.lower, None));
            }
            if exceeds(high.value, limits.upper + LIMIT_SLACK) {
                return Err(exceeded(
                    joint,
                    Quantity::Position,
                    high,
                    limits.upper,
                    None,
                ));
            }
        }
        if !rates {
            continue;
        }
        for (quantity, peak, limits, path) in [
            (
                Quantity::Velocity,
                peaks[0],
                arm.velocity_limits(),
                &motion.velocity,
            ),
            (
                Quantity::Acceleration,
                peaks[1],
                arm.acceleration_limits(),
                &motion.acceleration,
            ),
        ] {
            let Some(&limit) = limits.get(joint) else {
                continue;
            };
            if exceeds(peak.value.abs(), limit) {
                let own = path
                    .get(joint)
                    .copied()
                    .filter(|p: &JointPeak| exceeds(p.value.abs(), limit));
                return Err(exceeded(joint, quantity, peak, limit, own));
            }
        }
    }
    Ok(())
}
