//! Helpers shared by the Cartesian integration tests.
#![allow(dead_code)]

use nalgebra::{Point3, Vector3};

use knotpath_cartesian::PathState;

/// The state of a planar 2R's tip (links `l1`, `l2`) while its joints move with angles `q`,
/// rates `dq` and accelerations `ddq`: the forward kinematics and its first two time
/// derivatives (the testkit's, written out by hand, not the crate's).
pub fn planar_tip_state(l1: f64, l2: f64, q: [f64; 2], dq: [f64; 2], ddq: [f64; 2]) -> PathState {
    let [p, v, a] = knotpath_testkit::planar_2r_tip(l1, l2, q, dq, ddq);
    PathState {
        position: Point3::new(p[0], p[1], 0.0),
        velocity: Vector3::new(v[0], v[1], 0.0),
        acceleration: Vector3::new(a[0], a[1], 0.0),
    }
}
