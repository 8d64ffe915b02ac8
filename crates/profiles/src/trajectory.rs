//! [`Trajectory`]: several joints on one clock, one [`Profile`] per joint.

use nalgebra::DVector;

use crate::error::finite;
use crate::{Limits, Polynomial, Profile, ProfileError, SampleGrid, State, Trapezoidal};

/// One [`Profile`] per joint, all on one clock: a multi-joint trajectory.
///
/// The trajectory runs over [earliest start, latest end] of its joints. A joint whose own
/// interval is shorter holds its end state outside it, as every profile does (before its
/// start the state at its start, after its end the state at its end), so the trajectory's
/// state is defined at every instant. The joints may be of any one profile type `P`: a
/// concrete law (`Trajectory<Polynomial>`, a spline type) where every joint is of one kind,
/// or the default, boxed profiles, where they differ or the type is chosen at run time.
///
/// Evaluation ([`state_into`](Self::state_into), [`positions_into`](Self::positions_into),
/// [`sample_into`](Self::sample_into)) writes into the caller's buffer and never allocates.
///
/// # Example: joints of different kinds and lengths, sampled at 4 Hz
/// ```
/// use knotpath_profiles::{Harmonic, Polynomial, Profile, State, Trajectory};
/// let trajectory = Trajectory::new(vec![
///     Box::new(Polynomial::rest_to_rest_cubic(0.0, 1.0, 0.0, 1.0)?) as Box<dyn Profile + Send + Sync>,
///     Box::new(Harmonic::rest_to_rest(0.0, 0.5, 2.0, 1.0)?),
/// ])?;
/// assert_eq!((trajectory.start_time(), trajectory.end_time()), (0.0, 1.0));
/// let grid = trajectory.sample_grid(4.0)?;
/// let mut states = [State::default(); 2];
/// for k in 0..grid.count() {
///     let t = trajectory.sample_into(&grid, k, &mut states)?;
///     assert_eq!(states[0], trajectory[0].state(t));
/// }
/// // Joint 2 arrived at 0.5 s and holds its end.
/// assert_eq!(states[1].position, 1.0);
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
///
/// # Example: the slowest joint sets the pace
/// ```
/// use knotpath_profiles::{Limits, Trajectory};
/// let limits = [Limits { velocity: 1.0, acceleration: 2.0 }; 2];
/// let move_ = Trajectory::time_optimal(0.0, &[0.0, 0.0], &[2.0, 0.5], &limits)?;
/// // Joint 1 needs 2/1 + 1/2 = 2.5 s; joint 2 is stretched to match.
/// assert!((move_.end_time() - 2.5).abs() < 1e-12);
/// let mut at_end = [0.0; 2];
/// move_.positions_into(2.5, &mut at_end)?;
/// assert!((at_end[1] - 0.5).abs() < 1e-12);
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory<P = Box<dyn Profile + Send + Sync>> {
    joints: Vec<P>,
    start: f64,
    end: f64,
}

impl<P: Profile> Trajectory<P> {
    /// The trajectory of `joints` (joint order), over the earliest start and the latest end
    /// of them. The joints' intervals may differ.
    ///
    /// # Errors
    /// [`ProfileError::TooFew`] for no joint.
    pub fn new(joints: Vec<P>) -> Result<Self, ProfileError> {
        if joints.is_empty() {
            return Err(no_joint());
        }
        let start = joints
            .iter()
            .map(Profile::start_time)
            .fold(f64::INFINITY, f64::min);
        let end = joints
            .iter()
            .map(Profile::end_time)
            .fold(f64::NEG_INFINITY, f64::max);
        Ok(Self { joints, start, end })
    }

    /// The trajectory of `joints` that already share one interval, so that every joint
    /// starts and arrives together (the SIR-1 paper's requirement for a coordinated move).
    ///
    /// # Errors
    /// [`ProfileError::TooFew`] for no joint, [`ProfileError::IntervalMismatch`] naming the
    /// first joint whose start or end time differs from joint 1's.
    pub fn synchronized(joints: Vec<P>) -> Result<Self, ProfileError> {
        let Some(first) = joints.first() else {
            return Err(no_joint());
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
        Ok(Self {
            joints,
            start: common_t0,
            end: common_tf,
        })
    }

    /// The number of joints (at least 1).
    #[must_use]
    pub fn len(&self) -> usize {
        self.joints.len()
    }

    /// Always false: a trajectory has at least one joint.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.joints.is_empty()
    }

