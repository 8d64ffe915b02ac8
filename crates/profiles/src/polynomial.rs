//! Polynomial time laws: the cubic and quintic closed forms and the evaluation every
//! polynomial shares. Building a polynomial from arbitrary conditions is in
//! [`conditions`](crate::conditions).

use crate::error::{endpoints, finite, interval};
use crate::profile::local_time;
use crate::{Boundary, Endpoint, Profile, ProfileError, State};

/// Highest degree a [`Polynomial`] holds: 7, which is what the slides' richest condition set
/// needs (position, velocity, acceleration and jerk at both ends: eight conditions).
///
/// The coefficients and their derivative tables live inline, so a polynomial is `Copy`, never
/// allocates, builds in about 40 ns and evaluates in about 5 ns (`cargo bench -p
/// knotpath-profiles`); every slot is built and copied whatever the degree, so a larger limit
/// costs every polynomial build time (the same bench with this constant at 9 gave 45 ns, at
/// 15 gave 70 ns, on the project's 2-core machine). For more points than eight use
/// [`Lagrange`](crate::Lagrange) or [`Chebyshev`](crate::Chebyshev), which have no such limit
/// and are better conditioned than the monomial basis at high degree.
pub const MAX_DEGREE: usize = 7;

/// Number of coefficient slots: `MAX_DEGREE + 1`.
const SLOTS: usize = MAX_DEGREE + 1;

/// A polynomial time law q(t) = a_0 + a_1 t + … + a_n t^n on [t0, tf].
///
/// Two sets of coefficients are kept: [`coefficients`](Self::coefficients) in **absolute** time,
/// as the slides write them for a general t0, and
/// [`local_coefficients`](Self::local_coefficients) in τ = t − t0, which evaluation uses, so
/// that a law starting at t0 = 1000 s evaluates as accurately as one starting at 0.
///
/// # Example (slides Example 348, rest-to-rest cubic, degrees)
/// ```
/// use knotpath_profiles::{Polynomial, Profile};
/// let q = Polynomial::rest_to_rest_cubic(0.0, 1.0, 10.0, 45.0)?;
/// assert_eq!(q.coefficients(), &[10.0, 0.0, 105.0, -70.0]);
/// assert!((q.position(0.5) - 27.5).abs() < 1e-12);
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Polynomial {
    /// Row m holds the coefficient of τ^m in q and its first three derivatives (τ = t − t0):
    /// [c_m, (m+1) c_{m+1}, (m+1)(m+2) c_{m+2}, (m+1)(m+2)(m+3) c_{m+3}]. Evaluation runs one
    /// (second-order) Horner recurrence over the rows, the four derivatives side by side in
    /// vector registers.
    rows: [[f64; 4]; SLOTS],
    /// Coefficients in t.
    absolute: [f64; SLOTS],
    t0: f64,
    tf: f64,
    /// Number of coefficients in use: degree + 1.
    len: usize,
}

