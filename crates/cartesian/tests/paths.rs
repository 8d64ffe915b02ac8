//! The paths: corners, lines, graphs, rotations, curvature (eq 16) on a circle and on the
//! thesis cycloid, derivatives by finite differences, bad input. (The slides' Examples 362,
//! 363, 364 and 366 are in the facade's worked-example suite, crates/knotpath/tests/slides.rs.)
//!
//! Reference values marked "mpmath" were computed independently at 40 digits (a separate
//! Python script from the stated conditions, not from this crate).
// Reference values are quoted with every digit the independent computation gave.
#![allow(clippy::excessive_precision)]

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use knotpath_cartesian::{
    CartesianError, CartesianPath, CornerPath, GraphCurve, LinePath, ParametricPath, PathState,
    RotationalPath, ThesisCycloid, affine,
};
use knotpath_kinematics::CartesianVector;
use knotpath_profiles::Polynomial;
use knotpath_testkit::close;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

/// Central differences of position and velocity, to check a path's derivatives.
fn assert_derivatives<P: CartesianPath>(path: &P, t: f64, tol: f64) {
    let h = 1e-6;
    let (a, b) = (path.state(t - h), path.state(t + h));
    let s = path.state(t);
    let v = (b.position - a.position) / (2.0 * h);
    let acc = (b.velocity - a.velocity) / (2.0 * h);
    assert!(
        (v - s.velocity).norm() <= tol,
        "velocity at {t}: {v} vs {}",
        s.velocity
    );
    assert!(
        (acc - s.acceleration).norm() <= tol,
        "acceleration at {t}: {acc} vs {}",
        s.acceleration
    );
}

#[test]
fn a_sharp_corner_is_not_a_stop() {
    // Example 362 with t′ = 1e-10 s: |r″| = 7e9 m/s² for 2e-10 s, the speed 0.707 m/s at the
    // corner. The curvature is defined and the tangent is the direction of motion.
    let points = [
        Point3::new(1.0, 0.0, 0.0),
        Point3::new(1.0, 1.0, 0.0),
        Point3::new(0.0, 1.0, 0.0),
    ];
    let path = CornerPath::new(&points, &[0.0, 1.0, 2.0], 1e-10, UnitQuaternion::identity())
        .expect("valid");
    let kappa = path.curvature(1.0).expect("moving");
    // |v × a|/|v|³ with v = (−½, ½), a = (−1, −1)/(2t′).
    close(kappa, 1.0 / (2e-10 * 0.5f64.sqrt().powi(3)), 1e-6);
    let u = path.tangent(1.0).expect("moving").into_inner();
    assert!(
        (u - Vector3::new(-1.0, 1.0, 0.0).normalize()).norm() < 1e-12,
        "{u}"
    );
}

#[test]
fn corner_path_of_several_corners() {
    // Four lines of a square, corners cut by 0.05 s transitions.
    let points = [
        Point3::new(0.0, 0.0, 0.2),
        Point3::new(0.3, 0.0, 0.2),
        Point3::new(0.3, 0.3, 0.2),
        Point3::new(0.0, 0.3, 0.2),
        Point3::new(0.0, 0.0, 0.2),
    ];
    let times = [0.0, 1.0, 2.5, 3.0, 4.0];
    let path = CornerPath::new(&points, &times, 0.05, UnitQuaternion::identity()).expect("valid");
    // On a line away from the corners the path is the line.
    let p = path.position(1.75);
    close(p.x, 0.3, 1e-15);
    close(p.y, 0.15, 1e-15);
    // Each transition: position and velocity continuous at its ends, the line's velocities.
    for &ti in &times[1..4] {
        for t in [ti - 0.05, ti + 0.05] {
            let (a, b) = (path.state(t - 1e-12), path.state(t + 1e-12));
            assert!((a.position - b.position).norm() < 1e-11, "position at {t}");
            assert!((a.velocity - b.velocity).norm() < 1e-10, "velocity at {t}");
        }
    }
    let v = path.state(2.75).velocity; // on the 0.5 s line from (0.3, 0.3) to (0, 0.3)
    close(v.x, -0.6, 1e-14);
    for t in [0.97, 2.49, 2.98, 3.04] {
        assert_derivatives(&path, t, 1e-6);
    }
    // Holds its end state outside the interval.
    assert_eq!(path.position(9.0), path.position(4.0));
}

