//! The paper's section 7 formulas (rebuilt in `plane`) against the geometry in space: every
//! in-plane quantity is recomputed here from the 3-D joint positions of the kinematics
//! crate, by another route, at random poses and spheres.

use knotpath_avoidance::Sphere;
use knotpath_avoidance::distance::segment_point_distance;
use knotpath_avoidance::plane::{ArmPlane, paper_theta1_min, theta1_half_range};
use knotpath_kinematics::Sir1;
use knotpath_testkit::Lcg;
use nalgebra::{Point3, Vector3};

const CASES: usize = 4000;

struct Case {
    arm: Sir1,
    sphere: Sphere,
    q: [f64; 3],
}

fn random_case(rng: &mut Lcg) -> Case {
    let arm = Sir1::new(
        rng.uniform(0.0, 2.0),
        rng.uniform(0.5, 4.0),
        rng.uniform(0.5, 3.0),
    )
    .expect("valid dimensions");
    let radius = rng.uniform(0.2, 2.5);
    let distance = radius + rng.uniform(0.05, 4.0);
    let azimuth = rng.uniform(-3.0, 3.0);
    let sphere = Sphere {
        centre: Point3::new(
            distance * azimuth.cos(),
            distance * azimuth.sin(),
            rng.uniform(-2.0, 3.0),
        ),
        radius,
    };
    // θ1 near the azimuth or its opposite, so the plane usually cuts the sphere.
    let back = if rng.uniform(0.0, 1.0) < 0.3 {
        std::f64::consts::PI
    } else {
        0.0
    };
    let theta1 = azimuth + back + rng.uniform(-0.6, 0.6);
    let q = [theta1, rng.uniform(-3.1, 3.1), rng.uniform(-3.1, 3.1)];
    Case { arm, sphere, q }
}

/// The centre's projection onto the arm's plane, and the plane's unit vectors (reach
/// direction, up).
fn projection(case: &Case) -> (Point3<f64>, Vector3<f64>) {
    let along = Vector3::new(case.q[0].cos(), case.q[0].sin(), 0.0);
    let normal = Vector3::new(-case.q[0].sin(), case.q[0].cos(), 0.0);
    let c = case.sphere.centre;
    (c - normal * normal.dot(&c.coords), along)
}

/// The signed distance of point p from the line through a with direction u in the plane
/// (positive when the line passes above, counter-clockwise of, p), in space.
fn signed_line_distance(
    a: &Point3<f64>,
    u: &Vector3<f64>,
    p: &Point3<f64>,
    normal: &Vector3<f64>,
) -> f64 {
    // In the plane with basis (along, up), counter-clockwise is about −normal... compute the
    // cross product in space and project it on the plane's normal n = along × up.
    (p - a).cross(u).dot(normal)
}

#[test]
fn the_circle_and_the_in_plane_distances_are_the_spatial_ones() {
    let mut rng = Lcg::new(11);
    for _ in 0..CASES {
        let case = random_case(&mut rng);
        let (d1, a2, a3) = (case.arm.d1(), case.arm.a2(), case.arm.a3());
        let plane = ArmPlane::new(&case.sphere, case.q[0]);
        let (projected, along) = projection(&case);
        let up = Vector3::z();
        let n = along.cross(&up);
        let joints = case.arm.joint_positions(&case.q);
        // The off-plane distance and the circle.
        let off = (case.sphere.centre - projected).norm();
        assert!((plane.off_plane.abs() - off).abs() < 1e-12);
        assert!((plane.reach - projected.coords.dot(&along)).abs() < 1e-12);
        match plane.radius {
            Some(r) => assert!((r * r + off * off - case.sphere.radius.powi(2)).abs() < 1e-10),
            None => assert!(off >= case.sphere.radius * (1.0 - 1e-12)),
        }
        // D′ and P: the distances from the shoulder and the elbow to the circle's centre.
        let (d_prime, delta) = plane.shoulder_view(d1);
        assert!((d_prime - (projected - joints.shoulder).norm()).abs() < 1e-12);
        let (p, _) = plane.elbow_view(d1, a2, case.q[1]);
        assert!((p - (projected - joints.elbow).norm()).abs() < 1e-12);
        // The paper's P = √(a2² − 2 a2 √(D′² − L2²) + D′²), with √(D′² − L2²) = f2.
        let link2 = plane.link2(d1, a2, case.q[1]);
        let paper_p = (a2 * a2 - 2.0 * a2 * link2.foot + d_prime * d_prime).sqrt();
        assert!((paper_p - p).abs() < 1e-9 * p.max(1.0));
        // L2 = D′ sin(θ2 + δ) is the signed distance of the centre from link 2's line.
        let u2 = (joints.elbow - joints.shoulder) / a2;
        let l2 = signed_line_distance(&joints.shoulder, &u2, &projected, &n);
        assert!(
            (link2.distance - l2).abs() < 1e-12,
            "{} vs {l2}",
            link2.distance
        );
        assert!((link2.distance - d_prime * (case.q[1] + delta).sin()).abs() < 1e-12);
        let link3 = plane.link3(d1, a2, a3, case.q[1], case.q[2]);
        let u3 = (joints.tip - joints.elbow) / a3;
        let l3 = signed_line_distance(&joints.elbow, &u3, &projected, &n);
        assert!((link3.distance - l3).abs() < 1e-12);
        // The printed L3 = P cos(θ3 − γ), γ = arctan(L2, a2 − √(D′² − L2²)), holds with the
        // sign of θ3 flipped: L3 = P cos(θ3 + γ), γ = atan2(a2 − f2, L2).
        let gamma = (a2 - link2.foot).atan2(link2.distance);
        assert!((p * (case.q[2] + gamma).cos() - l3).abs() < 1e-12 * p.max(1.0));
        // The paper's tests (L ≥ r, K > a, and a disc behind the link) decide exactly what
        // the segment's distance in space decides, away from the boundary.
        for (view, (a, b)) in [
            (link2, (joints.shoulder, joints.elbow)),
            (link3, (joints.elbow, joints.tip)),
        ] {
            let clearance =
                segment_point_distance(&a, &b, &case.sphere.centre) - case.sphere.radius;
            if clearance.abs() > 1e-9 {
                assert_eq!(view.hits, clearance < 0.0, "{clearance}");
            }
        }
    }
}

