//! The two PUMA 560 models: round trips, all eight solutions, the mapping between them, the
//! thesis's printed equations, named poses, singularities, unreachable targets and limits.
//!
//! Expected values come from geometry worked by hand (named poses), from the thesis's printed
//! equations implemented literally here, or from a second method (the generic DH chain).

mod common;

use std::f64::consts::{FRAC_PI_2, PI};

use common::{Lcg, TURN, angle_distance, assert_same_pose, joints_distance, pose_error};
use knotpath_kinematics::mapping::{dh_dimensions, dh_to_thesis, thesis_dimensions, thesis_to_dh};
use knotpath_kinematics::{
    Arm, Boundary, CartesianVector, Elbow, JointLimits, KinematicsError, Puma560,
    Puma560Configuration, Puma560Dh, Puma560DhDimensions, Puma560Dimensions, Shoulder, Singularity,
    Wrist, dh_chain,
};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

const CASES: usize = 10_000;
const TOL: f64 = 1e-9;

fn free_dh() -> Puma560Dh {
    Puma560Dh::new(Puma560DhDimensions::CLASSIC).expect("classic dimensions are valid")
}

fn free_thesis() -> Puma560 {
    Puma560::new(Puma560Dimensions::standard()).expect("standard dimensions are valid")
}

/// Round trip in the joint vector's own configuration, for any arm with pose targets.
fn round_trip<A>(arm: &A, seed: u64) -> (f64, f64)
where
    A: Arm<Joints = [f64; 6], Target = Isometry3<f64>, Configuration = Puma560Configuration>,
{
    let mut rng = Lcg::new(seed);
    let (mut worst_p, mut worst_r) = (0.0f64, 0.0f64);
    for _ in 0..CASES {
        let q = rng.vector(&[TURN; 6]);
        let pose = arm.forward(&q);
        let config = arm.configuration(&q);
        let back = arm
            .inverse(&pose, config)
            .unwrap_or_else(|e| panic!("{q:?} in {config:?}: {e}"));
        let (dp, dr) = pose_error(&arm.forward(&back), &pose);
        worst_p = worst_p.max(dp);
        worst_r = worst_r.max(dr);
        assert_eq!(
            arm.configuration(&back),
            config,
            "q = {q:?}, back = {back:?}"
        );
        if q[4].sin().abs() > 1e-6 {
            assert!(
                joints_distance(&back, &q) < 1e-8,
                "q = {q:?}, back = {back:?}"
            );
        }
    }
    assert!(
        worst_p <= TOL && worst_r <= TOL,
        "{worst_p:e} m, {worst_r:e} rad"
    );
    (worst_p, worst_r)
}

#[test]
fn dh_round_trip_over_ten_thousand_joint_vectors() {
    round_trip(&free_dh(), 1);
}

#[test]
fn thesis_round_trip_over_ten_thousand_joint_vectors() {
    round_trip(&free_thesis(), 2);
}

/// Generic means away from every singularity: the wrist (sin θ5), the elbow (sin θ3′) and the
/// shoulder (wrist centre near the offset cylinder).
fn generic_dh(arm: &Puma560Dh, q: &[f64; 6]) -> bool {
    let w = arm.wrist_centre(q);
    let d3 = arm.dimensions().d3;
    let phi3 = arm.dimensions().d4.atan2(arm.dimensions().a3);
    q[4].sin().abs() > 1e-3
        && (q[2] + phi3).sin().abs() > 1e-3
        && (w.x.hypot(w.y) - d3.abs()) > 1e-3
}

