//! Bad input and problems without a solution: each returns its error, naming the value.

mod common;

use common::{example_joints, front};
use knotpath_avoidance::{
    AvoidanceError, Cube, End, Failure, Mode, ModeChoice, Obstacle, Settings, paper, plan,
    plan_points, straight_path, verify,
};
use knotpath_kinematics::{Elbow, JointLimits, KinematicsError};
use knotpath_splines::ViaPointTrajectory;
use nalgebra::Point3;

fn example_2() -> ([f64; 3], [f64; 3]) {
    example_joints(paper::EXAMPLE_2, [front(Elbow::Down), front(Elbow::Up)])
}

#[test]
fn a_sphere_around_the_base_axis_cannot_be_avoided() {
    // D ≤ R: the paper's "the obstacle would be too large to be avoided".
    let obstacle = Obstacle::paper(1.5, 2.0).unwrap();
    let error = plan(
        &paper::arm(),
        &obstacle,
        [1.5, 0.5, 0.0],
        [-1.5, 0.5, 0.0],
        &Settings::default(),
    )
    .unwrap_err();
    assert_eq!(
        error,
        AvoidanceError::SphereAroundAxis {
            distance: 1.5,
            radius: 2.0
        }
    );
    assert!(error.to_string().contains("1.5 m"));
}

#[test]
fn an_end_inside_the_sphere_is_blocked() {
    let arm = paper::arm();
    let obstacle = paper::obstacle().unwrap();
    // Example 2's P0 elbow up: the elbow is inside the sphere, the forearm deepest.
    let (up0, _) = example_joints(paper::EXAMPLE_2, [front(Elbow::Up); 2]);
    let (_, goal) = example_2();
    let error = plan(&arm, &obstacle, up0, goal, &Settings::default()).unwrap_err();
    let AvoidanceError::Blocked {
        end: End::Start,
        link: 3,
        clearance,
    } = error
    else {
        panic!("{error:?}");
    };
    assert!(clearance < 0.0);
    let (start, down_f) = (
        example_2().0,
        example_joints(paper::EXAMPLE_2, [front(Elbow::Down); 2]).1,
    );
    let error = plan(&arm, &obstacle, start, down_f, &Settings::default()).unwrap_err();
    assert!(
        matches!(error, AvoidanceError::Blocked { end: End::Goal, .. }),
        "{error:?}"
    );
    // A point inside the sphere: every configuration's tip is in it.
    let error = plan_points(
        &arm,
        &obstacle,
        &Point3::new(3.5, 0.0, 0.5),
        &Point3::new(0.0, 3.0, 1.0),
        &Settings::default(),
    )
    .unwrap_err();
    assert!(
        matches!(
            error,
            AvoidanceError::Blocked {
                end: End::Start,
                ..
            }
        ),
        "{error:?}"
    );
}

