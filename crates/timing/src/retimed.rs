//! [`Retimed`]: one joint of a path driven by a [`TimeLaw`], a [`Profile`] in time.

use std::sync::Arc;

use knotpath_profiles::{Profile, State};

use crate::law::TimeLaw;
use crate::path::time_at;

/// Joint profile Q on its own clock τ, driven through the path parameter by a time law:
/// q(t) = Q(τ(t)), τ(t) = τ₀ + L·s(t − τ₀), over [τ₀, τ₀ + duration].
///
/// By the chain rule, with ṡ, s̈, s⃛ the law's derivatives:
/// q̇ = L·Q̇·ṡ, q̈ = L²·Q̈·ṡ² + L·Q̇·s̈ and q⃛ = L³·Q⃛·ṡ³ + 3L²·Q̈·ṡ·s̈ + L·Q̇·s⃛. The geometry
/// is Q's: q(t) is exactly Q at the path's own time τ(t) ([`path_time`](Self::path_time)).
/// The law is shared (an [`Arc`]) by every joint of a path.
#[derive(Debug, Clone)]
pub struct Retimed<P> {
    profile: P,
    law: Arc<TimeLaw>,
    start: f64,
    span: f64,
}

impl<P: Profile> Retimed<P> {
    /// `profile` driven by `law` along the path span [`start`, `start + span`] of its own
    /// clock.
    pub(crate) fn new(profile: P, law: Arc<TimeLaw>, start: f64, span: f64) -> Self {
        Self {
            profile,
            law,
            start,
            span,
        }
    }

    /// The joint's own profile Q.
    #[must_use]
    pub fn profile(&self) -> &P {
        &self.profile
    }

    /// The time law it runs on.
    #[must_use]
    pub fn law(&self) -> &TimeLaw {
        &self.law
    }

    /// τ(t): the path's own time at which Q is evaluated at time `t`.
    #[must_use]
    pub fn path_time(&self, t: f64) -> f64 {
        path_time(&self.law, self.start, self.span, t)
    }
}

/// τ(t) = τ₀ + L·s(t − τ₀), exactly τ₀ + L at the end.
pub(crate) fn path_time(law: &TimeLaw, start: f64, span: f64, t: f64) -> f64 {
    time_at(start, span, law.state(t - start)[0])
}

impl<P: Profile> Profile for Retimed<P> {
    fn start_time(&self) -> f64 {
        self.start
    }

    fn end_time(&self) -> f64 {
        self.start + self.law.duration()
    }

    fn state(&self, t: f64) -> State {
        let [s, sd, sdd, sddd] = self.law.state(t - self.start);
        let q = self.profile.state(time_at(self.start, self.span, s));
        let l = self.span;
        let (v, a, j) = (q.velocity * l, q.acceleration * l * l, q.jerk * l * l * l);
        State {
            position: q.position,
            velocity: v * sd,
            acceleration: a * sd * sd + v * sdd,
            jerk: j * sd * sd * sd + 3.0 * a * sd * sdd + v * sddd,
        }
    }

    fn position(&self, t: f64) -> f64 {
        self.profile.position(self.path_time(t))
    }
}
