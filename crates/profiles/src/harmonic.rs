//! The harmonic time law q(t) = a0 + a1 cos(a2 t) + a3 sin(a2 t) (slides section III).

use std::f64::consts::PI;

use crate::error::{endpoints, finite, interval};
use crate::profile::local_time;
use crate::{Profile, ProfileError, State};

/// A harmonic time law q(t) = a0 + a1 cos(a2 t) + a3 sin(a2 t) on [t0, tf].
///
/// Evaluation works in τ = t − t0 (q = a0 + b1 cos(a2 τ) + b3 sin(a2 τ)), so a late t0 costs
/// no accuracy.
///
/// # Example (slides Example 358: rest-to-rest, 10° to 45° in 1 s)
/// ```
/// use knotpath_profiles::{Harmonic, Profile};
/// let q = Harmonic::rest_to_rest(0.0, 1.0, 10.0, 45.0)?;
/// assert!((q.position(0.5) - 27.5).abs() < 1e-12);
/// assert!(q.velocity(0.0).abs() < 1e-12 && q.velocity(1.0).abs() < 1e-12);
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    t0: f64,
    tf: f64,
    /// [a0, a1, a2, a3] in absolute time.
    absolute: [f64; 4],
    /// Cosine and sine amplitudes in τ = t − t0.
    b1: f64,
    b3: f64,
}

impl Harmonic {
    /// The general form q(t) = a0 + a1 cos(a2 t) + a3 sin(a2 t) on [t0, tf], coefficients in
    /// absolute time as the slides write them.
    ///
    /// # Errors
    /// [`ProfileError::EmptyInterval`], [`ProfileError::NonFinite`].
    pub fn new(t0: f64, tf: f64, a0: f64, a1: f64, a2: f64, a3: f64) -> Result<Self, ProfileError> {
        interval(t0, tf)?;
        for (name, v) in [("a0", a0), ("a1", a1), ("a2", a2), ("a3", a3)] {
            finite(name, v)?;
        }
        // cos(a2 (τ + t0)) and sin(a2 (τ + t0)) expanded in τ.
        let (s, c) = (a2 * t0).sin_cos();
        Ok(Self {
            t0,
            tf,
            absolute: [a0, a1, a2, a3],
            b1: a1 * c + a3 * s,
            b3: -a1 * s + a3 * c,
        })
    }

    /// The rest-to-rest harmonic of Example 358:
    /// q(t) = ½ [qf + q0 − (qf − q0) cos(π (t − t0)/(tf − t0))],
    /// zero velocity at both ends, acceleration ±π²(qf − q0)/2T² there.
    ///
    /// # Errors
    /// [`ProfileError::EmptyInterval`], [`ProfileError::NonFinite`].
    pub fn rest_to_rest(t0: f64, tf: f64, q0: f64, qf: f64) -> Result<Self, ProfileError> {
        let t = endpoints(t0, tf, q0, qf)?;
        let w = PI / t;
        let b1 = -0.5 * (qf - q0);
        let (s, c) = (w * t0).sin_cos();
        Ok(Self {
            t0,
            tf,
            // b1 cos(w (t − t0)) = b1 cos(w t0) cos(w t) + b1 sin(w t0) sin(w t).
            absolute: [0.5 * (qf + q0), b1 * c, w, b1 * s],
            b1,
            b3: 0.0,
        })
    }

    /// [a0, a1, a2, a3] of q(t) = a0 + a1 cos(a2 t) + a3 sin(a2 t), absolute time.
    pub fn coefficients(&self) -> [f64; 4] {
        self.absolute
    }
}

impl Profile for Harmonic {
    crate::profile::stored_interval!();

    fn state(&self, t: f64) -> State {
        let [a0, _, w, _] = self.absolute;
        let (s, c) = (w * local_time(t, self.t0, self.tf)).sin_cos();
        let even = self.b1 * c + self.b3 * s;
        let odd = -self.b1 * s + self.b3 * c;
        State {
            position: a0 + even,
            velocity: w * odd,
            acceleration: -w * w * even,
            jerk: -w * w * w * odd,
        }
    }
}
