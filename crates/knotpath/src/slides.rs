//! The slides' worked examples (seed 000, *Robotics 13: Path Planning*), built from their
//! **stated** conditions, and the parameters the slides leave out, in one place.
//!
//! Each function gives what its example starts from: the time law, the path, the arm. The
//! suite in `tests/slides.rs` and the figures of `cargo xtask figures` both take them from
//! here; docs/examples.md maps each example to its test and docs/errata.md says where a
//! printed answer differs from its stated conditions.
//!
//! Angles the slides state in degrees are converted on the way in ([`DEG`]).
//!
//! ```
//! use knotpath::profiles::Profile;
//! let q = knotpath::slides::example_348()?;
//! assert!((q.position(1.0) - 45.0 * knotpath::slides::DEG).abs() < 1e-15);
//! # Ok::<(), knotpath::slides::ExampleError>(())
//! ```

use std::f64::consts::PI;

use knotpath_cartesian::{
    CartesianError, CartesianPath, CornerPath, GraphCurve, RotationalPath, Segmentation,
    SegmentationTolerances, Settings, Tolerances, affine,
};
use knotpath_kinematics::{KinematicsError, Planar2R};
use knotpath_profiles::{Endpoint, Harmonic, Polynomial, ProfileError};
use nalgebra::{Point3, UnitQuaternion, Vector3};
use thiserror::Error;

/// One degree in radians.
pub const DEG: f64 = PI / 180.0;

/// Example 360 states no link lengths: unit links (m), so the tip path reads in link lengths.
pub const EXAMPLE_360_LENGTHS: (f64, f64) = (1.0, 1.0);
/// Example 363's link lengths, as stated: l1 = l2 = 0.25 m.
pub const EXAMPLE_363_LENGTHS: (f64, f64) = (0.25, 0.25);
/// Example 366 states no link lengths: its path from (1, 1.5) to (−1, 1.5) stays between 1.5
/// and 1.803 m from the base, so unit links (reach 2 m) reach all of it with room.
pub const EXAMPLE_366_LENGTHS: (f64, f64) = (1.0, 1.0);
/// Example 362's corner half-width t′, s, as stated.
pub const EXAMPLE_362_HALF_WIDTH: f64 = 0.1;
/// Example 364 states only the rotation: the frame turns about the fixed origin.
pub const EXAMPLE_364_POSITION: [f64; 3] = [0.0, 0.0, 0.0];
/// The tolerances Example 363 is approximated with (the slides state none): a position
/// tolerance of 0.5 mm (the 2R has no orientation to keep, so the orientation bound is 1 rad,
/// never reached). Its segmentation is [`EXAMPLE_363_SEGMENTATION`].
pub const EXAMPLE_363_TOLERANCES: Tolerances = Tolerances::new(5e-4, 1.0);

/// The segmentation Example 363 is approximated with (the slides state none): the
/// curvature bound 1/m (a line has none), the polygon area E = 0.01 and the angle band
/// 0.01 rad. On a line the derived defaults give the same knots; these are kept so that the
/// example's figures do not depend on them.
pub const EXAMPLE_363_SEGMENTATION: SegmentationTolerances = SegmentationTolerances {
    curvature: 1.0,
    polygon_area: 0.01,
    angle: 0.01,
};

/// The settings Example 363 is approximated with: [`Settings::default`] with
/// [`EXAMPLE_363_SEGMENTATION`].
#[must_use]
pub fn example_363_settings() -> Settings {
    Settings {
        segmentation: Segmentation::given(EXAMPLE_363_SEGMENTATION),
        ..Settings::default()
    }
}