#[test]
fn corner_path_rejects_bad_input() {
    let p = [
        Point3::origin(),
        Point3::new(1.0, 0.0, 0.0),
        Point3::new(1.0, 1.0, 0.0),
    ];
    let q = UnitQuaternion::identity();
    let err = CornerPath::new(&p, &[0.0, 1.0, 1.05], 0.1, q).expect_err("overlap");
    assert!(
        matches!(err, CartesianError::OverlappingCorners { corner_time, .. } if corner_time == 1.0)
    );
    assert!(err.to_string().contains("t = 1"));
    let err = CornerPath::new(&p, &[0.0, 1.0, 0.5], 0.1, q).expect_err("unordered");
    assert!(matches!(
        err,
        CartesianError::UnorderedTimes { index: 2, .. }
    ));
    let err = CornerPath::new(&p, &[0.0, 1.0, 2.0], 0.0, q).expect_err("t' = 0");
    assert!(matches!(err, CartesianError::NotPositive { value, .. } if value == 0.0));
    let err = CornerPath::new(&p[..1], &[0.0], 0.1, q).expect_err("one point");
    assert!(matches!(err, CartesianError::TooFew { given: 1, .. }));
    let err = CornerPath::new(&p, &[0.0, 1.0], 0.1, q).expect_err("lengths");
    assert!(matches!(
        err,
        CartesianError::LengthMismatch {
            expected: 3,
            given: 2,
            ..
        }
    ));
    let bad = [Point3::origin(), Point3::new(f64::NAN, 0.0, 0.0)];
    let err = CornerPath::new(&bad, &[0.0, 1.0], 0.1, q).expect_err("NaN");
    assert!(matches!(err, CartesianError::NonFinite { .. }));
}

#[test]
fn graph_curve_curvature_of_a_parabola() {
    // Y = X² at X = 1: κ = 2 / (1 + 4)^{3/2}, whatever the time law.
    let x = Polynomial::rest_to_rest_cubic(0.0, 2.0, 0.0, 2.0).expect("valid");
    let path = GraphCurve::planar(
        x,
        |x: f64| [x * x, 2.0 * x, 2.0],
        UnitQuaternion::identity(),
    )
    .expect("valid");
    // X(1) = 1 for the rest-to-rest cubic from 0 to 2 over 2 s.
    close(
        path.curvature(1.0).expect("geometric"),
        2.0 / 5f64.powf(1.5),
        1e-15,
    );
    // And eq (16) on the time derivatives agrees where the law moves.
    let s = path.state(1.0);
    let eq16 = ((s.velocity.dot(&s.velocity) * s.acceleration.dot(&s.acceleration)
        - s.velocity.dot(&s.acceleration).powi(2))
    .sqrt())
        / s.velocity.dot(&s.velocity).powf(1.5);
    close(eq16, 2.0 / 5f64.powf(1.5), 1e-12);
}

fn circle(radius: f64) -> impl CartesianPath {
    ParametricPath::new(
        0.0,
        TAU,
        move |t: f64| {
            let (s, c) = t.sin_cos();
            PathState {
                position: Point3::new(radius * c, radius * s, 0.5),
                velocity: Vector3::new(-radius * s, radius * c, 0.0),
                acceleration: Vector3::new(-radius * c, -radius * s, 0.0),
            }
        },
        |_| UnitQuaternion::identity(),
    )
    .expect("valid")
}

#[test]
fn curvature_of_a_circle_is_one_over_its_radius() {
    for radius in [1e-3, 0.05, 0.3, 2.0, 150.0] {
        let path = circle(radius);
        for t in [0.0, 0.7, 2.0, 4.5, TAU] {
            close(path.curvature(t).expect("moving") * radius, 1.0, 1e-14);
        }
    }
}

