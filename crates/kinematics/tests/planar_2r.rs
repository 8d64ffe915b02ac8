//! The planar 2R arm: the slides' Examples 360, 363 and 366 (snapshots), the Jacobian by
//! finite differences, the workspace boundary and singularities, and round trips.
//!
//! Lengths the slides do not state are chosen here, in one place each: [`EXAMPLE_360_LENGTHS`]
//! and [`EXAMPLE_366_LENGTHS`].

mod common;

use std::f64::consts::{FRAC_PI_2, PI};

use common::{Lcg, TURN, angle_distance, close, fmt, grid};
use knotpath_kinematics::{Arm, Boundary, Elbow, KinematicsError, Planar2R, Singularity};
use knotpath_profiles::{Polynomial, Profile};
use nalgebra::{Point2, Vector2};

const DEG: f64 = PI / 180.0;

/// Example 360 states no link lengths: unit links, so the tip path reads in link lengths.
const EXAMPLE_360_LENGTHS: (f64, f64) = (1.0, 1.0);
/// Example 366 states none either; its path from (1, 1.5) to (−1, 1.5) stays between 1.5 and
/// 1.803 from the base, so unit links (reach 2) reach all of it with room.
const EXAMPLE_366_LENGTHS: (f64, f64) = (1.0, 1.0);
/// Example 363 states them: l1 = l2 = 0.25.
const EXAMPLE_363_LENGTHS: (f64, f64) = (0.25, 0.25);

fn arm((l1, l2): (f64, f64)) -> Planar2R {
    Planar2R::new(l1, l2).expect("positive lengths")
}

/// Example 360: θ1 the rest-to-rest cubic 10° → 45° in 1 s, θ2 the rest-to-rest quintic
/// 10° → 45°; the tip path X = l1 cos θ1 + l2 cos(θ1 + θ2), Y likewise. The tip velocity is
/// J·θ' and is checked against central differences of the tip path.
#[test]
fn example_360_tip_path_from_joint_paths() {
    let robot = arm(EXAMPLE_360_LENGTHS);
    let theta1 = Polynomial::cubic(0.0, 1.0, 10.0 * DEG, 45.0 * DEG, 0.0, 0.0).unwrap();
    let theta2 = Polynomial::quintic(0.0, 1.0, 10.0 * DEG, 45.0 * DEG, 0.0, 0.0, 0.0, 0.0).unwrap();
    let tip_at = |t: f64| robot.tip(&[theta1.position(t), theta2.position(t)]);
    // Ends worked by hand: (cos 10° + cos 20°, sin 10° + sin 20°) and (cos 45°, sin 45° + 1).
    let start = tip_at(0.0);
    close(start.x, (10.0 * DEG).cos() + (20.0 * DEG).cos(), 1e-15);
    close(start.y, (10.0 * DEG).sin() + (20.0 * DEG).sin(), 1e-15);
    let end = tip_at(1.0);
    close(end.x, 0.5f64.sqrt(), 1e-15);
    close(end.y, 0.5f64.sqrt() + 1.0, 1e-15);

    let mut out = String::from("l1 = l2 = 1\nt | θ1 (deg) | θ2 (deg) | X | Y | X' | Y'\n");
    for t in grid(0.0, 1.0, 10) {
        let q = [theta1.position(t), theta2.position(t)];
        let rates = Vector2::new(theta1.velocity(t), theta2.velocity(t));
        let v = robot.jacobian(&q) * rates;
        if t > 0.0 && t < 1.0 {
            let h = 1e-6;
            let fd = (tip_at(t + h) - tip_at(t - h)) / (2.0 * h);
            assert!((fd - v).norm() < 1e-8, "t = {t}: {fd} vs {v}");
        }
        let p = robot.tip(&q);
        out += &format!(
            "{} | {} | {} | {} | {} | {} | {}\n",
            fmt(t),
            fmt(q[0] / DEG),
            fmt(q[1] / DEG),
            fmt(p.x),
            fmt(p.y),
            fmt(v.x),
            fmt(v.y)
        );
    }
    insta::assert_snapshot!(out);
}

