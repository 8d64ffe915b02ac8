//! The slides' worked examples (seed 000), one test each, computed from their **stated**
//! conditions (`knotpath::slides`). Laws are built in SI units; the degrees the slides state
//! them in are converted at the edge, going in and coming out.
//!
//! Expected values in the assertions were derived by hand and checked with sympy or mpmath
//! (40 digits, from the stated conditions, not from this code); the snapshots record the full
//! tables. docs/examples.md maps each example here and to docs/errata.md.
// Reference values are quoted with every digit the independent computation gave.
#![allow(clippy::excessive_precision)]

mod common;

use std::f64::consts::{FRAC_PI_2, PI};

use common::{TO_DEG, close, coefficients_in, fmt, grid, knots, report, table};
use knotpath::cartesian::{CartesianPath, CornerPath};
use knotpath::kinematics::{Arm, Elbow, Planar2R};
use knotpath::pipeline::{OutputChecks, Pipeline, SplineChoice};
use knotpath::profiles::{Polynomial, Profile};
use knotpath::slides::{self, DEG};
use nalgebra::{Matrix3, Point2, Vector2, Vector3};

/// Example 348: rest-to-rest cubic, q(0) = 10°, q(1) = 45°, q'(0) = q'(1) = 0.
/// Printed answer a = [10, 0, 105, −70]: correct.
#[test]
fn example_348_rest_to_rest_cubic() {
    let q = slides::example_348().unwrap();
    for (a, expected) in q.coefficients().iter().zip([10.0, 0.0, 105.0, -70.0]) {
        close(a * TO_DEG, expected, 1e-12);
    }
    insta::assert_snapshot!(coefficients_in(&q, TO_DEG) + &table(&q, &grid(0.0, 1.0, 4), TO_DEG));
}

/// Example 349: θ(0) = 10°, θ'(0) = 12°/s, θ(2) = 45°, θ'(2) = 0.
/// The slides print a = [10, 12, 81/2, −29/2], which gives θ(2) = 80°: wrong (it is the
/// answer for θ(2) = 80°). The stated conditions give a = [10, 12, 57/4, −23/4].
#[test]
fn example_349_to_rest_cubic() {
    let q = slides::example_349().unwrap();
    for (a, expected) in q
        .coefficients()
        .iter()
        .zip([10.0, 12.0, 57.0 / 4.0, -23.0 / 4.0])
    {
        close(a * TO_DEG, expected, 1e-12);
    }
    close(q.position(2.0) * TO_DEG, 45.0, 1e-12);
    assert!(q.velocity(2.0).abs() < 1e-12);
    // The printed law misses the stated end position.
    let printed = Polynomial::from_coefficients(0.0, 2.0, &[10.0, 12.0, 40.5, -14.5]).unwrap();
    close(printed.position(2.0), 80.0, 1e-12);
    insta::assert_snapshot!(coefficients_in(&q, TO_DEG) + &table(&q, &grid(0.0, 2.0, 4), TO_DEG));
}

/// Example 352: rest-to-rest quintic 10° → 45° in 1 s with zero end accelerations.
/// Printed answer a = [10, 0, 0, 350, −525, 210]: correct.
#[test]
fn example_352_rest_to_rest_quintic() {
    let q = slides::example_352().unwrap();
    for (a, expected) in q
        .coefficients()
        .iter()
        .zip([10.0, 0.0, 0.0, 350.0, -525.0, 210.0])
    {
        close(a * TO_DEG, expected, 1e-12);
    }
    insta::assert_snapshot!(coefficients_in(&q, TO_DEG) + &table(&q, &grid(0.0, 1.0, 4), TO_DEG));
}

/// Example 358 and its plot (slide 13.15): rest-to-rest harmonic, t0 = 0, tf = 1,
/// q0 = 10°, qf = 45°: q(t) = 27.5 − 17.5 cos(π t) degrees. Printed formula: correct.
#[test]
fn example_358_rest_to_rest_harmonic() {
    let q = slides::example_358().unwrap();
    for t in grid(0.0, 1.0, 8) {
        let s = q.state(t);
        close(s.position * TO_DEG, 27.5 - 17.5 * (PI * t).cos(), 1e-12);
        close(s.velocity * TO_DEG, 17.5 * PI * (PI * t).sin(), 1e-12);
        close(
            s.acceleration * TO_DEG,
            17.5 * PI * PI * (PI * t).cos(),
            1e-12,
        );
    }
    insta::assert_snapshot!(table(&q, &grid(0.0, 1.0, 4), TO_DEG));
}

