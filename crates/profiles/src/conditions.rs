//! A polynomial of degree n from any n + 1 conditions (slides section II).

use faer::Mat;

use crate::error::{all_finite, finite, interval};
use crate::linalg::solve_checked;
use crate::polynomial::check_len;
use crate::{Polynomial, ProfileError};

/// One condition on a polynomial time law: "the `derivative`-th derivative at `time` equals
/// `value`" (derivative 0 is the position).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Condition {
    /// The time the condition holds at.
    pub time: f64,
    /// The derivative order: 0 position, 1 velocity, 2 acceleration, 3 jerk, and so on.
    pub derivative: usize,
    /// The value that derivative takes.
    pub value: f64,
}

impl Condition {
    /// The `derivative`-th derivative at `time` equals `value`.
    pub const fn new(time: f64, derivative: usize, value: f64) -> Self {
        Self {
            time,
            derivative,
            value,
        }
    }

    /// q(time) = value.
    pub const fn position(time: f64, value: f64) -> Self {
        Self::new(time, 0, value)
    }

    /// q'(time) = value.
    pub const fn velocity(time: f64, value: f64) -> Self {
        Self::new(time, 1, value)
    }

    /// q''(time) = value.
    pub const fn acceleration(time: f64, value: f64) -> Self {
        Self::new(time, 2, value)
    }

    /// q'''(time) = value.
    pub const fn jerk(time: f64, value: f64) -> Self {
        Self::new(time, 3, value)
    }
}

impl Polynomial {
    /// The polynomial of degree n = `conditions.len() − 1` that meets every condition, on the
    /// interval from the earliest to the latest condition time.
    ///
    /// Positions at a series of times, position/velocity/acceleration/jerk at two ends, or any
    /// mix (a Birkhoff interpolation problem). The linear system is set up in normalised time
    /// u = (t − t0)/(tf − t0), rows equilibrated, checked for conditioning and solved with
    /// faer's LU.
    ///
    /// # Errors
    /// - [`ProfileError::ConditionCount`]: fewer than 2 or more than `MAX_DEGREE + 1` conditions;
    /// - [`ProfileError::NonFinite`]: a NaN or infinite time or value;
    /// - [`ProfileError::EmptyInterval`]: every condition at one time;
    /// - [`ProfileError::RepeatedCondition`]: the same derivative fixed twice at one time;
    /// - [`ProfileError::IllConditioned`]: the conditions do not determine the polynomial
    ///   (for example a derivative of order above n, or a singular Birkhoff pattern), or do so
    ///   only with a condition number above [`CONDITION_LIMIT`](crate::CONDITION_LIMIT).
    ///
    /// # Example: positions at three times (degree 2)
    /// ```
    /// use knotpath_profiles::{Condition, Polynomial, Profile};
    /// let q = Polynomial::from_conditions(&[
    ///     Condition::position(0.0, 0.0),
    ///     Condition::position(1.0, 1.0),
    ///     Condition::position(2.0, 4.0),
    /// ])?;
    /// assert!((q.position(3.0) - 4.0).abs() < 1e-12); // held at tf = 2
    /// assert!((q.position(1.5) - 2.25).abs() < 1e-12);
    /// # Ok::<(), knotpath_profiles::ProfileError>(())
    /// ```
    pub fn from_conditions(conditions: &[Condition]) -> Result<Self, ProfileError> {
        let n = conditions.len();
        check_len(n, 2)?;
        for c in conditions {
            finite("condition time", c.time)?;
            finite("condition value", c.value)?;
        }
        let t0 = conditions
            .iter()
            .map(|c| c.time)
            .fold(f64::INFINITY, f64::min);
        let tf = conditions
            .iter()
            .map(|c| c.time)
            .fold(f64::NEG_INFINITY, f64::max);
        let span = interval(t0, tf)?;
        for (first, a) in conditions.iter().enumerate() {
            if let Some(offset) = conditions[first + 1..]
                .iter()
                .position(|b| b.derivative == a.derivative && b.time == a.time)
            {
                return Err(ProfileError::RepeatedCondition {
                    first,
                    second: first + 1 + offset,
                    derivative: a.derivative,
                    time: a.time,
                });
            }
        }

        // Row i: d^k/du^k of Σ b_j u^j at u_i equals value · span^k.
        let matrix = Mat::from_fn(n, n, |i, j| {
            let c = &conditions[i];
            let k = c.derivative;
            if j < k {
                0.0
            } else {
                let u = (c.time - t0) / span;
                falling_factorial(j, k) * powi(u, j - k)
            }
        });
        let rhs = conditions
            .iter()
            .map(|c| c.value * powi(span, c.derivative))
            .collect();
        let mut local = solve_checked(matrix, rhs)?;
        // b_j is the coefficient of u^j = (τ/span)^j.
        let mut scale = 1.0;
        for c in &mut local {
            *c /= scale;
            scale *= span;
        }
        all_finite("solved coefficient", &local)?;
        Ok(Self::from_local_unchecked(t0, tf, &local))
    }
}

/// j (j − 1) … (j − k + 1), the k-th derivative factor of u^j.
fn falling_factorial(j: usize, k: usize) -> f64 {
    (j + 1 - k..=j).map(|m| m as f64).product()
}

/// x^n for a small non-negative n (0^0 = 1).
fn powi(x: f64, n: usize) -> f64 {
    (0..n).fold(1.0, |p, _| p * x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn falling_factorials() {
        assert_eq!(falling_factorial(5, 0), 1.0);
        assert_eq!(falling_factorial(5, 2), 20.0);
        assert_eq!(falling_factorial(3, 3), 6.0);
    }
}
