//! The cycloid time law q(t) = a0 + a1 t − a2 sin(a3 t) (slides section III).

use std::f64::consts::TAU;

use crate::error::{endpoints, finite, interval};
use crate::profile::local_time;
use crate::{Profile, ProfileError, State};

/// A cycloid time law q(t) = a0 + a1 t − a2 sin(a3 t + a4) on [t0, tf].
///
/// The slides' form has no phase (a4 = 0); the phase is there so that the rest-to-rest cycloid
/// can start at any t0. Evaluation works in τ = t − t0.
///
/// # Example: rest-to-rest, 10° to 45° in 1 s
/// ```
/// use knotpath_profiles::{Cycloid, Profile};
/// let q = Cycloid::rest_to_rest(0.0, 1.0, 10.0, 45.0)?;
/// assert!((q.position(0.5) - 27.5).abs() < 1e-12);
/// // Velocity and acceleration both vanish at the ends.
/// assert!(q.velocity(1.0).abs() < 1e-12 && q.acceleration(1.0).abs() < 1e-9);
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cycloid {
    t0: f64,
    tf: f64,
    /// [a0, a1, a2, a3, a4] in absolute time.
    absolute: [f64; 5],
    /// q(t0) + a2 sin(phase): the constant term in τ.
    p0: f64,
    /// a3 t0 + a4: the sine's phase at τ = 0.
    phase: f64,
}

impl Cycloid {
    /// The slides' form q(t) = a0 + a1 t − a2 sin(a3 t) on [t0, tf].
    ///
    /// # Errors
    /// [`ProfileError::EmptyInterval`], [`ProfileError::NonFinite`].
    pub fn new(t0: f64, tf: f64, a0: f64, a1: f64, a2: f64, a3: f64) -> Result<Self, ProfileError> {
        interval(t0, tf)?;
        for (name, v) in [("a0", a0), ("a1", a1), ("a2", a2), ("a3", a3)] {
            finite(name, v)?;
        }
        Ok(Self {
            t0,
            tf,
            absolute: [a0, a1, a2, a3, 0.0],
            p0: a0 + a1 * t0,
            phase: a3 * t0,
        })
    }

    /// The rest-to-rest cycloid q = q0 + Δ [τ/T − sin(2π τ/T) / 2π], τ = t − t0, T = tf − t0,
    /// Δ = qf − q0: velocity and acceleration are zero at both ends.
    ///
    /// # Errors
    /// [`ProfileError::EmptyInterval`], [`ProfileError::NonFinite`].
    pub fn rest_to_rest(t0: f64, tf: f64, q0: f64, qf: f64) -> Result<Self, ProfileError> {
        let t = endpoints(t0, tf, q0, qf)?;
        let d = qf - q0;
        let (a1, a2, a3) = (d / t, d / TAU, TAU / t);
        Ok(Self {
            t0,
            tf,
            absolute: [q0 - a1 * t0, a1, a2, a3, -a3 * t0],
            p0: q0,
            phase: 0.0,
        })
    }

    /// [a0, a1, a2, a3, a4] of q(t) = a0 + a1 t − a2 sin(a3 t + a4), absolute time.
    pub fn coefficients(&self) -> [f64; 5] {
        self.absolute
    }
}

impl Profile for Cycloid {
    crate::profile::stored_interval!();

    fn state(&self, t: f64) -> State {
        let [_, a1, a2, w, _] = self.absolute;
        let tau = local_time(t, self.t0, self.tf);
        let (s, c) = (w * tau + self.phase).sin_cos();
        State {
            position: self.p0 + a1 * tau - a2 * s,
            velocity: a1 - a2 * w * c,
            acceleration: a2 * w * w * s,
            jerk: a2 * w * w * w * c,
        }
    }
}