#[test]
fn thesis_cycloid_curvature_matches_its_closed_form() {
    let path = ThesisCycloid::thesis();
    // mpmath: κ = 1/(4 s |sin(θ/2)|), s = 1 mm, by sympy from eq (16), and its values.
    let expected = [
        (0.01, 7959.0563022744057389),
        (0.1, 809.0169943749474241),
        (0.25, 353.5533905932737622),
        (0.5, 250.0),
        (0.9, 809.0169943749474241),
        (0.99, 7959.0563022744057389),
    ];
    for (t, kappa) in expected {
        close(path.curvature(t).expect("off the cusps"), kappa, 1e-13);
        close(path.closed_form_curvature(t), kappa, 1e-14);
    }
    for k in 1..200 {
        let t = 0.01 + 0.99 * f64::from(k) / 200.0;
        let kappa = path.curvature(t).expect("off the cusps");
        close(kappa, path.closed_form_curvature(t), 1e-12);
    }
    for t in [0.02, 0.3, 0.5, 0.8, 0.98] {
        assert_derivatives(&path, t, 1e-7);
    }
}

#[test]
fn thesis_cycloid_starts_at_the_printed_pose_and_cusps_are_errors() {
    let path = ThesisCycloid::thesis();
    // H(Ts) = [40, 400, 600 mm, 90°, 90°, 90°].
    let start = CartesianVector {
        position: Vector3::new(0.040, 0.400, 0.600),
        r_phi: FRAC_PI_2,
        r_theta: FRAC_PI_2,
        r_psi: FRAC_PI_2,
    }
    .to_isometry();
    let pose = path.pose(0.01);
    assert!((pose.translation.vector - start.translation.vector).norm() < 1e-16);
    assert!(pose.rotation.angle_to(&start.rotation) < 1e-15);
    // The orientation law r_φ = π/2 − π(t − Ts)/4 at the end: 45.45°.
    let end = CartesianVector {
        position: Vector3::zeros(),
        r_phi: FRAC_PI_2 - PI * 0.99 / 4.0,
        r_theta: FRAC_PI_2,
        r_psi: FRAC_PI_2,
    }
    .to_isometry();
    assert!(path.orientation(1.0).angle_to(&end.rotation) < 1e-15);
    // The arch: 2π mm along x, back at its height at t = 1.
    let p = path.position(1.0) - path.position(0.01);
    let c0 = (TAU * 0.01 - (TAU * 0.01).sin(), 1.0 - (TAU * 0.01).cos());
    close(p.x, 1e-3 * (TAU - c0.0), 1e-15);
    close(p.y, -1e-3 * c0.1, 1e-15);
    // At the cusps the speed is zero: the curvature is an error that names t.
    let cusp = ThesisCycloid::with_scale(1e-3, 0.0, 1.0).expect("valid");
    for t in [0.0, 1.0] {
        let err = cusp.curvature(t).expect_err("cusp");
        assert!(
            matches!(err, CartesianError::Stationary { time, .. } if time == t),
            "{err}"
        );
        assert!(err.to_string().contains(&format!("t = {t}")));
    }
    // The tangent at the cusp t = 0 is still defined: the arch leaves it vertically.
    let u = cusp.tangent(0.0).expect("from the acceleration");
    assert!((u.into_inner() - Vector3::y()).norm() < 1e-15);
    assert!(matches!(
        cusp.curvature(f64::NAN),
        Err(CartesianError::NonFinite { .. })
    ));
}

