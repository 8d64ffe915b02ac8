//! The joint spline of the pipeline: which method joins a joint's knots, and the spline it
//! gives.

use knotpath_profiles::{Profile, State};
use knotpath_splines::{
    ChordDeviation, Continuity, Cursor, EndState, Peak, QuarticSpline, QuinticSpline, SplineError,
    Stability,
};

/// How each joint's knots are joined.
///
/// The default is the reference: measured on the shipped jobs and the test jobs of
/// docs/pipeline.md §4, it holds the tolerance with the fewest knots and follows the path's
/// own joint acceleration (ratio 1.00–1.15), where Procedure 1 ripples at the knot spacing
/// (1.8–2.5 times the path's peak acceleration) and Procedure 2 more, often past the arm's
/// limits.
///
/// With the `serde` feature: `"procedure1"`, `"procedure2"`, `"reference"` (the job file's
/// spelling).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "kebab-case")
)]
pub enum SplineChoice {
    /// The thesis's Procedure 1 (section 4.1.1): quartics by the local smoothness criterion,
    /// the last two pieces solved for the end state. The thesis's own choice.
    Procedure1,
    /// The thesis's Procedure 2 (section 4.1.2): the recursion over every piece, two pseudo
    /// knots in the last two intervals solved for the end state.
    Procedure2,
    /// The global reference: the clamped least-jerk quintic spline (C⁴, one banded solve). The
    /// default.
    #[default]
    Reference,
}

impl SplineChoice {
    /// Whether it is one of the thesis's quartic methods (a forward recursion, whose error
    /// growth depends on the ratios of neighbouring knot intervals).
    #[must_use]
    pub fn is_quartic(self) -> bool {
        matches!(self, Self::Procedure1 | Self::Procedure2)
    }

    /// The fewest knots the method needs.
    #[must_use]
    pub fn min_knots(self) -> usize {
        match self {
            Self::Procedure1 | Self::Procedure2 => knotpath_splines::QUARTIC_MIN_KNOTS,
            Self::Reference => knotpath_splines::QUINTIC_MIN_KNOTS,
        }
    }

    /// The spline through (`times`, `values`) from `start` to `end`.
    ///
    /// # Errors
    /// The splines crate's, for bad knots or end states.
    pub fn fit(
        self,
        times: &[f64],
        values: &[f64],
        start: EndState,
        end: EndState,
    ) -> Result<JointSpline, SplineError> {
        Ok(match self {
            Self::Procedure1 => {
                JointSpline::Quartic(QuarticSpline::procedure1(times, values, start, end)?)
            }
            Self::Procedure2 => {
                JointSpline::Quartic(QuarticSpline::procedure2(times, values, start, end)?)
            }
            Self::Reference => {
                JointSpline::Quintic(QuinticSpline::clamped(times, values, start, end)?)
            }
        })
    }
}

/// One joint's spline: a quartic (Procedures 1 and 2) or the quintic reference. A
/// [`Profile`], so it can be sampled, tracked by a motor or handed to any other stage.
#[derive(Debug, Clone, PartialEq)]
pub enum JointSpline {
    /// Procedure 1 or 2.
    Quartic(QuarticSpline),
    /// The least-jerk reference.
    Quintic(QuinticSpline),
}

impl JointSpline {
    /// The breakpoints (knots, and the pseudo knots of Procedure 2).
    #[must_use]
    pub fn times(&self) -> &[f64] {
        match self {
            Self::Quartic(q) => q.piecewise().times(),
            Self::Quintic(q) => q.piecewise().times(),
        }
    }

    /// Number of pieces.
    #[must_use]
    pub fn piece_count(&self) -> usize {
        self.times().len() - 1
    }

    /// Piece `i`'s coefficients in ascending powers of the local time s = t − tᵢ (5 for a
    /// quartic, 6 for the quintic); `None` past the last piece.
    #[must_use]
    pub fn coefficients(&self, i: usize) -> Option<&[f64]> {
        match self {
            Self::Quartic(q) => q.piecewise().coefficients().get(i).map(|c| &c[..]),
            Self::Quintic(q) => q.piecewise().coefficients().get(i).map(|c| &c[..]),
        }
    }

