//! Several joints moved over one common time interval, so that all arrive together.

use nalgebra::DVector;

use crate::error::finite;
use crate::{Limits, Polynomial, Profile, ProfileError, State, Trapezoidal};

/// One profile per joint, all over the same [t0, tf], so that every joint starts and arrives
/// together (the SIR-1 paper's requirement for a coordinated move).
///
/// # Example: the slowest joint sets the pace
/// ```
/// use knotpath_profiles::{Limits, Synchronized};
/// let limits = [Limits { velocity: 1.0, acceleration: 2.0 }; 2];
/// let move_ = Synchronized::time_optimal(0.0, &[0.0, 0.0], &[2.0, 0.5], &limits)?;
/// // Joint 0 needs 2/1 + 1/2 = 2.5 s; joint 1 is stretched to match.
/// assert!((move_.end_time() - 2.5).abs() < 1e-12);
/// let at_end = move_.positions(2.5);
/// assert!((at_end[1] - 0.5).abs() < 1e-12);
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Synchronized<P> {
    joints: Vec<P>,
}

impl<P: Profile> Synchronized<P> {
    /// Joins per-joint profiles that already share one interval.
    ///
    /// # Errors
    /// [`ProfileError::TooFew`] for no joint, [`ProfileError::IntervalMismatch`] naming the
    /// first joint whose start or end time differs from joint 0's.
    pub fn new(joints: Vec<P>) -> Result<Self, ProfileError> {
        let Some(first) = joints.first() else {
            return Err(ProfileError::TooFew {
                what: "a synchronized move (joints)",
                needed: 1,
                given: 0,
            });
        };
        let (common_t0, common_tf) = (first.start_time(), first.end_time());
        if let Some((joint, p)) = joints
            .iter()
            .enumerate()
            .find(|(_, p)| p.start_time() != common_t0 || p.end_time() != common_tf)
        {
            return Err(ProfileError::IntervalMismatch {
                joint,
                t0: p.start_time(),
                tf: p.end_time(),
                common_t0,
                common_tf,
            });
        }
        Ok(Self { joints })
    }

    /// The number of joints.
    pub fn len(&self) -> usize {
        self.joints.len()
    }

    /// Always false: a synchronized move has at least one joint.
    pub fn is_empty(&self) -> bool {
        self.joints.is_empty()
    }

    /// The per-joint profiles.
    pub fn joints(&self) -> &[P] {
        &self.joints
    }

    /// The common start time.
    pub fn start_time(&self) -> f64 {
        self.joints[0].start_time()
    }

    /// The common end time.
    pub fn end_time(&self) -> f64 {
        self.joints[0].end_time()
    }

    /// Writes every joint's state at `t` into `out` (no allocation).
    ///
    /// # Errors
    /// [`ProfileError::LengthMismatch`] when `out.len()` is not the number of joints.
    pub fn state_into(&self, t: f64, out: &mut [State]) -> Result<(), ProfileError> {
        if out.len() != self.joints.len() {
            return Err(ProfileError::LengthMismatch {
                what: "joint state buffer",
                expected: self.joints.len(),
                given: out.len(),
            });
        }
        for (slot, joint) in out.iter_mut().zip(&self.joints) {
            *slot = joint.state(t);
        }
        Ok(())
    }

    /// The joint position vector at `t`.
    pub fn positions(&self, t: f64) -> DVector<f64> {
        DVector::from_iterator(self.len(), self.joints.iter().map(|p| p.position(t)))
    }

    /// The joint velocity vector at `t`.
    pub fn velocities(&self, t: f64) -> DVector<f64> {
        DVector::from_iterator(self.len(), self.joints.iter().map(|p| p.velocity(t)))
    }

    /// The joint acceleration vector at `t`.
    pub fn accelerations(&self, t: f64) -> DVector<f64> {
        DVector::from_iterator(self.len(), self.joints.iter().map(|p| p.acceleration(t)))
    }
}

/// Checks that start and goal vectors have the same, non-zero length.
fn check_ends(q0: &[f64], qf: &[f64]) -> Result<(), ProfileError> {
    if q0.is_empty() {
        return Err(ProfileError::TooFew {
            what: "a synchronized move (joints)",
            needed: 1,
            given: 0,
        });
    }
    if qf.len() != q0.len() {
        return Err(ProfileError::LengthMismatch {
            what: "goal joint vector",
            expected: q0.len(),
            given: qf.len(),
        });
    }
    Ok(())
}

impl Synchronized<Polynomial> {
    /// Rest-to-rest cubics from `q0` to `qf`, every joint over [t0, tf].
    ///
    /// # Errors
    /// As [`Polynomial::cubic`], plus [`ProfileError::LengthMismatch`] / [`ProfileError::TooFew`]
    /// for the joint vectors.
    pub fn cubic(t0: f64, tf: f64, q0: &[f64], qf: &[f64]) -> Result<Self, ProfileError> {
        check_ends(q0, qf)?;
        let joints = q0
            .iter()
            .zip(qf)
            .map(|(&a, &b)| Polynomial::cubic(t0, tf, a, b, 0.0, 0.0))
            .collect::<Result<_, _>>()?;
        Ok(Self { joints })
    }

    /// Rest-to-rest quintics (zero velocity and acceleration at both ends), every joint over
    /// [t0, tf].
    ///
    /// # Errors
    /// As [`cubic`](Self::cubic).
    pub fn quintic(t0: f64, tf: f64, q0: &[f64], qf: &[f64]) -> Result<Self, ProfileError> {
        check_ends(q0, qf)?;
        let joints = q0
            .iter()
            .zip(qf)
            .map(|(&a, &b)| Polynomial::quintic(t0, tf, a, b, 0.0, 0.0, 0.0, 0.0))
            .collect::<Result<_, _>>()?;
        Ok(Self { joints })
    }
}

impl Synchronized<Trapezoidal> {
    /// The shortest coordinated trapezoidal move within per-joint limits: the duration is the
    /// longest of the joints' time-optimal durations, and every other joint takes its
    /// least-accelerating profile of that duration ([`Trapezoidal::with_limits`]).
    ///
    /// # Errors
    /// [`ProfileError::NonFinite`], [`ProfileError::NotPositive`] for a limit,
    /// [`ProfileError::LengthMismatch`] / [`ProfileError::TooFew`] for the vectors.
    pub fn time_optimal(
        t0: f64,
        q0: &[f64],
        qf: &[f64],
        limits: &[Limits],
    ) -> Result<Self, ProfileError> {
        check_ends(q0, qf)?;
        if limits.len() != q0.len() {
            return Err(ProfileError::LengthMismatch {
                what: "joint limits",
                expected: q0.len(),
                given: limits.len(),
            });
        }
        finite("t0", t0)?;
        let fastest = q0
            .iter()
            .zip(qf)
            .zip(limits)
            .map(|((&a, &b), &l)| Trapezoidal::time_optimal(t0, a, b, l))
            .collect::<Result<Vec<_>, _>>()?;
        let tf = fastest.iter().map(|p| p.end_time()).fold(t0, f64::max);
        if tf == t0 {
            // Every joint is already at its goal: zero-duration profiles all round.
            return Ok(Self { joints: fastest });
        }
        let joints = q0
            .iter()
            .zip(qf)
            .zip(limits)
            .map(|((&a, &b), &l)| Trapezoidal::with_limits(t0, tf, a, b, l))
            .collect::<Result<_, _>>()?;
        Ok(Self { joints })
    }
}
