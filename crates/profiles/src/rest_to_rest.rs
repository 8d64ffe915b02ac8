//! [`RestToRest`]: the kinds of rest-to-rest law, and [`RestToRestLaw`], one of them as one
//! [`Profile`] type.

use crate::{Cycloid, Harmonic, Polynomial, Profile, ProfileError, State, Trapezoidal};

/// Which rest-to-rest law joins two positions: the laws of the slides' sections I to III that
/// start and end at rest.
///
/// ```
/// use knotpath_profiles::{Profile, RestToRest};
/// let law = RestToRest::Trapezoidal { blend_fraction: 0.25 }.law(0.0, 2.0, 0.0, 1.0)?;
/// // Blend 0.5 s of 2 s: cruise velocity 1 / (2 − 0.5).
/// assert!((law.velocity(1.0) - 1.0 / 1.5).abs() < 1e-15);
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RestToRest {
    /// The cubic with zero end velocities ([`Polynomial::rest_to_rest_cubic`]).
    Cubic,
    /// The quintic with zero end velocities and accelerations
    /// ([`Polynomial::rest_to_rest_quintic`]).
    Quintic,
    /// The harmonic law ([`Harmonic::rest_to_rest`]).
    Harmonic,
    /// The cycloidal law ([`Cycloid::rest_to_rest`]): zero end accelerations too.
    Cycloid,
    /// The trapezoidal velocity law ([`Trapezoidal::with_blend`]) whose blend is this fraction
    /// of the duration, in (0, 0.5]: one kind for segments of any length.
    Trapezoidal {
        /// Blend time / duration.
        blend_fraction: f64,
    },
}

impl RestToRest {
    /// The law of this kind from `q0` at `t0` to `qf` at `tf` ([`RestToRestLaw::new`]).
    ///
    /// # Errors
    /// As [`RestToRestLaw::new`].
    pub fn law(self, t0: f64, tf: f64, q0: f64, qf: f64) -> Result<RestToRestLaw, ProfileError> {
        RestToRestLaw::new(self, t0, tf, q0, qf)
    }
}

/// One rest-to-rest law of any [`RestToRest`] kind, as one [`Profile`] type: for a caller that
/// picks the kind at run time (a job file) and still wants a concrete type, e.g. the segments
/// of a [`Sequence`](crate::Sequence) through waypoints.
///
/// ```
/// use knotpath_profiles::{Profile, RestToRest, RestToRestLaw};
/// let law = RestToRestLaw::new(RestToRest::Quintic, 0.0, 1.0, 0.0, 1.0)?;
/// assert_eq!(law.position(0.5), 0.5);
/// assert_eq!(law.velocity(1.0), 0.0);
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
#[expect(
    clippy::large_enum_variant,
    reason = "held by value so that building a closed-form law stays allocation-free"
)]
pub enum RestToRestLaw {
    /// [`RestToRest::Cubic`] or [`RestToRest::Quintic`].
    Polynomial(Polynomial),
    /// [`RestToRest::Harmonic`].
    Harmonic(Harmonic),
    /// [`RestToRest::Cycloid`].
    Cycloid(Cycloid),
    /// [`RestToRest::Trapezoidal`].
    Trapezoidal(Trapezoidal),
}

impl RestToRestLaw {
    /// The law `kind` from `q0` at `t0` to `qf` at `tf`, at rest at both ends (a quintic and a
    /// cycloid also with zero accelerations). A trapezoidal law's blend is its
    /// `blend_fraction` × (tf − t0).
    ///
    /// # Errors
    /// The law's own: [`ProfileError::EmptyInterval`] for `tf <= t0`,
    /// [`ProfileError::NonFinite`] for a NaN or infinite number; for the trapezoidal law
    /// [`ProfileError::NotPositive`] or [`ProfileError::BlendTooLong`] for a blend fraction
    /// that is not in (0, 0.5].
    pub fn new(kind: RestToRest, t0: f64, tf: f64, q0: f64, qf: f64) -> Result<Self, ProfileError> {
        Ok(match kind {
            RestToRest::Cubic => Self::Polynomial(Polynomial::rest_to_rest_cubic(t0, tf, q0, qf)?),
            RestToRest::Quintic => {
                Self::Polynomial(Polynomial::rest_to_rest_quintic(t0, tf, q0, qf)?)
            }
            RestToRest::Harmonic => Self::Harmonic(Harmonic::rest_to_rest(t0, tf, q0, qf)?),
            RestToRest::Cycloid => Self::Cycloid(Cycloid::rest_to_rest(t0, tf, q0, qf)?),
            RestToRest::Trapezoidal { blend_fraction } => Self::Trapezoidal(
                Trapezoidal::with_blend(t0, tf, q0, qf, blend_fraction * (tf - t0))?,
            ),
        })
    }

    fn profile(&self) -> &dyn Profile {
        match self {
            Self::Polynomial(p) => p,
            Self::Harmonic(p) => p,
            Self::Cycloid(p) => p,
            Self::Trapezoidal(p) => p,
        }
    }
}

impl Profile for RestToRestLaw {
    fn start_time(&self) -> f64 {
        self.profile().start_time()
    }

    fn end_time(&self) -> f64 {
        self.profile().end_time()
    }

    fn state(&self, t: f64) -> State {
        self.profile().state(t)
    }

    fn position(&self, t: f64) -> f64 {
        self.profile().position(t)
    }
}
