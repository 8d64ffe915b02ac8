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

/// The slides' Example 363: the 2R (links 0.25 m) and its line, X by the rest-to-rest cubic
/// from 0.41122 m to −0.028188 m in 10 s on Y = −0.25988 X + 0.3705.
pub fn example_363_line() -> (
    knotpath_kinematics::Planar2R,
    impl knotpath_cartesian::CartesianPath,
) {
    let x = knotpath_profiles::Polynomial::rest_to_rest_cubic(0.0, 10.0, 0.41122, -2.8188e-2)
        .expect("valid");
    let path = knotpath_cartesian::GraphCurve::planar(
        x,
        knotpath_cartesian::affine(-0.25988, 0.3705),
        nalgebra::UnitQuaternion::identity(),
    )
    .expect("valid");
    (
        knotpath_kinematics::Planar2R::new(0.25, 0.25).expect("valid"),
        path,
    )
}

/// The joint-space lines between a 2R's knots, as a trajectory `joints_at(t, q)`.
pub fn joint_lines(
    knots: &[knotpath_cartesian::Knot<[f64; 2]>],
) -> impl Fn(f64, &mut [f64; 2]) + Copy + '_ {
    move |t: f64, q: &mut [f64; 2]| {
        let i = knots
            .partition_point(|k| k.time <= t)
            .clamp(1, knots.len() - 1);
        let (a, b) = (&knots[i - 1], &knots[i]);
        let lambda = (t - a.time) / (b.time - a.time);
        for (q, (qa, qb)) in q.iter_mut().zip(a.joints.iter().zip(&b.joints)) {
            *q = qa + lambda * (qb - qa);
        }
    }
}