/// Example 363: l1 = l2 = 0.25, the tip on Y = −0.25988 X + 0.3705 from P1 to P2 in 10 s,
/// X a rest-to-rest cubic. The printed P1 lies 4.2e-5 off the printed line (the line is the
/// rounded one through P1 and P2); the joint path is computed on the stated line, with the X law
/// the stated conditions give (docs/errata.md: the printed X law has the wrong sign of X_P2).
#[test]
fn example_363_joint_path_along_the_line() {
    let robot = arm(EXAMPLE_363_LENGTHS);
    let (x1, y1, x2, y2) = (0.41122, 0.26359, -2.8188e-2, 0.37783);
    let line = |x: f64| -0.25988 * x + 0.3705;
    // The printed points against the printed line.
    assert!((line(x1) - y1 - 4.2e-5).abs() < 1e-6, "{}", line(x1) - y1);
    assert!((line(x2) - y2).abs() < 1e-5);
    // Both ends inside the reach 0.5.
    assert!(x1.hypot(y1) < 0.5 && x2.hypot(y2) < 0.5);
    let x = Polynomial::cubic(0.0, 10.0, x1, x2, 0.0, 0.0).unwrap();
    let mut out = String::from(
        "l1 = l2 = 0.25, Y = -0.25988 X + 0.3705\nt | X | Y | down: θ1, θ2 (deg) | up: θ1, θ2 (deg)\n",
    );
    for t in grid(0.0, 10.0, 10) {
        let target = Point2::new(x.position(t), line(x.position(t)));
        let down = robot.inverse(&target, Elbow::Down).unwrap();
        let up = robot.inverse(&target, Elbow::Up).unwrap();
        for q in [down, up] {
            assert!((robot.tip(&q) - target).norm() < 1e-15);
        }
        // θ2 = ±acos((r² − l1² − l2²)/(2 l1 l2)), worked by hand.
        let c2 = (target.coords.norm_squared() - 2.0 * 0.0625) / (2.0 * 0.0625);
        close(down[1], c2.acos(), 1e-12);
        close(up[1], -c2.acos(), 1e-12);
        out += &format!(
            "{} | {} | {} | {}, {} | {}, {}\n",
            fmt(t),
            fmt(target.x),
            fmt(target.y),
            fmt(down[0] / DEG),
            fmt(down[1] / DEG),
            fmt(up[0] / DEG),
            fmt(up[1] / DEG)
        );
    }
    insta::assert_snapshot!(out);
}

/// Example 366: X = 1 − 6t² + 4t³, Y = 1.5, joint paths by inverse kinematics. The slides'
/// printed inverse is wrong twice (docs/errata.md): θ2's half-angle formula does not use
/// r² = X² + Y², and θ1's fraction is upside down (it gives 90° − θ1). Reference values (three
/// decimals) were computed independently in Python.
#[test]
fn example_366_joint_path_for_a_line() {
    let (l1, l2) = EXAMPLE_366_LENGTHS;
    let robot = arm(EXAMPLE_366_LENGTHS);
    let x = Polynomial::cubic(0.0, 1.0, 1.0, -1.0, 0.0, 0.0).unwrap();
    let reference = [
        (0.0, 30.651, 51.318, 81.969),
        (0.25, 30.967, 68.818, 99.786),
        (0.5, 48.590, 82.819, 131.410),
        (0.75, 80.215, 68.818, 149.033),
        (1.0, 98.031, 51.318, 149.349),
    ];
    for (t, down1, down2, up1) in reference {
        let target = Point2::new(x.position(t), 1.5);
        let down = robot.inverse(&target, Elbow::Down).unwrap();
        let up = robot.inverse(&target, Elbow::Up).unwrap();
        assert!((down[0] / DEG - down1).abs() < 1e-3 && (down[1] / DEG - down2).abs() < 1e-3);
        assert!((up[0] / DEG - up1).abs() < 1e-3 && (up[1] / DEG + down2).abs() < 1e-3);
        // The printed θ1: atan of [X(l1 + l2 c2) + 1.5 l2 s2] / [1.5(l1 + l2 c2) − X l2 s2].
        let (s2, c2) = down[1].sin_cos();
        let printed = ((target.x * (l1 + l2 * c2) + 1.5 * l2 * s2)
            / (1.5 * (l1 + l2 * c2) - target.x * l2 * s2))
            .atan();
        assert!(
            angle_distance(printed, FRAC_PI_2 - down[0]) < 1e-12
                || angle_distance(printed + PI, FRAC_PI_2 - down[0]) < 1e-12
        );
    }
    let mut out = String::from(
        "l1 = l2 = 1, X = 1 - 6t^2 + 4t^3, Y = 1.5\nt | X | down: θ1, θ2 (deg) | up: θ1, θ2 (deg)\n",
    );
    for t in grid(0.0, 1.0, 8) {
        let target = Point2::new(x.position(t), 1.5);
        let down = robot.inverse(&target, Elbow::Down).unwrap();
        let up = robot.inverse(&target, Elbow::Up).unwrap();
        for q in [down, up] {
            assert!((robot.tip(&q) - target).norm() < 1e-15);
        }
        out += &format!(
            "{} | {} | {}, {} | {}, {}\n",
            fmt(t),
            fmt(target.x),
            fmt(down[0] / DEG),
            fmt(down[1] / DEG),
            fmt(up[0] / DEG),
            fmt(up[1] / DEG)
        );
    }
    insta::assert_snapshot!(out);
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
