//! The C² interpolating cubic spline, what scipy's `scipy.interpolate.CubicSpline` gives:
//! [`InterpolatingCubic`] for one joint, with its [`CubicBoundary`], and
//! [`InterpolatingCubic::trajectory`] for several joints through common knot times.

use knotpath_profiles::Trajectory;

use crate::cubic::by_joint;
use crate::error::{SplineError, all_finite, check_knots, finite};
use crate::piecewise::{PiecewisePolynomial, piecewise_spline};
use crate::tridiagonal::Tridiagonal;

/// The knots an interpolating cubic needs at least: one segment.
pub const INTERPOLATING_CUBIC_MIN_KNOTS: usize = 2;

/// The two end conditions that, with interpolation and C² continuity, fix an
/// [`InterpolatingCubic`] (scipy's `bc_type`, the same condition at both ends).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum CubicBoundary {
    /// The third derivative is continuous at the second and the second-last knot, so the
    /// first two and the last two segments are one cubic each (scipy's default,
    /// `"not-a-knot"`). Two knots give the straight line, three the parabola through them.
    #[default]
    NotAKnot,
    /// The velocities at the first and last knot are given (scipy's `"clamped"` with
    /// nonzero first derivatives, `((1, start), (1, end))`). Two knots give the cubic
    /// Hermite segment.
    Clamped {
        /// Velocity at the first knot (rad/s for a joint angle).
        start: f64,
        /// Velocity at the last knot (rad/s for a joint angle).
        end: f64,
    },
    /// The accelerations at the first and last knot are zero (scipy's `"natural"`). Two
    /// knots give the straight line.
    Natural,
}

impl CubicBoundary {
    /// Clamped at rest: zero velocity at both ends (scipy's `"clamped"`).
    pub const REST: Self = Self::Clamped {
        start: 0.0,
        end: 0.0,
    };

    /// The boundary with finite velocities, or the error naming the first that is not.
    fn checked(self) -> Result<Self, SplineError> {
        if let Self::Clamped { start, end } = self {
            finite("start_velocity", start)?;
            finite("end_velocity", end)?;
        }
        Ok(self)
    }
}

/// The cubic spline through the knots that is twice continuously differentiable (C²), with
/// one of three [`CubicBoundary`] conditions: what scipy's `CubicSpline(times, values,
/// bc_type=…)` gives, to rounding.
///
/// Each segment is the cubic Hermite of the values and the velocities vᵢ at its two knots.
/// The velocities solve the tridiagonal system of acceleration continuity at the interior
/// knots, with hᵢ = tᵢ₊₁ − tᵢ and slopes mᵢ = (yᵢ₊₁ − yᵢ)/hᵢ:
///
/// hᵢ vᵢ₋₁ + 2(hᵢ₋₁ + hᵢ) vᵢ + hᵢ₋₁ vᵢ₊₁ = 3(hᵢ mᵢ₋₁ + hᵢ₋₁ mᵢ),  i = 1 … n − 1,
///
/// closed by the boundary's two rows (docs/splines.md gives them). The system is made
/// strictly diagonally dominant (the not-a-knot rows eliminated into their neighbours) and
/// solved by a Thomas sweep in O(n). Two knots, and three with not-a-knot, are scipy's
/// special cases: the line, the Hermite segment, the parabola.
///
/// ```
/// use knotpath_splines::{CubicBoundary, InterpolatingCubic};
/// use knotpath_profiles::Profile;
/// // Knots on the cubic t³: not-a-knot gives it back exactly.
/// let times = [0.0, 0.5, 1.5, 2.0, 3.0];
/// let values = times.map(|t: f64| t.powi(3));
/// let q = InterpolatingCubic::new(&times, &values, CubicBoundary::NotAKnot)?;
/// assert!((q.position(1.0) - 1.0).abs() < 1e-13);
/// assert!((q.jerk(2.5) - 6.0).abs() < 1e-11);
/// // Natural: no acceleration at the ends; C² everywhere.
/// let q = InterpolatingCubic::new(&times, &values, CubicBoundary::Natural)?;
/// assert!(q.acceleration(0.0).abs() < 1e-13 && q.acceleration(3.0).abs() < 1e-12);
/// assert!(q.piecewise().continuity().acceleration.value.abs() < 1e-12);
/// # Ok::<(), knotpath_splines::SplineError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct InterpolatingCubic {
    piecewise: PiecewisePolynomial<4>,
    velocities: Vec<f64>,
    boundary: CubicBoundary,
}

