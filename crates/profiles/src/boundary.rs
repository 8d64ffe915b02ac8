//! The end conditions of the closed-form polynomials: [`Endpoint`] (position and velocity, what
//! a cubic can meet) and [`Boundary`] (position, velocity and acceleration, what a quintic
//! meets).
//!
//! Two types rather than one with an acceleration the cubic would have to ignore: a cubic has
//! four coefficients, so its ends fix position and velocity and nothing more, and its
//! constructor takes only what it can honour.

/// Position and velocity of a coordinate at one end of a law: the end condition of
/// [`Polynomial::cubic`](crate::Polynomial::cubic).
///
/// ```
/// use knotpath_profiles::Endpoint;
/// assert_eq!(Endpoint::rest(0.5), Endpoint::new(0.5, 0.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Endpoint {
    /// q (rad for a joint angle).
    pub position: f64,
    /// dq/dt (rad/s).
    pub velocity: f64,
}

impl Endpoint {
    /// The end at `position` moving at `velocity`.
    #[must_use]
    pub const fn new(position: f64, velocity: f64) -> Self {
        Self { position, velocity }
    }

    /// At rest at `position`.
    #[must_use]
    pub const fn rest(position: f64) -> Self {
        Self::new(position, 0.0)
    }
}

/// Position, velocity and acceleration of a coordinate at one end of a law: the end condition
/// of [`Polynomial::quintic`](crate::Polynomial::quintic).
///
/// `acceleration` is the true second derivative d²q/dt² (not half of it, as some texts'
/// coefficients are). A spline's end condition is the splines crate's `EndState`: the same
/// velocity and acceleration without the position, which a spline takes from its first or
/// last knot.
///
/// ```
/// use knotpath_profiles::Boundary;
/// assert_eq!(Boundary::rest(0.5), Boundary::new(0.5, 0.0, 0.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Boundary {
    /// q (rad for a joint angle).
    pub position: f64,
    /// dq/dt (rad/s).
    pub velocity: f64,
    /// d²q/dt² (rad/s²).
    pub acceleration: f64,
}

impl Boundary {
    /// The end at `position` with `velocity` and `acceleration`.
    #[must_use]
    pub const fn new(position: f64, velocity: f64, acceleration: f64) -> Self {
        Self {
            position,
            velocity,
            acceleration,
        }
    }

    /// At rest at `position`: zero velocity and acceleration.
    #[must_use]
    pub const fn rest(position: f64) -> Self {
        Self::new(position, 0.0, 0.0)
    }
}
