//! A path given by functions of time: position with its derivatives, and orientation.

use nalgebra::{Point3, UnitQuaternion, Vector3};

use crate::error::{CartesianError, interval};
use crate::path::{CartesianPath, PathState, clamp_time};

/// A path from two functions of time on [t0, tf]: `position(t)` returning P, Ṗ and P̈ as a
/// [`PathState`], and `orientation(t)`. Times outside [t0, tf] are clamped before the
/// functions are called, so they are only ever asked about their interval.
///
/// ```
/// use knotpath_cartesian::{CartesianPath, ParametricPath, PathState};
/// use nalgebra::{Point3, UnitQuaternion, Vector3};
///
/// // A circle of radius 0.2 m, one turn in 2π s.
/// let circle = ParametricPath::new(
///     0.0,
///     std::f64::consts::TAU,
///     |t: f64| {
///         let (s, c) = t.sin_cos();
///         PathState {
///             position: Point3::new(0.2 * c, 0.2 * s, 0.0),
///             velocity: Vector3::new(-0.2 * s, 0.2 * c, 0.0),
///             acceleration: Vector3::new(-0.2 * c, -0.2 * s, 0.0),
///         }
///     },
///     |_| UnitQuaternion::identity(),
/// )?;
/// assert!((circle.curvature(1.0)? - 5.0).abs() < 1e-14);
/// # Ok::<(), knotpath_cartesian::CartesianError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ParametricPath<F, O> {
    start: f64,
    end: f64,
    position: F,
    orientation: O,
}

impl<F, O> ParametricPath<F, O>
where
    F: Fn(f64) -> PathState,
    O: Fn(f64) -> UnitQuaternion<f64>,
{
    /// The path on [`start`, `end`].
    ///
    /// # Errors
    /// A non-finite or empty interval.
    pub fn new(start: f64, end: f64, position: F, orientation: O) -> Result<Self, CartesianError> {
        interval("parametric path", start, end)?;
        Ok(Self {
            start,
            end,
            position,
            orientation,
        })
    }
}

impl<F, O> CartesianPath for ParametricPath<F, O>
where
    F: Fn(f64) -> PathState,
    O: Fn(f64) -> UnitQuaternion<f64>,
{
    fn start_time(&self) -> f64 {
        self.start
    }

    fn end_time(&self) -> f64 {
        self.end
    }

    fn state(&self, t: f64) -> PathState {
        let t = clamp_time(t, self.start, self.end);
        if t.is_nan() {
            let nan = Vector3::repeat(f64::NAN);
            return PathState {
                position: Point3::from(nan),
                velocity: nan,
                acceleration: nan,
            };
        }
        (self.position)(t)
    }

    fn orientation(&self, t: f64) -> UnitQuaternion<f64> {
        (self.orientation)(clamp_time(t, self.start, self.end))
    }
}
