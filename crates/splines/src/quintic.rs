//! The reference spline: the clamped quintic spline of least jerk, one global solve of its
//! block-tridiagonal system by block Cholesky.

use crate::EndState;
use crate::block_tridiagonal::{self, BlockRow};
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
/// 2 × 2 blocks on three block diagonals, factored by block Cholesky in O(n) (the block
/// Thomas sweep).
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
/// Unknown block k − 1 is (vₖ τₖ, aₖ τₖ²), with τₖ the mean of the two intervals at knot k,
/// so that all unknowns have the units of position and the matrix is well scaled.
fn solve_interior(
    times: &[f64],
    values: &[f64],
    velocity: &mut [f64],
    acceleration: &mut [f64],
) -> Result<(), SplineError> {
    let mut rows = assemble(times, values, velocity, acceleration);
    block_tridiagonal::solve(&mut rows).map_err(|e| SplineError::Singular {
        method: "QuinticSpline::clamped",
        reason: format!(
            "the pivot block of knot {} is not positive definite (pivot {:e})",
            e.block + 1,
            e.pivot
        ),
    })?;
    for (k, row) in (1..).zip(&rows) {
        let tau = mean_interval(times, k);
        velocity[k] = row.rhs[0] / tau;
        acceleration[k] = row.rhs[1] / (tau * tau);
    }
    Ok(())
}

/// τₖ, the mean of the two intervals at interior knot k.
fn mean_interval(times: &[f64], k: usize) -> f64 {
    0.5 * (times[k + 1] - times[k - 1])
}

