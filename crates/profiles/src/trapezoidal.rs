//! The trapezoidal velocity law: a linear segment with parabolic blends.

use crate::error::{endpoints, finite, positive};
use crate::profile::local_time;
use crate::{Profile, ProfileError, State};

/// Relative slack on the acceleration-feasibility test, for the rounding in
/// `Δ / (tb (T − tb))` when a limit is met exactly (for example at the time-optimal duration).
const FEASIBILITY_SLACK: f64 = 1e-12;

/// Velocity and acceleration bounds of one coordinate (magnitudes, both positive).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Largest |q'|.
    pub velocity: f64,
    /// Largest |q''|.
    pub acceleration: f64,
}

impl Limits {
    fn checked(self) -> Result<Self, ProfileError> {
        positive("velocity limit", self.velocity)?;
        positive("acceleration limit", self.acceleration)?;
        Ok(self)
    }
}

/// A trapezoidal velocity profile (linear segment with parabolic blends, LSPB) from q0 at t0
/// to qf at tf.
///
/// Constant acceleration `a` for the blend time `tb`, constant velocity `v = a tb`, then
/// constant deceleration for `tb`. When `tb` is half the duration the cruise vanishes and the
/// profile is triangular. The jerk is zero everywhere except at the four switching instants,
/// where it is a Dirac impulse; [`Profile::jerk`] reports 0.
///
/// # Example: the fastest move of 1 rad under 2 rad/s and 4 rad/s²
/// ```
/// use knotpath_profiles::{Limits, Profile, Trapezoidal};
/// let q = Trapezoidal::time_optimal(0.0, 0.0, 1.0, Limits { velocity: 2.0, acceleration: 4.0 })?;
/// // 1 rad is less than v²/a = 1 rad, so the limit velocity is just reached: triangular, 1 s.
/// assert!((q.duration() - 1.0).abs() < 1e-12);
/// assert!((q.velocity(0.5) - 2.0).abs() < 1e-12);
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trapezoidal {
    t0: f64,
    tf: f64,
    q0: f64,
    qf: f64,
    /// Blend time, 0 < tb <= T/2 (tb = T/2 also for a zero move).
    blend: f64,
    /// Signed acceleration of the first blend.
    accel: f64,
}

impl Trapezoidal {
    /// The profile with the given blend time: cruise velocity (qf − q0)/(T − tb), acceleration
    /// cruise/tb.
    ///
    /// # Errors
    /// [`ProfileError::EmptyInterval`], [`ProfileError::NonFinite`],
    /// [`ProfileError::NotPositive`] for `blend <= 0`, [`ProfileError::BlendTooLong`] for
    /// `blend > T/2`.
    pub fn with_blend(
        t0: f64,
        tf: f64,
        q0: f64,
        qf: f64,
        blend: f64,
    ) -> Result<Self, ProfileError> {
        let t = endpoints(t0, tf, q0, qf)?;
        positive("blend time", blend)?;
        if blend > 0.5 * t {
            return Err(ProfileError::BlendTooLong {
                blend,
                max: 0.5 * t,
            });
        }
        Ok(Self::from_blend_unchecked(t0, tf, q0, qf, blend))
    }

    /// The profile of the given duration within `limits` that accelerates least: the longest
    /// blend the velocity limit allows, tb = min(T/2, T − |Δ|/v_max).
    ///
    /// # Errors
    /// [`ProfileError::EmptyInterval`], [`ProfileError::NonFinite`],
    /// [`ProfileError::NotPositive`] for a limit, and [`ProfileError::LimitInfeasible`] naming
    /// the smallest feasible value: for velocity |Δ|/T (the limit must exceed it), for
    /// acceleration the acceleration the least-accelerating feasible profile needs.
    pub fn with_limits(
        t0: f64,
        tf: f64,
        q0: f64,
        qf: f64,
        limits: Limits,
    ) -> Result<Self, ProfileError> {
        let t = endpoints(t0, tf, q0, qf)?;
        let limits = limits.checked()?;
        let d = (qf - q0).abs();
        if d == 0.0 {
            return Ok(Self::from_blend_unchecked(t0, tf, q0, qf, 0.5 * t));
        }
        let v_min = d / t;
        if limits.velocity <= v_min {
            return Err(ProfileError::LimitInfeasible {
                name: "velocity",
                limit: limits.velocity,
                minimum: v_min,
            });
        }
        let blend = (0.5 * t).min(t - d / limits.velocity);
        let needed = d / (blend * (t - blend));
        if needed > limits.acceleration * (1.0 + FEASIBILITY_SLACK) {
            return Err(ProfileError::LimitInfeasible {
                name: "acceleration",
                limit: limits.acceleration,
                minimum: needed,
            });
        }
        Ok(Self::from_blend_unchecked(t0, tf, q0, qf, blend))
    }

    /// The shortest profile from q0 to qf within `limits`, starting at t0: trapezoidal with
    /// tb = v/a and T = |Δ|/v + v/a when |Δ| >= v²/a, triangular with tb = √(|Δ|/a) otherwise.
    /// A zero move gives a profile of zero duration.
    ///
    /// # Errors
    /// [`ProfileError::NonFinite`], [`ProfileError::NotPositive`] for a limit.
    pub fn time_optimal(t0: f64, q0: f64, qf: f64, limits: Limits) -> Result<Self, ProfileError> {
        finite("t0", t0)?;
        let (q0, qf) = (finite("q0", q0)?, finite("qf", qf)?);
        let Limits {
            velocity: v,
            acceleration: a,
        } = limits.checked()?;
        let d = (qf - q0).abs();
        let (blend, t) = if d >= v * v / a {
            (v / a, d / v + v / a)
        } else {
            let tb = (d / a).sqrt();
            (tb, 2.0 * tb)
        };
        finite("time-optimal duration", t)?;
        Ok(Self::from_blend_unchecked(t0, t0 + t, q0, qf, blend))
    }

    /// Builds the profile; the caller guarantees finite values and 0 <= blend <= T/2, with
    /// blend > 0 unless q0 = qf.
    fn from_blend_unchecked(t0: f64, tf: f64, q0: f64, qf: f64, blend: f64) -> Self {
        let d = qf - q0;
        let accel = if d == 0.0 {
            0.0
        } else {
            d / (blend * ((tf - t0) - blend))
        };
        Self {
            t0,
            tf,
            q0,
            qf,
            blend,
            accel,
        }
    }

    /// The blend (acceleration) time tb.
    pub fn blend_time(&self) -> f64 {
        self.blend
    }

    /// The signed cruise velocity a·tb.
    pub fn cruise_velocity(&self) -> f64 {
        self.accel * self.blend
    }

    /// The signed acceleration of the first blend.
    pub fn blend_acceleration(&self) -> f64 {
        self.accel
    }
}

impl Profile for Trapezoidal {
    crate::profile::stored_interval!();

    fn state(&self, t: f64) -> State {
        let tau = local_time(t, self.t0, self.tf);
        let (a, tb) = (self.accel, self.blend);
        let rest = (self.tf - self.t0) - tau;
        let (position, velocity, acceleration) = if tau < tb {
            (self.q0 + 0.5 * a * tau * tau, a * tau, a)
        } else if rest < tb {
            (self.qf - 0.5 * a * rest * rest, a * rest, -a)
        } else {
            (self.q0 + a * tb * (tau - 0.5 * tb), a * tb, 0.0)
        };
        State {
            position,
            velocity,
            acceleration,
            jerk: 0.0,
        }
    }
}
