//! The paper's Examples 1 and 2 (section 9): d1 = 1, a2 = 3, a3 = 2; D = 4, R = 2, the sphere
//! centred at (4, 0, 0). The straight joint path collides; the planned one is certified
//! clear, and an independent brute-force check over 5,000 instants agrees.

mod common;

use common::{brute_along, example_joints, fmt, front};
use knotpath_avoidance::plane::ArmPlane;
use knotpath_avoidance::{
    Adjustment, AvoidanceError, AvoidancePlan, Failure, Mode, ModeChoice, Settings, paper, plan,
    plan_points,
};
use knotpath_kinematics::{Elbow, Sir1Configuration};

/// Instants of the independent check.
const BRUTE_SAMPLES: usize = 5000;

fn report(plan: &AvoidancePlan) -> String {
    let mut out = format!(
        "mode {:?}, {} via points, {} refinements, margin {} m\n",
        plan.mode,
        plan.via_points.len(),
        plan.refinements,
        fmt(plan.margin)
    );
    for (name, check) in [
        ("straight", &plan.straight),
        ("planned", &plan.verification),
    ] {
        out += &format!(
            "{name}: {} samples, certified {}\n",
            check.samples,
            fmt(check.certified())
        );
        for (k, link) in check.links.iter().enumerate() {
            out += &format!(
                "  link {}: sphere {} at {} s, cube {} at {} s\n",
                k + 1,
                fmt(link.sphere.value),
                fmt(link.sphere.time),
                fmt(link.cube.value),
                fmt(link.cube.time)
            );
        }
    }
    out += "via points: t (s) | θ1, θ2, θ3 (deg) | adjustment\n";
    for v in &plan.via_points {
        let tag = match v.adjustment {
            Adjustment::Kept => "kept".to_owned(),
            Adjustment::Around => "around (θ1)".to_owned(),
            Adjustment::Over { theta2, theta3 } => format!("over (θ2 {theta2}, θ3 {theta3})"),
        };
        out += &format!(
            "  {} | {} | {tag}\n",
            fmt(v.time),
            v.joints.map(|a| fmt(a.to_degrees())).join(", ")
        );
    }
    out
}

/// The checks every example's plan must pass, with the trajectory's brute-force minimum.
fn check(plan: &AvoidancePlan) {
    let arm = paper::arm();
    let obstacle = paper::obstacle().expect("the paper's obstacle");
    // The straight path collides: negative clearance, to the sphere and to the cube.
    assert!(plan.straight.min_sphere().1.value < 0.0);
    assert!(plan.straight.min_cube().1.value < 0.0);
    let (straight_brute, _) = brute_along(&arm, &obstacle, &plan.straight_path, BRUTE_SAMPLES);
    assert!(straight_brute < 0.0);
    // The planned path does not, at 1,000 instants or more, and certified between them.
    assert!(plan.verification.samples >= 1000);
    assert!(plan.verification.certified() >= 0.0);
    assert!(plan.verification.min_sphere().1.value >= plan.verification.certified());
    assert!(plan.verification.min_cube().1.value >= 0.0);
    let (brute, time) = brute_along(&arm, &obstacle, &plan.trajectory, BRUTE_SAMPLES);
    assert!(brute >= 0.0, "brute-force clearance {brute} at {time} s");
    // The certified bound is below the brute force (which can only overestimate).
    assert!(plan.verification.certified() <= brute + 1e-12);
    // The trajectory passes through its via points, with all joints at common times.
    let mut q = [0.0; 3];
    for v in &plan.via_points {
        plan.trajectory.positions_into(v.time, &mut q);
        for (a, b) in q.iter().zip(&v.joints) {
            assert!((a - b).abs() < 1e-12);
        }
    }
    assert_eq!(plan.trajectory.times().len(), plan.via_points.len());
}

#[test]
fn example_1_goes_over() {
    let arm = paper::arm();
    let obstacle = paper::obstacle().unwrap();
    let (q0, qf) = example_joints(paper::EXAMPLE_1, [front(Elbow::Up); 2]);
    let found = plan(&arm, &obstacle, q0, qf, &Settings::default()).unwrap();
    assert_eq!(found.mode, Some(Mode::Over));
    assert!(!found.held);
    check(&found);
    // Closed form: at t = 0.5 s the straight path has θ1 = 0 and the tip at (3, 0, 1), √2
    // from the centre (4, 0, 0), and 1 inside the cube's faces x = 4 − 2/√3, z = 2/√3.
    let link3 = found.straight.links[2];
    knotpath_testkit::close(link3.sphere.value, 2_f64.sqrt() - 2.0, 1e-12);
    knotpath_testkit::close(link3.cube.value, 1.0 - 2.0 / 3_f64.sqrt(), 1e-12);
    assert_eq!(link3.sphere.time, 0.5);
    insta::assert_snapshot!(report(&found));
}