#[test]
fn line_path_between_two_poses() {
    let start = Isometry3::from_parts(
        Translation3::new(0.4, -0.1, 0.3),
        UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3),
    );
    let end = Isometry3::from_parts(
        Translation3::new(0.2, 0.3, 0.5),
        UnitQuaternion::from_euler_angles(-0.4, 0.5, 1.2),
    );
    // A law in metres along the line (any profile works; it is normalised).
    let length = (end.translation.vector - start.translation.vector).norm();
    let law = Polynomial::rest_to_rest_quintic(1.0, 3.0, 0.0, length).expect("valid");
    let line = LinePath::new(start, end, law).expect("valid");
    assert!((line.pose(1.0).translation.vector - start.translation.vector).norm() < 1e-16);
    assert!((line.pose(3.0).translation.vector - end.translation.vector).norm() < 1e-15);
    assert!(line.orientation(3.0).angle_to(&end.rotation) < 1e-14);
    // Halfway in time (the quintic is symmetric): halfway along, and half the rotation
    // about the fixed axis of q0⁻¹q1.
    let mid = line.pose(2.0);
    let half = (start.translation.vector + end.translation.vector) / 2.0;
    assert!((mid.translation.vector - half).norm() < 1e-15);
    let (axis, angle) = (start.rotation.inverse() * end.rotation)
        .axis_angle()
        .expect("a rotation");
    let expected = start.rotation * UnitQuaternion::from_axis_angle(&axis, angle / 2.0);
    assert!(mid.rotation.angle_to(&expected) < 1e-15);
    assert_eq!(line.curvature(1.0).expect("a line"), 0.0);
    for t in [1.3, 2.0, 2.9] {
        assert_derivatives(&line, t, 1e-8);
    }
    let stuck = Polynomial::rest_to_rest_cubic(0.0, 1.0, 2.0, 2.0).expect("valid");
    assert!(matches!(
        LinePath::new(start, end, stuck),
        Err(CartesianError::StationaryLaw { value }) if value == 2.0
    ));
}

#[test]
fn rotation_through_control_orientations() {
    // ᴳR0 → ᴳR1 → ᴳRf, each leg its own rest-to-rest law, consecutive in time.
    let r0 = UnitQuaternion::identity();
    let r1 = UnitQuaternion::from_euler_angles(0.5, 0.0, 0.0);
    let rf = UnitQuaternion::from_euler_angles(0.5, 0.7, -0.2);
    let laws = vec![
        Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0).expect("valid"),
        Polynomial::rest_to_rest_cubic(1.0, 3.0, 0.0, 1.0).expect("valid"),
    ];
    let path = RotationalPath::through(Point3::origin(), &[r0, r1, rf], laws).expect("valid");
    assert!(path.orientation(0.0).angle_to(&r0) < 1e-15);
    assert!(path.orientation(1.0).angle_to(&r1) < 1e-15);
    assert!(path.orientation(3.0).angle_to(&rf) < 1e-15);
    // Within a leg the axis is fixed in the leg's start frame: R1ᵀR(t) has the axis of R1ᵀRf.
    let (axis, angle) = (r1.inverse() * rf).axis_angle().expect("a rotation");
    let (a, phi) = (r1.inverse() * path.orientation(2.0))
        .axis_angle()
        .expect("a rotation");
    assert!((a.into_inner() - axis.into_inner()).norm() < 1e-12);
    close(phi, angle / 2.0, 1e-14);
    let gap = vec![
        Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0).expect("valid"),
        Polynomial::rest_to_rest_cubic(1.5, 3.0, 0.0, 1.0).expect("valid"),
    ];
    assert!(matches!(
        RotationalPath::through(Point3::origin(), &[r0, r1, rf], gap),
        Err(CartesianError::OutOfRange { value, .. }) if value == 1.5
    ));
    let one = vec![Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0).expect("valid")];
    assert!(matches!(
        RotationalPath::through(Point3::origin(), &[r0, r1, rf], one),
        Err(CartesianError::LengthMismatch {
            expected: 2,
            given: 1,
            ..
        })
    ));
}

#[test]
fn with_orientation_combines_a_position_and_a_rotation() {
    let x = Polynomial::rest_to_rest_cubic(0.0, 2.0, 0.3, 0.1).expect("valid");
    let position =
        GraphCurve::planar(x, affine(0.5, 0.2), UnitQuaternion::identity()).expect("valid");
    let alpha = Polynomial::rest_to_rest_cubic(0.0, 2.0, 0.0, 1.0).expect("valid");
    let turn = RotationalPath::about_axis(
        Point3::origin(),
        UnitQuaternion::identity(),
        Vector3::x_axis(),
        1.0,
        alpha,
    )
    .expect("valid");
    let path = position.with_orientation(turn);
    close(path.position(2.0).x, 0.1, 1e-15);
    close(path.orientation(2.0).angle(), 1.0, 1e-15);
    assert_eq!(path.curvature(1.0).expect("a line"), 0.0);
}
