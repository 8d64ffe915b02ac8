//! The planar 2R arm: the Jacobian by finite differences, the workspace boundary and
//! singularities, and round trips. (The slides' Examples 360, 363 and 366 are in the facade's
//! worked-example suite, crates/knotpath/tests/slides.rs.)

mod common;

use std::f64::consts::FRAC_PI_2;

use common::{Lcg, TURN, angle_distance, close};
use knotpath_kinematics::{Arm, Boundary, Elbow, KinematicsError, Planar2R, Singularity};
use nalgebra::{Point2, Vector2};

fn arm((l1, l2): (f64, f64)) -> Planar2R {
    Planar2R::new(l1, l2).expect("positive lengths")
}

#[test]
fn jacobian_matches_finite_differences_and_inverts() {
    let robot = arm((0.7, 0.4));
    let mut rng = Lcg::new(21);
    for _ in 0..1_000 {
        let q = rng.vector(&[TURN; 2]);
        let j = robot.jacobian(&q);
        let h = 1e-6;
        for k in 0..2 {
            let (mut plus, mut minus) = (q, q);
            plus[k] += h;
            minus[k] -= h;
            let fd = (robot.tip(&plus) - robot.tip(&minus)) / (2.0 * h);
            assert!((fd - j.column(k)).norm() < 1e-9);
        }
        close(robot.jacobian_determinant(&q), j.determinant(), 1e-12);
        if q[1].sin().abs() > 1e-3 {
            let v = Vector2::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
            let rates = robot.joint_rates(&q, &v).unwrap();
            assert!((j * rates - v).norm() < 1e-9);
        }
    }
    assert_eq!(
        robot.joint_rates(&[0.3, 0.0], &Vector2::new(1.0, 0.0)),
        Err(KinematicsError::Singular(Singularity::Elbow))
    );
}

#[test]
fn round_trip_over_ten_thousand_joint_vectors() {
    let robot = arm((0.7, 0.4));
    let mut rng = Lcg::new(22);
    for _ in 0..10_000 {
        let q = rng.vector(&[TURN; 2]);
        let tip = robot.forward(&q);
        let config = robot.configuration(&q);
        let back = robot.inverse(&tip, config).unwrap();
        assert!((robot.forward(&back) - tip).norm() <= 1e-9);
        assert_eq!(robot.configuration(&back), config);
        assert!(angle_distance(back[0], q[0]) < 1e-9 && angle_distance(back[1], q[1]) < 1e-9);
        let all = robot.inverse_all(&tip);
        assert_eq!(all.len(), 2);
        for s in &all {
            assert!((robot.forward(s) - tip).norm() <= 1e-9);
        }
    }
}

#[test]
fn workspace_boundary_and_singularities() {
    let robot = arm((0.7, 0.4));
    assert_eq!(robot.workspace(), (0.7 - 0.4, 1.1));
    // Stretched: both branches give θ2 = 0.
    let target = Point2::new(0.0, 1.1);
    for elbow in [Elbow::Up, Elbow::Down] {
        let q = robot.inverse(&target, elbow).unwrap();
        assert!(q[1].abs() < 1e-15 && (q[0] - FRAC_PI_2).abs() < 1e-15);
    }
    match robot.inverse(&Point2::new(1.2, 0.0), Elbow::Up) {
        Err(KinematicsError::Unreachable {
            boundary: Boundary::Outer,
            by,
        }) => close(by, 0.1, 1e-15),
        other => panic!("{other:?}"),
    }
    match robot.inverse(&Point2::new(0.0, 0.1), Elbow::Up) {
        Err(KinematicsError::Unreachable {
            boundary: Boundary::Inner,
            by,
        }) => close(by, 0.2, 1e-15),
        other => panic!("{other:?}"),
    }
    let equal = arm((0.5, 0.5));
    assert_eq!(
        equal.inverse(&Point2::origin(), Elbow::Up),
        Err(KinematicsError::Singular(Singularity::Shoulder))
    );
    assert!(matches!(
        robot.inverse(&Point2::new(f64::NAN, 0.0), Elbow::Up),
        Err(KinematicsError::NonFinite {
            name: "target x",
            ..
        })
    ));
    assert!(matches!(
        Planar2R::new(0.0, 1.0),
        Err(KinematicsError::InvalidDimension { name: "l1", .. })
    ));
    let pose = robot.pose(&[0.3, 0.4]);
    close(pose.rotation.angle(), 0.7, 1e-15);
    assert!(
        (robot.elbow(&[0.3, 0.4]) - Point2::new(0.7 * 0.3f64.cos(), 0.7 * 0.3f64.sin())).norm()
            < 1e-15
    );
}
