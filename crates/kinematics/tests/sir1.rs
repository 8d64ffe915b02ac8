//! The SIR-1 arm: named poses pinning the conventions, the paper's printed inverse formulas,
//! its examples' end points, joint positions, singularities and round trips.

mod common;

use std::f64::consts::{FRAC_PI_2, PI};

use common::{Lcg, TURN, angle_distance, close, fmt, joints_distance};
use knotpath_kinematics::{
    Arm, Boundary, Elbow, Facing, KinematicsError, Singularity, Sir1, Sir1Configuration,
};
use nalgebra::{Point3, Vector3};

/// The end points of the paper's Examples 1 and 2 (d1 = 1, a2 = 3, a3 = 2).
const EXAMPLE_POINTS: [(&str, [f64; 3]); 4] = [
    ("example 1 P0", [0.0, 3.0, 1.0]),
    ("example 1 Pf", [0.0, -3.0, 1.0]),
    ("example 2 P0", [3.0, 0.0, -2.0]),
    ("example 2 Pf", [3.0, 0.0, 2.0]),
];

#[test]
fn named_poses_pin_the_conventions() {
    let arm = Sir1::paper();
    let at = |q: [f64; 3]| arm.tip(&q);
    // Stretched along +x at shoulder height.
    assert!((at([0.0, 0.0, 0.0]) - Point3::new(5.0, 0.0, 1.0)).norm() < 1e-15);
    // θ2 = 90°: straight up.
    assert!((at([0.0, FRAC_PI_2, 0.0]) - Point3::new(0.0, 0.0, 6.0)).norm() < 1e-15);
    // θ1 = 90° turns the arm plane to +y; θ3 = −90° bends the forearm down.
    assert!((at([FRAC_PI_2, 0.0, -FRAC_PI_2]) - Point3::new(0.0, 3.0, -1.0)).norm() < 1e-15);
    let joints = arm.joint_positions(&[FRAC_PI_2, 0.0, -FRAC_PI_2]);
    assert!((joints.elbow - Point3::new(0.0, 3.0, 1.0)).norm() < 1e-15);
    assert_eq!(joints.shoulder, Point3::new(0.0, 0.0, 1.0));
    assert_eq!(joints.base, Point3::origin());
    // The last link's frame: x along the forearm.
    let frame = arm.tip_frame(&[FRAC_PI_2, 0.0, -FRAC_PI_2]);
    assert!((frame * Vector3::x() - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-15);
}

/// The paper's inverse (section 4), as printed once its arctangents are read as atan2 of the
/// vector (x, y): θ1 = atan2(y, x), θ3 = atan2(±√(1 − D²), D),
/// θ2 = atan2(z − d1, √(x² + y²)) − atan2(a3 s3, a2 + a3 c3).
fn paper_inverse(p: [f64; 3], sign: f64) -> [f64; 3] {
    let (d1, a2, a3) = (1.0, 3.0, 2.0);
    let [x, y, z] = p;
    let d = (x * x + y * y + (z - d1) * (z - d1) - a2 * a2 - a3 * a3) / (2.0 * a2 * a3);
    let t3 = (sign * (1.0 - d * d).sqrt()).atan2(d);
    let t2 = (z - d1).atan2(x.hypot(y)) - (a3 * t3.sin()).atan2(a2 + a3 * t3.cos());
    [y.atan2(x), t2, t3]
}

#[test]
fn the_papers_formulas_and_examples() {
    let arm = Sir1::paper();
    let mut out = String::from(
        "d1 = 1, a2 = 3, a3 = 2 (front)\npoint | down: θ1, θ2, θ3 (deg) | up: θ1, θ2, θ3 (deg)\n",
    );
    for (name, p) in EXAMPLE_POINTS {
        let target = Point3::from(p);
        let down = arm
            .inverse(&target, Sir1Configuration::new(Facing::Front, Elbow::Down))
            .unwrap();
        let up = arm
            .inverse(&target, Sir1Configuration::new(Facing::Front, Elbow::Up))
            .unwrap();
        assert!(
            joints_distance(&down, &paper_inverse(p, 1.0)) < 1e-12,
            "{name}"
        );
        assert!(
            joints_distance(&up, &paper_inverse(p, -1.0)) < 1e-12,
            "{name}"
        );
        for q in [down, up] {
            assert!((arm.tip(&q) - target).norm() < 1e-14);
        }
        let deg = |q: [f64; 3]| q.map(|a| fmt(a.to_degrees())).join(", ");
        out += &format!("{name} {p:?} | {} | {}\n", deg(down), deg(up));
    }
    // Example 1 P0 by hand: D = (9 + 0 − 9 − 4)/12 = −1/3.
    let down = arm
        .inverse(
            &Point3::new(0.0, 3.0, 1.0),
            Sir1Configuration::new(Facing::Front, Elbow::Down),
        )
        .unwrap();
    close(down[2], (-1.0f64 / 3.0).acos(), 1e-15);
    close(down[0], FRAC_PI_2, 1e-15);
    let mut rng = Lcg::new(31);
    for _ in 0..1_000 {
        let p = [
            rng.uniform(-4.0, 4.0),
            rng.uniform(-4.0, 4.0),
            rng.uniform(-2.0, 4.0),
        ];
        let r = (p[0] * p[0] + p[1] * p[1] + (p[2] - 1.0) * (p[2] - 1.0)).sqrt();
        if r > 1.01 && r < 4.99 && p[0].hypot(p[1]) > 1e-3 {
            let down = arm
                .inverse(
                    &Point3::from(p),
                    Sir1Configuration::new(Facing::Front, Elbow::Down),
                )
                .unwrap();
            assert!(joints_distance(&down, &paper_inverse(p, 1.0)) < 1e-12);
        }
    }
    insta::assert_snapshot!(out);
}

#[test]
fn joint_positions_are_links_of_the_right_lengths() {
    let arm = Sir1::paper();
    let mut rng = Lcg::new(32);
    for _ in 0..1_000 {
        let q = rng.vector(&[TURN; 3]);
        let j = arm.joint_positions(&q);
        let [l1, l2, l3] = j.links().map(|(a, b)| (b - a).norm());
        close(l1, 1.0, 1e-15);
        close(l2, 3.0, 1e-15);
        close(l3, 2.0, 1e-15);
        assert_eq!(j.tip, arm.forward(&q));
    }
}

#[test]
fn round_trip_over_ten_thousand_joint_vectors() {
    let arm = Sir1::paper();
    let mut rng = Lcg::new(33);
    for _ in 0..10_000 {
        let q = rng.vector(&[TURN; 3]);
        let tip = arm.forward(&q);
        let config = arm.configuration(&q);
        let back = arm.inverse(&tip, config).unwrap();
        assert!((arm.forward(&back) - tip).norm() <= 1e-9);
        assert_eq!(arm.configuration(&back), config, "q = {q:?}");
        assert!(
            joints_distance(&back, &q) < 1e-9,
            "q = {q:?}, back = {back:?}"
        );
        let all = arm.inverse_all(&tip);
        assert_eq!(all.len(), 4);
        for s in &all {
            assert!((arm.forward(s) - tip).norm() <= 1e-9);
        }
    }
}

#[test]
fn back_facing_solutions_mirror_the_front_ones() {
    let arm = Sir1::paper();
    let target = Point3::new(3.0, 1.0, 2.0);
    let front = arm
        .inverse(&target, Sir1Configuration::new(Facing::Front, Elbow::Up))
        .unwrap();
    let back = arm
        .inverse(&target, Sir1Configuration::new(Facing::Back, Elbow::Up))
        .unwrap();
    // The mirror image across the vertical through the base: θ1 + π, π − θ2, −θ3; the elbow
    // stays above the shoulder–tip line.
    assert!(angle_distance(back[0], front[0] + PI) < 1e-12);
    assert!(angle_distance(back[1], PI - front[1]) < 1e-12);
    assert!(angle_distance(back[2], -front[2]) < 1e-12);
    let line_height = |q: &[f64; 3]| {
        // Height of the shoulder–tip line at the elbow's (signed) reach in the arm plane.
        let j = arm.joint_positions(q);
        let (s1, c1) = q[0].sin_cos();
        let along = |p: Point3<f64>| p.x * c1 + p.y * s1;
        j.shoulder.z + (j.tip.z - j.shoulder.z) * along(j.elbow) / along(j.tip)
    };
    assert!(arm.joint_positions(&front).elbow.z > line_height(&front));
    assert!(arm.joint_positions(&back).elbow.z > line_height(&back));
}

#[test]
fn singular_and_unreachable_targets() {
    let arm = Sir1::paper();
    let any = Sir1Configuration::default();
    assert_eq!(
        arm.inverse(&Point3::new(0.0, 0.0, 3.0), any),
        Err(KinematicsError::Singular(Singularity::Shoulder))
    );
    match arm.inverse(&Point3::new(6.0, 0.0, 1.0), any) {
        Err(KinematicsError::Unreachable {
            boundary: Boundary::Outer,
            by,
        }) => close(by, 1.0, 1e-15),
        other => panic!("{other:?}"),
    }
    match arm.inverse(&Point3::new(0.5, 0.0, 1.0), any) {
        Err(KinematicsError::Unreachable {
            boundary: Boundary::Inner,
            by,
        }) => close(by, 0.5, 1e-15),
        other => panic!("{other:?}"),
    }
    assert!(arm.inverse_all(&Point3::new(6.0, 0.0, 1.0)).is_empty());
    assert!(matches!(
        Sir1::new(1.0, -3.0, 2.0),
        Err(KinematicsError::InvalidDimension { name: "a2", .. })
    ));
}