/// Example 360: θ1 the rest-to-rest cubic 10° → 45° in 1 s, θ2 the rest-to-rest quintic
/// 10° → 45°; the tip path X = l1 cos θ1 + l2 cos(θ1 + θ2), Y likewise (unit links: the
/// slides state none). The tip velocity is J·θ' and is checked against central differences
/// of the tip path.
#[test]
fn example_360_tip_path_from_joint_paths() {
    let (robot, theta1, theta2) = slides::example_360().unwrap();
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
            fmt(q[0] * TO_DEG),
            fmt(q[1] * TO_DEG),
            fmt(p.x),
            fmt(p.y),
            fmt(v.x),
            fmt(v.y)
        );
    }
    insta::assert_snapshot!(out);
}

/// Example 362: the lines (1, 0) → (1, 1) → (0, 1) at t = 0, 1, 2 s with a parabolic
/// transition of half-width t' = 0.1 s at the corner.
#[test]
fn example_362_corner_transition() {
    let path: CornerPath = slides::example_362().unwrap();
    // mpmath: r and r′ from the slides' three pieces.
    let expected = [
        (0.5, [1.0, 0.5], [0.0, 1.0]),
        (0.95, [0.99375, 0.94375], [-0.25, 0.75]),
        (1.0, [0.975, 0.975], [-0.5, 0.5]),
        (1.05, [0.94375, 0.99375], [-0.75, 0.25]),
        (1.5, [0.5, 1.0], [-1.0, 0.0]),
    ];
    for (t, r, v) in expected {
        let s = path.state(t);
        close(s.position.x, r[0], 1e-15);
        close(s.position.y, r[1], 1e-15);
        close(s.velocity.x, v[0], 1e-14);
        close(s.velocity.y, v[1], 1e-14);
    }
    // The parabola's constant acceleration (va − vb)/(2t′) = (−5, −5).
    let a = path.state(1.02).acceleration;
    close(a.x, -5.0, 1e-12);
    close(a.y, -5.0, 1e-12);
    // The slides' piecewise law of the transition, 0.9 ≤ t ≤ 1.1:
    // r = (1 − (t − 0.9)²/0.4) i + (1 − (t − 1.1)²/0.4) j.
    for k in 0..=20 {
        let t = 0.9 + 0.01 * f64::from(k);
        let p = path.position(t);
        close(p.x, 1.0 - (t - 0.9).powi(2) / 0.4, 1e-15);
        close(p.y, 1.0 - (t - 1.1).powi(2) / 0.4, 1e-15);
    }
    // The slides' r(t1 + t′) = r1 + δ2 t′/t2 is printed with t2 for t2 − t1: the path is at
    // (0.9, 1), not (0.95, 1), at t = 1.1 (docs/errata.md).
    let p = path.position(1.1);
    close(p.x, 0.9, 1e-15);
    close(p.y, 1.0, 1e-15);
    // Position and velocity are continuous where the transition meets the lines.
    for t in [0.9, 1.1] {
        let (a, b) = (path.state(t - 1e-12), path.state(t + 1e-12));
        assert!((a.position - b.position).norm() < 1e-11);
        assert!((a.velocity - b.velocity).norm() < 1e-11);
    }
    // mpmath: curvature 32/√10 at t = 0.95 and 1.05, 10√2 at the corner's middle.
    close(path.curvature(0.95).unwrap(), 10.119288512538813862, 1e-14);
    close(path.curvature(1.05).unwrap(), 32.0 / 10f64.sqrt(), 1e-14);
    close(path.curvature(1.0).unwrap(), 10.0 * 2f64.sqrt(), 1e-14);
    assert_eq!(path.curvature(0.5).unwrap(), 0.0);
    let mut out = String::from("t | X | Y | X' | Y' | X'' | Y'' | curvature (1/m)\n");
    for t in [0.0, 0.5, 0.9, 0.95, 1.0, 1.05, 1.1, 1.5, 2.0] {
        let s = path.state(t);
        out += &format!(
            "{} | {} | {} | {} | {} | {} | {} | {}\n",
            fmt(t),
            fmt(s.position.x),
            fmt(s.position.y),
            fmt(s.velocity.x),
            fmt(s.velocity.y),
            fmt(s.acceleration.x),
            fmt(s.acceleration.y),
            path.curvature(t).map_or_else(|e| e.to_string(), fmt)
        );
    }
    insta::assert_snapshot!(out);
}