fn all_eight<A>(arm: &A, q: &[f64; 6]) -> usize
where
    A: Arm<Joints = [f64; 6], Target = Isometry3<f64>, Configuration = Puma560Configuration>,
{
    let pose = arm.forward(q);
    let all = arm.inverse_all(&pose);
    assert_eq!(all.len(), 8, "q = {q:?}");
    assert_eq!(all.configurations(), &Puma560Configuration::ALL);
    for (i, s) in all.iter().enumerate() {
        assert_same_pose(&arm.forward(s), &pose, TOL);
        assert_eq!(arm.configuration(s), Puma560Configuration::ALL[i]);
        for other in &all[i + 1..] {
            assert!(
                joints_distance(s, other) > 1e-6,
                "{s:?} and {other:?} coincide"
            );
        }
    }
    let own = arm.configuration(q);
    let found = all.find(own).expect("own configuration present");
    assert!(joints_distance(&found, q) < 1e-8);
    all.len()
}

#[test]
fn dh_all_eight_solutions_are_distinct_and_exact() {
    let arm = free_dh();
    let mut rng = Lcg::new(3);
    let mut checked = 0;
    while checked < 2_000 {
        let q = rng.vector(&[TURN; 6]);
        if generic_dh(&arm, &q) {
            all_eight(&arm, &q);
            checked += 1;
        }
    }
}

#[test]
fn thesis_all_eight_solutions_are_distinct_and_exact() {
    let arm = free_thesis();
    let dh = Puma560Dh::from_thesis(arm.dimensions()).unwrap();
    let mut rng = Lcg::new(4);
    let mut checked = 0;
    while checked < 2_000 {
        let q = rng.vector(&[TURN; 6]);
        if generic_dh(&dh, &thesis_to_dh(&q)) {
            all_eight(&arm, &q);
            checked += 1;
        }
    }
}

#[test]
fn specialised_dh_forward_equals_the_generic_chain() {
    let arm = free_dh();
    let links = arm.links();
    let mut rng = Lcg::new(5);
    for _ in 0..CASES {
        let q = rng.vector(&[TURN; 6]);
        assert_same_pose(&arm.forward(&q), &dh_chain(&links, &q), 1e-12);
    }
    // And with a tool length d6.
    let tool = Puma560Dh::new(Puma560DhDimensions {
        d6: 0.05625,
        ..Puma560DhDimensions::CLASSIC
    })
    .unwrap();
    let links = tool.links();
    for _ in 0..1_000 {
        let q = rng.vector(&[TURN; 6]);
        assert_same_pose(&tool.forward(&q), &dh_chain(&links, &q), 1e-12);
    }
    round_trip(&tool, 6);
}

/// With equal dimensions, thesis angles and DH angles related by the documented offsets give
/// the same pose to 1e-12, and the same configuration.
#[test]
fn thesis_and_dh_models_agree_under_the_mapping() {
    for (thesis, dh) in [
        (
            Puma560::new(thesis_dimensions(&Puma560DhDimensions::CLASSIC)).unwrap(),
            free_dh(),
        ),
        (
            free_thesis(),
            Puma560Dh::new(dh_dimensions(&Puma560Dimensions::standard())).unwrap(),
        ),
    ] {
        let mut rng = Lcg::new(7);
        for _ in 0..CASES {
            let qt = rng.vector(&[TURN; 6]);
            let qd = thesis_to_dh(&qt);
            assert_same_pose(&thesis.forward(&qt), &dh.forward(&qd), 1e-12);
            let back = dh_to_thesis(&qd);
            assert!(joints_distance(&back, &qt) < 1e-15);
            let (ct, cd) = (thesis.configuration(&qt), dh.configuration(&qd));
            // The two can differ only on a boundary (r = 0, θ3′ = 0 or π, θ5 = 0), which
            // random angles do not hit.
            assert_eq!(ct, cd, "qt = {qt:?}");
        }
    }
}

