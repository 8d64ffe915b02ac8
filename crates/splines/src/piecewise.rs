//! [`PiecewisePolynomial`]: the representation every spline of the crate evaluates through,
//! and its monotone-sampling [`Cursor`].

use knotpath_profiles::{Profile, State, evaluate_power_series};

/// A function of time made of polynomial pieces of degree < `K`, one per interval
/// [tᵢ, tᵢ₊₁] of a strictly increasing time sequence.
///
/// Piece i is p_i(s) = Σₖ cᵢₖ sᵏ in the local time s = t − tᵢ (coefficients in ascending
/// powers), so the numbers stay small however late the spline starts. It implements
/// [`Profile`]: outside [t₀, tₙ] it holds the end state. [`Profile::state`] finds the piece by
/// binary search (for random times); a [`Cursor`] walks the pieces for monotone sampling. No
/// evaluation allocates.
#[derive(Debug, Clone, PartialEq)]
pub struct PiecewisePolynomial<const K: usize> {
    times: Vec<f64>,
    coefficients: Vec<[f64; K]>,
}

impl<const K: usize> PiecewisePolynomial<K> {
    /// From the breakpoints and one coefficient row per piece. The builders of the crate
    /// guarantee `times` strictly increasing and `times.len() == coefficients.len() + 1 >= 2`.
    pub(crate) fn from_parts(times: Vec<f64>, coefficients: Vec<[f64; K]>) -> Self {
        debug_assert!(times.len() == coefficients.len() + 1 && times.len() >= 2);
        Self {
            times,
            coefficients,
        }
    }

    /// The breakpoints t₀ < t₁ < … < tₙ (pseudo knots included, where a method adds them).
    #[must_use]
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The coefficient rows, one per piece, in ascending powers of s = t − tᵢ.
    #[must_use]
    pub fn coefficients(&self) -> &[[f64; K]] {
        &self.coefficients
    }

    /// Number of pieces n.
    #[must_use]
    pub fn piece_count(&self) -> usize {
        self.coefficients.len()
    }

    /// Index of the piece that holds `t`: the last i with tᵢ <= t, clamped to the first and
    /// last piece outside [t₀, tₙ] (a NaN `t` gives 0). Binary search.
    #[must_use]
    pub fn piece_index(&self, t: f64) -> usize {
        let n = self.coefficients.len();
        self.times[1..n].partition_point(|&x| x <= t)
    }

    /// Position, velocity, acceleration and jerk of piece `i` at `t` (with `t` clamped to
    /// [t₀, tₙ]), without searching. `i` must be a piece index.
    #[inline]
    fn state_of_piece(&self, i: usize, t: f64) -> State {
        let t = t.clamp(self.times[0], self.times[self.times.len() - 1]);
        let [position, velocity, acceleration, jerk] =
            evaluate_power_series(&self.coefficients[i], t - self.times[i]);
        State {
            position,
            velocity,
            acceleration,
            jerk,
        }
    }

    /// A cursor at the first piece, for sampling at (mostly) increasing times.
    #[must_use]
    pub fn cursor(&self) -> Cursor<'_, K> {
        Cursor {
            spline: self,
            index: 0,
        }
    }
}

impl<const K: usize> Profile for PiecewisePolynomial<K> {
    fn start_time(&self) -> f64 {
        self.times[0]
    }

    fn end_time(&self) -> f64 {
        self.times[self.times.len() - 1]
    }

    #[inline]
    fn state(&self, t: f64) -> State {
        self.state_of_piece(self.piece_index(t), t)
    }

    /// Walks the pieces with a [`Cursor`] that starts at the first time's piece: one search
    /// per call, none per sample for increasing times.
    fn sample_positions(&self, times: &[f64], out: &mut [f64]) {
        let mut cursor = Cursor {
            spline: self,
            index: times.first().map_or(0, |&t| self.piece_index(t)),
        };
        for (slot, &t) in out.iter_mut().zip(times) {
            *slot = cursor.position(t);
        }
    }

    /// As [`sample_positions`](Self::sample_positions), for the whole state: the times that
    /// stay in one piece are evaluated two by two (independent Horner chains the vector unit
    /// takes together), each exactly as [`Profile::state`] does.
    fn sample_states(&self, times: &[f64], out: &mut [State]) {
        let n = times.len().min(out.len());
        let (times, out) = (&times[..n], &mut out[..n]);
        let mut cursor = Cursor {
            spline: self,
            index: times.first().map_or(0, |&t| self.piece_index(t)),
        };
        let last = self.coefficients.len() - 1;
        let mut k = 0;
        while k < n {
            let i = cursor.seek(times[k]);
            // The run of times the cursor would keep in piece i.
            let stays = |&t: &f64| !(t < self.times[i] || (i < last && t >= self.times[i + 1]));
            let run = 1 + times[k + 1..].iter().take_while(|t| stays(t)).count();
            let state = |t: f64| self.state_of_piece(i, t);
            let (pairs, rest) = times[k..k + run].as_chunks::<2>();
            let (slots, rest_slots) = out[k..k + run].as_chunks_mut::<2>();
            for (t, slot) in pairs.iter().zip(slots) {
                *slot = [state(t[0]), state(t[1])];
            }
            for (&t, slot) in rest.iter().zip(rest_slots) {
                *slot = state(t);
            }
            k += run;
        }
    }
}

