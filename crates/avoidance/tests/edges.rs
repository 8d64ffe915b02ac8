//! Edge cases found in review: non-finite arithmetic never certified, bounded work, the
//! back half-plane, the straight path as the fallback, and the order of mode 1's checks.

use std::f64::consts::PI;

use knotpath_avoidance::plane::ArmPlane;
use knotpath_avoidance::{
    AvoidanceError, Cube, HALVING_BUDGET_PER_SAMPLE, MAX_VERIFY_SAMPLES, MAX_VIA_POINTS, Mode,
    ModeChoice, Obstacle, Settings, Sphere, paper, plan, pose_clearance, straight_path, verify,
};
use knotpath_kinematics::{JointLimits, Sir1};
use knotpath_splines::ViaPointTrajectory;
use nalgebra::{Point3, Quaternion, UnitQuaternion};

#[test]
fn an_overflowing_trajectory_is_never_certified() {
    // h³ underflows: the cubic's coefficients overflow and the positions are not finite.
    let path = ViaPointTrajectory::with_velocities(
        &[0.0, 1e-110],
        &[[0.9, 0.0, 0.0], [-0.9, 0.0, 0.0]],
        &[[0.0; 3]; 2],
    )
    .unwrap();
    let check = verify(&paper::arm(), &paper::obstacle().unwrap(), &path, 1000).unwrap();
    assert!(check.certified().is_nan());
    assert!(!check.is_clear());
    // The planner refuses such durations.
    for duration in [1e-110, 1e-7, 1e7, 1e200] {
        let settings = Settings {
            duration,
            ..Settings::default()
        };
        let error = plan(
            &paper::arm(),
            &paper::obstacle().unwrap(),
            [0.9, 0.0, 0.0],
            [-0.9, 0.0, 0.0],
            &settings,
        )
        .unwrap_err();
        assert!(
            matches!(
                error,
                AvoidanceError::OutOfRange {
                    name: "duration",
                    ..
                }
            ),
            "{error:?}"
        );
    }
}

#[test]
fn huge_links_are_not_finite() {
    let arm = Sir1::new(1.0, 1e160, 1e160).unwrap();
    let error = plan(
        &arm,
        &paper::obstacle().unwrap(),
        [0.9, 0.5, 0.0],
        [-0.9, 0.5, 0.0],
        &Settings::default(),
    )
    .unwrap_err();
    assert!(
        matches!(
            error,
            AvoidanceError::NonFinite {
                name: "clearance at the start",
                ..
            }
        ),
        "{error:?}"
    );
}

#[test]
fn a_link_on_the_surface_spends_the_budget_and_is_not_certified() {
    // The elbow sits on the sphere (R = 1 at (4, 0, 0), elbow at (3, 0, 0)) while the forearm
    // turns away: the clearance is 0 at every instant and the bound negative between them.
    let arm = Sir1::new(0.0, 3.0, 2.0).unwrap();
    let obstacle = Obstacle::paper(4.0, 1.0).unwrap();
    assert_eq!(
        pose_clearance(&arm, &obstacle, &[0.0, 0.0, 1.6]).sphere[1],
        0.0
    );
    let path = straight_path(&[0.0, 0.0, 1.6], &[0.0, 0.0, 3.1], 1.0).unwrap();
    let check = verify(&arm, &obstacle, &path, 1000).unwrap();
    assert!(check.budget_spent);
    assert!(
        check.samples <= 1001 + HALVING_BUDGET_PER_SAMPLE * 1000 + 2,
        "{}",
        check.samples
    );
    assert!(!check.is_clear());
}

#[test]
fn counts_are_bounded() {
    let (arm, obstacle) = (paper::arm(), paper::obstacle().unwrap());
    let settings = Settings {
        samples: usize::MAX,
        ..Settings::default()
    };
    assert_eq!(
        plan(
            &arm,
            &obstacle,
            [0.9, 0.5, 0.0],
            [-0.9, 0.5, 0.0],
            &settings
        )
        .unwrap_err(),
        AvoidanceError::TooMany {
            name: "samples",
            limit: MAX_VIA_POINTS,
            given: usize::MAX
        }
    );
    let path = straight_path(&[0.0; 3], &[1.0; 3], 1.0).unwrap();
    assert_eq!(
        verify(&arm, &obstacle, &path, usize::MAX).unwrap_err(),
        AvoidanceError::TooMany {
            name: "verification samples",
            limit: MAX_VERIFY_SAMPLES,
            given: usize::MAX
        }
    );
}