impl Polynomial {
    /// The cubic from `start` at t0 to `end` at tf: q(t0) = q0, q'(t0) = v0, q(tf) = qf,
    /// q'(tf) = vf (slides section I). A cubic fixes position and velocity at its ends and
    /// nothing more, so its ends are [`Endpoint`]s; [`quintic`](Self::quintic) takes
    /// accelerations too.
    ///
    /// Closed form in τ = t − t0, T = tf − t0, Δ = qf − q0:
    /// q = q0 + v0 τ + (3Δ − (2 v0 + vf) T) τ² / T² + (−2Δ + (v0 + vf) T) τ³ / T³.
    ///
    /// ```
    /// use knotpath_profiles::{Endpoint, Polynomial, Profile};
    /// // Slides Example 349: from 10° moving at 12 °/s to 45° at rest, in 2 s.
    /// let q = Polynomial::cubic(0.0, 2.0, Endpoint::new(10.0, 12.0), Endpoint::rest(45.0))?;
    /// assert_eq!(q.coefficients(), &[10.0, 12.0, 14.25, -5.75]);
    /// assert_eq!(q.velocity(2.0), 0.0);
    /// # Ok::<(), knotpath_profiles::ProfileError>(())
    /// ```
    ///
    /// # Errors
    /// [`ProfileError::NonFinite`] for a NaN or infinite time, position (`q0`, `qf`) or
    /// velocity (`v0`, `vf`), or when the coefficients overflow (a duration of order
    /// 1e-100 s), [`ProfileError::EmptyInterval`] when `tf <= t0`.
    pub fn cubic(t0: f64, tf: f64, start: Endpoint, end: Endpoint) -> Result<Self, ProfileError> {
        let (q0, qf) = (start.position, end.position);
        let t = endpoints(t0, tf, q0, qf)?;
        let (v0, vf) = (finite("v0", start.velocity)?, finite("vf", end.velocity)?);
        let d = qf - q0;
        let c2 = (3.0 * d - (2.0 * v0 + vf) * t) / (t * t);
        let c3 = (-2.0 * d + (v0 + vf) * t) / (t * t * t);
        finite_coefficients(&[c2, c3])?;
        Ok(Self::from_local_unchecked(t0, tf, &[q0, v0, c2, c3]))
    }

    /// The cubic from `q0` at t0 to `qf` at tf, at rest at both ends:
    /// [`cubic`](Self::cubic) with zero end velocities (slides Example 348).
    ///
    /// ```
    /// use knotpath_profiles::Polynomial;
    /// let q = Polynomial::rest_to_rest_cubic(0.0, 1.0, 10.0, 45.0)?;
    /// assert_eq!(q.coefficients(), &[10.0, 0.0, 105.0, -70.0]);
    /// # Ok::<(), knotpath_profiles::ProfileError>(())
    /// ```
    ///
    /// # Errors
    /// As [`cubic`](Self::cubic).
    pub fn rest_to_rest_cubic(t0: f64, tf: f64, q0: f64, qf: f64) -> Result<Self, ProfileError> {
        Self::cubic(t0, tf, Endpoint::rest(q0), Endpoint::rest(qf))
    }

    /// The quintic from `start` at t0 to `end` at tf, position, velocity and acceleration
    /// given at both ends (slides Example 352).
    ///
    /// Closed form in τ = t − t0, T = tf − t0, Δ = qf − q0: c0 = q0, c1 = v0, c2 = a0/2,
    /// c3 = (20Δ − (8vf + 12v0)T − (3a0 − af)T²) / 2T³,
    /// c4 = (−30Δ + (14vf + 16v0)T + (3a0 − 2af)T²) / 2T⁴,
    /// c5 = (12Δ − 6(vf + v0)T + (af − a0)T²) / 2T⁵.
    ///
    /// ```
    /// use knotpath_profiles::{Boundary, Polynomial, Profile};
    /// let q = Polynomial::quintic(0.0, 2.0, Boundary::new(0.0, 1.0, 0.0), Boundary::rest(1.0))?;
    /// let (s0, s1) = (q.state(0.0), q.state(2.0));
    /// assert_eq!((s0.position, s0.velocity, s0.acceleration), (0.0, 1.0, 0.0));
    /// assert!((s1.position - 1.0).abs() < 1e-15 && s1.velocity.abs() < 1e-15);
    /// # Ok::<(), knotpath_profiles::ProfileError>(())
    /// ```
    ///
    /// # Errors
    /// As [`cubic`](Self::cubic), and for a NaN or infinite acceleration (`a0`, `af`).
    pub fn quintic(t0: f64, tf: f64, start: Boundary, end: Boundary) -> Result<Self, ProfileError> {
        let (q0, qf) = (start.position, end.position);
        let t = endpoints(t0, tf, q0, qf)?;
        let (v0, vf) = (finite("v0", start.velocity)?, finite("vf", end.velocity)?);
        let (a0, af) = (
            finite("a0", start.acceleration)?,
            finite("af", end.acceleration)?,
        );
        let d = qf - q0;
        let t2 = t * t;
        let t3 = t2 * t;
        let c3 = (20.0 * d - (8.0 * vf + 12.0 * v0) * t - (3.0 * a0 - af) * t2) / (2.0 * t3);
        let c4 =
            (-30.0 * d + (14.0 * vf + 16.0 * v0) * t + (3.0 * a0 - 2.0 * af) * t2) / (2.0 * t3 * t);
        let c5 = (12.0 * d - 6.0 * (vf + v0) * t + (af - a0) * t2) / (2.0 * t3 * t2);
        finite_coefficients(&[c3, c4, c5])?;
        Ok(Self::from_local_unchecked(
            t0,
            tf,
            &[q0, v0, 0.5 * a0, c3, c4, c5],
        ))
    }

