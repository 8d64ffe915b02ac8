//! Helpers the avoidance tests share: an independent clearance by brute force, and the
//! paper's end points in joint space.

#![allow(dead_code, unused_imports)]

use knotpath_avoidance::{Obstacle, paper};
use knotpath_kinematics::{Arm, Elbow, Facing, Sir1, Sir1Configuration};
use knotpath_splines::ViaPointTrajectory;
use nalgebra::{Point3, Vector3};

pub use knotpath_testkit::fmt;

/// Points per link of the brute-force clearance.
pub const POINTS_PER_LINK: usize = 400;

/// The least distance from the sphere's centre, minus R, over `POINTS_PER_LINK` + 1 points
/// of each link: independent of the crate's segment distance, and never below the true
/// clearance (it can only miss the nearest point).
pub fn brute_clearance(arm: &Sir1, obstacle: &Obstacle, q: &[f64; 3]) -> f64 {
    let sphere = obstacle.sphere();
    let joints = arm.joint_positions(q);
    let chain = [joints.base, joints.shoulder, joints.elbow, joints.tip];
    let mut best = f64::INFINITY;
    for pair in chain.windows(2) {
        let (a, b): (Point3<f64>, Vector3<f64>) = (pair[0], pair[1] - pair[0]);
        for k in 0..=POINTS_PER_LINK {
            let p = a + b * (k as f64 / POINTS_PER_LINK as f64);
            best = best.min((p - sphere.centre).norm() - sphere.radius);
        }
    }
    best
}

/// The least brute-force clearance over `samples` + 1 uniform instants of a trajectory, and
/// its time.
pub fn brute_along(
    arm: &Sir1,
    obstacle: &Obstacle,
    trajectory: &ViaPointTrajectory,
    samples: usize,
) -> (f64, f64) {
    let (t0, tf) = (trajectory.start_time(), trajectory.end_time());
    let mut q = [0.0; 3];
    let mut best = (f64::INFINITY, t0);
    for i in 0..=samples {
        let t = t0 + (tf - t0) * i as f64 / samples as f64;
        trajectory.positions_into(t, &mut q);
        let c = brute_clearance(arm, obstacle, &q);
        if c < best.0 {
            best = (c, t);
        }
    }
    best
}

/// A front configuration.
pub fn front(elbow: Elbow) -> Sir1Configuration {
    Sir1Configuration::new(Facing::Front, elbow)
}

/// The joints of an example's end points in the given configurations.
pub fn example_joints(
    example: [[f64; 3]; 2],
    configurations: [Sir1Configuration; 2],
) -> ([f64; 3], [f64; 3]) {
    let arm = paper::arm();
    let (p0, pf) = paper::end_points(example);
    (
        arm.inverse(&p0, configurations[0]).expect("reachable"),
        arm.inverse(&pf, configurations[1]).expect("reachable"),
    )
}