/// Both elbows' joints for the 2R tip at `p` (each reaching it to 1e-15 m), and the snapshot
/// row t | X | Y | down: θ1, θ2 (deg) | up: θ1, θ2 (deg).
fn both_elbows(robot: &Planar2R, t: f64, p: Point2<f64>) -> ([f64; 2], [f64; 2], String) {
    let down = robot.inverse(&p, Elbow::Down).expect("reachable");
    let up = robot.inverse(&p, Elbow::Up).expect("reachable");
    for q in [down, up] {
        assert!((robot.tip(&q) - p).norm() < 1e-15);
    }
    let deg = |q: [f64; 2]| format!("{}, {}", fmt(q[0] * TO_DEG), fmt(q[1] * TO_DEG));
    let row = format!(
        "{} | {} | {} | {} | {}\n",
        fmt(t),
        fmt(p.x),
        fmt(p.y),
        deg(down),
        deg(up)
    );
    (down, up, row)
}

/// Example 363: a 2R (l1 = l2 = 0.25) moves its tip along Y = −0.25988 X + 0.3705 from P1 to
/// P2 in 10 s, X a rest-to-rest cubic; then the whole pipeline on it (knots within 0.5 mm,
/// Procedure 1 splines).
///
/// - The law: the slides print X = 0.41122 − 0.01149096 t² + 0.000766064 t³, which ends at
///   +0.028188: the sign of X_P2 was dropped. The stated points give a2 = 3ΔX/100 =
///   −0.01318224, a3 = −2ΔX/1000 = 0.000878816.
/// - The printed P1 lies 4.2e-5 off the printed line (the line is the rounded one through P1
///   and P2); the path is the stated line with the stated law.
/// - The joint path: θ2 = ±acos((r² − l1² − l2²)/(2 l1 l2)), worked by hand.
#[test]
fn example_363_two_link_arm_along_a_line() {
    let x = slides::example_363_law().unwrap();
    for (a, expected) in x
        .coefficients()
        .iter()
        .zip([0.41122, 0.0, -0.01318224, 0.000878816])
    {
        close(*a, expected, 1e-12);
    }
    let printed =
        Polynomial::from_coefficients(0.0, 10.0, &[0.41122, 0.0, -0.01149096, 0.000766064])
            .unwrap();
    close(printed.position(10.0), 0.028188, 1e-12);

    let (robot, path) = slides::example_363().unwrap();
    let (x1, y1, x2, y2) = (0.41122, 0.26359, -2.8188e-2, 0.37783);
    let line = |x: f64| -0.25988 * x + 0.3705;
    assert!((line(x1) - y1 - 4.2e-5).abs() < 1e-6, "{}", line(x1) - y1);
    assert!((line(x2) - y2).abs() < 1e-5);
    assert!(x1.hypot(y1) < 0.5 && x2.hypot(y2) < 0.5);
    // mpmath: the path at t = 0, 2.5, 5, 7.5, 10.
    for (t, x, y) in [
        (0.0, 0.41122, 0.2636321464),
        (2.5, 0.3425625, 0.2814748575),
        (5.0, 0.191516, 0.32072882192),
        (7.5, 0.0404695, 0.35998278634),
        (10.0, -0.028188, 0.37782549744),
    ] {
        let p = path.position(t);
        close(p.x, x, 1e-15);
        close(p.y, y, 1e-15);
        assert_eq!(p.z, 0.0);
        assert_eq!(path.curvature(t).unwrap(), 0.0);
    }
    let along = Vector3::new(-1.0, 0.25988, 0.0).normalize();
    assert!((path.tangent(0.0).unwrap().into_inner() - along).norm() < 1e-15);

    let mut out = "law: ".to_owned()
        + &coefficients_in(&x, 1.0)
        + &table(&x, &grid(0.0, 10.0, 4), 1.0)
        + "\njoint path, l1 = l2 = 0.25\nt | X | Y | down: θ1, θ2 (deg) | up: θ1, θ2 (deg)\n";
    for t in grid(0.0, 10.0, 10) {
        let p = path.position(t);
        let target = Point2::new(p.x, p.y);
        let (down, up, row) = both_elbows(&robot, t, target);
        let c2 = (target.coords.norm_squared() - 2.0 * 0.0625) / (2.0 * 0.0625);
        close(down[1], c2.acos(), 1e-12);
        close(up[1], -c2.acos(), 1e-12);
        out += &row;
    }

    // The pipeline: knots within 0.5 mm, a Procedure 1 spline per joint, the path's own end
    // states (at rest: the law is rest to rest), as the Cartesian stage gives them (the
    // checks reported, not enforced: enforced, Procedure 1's knots would be graded anew).
    let tolerances = slides::EXAMPLE_363_TOLERANCES;
    let plan = Pipeline::new(&robot, Elbow::Down, &path, tolerances)
        .settings(slides::example_363_settings())
        .spline(SplineChoice::Procedure1)
        .checks(OutputChecks::Report)
        .plan()
        .unwrap();
    let r = &plan.report;
    assert_eq!((r.segments, r.lines, r.unmet), (1, 1, 0));
    assert!(r.line_deviation.position <= tolerances.position);
    // mpmath: the joints at the ends (θ2 > 0, the slides' branch).
    let (first, last) = (
        plan.knots[0].joints,
        plan.knots[plan.knots.len() - 1].joints,
    );
    close(first[0], 0.35492913749241352254, 1e-12);
    close(first[1], 0.43032462254346659971, 1e-12);
    close(last[0], 0.93432768522021070603, 1e-12);
    close(last[1], 1.4218731050216449235, 1e-12);
    // The path's own end states: at rest, so q' = 0 and J q'' = the tip's acceleration
    // (X'' = 2 a2 ± 6 a3 T along the line, Y'' = −0.25988 X''), by hand from the law.
    for (knot, end, xdd) in [
        (plan.knots[0], 0, 2.0 * -0.01318224),
        (
            plan.knots[plan.knots.len() - 1],
            1,
            2.0 * -0.01318224 + 6.0 * 0.000878816 * 10.0,
        ),
    ] {
        let qdd =
            robot.jacobian(&knot.joints).try_inverse().unwrap() * Vector2::new(xdd, -0.25988 * xdd);
        for (j, s) in r.joints.iter().enumerate() {
            let e = if end == 0 { s.start } else { s.end };
            // The stencils: velocity to rounding, acceleration to 1e-7 (mpmath: off by at most
            // 1.6e-8 rad/s²).
            assert!(e.velocity.abs() < 1e-9, "{e:?}");
            close(e.acceleration, qdd[j], 1e-7);
        }
    }
    for s in &r.joints {
        assert!(s.continuity.acceleration.value.abs() < 1e-12);
    }
    out += "\nknots: t | X, Y, Z (m) | θ1, θ2 (rad)\n";
    out += &knots(&plan.knots, 1.0);
    out += &report(r);
    insta::assert_snapshot!(out);

    // With the defaults (the reference, checks enforced) the splines themselves hold the
    // 0.5 mm along the whole line, on the Cartesian stage's own knots.
    let enforced = Pipeline::new(&robot, Elbow::Down, &path, tolerances)
        .settings(slides::example_363_settings())
        .plan()
        .unwrap();
    let e = &enforced.report;
    assert_eq!((e.knots, e.refinement_rounds), (r.knots, 0));
    assert!(e.spline_bound.position <= tolerances.position, "{e}");
    assert!(e.spline_deviation.position < 1e-7, "{e}");
}

