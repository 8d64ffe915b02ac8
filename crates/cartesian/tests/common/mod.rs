//! Helpers shared by the Cartesian integration tests.
#![allow(dead_code)]

use nalgebra::{Point3, Vector3};

use knotpath_cartesian::PathState;

/// The state of a planar 2R's tip (links `l1`, `l2`) while its joints move with angles `q`,
/// rates `dq` and accelerations `ddq`: the forward kinematics and its first two time
/// derivatives, written out here (not the crate's).
pub fn planar_tip_state(l1: f64, l2: f64, q: [f64; 2], dq: [f64; 2], ddq: [f64; 2]) -> PathState {
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    let (d1, d12) = (dq[0], dq[0] + dq[1]);
    let (a1, a12) = (ddq[0], ddq[0] + ddq[1]);
    PathState {
        position: Point3::new(l1 * c1 + l2 * c12, l1 * s1 + l2 * s12, 0.0),
        velocity: Vector3::new(
            -l1 * s1 * d1 - l2 * s12 * d12,
            l1 * c1 * d1 + l2 * c12 * d12,
            0.0,
        ),
        acceleration: Vector3::new(
            -l1 * (c1 * d1 * d1 + s1 * a1) - l2 * (c12 * d12 * d12 + s12 * a12),
            -l1 * (s1 * d1 * d1 - c1 * a1) - l2 * (s12 * d12 * d12 - c12 * a12),
            0.0,
        ),
    }
}