piecewise_spline!(
    InterpolatingCubic,
    4,
    "ascending coefficients a₀ … a₃ per segment"
);

impl InterpolatingCubic {
    /// The C² cubic spline through (`times[i]`, `values[i]`) with `boundary` at both ends.
    ///
    /// # Errors
    /// Fewer than [`INTERPOLATING_CUBIC_MIN_KNOTS`] knots, lengths that differ, a non-finite
    /// number (a clamped boundary's velocities included), times not strictly increasing.
    pub fn new(
        times: &[f64],
        values: &[f64],
        boundary: CubicBoundary,
    ) -> Result<Self, SplineError> {
        check_knots(
            "InterpolatingCubic",
            INTERPOLATING_CUBIC_MIN_KNOTS,
            times,
            values,
        )?;
        let boundary = boundary.checked()?;
        let h: Vec<f64> = times.windows(2).map(|t| t[1] - t[0]).collect();
        let slopes: Vec<f64> = values
            .windows(2)
            .zip(&h)
            .map(|(y, h)| (y[1] - y[0]) / h)
            .collect();
        let (pieces, velocities) = match (times.len(), boundary) {
            (2, CubicBoundary::NotAKnot | CubicBoundary::Natural) => {
                let m = slopes[0];
                (vec![[values[0], m, 0.0, 0.0]], vec![m, m])
            }
            (3, CubicBoundary::NotAKnot) => parabola(values, &h, &slopes),
            _ => {
                let v = knot_velocities(&h, &slopes, boundary);
                let pieces = (0..h.len())
                    .map(|i| hermite(h[i], values[i], slopes[i], v[i], v[i + 1]))
                    .collect();
                (pieces, v)
            }
        };
        Ok(Self {
            piecewise: PiecewisePolynomial::from_parts(times.to_vec(), pieces),
            velocities,
            boundary,
        })
    }

    /// The velocity at each knot (scipy's first derivative at the breakpoints).
    #[must_use]
    pub fn velocities(&self) -> &[f64] {
        &self.velocities
    }

    /// The boundary condition it was built with.
    #[must_use]
    pub fn boundary(&self) -> CubicBoundary {
        self.boundary
    }

    /// Several joints through the same knots at common times, one spline per joint with the
    /// same `boundary`, as a [`Trajectory`] over the knot times. `waypoints[k][j]` is joint j
    /// at `times[k]` (as for [`ViaPointTrajectory`](crate::ViaPointTrajectory)). A clamped
    /// boundary gives every joint the same end velocities;
    /// [`trajectory_clamped`](Self::trajectory_clamped) gives each its own.
    ///
    /// ```
    /// use knotpath_splines::{CubicBoundary, InterpolatingCubic};
    /// let times = [0.0, 1.0, 2.5, 3.0];
    /// let waypoints = [[0.0, 1.0], [0.4, 1.2], [0.9, 0.8], [1.0, 0.5]];
    /// let path = InterpolatingCubic::trajectory(&times, &waypoints, CubicBoundary::NotAKnot)?;
    /// let mut q = [0.0; 2];
    /// path.positions_into(2.5, &mut q).expect("two joints");
    /// assert!((q[0] - 0.9).abs() < 1e-15 && (q[1] - 0.8).abs() < 1e-15);
    /// # Ok::<(), knotpath_splines::SplineError>(())
    /// ```
    ///
    /// # Errors
    /// Waypoints with differing joint counts or none, one waypoint per time not given, and
    /// every error of [`new`](Self::new) for a joint.
    pub fn trajectory<W: AsRef<[f64]>>(
        times: &[f64],
        waypoints: &[W],
        boundary: CubicBoundary,
    ) -> Result<Trajectory<Self>, SplineError> {
        let joints = by_joint("InterpolatingCubic::trajectory", times, waypoints)?
            .iter()
            .map(|y| Self::new(times, y, boundary))
            .collect::<Result<_, _>>()?;
        from_joints(joints)
    }

