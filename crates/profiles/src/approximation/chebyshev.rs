//! Chebyshev-series time laws.

use std::f64::consts::PI;

use faer::Mat;

use crate::error::{all_finite, finite, interval, samples};
use crate::linalg::solve_checked;
use crate::profile::local_time;
use crate::{Profile, ProfileError, State};

/// A Chebyshev series q(t) = Σ_{k=0}^{N} c_k T_k(x), x = 2 (t − t0)/(tf − t0) − 1, where
/// T_0 = 1, T_1 = x, T_{k+1} = 2x T_k − T_{k−1} (the slides' recurrence).
///
/// The derivative series are formed once at construction, and every derivative is evaluated
/// by Clenshaw's recurrence.
///
/// # Example: interpolating a cubic at 4 Chebyshev points reproduces it
/// ```
/// use knotpath_profiles::{Chebyshev, Profile};
/// let q = Chebyshev::from_fn(0.0, 2.0, 3, |t| t * t * t)?;
/// assert!((q.position(1.5) - 3.375).abs() < 1e-12);
/// assert!((q.jerk(0.3) - 6.0).abs() < 1e-9);
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Chebyshev {
    t0: f64,
    tf: f64,
    /// Chebyshev coefficients of q, dq/dt, d²q/dt², d³q/dt³.
    series: [Vec<f64>; 4],
}

impl Chebyshev {
    /// The series with coefficients c_0..c_N on [t0, tf].
    ///
    /// # Errors
    /// [`ProfileError::EmptyInterval`], [`ProfileError::NonFinite`], [`ProfileError::TooFew`]
    /// for no coefficient.
    pub fn new(t0: f64, tf: f64, coefficients: Vec<f64>) -> Result<Self, ProfileError> {
        let t = interval(t0, tf)?;
        if coefficients.is_empty() {
            return Err(ProfileError::TooFew {
                what: "a Chebyshev series (coefficients)",
                needed: 1,
                given: 0,
            });
        }
        all_finite("Chebyshev coefficient", &coefficients)?;
        let scale = 2.0 / t;
        let d1 = derivative(&coefficients, scale);
        let d2 = derivative(&d1, scale);
        let d3 = derivative(&d2, scale);
        Ok(Self {
            t0,
            tf,
            series: [coefficients, d1, d2, d3],
        })
    }

