//! A geometric curve Y = f(X), Z = g(X) with a time law on X (the slides' section V and
//! VII, Examples 363 and 366).

use knotpath_profiles::Profile;
use nalgebra::{Point3, UnitQuaternion, Vector3};

use crate::error::{CartesianError, finite, interval};
use crate::path::{AngularState, CartesianPath, PathState, curvature_of, finite_at};

/// A function of X with its first two derivatives: `[f(X), f′(X), f″(X)]`.
pub type GraphFunction = fn(f64) -> [f64; 3];

/// The constant 0 as a [`GraphFunction`], for a curve in the plane Z = 0.
#[must_use]
pub fn zero(_x: f64) -> [f64; 3] {
    [0.0; 3]
}

/// The line a·X + b as a function with its derivatives, for [`GraphCurve`].
pub fn affine(slope: f64, intercept: f64) -> impl Fn(f64) -> [f64; 3] + Clone {
    move |x| [slope.mul_add(x, intercept), slope, 0.0]
}

/// The curve P = (X, f(X), g(X)) travelled with a time law X(t).
///
/// `f` and `g` return the value and the first two derivatives in X, so the path's
/// derivatives follow exactly by the chain rule: Ṗ = Ẋ(1, f′, g′),
/// P̈ = Ẍ(1, f′, g′) + Ẋ²(0, f″, g″). Its curvature is the curve's own,
/// |r′ × r″| / |r′|³ with r′ = (1, f′, g′), r″ = (0, f″, g″), so it is defined where the
/// time law is at rest. The orientation is constant.
///
/// ```
/// use knotpath_cartesian::{CartesianPath, GraphCurve, affine};
/// use knotpath_profiles::Polynomial;
/// use nalgebra::UnitQuaternion;
///
/// // Example 366: X from 1 to −1 rest to rest in 1 s along Y = 1.5.
/// let x = Polynomial::rest_to_rest_cubic(0.0, 1.0, 1.0, -1.0)?;
/// let path = GraphCurve::planar(x, affine(0.0, 1.5), UnitQuaternion::identity())?;
/// let p = path.position(0.5);
/// assert!(p.x.abs() < 1e-15 && p.y == 1.5);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct GraphCurve<L, F, G> {
    law: L,
    f: F,
    g: G,
    orientation: UnitQuaternion<f64>,
}

impl<L: Profile, F: Fn(f64) -> [f64; 3]> GraphCurve<L, F, GraphFunction> {
    /// The planar curve (X, f(X), 0).
    ///
    /// # Errors
    /// As [`GraphCurve::new`].
    pub fn planar(law: L, f: F, orientation: UnitQuaternion<f64>) -> Result<Self, CartesianError> {
        Self::new(law, f, zero, orientation)
    }
}

impl<L: Profile, F: Fn(f64) -> [f64; 3], G: Fn(f64) -> [f64; 3]> GraphCurve<L, F, G> {
    /// The curve (X(t), f(X(t)), g(X(t))) at the constant `orientation`.
    ///
    /// # Errors
    /// A law with an empty or non-finite interval; a non-finite orientation; f or g not finite
    /// at the law's start.
    pub fn new(
        law: L,
        f: F,
        g: G,
        orientation: UnitQuaternion<f64>,
    ) -> Result<Self, CartesianError> {
        interval("time law of X", law.start_time(), law.end_time())?;
        for &c in orientation.coords.iter() {
            finite("graph curve orientation", c)?;
        }
        let x0 = finite("X at the start", law.position(law.start_time()))?;
        for value in f(x0).into_iter().chain(g(x0)) {
            finite("f or g at the start", value)?;
        }
        Ok(Self {
            law,
            f,
            g,
            orientation,
        })
    }

    /// The time law of X.
    #[must_use]
    pub fn law(&self) -> &L {
        &self.law
    }

    /// r′ = (1, f′, g′) and r″ = (0, f″, g″) at X, and the point.
    fn geometry(&self, x: f64) -> (Point3<f64>, Vector3<f64>, Vector3<f64>) {
        let [y, dy, ddy] = (self.f)(x);
        let [z, dz, ddz] = (self.g)(x);
        (
            Point3::new(x, y, z),
            Vector3::new(1.0, dy, dz),
            Vector3::new(0.0, ddy, ddz),
        )
    }
}

impl<L: Profile, F: Fn(f64) -> [f64; 3], G: Fn(f64) -> [f64; 3]> CartesianPath
    for GraphCurve<L, F, G>
{
    fn start_time(&self) -> f64 {
        self.law.start_time()
    }

    fn end_time(&self) -> f64 {
        self.law.end_time()
    }

    fn state(&self, t: f64) -> PathState {
        let s = self.law.state(t);
        let (position, first, second) = self.geometry(s.position);
        PathState {
            position,
            velocity: first * s.velocity,
            acceleration: first * s.acceleration + second * (s.velocity * s.velocity),
        }
    }

    fn orientation(&self, _t: f64) -> UnitQuaternion<f64> {
        self.orientation
    }

    /// (X, f(X), g(X)) at X = X(t), without the rates.
    fn position(&self, t: f64) -> Point3<f64> {
        let x = self.law.position(t);
        Point3::new(x, (self.f)(x)[0], (self.g)(x)[0])
    }

    /// At rest: the orientation is constant.
    fn angular_state(&self, _t: f64) -> Option<AngularState> {
        Some(AngularState::REST)
    }

    /// The curve's curvature at X(t), whatever Ẋ is.
    fn curvature(&self, t: f64) -> Result<f64, CartesianError> {
        let x = finite("time", t).map(|t| self.law.position(t))?;
        let (_, first, second) = self.geometry(x);
        finite_at(t, curvature_of(&first, &second))
    }
}