    /// As [`trajectory`](Self::trajectory), clamped, joint j starting with velocity
    /// `start_velocities[j]` and ending with `end_velocities[j]`.
    ///
    /// # Errors
    /// As [`trajectory`](Self::trajectory); a velocity vector whose length is not the joint
    /// count ([`SplineError::JointLengthMismatch`]) or with a non-finite entry.
    pub fn trajectory_clamped<W: AsRef<[f64]>>(
        times: &[f64],
        waypoints: &[W],
        start_velocities: &[f64],
        end_velocities: &[f64],
    ) -> Result<Trajectory<Self>, SplineError> {
        let columns = by_joint("InterpolatingCubic::trajectory_clamped", times, waypoints)?;
        for (name, velocities) in [
            ("start_velocities", start_velocities),
            ("end_velocities", end_velocities),
        ] {
            if velocities.len() != columns.len() {
                return Err(SplineError::JointLengthMismatch {
                    name,
                    joints: columns.len(),
                    given: velocities.len(),
                });
            }
            all_finite(name, velocities)?;
        }
        let joints = columns
            .iter()
            .zip(start_velocities.iter().zip(end_velocities))
            .map(|(y, (&start, &end))| Self::new(times, y, CubicBoundary::Clamped { start, end }))
            .collect::<Result<_, _>>()?;
        from_joints(joints)
    }
}

/// The joints' splines, which share their knot times, as one trajectory.
fn from_joints(
    joints: Vec<InterpolatingCubic>,
) -> Result<Trajectory<InterpolatingCubic>, SplineError> {
    // The only refusal is no joint at all, which `by_joint` has already ruled out.
    Trajectory::new(joints).map_err(|_| SplineError::NoJoints)
}

/// The Hermite cubic over `h` from (y, v₀) to the next knot with velocity v₁, `m` the chord's
/// slope: ascending coefficients y, v₀, (3m − 2v₀ − v₁)/h, (v₀ + v₁ − 2m)/h² (scipy's
/// `CubicHermiteSpline` form).
fn hermite(h: f64, y: f64, m: f64, v0: f64, v1: f64) -> [f64; 4] {
    [
        y,
        v0,
        (3.0 * m - 2.0 * v0 - v1) / h,
        (v0 + v1 - 2.0 * m) / (h * h),
    ]
}

/// Three knots, not-a-knot: the one parabola through them, as two pieces with no cubic term
/// and its velocities at the knots. Its half acceleration is c = (m₁ − m₀)/(h₀ + h₁).
fn parabola(values: &[f64], h: &[f64], m: &[f64]) -> (Vec<[f64; 4]>, Vec<f64>) {
    let span = h[0] + h[1];
    let c = (m[1] - m[0]) / span;
    let v = vec![
        m[0] - c * h[0],
        (h[1] * m[0] + h[0] * m[1]) / span,
        m[1] + c * h[1],
    ];
    let pieces = vec![[values[0], v[0], c, 0.0], [values[1], v[1], c, 0.0]];
    (pieces, v)
}