#[test]
fn example_1_elbow_down_goes_over() {
    let arm = paper::arm();
    let obstacle = paper::obstacle().unwrap();
    let (q0, qf) = example_joints(paper::EXAMPLE_1, [front(Elbow::Down); 2]);
    let found = plan(&arm, &obstacle, q0, qf, &Settings::default()).unwrap();
    assert_eq!(found.mode, Some(Mode::Over));
    // The paper's per-sample lift jumps: the held lift raises the arm before θ1 enters the
    // range.
    assert!(found.held);
    // The jump, from the plane geometry: at sample 13 (t = 0.406 s) only the forearm cuts
    // the grown sphere; at sample 14 (t = 0.4375 s) link 2 does too, from below, and its
    // "over" edge is 48.9° above the straight θ2 (−38.9° to +10.0°), a turn that carries the
    // elbow through the sphere between the two samples.
    let grown = obstacle.sphere().grown(found.margin);
    let (d1, a2) = (arm.d1(), arm.a2());
    let straight_at = |k: usize| {
        let mut q = [0.0; 3];
        found.straight_path.positions_into(k as f64 / 32.0, &mut q);
        q
    };
    let (q13, q14) = (straight_at(13), straight_at(14));
    let plane13 = ArmPlane::new(&grown, q13[0]);
    assert!(!plane13.link2(d1, a2, q13[1]).hits);
    assert!(plane13.link3(d1, a2, arm.a3(), q13[1], q13[2]).hits);
    let plane = ArmPlane::new(&grown, q14[0]);
    assert!(plane.link2(d1, a2, q14[1]).hits);
    let edge = plane.theta2_over(d1, a2).unwrap();
    assert_eq!(fmt(q14[1].to_degrees()), "-38.9424412690");
    assert_eq!(fmt(edge.to_degrees()), "9.97836208843");
    check(&found);
    insta::assert_snapshot!(report(&found));
}

#[test]
fn example_2_goes_around() {
    let arm = paper::arm();
    let obstacle = paper::obstacle().unwrap();
    // P0's arm clears the sphere only elbow down, Pf's only elbow up.
    let (q0, qf) = example_joints(paper::EXAMPLE_2, [front(Elbow::Down), front(Elbow::Up)]);
    let found = plan(&arm, &obstacle, q0, qf, &Settings::default()).unwrap();
    assert_eq!(found.mode, Some(Mode::Around));
    check(&found);
    insta::assert_snapshot!(report(&found));
}

#[test]
fn from_points_the_planner_picks_the_clear_configurations() {
    let arm = paper::arm();
    let obstacle = paper::obstacle().unwrap();
    let (p0, pf) = paper::end_points(paper::EXAMPLE_2);
    let found = plan_points(&arm, &obstacle, &p0, &pf, &Settings::default()).unwrap();
    assert_eq!(
        found.configurations,
        Some([front(Elbow::Down), front(Elbow::Up)])
    );
    check(&found);
    let (p0, pf) = paper::end_points(paper::EXAMPLE_1);
    let found = plan_points(&arm, &obstacle, &p0, &pf, &Settings::default()).unwrap();
    assert_eq!(found.configurations, Some([front(Elbow::Up); 2]));
    check(&found);
}

#[test]
fn example_1_cannot_go_around() {
    // θ1 sweeps from 90° to −90° through the obstacle's azimuth while the arm cuts the
    // sphere: turning θ1 alone cannot pass.
    let arm = paper::arm();
    let obstacle = paper::obstacle().unwrap();
    let (q0, qf) = example_joints(paper::EXAMPLE_1, [front(Elbow::Up); 2]);
    let settings = Settings {
        mode: ModeChoice::Only(Mode::Around),
        ..Settings::default()
    };
    let error = plan(&arm, &obstacle, q0, qf, &settings).unwrap_err();
    let AvoidanceError::CannotPass {
        mode: Mode::Around,
        failure: Failure::CrossesAzimuth { time },
    } = error
    else {
        panic!("{error:?}");
    };
    assert!(time > 0.4 && time < 0.6, "{time}");
}

#[test]
fn example_2_cannot_go_over() {
    // In the arm's plane the elbow circle (radius 3 about the shoulder) crosses the disc for
    // θ2 from −41.2° to 13.2°, and the elbow must pass from −70.4° to 56.2°: no turning of θ2
    // and θ3 in the plane avoids the disc within one turn.
    let arm = paper::arm();
    let obstacle = paper::obstacle().unwrap();
    let (q0, qf) = example_joints(paper::EXAMPLE_2, [front(Elbow::Down), front(Elbow::Up)]);
    let settings = Settings {
        mode: ModeChoice::Only(Mode::Over),
        ..Settings::default()
    };
    let error = plan(&arm, &obstacle, q0, qf, &settings).unwrap_err();
    assert!(
        matches!(
            error,
            AvoidanceError::CannotPass {
                mode: Mode::Over,
                ..
            }
        ),
        "{error:?}"
    );
    insta::assert_snapshot!(error.to_string());
}

#[test]
fn the_configurations_of_example_2() {
    // Which end poses clear the sphere: the reason Example 2 changes its elbow.
    let arm = paper::arm();
    let obstacle = paper::obstacle().unwrap();
    let mut out = String::new();
    for (name, p) in [("P0", paper::EXAMPLE_2[0]), ("Pf", paper::EXAMPLE_2[1])] {
        for elbow in [Elbow::Up, Elbow::Down] {
            let config: Sir1Configuration = front(elbow);
            let q = knotpath_kinematics::Arm::inverse(&arm, &p.into(), config).unwrap();
            let clearance = knotpath_avoidance::pose_clearance(&arm, &obstacle, &q);
            out += &format!(
                "{name} {elbow:?}: sphere clearance per link {}\n",
                clearance.sphere.map(fmt).join(", ")
            );
        }
    }
    insta::assert_snapshot!(out);
}
