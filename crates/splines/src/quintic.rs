//! The reference spline: the clamped quintic spline of least jerk, one global solve with
//! faer's sparse Cholesky on its banded system.

use faer::linalg::solvers::Solve;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Mat, Side};

use crate::EndState;
use crate::chord_deviation::{ChordDeviation, chord_deviation};
use crate::error::{SplineError, check_knots};
use crate::piecewise::{PiecewisePolynomial, piecewise_spline};

/// The knots the quintic reference needs at least: one segment.
pub const QUINTIC_MIN_KNOTS: usize = 2;

/// ∫₀¹ φⱼ'''(u) φₖ'''(u) du for the quintic Hermite basis on [0, 1] in the scaled data
/// z = (y₀, v₀h, a₀h², y₁, v₁h, a₁h²): a segment's jerk energy ∫₀ʰ q'''(t)² dt is zᵀ K z / h⁵.
/// (Computed symbolically; a unit test checks it against the coefficients.)
const JERK_ENERGY: [[f64; 6]; 6] = [
    [720.0, 360.0, 60.0, -720.0, 360.0, -60.0],
    [360.0, 192.0, 36.0, -360.0, 168.0, -24.0],
    [60.0, 36.0, 9.0, -60.0, 24.0, -3.0],
    [-720.0, -360.0, -60.0, 720.0, -360.0, 60.0],
    [360.0, 168.0, 24.0, -360.0, 192.0, -36.0],
    [-60.0, -24.0, -3.0, 60.0, -36.0, 9.0],
];

/// The quintic spline through the knots with the given end velocities and accelerations that
/// minimizes the integral of the squared jerk: C⁴ (snap-continuous) at every interior knot.
///
/// The reference against which the quartic procedures are compared (docs/splines.md). The
/// unknowns are the velocity and acceleration at each interior knot; setting the gradient of
/// the total jerk energy Σ zᵀKz / h⁵ to zero gives a symmetric positive definite system with
/// 2 × 2 blocks on three block diagonals (bandwidth 3), factored by faer's sparse Cholesky.
///
/// ```
/// use knotpath_splines::{EndState, QuinticSpline};
/// use knotpath_profiles::Profile;
/// let q = QuinticSpline::clamped(&[0.0, 1.0, 2.0], &[0.0, 1.0, 0.0], EndState::REST, EndState::REST)?;
/// assert!((q.position(1.0) - 1.0).abs() < 1e-14);
/// assert!(q.velocity(1.0).abs() < 1e-14); // symmetric knots: at rest at the top
/// # Ok::<(), knotpath_splines::SplineError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct QuinticSpline {
    piecewise: PiecewisePolynomial<6>,
    values: Vec<f64>,
}

piecewise_spline!(QuinticSpline, 6, "ascending coefficients per segment");

impl QuinticSpline {
    /// The clamped least-jerk quintic spline through (`times[i]`, `values[i]`).
    ///
    /// # Errors
    /// Fewer than [`QUINTIC_MIN_KNOTS`] knots, lengths that differ, a non-finite number,
    /// times not strictly increasing; [`SplineError::Singular`] if the factorization fails
    /// (which for strictly increasing times means intervals so uneven that the system is
    /// numerically indefinite).
    pub fn clamped(
        times: &[f64],
        values: &[f64],
        start: EndState,
        end: EndState,
    ) -> Result<Self, SplineError> {
        check_knots("QuinticSpline::clamped", QUINTIC_MIN_KNOTS, times, values)?;
        let start = start.checked("start.velocity", "start.acceleration")?;
        let end = end.checked("end.velocity", "end.acceleration")?;
        let n = times.len() - 1;
        let mut velocity = vec![0.0; n + 1];
        let mut acceleration = vec![0.0; n + 1];
        velocity[0] = start.velocity;
        acceleration[0] = start.acceleration;
        velocity[n] = end.velocity;
        acceleration[n] = end.acceleration;
        if n > 1 {
            solve_interior(times, values, &mut velocity, &mut acceleration)?;
        }
        let pieces = (0..n)
            .map(|i| {
                quintic_hermite(
                    times[i + 1] - times[i],
                    [values[i], velocity[i], acceleration[i]],
                    [values[i + 1], velocity[i + 1], acceleration[i + 1]],
                )
            })
            .collect();
        Ok(Self {
            piecewise: PiecewisePolynomial::from_parts(times.to_vec(), pieces),
            values: values.to_vec(),
        })
    }

    /// The deviation ∫ (Q − L)² from the chords between the knots (as for the quartics; every
    /// breakpoint is a knot), computed on each call.
    #[must_use]
    pub fn chord_deviation(&self) -> ChordDeviation {
        chord_deviation(&self.piecewise, self.piecewise.times(), &self.values)
    }
}

