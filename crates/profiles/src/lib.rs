//! # knotpath-profiles
//!
//! Point-to-point time laws q(t) for one coordinate (a joint angle, or a Cartesian coordinate
//! along a path) between two times, after the lecture slides *Robotics 13: Path Planning*
//! (sections I to III):
//!
//! - [`Polynomial`]: the cubic and quintic closed forms between two [`Endpoint`]s or
//!   [`Boundary`]s (or at rest), and a polynomial of degree n from any n + 1 [`Condition`]s;
//! - [`Harmonic`] and [`Cycloid`], in general and rest-to-rest form;
//! - [`Trapezoidal`]: a linear segment with parabolic blends, from a blend time or from
//!   velocity and acceleration [`Limits`];
//! - the function approximations [`Fourier`], [`Lagrange`] and [`Chebyshev`], each built from a
//!   function or from samples;
//! - [`RestToRestLaw`]: any of the rest-to-rest laws, its kind ([`RestToRest`]) chosen at run
//!   time, as one type;
//! - [`Sequence`]: profiles end to end in time, as one profile (a move through waypoints);
//! - [`Trajectory`]: n joints on one clock, one profile per joint, sampled on a
//!   [`SampleGrid`] without allocating; built from any profiles, or coordinated so that all
//!   joints arrive together.
//!
//! Every law implements [`Profile`]: start and end time, and position, velocity, acceleration
//! and jerk at any t (outside [t0, tf] the end state is held). Higher crates of the workspace
//! (splines, tracking) build on that trait.
//!
//! Units are the caller's, consistently: SI (rad, m, s) inside the workspace; the slides'
//! examples in degrees are converted at the edge. Bad input is a [`ProfileError`], never a
//! panic.
//!
//! ```
//! use knotpath_profiles::{Polynomial, Profile};
//!
//! // Slides Example 352: rest-to-rest quintic from 10° to 45° in 1 s.
//! let q = Polynomial::rest_to_rest_quintic(0.0, 1.0, 10.0, 45.0)?;
//! assert_eq!(q.coefficients(), &[10.0, 0.0, 0.0, 350.0, -525.0, 210.0]);
//! let mid = q.state(0.5);
//! assert!((mid.position - 27.5).abs() < 1e-12);
//! assert!((mid.velocity - 65.625).abs() < 1e-12); // 15/8 · 35 °/s, the peak
//! # Ok::<(), knotpath_profiles::ProfileError>(())
//! ```

mod approximation;
mod boundary;
mod conditions;
mod cycloid;
mod error;
mod harmonic;
mod linalg;
mod polynomial;
mod profile;
mod rest_to_rest;
mod sample_grid;
mod sequence;
mod trajectory;
mod trapezoidal;

pub use approximation::{Chebyshev, Fourier, Lagrange, NodeSpacing};
pub use boundary::{Boundary, Endpoint};
pub use conditions::Condition;
pub use cycloid::Cycloid;
pub use error::ProfileError;
pub use harmonic::Harmonic;
pub use linalg::CONDITION_LIMIT;
pub use polynomial::{MAX_DEGREE, Polynomial, evaluate_power_series};
pub use profile::{Profile, State};
pub use rest_to_rest::{RestToRest, RestToRestLaw};
pub use sample_grid::{Instants, SampleGrid};
pub use sequence::Sequence;
pub use trajectory::Trajectory;
pub use trapezoidal::{Limits, Trapezoidal};