/// Example 364: a rotation from ᴳR₁ = I to ᴳR₂ = diag(−1, −1, 1) in 10 s about Z, with the
/// rest-to-rest angle α = 3π/100 t² − π/500 t³ (rad). Printed: correct.
#[test]
fn example_364_rotation_about_z() {
    let alpha = slides::example_364_law().unwrap();
    for (a, expected) in alpha
        .coefficients()
        .iter()
        .zip([0.0, 0.0, 3.0 * PI / 100.0, -PI / 500.0])
    {
        close(*a, expected, 1e-12);
    }
    let path = slides::example_364().unwrap();
    let r2 = Matrix3::new(-1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 1.0);
    let mut out = coefficients_in(&alpha, 1.0) + &table(&alpha, &grid(0.0, 10.0, 4), 1.0);
    out += "t | α (rad) | R row 1 | R row 2\n";
    for k in 0..=20 {
        let t = 0.5 * f64::from(k);
        let a = 3.0 * PI / 100.0 * t * t - PI / 500.0 * t * t * t;
        let (s, c) = a.sin_cos();
        let expected = Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
        let m = path.orientation(t).to_rotation_matrix().into_inner();
        assert!((m - expected).abs().max() < 1e-15, "t = {t}");
        if k % 5 == 0 {
            out += &format!(
                "{} | {} | {}, {}, {} | {}, {}, {}\n",
                fmt(t),
                fmt(a),
                fmt(m[(0, 0)]),
                fmt(m[(0, 1)]),
                fmt(m[(0, 2)]),
                fmt(m[(1, 0)]),
                fmt(m[(1, 1)]),
                fmt(m[(1, 2)])
            );
        }
    }
    assert!(
        (path.orientation(10.0).to_rotation_matrix().into_inner() - r2)
            .abs()
            .max()
            < 1e-15
    );
    insta::assert_snapshot!(out);
}