#[test]
fn over_lifts_a_link_reaching_backwards() {
    // The sphere behind the base axis, link 2 pointing back and slightly up: "over" is the
    // mirror image of the front case, θ2 → π − θ2, so the elbow rises the same.
    let (d1, a2) = (1.0, 3.0);
    let back = ArmPlane::new(
        &Sphere {
            centre: Point3::new(-4.0, 0.0, 0.0),
            radius: 2.0,
        },
        0.0,
    );
    let front = ArmPlane::new(
        &Sphere {
            centre: Point3::new(4.0, 0.0, 0.0),
            radius: 2.0,
        },
        0.0,
    );
    assert!(back.link2(d1, a2, 3.0).hits);
    let (b, f) = (
        back.theta2_over(d1, a2).unwrap(),
        front.theta2_over(d1, a2).unwrap(),
    );
    assert!(
        knotpath_kinematics::wrap_angle(b - (PI - f)).abs() < 1e-12,
        "{b} vs π − {f}"
    );
    assert!(d1 + a2 * b.sin() > d1 + 0.5);
}

#[test]
fn a_clear_straight_path_is_the_fallback() {
    // The straight path passes within the margin but outside the sphere; the limits leave no
    // room for either mode to keep the margin. The straight path is the plan.
    let arm = paper::arm()
        .with_limits([
            JointLimits::FULL_TURN,
            JointLimits::new(-PI, 0.28),
            JointLimits::new(-PI, 0.001),
        ])
        .unwrap();
    let obstacle = paper::obstacle().unwrap();
    let (start, goal) = ([0.6, 0.2754, 0.0], [-0.6, 0.2754, 0.0]);
    let straight = verify(
        &arm,
        &obstacle,
        &straight_path(&start, &goal, 1.0).unwrap(),
        2000,
    )
    .unwrap();
    assert!(straight.is_clear() && straight.certified() < 0.1);
    let found = plan(&arm, &obstacle, start, goal, &Settings::default()).unwrap();
    assert_eq!(found.mode, None);
    assert!(found.verification.is_clear());
    assert_eq!(found.via_points.len(), 2);
}

#[test]
fn a_margin_reaching_the_axis_fakes_no_crossing() {
    // θ1 from 0.9 to 2.5 rad never crosses the azimuth 0; with the margin reaching the axis
    // mode 1 cannot keep it, and the straight path, clear of the sphere itself, is the plan.
    let settings = Settings {
        mode: ModeChoice::Only(Mode::Around),
        margin: Some(2.5),
        ..Settings::default()
    };
    let found = plan(
        &paper::arm(),
        &paper::obstacle().unwrap(),
        [0.9, 0.0, 0.0],
        [2.5, 0.0, 0.0],
        &settings,
    )
    .unwrap();
    assert_eq!(found.mode, None);
    assert!(found.verification.is_clear());
}

#[test]
fn cube_inputs_that_are_not_finite_give_nan_and_rotations_are_normalised() {
    let cube = Cube::new(Point3::origin(), 2.0).unwrap();
    assert!(
        cube.clearance(&Point3::new(f64::NAN, 0.0, 0.0), &Point3::origin())
            .is_nan()
    );
    assert!(
        cube.clearance(&Point3::new(f64::INFINITY, 0.0, 0.0), &Point3::origin())
            .is_nan()
    );
    // A quaternion of norm 2 about nothing: the identity once normalised.
    let doubled = UnitQuaternion::new_unchecked(Quaternion::new(2.0, 0.0, 0.0, 0.0));
    let turned = cube.with_rotation(doubled).unwrap();
    let (a, b) = (Point3::new(3.0, -5.0, 0.0), Point3::new(3.0, 5.0, 0.0));
    assert_eq!(turned.clearance(&a, &b), 2.0);
    let zero = UnitQuaternion::new_unchecked(Quaternion::new(0.0, 0.0, 0.0, 0.0));
    assert!(cube.with_rotation(zero).is_err());
}