    /// The quintic from `q0` at t0 to `qf` at tf with zero velocity and acceleration at both
    /// ends: [`quintic`](Self::quintic) between two [`Boundary::rest`]s.
    ///
    /// ```
    /// use knotpath_profiles::Polynomial;
    /// // Slides Example 352: from 10° to 45° in 1 s.
    /// let q = Polynomial::rest_to_rest_quintic(0.0, 1.0, 10.0, 45.0)?;
    /// assert_eq!(q.coefficients(), &[10.0, 0.0, 0.0, 350.0, -525.0, 210.0]);
    /// # Ok::<(), knotpath_profiles::ProfileError>(())
    /// ```
    ///
    /// # Errors
    /// As [`cubic`](Self::cubic).
    pub fn rest_to_rest_quintic(t0: f64, tf: f64, q0: f64, qf: f64) -> Result<Self, ProfileError> {
        Self::quintic(t0, tf, Boundary::rest(q0), Boundary::rest(qf))
    }

    /// The polynomial with the given **absolute-time** coefficients a_0..a_n on [t0, tf].
    ///
    /// # Errors
    /// [`ProfileError::EmptyInterval`], [`ProfileError::NonFinite`] for a coefficient, and
    /// [`ProfileError::ConditionCount`] for no coefficients or more than `MAX_DEGREE + 1`.
    pub fn from_coefficients(t0: f64, tf: f64, coefficients: &[f64]) -> Result<Self, ProfileError> {
        interval(t0, tf)?;
        check_len(coefficients.len(), 1)?;
        crate::error::all_finite("coefficient", coefficients)?;
        let mut local = [0.0; SLOTS];
        local[..coefficients.len()].copy_from_slice(coefficients);
        // a(t) = a(τ + t0): shift the variable by +t0.
        taylor_shift(&mut local[..coefficients.len()], t0);
        let mut p = Self::from_local_unchecked(t0, tf, &local[..coefficients.len()]);
        p.absolute[..coefficients.len()].copy_from_slice(coefficients);
        Ok(p)
    }

    /// The polynomial with coefficients `local` in τ = t − t0. The caller guarantees a valid
    /// interval, finite coefficients and `1 <= local.len() <= SLOTS`.
    #[inline(always)]
    pub(crate) fn from_local_unchecked(t0: f64, tf: f64, local: &[f64]) -> Self {
        let len = local.len();
        // Zero-padded: every row reads four consecutive coefficients. (Written element by
        // element rather than copied, which for the closed forms folds into register moves.)
        let mut padded = [0.0; SLOTS + 3];
        for (p, &c) in padded.iter_mut().zip(local) {
            *p = c;
        }
        let mut rows = [[0.0; 4]; SLOTS];
        for (m, (row, factors)) in rows.iter_mut().zip(&FALLING).enumerate().take(len) {
            *row = std::array::from_fn(|k| factors[k] * padded[m + k]);
        }
        let mut absolute = [0.0; SLOTS];
        absolute.copy_from_slice(&padded[..SLOTS]);
        // q(t) = c(t − t0): shift the variable by −t0.
        taylor_shift(&mut absolute[..len], -t0);
        Self {
            rows,
            absolute,
            t0,
            tf,
            len,
        }
    }

