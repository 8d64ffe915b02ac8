//! [`PipelineError`]: what can go wrong between a Cartesian path and a tracked trajectory.

use std::fmt;

use knotpath_cartesian::{CartesianError, Deviation, JointPeak, SingularityPass};
use knotpath_splines::SplineError;
use thiserror::Error;

/// An error of the pipeline, naming the stage, the joint and the value where it applies.
#[derive(Debug, Error)]
pub enum PipelineError {
    /// The Cartesian stage refused the path, the tolerances or the settings, or the arm could
    /// not reach a pose (the error names the time).
    #[error("Cartesian approximation: {0}")]
    Cartesian(#[from] CartesianError),
    /// A joint's spline could not be built.
    #[error("spline of joint {}: {source}", joint + 1)]
    Spline {
        /// Joint index, from 0 (messages count joints from 1).
        joint: usize,
        /// What the splines crate said.
        source: SplineError,
    },
    /// `EndStates::Given` with a number of pairs other than the arm's joints.
    #[error("end states given for {given} joints, the arm has {joints}")]
    EndStateCount {
        /// The arm's joints.
        joints: usize,
        /// The pairs given.
        given: usize,
    },
    /// `EndStates::Path` could not take the path's joint motion at an end.
    #[error("the path's joint motion at its {end} (joint {}): {reason}", joint + 1)]
    EndState {
        /// Which end.
        end: super::PathEnd,
        /// Joint index, from 0 (messages count joints from 1).
        joint: usize,
        /// What went wrong.
        reason: super::EndStateFailure,
    },
    /// `EndStates::Path` on a path too short for its time: the stencils' samples, at the
    /// finest step the end's time can carry, would span more than `END_STATE_MAX_SPAN` of
    /// the duration.
    #[error(
        "the path ({duration} s) is too short to differentiate at its {end} ({time} s): its time cannot carry the steps; give the end states instead"
    )]
    TooShort {
        /// Which end.
        end: super::PathEnd,
        /// The end's time, s.
        time: f64,
        /// The path's duration, s.
        duration: f64,
    },
    /// A count outside its range (dense samples of the spline check).
    #[error("{name} must be {requirement}, got {value}")]
    OutOfRange {
        /// Which setting.
        name: &'static str,
        /// What it must be.
        requirement: &'static str,
        /// The value given.
        value: usize,
    },
    /// With [`OutputChecks::Enforce`](super::OutputChecks::Enforce): the splines leave the
    /// tolerance somewhere, and refining the knots further would pass a cap.
    #[error(
        "the splines leave the tolerance at t = {time} s: {} with {knots} knots; {limit}",
        Excess { deviation: *deviation, tolerance: *tolerance, oriented: *oriented }
    )]
    ToleranceNotMet {
        /// Where the excess is largest (relative to the tolerance), s.
        time: f64,
        /// The splines' deviation bound in that knot interval: position (m), orientation
        /// (rad).
        deviation: Deviation,
        /// The tolerances.
        tolerance: Deviation,
        /// Whether the arm controls orientation (otherwise only the position counts).
        oriented: bool,
        /// Knots in the last table tried.
        knots: usize,
        /// The cap that stopped the refinement.
        limit: RefinementLimit,
    },
    /// With [`OutputChecks::Enforce`](super::OutputChecks::Enforce): a joint's spline passes
    /// one of the arm's limits (its position range, velocity or acceleration limit).
    #[error(
        "joint {}'s {quantity} reaches {value} {} at t = {time} s, beyond its limit of {limit} {}{}",
        joint + 1,
        quantity.unit(),
        quantity.unit(),
        Cause { path: *path, quantity: *quantity, singularity: *singularity }
    )]
    LimitExceeded {
        /// Joint index, from 0 (messages count joints from 1).
        joint: usize,
        /// Which limit.
        quantity: Quantity,
        /// The time, s.
        time: f64,
        /// The spline's value there (rad, rad/s or rad/s²).
        value: f64,
        /// The limit it passes (for a position, the bound of the range it passes).
        limit: f64,
        /// The path's own largest value of the same quantity for this joint (its inverse
        /// kinematics differentiated), where it exceeds the limit too: no spline through
        /// the path can keep within the limit.
        path: Option<JointPeak>,
        /// The path's nearest approach to a singularity, where it is near one
        /// ([`SINGULARITY_NOTE_MARGIN`](knotpath_cartesian::SINGULARITY_NOTE_MARGIN)).
        singularity: Option<SingularityPass>,
    },
    /// With [`OutputChecks::Enforce`](super::OutputChecks::Enforce): the path passes
    /// through or within [`NEAR_SINGULARITY`](knotpath_cartesian::NEAR_SINGULARITY) of a
    /// singularity of the arm in the configuration held.
    #[error(
        "the path passes {} the {} singularity at t = {} s (margin {:e}){}",
        if pass.margin == 0.0 { "through" } else { "near" },
        pass.singularity.name(),
        pass.time,
        pass.margin,
        Rates(rates)
    )]
    NearSingularity {
        /// Where, and how near.
        pass: SingularityPass,
        /// The joint rates the path needs (its largest |q̇| per joint, from its inverse
        /// kinematics).
        rates: Vec<JointPeak>,
    },
    /// The arm has no joints: there is no trajectory to plan.
    #[error("the arm has no joints: there is no trajectory to plan")]
    NoJoints,
    /// The time scaling failed: bad options, an infeasible start or end, limits not met.
    #[error("time scaling: {0}")]
    Timing(#[from] knotpath_timing::TimingError),
    /// A joint has neither a velocity and acceleration limit from the arm nor a motor, so the
    /// time scaling has nothing to time it to.
    #[error("joint {} has no velocity or acceleration limit (from the arm or a motor) to time-scale to", joint + 1)]
    NoRateLimit {
        /// The joint, from 0.
        joint: usize,
    },
    /// The tracking stage refused the splines, the motors or the settings (e.g. a number of
    /// motors other than the arm's joints).
    #[cfg(feature = "tracking")]
    #[error("tracking: {0}")]
    Tracking(#[from] knotpath_tracking::TrackingError),
}

/// The cap that stopped a refinement for the tolerance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RefinementLimit {
    /// The next table would have more knots than `Settings::max_knots`.
    Knots {
        /// The cap.
        max: usize,
    },
    /// `Settings::max_bisections` rounds of refinement did not meet the tolerance.
    Rounds {
        /// The cap.
        max: u32,
    },
}

