//! Property tests: random obstacles and random start/goal pairs give either a plan whose
//! trajectory an independent brute-force check finds clear, or an error, never a colliding
//! path reported as free; and `verify`'s certified bound is a lower bound.

mod common;

use common::{brute_along, brute_clearance};
use knotpath_avoidance::{AvoidanceError, Cube, Obstacle, Settings, plan, pose_clearance, verify};
use knotpath_kinematics::Sir1;
use knotpath_splines::ViaPointTrajectory;
use nalgebra::{Point3, Vector3};
use proptest::prelude::*;

/// Instants of the independent check of each plan.
const BRUTE_SAMPLES: usize = 1500;

fn obstacle(distance: f64, azimuth: f64, height: f64, edge: f64) -> Obstacle {
    let centre = Point3::new(distance * azimuth.cos(), distance * azimuth.sin(), height);
    Obstacle::new(Cube::new(centre, edge).expect("a valid cube"))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The obstacle sits near the elbow of the straight path's middle pose, so that most
    /// straight paths collide.
    #[test]
    fn a_plan_is_clear_or_an_error(
        start in prop::array::uniform3(-3.0..3.0_f64),
        goal in prop::array::uniform3(-3.0..3.0_f64),
        offset in prop::array::uniform3(-1.5..1.5_f64),
        edge in 0.3..1.6_f64,
        margin in 0.0..0.3_f64,
    ) {
        let arm = Sir1::paper();
        let middle = [0, 1, 2].map(|j| 0.5 * (start[j] + goal[j]));
        let centre = arm.joint_positions(&middle).elbow + Vector3::from(offset);
        let obstacle = Obstacle::new(Cube::new(centre, edge).unwrap());
        let settings = Settings { margin: Some(margin), ..Settings::default() };
        match plan(&arm, &obstacle, start, goal, &settings) {
            Ok(found) => {
                prop_assert!(found.verification.is_clear());
                prop_assert!(found.verification.samples >= 1000);
                let (brute, time) = brute_along(&arm, &obstacle, &found.trajectory, BRUTE_SAMPLES);
                prop_assert!(brute >= 0.0, "brute-force clearance {} at {} s", brute, time);
                prop_assert!(found.verification.certified() <= brute + 1e-12);
                prop_assert!(found.verification.min_cube().1.value >= 0.0);
            }
            Err(AvoidanceError::SphereAroundAxis { distance: d, radius }) => {
                prop_assert!(d <= radius);
            }
            Err(AvoidanceError::Blocked { clearance, .. }) => {
                prop_assert!(clearance < 0.0);
                let worst = [start, goal]
                    .iter()
                    .map(|q| pose_clearance(&arm, &obstacle, q).worst_sphere().1)
                    .fold(f64::INFINITY, f64::min);
                prop_assert!(worst < 0.0);
            }
            Err(AvoidanceError::CannotPass { .. } | AvoidanceError::NoPath { .. }) => {}
            Err(other) => prop_assert!(false, "unexpected error {other:?}"),
        }
    }

    #[test]
    fn the_certified_bound_is_below_every_instant(
        distance in 2.0..5.0_f64,
        azimuth in -1.0..1.0_f64,
        height in -1.0..2.0_f64,
        edge in 0.4..2.0_f64,
        via in prop::collection::vec(prop::array::uniform3(-3.0..3.0_f64), 2..6),
    ) {
        let arm = Sir1::paper();
        let obstacle = obstacle(distance, azimuth, height, edge);
        let times: Vec<f64> = (0..via.len()).map(|k| k as f64 * 0.5).collect();
        let trajectory = ViaPointTrajectory::with_heuristic(&times, &via).unwrap();
        let check = verify(&arm, &obstacle, &trajectory, 1000).unwrap();
        let (brute, _) = brute_along(&arm, &obstacle, &trajectory, 4000);
        prop_assert!(check.certified() <= brute + 1e-12, "{} > {}", check.certified(), brute);
        // The sampled minimum is exact at its own instant.
        let (_, least) = check.min_sphere();
        let mut q = [0.0; 3];
        trajectory.positions_into(least.time, &mut q);
        let brute_there = brute_clearance(&arm, &obstacle, &q);
        prop_assert!(least.value <= brute_there + 1e-12);
        prop_assert!(least.value >= brute_there - 5.0 / common::POINTS_PER_LINK as f64);
    }
}