/// Evaluates a [`PiecewisePolynomial`] at a sequence of times, remembering the current piece.
///
/// For increasing times (a control loop's samples) each call checks the current piece and
/// steps forward only when `t` has passed its end, so sampling costs no search. A time before
/// the current piece falls back to binary search; any order of times gives the right answer.
///
/// ```
/// use knotpath_splines::{EndState, QuarticSpline};
/// use knotpath_profiles::Profile;
/// let spline = QuarticSpline::procedure1(
///     &[0.0, 1.0, 2.0, 3.0], &[0.0, 1.0, 0.5, 2.0], EndState::REST, EndState::REST)?;
/// let mut cursor = spline.cursor();
/// for k in 0..=300 {
///     let t = k as f64 * 0.01;
///     assert_eq!(cursor.state(t), spline.state(t));
/// }
/// # Ok::<(), knotpath_splines::SplineError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Cursor<'a, const K: usize> {
    spline: &'a PiecewisePolynomial<K>,
    index: usize,
}

impl<const K: usize> Cursor<'_, K> {
    /// Position, velocity, acceleration and jerk at `t` (the end state outside [t₀, tₙ]).
    #[inline]
    pub fn state(&mut self, t: f64) -> State {
        let i = self.seek(t);
        self.spline.state_of_piece(i, t)
    }

    /// q(t), by Horner's rule on the position alone.
    #[inline]
    pub fn position(&mut self, t: f64) -> f64 {
        let i = self.seek(t);
        let times = &self.spline.times;
        let s = t.clamp(times[0], times[times.len() - 1]) - times[i];
        self.spline.coefficients[i]
            .iter()
            .rev()
            .fold(0.0, |acc, &c| acc * s + c)
    }

    /// Moves to the piece that holds `t` and returns its index.
    #[inline]
    fn seek(&mut self, t: f64) -> usize {
        let times = &self.spline.times;
        let last = self.spline.coefficients.len() - 1;
        let mut i = self.index;
        if t < times[i] {
            i = self.spline.piece_index(t);
        } else {
            while i < last && t >= times[i + 1] {
                i += 1;
            }
        }
        self.index = i;
        i
    }

    /// The index of the piece the last call evaluated.
    #[must_use]
    pub fn piece(&self) -> usize {
        self.index
    }
}

/// Gives a spline type that holds a `piecewise: PiecewisePolynomial<K>` field its
/// `piecewise()` and `cursor()` accessors and a [`Profile`] implementation delegating to it.
macro_rules! piecewise_spline {
    ($spline:ty, $k:literal, $pieces:literal) => {
        impl $spline {
            #[doc = concat!("The underlying pieces (", $pieces, ").")]
            #[must_use]
            pub fn piecewise(&self) -> &$crate::PiecewisePolynomial<$k> {
                &self.piecewise
            }

            /// A cursor for sampling at increasing times without search.
            #[must_use]
            pub fn cursor(&self) -> $crate::Cursor<'_, $k> {
                self.piecewise.cursor()
            }
        }

        impl knotpath_profiles::Profile for $spline {
            fn start_time(&self) -> f64 {
                self.piecewise.start_time()
            }
            fn end_time(&self) -> f64 {
                self.piecewise.end_time()
            }
            fn state(&self, t: f64) -> knotpath_profiles::State {
                self.piecewise.state(t)
            }
            fn sample_positions(&self, times: &[f64], out: &mut [f64]) {
                self.piecewise.sample_positions(times, out);
            }
            fn sample_states(&self, times: &[f64], out: &mut [knotpath_profiles::State]) {
                self.piecewise.sample_states(times, out);
            }
        }
    };
}
pub(crate) use piecewise_spline;

#[cfg(test)]
mod tests {
    use knotpath_profiles::{Profile, State};

    use crate::{EndState, QuinticSpline};

    #[test]
    fn sampled_states_are_the_searched_ones_bit_for_bit() {
        let knots = [0.0, 0.3, 0.5, 1.2, 2.0];
        let q = QuinticSpline::clamped(
            &knots,
            &[0.0, 1.0, -0.5, 0.25, 2.0],
            EndState::new(0.5, -1.0),
            EndState::REST,
        )
        .unwrap_or_else(|e| panic!("{e}"));
        // Increasing times across every piece and its ends, then some back and forth.
        let times: Vec<f64> = (0..=230)
            .map(|k| -0.1 + 0.01 * f64::from(k))
            .chain(knots)
            .chain([1.9, 0.1, 0.31, f64::NAN, 0.29, 2.5, -1.0])
            .collect();
        let mut sampled = vec![State::default(); times.len()];
        q.sample_states(&times, &mut sampled);
        for (&t, s) in times.iter().zip(&sampled) {
            let want = q.state(t);
            let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
            assert!(
                same(s.position, want.position)
                    && same(s.velocity, want.velocity)
                    && same(s.acceleration, want.acceleration)
                    && same(s.jerk, want.jerk),
                "t = {t}: {s:?} against {want:?}"
            );
        }
    }
}
