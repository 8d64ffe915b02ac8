//! A time law normalised to the fraction of a path travelled, shared by the paths that take
//! any [`Profile`] as their time law.

use knotpath_profiles::Profile;

use crate::error::{CartesianError, finite, interval};

/// λ(t) = (s(t) − s(t0)) / (s(tf) − s(t0)) of a profile s: 0 at its start, 1 at its end, with
/// the same shape (a rest-to-rest law gives a rest-to-rest fraction).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Fraction<L> {
    law: L,
    start: f64,
    inverse_span: f64,
}

/// λ, dλ/dt and d²λ/dt² at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FractionState {
    pub(crate) value: f64,
    pub(crate) rate: f64,
    pub(crate) acceleration: f64,
}

impl<L: Profile> Fraction<L> {
    /// Checks the law: a finite interval of positive length, finite positions at its ends
    /// and a net motion.
    pub(crate) fn new(law: L) -> Result<Self, CartesianError> {
        interval("time law", law.start_time(), law.end_time())?;
        let start = finite("time law start position", law.position(law.start_time()))?;
        let end = finite("time law end position", law.position(law.end_time()))?;
        if end == start {
            return Err(CartesianError::StationaryLaw { value: start });
        }
        Ok(Self {
            law,
            start,
            inverse_span: 1.0 / (end - start),
        })
    }

    /// The law itself.
    pub(crate) fn law(&self) -> &L {
        &self.law
    }

    /// λ and its derivatives at `t` (held outside the law's interval, as the law holds).
    #[inline]
    pub(crate) fn at(&self, t: f64) -> FractionState {
        let s = self.law.state(t);
        FractionState {
            value: (s.position - self.start) * self.inverse_span,
            rate: s.velocity * self.inverse_span,
            acceleration: s.acceleration * self.inverse_span,
        }
    }
}