#[test]
fn an_unreachable_point_is_a_kinematics_error() {
    let error = plan_points(
        &paper::arm(),
        &paper::obstacle().unwrap(),
        &Point3::new(0.0, 3.0, 1.0),
        &Point3::new(0.0, -9.0, 1.0),
        &Settings::default(),
    )
    .unwrap_err();
    let AvoidanceError::Kinematics {
        end: End::Goal,
        source: KinematicsError::Unreachable { .. },
    } = error
    else {
        panic!("{error:?}");
    };
    // Joints outside their limits.
    let error = plan(
        &paper::arm(),
        &paper::obstacle().unwrap(),
        [4.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        &Settings::default(),
    )
    .unwrap_err();
    assert!(
        matches!(
            error,
            AvoidanceError::Kinematics {
                end: End::Start,
                source: KinematicsError::OutOfLimits { joint: 0, .. }
            }
        ),
        "{error:?}"
    );
}

#[test]
fn bad_settings_name_the_value() {
    let arm = paper::arm();
    let obstacle = paper::obstacle().unwrap();
    let (start, goal) = example_2();
    let cases = [
        (
            Settings {
                duration: 0.0,
                ..Settings::default()
            },
            AvoidanceError::NotPositive {
                name: "duration",
                value: 0.0,
            },
        ),
        (
            Settings {
                duration: -1.0,
                ..Settings::default()
            },
            AvoidanceError::NotPositive {
                name: "duration",
                value: -1.0,
            },
        ),
        (
            Settings {
                margin: Some(-0.1),
                ..Settings::default()
            },
            AvoidanceError::Negative {
                name: "margin",
                value: -0.1,
            },
        ),
        (
            Settings {
                samples: 1,
                ..Settings::default()
            },
            AvoidanceError::TooFew {
                name: "samples",
                needed: 2,
                given: 1,
            },
        ),
        (
            Settings {
                verify_samples: 999,
                ..Settings::default()
            },
            AvoidanceError::TooFew {
                name: "verification samples",
                needed: 1000,
                given: 999,
            },
        ),
    ];
    for (settings, expected) in cases {
        assert_eq!(
            plan(&arm, &obstacle, start, goal, &settings).unwrap_err(),
            expected
        );
    }
    for settings in [
        Settings {
            duration: f64::NAN,
            ..Settings::default()
        },
        Settings {
            margin: Some(f64::INFINITY),
            ..Settings::default()
        },
    ] {
        let error = plan(&arm, &obstacle, start, goal, &settings).unwrap_err();
        assert!(
            matches!(error, AvoidanceError::NonFinite { .. }),
            "{error:?}"
        );
    }
    let error = plan(
        &arm,
        &obstacle,
        [f64::NAN, 0.0, 0.0],
        goal,
        &Settings::default(),
    )
    .unwrap_err();
    assert!(
        matches!(
            error,
            AvoidanceError::Kinematics {
                end: End::Start,
                source: KinematicsError::NonFinite { .. }
            }
        ),
        "{error:?}"
    );
}

#[test]
fn bad_obstacles_and_checks() {
    assert_eq!(
        Cube::new(Point3::origin(), 0.0).unwrap_err(),
        AvoidanceError::NotPositive {
            name: "cube edge",
            value: 0.0
        }
    );
    assert!(matches!(
        Cube::new(Point3::new(f64::NAN, 0.0, 0.0), 1.0).unwrap_err(),
        AvoidanceError::NonFinite {
            name: "cube centre x",
            ..
        }
    ));
    assert!(Obstacle::paper(4.0, -2.0).is_err());
    let arm = paper::arm();
    let obstacle = paper::obstacle().unwrap();
    let path = straight_path(&[0.0; 3], &[1.0; 3], 1.0).unwrap();
    assert_eq!(
        verify(&arm, &obstacle, &path, 999).unwrap_err(),
        AvoidanceError::TooFew {
            name: "verification samples",
            needed: 1000,
            given: 999
        }
    );
    let two = ViaPointTrajectory::with_heuristic(&[0.0, 1.0], &[[0.0, 0.0], [1.0, 1.0]]).unwrap();
    assert_eq!(
        verify(&arm, &obstacle, &two, 1000).unwrap_err(),
        AvoidanceError::JointCount { given: 2 }
    );
}

#[test]
fn a_margin_that_reaches_the_axis_leaves_no_way_around() {
    let (start, goal) = example_2();
    let settings = Settings {
        mode: ModeChoice::Only(Mode::Around),
        margin: Some(2.5),
        ..Settings::default()
    };
    let error = plan(
        &paper::arm(),
        &paper::obstacle().unwrap(),
        start,
        goal,
        &settings,
    )
    .unwrap_err();
    assert_eq!(
        error,
        AvoidanceError::CannotPass {
            mode: Mode::Around,
            failure: Failure::MarginReachesAxis {
                distance: 4.0,
                radius: 4.5
            }
        }
    );
}

#[test]
fn an_arm_that_can_pass_neither_way_gets_no_path() {
    // Example 2 with θ1 held within ±0.1 rad: going around needs θ1 ≈ 0.55 rad, and going
    // over is impossible in the plane (see examples.rs).
    let arm = paper::arm()
        .with_limits([
            JointLimits::new(-0.1, 0.1),
            JointLimits::FULL_TURN,
            JointLimits::FULL_TURN,
        ])
        .unwrap();
    let (start, goal) = example_2();
    let error = plan(
        &arm,
        &paper::obstacle().unwrap(),
        start,
        goal,
        &Settings::default(),
    )
    .unwrap_err();
    let AvoidanceError::NoPath { around, over } = error else {
        panic!("{error:?}");
    };
    assert!(
        matches!(around, Failure::JointLimit { joint: 0, .. }),
        "{around:?}"
    );
    assert!(matches!(over, Failure::Collides { .. }), "{over:?}");
    insta::assert_snapshot!(AvoidanceError::NoPath { around, over }.to_string());
}