#[test]
fn the_minimum_angles_touch_the_circle() {
    let mut rng = Lcg::new(12);
    let mut checked = [0; 4];
    for _ in 0..CASES {
        let case = random_case(&mut rng);
        let (d1, a2, a3) = (case.arm.d1(), case.arm.a2(), case.arm.a3());
        let plane = ArmPlane::new(&case.sphere, case.q[0]);
        let Some(r) = plane.radius else { continue };
        // θ2min: link 2's line tangent from above, L2 = r.
        if let Some(theta2) = plane.theta2_tangent(d1) {
            assert!((plane.link2(d1, a2, theta2).distance - r).abs() < 1e-9);
            checked[0] += 1;
        }
        // θ3min (rebuilt): link 3's line tangent from above, L3 = r.
        if let Some(theta3) = plane.theta3_tangent(d1, a2, case.q[1]) {
            assert!((plane.link3(d1, a2, a3, case.q[1], theta3).distance - r).abs() < 1e-9);
            checked[1] += 1;
        }
        // The "over" edges: the segment touches the sphere there (distance in space R) and
        // cuts it a little short of the edge (counter-clockwise edges for a disc in front of
        // the axis, clockwise behind).
        let sense = if plane.reach >= 0.0 { 1.0 } else { -1.0 };
        if let Some(theta2) = plane.theta2_over(d1, a2) {
            let q = [case.q[0], theta2, case.q[2]];
            let j = case.arm.joint_positions(&q);
            let c = segment_point_distance(&j.shoulder, &j.elbow, &case.sphere.centre);
            assert!((c - case.sphere.radius).abs() < 1e-9, "{c}");
            let below = [case.q[0], theta2 - sense * 1e-6, case.q[2]];
            let j = case.arm.joint_positions(&below);
            assert!(
                segment_point_distance(&j.shoulder, &j.elbow, &case.sphere.centre)
                    < case.sphere.radius
            );
            checked[2] += 1;
        }
        if let Some(theta3) = plane.theta3_over(d1, a2, a3, case.q[1]) {
            let q = [case.q[0], case.q[1], theta3];
            let j = case.arm.joint_positions(&q);
            let elbow_out = (j.elbow - case.sphere.centre).norm() > case.sphere.radius + 1e-6;
            if elbow_out {
                let c = segment_point_distance(&j.elbow, &j.tip, &case.sphere.centre);
                assert!((c - case.sphere.radius).abs() < 1e-9, "{c}");
                let j = case
                    .arm
                    .joint_positions(&[case.q[0], case.q[1], theta3 - sense * 1e-6]);
                assert!(
                    segment_point_distance(&j.elbow, &j.tip, &case.sphere.centre)
                        < case.sphere.radius
                );
                checked[3] += 1;
            }
        }
    }
    assert!(checked.iter().all(|&n| n > 200), "{checked:?}");
}

#[test]
fn the_theta1_range_and_the_papers_theta1_min() {
    let mut rng = Lcg::new(13);
    let mut fixed_points = 0;
    for _ in 0..CASES {
        let case = random_case(&mut rng);
        let half = theta1_half_range(&case.sphere).unwrap();
        // At the range's edge the plane touches the sphere.
        let edge = ArmPlane::new(&case.sphere, case.sphere.azimuth() + half);
        assert!((edge.off_plane.abs() - case.sphere.radius).abs() < 1e-12);
        // The paper's θ1min at the exact tangent offset is that offset (a fixed point): find,
        // by bisection here, the offset at which link 2's line is R from the centre in space.
        let (d1, theta2) = (case.arm.d1(), case.q[1]);
        let line_distance = |offset: f64| {
            let plane = ArmPlane::new(&case.sphere, case.sphere.azimuth() + offset);
            let l2 = plane.link2(d1, 1.0, theta2).distance;
            (l2 * l2 + plane.off_plane * plane.off_plane).sqrt()
        };
        let (mut lo, mut hi) = (0.0, half);
        if line_distance(lo) >= case.sphere.radius {
            continue;
        }
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if line_distance(mid) < case.sphere.radius {
                lo = mid
            } else {
                hi = mid
            }
        }
        let plane = ArmPlane::new(&case.sphere, case.sphere.azimuth() + hi);
        let l2 = plane.link2(d1, 1.0, theta2).distance;
        let paper = paper_theta1_min(&case.sphere, l2).unwrap();
        assert!((paper - hi).abs() < 1e-9, "{paper} vs {hi}");
        fixed_points += 1;
    }
    assert!(fixed_points > 500, "{fixed_points}");
    let inside = Sphere {
        centre: Point3::new(1.0, 0.0, 0.0),
        radius: 1.0,
    };
    assert!(theta1_half_range(&inside).is_err());
}