/// Solves for the velocity and acceleration at knots 1 … n − 1 (the ends already set).
///
/// Unknown 2(i − 1) is vᵢ τᵢ and 2(i − 1) + 1 is aᵢ τᵢ², with τᵢ the mean of the two intervals
/// at knot i, so that all unknowns have the units of position and the matrix is well scaled.
fn solve_interior(
    times: &[f64],
    values: &[f64],
    velocity: &mut [f64],
    acceleration: &mut [f64],
) -> Result<(), SplineError> {
    let n = times.len() - 1;
    let unknowns = 2 * (n - 1);
    let tau = |i: usize| 0.5 * (times[i + 1] - times[i - 1]);
    let mut triplets = Vec::with_capacity(n * 16);
    let mut rhs = Mat::<f64>::zeros(unknowns, 1);
    let reference = (times[n] - times[0]) / n as f64;
    for i in 0..n {
        let h = times[i + 1] - times[i];
        let weight = (reference / h).powi(5);
        // Local slots 0..6 = (y, v, a) at knot i, then at knot i + 1.
        let slot = |p: usize| (i + p / 3, p % 3);
        // Scale of each slot's variable into z, and its global unknown (if any).
        let mut scale = [0.0; 6];
        let mut unknown = [None; 6];
        let mut known = [0.0; 6];
        for p in 0..6 {
            let (k, order) = slot(p);
            let z_scale = h.powi(order as i32);
            let interior = k > 0 && k < n && order > 0;
            if interior {
                scale[p] = z_scale / tau(k).powi(order as i32);
                unknown[p] = Some(2 * (k - 1) + order - 1);
            } else {
                known[p] = z_scale
                    * match order {
                        0 => values[k],
                        1 => velocity[k],
                        _ => acceleration[k],
                    };
            }
        }
        for p in 0..6 {
            let Some(row) = unknown[p] else { continue };
            for q in 0..6 {
                let entry = weight * JERK_ENERGY[p][q] * scale[p];
                match unknown[q] {
                    Some(col) => triplets.push(Triplet::new(row, col, entry * scale[q])),
                    None => rhs[(row, 0)] -= entry * known[q],
                }
            }
        }
    }
    let singular = |reason: String| SplineError::Singular {
        method: "QuinticSpline::clamped",
        reason,
    };
    let matrix = SparseColMat::<usize, f64>::try_new_from_triplets(unknowns, unknowns, &triplets)
        .map_err(|e| singular(format!("{e:?}")))?;
    let factor = matrix
        .sp_cholesky(Side::Lower)
        .map_err(|e| singular(format!("{e:?}")))?;
    let x = factor.solve(&rhs);
    for k in 1..n {
        velocity[k] = x[(2 * (k - 1), 0)] / tau(k);
        acceleration[k] = x[(2 * (k - 1) + 1, 0)] / (tau(k) * tau(k));
    }
    Ok(())
}

/// The quintic over duration `h` from (y, v, a) `from` to `to`, ascending coefficients.
fn quintic_hermite(h: f64, from: [f64; 3], to: [f64; 3]) -> [f64; 6] {
    let [y0, v0, a0] = from;
    let [y1, v1, a1] = to;
    let (z1, z2, z4, z5) = (v0 * h, a0 * h * h, v1 * h, a1 * h * h);
    let delta = y1 - y0;
    let c3 = 10.0 * delta - 6.0 * z1 - 1.5 * z2 - 4.0 * z4 + 0.5 * z5;
    let c4 = -15.0 * delta + 8.0 * z1 + 1.5 * z2 + 7.0 * z4 - z5;
    let c5 = 6.0 * delta - 3.0 * z1 - 0.5 * z2 - 3.0 * z4 + 0.5 * z5;
    let h2 = h * h;
    let h3 = h2 * h;
    [y0, v0, 0.5 * a0, c3 / h3, c4 / (h3 * h), c5 / (h3 * h2)]
}

#[cfg(test)]
mod tests {
    use super::*;
    use knotpath_profiles::evaluate_power_series;

    #[test]
    fn hermite_meets_both_end_states() {
        let h = 0.7;
        let p = quintic_hermite(h, [0.3, -1.0, 2.0], [1.1, 0.4, -3.0]);
        let a = evaluate_power_series(&p, 0.0);
        let b = evaluate_power_series(&p, h);
        for (x, y) in [
            (a[0], 0.3),
            (a[1], -1.0),
            (a[2], 2.0),
            (b[0], 1.1),
            (b[1], 0.4),
            (b[2], -3.0),
        ] {
            assert!((x - y).abs() < 1e-12, "{x} vs {y}");
        }
    }

    #[test]
    fn jerk_energy_matrix_matches_the_coefficients() {
        // zᵀ K z / h⁵ against ∫ q'''² from the coefficients (q''' = 6c₃ + 24c₄s + 60c₅s²).
        let h = 1.3;
        let (from, to) = ([0.2, 0.5, -1.0], [-0.4, 1.5, 0.7]);
        let p = quintic_hermite(h, from, to);
        let j = [6.0 * p[3], 24.0 * p[4], 60.0 * p[5]];
        let mut direct = 0.0;
        for (m, jm) in j.iter().enumerate() {
            for (k, jk) in j.iter().enumerate() {
                direct += jm * jk * h.powi((m + k + 1) as i32) / (m + k + 1) as f64;
            }
        }
        let z = [
            from[0],
            from[1] * h,
            from[2] * h * h,
            to[0],
            to[1] * h,
            to[2] * h * h,
        ];
        let mut quadratic = 0.0;
        for (r, zr) in z.iter().enumerate() {
            for (c, zc) in z.iter().enumerate() {
                quadratic += zr * JERK_ENERGY[r][c] * zc;
            }
        }
        assert!((quadratic / h.powi(5) - direct).abs() < 1e-10 * direct);
    }
}