/// An example's conditions refused by a constructor (it would mean a constant above was
/// edited into something invalid).
#[derive(Debug, Error)]
pub enum ExampleError {
    /// A time law.
    #[error(transparent)]
    Profile(#[from] ProfileError),
    /// A path.
    #[error(transparent)]
    Cartesian(#[from] CartesianError),
    /// An arm.
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
}

/// Example 348: the rest-to-rest cubic q(0) = 10°, q(1) = 45°.
///
/// # Errors
/// None for the stated conditions.
pub fn example_348() -> Result<Polynomial, ExampleError> {
    let (q0, qf) = (10.0 * DEG, 45.0 * DEG);
    Ok(Polynomial::rest_to_rest_cubic(0.0, 1.0, q0, qf)?)
}

/// Example 349: the cubic θ(0) = 10°, θ′(0) = 12°/s, θ(2) = 45°, θ′(2) = 0.
///
/// # Errors
/// None for the stated conditions.
pub fn example_349() -> Result<Polynomial, ExampleError> {
    let (q0, qf, v0) = (10.0 * DEG, 45.0 * DEG, 12.0 * DEG);
    Ok(Polynomial::cubic(
        0.0,
        2.0,
        Endpoint::new(q0, v0),
        Endpoint::rest(qf),
    )?)
}

/// Example 352: the rest-to-rest quintic 10° → 45° in 1 s, zero end accelerations.
///
/// # Errors
/// None for the stated conditions.
pub fn example_352() -> Result<Polynomial, ExampleError> {
    let (q0, qf) = (10.0 * DEG, 45.0 * DEG);
    Ok(Polynomial::rest_to_rest_quintic(0.0, 1.0, q0, qf)?)
}

/// Example 358 and the plot of slide 13.15: the rest-to-rest harmonic 10° → 45°, t0 = 0,
/// tf = 1 s.
///
/// # Errors
/// None for the stated conditions.
pub fn example_358() -> Result<Harmonic, ExampleError> {
    Ok(Harmonic::rest_to_rest(0.0, 1.0, 10.0 * DEG, 45.0 * DEG)?)
}

/// Example 360: the 2R arm ([`EXAMPLE_360_LENGTHS`]) and its joint paths: θ1 the rest-to-rest
/// cubic 10° → 45° in 1 s (Example 348), θ2 the rest-to-rest quintic (Example 352).
///
/// # Errors
/// None for the stated conditions.
pub fn example_360() -> Result<(Planar2R, Polynomial, Polynomial), ExampleError> {
    let (l1, l2) = EXAMPLE_360_LENGTHS;
    Ok((Planar2R::new(l1, l2)?, example_348()?, example_352()?))
}

/// Example 362: the lines (1, 0) → (1, 1) → (0, 1) (m) at t = 0, 1, 2 s with a parabolic
/// corner of half-width [`EXAMPLE_362_HALF_WIDTH`] at (1, 1).
///
/// # Errors
/// None for the stated conditions.
pub fn example_362() -> Result<CornerPath, ExampleError> {
    let points = [
        Point3::new(1.0, 0.0, 0.0),
        Point3::new(1.0, 1.0, 0.0),
        Point3::new(0.0, 1.0, 0.0),
    ];
    Ok(CornerPath::new(
        &points,
        &[0.0, 1.0, 2.0],
        EXAMPLE_362_HALF_WIDTH,
        UnitQuaternion::identity(),
    )?)
}

/// Example 363's time law: X rest to rest from X_P1 = 0.41122 m to X_P2 = −2.8188e−2 m in
/// 10 s (the printed law drops the sign of X_P2: docs/errata.md).
///
/// # Errors
/// None for the stated conditions.
pub fn example_363_law() -> Result<Polynomial, ExampleError> {
    Ok(Polynomial::rest_to_rest_cubic(
        0.0, 10.0, 0.41122, -2.8188e-2,
    )?)
}

/// Example 363: the 2R arm ([`EXAMPLE_363_LENGTHS`]) and its tip path on the line
/// Y = −0.25988 X + 0.3705 (m) with [`example_363_law`].
///
/// # Errors
/// None for the stated conditions.
pub fn example_363() -> Result<(Planar2R, impl CartesianPath + Clone), ExampleError> {
    let (l1, l2) = EXAMPLE_363_LENGTHS;
    let path = GraphCurve::planar(
        example_363_law()?,
        affine(-0.25988, 0.3705),
        UnitQuaternion::identity(),
    )?;
    Ok((Planar2R::new(l1, l2)?, path))
}

/// Example 364's time law: the rotation angle rest to rest from 0 to π rad in 10 s.
///
/// # Errors
/// None for the stated conditions.
pub fn example_364_law() -> Result<Polynomial, ExampleError> {
    Ok(Polynomial::rest_to_rest_cubic(0.0, 10.0, 0.0, PI)?)
}

/// Example 364: the rotation from ᴳR₁ = I to ᴳR₂ = diag(−1, −1, 1), a half turn about Z, with
/// [`example_364_law`], at [`EXAMPLE_364_POSITION`].
///
/// # Errors
/// None for the stated conditions.
pub fn example_364() -> Result<RotationalPath<Polynomial>, ExampleError> {
    let [x, y, z] = EXAMPLE_364_POSITION;
    Ok(RotationalPath::about_axis(
        Point3::new(x, y, z),
        UnitQuaternion::identity(),
        Vector3::z_axis(),
        PI,
        example_364_law()?,
    )?)
}

/// Example 366's time law: X rest to rest from 1 m to −1 m in 1 s.
///
/// # Errors
/// None for the stated conditions.
pub fn example_366_law() -> Result<Polynomial, ExampleError> {
    Ok(Polynomial::rest_to_rest_cubic(0.0, 1.0, 1.0, -1.0)?)
}

/// Example 366: the 2R arm ([`EXAMPLE_366_LENGTHS`]) and its tip path along Y = 1.5 m with
/// [`example_366_law`].
///
/// # Errors
/// None for the stated conditions.
pub fn example_366() -> Result<(Planar2R, impl CartesianPath + Clone), ExampleError> {
    let (l1, l2) = EXAMPLE_366_LENGTHS;
    let path = GraphCurve::planar(
        example_366_law()?,
        affine(0.0, 1.5),
        UnitQuaternion::identity(),
    )?;
    Ok((Planar2R::new(l1, l2)?, path))
}