/// The block rows of the system (one per interior knot): the gradient of the total jerk
/// energy Σ wᵢ zᵢᵀ K zᵢ, each segment weighted by wᵢ = (h̄/hᵢ)⁵ with h̄ the mean interval.
/// Only the lower block triangle is assembled; the upper is its transpose.
fn assemble(
    times: &[f64],
    values: &[f64],
    velocity: &[f64],
    acceleration: &[f64],
) -> Vec<BlockRow> {
    let n = times.len() - 1;
    let mut rows = vec![BlockRow::default(); n - 1];
    let reference = (times[n] - times[0]) / n as f64;
    for i in 0..n {
        let h = times[i + 1] - times[i];
        let weight = (reference / h).powi(5);
        // Local slots 0..6 = (y, v, a) at knot i, then at knot i + 1: the scale of each
        // slot's unknown into z and its (block, component), or the known value in z.
        let mut scale = [0.0; 6];
        let mut unknown = [None; 6];
        let mut known = [0.0; 6];
        for p in 0..6 {
            let (k, order) = (i + p / 3, p % 3);
            let z_scale = h.powi(order as i32);
            if k > 0 && k < n && order > 0 {
                scale[p] = z_scale / mean_interval(times, k).powi(order as i32);
                unknown[p] = Some((k - 1, order - 1));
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
            let Some((block, row)) = unknown[p] else {
                continue;
            };
            for q in 0..6 {
                let entry = weight * JERK_ENERGY[p][q] * scale[p];
                match unknown[q] {
                    Some((b, col)) if b == block => rows[block].diag[row][col] += entry * scale[q],
                    Some((b, col)) if b + 1 == block => {
                        rows[block].lower[row][col] += entry * scale[q];
                    }
                    Some(_) => {} // right of the diagonal: the next row's `lower`, transposed
                    None => rows[block].rhs[row] -= entry * known[q],
                }
            }
        }
    }
    rows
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
    use knotpath_testkit::Lcg;

    /// The dense symmetric matrix and the right-hand side that the block rows stand for.
    fn dense(rows: &[BlockRow]) -> (Vec<Vec<f64>>, Vec<f64>) {
        let n = 2 * rows.len();
        let (mut a, mut b) = (vec![vec![0.0; n]; n], vec![0.0; n]);
        for (i, row) in rows.iter().enumerate() {
            for r in 0..2 {
                b[2 * i + r] = row.rhs[r];
                for c in 0..2 {
                    a[2 * i + r][2 * i + c] = row.diag[r.max(c)][r.min(c)];
                    if i > 0 {
                        a[2 * i + r][2 * (i - 1) + c] = row.lower[r][c];
                        a[2 * (i - 1) + c][2 * i + r] = row.lower[r][c];
                    }
                }
            }
        }
        (a, b)
    }

    /// The independent solve: Gaussian elimination with partial pivoting on the dense matrix.
    fn dense_solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Vec<f64> {
        let n = b.len();
        for k in 0..n {
            let pivot = (k..n)
                .max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs()))
                .expect("rows left");
            a.swap(k, pivot);
            b.swap(k, pivot);
            let (done, rest) = a.split_at_mut(k + 1);
            let pivot_row = &done[k];
            for (i, row) in (k + 1..).zip(rest) {
                let f = row[k] / pivot_row[k];
                for (x, p) in row[k..].iter_mut().zip(&pivot_row[k..]) {
                    *x -= f * p;
                }
                b[i] -= f * b[k];
            }
        }
        let mut x = vec![0.0; n];
        for i in (0..n).rev() {
            let s: f64 = (i + 1..n).map(|j| a[i][j] * x[j]).sum();
            x[i] = (b[i] - s) / a[i][i];
        }
        x
    }

    fn norm(x: &[f64]) -> f64 {
        x.iter().fold(0.0, |m, v| m.max(v.abs()))
    }

    /// The block solve against the dense one on random uneven knots (3 to 24, intervals
    /// 0.2–1 s and 0.02–1 s, ratios up to 50), random values and end states.
    ///
    /// Both solves are backward stable, so each is within a small multiple of ε κ(A) of the
    /// exact solution in relative terms (κ∞ = ‖A‖∞ ‖A⁻¹‖∞, from the dense inverse here); the
    /// test asserts ‖x − x_dense‖∞ ≤ 4 ε κ ‖x_dense‖∞. (400 cases gave at most 0.21 ε κ; with
    /// ratios up to 5, κ ≤ 1.1e5 and relative differences ≤ 7e-13.)
    #[test]
    fn the_block_solve_matches_a_dense_solve_of_the_same_system() {
        let mut rng = Lcg::new(23);
        for case in 0..200 {
            let n = 3 + (rng.uniform(0.0, 22.0) as usize);
            let shortest = if case % 2 == 0 { 0.2 } else { 0.02 };
            let mut times = vec![rng.uniform(-5.0, 5.0)];
            for _ in 1..n {
                let last = times[times.len() - 1];
                times.push(last + rng.uniform(shortest, 1.0));
            }
            let values: Vec<f64> = (0..n).map(|_| rng.uniform(-3.0, 3.0)).collect();
            let (mut velocity, mut acceleration) = (vec![0.0; n], vec![0.0; n]);
            for k in [0, n - 1] {
                velocity[k] = rng.uniform(-2.0, 2.0);
                acceleration[k] = rng.uniform(-4.0, 4.0);
            }
            let rows = assemble(&times, &values, &velocity, &acceleration);
            let (a, b) = dense(&rows);
            let expected = dense_solve(a.clone(), b);
            let mut solved = rows.clone();
            block_tridiagonal::solve(&mut solved).expect("positive definite");
            let got: Vec<f64> = solved.iter().flat_map(|r| r.rhs).collect();
            let diff: Vec<f64> = got.iter().zip(&expected).map(|(x, y)| x - y).collect();
            let m = a.len();
            let inverse: Vec<Vec<f64>> = (0..m)
                .map(|j| {
                    dense_solve(
                        a.clone(),
                        (0..m).map(|i| f64::from(u8::from(i == j))).collect(),
                    )
                })
                .collect();
            let inverse_norm = (0..m)
                .map(|i| inverse.iter().map(|column| column[i].abs()).sum::<f64>())
                .fold(0.0, f64::max);
            let a_norm = a
                .iter()
                .map(|row| row.iter().map(|x| x.abs()).sum::<f64>())
                .fold(0.0, f64::max);
            let bound = 4.0 * f64::EPSILON * a_norm * inverse_norm * norm(&expected);
            assert!(
                norm(&diff) <= bound,
                "case {case}: {:e} > {bound:e}",
                norm(&diff)
            );
        }
    }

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