    /// The per-joint profiles, in joint order.
    #[must_use]
    pub fn joints(&self) -> &[P] {
        &self.joints
    }

    /// The per-joint profiles, taken out.
    #[must_use]
    pub fn into_joints(self) -> Vec<P> {
        self.joints
    }

    /// The per-joint profiles in joint order (as [`joints`](Self::joints)`().iter()`).
    pub fn iter(&self) -> std::slice::Iter<'_, P> {
        self.joints.iter()
    }

    /// The earliest start time of the joints.
    #[must_use]
    pub fn start_time(&self) -> f64 {
        self.start
    }

    /// The latest end time of the joints.
    #[must_use]
    pub fn end_time(&self) -> f64 {
        self.end
    }

    /// `end_time() − start_time()`.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.end - self.start
    }

    /// Writes every joint's state at `t` into `out`, one per joint (no allocation).
    ///
    /// # Errors
    /// [`ProfileError::LengthMismatch`] when `out.len()` is not the number of joints.
    pub fn state_into(&self, t: f64, out: &mut [State]) -> Result<(), ProfileError> {
        self.check_buffer("joint state buffer", out.len())?;
        for (slot, joint) in out.iter_mut().zip(&self.joints) {
            *slot = joint.state(t);
        }
        Ok(())
    }

    /// Writes every joint's position at `t` into `out`, one per joint (no allocation).
    ///
    /// # Errors
    /// [`ProfileError::LengthMismatch`] when `out.len()` is not the number of joints.
    pub fn positions_into(&self, t: f64, out: &mut [f64]) -> Result<(), ProfileError> {
        self.check_buffer("joint position buffer", out.len())?;
        for (slot, joint) in out.iter_mut().zip(&self.joints) {
            *slot = joint.position(t);
        }
        Ok(())
    }

    /// The grid of instants over the trajectory's interval at `rate`
    /// ([`SampleGrid::new`]`(start_time, end_time, rate)`).
    ///
    /// # Errors
    /// As [`SampleGrid::new`]: a rate that is not positive and finite, or joints whose times
    /// are not finite.
    pub fn sample_grid(&self, rate: f64) -> Result<SampleGrid, ProfileError> {
        SampleGrid::new(self.start, self.end, rate)
    }

    /// Writes every joint's state at instant `k` of `grid` into `out` and returns that
    /// instant (no allocation): one call per sample of a control loop or an export.
    ///
    /// # Errors
    /// [`ProfileError::LengthMismatch`] when `out.len()` is not the number of joints.
    pub fn sample_into(
        &self,
        grid: &SampleGrid,
        k: usize,
        out: &mut [State],
    ) -> Result<f64, ProfileError> {
        let t = grid.instant(k);
        self.state_into(t, out)?;
        Ok(t)
    }

    /// The joint position vector at `t` (allocates; see
    /// [`positions_into`](Self::positions_into)).
    #[must_use]
    pub fn positions(&self, t: f64) -> DVector<f64> {
        DVector::from_iterator(self.len(), self.joints.iter().map(|p| p.position(t)))
    }

    /// The joint velocity vector at `t` (allocates; see [`state_into`](Self::state_into)).
    #[must_use]
    pub fn velocities(&self, t: f64) -> DVector<f64> {
        DVector::from_iterator(self.len(), self.joints.iter().map(|p| p.velocity(t)))
    }

    /// The joint acceleration vector at `t` (allocates; see [`state_into`](Self::state_into)).
    #[must_use]
    pub fn accelerations(&self, t: f64) -> DVector<f64> {
        DVector::from_iterator(self.len(), self.joints.iter().map(|p| p.acceleration(t)))
    }

    /// The same trajectory with each joint boxed: the default `Trajectory`, for joints whose
    /// type is chosen at run time next to others'.
    #[must_use]
    pub fn into_boxed(self) -> Trajectory
    where
        P: Send + Sync + 'static,
    {
        Trajectory {
            joints: self
                .joints
                .into_iter()
                .map(|p| Box::new(p) as Box<dyn Profile + Send + Sync>)
                .collect(),
            start: self.start,
            end: self.end,
        }
    }

    fn check_buffer(&self, what: &'static str, given: usize) -> Result<(), ProfileError> {
        if given == self.joints.len() {
            Ok(())
        } else {
            Err(ProfileError::LengthMismatch {
                what,
                expected: self.joints.len(),
                given,
            })
        }
    }
}

