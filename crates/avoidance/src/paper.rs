//! The paper's examples (section 9) in one place: the arm, the obstacle as reconstructed,
//! and the end points. See docs/avoidance.md for the reconstruction.

use knotpath_kinematics::Sir1;
use nalgebra::Point3;

use crate::error::AvoidanceError;
use crate::obstacle::Obstacle;

/// The obstacle's D: the distance of the sphere's centre from the base z axis (m).
pub const OBSTACLE_DISTANCE: f64 = 4.0;

/// The obstacle's R: the sphere's radius (m).
pub const OBSTACLE_RADIUS: f64 = 2.0;

/// The duration of each example's motion (s): the paper gives none.
pub const EXAMPLE_DURATION: f64 = 1.0;

/// Example 1: P0 = (0, 3, 1) to Pf = (0, −3, 1).
pub const EXAMPLE_1: [[f64; 3]; 2] = [[0.0, 3.0, 1.0], [0.0, -3.0, 1.0]];

/// Example 2: P0 = (3, 0, −2) to Pf = (3, 0, 2).
pub const EXAMPLE_2: [[f64; 3]; 2] = [[3.0, 0.0, -2.0], [3.0, 0.0, 2.0]];

/// The arm of both examples: d1 = 1, a2 = 3, a3 = 2.
#[must_use]
pub fn arm() -> Sir1 {
    Sir1::paper()
}

/// The obstacle of both examples: D = 4, R = 2, the sphere centred at (D, 0, 0) in the base
/// plane on +x (the reconstruction), enclosing an axis-aligned cube of edge 2R/√3.
///
/// # Errors
/// None in practice (the constants are valid); the constructor's checks are kept.
pub fn obstacle() -> Result<Obstacle, AvoidanceError> {
    Obstacle::paper(OBSTACLE_DISTANCE, OBSTACLE_RADIUS)
}

/// An example's end points as points.
#[must_use]
pub fn end_points(example: [[f64; 3]; 2]) -> (Point3<f64>, Point3<f64>) {
    (Point3::from(example[0]), Point3::from(example[1]))
}
