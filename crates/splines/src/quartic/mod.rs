//! [`QuarticSpline`]: piecewise quartics through knot points with the local smoothness
//! criterion, after the thesis's section 3.5 (Chang, Lee and Liu's recursion and pseudo-knot
//! end treatment) and its Procedures 1 and 2 (section 4.1).

mod procedures;
mod pseudo_knot;
mod smoothness;

pub use procedures::QUARTIC_MIN_KNOTS;

use crate::chord_deviation::{ChordDeviation, chord_deviation};
use crate::piecewise::{PiecewisePolynomial, piecewise_spline};
use crate::stability::Stability;

/// How a [`QuarticSpline`] was built.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum QuarticMethod {
    /// Procedure 1 (thesis 4.1.1): recursion to knot n − 2, the last two pieces' quartic
    /// coefficients solved for the end velocity and acceleration.
    Procedure1,
    /// Procedure 2 (thesis 4.1.2): recursion to the end through two pseudo knots in the last
    /// two intervals, whose values are solved for the end velocity and acceleration.
    Procedure2,
    /// Chang, Lee and Liu's method (thesis 3.5): a pseudo knot in the first and in the last
    /// interval, each chosen to minimize the tracking error, the recursion in between.
    Chang,
}

/// A knot the method added: not one of the user's, but a breakpoint of the spline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PseudoKnot {
    /// Its time (the middle of a knot interval).
    pub time: f64,
    /// The spline's value there.
    pub value: f64,
}

/// One piece Q(t) = a s⁴ + b s³ + c s² + d s + e, s = t − `start`, in the thesis's naming.
///
/// Note that c is half the acceleration at `start` and d the velocity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuarticSegment {
    /// Start time tᵢ of the piece.
    pub start: f64,
    /// End time tᵢ₊₁.
    pub end: f64,
    /// s⁴ coefficient.
    pub a: f64,
    /// s³ coefficient.
    pub b: f64,
    /// s² coefficient (half the acceleration at `start`).
    pub c: f64,
    /// s coefficient (the velocity at `start`).
    pub d: f64,
    /// Constant (the position at `start`).
    pub e: f64,
}

/// A position-, velocity- and acceleration-continuous piecewise quartic through knot points.
///
/// Built by [`procedure1`](Self::procedure1), [`procedure2`](Self::procedure2) or
/// [`chang`](Self::chang). The result carries its [`Stability`] report (does the knot
/// sequence let the forward recursion amplify an error's effect on the position, or the
/// velocity error itself?) and its [`ChordDeviation`] from the
/// chords between the knots. It implements [`Profile`](knotpath_profiles::Profile); for monotone sampling use
/// [`cursor`](Self::cursor).
///
/// ```
/// use knotpath_splines::{EndState, QuarticSpline};
/// use knotpath_profiles::Profile;
///
/// let times = [0.0, 0.5, 1.0, 1.5, 2.0];
/// let values = [0.0, 0.2, 0.7, 0.9, 1.0];
/// let end = EndState { velocity: 0.1, acceleration: 0.0 };
/// let q = QuarticSpline::procedure1(&times, &values, EndState::REST, end)?;
/// assert!((q.position(1.0) - 0.7).abs() < 1e-12);
/// assert!((q.velocity(2.0) - 0.1).abs() < 1e-12);
/// assert!(!q.stability().flagged()); // no interval more than 1.56 times the one before
/// # Ok::<(), knotpath_splines::SplineError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct QuarticSpline {
    piecewise: PiecewisePolynomial<5>,
    method: QuarticMethod,
    knot_times: Vec<f64>,
    knot_values: Vec<f64>,
    pseudo_knots: Vec<PseudoKnot>,
    stability: Stability,
}

piecewise_spline!(QuarticSpline, 5, "breakpoints include the pseudo knots");

impl QuarticSpline {
    /// Assembles the result from the method's breakpoints and pieces; `steps` are the pieces
    /// built by the forward recursion (for the stability report).
    fn assemble(
        method: QuarticMethod,
        times: &[f64],
        values: &[f64],
        breaks: Vec<f64>,
        pieces: Vec<[f64; 5]>,
        pseudo_knots: Vec<PseudoKnot>,
        steps: std::ops::Range<usize>,
    ) -> Self {
        let stability = Stability::of_steps(&breaks, steps);
        let piecewise = PiecewisePolynomial::from_parts(breaks, pieces);
        Self {
            piecewise,
            method,
            knot_times: times.to_vec(),
            knot_values: values.to_vec(),
            pseudo_knots,
            stability,
        }
    }

    /// The method that built the spline.
    #[must_use]
    pub fn method(&self) -> QuarticMethod {
        self.method
    }

    /// The user's knot times.
    #[must_use]
    pub fn knot_times(&self) -> &[f64] {
        &self.knot_times
    }

    /// The user's knot values (every one interpolated).
    #[must_use]
    pub fn knot_values(&self) -> &[f64] {
        &self.knot_values
    }

    /// The pseudo knots the method added (none for Procedure 1, two for Procedure 2 and
    /// Chang's method), in time order.
    #[must_use]
    pub fn pseudo_knots(&self) -> &[PseudoKnot] {
        &self.pseudo_knots
    }

    /// Error growth along the forward recursion for this knot sequence, in the position
    /// sense (the flag) and in the velocity sense.
    #[must_use]
    pub fn stability(&self) -> Stability {
        self.stability
    }

    /// The deviation ∫ (Q − L)² from the chords between the user's knots (the thesis's
    /// tracking error, section 3.5), integrated exactly. Computed on each call (O(n), one allocation), so that building a
    /// spline does not pay for it.
    #[must_use]
    pub fn chord_deviation(&self) -> ChordDeviation {
        chord_deviation(&self.piecewise, &self.knot_times, &self.knot_values)
    }

    /// The pieces in the thesis's a … e naming.
    pub fn segments(&self) -> impl ExactSizeIterator<Item = QuarticSegment> + '_ {
        let t = self.piecewise.times();
        self.piecewise
            .coefficients()
            .iter()
            .enumerate()
            .map(move |(i, &[e, d, c, b, a])| QuarticSegment {
                start: t[i],
                end: t[i + 1],
                a,
                b,
                c,
                d,
                e,
            })
    }
}