impl fmt::Display for RefinementLimit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Knots { max } => write!(f, "refining further would need more than {max} knots"),
            Self::Rounds { max } => write!(f, "{max} rounds of refinement did not meet it"),
        }
    }
}

/// Which of a joint's limits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// The joint's position range.
    Position,
    /// Its velocity limit.
    Velocity,
    /// Its acceleration limit.
    Acceleration,
}

impl Quantity {
    /// The unit of its values.
    #[must_use]
    pub fn unit(self) -> &'static str {
        match self {
            Self::Position => "rad",
            Self::Velocity => "rad/s",
            Self::Acceleration => "rad/s^2",
        }
    }
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Position => "position",
            Self::Velocity => "velocity",
            Self::Acceleration => "acceleration",
        })
    }
}

/// The excess of a deviation over its tolerance, in words.
struct Excess {
    deviation: Deviation,
    tolerance: Deviation,
    oriented: bool,
}

impl fmt::Display for Excess {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (d, t) = (self.deviation, self.tolerance);
        write!(
            f,
            "position {:.3e} m against {:.3e} m",
            d.position, t.position
        )?;
        if d.position > t.position {
            write!(f, " (by {:.3e} m)", d.position - t.position)?;
        }
        if self.oriented {
            write!(
                f,
                ", orientation {:.3e} rad against {:.3e} rad",
                d.orientation, t.orientation
            )?;
            if d.orientation > t.orientation {
                write!(f, " (by {:.3e} rad)", d.orientation - t.orientation)?;
            }
        }
        Ok(())
    }
}

/// What a limit error adds about its cause: the path's own need, a singularity nearby.
struct Cause {
    path: Option<JointPeak>,
    quantity: Quantity,
    singularity: Option<SingularityPass>,
}

impl fmt::Display for Cause {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(p) = self.path {
            write!(
                f,
                "; the path itself needs {} {} at t = {} s",
                p.value,
                self.quantity.unit(),
                p.time
            )?;
        }
        if let Some(s) = self.singularity {
            write!(
                f,
                "; it passes near the {} singularity at t = {} s (margin {:.3e})",
                s.singularity.name(),
                s.time,
                s.margin
            )?;
        }
        Ok(())
    }
}

/// The joint rates a path needs, in words.
struct Rates<'a>(&'a [JointPeak]);

impl fmt::Display for Rates<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0.is_empty() {
            return Ok(());
        }
        f.write_str(": it needs")?;
        for (j, p) in self.0.iter().enumerate() {
            let sep = if j == 0 { "" } else { "," };
            write!(
                f,
                "{sep} joint {} {:.4e} rad/s at t = {} s",
                j + 1,
                p.value,
                p.time
            )?;
        }
        Ok(())
    }
}