/// The velocities at the n knots (n = `h.len() + 1`): the tridiagonal system of acceleration
/// continuity, closed by `boundary`. Not for two knots with not-a-knot or natural, nor three
/// with not-a-knot (the line and the parabola).
///
/// The unknowns are v₀ … vₙ₋₁ for natural, v₁ … vₙ₋₂ otherwise: clamped ends are known and
/// move to the right-hand side, and each not-a-knot row is subtracted from its neighbour's,
/// which leaves that row (h₀ + h₁) v₁ + h₀ v₂ = (h₁² m₀ + h₀(2h₀ + 3h₁) m₁)/(h₀ + h₁) (and its
/// mirror at the end), diagonally dominant; v₀ and vₙ₋₁ follow from the not-a-knot rows.
fn knot_velocities(h: &[f64], m: &[f64], boundary: CubicBoundary) -> Vec<f64> {
    let n = h.len() + 1;
    let mut v = vec![0.0; n];
    let natural = boundary == CubicBoundary::Natural;
    let (lo, hi) = if natural { (0, n) } else { (1, n - 1) };
    if let CubicBoundary::Clamped { start, end } = boundary {
        v[0] = start;
        v[n - 1] = end;
    }
    if lo == hi {
        return v; // Two knots, clamped: the Hermite segment.
    }
    let mut system = Tridiagonal::zeros(hi - lo);
    for row in lo..hi {
        let k = row - lo;
        if row == 0 {
            // Natural start: 2h₀ v₀ + h₀ v₁ = 3(y₁ − y₀), over h₀.
            (system.diag[k], system.sup[k], system.rhs[k]) = (2.0, 1.0, 3.0 * m[0]);
        } else if row == n - 1 {
            (system.sub[k], system.diag[k], system.rhs[k]) = (1.0, 2.0, 3.0 * m[n - 2]);
        } else {
            system.sub[k] = h[row];
            system.diag[k] = 2.0 * (h[row - 1] + h[row]);
            system.sup[k] = h[row - 1];
            system.rhs[k] = 3.0 * (h[row] * m[row - 1] + h[row - 1] * m[row]);
        }
    }
    let last = hi - lo - 1;
    match boundary {
        CubicBoundary::Clamped { start, end } => {
            system.rhs[0] -= h[1] * start;
            system.rhs[last] -= h[n - 3] * end;
        }
        CubicBoundary::NotAKnot => {
            // n ≥ 4 here, so the first and last unknown rows differ.
            let (h0, h1) = (h[0], h[1]);
            system.sub[0] = 0.0;
            system.diag[0] = h0 + h1;
            system.sup[0] = h0;
            system.rhs[0] = (h1 * h1 * m[0] + h0 * (2.0 * h0 + 3.0 * h1) * m[1]) / (h0 + h1);
            let (hl, hp) = (h[n - 2], h[n - 3]); // the last interval and the one before
            system.sub[last] = hl;
            system.diag[last] = hp + hl;
            system.sup[last] = 0.0;
            system.rhs[last] =
                (hp * hp * m[n - 2] + hl * (2.0 * hl + 3.0 * hp) * m[n - 3]) / (hp + hl);
        }
        CubicBoundary::Natural => {}
    }
    v[lo..hi].copy_from_slice(&system.solve());
    if boundary == CubicBoundary::NotAKnot {
        // The not-a-knot rows: h₁ v₀ + (h₀ + h₁) v₁ = ((h₀ + 2d) h₁ m₀ + h₀² m₁)/d with
        // d = h₀ + h₁, and their mirror at the end.
        let (h0, h1) = (h[0], h[1]);
        let d = h0 + h1;
        let b = ((h0 + 2.0 * d) * h1 * m[0] + h0 * h0 * m[1]) / d;
        v[0] = (b - d * v[1]) / h1;
        let (hl, hp) = (h[n - 2], h[n - 3]);
        let d = hl + hp;
        let b = (hl * hl * m[n - 3] + (2.0 * d + hl) * hp * m[n - 2]) / d;
        v[n - 1] = (b - d * v[n - 2]) / hp;
    }
    v
}