/// Named poses, worked by hand from the DH table and the thesis's figures.
#[test]
fn named_poses_pin_the_conventions() {
    let dh = Puma560Dh::classic();
    let c = Puma560DhDimensions::CLASSIC;
    // DH zero: upper arm along +x, forearm axis up, offset d3 along −y; tool frame = base.
    let p = dh.forward(&[0.0; 6]);
    assert!((p.translation.vector - Vector3::new(c.a2 + c.a3, -c.d3, c.d1 + c.d4)).norm() < 1e-15);
    assert!(p.rotation.angle() < 1e-15);
    // θ2 = 90°: upper arm straight up, forearm axis pointing back along −x.
    let p = dh.forward(&[0.0, FRAC_PI_2, 0.0, 0.0, 0.0, 0.0]);
    let expected = Vector3::new(-c.d4, -c.d3, c.d1 + c.a2 + c.a3);
    assert!((p.translation.vector - expected).norm() < 1e-15);
    // θ1 = 90° turns the whole arm about z.
    let p = dh.forward(&[FRAC_PI_2, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let expected = Vector3::new(c.d3, c.a2 + c.a3, c.d1 + c.d4);
    assert!((p.translation.vector - expected).norm() < 1e-15);

    // Thesis zero (figure 2a): everything vertical; the wrist centre at −d along X and −l0
    // along Y (the forearm offset tilts l3 back by δ), the flange l4 above it.
    let t = Puma560::standard();
    let d = *t.dimensions();
    let forearm = (d.l3 * d.l3 - d.l0 * d.l0).sqrt();
    let p = t.forward(&[0.0; 6]);
    let expected = Vector3::new(-d.d(), -d.l0, d.l1 + d.l2 + forearm + d.l4);
    assert!((p.translation.vector - expected).norm() < 1e-15);
    assert!(p.rotation.angle() < 1e-15);
    // θ2 = 90° tips the upper arm towards the reach direction, +Y at θ1 = 0; l3, tilted
    // back by δ from the forearm axis, now rises by l3 sin δ = l0.
    let p = t.forward(&[0.0, FRAC_PI_2, 0.0, 0.0, 0.0, 0.0]);
    let w = t.wrist_centre(&[0.0, FRAC_PI_2, 0.0, 0.0, 0.0, 0.0]);
    assert!((w - Vector3::new(-d.d(), d.l2 + forearm, d.l1 + d.l0)).norm() < 1e-15);
    assert!((p.translation.vector - (w + Vector3::new(0.0, d.l4, 0.0))).norm() < 1e-15);
    // θ1 = 90°: the reach direction is −X, the offset −Y.
    let w = t.wrist_centre(&[FRAC_PI_2, FRAC_PI_2, 0.0, 0.0, 0.0, 0.0]);
    assert!((w - Vector3::new(-(d.l2 + forearm), -d.d(), d.l1 + d.l0)).norm() < 1e-15);
    // Lefty: Wb ≥ 0 (this pose); θ2 = −90° reaches the other way: righty.
    let up = t.configuration(&[0.0, FRAC_PI_2, 0.3, 0.0, 0.5, 0.0]);
    assert_eq!(up.k(), (1, 1, 1));
    let down = t.configuration(&[0.0, -FRAC_PI_2, 0.3, 0.0, -0.5, 0.0]);
    assert_eq!(down.k(), (-1, -1, -1));
}

/// The thesis's printed equations (2), (3), (8), (12), (13), (14), implemented literally,
/// against the model. atan2(x, y) in the thesis is tan⁻¹(x/y), Rust's `x.atan2(y)`.
#[test]
fn thesis_printed_equations_hold() {
    let arm = free_thesis();
    let mut rng = Lcg::new(8);
    for _ in 0..CASES {
        let q = rng.vector(&[TURN; 6]);
        let [t1, t2, t3, t4, t5, t6] = q;
        let a = t2 + t3;
        let (v, _) = arm.direct(&q);
        // (1), reconstructed: cos r_θ = cos(θ2+θ3) cos θ5 − sin(θ2+θ3) sin θ5 cos θ4.
        let cos_theta = a.cos() * t5.cos() - a.sin() * t5.sin() * t4.cos();
        assert!((v.r_theta.cos() - cos_theta).abs() < 1e-12);
        let r_psi =
            t6 + (a.sin() * t4.sin()).atan2(t5.sin() * a.cos() + t5.cos() * a.sin() * t4.cos());
        let r_phi =
            t1 + (t5.sin() * t4.sin()).atan2(a.sin() * t5.cos() + a.cos() * t5.sin() * t4.cos());
        assert!(angle_distance(v.r_psi, r_psi) < 1e-9, "(2) at {q:?}");
        assert!(angle_distance(v.r_phi, r_phi) < 1e-9, "(3) at {q:?}");

        // Inverse equations, no-flip branch (sin θ5 > 0 means k3 = +1).
        let config = arm.configuration(&q);
        let w1 = arm.wrist_centre(&q);
        let k1 = f64::from(config.k1());
        let d = arm.dimensions().d();
        let l = (w1.x * w1.x + w1.y * w1.y - d * d).sqrt();
        let theta1 = (-k1 * w1.x).atan2(k1 * w1.y) - k1 * d.atan2(l);
        assert!(angle_distance(theta1, t1) < 1e-9, "(8) at {q:?}");
        let cos5 = a.cos() * v.r_theta.cos() + a.sin() * v.r_theta.sin() * (v.r_phi - t1).cos();
        assert!((cos5 - t5.cos()).abs() < 1e-12, "(12) at {q:?}");
        if t5.sin() > 1e-3 && v.r_theta.sin() > 1e-3 {
            let (st, ct) = v.r_theta.sin_cos();
            let theta4 = (st * (v.r_phi - t1).sin())
                .atan2(a.cos() * st * (v.r_phi - t1).cos() - a.sin() * ct);
            assert!(angle_distance(theta4, t4) < 1e-9, "(13) at {q:?}");
            let b = (a.sin() * (v.r_phi - t1).sin())
                .atan2(st * a.cos() - ct * a.sin() * (v.r_phi - t1).cos());
            assert!(angle_distance(v.r_psi - b, t6) < 1e-9, "(14) at {q:?}");
        }
    }
}

/// Equation (4) as printed, r_φ = θ1 + atan2[2 sin(θ4+θ6)/{cos(θ2+θ3) + cos r_θ}, cos(θ4+θ6)],
/// is right only when θ5 = 0; at θ4 = π, θ5 = θ2 + θ3 (also sin r_θ = 0) it is not. The crate
/// takes r_φ from the rotation matrix, which is right in every case (docs/errata.md).
#[test]
fn thesis_equation_4_holds_only_for_theta5_zero() {
    let arm = free_thesis();
    let printed = |q: &[f64; 6], cos_theta: f64| {
        q[0] + (2.0 * (q[3] + q[5]).sin() / ((q[1] + q[2]).cos() + cos_theta))
            .atan2((q[3] + q[5]).cos())
    };
    // θ2 + θ3 = 0, θ5 = 0: r_θ = 0 and r_φ = θ1 + θ4 + θ6.
    let q = [0.3, 0.5, -0.5, 0.4, 0.0, 0.2];
    let (v, _) = arm.direct(&q);
    assert!(v.r_theta.abs() < 1e-15 && v.r_psi == 0.0);
    assert!(angle_distance(v.r_phi, 0.9) < 1e-15);
    assert!(angle_distance(printed(&q, 1.0), 0.9) < 1e-15);
    // θ4 = π, θ5 = θ2 + θ3 = 2: also r_θ = 0, and r_φ = θ1 + π + θ6 (Rx(−β)·Rz(π)·Rx(−β)
    // = Rz(π)); the printed form gives θ1 + π + 1.294 instead of θ1 + π + 0.8.
    let q = [0.3, 1.2, 0.8, PI, 2.0, 0.8];
    let (v, _) = arm.direct(&q);
    assert!(v.r_theta.abs() < 1e-12 && v.r_psi == 0.0);
    let truth = 0.3 + PI + 0.8;
    assert!(angle_distance(v.r_phi, truth) < 1e-12);
    assert!(angle_distance(printed(&q, 1.0), truth) > 0.1);
    // The vector still describes the pose.
    assert_same_pose(&v.to_isometry(), &arm.forward(&q), 1e-12);
}

#[test]
fn cartesian_vector_round_trip() {
    let arm = Puma560::standard();
    let mut rng = Lcg::new(9);
    for _ in 0..1_000 {
        let q = rng.vector(&[TURN; 6]);
        let pose = arm.forward(&q);
        let (v, config) = arm.direct(&q);
        assert!((0.0..=PI).contains(&v.r_theta));
        assert_same_pose(&v.to_isometry(), &pose, 1e-12);
        assert_same_pose(
            &CartesianVector::from_isometry(&pose).to_isometry(),
            &pose,
            1e-12,
        );
        let free = free_thesis();
        let back = free.inverse_vector(&v, config).unwrap();
        assert_same_pose(&free.forward(&back), &pose, TOL);
    }
}

/// At θ5 = 0 (and within the tolerance of it) θ4 is kept and θ6 takes θ4 + θ6.
#[test]
fn wrist_singularity_keeps_theta4() {
    for arm_q in [
        [0.3, 0.9, -2.1, 0.4, 0.0, -0.2],
        [0.3, 0.9, -2.1, 0.4, 1e-13, -0.2],
    ] {
        let dh = free_dh();
        let pose = dh.forward(&arm_q);
        let config = Puma560Configuration::new(Shoulder::Right, Elbow::Up, Wrist::NoFlip);
        let config = if dh.inverse(&pose, config).is_ok() {
            config
        } else {
            dh.configuration(&arm_q)
        };
        let q = dh.inverse(&pose, config).unwrap();
        assert_eq!(q[3], 0.0);
        assert!(angle_distance(q[5], 0.2).abs() < 1e-9);
        assert_same_pose(&dh.forward(&q), &pose, 1e-12);
        let kept = dh.inverse_keeping_theta4(&pose, config, 0.4).unwrap();
        assert!((kept[3] - 0.4).abs() < 1e-15);
        assert_same_pose(&dh.forward(&kept), &pose, 1e-12);

        let thesis = free_thesis();
        let pose = thesis.forward(&arm_q);
        let config = thesis.configuration(&arm_q);
        let q = thesis.inverse(&pose, config).unwrap();
        assert_eq!(q[3], 0.0);
        assert!(angle_distance(q[5], 0.2).abs() < 1e-9);
        let kept = thesis.inverse_keeping_theta4(&pose, config, -1.0).unwrap();
        assert_eq!(kept[3], -1.0);
        assert_same_pose(&thesis.forward(&kept), &pose, 1e-12);
        // inverse_all at the singularity: flip and no-flip coincide in pose, both exact.
        for s in &thesis.inverse_all(&pose) {
            assert_same_pose(&thesis.forward(s), &pose, 1e-12);
        }
    }
}

/// Stretched and folded elbows (the thesis's dead point, |cos θ3′| = 1): both elbow branches
/// give the same joints, and they reproduce the pose.
#[test]
fn dead_point_elbow() {
    let dh = free_dh();
    let phi3 = Puma560DhDimensions::CLASSIC
        .d4
        .atan2(Puma560DhDimensions::CLASSIC.a3);
    let q = [0.2, 0.4, -phi3, 0.3, 0.6, 0.1];
    let pose = dh.forward(&q);
    let up = dh
        .inverse(
            &pose,
            Puma560Configuration::new(Shoulder::Right, Elbow::Up, Wrist::NoFlip),
        )
        .unwrap();
    let down = dh
        .inverse(
            &pose,
            Puma560Configuration::new(Shoulder::Right, Elbow::Down, Wrist::NoFlip),
        )
        .unwrap();
    assert!(joints_distance(&up, &down) < 1e-6);
    assert_same_pose(&dh.forward(&up), &pose, 1e-9);
    assert_same_pose(&dh.forward(&down), &pose, 1e-9);
}

#[test]
fn unreachable_targets_say_by_how_much() {
    let dh = free_dh();
    let c = Puma560DhDimensions::CLASSIC;
    let l3 = c.a3.hypot(c.d4);
    let at = |x: f64, y: f64, z: f64| {
        Isometry3::from_parts(Translation3::new(x, y, z), UnitQuaternion::identity())
    };
    let any = Puma560Configuration::default();
    // Far: the wrist centre (= frame 6, d6 = 0) 2 m out at shoulder height.
    match dh.inverse(&at(2.0, 0.0, c.d1), any) {
        Err(KinematicsError::Unreachable {
            boundary: Boundary::Outer,
            by,
        }) => {
            let reach = (4.0 - c.d3 * c.d3).sqrt();
            assert!((by - (reach - c.a2 - l3)).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
    // Inside the cylinder swept by the shoulder offset.
    match dh.inverse(&at(0.05, 0.0, 1.0), any) {
        Err(KinematicsError::Unreachable {
            boundary: Boundary::ShoulderOffset,
            by,
        }) => {
            assert!((by - (c.d3 - 0.05)).abs() < 1e-15);
        }
        other => panic!("{other:?}"),
    }
    // On the cylinder at shoulder height: the wrist centre at the shoulder, nearer than the
    // folded arm reaches (l3 − a2 = 0.477 mm).
    match dh.inverse(&at(c.d3, 0.0, c.d1), any) {
        Err(KinematicsError::Unreachable {
            boundary: Boundary::Inner,
            by,
        }) => {
            assert!((by - (l3 - c.a2)).abs() < 1e-12);
        }
        other => panic!("{other:?}"),
    }
    assert!(dh.inverse_all(&at(2.0, 0.0, c.d1)).is_empty());
    // The thesis model reports the same for the same arm.
    let thesis = Puma560::new(thesis_dimensions(&c)).unwrap();
    assert!(matches!(
        thesis.inverse(&at(2.0, 0.0, c.d1), any),
        Err(KinematicsError::Unreachable {
            boundary: Boundary::Outer,
            ..
        })
    ));
}

#[test]
fn shoulder_singularity_without_offset() {
    let dims = Puma560DhDimensions {
        d3: 0.0,
        ..Puma560DhDimensions::CLASSIC
    };
    let dh = Puma560Dh::new(dims).unwrap();
    let pose = Isometry3::from_parts(Translation3::new(0.0, 0.0, 1.2), UnitQuaternion::identity());
    assert_eq!(
        dh.inverse(&pose, Puma560Configuration::default()),
        Err(KinematicsError::Singular(Singularity::Shoulder))
    );
}

#[test]
fn joint_limits_are_reported_per_solution() {
    let dh = Puma560Dh::classic();
    let q = [0.3, 0.9, -2.1, 0.4, 0.7, -0.2];
    let all = dh.inverse_all(&dh.forward(&q));
    assert_eq!(all.len(), 8);
    let limits = dh.limits();
    let mut outside = 0;
    for s in all.detailed() {
        let inside = s
            .joints
            .iter()
            .zip(limits)
            .all(|(a, l)| l.lower <= *a && *a <= l.upper);
        assert_eq!(s.within_limits, inside);
        if !inside {
            outside += 1;
            assert!(matches!(
                dh.inverse(&dh.forward(&q), s.configuration),
                Err(KinematicsError::OutOfLimits { .. })
            ));
        }
    }
    assert!(outside > 0 && outside < 8, "{outside} outside");
    assert!(all.within_limits().any(|s| joints_distance(s, &q) < 1e-9));
    // Limits in degrees convert at the edge.
    assert_eq!(limits[1], JointLimits::from_degrees(-45.0, 225.0));
    assert!(dh.check_joints(&[0.0, -1.0, 0.0, 0.0, 0.0, 0.0]).is_err());
}

#[test]
fn bad_input_is_an_error_naming_the_value() {
    let dh = Puma560Dh::classic();
    let mut pose = dh.forward(&[0.0; 6]);
    pose.translation.vector.y = f64::NAN;
    assert!(matches!(
        dh.inverse(&pose, Puma560Configuration::default()),
        Err(KinematicsError::NonFinite { name: "pose y", .. })
    ));
    assert!(dh.inverse_all(&pose).is_empty());
    assert!(matches!(
        dh.checked_forward(&[0.0, 0.0, f64::INFINITY, 0.0, 0.0, 0.0]),
        Err(KinematicsError::NonFinite {
            name: "joint angle 3",
            ..
        })
    ));
    assert!(matches!(
        Puma560Dh::new(Puma560DhDimensions {
            a2: -0.4,
            ..Puma560DhDimensions::CLASSIC
        }),
        Err(KinematicsError::InvalidDimension { name: "a2", .. })
    ));
    assert!(matches!(
        Puma560::new(Puma560Dimensions {
            l0: 1.0,
            ..Puma560Dimensions::standard()
        }),
        Err(KinematicsError::InvalidDimension { name: "l0", .. })
    ));
    assert!(matches!(
        dh.with_limits([JointLimits::new(1.0, -1.0); 6]),
        Err(KinematicsError::InvalidLimits { joint: 0, .. })
    ));
    let message = KinematicsError::Unreachable {
        boundary: Boundary::Outer,
        by: 0.25,
    }
    .to_string();
    assert_eq!(
        message,
        "target unreachable: 0.25 m beyond the outer reach of the arm"
    );
}

/// With the classic joint limits, joint vectors drawn inside them come back inside them (a
/// principal value outside is shifted by 2π), equal to the original modulo 2π.
#[test]
fn classic_limits_round_trip() {
    let arm = Puma560Dh::classic();
    let limits: Vec<(f64, f64)> = arm.limits().iter().map(|l| (l.lower, l.upper)).collect();
    let ranges: [(f64, f64); 6] = std::array::from_fn(|i| limits[i]);
    let mut rng = Lcg::new(10);
    for _ in 0..CASES {
        let q = rng.vector(&ranges);
        let pose = arm.forward(&q);
        let back = arm.inverse(&pose, arm.configuration(&q)).unwrap();
        assert!(arm.check_joints(&back).is_ok(), "{back:?}");
        assert_same_pose(&arm.forward(&back), &pose, TOL);
        if q[4].sin().abs() > 1e-6 {
            assert!(joints_distance(&back, &q) < 1e-8);
        }
    }
}

/// The thesis's dead point (|cos θ3′| = 1): the stretched arm, both elbow branches equal.
#[test]
fn thesis_dead_point() {
    let arm = free_thesis();
    let delta = arm.dimensions().delta();
    // θ3′ = 0: θ3 = δ.
    let q = [0.4, 0.3, delta, 0.2, 0.9, -0.4];
    let pose = arm.forward(&q);
    let k = |k2| Puma560Configuration::from_k(arm.configuration(&q).k1(), k2, 1).unwrap();
    let up = arm.inverse(&pose, k(1)).unwrap();
    let down = arm.inverse(&pose, k(-1)).unwrap();
    assert!(joints_distance(&up, &down) < 1e-6);
    assert_same_pose(&arm.forward(&up), &pose, TOL);
    assert_same_pose(&arm.forward(&down), &pose, TOL);
    // A hair beyond the stretched reach is unobtainable (|cos θ3′| > 1), by that hair.
    let w = arm.wrist_centre(&q);
    let shoulder = Vector3::new(0.0, 0.0, arm.dimensions().l1);
    let beyond = Isometry3::from_parts(
        Translation3::from(pose.translation.vector + (w - shoulder).normalize() * 1e-6),
        pose.rotation,
    );
    assert!(matches!(
        arm.inverse(&beyond, k(1)),
        Err(KinematicsError::Unreachable {
            boundary: Boundary::Outer,
            ..
        })
    ));
}
