//! # knotpath-avoidance
//!
//! Obstacle avoidance for the SIR-1 arm, after the short paper of seed 002 (sections 6 to 9):
//! plan a joint-space motion from an initial to a final point that keeps every link of the
//! arm clear of a cube obstacle.
//!
//! - [`Obstacle`]: a [`Cube`] and the [`Sphere`] that encloses it. The planner avoids the
//!   sphere (simpler to describe, as the paper says); clearances are reported to both.
//! - Links, not points: each link is the segment between two joints
//!   ([`Sir1::joint_positions`](knotpath_kinematics::Sir1::joint_positions)); its distance
//!   from the sphere's centre and from the cube is exact ([`distance`]).
//! - [`plane`]: the paper's section 7 geometry, rebuilt: the sphere cut by the plane of the
//!   arm, the θ1 range, L2, L3, K2, K3, P and the minimum angles θ1min, θ2min, θ3min.
//! - [`plan`] and [`plan_points`]: the paper's 12 steps with its two modes, mode 1
//!   ([`Mode::Around`], by θ1) and mode 0 ([`Mode::Over`], by θ2 and θ3). The result is a
//!   set of via points in joint space joined by the via-point cubics of `knotpath-splines`
//!   ([`ViaPointTrajectory`](knotpath_splines::ViaPointTrajectory)), all joints with common
//!   times, as one trajectory.
//! - Beyond the paper, [`verify`] checks a trajectory densely (at least
//!   [`MIN_VERIFY_SAMPLES`] instants) and certifies a lower bound on every link's clearance
//!   between the samples; a plan is returned only when that bound is non-negative. When no
//!   avoiding path exists the error says why ([`AvoidanceError`]).
//! - [`paper`]: the paper's examples (d1 = 1, a2 = 3, a3 = 2; D = 4, R = 2).
//!
//! ```
//! use knotpath_avoidance::{Settings, paper, plan_points};
//!
//! let arm = paper::arm();
//! let obstacle = paper::obstacle()?;
//! let (p0, pf) = paper::end_points(paper::EXAMPLE_1);
//! let plan = plan_points(&arm, &obstacle, &p0, &pf, &Settings::default())?;
//! assert!(plan.straight.min_sphere().1.value < 0.0); // the straight path collides
//! assert!(plan.verification.is_clear()); // the planned one is certified clear
//! assert!(plan.verification.samples >= 1000);
//! # Ok::<(), knotpath_avoidance::AvoidanceError>(())
//! ```
//!
//! # Units
//! Metres and radians, as the kinematics crate; times in seconds.

mod adjust;
mod clearance;
pub mod distance;
mod error;
mod mode;
mod obstacle;
pub mod paper;
pub mod plane;
mod planner;
mod search;

pub use clearance::{
    Extremum, HALVING_BUDGET_PER_SAMPLE, LINKS, LinkClearance, MAX_HALVINGS, MAX_VERIFY_SAMPLES,
    MIN_VERIFY_SAMPLES, PoseClearance, Verification, pose_clearance, verify,
};
pub use error::{AvoidanceError, End, Failure};
pub use mode::{Mode, ModeChoice};
pub use obstacle::{Cube, Obstacle, Sphere};
pub use planner::{
    Adjustment, AvoidancePlan, DEFAULT_MARGIN_RATIO, MAX_DURATION, MAX_VIA_POINTS, MIN_DURATION,
    MIN_SAMPLES, Settings, ViaPoint, plan, plan_points, straight_path,
};