/// Example 366: X = 1 − 6t² + 4t³ (printed: correct), Y = 1.5, and the joint paths by inverse
/// kinematics (unit links: the slides state none). The slides' printed inverse is wrong twice
/// (docs/errata.md): θ2's half-angle formula does not use r² = X² + Y², and θ1's fraction is
/// upside down (it gives 90° − θ1). Reference values computed independently with mpmath.
#[test]
fn example_366_joint_path_for_a_line() {
    let x = slides::example_366_law().unwrap();
    for (a, expected) in x.coefficients().iter().zip([1.0, 0.0, -6.0, 4.0]) {
        close(*a, expected, 1e-12);
    }
    let (robot, path): (Planar2R, _) = slides::example_366().unwrap();
    let (l1, l2) = slides::EXAMPLE_366_LENGTHS;
    // mpmath, 30 digits: θ2 = acos((X² + Y² − 2)/2), θ1 = atan2(Y, X) ∓ atan2(sin θ2, 1 + cos θ2).
    let reference = [
        (
            0.0,
            30.651026200764933,
            51.31781254651056,
            81.968838747275493,
        ),
        (
            0.25,
            30.967326787626834,
            68.818216852419109,
            99.785543640045942,
        ),
        (
            0.5,
            48.590377890729141,
            82.819244218541719,
            131.40962210927086,
        ),
        (
            0.75,
            80.214456359954058,
            68.818216852419109,
            149.03267321237317,
        ),
        (
            1.0,
            98.031161252724507,
            51.31781254651056,
            149.34897379923507,
        ),
    ];
    for (t, down1, down2, up1) in reference {
        let p = path.position(t);
        close(p.x, 1.0 - 6.0 * t * t + 4.0 * t * t * t, 1e-15);
        assert_eq!(p.y, 1.5);
        let target = Point2::new(p.x, p.y);
        let (down, up, _) = both_elbows(&robot, t, target);
        close(down[0] * TO_DEG, down1, 1e-13);
        close(down[1] * TO_DEG, down2, 1e-13);
        close(up[0] * TO_DEG, up1, 1e-13);
        close(up[1] * TO_DEG, -down2, 1e-13);
        // The printed θ1: atan of [X(l1 + l2 c2) + 1.5 l2 s2] / [1.5(l1 + l2 c2) − X l2 s2].
        let (s2, c2) = down[1].sin_cos();
        let printed = ((target.x * (l1 + l2 * c2) + 1.5 * l2 * s2)
            / (1.5 * (l1 + l2 * c2) - target.x * l2 * s2))
            .atan();
        let distance = |a: f64, b: f64| {
            let d = (a - b).rem_euclid(2.0 * PI);
            d.min(2.0 * PI - d)
        };
        assert!(
            distance(printed, FRAC_PI_2 - down[0]) < 1e-12
                || distance(printed + PI, FRAC_PI_2 - down[0]) < 1e-12
        );
    }
    let mut out = coefficients_in(&x, 1.0) + &table(&x, &grid(0.0, 1.0, 4), 1.0);
    out += "l1 = l2 = 1\nt | X | Y | down: θ1, θ2 (deg) | up: θ1, θ2 (deg)\n";
    for t in grid(0.0, 1.0, 8) {
        let p = path.position(t);
        out += &both_elbows(&robot, t, Point2::new(p.x, p.y)).2;
    }
    insta::assert_snapshot!(out);
}