    /// a_0..a_n of q(t) = Σ a_k t^k in absolute time.
    ///
    /// For t0 far from 0 these suffer cancellation (they are what the slides print, not what
    /// evaluation uses); see [`local_coefficients`](Self::local_coefficients).
    pub fn coefficients(&self) -> &[f64] {
        &self.absolute[..self.len]
    }

    /// c_0..c_n of q = Σ c_k τ^k with τ = t − t0: c_k = q^(k)(t0) / k!.
    pub fn local_coefficients(&self) -> Vec<f64> {
        self.rows[..self.len].iter().map(|row| row[0]).collect()
    }

    /// The degree n (number of coefficients − 1; a leading coefficient may be zero).
    pub fn degree(&self) -> usize {
        self.len - 1
    }
}

/// Refuses coefficients that overflowed: a duration so short (or values so large) that powers
/// of T leave the range of f64.
fn finite_coefficients(c: &[f64]) -> Result<(), ProfileError> {
    crate::error::all_finite(
        "computed coefficient (duration too short for these values?)",
        c,
    )
}

/// Checks a coefficient or condition count against `min..=MAX_DEGREE + 1`.
pub(crate) fn check_len(given: usize, min: usize) -> Result<(), ProfileError> {
    if (min..=SLOTS).contains(&given) {
        Ok(())
    } else {
        Err(ProfileError::ConditionCount {
            given,
            min,
            max: SLOTS,
        })
    }
}

/// Rewrites the coefficients of p(x) in place into those of p(x + h) (repeated synthetic
/// division, n(n+1)/2 multiply-adds).
fn taylor_shift(c: &mut [f64], h: f64) {
    if h == 0.0 {
        return;
    }
    let n = c.len();
    for i in 0..n.saturating_sub(1) {
        for j in (i..n - 1).rev() {
            c[j] += h * c[j + 1];
        }
    }
}

/// Evaluates p(x) = Σ c_k x^k and its first three derivatives by Horner's rule.
///
/// Returns `[p, p', p'', p''']`. The coefficient slice may be empty (the zero polynomial).
/// Other crates evaluate their polynomial pieces with it, so there is one Horner over a
/// coefficient slice in the workspace. ([`Polynomial`] keeps its derivative coefficients
/// precomputed instead, which is faster still.)
///
/// ```
/// use knotpath_profiles::evaluate_power_series;
/// // p = 1 + 2x + 3x², at x = 2: p = 17, p' = 14, p'' = 6, p''' = 0.
/// assert_eq!(evaluate_power_series(&[1.0, 2.0, 3.0], 2.0), [17.0, 14.0, 6.0, 0.0]);
/// ```
#[inline]
pub fn evaluate_power_series(c: &[f64], x: f64) -> [f64; 4] {
    let Some((&last, rest)) = c.split_last() else {
        return [0.0; 4];
    };
    let (mut p, mut d1, mut d2, mut d3) = (last, 0.0, 0.0, 0.0);
    for &ck in rest.iter().rev() {
        d3 = d3 * x + d2;
        d2 = d2 * x + d1;
        d1 = d1 * x + p;
        p = p * x + ck;
    }
    [p, d1, 2.0 * d2, 6.0 * d3]
}

/// `FALLING[m][k]` = (m + k)! / m!: the factor of c_{m+k} in the k-th derivative's
/// coefficient of τ^m.
static FALLING: [[f64; 4]; SLOTS] = {
    let mut table = [[0.0; 4]; SLOTS];
    let mut m = 0;
    while m < SLOTS {
        let mut k = 0;
        while k < 4 {
            let mut product = 1u64;
            let mut i = 1;
            while i <= k {
                product *= (m + i) as u64;
                i += 1;
            }
            table[m][k] = product as f64;
            k += 1;
        }
        m += 1;
    }
    table
};