    /// The degree-N interpolant of `f` at the N + 1 Chebyshev–Lobatto points
    /// x_j = cos(π j / N): c_k = (2/N) Σ''_j f(x_j) cos(π j k / N), with the first and last
    /// terms of the sum, and c_0 and c_N, halved. Exact for polynomials of degree <= N.
    ///
    /// # Errors
    /// [`ProfileError::EmptyInterval`], [`ProfileError::TooFew`] for N = 0,
    /// [`ProfileError::NonFinite`] when `f` returns a NaN or infinite value.
    pub fn from_fn(
        t0: f64,
        tf: f64,
        degree: usize,
        mut f: impl FnMut(f64) -> f64,
    ) -> Result<Self, ProfileError> {
        let t = interval(t0, tf)?;
        if degree == 0 {
            return Err(ProfileError::TooFew {
                what: "Chebyshev interpolation (degree)",
                needed: 1,
                given: 0,
            });
        }
        let n = degree as f64;
        let half_ends = |j: usize| if j == 0 || j == degree { 0.5 } else { 1.0 };
        let values = (0..=degree)
            .map(|j| {
                let x = (PI * j as f64 / n).cos();
                finite("function value", f(t0 + 0.5 * (x + 1.0) * t)).map(|v| v * half_ends(j))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let coefficients = (0..=degree)
            .map(|k| {
                let sum: f64 = values
                    .iter()
                    .enumerate()
                    .map(|(j, v)| v * (PI * (j * k) as f64 / n).cos())
                    .sum();
                2.0 / n * sum * half_ends(k)
            })
            .collect();
        Self::new(t0, tf, coefficients)
    }

    /// The least-squares series of the given degree through samples (t_i, q_i) on
    /// [t_first, t_last], solved by faer's QR. With degree + 1 samples it interpolates.
    ///
    /// # Errors
    /// [`ProfileError::TooFew`] for fewer than degree + 1 samples, [`ProfileError::LengthMismatch`],
    /// [`ProfileError::NonFinite`], [`ProfileError::UnorderedTimes`],
    /// [`ProfileError::IllConditioned`] when the samples cannot determine the series.
    pub fn from_samples(
        times: &[f64],
        values: &[f64],
        degree: usize,
    ) -> Result<Self, ProfileError> {
        samples(
            "a Chebyshev fit (samples, at least degree + 1 and 2)",
            times,
            values,
            (degree + 1).max(2),
        )?;
        let (t0, tf) = (times[0], times[times.len() - 1]);
        let t = tf - t0;
        let mut basis = Mat::zeros(times.len(), degree + 1);
        for (i, &ti) in times.iter().enumerate() {
            let x = 2.0 * (ti - t0) / t - 1.0;
            let (mut previous, mut current) = (1.0, x);
            basis[(i, 0)] = 1.0;
            for k in 1..=degree {
                basis[(i, k)] = current;
                (previous, current) = (current, 2.0 * x * current - previous);
            }
        }
        let coefficients = solve_checked(basis, values.to_vec())?;
        Self::new(t0, tf, coefficients)
    }

    /// c_0..c_N of q.
    pub fn coefficients(&self) -> &[f64] {
        &self.series[0]
    }

    /// N.
    pub fn degree(&self) -> usize {
        self.series[0].len() - 1
    }
}

/// The Chebyshev coefficients of d/dt of the series `c` (d/dx times `scale` = dx/dt), by
/// d_{k−1} = d_{k+1} + 2k c_k, with d_0 halved.
fn derivative(c: &[f64], scale: f64) -> Vec<f64> {
    let n = c.len();
    if n <= 1 {
        return vec![0.0];
    }
    let mut d = vec![0.0; n + 1];
    for k in (1..n).rev() {
        d[k - 1] = d[k + 1] + 2.0 * k as f64 * c[k];
    }
    d[0] *= 0.5;
    d.truncate(n - 1);
    d.iter_mut().for_each(|v| *v *= scale);
    d
}

/// Σ c_k T_k(x) by Clenshaw's recurrence.
fn clenshaw(c: &[f64], x: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in c[1..].iter().rev() {
        (b1, b2) = (ck + 2.0 * x * b1 - b2, b1);
    }
    c[0] + x * b1 - b2
}

impl Profile for Chebyshev {
    crate::profile::stored_interval!();

    fn state(&self, t: f64) -> State {
        let x = 2.0 * local_time(t, self.t0, self.tf) / (self.tf - self.t0) - 1.0;
        let [q, v, a, j] = &self.series;
        State {
            position: clenshaw(q, x),
            velocity: clenshaw(v, x),
            acceleration: clenshaw(a, x),
            jerk: clenshaw(j, x),
        }
    }

    fn position(&self, t: f64) -> f64 {
        clenshaw(
            &self.series[0],
            2.0 * local_time(t, self.t0, self.tf) / (self.tf - self.t0) - 1.0,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivative_of_t2_is_4_t1() {
        // T2 = 2x² − 1, dT2/dx = 4x = 4 T1.
        assert_eq!(derivative(&[0.0, 0.0, 1.0], 1.0), vec![0.0, 4.0]);
        assert_eq!(derivative(&[0.0, 1.0], 1.0), vec![1.0]);
    }

    #[test]
    fn clenshaw_matches_the_recurrence() {
        // T3(x) = 4x³ − 3x.
        let x: f64 = 0.37;
        assert!((clenshaw(&[0.0, 0.0, 0.0, 1.0], x) - (4.0 * x.powi(3) - 3.0 * x)).abs() < 1e-15);
    }
}
