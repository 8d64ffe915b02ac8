//! # knotpath-timing
//!
//! Time-optimal time scaling of joint paths: keep the geometry of a multi-joint path, choose
//! the fastest timing that every joint's velocity and acceleration limits allow (and,
//! optionally, extra speed limits such as the tool's). This is TOPP-RA (Pham and Pham 2018,
//! "A new approach to time-optimal path parameterization based on reachability analysis",
//! the method of the `toppra` package): over a grid of the path parameter s ∈ [0, 1], the
//! controllable sets backwards from the end speed, then a greedy forward pass, each stage a
//! two-variable linear program solved exactly ([`time_optimal`]).
//!
//! - The path is any [`Trajectory`](knotpath_profiles::Trajectory) of the profiles crate,
//!   read as a function of its parameter: s runs along its own clock τ from start to end.
//! - The result, a [`TimeScaling`], holds the law s(t) ([`TimeLaw`]) and a report
//!   ([`TimingReport`]: duration, grid, the active constraint of every stage, the refinement
//!   rounds, the largest excess at the checked instants, the jerk). [`TimeScaling::apply`]
//!   turns the path into a trajectory in time, a [`Retimed`] profile per joint.
//! - Between grid points the result is checked densely and refined until it meets every
//!   limit within a stated slack ([`TimingOptions::slack`]) at every checked instant.
//! - The grid law's path acceleration steps at the grid points (its jerk is unbounded); a
//!   jerk limit ([`TimingOptions::jerk_limits`]) smooths it by a moving average of s(t) and
//!   stretches it where the limits need (see [`Smoothing`]).
//!
//! ```
//! use knotpath_profiles::{Limits, Polynomial, Profile, Trajectory};
//! use knotpath_timing::{Bound, TimingOptions, time_optimal};
//! // One joint along a quarter turn that its own clock runs in 1 s.
//! let path = Trajectory::new(vec![Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.5)?])?;
//! let limits = [Limits { velocity: 1.0, acceleration: 2.0 }];
//! let scaling = time_optimal(&path, &limits, &TimingOptions::default())?;
//! // 1.5 rad at 1 rad/s with 2 rad/s² ramps: 1.5 + 0.5 = 2 s, whatever the path's own pace.
//! // The grid law approaches it from above as the grid refines (first order: 0.4 % at the
//! // default 1000 points, where the path starts and ends at rest).
//! assert!(scaling.duration() >= 2.0 && scaling.duration() < 2.0 * 1.005);
//! assert!(scaling.report().active.contains(&Bound::Velocity { joint: 0 }));
//! let moving = scaling.apply(path)?;
//! assert!((moving[0].position(scaling.end_time()) - 1.5).abs() < 1e-12);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Units
//! Joint angles in rad, times in s; s is dimensionless, ṡ in 1/s. A pace dτ/dt of 1 runs the
//! path at its own speed.

mod bound;
mod check;
mod columns;
mod error;
mod law;
mod options;
mod path;
mod reachability;
mod retimed;
mod scaling;
mod stage;
mod stages;

pub use bound::Bound;
pub use check::Excess;
pub use error::TimingError;
pub use law::{PathState, Smoothing, TimeLaw};
pub use options::{Discretization, MAX_GRID_POINTS, SpeedLimit, TimingOptions};
pub use retimed::Retimed;
pub use scaling::{
    JerkReport, MAX_CHECK_SAMPLES, TimeScaling, TimingReport, time_optimal, time_optimal_with,
};
