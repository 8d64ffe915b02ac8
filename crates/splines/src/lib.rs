//! # knotpath-splines
//!
//! Joint-space splines through knot points: after the knot points of a Cartesian path have
//! been mapped into joint space, each joint's sequence (tᵢ, yᵢ) is joined by one of these.
//!
//! - [`QuarticSpline`]: piecewise quartics, position-, velocity- and acceleration-continuous,
//!   each piece's free coefficient chosen by the local smoothness criterion (least
//!   ∫ Q̈² dt over the piece), after Chang, Lee and Liu as the thesis (Srinivasan 1994,
//!   section 3.5) gives them, with three ways to meet the end conditions:
//!   [`procedure1`](QuarticSpline::procedure1), [`procedure2`](QuarticSpline::procedure2)
//!   (the thesis's section 4.1) and Chang's pseudo knots ([`chang`](QuarticSpline::chang)).
//!   Each reports its [`ChordDeviation`] from the chords between the knots (the thesis's
//!   "tracking error") and its [`Stability`]. The forward recursion amplifies an error's
//!   effect on the position when an interval is more than
//!   [`POSITION_GROWTH_RATIO_THRESHOLD`] = (√17 − 1)/2 ≈ 1.56 times the one before (the
//!   report's flag, [`Stability::flagged`]), and the velocity error itself above
//!   [`VELOCITY_GROWTH_RATIO_THRESHOLD`] = 7/3.
//! - [`CubicSpline`] and [`ViaPointTrajectory`]: cubic segments through via points with
//!   given (or [heuristic](heuristic_velocities)) velocities, after the SIR-1 paper's
//!   section 5, for one joint or several with common times (a
//!   [`Trajectory`](knotpath_profiles::Trajectory) of cubics).
//! - [`InterpolatingCubic`]: the C² cubic spline through the knots, what scipy's
//!   `CubicSpline` gives, with a [`CubicBoundary`] at the ends (not-a-knot, clamped end
//!   velocities, natural), solved as a tridiagonal system by a Thomas sweep; for one joint,
//!   or several with common times ([`InterpolatingCubic::trajectory`],
//!   [`InterpolatingCubic::trajectory_clamped`]).
//! - [`QuinticSpline`]: the reference, the clamped least-jerk (C⁴) quintic spline, solved
//!   globally as a block-tridiagonal system by block Cholesky.
//!
//! Every spline implements [`Profile`](knotpath_profiles::Profile) (binary search per
//! sample) and offers a [`Cursor`] for monotone sampling without search. Nothing allocates
//! per sample. [`PiecewisePolynomial::peak`] gives the exact peak of any derivative (from
//! the roots of the next one) and [`PiecewisePolynomial::continuity`] the largest jump of each
//! derivative at the breakpoints. Bad input is a [`SplineError`] naming the index and value, never a panic.
//!
//! [`EndState`] holds true derivatives: the thesis's c at a knot is half the acceleration.
//!
//! ```
//! use knotpath_splines::{EndState, QuarticSpline};
//! use knotpath_profiles::Profile;
//!
//! let times = [0.0, 0.1, 0.2, 0.3, 0.4];
//! let values = [-2.92, -2.95, -3.0, -3.04, -3.06];
//! let start = EndState::REST;
//! let end = EndState { velocity: -0.1, acceleration: 0.0 };
//! for q in [
//!     QuarticSpline::procedure1(&times, &values, start, end)?,
//!     QuarticSpline::procedure2(&times, &values, start, end)?,
//! ] {
//!     assert!((q.position(0.2) + 3.0).abs() < 1e-12); // interpolates
//!     assert!((q.velocity(0.4) + 0.1).abs() < 1e-9); // meets the end state
//!     assert!(q.chord_deviation().total >= 0.0);
//! }
//! # Ok::<(), knotpath_splines::SplineError>(())
//! ```

mod block_tridiagonal;
mod chord_deviation;
mod cubic;
mod end_state;
mod error;
mod extrema;
mod interpolating;
mod piecewise;
mod quartic;
mod quintic;
mod roots;
mod stability;
mod tridiagonal;

pub use chord_deviation::ChordDeviation;
pub use cubic::{CUBIC_MIN_KNOTS, CubicSpline, ViaPointTrajectory, heuristic_velocities};
pub use end_state::EndState;
pub use error::SplineError;
pub use extrema::{Continuity, MAX_COEFFICIENTS, Peak};
pub use interpolating::{CubicBoundary, INTERPOLATING_CUBIC_MIN_KNOTS, InterpolatingCubic};
pub use piecewise::{Cursor, PiecewisePolynomial};
pub use quartic::{PseudoKnot, QUARTIC_MIN_KNOTS, QuarticMethod, QuarticSegment, QuarticSpline};
pub use quintic::{QUINTIC_MIN_KNOTS, QuinticSpline};
pub use stability::{
    Growth, POSITION_GROWTH_RATIO_THRESHOLD, Stability, VELOCITY_GROWTH_RATIO_THRESHOLD, error_map,
    growth_factor, position_error_map, position_growth_factor,
};
