//! Cubic segments through via points with known velocities (SIR-1 paper, section 5), for one
//! joint ([`CubicSpline`]) or several with common knot times ([`ViaPointTrajectory`], a
//! [`Trajectory`] of cubics).

use knotpath_profiles::{Profile, State, Trajectory};

use crate::error::{SplineError, all_finite, check_knots, finite, same_length};
use crate::piecewise::{PiecewisePolynomial, piecewise_spline};

/// The knots a cubic through via points needs at least: one segment.
pub const CUBIC_MIN_KNOTS: usize = 2;

/// A position- and velocity-continuous piecewise cubic through knots with a velocity at each.
///
/// Each segment is the paper's cubic: over s ∈ [0, h], θ(s) = a₀ + a₁ s + a₂ s² + a₃ s³ with
/// a₀ = θ₀, a₁ = θ̇₀, a₂ = 3(θ_f − θ₀)/h² − 2θ̇₀/h − θ̇_f/h, a₃ = −2(θ_f − θ₀)/h³ + (θ̇_f + θ̇₀)/h².
/// The acceleration jumps at the via points in general.
///
/// ```
/// use knotpath_splines::CubicSpline;
/// use knotpath_profiles::Profile;
/// let q = CubicSpline::with_heuristic(&[0.0, 1.0, 2.0], &[0.0, 1.0, 3.0], 0.0, 0.0)?;
/// assert_eq!(q.velocities(), &[0.0, 1.5, 0.0]); // mean of the slopes 1 and 2
/// assert!((q.position(1.0) - 1.0).abs() < 1e-15);
/// # Ok::<(), knotpath_splines::SplineError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CubicSpline {
    piecewise: PiecewisePolynomial<4>,
    velocities: Vec<f64>,
}

piecewise_spline!(CubicSpline, 4, "ascending coefficients a₀ … a₃ per segment");

impl CubicSpline {
    /// The cubics through (`times[i]`, `values[i]`) with velocity `velocities[i]` at each knot.
    ///
    /// # Errors
    /// Fewer than [`CUBIC_MIN_KNOTS`] knots, lengths that differ, a non-finite number, times
    /// not strictly increasing.
    pub fn with_velocities(
        times: &[f64],
        values: &[f64],
        velocities: &[f64],
    ) -> Result<Self, SplineError> {
        check_knots("CubicSpline", CUBIC_MIN_KNOTS, times, values)?;
        same_length("velocities", times.len(), velocities.len())?;
        all_finite("velocities", velocities)?;
        let pieces = times
            .windows(2)
            .zip(values.windows(2))
            .zip(velocities.windows(2))
            .map(|((t, y), v)| hermite_cubic(t[1] - t[0], y[0], y[1], v[0], v[1]))
            .collect();
        Ok(Self {
            piecewise: PiecewisePolynomial::from_parts(times.to_vec(), pieces),
            velocities: velocities.to_vec(),
        })
    }

    /// The cubics through the knots with the interior velocities of [`heuristic_velocities`]
    /// and the given start and end velocities.
    ///
    /// # Errors
    /// As [`with_velocities`](Self::with_velocities).
    pub fn with_heuristic(
        times: &[f64],
        values: &[f64],
        start_velocity: f64,
        end_velocity: f64,
    ) -> Result<Self, SplineError> {
        let velocities = heuristic_velocities(times, values, start_velocity, end_velocity)?;
        Self::with_velocities(times, values, &velocities)
    }

    /// The velocity at each knot.
    #[must_use]
    pub fn velocities(&self) -> &[f64] {
        &self.velocities
    }
}

/// The paper's cubic over duration `h` from (θ₀, θ̇₀) to (θ_f, θ̇_f), ascending coefficients.
fn hermite_cubic(h: f64, theta0: f64, thetaf: f64, v0: f64, vf: f64) -> [f64; 4] {
    let delta = thetaf - theta0;
    [
        theta0,
        v0,
        3.0 * delta / (h * h) - (2.0 * v0 + vf) / h,
        -2.0 * delta / (h * h * h) + (vf + v0) / (h * h),
    ]
}

