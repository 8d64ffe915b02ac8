//! The SIR-1 paper's Examples 1 and 2 (seed 002, section 9): d1 = 1, a2 = 3, a3 = 2 (m);
//! D = 4, R = 2, the sphere centred at (4, 0, 0) around a cube of edge 2R/√3; 1 s from start
//! to goal (the paper states no times). The straight joint path (Figures 4 and 6) collides;
//! the planned one (Figures 5 and 7) clears both the sphere and the cube, which an independent
//! check written here (point-to-segment distances, the axis-aligned box distance) confirms
//! at 2,001 instants and 201 points per link. The placement of the sphere and the other
//! choices are in docs/avoidance.md and docs/errata.md.

mod common;

use common::{close, fmt};
use knotpath::avoidance::{Adjustment, AvoidancePlan, Mode, Settings, paper, plan_points};
use knotpath::kinematics::Sir1;
use nalgebra::{Point3, Vector3};

/// The planned (or straight) path of an example.
fn example(points: [[f64; 3]; 2]) -> (Sir1, AvoidancePlan) {
    let (arm, obstacle) = (paper::arm(), paper::obstacle().expect("D > R"));
    let (p0, pf) = paper::end_points(points);
    let plan =
        plan_points(&arm, &obstacle, &p0, &pf, &Settings::default()).expect("the example plans");
    (arm, plan)
}

/// Signed distance from `p` to the paper's cube (axis aligned, centre (4, 0, 0), half edge
/// R/√3), written out here: outside, the distance to the box; inside, minus the depth.
fn cube_distance(p: &Point3<f64>) -> f64 {
    let half = paper::OBSTACLE_RADIUS / 3f64.sqrt();
    let d = (p - Point3::new(paper::OBSTACLE_DISTANCE, 0.0, 0.0)).abs() - Vector3::repeat(half);
    let outside = d.map(|x| x.max(0.0)).norm();
    outside + d.max().min(0.0)
}

/// The smallest sphere and cube clearances of the three links along a trajectory, sampled
/// at `instants` + 1 times and `points` + 1 points per link.
fn brute_force(
    arm: &Sir1,
    plan: &AvoidancePlan,
    straight: bool,
    instants: usize,
    points: usize,
) -> (f64, f64) {
    let path = if straight {
        &plan.straight_path
    } else {
        &plan.trajectory
    };
    let centre = Point3::new(paper::OBSTACLE_DISTANCE, 0.0, 0.0);
    let (t0, tf) = (path.start_time(), path.end_time());
    let (mut sphere, mut cube) = (f64::INFINITY, f64::INFINITY);
    let mut q = [0.0; 3];
    for i in 0..=instants {
        path.positions_into(t0 + (tf - t0) * i as f64 / instants as f64, &mut q);
        for (a, b) in arm.joint_positions(&q).links() {
            for k in 0..=points {
                let p = a + (b - a) * (k as f64 / points as f64);
                sphere = sphere.min((p - centre).norm() - paper::OBSTACLE_RADIUS);
                cube = cube.min(cube_distance(&p));
            }
        }
    }
    (sphere, cube)
}

fn summary(name: &str, plan: &AvoidancePlan) -> String {
    let mut out = format!(
        "{name}: mode {:?}, {} via points ({} adjusted), {} refinements, margin {} m\n",
        plan.mode,
        plan.via_points.len(),
        plan.via_points
            .iter()
            .filter(|v| v.adjustment != Adjustment::Kept)
            .count(),
        plan.refinements,
        fmt(plan.margin)
    );
    for (what, check) in [
        ("straight", &plan.straight),
        ("planned", &plan.verification),
    ] {
        let (ls, s) = check.min_sphere();
        let (lc, c) = check.min_cube();
        out += &format!(
            "  {what}: sphere {} m (link {}, {} s), cube {} m (link {}, {} s), certified {} m\n",
            fmt(s.value),
            ls,
            fmt(s.time),
            fmt(c.value),
            lc,
            fmt(c.time),
            fmt(check.certified())
        );
    }
    let mut q = [0.0; 3];
    out += "  t (s) | straight θ1, θ2, θ3 (deg) | planned θ1, θ2, θ3 (deg)\n";
    for k in 0..=4 {
        let t = f64::from(k) / 4.0;
        plan.straight_path.positions_into(t, &mut q);
        let s = q.map(|a| fmt(a.to_degrees())).join(", ");
        plan.trajectory.positions_into(t, &mut q);
        out += &format!(
            "  {} | {s} | {}\n",
            fmt(t),
            q.map(|a| fmt(a.to_degrees())).join(", ")
        );
    }
    out
}

/// Plans an example and checks it against the brute force: the straight path collides (by
/// the independent check and by the crate's), the planned one clears both the sphere and the
/// cube, and the brute force finds nothing below the crate's certified bound.
fn planned(name: &str, points: [[f64; 3]; 2], mode: Mode) -> (Sir1, AvoidancePlan) {
    let (arm, plan) = example(points);
    assert_eq!(plan.mode, Some(mode), "{name}");
    let (sphere, cube) = brute_force(&arm, &plan, true, 200, 50);
    assert!(sphere < 0.0 && cube < 0.0, "{name}: {sphere} {cube}");
    assert!(plan.straight.min_sphere().1.value < 0.0);
    let (sphere, cube) = brute_force(&arm, &plan, false, 2000, 200);
    assert!(sphere > 0.0 && cube > 0.0, "{name}: {sphere} {cube}");
    assert!(plan.verification.is_clear());
    assert!(sphere >= plan.verification.certified() - 1e-12);
    assert!(sphere >= plan.verification.min_sphere().1.value - 1e-12);
    (arm, plan)
}

/// Example 1, Figures 4 and 5: (0, 3, 1) → (0, −3, 1), over the obstacle (mode 0).
#[test]
fn sir1_example_1_goes_over() {
    let (arm, plan) = planned("Example 1", paper::EXAMPLE_1, Mode::Over);
    // Halfway along the straight path θ1 = 0 and the tip is at (3, 0, 1), √2 from the
    // centre: √2 − 2 to the sphere. It is inside the cube too (|x − 4| = |z| = 1 below the
    // half edge 2/√3), 2/√3 − 1 from its faces x = 4 − 2/√3 and z = 2/√3 (by hand).
    let mut q = [0.0; 3];
    plan.straight_path.positions_into(0.5, &mut q);
    let tip = arm.tip(&q);
    close(tip.x, 3.0, 1e-12);
    close(tip.y, 0.0, 1e-12);
    close(tip.z, 1.0, 1e-12);
    close(
        (tip - Point3::new(4.0, 0.0, 0.0)).norm() - 2.0,
        2f64.sqrt() - 2.0,
        1e-12,
    );
    close(cube_distance(&tip), 1.0 - 2.0 / 3f64.sqrt(), 1e-12);
    insta::assert_snapshot!(summary("Example 1", &plan));
}

/// Example 2, Figures 6 and 7: (3, 0, −2) → (3, 0, 2), around the obstacle by θ1 (mode 1),
/// from elbow down to elbow up (each end clears the sphere in one elbow only).
#[test]
fn sir1_example_2_goes_around() {
    let (_, plan) = planned("Example 2", paper::EXAMPLE_2, Mode::Around);
    let [first, last] = plan.configurations.expect("planned from points");
    assert_ne!(first.elbow, last.elbow);
    insta::assert_snapshot!(summary("Example 2", &plan));
}
