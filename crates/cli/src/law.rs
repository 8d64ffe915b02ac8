//! The time laws a job names, as one [`Profile`] type, and the joint move that stops at each
//! waypoint.

use knotpath::profiles::{
    Cycloid, Harmonic, Polynomial, Profile, ProfileError, State, Trapezoidal,
};

use crate::job::LawKind;

/// One rest-to-rest time law from `q0` at `t0` to `qf` at `tf`.
#[derive(Debug, Clone, PartialEq)]
pub enum Law {
    /// Cubic or quintic (boxed: its coefficients make it the largest law).
    Polynomial(Box<Polynomial>),
    /// Harmonic.
    Harmonic(Harmonic),
    /// Cycloidal.
    Cycloid(Cycloid),
    /// Trapezoidal velocity.
    Trapezoidal(Trapezoidal),
}

impl Law {
    /// The law `kind` from (`t0`, `q0`) to (`tf`, `qf`), at rest at both ends (a quintic and
    /// a cycloid also with zero accelerations). `blend` is the trapezoidal law's blend as a
    /// fraction of the duration.
    ///
    /// # Errors
    /// The profile's own error for bad times or values, or for a trapezoidal blend that is not
    /// in (0, 0.5]. `None` for [`LawKind::ViaCubic`], which is not a rest-to-rest law.
    pub fn rest_to_rest(
        kind: LawKind,
        (t0, tf): (f64, f64),
        (q0, qf): (f64, f64),
        blend: f64,
    ) -> Result<Option<Self>, ProfileError> {
        Ok(Some(match kind {
            LawKind::Cubic => {
                Self::Polynomial(Box::new(Polynomial::cubic(t0, tf, q0, qf, 0.0, 0.0)?))
            }
            LawKind::Quintic => Self::Polynomial(Box::new(Polynomial::quintic(
                t0, tf, q0, qf, 0.0, 0.0, 0.0, 0.0,
            )?)),
            LawKind::Harmonic => Self::Harmonic(Harmonic::rest_to_rest(t0, tf, q0, qf)?),
            LawKind::Cycloid => Self::Cycloid(Cycloid::rest_to_rest(t0, tf, q0, qf)?),
            LawKind::Trapezoidal => {
                Self::Trapezoidal(Trapezoidal::with_blend(t0, tf, q0, qf, blend * (tf - t0))?)
            }
            LawKind::ViaCubic => return Ok(None),
        }))
    }

    fn profile(&self) -> &dyn Profile {
        match self {
            Self::Polynomial(p) => p.as_ref(),
            Self::Harmonic(p) => p,
            Self::Cycloid(p) => p,
            Self::Trapezoidal(p) => p,
        }
    }
}

impl Profile for Law {
    fn start_time(&self) -> f64 {
        self.profile().start_time()
    }

    fn end_time(&self) -> f64 {
        self.profile().end_time()
    }

    fn state(&self, t: f64) -> State {
        self.profile().state(t)
    }
}

/// Laws end to end, each from one waypoint to the next, at rest at every waypoint: a joint's
/// move through waypoints with stops.
#[derive(Debug, Clone, PartialEq)]
pub struct Stops {
    segments: Vec<Law>,
}

impl Stops {
    /// Joins `segments`, which must be consecutive in time (each starting where the last
    /// ended) and at least one.
    #[must_use]
    pub fn new(segments: Vec<Law>) -> Option<Self> {
        (!segments.is_empty()).then_some(Self { segments })
    }
}

impl Profile for Stops {
    fn start_time(&self) -> f64 {
        self.segments.first().map_or(0.0, Profile::start_time)
    }

    fn end_time(&self) -> f64 {
        self.segments.last().map_or(0.0, Profile::end_time)
    }

    fn state(&self, t: f64) -> State {
        // The last segment starting at or before t (the first before the start).
        let i = self
            .segments
            .partition_point(|s| s.start_time() <= t)
            .saturating_sub(1);
        self.segments
            .get(i)
            .map_or_else(State::default, |s| s.state(t))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stops_hold_each_waypoint_and_rest_there() {
        let a = Law::rest_to_rest(LawKind::Quintic, (0.0, 1.0), (0.0, 1.0), 0.0)
            .unwrap()
            .unwrap();
        let b = Law::rest_to_rest(LawKind::Cubic, (1.0, 3.0), (1.0, -1.0), 0.0)
            .unwrap()
            .unwrap();
        let stops = Stops::new(vec![a, b]).unwrap();
        // Quintic midpoint is exactly half way; the cubic's midpoint likewise.
        assert_eq!(stops.position(0.5), 0.5);
        assert!((stops.position(2.0) - 0.0).abs() < 1e-15);
        for t in [0.0, 1.0, 3.0] {
            assert!(stops.velocity(t).abs() < 1e-15, "velocity at {t}");
        }
        assert_eq!(stops.position(-1.0), 0.0);
        assert_eq!(stops.position(4.0), -1.0);
    }

    #[test]
    fn trapezoidal_blend_is_a_fraction_of_the_duration() {
        let law = Law::rest_to_rest(LawKind::Trapezoidal, (0.0, 2.0), (0.0, 1.0), 0.25)
            .unwrap()
            .unwrap();
        // Blend 0.5 s of 2 s: cruise velocity 1 / (2 − 0.5).
        assert!((law.velocity(1.0) - 1.0 / 1.5).abs() < 1e-15);
    }
}