/// Velocities at the knots by the usual heuristic for via points (Craig, *Introduction to
/// Robotics*, 7.3): at an interior knot, the mean of the slopes of the chords on either side,
/// or zero where the slope changes sign or either is zero (the joint turns back there, so
/// it should pass the knot at rest rather than overshoot it). The first and last velocities
/// are the given ones.
///
/// # Errors
/// As [`CubicSpline::with_velocities`], and a non-finite start or end velocity.
pub fn heuristic_velocities(
    times: &[f64],
    values: &[f64],
    start_velocity: f64,
    end_velocity: f64,
) -> Result<Vec<f64>, SplineError> {
    check_knots("heuristic_velocities", CUBIC_MIN_KNOTS, times, values)?;
    finite("start_velocity", start_velocity)?;
    finite("end_velocity", end_velocity)?;
    let slopes: Vec<f64> = times
        .windows(2)
        .zip(values.windows(2))
        .map(|(t, y)| (y[1] - y[0]) / (t[1] - t[0]))
        .collect();
    let mut velocities = Vec::with_capacity(times.len());
    velocities.push(start_velocity);
    velocities.extend(slopes.windows(2).map(|m| {
        if m[0] * m[1] > 0.0 {
            0.5 * (m[0] + m[1])
        } else {
            0.0
        }
    }));
    velocities.push(end_velocity);
    Ok(velocities)
}

/// Several joints through the same via points at common times: one [`CubicSpline`] per joint,
/// held as a [`Trajectory`] (all joints on one clock, over the knot times).
///
/// A waypoint is the vector of all joints at one knot (for example the inverse kinematics of
/// a via point), so `waypoints[k][j]` is joint j at `times[k]`.
///
/// ```
/// use knotpath_splines::ViaPointTrajectory;
/// let times = [0.0, 1.0, 2.0];
/// let waypoints = [[0.0, 1.0, 0.5], [0.4, 1.2, 0.1], [1.0, 0.8, 0.0]];
/// let path = ViaPointTrajectory::with_heuristic(&times, &waypoints)?;
/// let mut q = [0.0; 3];
/// path.positions_into(1.0, &mut q);
/// assert_eq!(q, [0.4, 1.2, 0.1]);
/// // The same through the multi-joint trajectory it holds, which checks the buffer's length.
/// let trajectory = path.trajectory();
/// assert_eq!((trajectory.start_time(), trajectory.end_time()), (0.0, 2.0));
/// trajectory.positions_into(0.0, &mut q).expect("three joints");
/// assert_eq!(q, [0.0, 1.0, 0.5]);
/// assert!(trajectory.positions_into(0.0, &mut [0.0; 2]).is_err());
/// # Ok::<(), knotpath_splines::SplineError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ViaPointTrajectory {
    trajectory: Trajectory<CubicSpline>,
}

impl ViaPointTrajectory {
    /// The trajectory with the velocities given per knot (`velocities[k][j]`, like the
    /// waypoints).
    ///
    /// # Errors
    /// Waypoints or velocity vectors with differing joint counts, and every error of
    /// [`CubicSpline::with_velocities`] for a joint.
    pub fn with_velocities<W: AsRef<[f64]>, V: AsRef<[f64]>>(
        times: &[f64],
        waypoints: &[W],
        velocities: &[V],
    ) -> Result<Self, SplineError> {
        same_length("velocities", waypoints.len(), velocities.len())?;
        let values = by_joint("ViaPointTrajectory", times, waypoints)?;
        let rates = by_joint("ViaPointTrajectory", times, velocities)?;
        if rates.len() != values.len() {
            return Err(SplineError::JointCountMismatch {
                index: 0,
                expected: values.len(),
                given: rates.len(),
            });
        }
        let joints = values
            .iter()
            .zip(&rates)
            .map(|(y, v)| CubicSpline::with_velocities(times, y, v))
            .collect::<Result<_, _>>()?;
        Self::from_joints(joints)
    }

