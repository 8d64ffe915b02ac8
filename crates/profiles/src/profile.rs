//! The [`Profile`] trait every time law implements, and the [`State`] it returns.

/// Position and its first three time derivatives of one coordinate at one instant.
///
/// Units follow the coordinate: for a joint angle, rad, rad/s, rad/s², rad/s³.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct State {
    /// q(t).
    pub position: f64,
    /// dq/dt.
    pub velocity: f64,
    /// d²q/dt².
    pub acceleration: f64,
    /// d³q/dt³.
    pub jerk: f64,
}

/// A time law q(t) of one coordinate between a start time t0 and an end time tf.
///
/// # Outside [t0, tf]
/// A profile **holds its end state**: for t < t0 it returns exactly the state at t0, for t > tf
/// exactly the state at tf (position, velocity, acceleration and jerk alike). For the
/// rest-to-rest laws this is rest; for a law that ends moving it is the end velocity, which is
/// what a caller joining the next segment needs. A NaN time gives NaN values.
///
/// # Example
/// ```
/// use knotpath_profiles::{Polynomial, Profile};
/// let q = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0)?;
/// assert_eq!(q.position(0.5), 0.5);
/// assert_eq!(q.position(7.0), 1.0); // held after tf
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
pub trait Profile {
    /// The start time t0.
    fn start_time(&self) -> f64;

    /// The end time tf (never before t0).
    fn end_time(&self) -> f64;

    /// tf − t0.
    fn duration(&self) -> f64 {
        self.end_time() - self.start_time()
    }

    /// Position, velocity, acceleration and jerk at `t` (the end state outside [t0, tf]).
    fn state(&self, t: f64) -> State;

    /// q(t).
    fn position(&self, t: f64) -> f64 {
        self.state(t).position
    }

    /// dq/dt at `t`.
    fn velocity(&self, t: f64) -> f64 {
        self.state(t).velocity
    }

    /// d²q/dt² at `t`.
    fn acceleration(&self, t: f64) -> f64 {
        self.state(t).acceleration
    }

    /// d³q/dt³ at `t`.
    fn jerk(&self, t: f64) -> f64 {
        self.state(t).jerk
    }

    /// q(tₖ) for every time of `times`, written into the same place of `out`.
    ///
    /// For sampling a control loop's grid in one call: the default evaluates
    /// [`Profile::position`] time by time, and a profile that can do better (a spline that walks
    /// its pieces instead of searching them) overrides it. Any order of times gives the right
    /// answer; increasing times are the fast case. Only the first `min(times.len(), out.len())`
    /// places are written. Never allocates.
    ///
    /// ```
    /// use knotpath_profiles::{Polynomial, Profile};
    /// let q = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0)?;
    /// let mut out = [0.0; 3];
    /// q.sample_positions(&[0.0, 0.5, 1.0], &mut out);
    /// assert_eq!(out, [0.0, 0.5, 1.0]);
    /// # Ok::<(), knotpath_profiles::ProfileError>(())
    /// ```
    fn sample_positions(&self, times: &[f64], out: &mut [f64]) {
        for (slot, &t) in out.iter_mut().zip(times) {
            *slot = self.position(t);
        }
    }

    /// The [`State`] at every time of `times`, written into the same place of `out`.
    ///
    /// As [`Profile::sample_positions`], for the whole state: the default evaluates
    /// [`Profile::state`] time by time, and a profile that can do better overrides it with
    /// the same values. Increasing times are the fast case. Only the first
    /// `min(times.len(), out.len())` places are written. Never allocates.
    ///
    /// ```
    /// use knotpath_profiles::{Polynomial, Profile, State};
    /// let q = Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0)?;
    /// let mut out = [State::default(); 2];
    /// q.sample_states(&[0.25, 0.5], &mut out);
    /// assert_eq!(out, [q.state(0.25), q.state(0.5)]);
    /// # Ok::<(), knotpath_profiles::ProfileError>(())
    /// ```
    fn sample_states(&self, times: &[f64], out: &mut [State]) {
        for (slot, &t) in out.iter_mut().zip(times) {
            *slot = self.state(t);
        }
    }
}

/// `impl Profile` for each pointer type given, over `P: Profile + ?Sized`, forwarding every
/// method (so that a law's own `position`, `sample_positions` and `sample_states` are kept).
macro_rules! forward_profile {
    ($($pointer:ty),*) => {$(
        impl<P: Profile + ?Sized> Profile for $pointer {
            fn start_time(&self) -> f64 {
                (**self).start_time()
            }
            fn end_time(&self) -> f64 {
                (**self).end_time()
            }
            fn state(&self, t: f64) -> State {
                (**self).state(t)
            }
            fn position(&self, t: f64) -> f64 {
                (**self).position(t)
            }
            fn sample_positions(&self, times: &[f64], out: &mut [f64]) {
                (**self).sample_positions(times, out);
            }
            fn sample_states(&self, times: &[f64], out: &mut [State]) {
                (**self).sample_states(times, out);
            }
        }
    )*};
}

forward_profile!(&P, Box<P>);

/// [`Profile::start_time`] and [`Profile::end_time`] of a law that keeps its interval in
/// fields `t0` and `tf`.
macro_rules! stored_interval {
    () => {
        fn start_time(&self) -> f64 {
            self.t0
        }

        fn end_time(&self) -> f64 {
            self.tf
        }
    };
}
pub(crate) use stored_interval;

/// Time since `t0`, with `t` first clamped to `[t0, tf]` (the hold-the-end-state rule).
///
/// `t0 <= tf` holds for every profile this crate builds; a NaN `t` stays NaN.
#[inline]
pub(crate) fn local_time(t: f64, t0: f64, tf: f64) -> f64 {
    // f64::clamp propagates NaN, unlike max/min, which would silently give t0.
    t.clamp(t0, tf) - t0
}