    /// A cursor for sampling at (mostly) increasing times without a search per sample.
    #[must_use]
    pub fn cursor(&self) -> JointCursor<'_> {
        match self {
            Self::Quartic(q) => JointCursor::Quartic(q.cursor()),
            Self::Quintic(q) => JointCursor::Quintic(q.cursor()),
        }
    }

    /// The exact peak of the `derivative`-th derivative (1 velocity, 2 acceleration).
    #[must_use]
    pub fn peak(&self, derivative: usize) -> Peak {
        match self {
            Self::Quartic(q) => q.piecewise().peak(derivative),
            Self::Quintic(q) => q.piecewise().peak(derivative),
        }
    }

    /// The smallest and largest value of the `derivative`-th derivative (0 the position).
    #[must_use]
    pub fn range(&self, derivative: usize) -> (Peak, Peak) {
        match self {
            Self::Quartic(q) => q.piecewise().range(derivative),
            Self::Quintic(q) => q.piecewise().range(derivative),
        }
    }

    /// The quartic recursion's error growth over its knots; `None` for the quintic reference
    /// (one global solve, no recursion).
    #[must_use]
    pub fn stability(&self) -> Option<Stability> {
        match self {
            Self::Quartic(q) => Some(q.stability()),
            Self::Quintic(_) => None,
        }
    }

    /// The largest jumps at the breakpoints.
    #[must_use]
    pub fn continuity(&self) -> Continuity {
        match self {
            Self::Quartic(q) => q.piecewise().continuity(),
            Self::Quintic(q) => q.piecewise().continuity(),
        }
    }

    /// The deviation ∫ (Q − L)² dt from the chords between the knots (the thesis's tracking
    /// error).
    #[must_use]
    pub fn chord_deviation(&self) -> ChordDeviation {
        match self {
            Self::Quartic(q) => q.chord_deviation(),
            Self::Quintic(q) => q.chord_deviation(),
        }
    }
}

/// Evaluates a [`JointSpline`] at a sequence of times, remembering the current piece (the
/// splines crate's [`Cursor`]): the same values as [`Profile::state`], without its binary
/// search for increasing times.
#[derive(Debug, Clone)]
pub enum JointCursor<'a> {
    /// Over a quartic spline.
    Quartic(Cursor<'a, 5>),
    /// Over the quintic reference.
    Quintic(Cursor<'a, 6>),
}

impl JointCursor<'_> {
    /// Position, velocity, acceleration and jerk at `t`.
    #[inline]
    pub fn state(&mut self, t: f64) -> State {
        match self {
            Self::Quartic(c) => c.state(t),
            Self::Quintic(c) => c.state(t),
        }
    }

    /// The position at `t`.
    #[inline]
    pub fn position(&mut self, t: f64) -> f64 {
        match self {
            Self::Quartic(c) => c.position(t),
            Self::Quintic(c) => c.position(t),
        }
    }
}

impl Profile for JointSpline {
    fn start_time(&self) -> f64 {
        self.times()[0]
    }

    fn end_time(&self) -> f64 {
        self.times()[self.times().len() - 1]
    }

    fn state(&self, t: f64) -> State {
        match self {
            Self::Quartic(q) => q.state(t),
            Self::Quintic(q) => q.state(t),
        }
    }

    fn sample_positions(&self, times: &[f64], out: &mut [f64]) {
        match self {
            Self::Quartic(q) => q.sample_positions(times, out),
            Self::Quintic(q) => q.sample_positions(times, out),
        }
    }

    fn sample_states(&self, times: &[f64], out: &mut [State]) {
        match self {
            Self::Quartic(q) => q.sample_states(times, out),
            Self::Quintic(q) => q.sample_states(times, out),
        }
    }
}
