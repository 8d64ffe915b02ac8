//! Exact peaks and jumps of a [`PiecewisePolynomial`]: the largest |q⁽ᵈ⁾| over the whole
//! spline, found from the roots of the next derivative on each piece, and the largest jump of
//! each derivative at the breakpoints (how continuous the spline really is, rounding
//! included).
//!
//! The roots of the next derivative on each piece come from closed forms up to degree 4
//! (every spline of the crate), polished by Newton's method, and from bisection between
//! critical points beyond (the `roots` module). No allocation: a piece has degree below
//! [`MAX_COEFFICIENTS`].

use crate::PiecewisePolynomial;
use crate::roots::{Roots, falling, horner, roots_in};

/// The most coefficients a piece may have for [`PiecewisePolynomial::peak`] (degree 7); the
/// crate's splines have 4 (cubic), 5 (quartic) and 6 (quintic).
pub const MAX_COEFFICIENTS: usize = 8;

/// The value of largest magnitude of a quantity over a spline, and where it occurs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Peak {
    /// The value, with its sign (its magnitude is the peak); NaN if any piece gave NaN.
    pub value: f64,
    /// The time it occurs, s (the first such time).
    pub time: f64,
}

impl Peak {
    /// Takes `value` at `time` if its magnitude is larger, or if it is the first NaN.
    fn offer(&mut self, value: f64, time: f64) {
        let larger = value.abs() > self.value.abs();
        if larger || (value.is_nan() && !self.value.is_nan()) {
            *self = Self { value, time };
        }
    }
}

/// The largest jump of each derivative at the interior breakpoints of a spline: the right
/// limit minus the left limit, of largest magnitude, and where. A spline that is C² has zero
/// position, velocity and acceleration jumps up to rounding; its jerk jumps.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Continuity {
    /// Jump of q, rad (or the spline's unit).
    pub position: Peak,
    /// Jump of q′, per s.
    pub velocity: Peak,
    /// Jump of q″, per s².
    pub acceleration: Peak,
    /// Jump of q‴, per s³.
    pub jerk: Peak,
}

impl<const K: usize> PiecewisePolynomial<K> {
    /// The largest |q⁽ᵈ⁾(t)| over [t₀, tₙ] for `derivative` d (0 position, 1 velocity,
    /// 2 acceleration, …), exact up to rounding: on each piece the candidates are its ends and
    /// the roots of q⁽ᵈ⁺¹⁾ inside it. A derivative at or above the degree gives a constant
    /// or zero.
    ///
    /// ```
    /// use knotpath_splines::{EndState, QuinticSpline};
    /// // One rest-to-rest quintic from 0 to 1 in 1 s: peak velocity 15/8 at t = 1/2.
    /// let q = QuinticSpline::clamped(&[0.0, 1.0], &[0.0, 1.0], EndState::REST, EndState::REST)?;
    /// let peak = q.piecewise().peak(1);
    /// assert!((peak.value - 15.0 / 8.0).abs() < 1e-14 && (peak.time - 0.5).abs() < 1e-12);
    /// # Ok::<(), knotpath_splines::SplineError>(())
    /// ```
    #[must_use]
    pub fn peak(&self, derivative: usize) -> Peak {
        self.peak_by(derivative, roots_in)
    }

    /// [`peak`](Self::peak) with the roots of each piece from `roots`.
    fn peak_by(&self, derivative: usize, roots: impl Fn(&[f64], f64, &mut Roots) -> usize) -> Peak {
        let mut peak = Peak {
            value: 0.0,
            time: self.times()[0],
        };
        self.candidates(derivative, roots, |value, time| peak.offer(value, time));
        peak
    }

    /// The smallest and the largest value of q⁽ᵈ⁾ over [t₀, tₙ] for `derivative` d (0 for the
    /// position range), exact up to rounding, from the same candidates as
    /// [`peak`](Self::peak); NaN sticks in both.
    ///
    /// ```
    /// use knotpath_splines::{EndState, QuinticSpline};
    /// // Rest to rest from 1 to 3: the position ranges over [1, 3].
    /// let q = QuinticSpline::clamped(&[0.0, 1.0], &[1.0, 3.0], EndState::REST, EndState::REST)?;
    /// let (low, high) = q.piecewise().range(0);
    /// assert!((low.value - 1.0).abs() < 1e-15 && (high.value - 3.0).abs() < 1e-14);
    /// # Ok::<(), knotpath_splines::SplineError>(())
    /// ```
    #[must_use]
    pub fn range(&self, derivative: usize) -> (Peak, Peak) {
        self.range_by(derivative, roots_in)
    }