    /// The trajectory at rest at the first and last waypoint, with the interior velocities of
    /// [`heuristic_velocities`] per joint.
    ///
    /// # Errors
    /// As [`with_velocities`](Self::with_velocities).
    pub fn with_heuristic<W: AsRef<[f64]>>(
        times: &[f64],
        waypoints: &[W],
    ) -> Result<Self, SplineError> {
        let joints = by_joint("ViaPointTrajectory", times, waypoints)?
            .iter()
            .map(|y| CubicSpline::with_heuristic(times, y, 0.0, 0.0))
            .collect::<Result<_, _>>()?;
        Self::from_joints(joints)
    }

    /// The joints' splines, which share their knot times, as one trajectory.
    fn from_joints(joints: Vec<CubicSpline>) -> Result<Self, SplineError> {
        // The only refusal is no joint at all, which `by_joint` has already ruled out.
        let trajectory = Trajectory::new(joints).map_err(|_| SplineError::NoJoints)?;
        Ok(Self { trajectory })
    }

    /// Number of joints.
    #[must_use]
    pub fn joint_count(&self) -> usize {
        self.trajectory.len()
    }

    /// The spline of each joint.
    #[must_use]
    pub fn joints(&self) -> &[CubicSpline] {
        self.trajectory.joints()
    }

    /// The joints' splines as a multi-joint trajectory, over the knot times.
    #[must_use]
    pub fn trajectory(&self) -> &Trajectory<CubicSpline> {
        &self.trajectory
    }

    /// The multi-joint trajectory, taken out.
    #[must_use]
    pub fn into_trajectory(self) -> Trajectory<CubicSpline> {
        self.trajectory
    }

    /// The common knot times.
    #[must_use]
    pub fn times(&self) -> &[f64] {
        self.trajectory
            .joints()
            .first()
            .map_or(&[], |joint| joint.piecewise.times())
    }

    /// Start time: the first knot time.
    #[must_use]
    pub fn start_time(&self) -> f64 {
        self.trajectory.start_time()
    }

    /// End time: the last knot time.
    #[must_use]
    pub fn end_time(&self) -> f64 {
        self.trajectory.end_time()
    }

    /// Writes every joint's position at `t` into `out` (as many entries as both have; see
    /// [`Trajectory::positions_into`] for the form that checks the length).
    pub fn positions_into(&self, t: f64, out: &mut [f64]) {
        for (q, joint) in out.iter_mut().zip(self.trajectory.joints()) {
            *q = joint.position(t);
        }
    }

    /// Writes every joint's state at `t` into `out` (as many entries as both have; see
    /// [`Trajectory::state_into`] for the form that checks the length).
    pub fn states_into(&self, t: f64, out: &mut [State]) {
        for (s, joint) in out.iter_mut().zip(self.trajectory.joints()) {
            *s = joint.state(t);
        }
    }
}

impl From<ViaPointTrajectory> for Trajectory<CubicSpline> {
    fn from(path: ViaPointTrajectory) -> Self {
        path.into_trajectory()
    }
}

/// Regroups per-knot vectors into per-joint sequences, checking that every vector has as many
/// joints as the first and that there is one per knot time (at least two knots; `method`
/// names the constructor in the error).
pub(crate) fn by_joint<W: AsRef<[f64]>>(
    method: &'static str,
    times: &[f64],
    rows: &[W],
) -> Result<Vec<Vec<f64>>, SplineError> {
    if times.len() < CUBIC_MIN_KNOTS {
        return Err(SplineError::TooFewKnots {
            method,
            needed: CUBIC_MIN_KNOTS,
            given: times.len(),
        });
    }
    same_length("waypoints", times.len(), rows.len())?;
    let joints = rows.first().map_or(0, |row| row.as_ref().len());
    if joints == 0 {
        return Err(SplineError::NoJoints);
    }
    let mut out = vec![Vec::with_capacity(rows.len()); joints];
    for (index, row) in rows.iter().enumerate() {
        let row = row.as_ref();
        if row.len() != joints {
            return Err(SplineError::JointCountMismatch {
                index,
                expected: joints,
                given: row.len(),
            });
        }
        for (sequence, &value) in out.iter_mut().zip(row) {
            sequence.push(value);
        }
    }
    Ok(out)
}