/// Σ_m lanes(rows[m]) x^m for every lane at once, by second-order Horner: pairs
/// rows[m] + rows[m+1] x (independent of each other), then Horner in x² over the pairs. This
/// halves the chain of dependent multiply-adds of plain Horner. `lanes` picks the columns: all
/// four for the full state, the first alone for the position, with the same rounding.
#[inline(always)]
fn second_order_horner<const L: usize>(
    rows: &[[f64; 4]],
    x: f64,
    lanes: impl Fn(&[f64; 4]) -> [f64; L],
) -> [f64; L] {
    let x2 = x * x;
    let pair = |lo: &[f64; 4], hi: &[f64; 4]| -> [f64; L] {
        let (lo, hi) = (lanes(lo), lanes(hi));
        std::array::from_fn(|k| lo[k] + hi[k] * x)
    };
    let (pairs, top) = rows.as_chunks::<2>();
    let mut pairs = pairs.iter().rev();
    let mut acc = match top.first() {
        Some(row) => lanes(row),
        None => match pairs.next() {
            Some([lo, hi]) => pair(lo, hi),
            None => [0.0; L],
        },
    };
    for [lo, hi] in pairs {
        let p = pair(lo, hi);
        acc = std::array::from_fn(|k| acc[k] * x2 + p[k]);
    }
    acc
}

impl Profile for Polynomial {
    crate::profile::stored_interval!();

    #[inline]
    fn state(&self, t: f64) -> State {
        let x = local_time(t, self.t0, self.tf);
        let [position, velocity, acceleration, jerk] =
            second_order_horner(&self.rows[..self.len], x, |row| *row);
        State {
            position,
            velocity,
            acceleration,
            jerk,
        }
    }

    #[inline]
    fn position(&self, t: f64) -> f64 {
        let x = local_time(t, self.t0, self.tf);
        second_order_horner(&self.rows[..self.len], x, |row| [row[0]])[0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_of_every_length_match_term_by_term_sums() {
        let c: Vec<f64> = (0..SLOTS)
            .map(|k| 0.5 + 0.25 * k as f64 * if k % 2 == 0 { 1.0 } else { -1.0 })
            .collect();
        let x = 0.73f64;
        for len in 0..=SLOTS {
            let got = evaluate_power_series(&c[..len], x);
            for (k, g) in got.iter().enumerate() {
                // Sum over m >= k of m!/(m-k)! c_m x^(m-k), term by term.
                let expected: f64 = (k..len)
                    .map(|m| {
                        let factor: f64 = (m + 1 - k..=m).map(|i| i as f64).product();
                        factor * c[m] * x.powi((m - k) as i32)
                    })
                    .sum();
                assert!(
                    (g - expected).abs() <= 1e-13 * expected.abs().max(1.0),
                    "len {len}, k {k}: {g} vs {expected}"
                );
            }
        }
    }

    #[test]
    fn row_evaluation_matches_horner_for_every_length() {
        let c: Vec<f64> = (0..SLOTS).map(|k| 1.0 / (k as f64 + 1.5) - 0.3).collect();
        for len in 1..=SLOTS {
            let p = Polynomial::from_local_unchecked(2.0, 3.0, &c[..len]);
            for t in [2.0, 2.37, 2.81, 3.0] {
                let s = p.state(t);
                let expected = evaluate_power_series(&c[..len], t - 2.0);
                let got = [s.position, s.velocity, s.acceleration, s.jerk];
                for (g, e) in got.iter().zip(expected) {
                    assert!(
                        (g - e).abs() <= 1e-14 * e.abs().max(1.0),
                        "len {len}: {g} vs {e}"
                    );
                }
                assert_eq!(p.position(t), s.position);
            }
        }
    }

    #[test]
    fn taylor_shift_round_trips() {
        let mut c = [1.0, -2.0, 0.5, 3.0];
        taylor_shift(&mut c, 2.5);
        taylor_shift(&mut c, -2.5);
        for (a, b) in c.iter().zip([1.0, -2.0, 0.5, 3.0]) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }

    #[test]
    fn taylor_shift_of_a_line() {
        // 1 + 2x at x + 3 is 7 + 2x.
        let mut c = [1.0, 2.0];
        taylor_shift(&mut c, 3.0);
        assert_eq!(c, [7.0, 2.0]);
    }
}