impl<P> std::ops::Index<usize> for Trajectory<P> {
    type Output = P;

    /// Joint `joint`'s profile (from 0).
    ///
    /// # Panics
    /// For `joint >= len()`, as a slice does; [`joints`](Trajectory::joints)`().get(j)` asks
    /// instead.
    fn index(&self, joint: usize) -> &P {
        &self.joints[joint]
    }
}

impl<'a, P> IntoIterator for &'a Trajectory<P> {
    type Item = &'a P;
    type IntoIter = std::slice::Iter<'a, P>;

    fn into_iter(self) -> Self::IntoIter {
        self.joints.iter()
    }
}

impl<P> IntoIterator for Trajectory<P> {
    type Item = P;
    type IntoIter = std::vec::IntoIter<P>;

    fn into_iter(self) -> Self::IntoIter {
        self.joints.into_iter()
    }
}

fn no_joint() -> ProfileError {
    ProfileError::TooFew {
        what: "a trajectory (joints)",
        needed: 1,
        given: 0,
    }
}

/// Checks that start and goal vectors have the same, non-zero length.
fn check_ends(q0: &[f64], qf: &[f64]) -> Result<(), ProfileError> {
    if q0.is_empty() {
        return Err(no_joint());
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

impl Trajectory<Polynomial> {
    /// Rest-to-rest cubics ([`Polynomial::rest_to_rest_cubic`]) from `q0` to `qf`, every
    /// joint over [t0, tf].
    ///
    /// # Errors
    /// As [`Polynomial::cubic`], plus [`ProfileError::LengthMismatch`] /
    /// [`ProfileError::TooFew`] for the joint vectors.
    pub fn rest_to_rest_cubic(
        t0: f64,
        tf: f64,
        q0: &[f64],
        qf: &[f64],
    ) -> Result<Self, ProfileError> {
        Self::joint_by_joint(t0, tf, q0, qf, Polynomial::rest_to_rest_cubic)
    }

    /// Rest-to-rest quintics ([`Polynomial::rest_to_rest_quintic`]: zero velocity and
    /// acceleration at both ends) from `q0` to `qf`, every joint over [t0, tf].
    ///
    /// # Errors
    /// As [`rest_to_rest_cubic`](Self::rest_to_rest_cubic).
    pub fn rest_to_rest_quintic(
        t0: f64,
        tf: f64,
        q0: &[f64],
        qf: &[f64],
    ) -> Result<Self, ProfileError> {
        Self::joint_by_joint(t0, tf, q0, qf, Polynomial::rest_to_rest_quintic)
    }

    /// One law per joint from `q0[j]` to `qf[j]`, every joint over [t0, tf].
    fn joint_by_joint(
        t0: f64,
        tf: f64,
        q0: &[f64],
        qf: &[f64],
        law: impl Fn(f64, f64, f64, f64) -> Result<Polynomial, ProfileError>,
    ) -> Result<Self, ProfileError> {
        check_ends(q0, qf)?;
        let joints = q0
            .iter()
            .zip(qf)
            .map(|(&a, &b)| law(t0, tf, a, b))
            .collect::<Result<_, _>>()?;
        Ok(Self {
            joints,
            start: t0,
            end: tf,
        })
    }
}

impl Trajectory<Trapezoidal> {
    /// The shortest coordinated trapezoidal move within per-joint limits: the duration is the
    /// longest of the joints' time-optimal durations, and every other joint takes its
    /// least-accelerating profile of that duration ([`Trapezoidal::with_limits`]). Every joint
    /// runs over the same interval.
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
            return Self::new(fastest);
        }
        let joints = q0
            .iter()
            .zip(qf)
            .zip(limits)
            .map(|((&a, &b), &l)| Trapezoidal::with_limits(t0, tf, a, b, l))
            .collect::<Result<_, _>>()?;
        Ok(Self {
            joints,
            start: t0,
            end: tf,
        })
    }
}