    /// [`range`](Self::range) with the roots of each piece from `roots`.
    fn range_by(
        &self,
        derivative: usize,
        roots: impl Fn(&[f64], f64, &mut Roots) -> usize,
    ) -> (Peak, Peak) {
        let start = Peak {
            value: f64::NAN,
            time: self.times()[0],
        };
        let (mut low, mut high) = (start, start);
        let mut seen_nan = false;
        self.candidates(derivative, roots, |value, time| {
            if value.is_nan() {
                if !seen_nan {
                    seen_nan = true;
                    low = Peak { value, time };
                    high = low;
                }
                return;
            }
            if seen_nan {
                return;
            }
            if low.value.is_nan() || value < low.value {
                low = Peak { value, time };
            }
            if high.value.is_nan() || value > high.value {
                high = Peak { value, time };
            }
        });
        (low, high)
    }

    /// Every candidate for an extremum of q⁽ᵈ⁾: on each piece its ends and the roots of
    /// q⁽ᵈ⁺¹⁾ inside it, as (value, time).
    fn candidates(
        &self,
        derivative: usize,
        roots_of: impl Fn(&[f64], f64, &mut Roots) -> usize,
        visit: impl FnMut(f64, f64),
    ) {
        const { assert!(K <= MAX_COEFFICIENTS, "pieces of degree 7 at most") };
        // One loop per length of q⁽ᵈ⁾, so that the work on each piece unrolls.
        match K.saturating_sub(derivative) {
            0 => self.candidates_of::<0>(derivative, roots_of, visit),
            1 => self.candidates_of::<1>(derivative, roots_of, visit),
            2 => self.candidates_of::<2>(derivative, roots_of, visit),
            3 => self.candidates_of::<3>(derivative, roots_of, visit),
            4 => self.candidates_of::<4>(derivative, roots_of, visit),
            5 => self.candidates_of::<5>(derivative, roots_of, visit),
            6 => self.candidates_of::<6>(derivative, roots_of, visit),
            7 => self.candidates_of::<7>(derivative, roots_of, visit),
            _ => self.candidates_of::<MAX_COEFFICIENTS>(derivative, roots_of, visit),
        }
    }

    /// [`candidates`](Self::candidates) where q⁽ᵈ⁾ has `M` = K − d coefficients.
    fn candidates_of<const M: usize>(
        &self,
        derivative: usize,
        roots_of: impl Fn(&[f64], f64, &mut Roots) -> usize,
        mut visit: impl FnMut(f64, f64),
    ) {
        let factors = falling(derivative);
        for (c, t) in self.coefficients().iter().zip(self.times().windows(2)) {
            let (t0, h) = (t[0], t[1] - t[0]);
            // q⁽ᵈ⁾ and q⁽ᵈ⁺¹⁾ of the piece, ascending.
            let mut p = [0.0; M];
            if let Some(tail) = c.get(derivative..).and_then(|x| x.first_chunk::<M>()) {
                for ((pk, ck), factor) in p.iter_mut().zip(tail).zip(factors) {
                    *pk = ck * factor;
                }
            }
            let mut dp = [0.0; M];
            for (k, &pk) in p.iter().enumerate().skip(1) {
                dp[k - 1] = pk * k as f64;
            }
            visit(horner(&p, 0.0), t0);
            let mut roots = [0.0; MAX_COEFFICIENTS];
            let nr = roots_of(&dp[..M.saturating_sub(1)], h, &mut roots);
            for &s in &roots[..nr] {
                visit(horner(&p, s), t0 + s);
            }
            visit(horner(&p, h), t0 + h);
        }
    }

    /// The largest jumps of q, q′, q″ and q‴ at the interior breakpoints (all zero, at a NaN
    /// time, for one piece).
    #[must_use]
    pub fn continuity(&self) -> Continuity {
        // Zero jumps are reported at the first interior breakpoint (NaN time for one piece).
        let first = Peak {
            value: 0.0,
            time: self
                .times()
                .get(1)
                .filter(|_| self.piece_count() > 1)
                .copied()
                .unwrap_or(f64::NAN),
        };
        let mut jumps = [first; 4];
        for i in 1..self.piece_count() {
            let t = self.times()[i];
            let h = t - self.times()[i - 1];
            let left = knotpath_profiles::evaluate_power_series(&self.coefficients()[i - 1], h);
            let right = knotpath_profiles::evaluate_power_series(&self.coefficients()[i], 0.0);
            for (jump, (l, r)) in jumps.iter_mut().zip(left.iter().zip(&right)) {
                jump.offer(r - l, t);
            }
        }
        let [position, velocity, acceleration, jerk] = jumps;
        Continuity {
            position,
            velocity,
            acceleration,
            jerk,
        }
    }
}

#[cfg(test)]
mod reference;
