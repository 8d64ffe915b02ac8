//! The planar 2R arm of the slides (sections IV and VII): two revolute joints, links l1 and l2,
//! moving in the XY plane.
//!
//! X = l1 cos θ1 + l2 cos(θ1 + θ2), Y = l1 sin θ1 + l2 sin(θ1 + θ2); θ1 from the X axis, θ2
//! relative to the first link, both counter-clockwise.

use nalgebra::{
    Isometry2, Isometry3, Matrix2, Matrix6xX, Point2, Point3, Translation3, UnitQuaternion,
    Vector2, Vector3,
};

use crate::arm::{
    Arm, JointLimits, RateLimits, SingularityMargins, Solutions, check_limits, fit_or_fail,
    fit_to_limits, stored_limits,
};
use crate::configuration::Elbow;
use crate::error::{KinematicsError, all_finite, positive};
use crate::jacobian::{self, JointScrew};
use crate::trig::sin_cos_array;
use crate::two_link;

/// The planar two-link arm.
///
/// Its configurations are the two elbow branches: [`Elbow::Down`] is θ2 ∈ [0, π] (the slides'
/// "+" branch; for a tip in the upper half-plane the elbow lies below the base–tip line),
/// [`Elbow::Up`] is θ2 ∈ (−π, 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Planar2R {
    l1: f64,
    l2: f64,
    limits: [JointLimits; 2],
    rates: RateLimits<2>,
}

impl Planar2R {
    /// An arm with link lengths `l1`, `l2` (metres, positive) and both joints free over one turn,
    /// with no velocity or acceleration limits (the slides state none).
    ///
    /// # Errors
    /// [`KinematicsError::InvalidDimension`] for a length that is not positive and finite.
    pub fn new(l1: f64, l2: f64) -> Result<Self, KinematicsError> {
        Ok(Self {
            l1: positive("l1", l1)?,
            l2: positive("l2", l2)?,
            limits: [JointLimits::FULL_TURN; 2],
            rates: RateLimits::NONE,
        })
    }

    /// The same arm with other joint limits.
    ///
    /// # Errors
    /// [`KinematicsError::InvalidLimits`] for a lower limit above its upper limit.
    pub fn with_limits(mut self, limits: [JointLimits; 2]) -> Result<Self, KinematicsError> {
        check_limits(&limits)?;
        self.limits = limits;
        Ok(self)
    }

    crate::arm::rate_limit_setters!(2);

    /// Length of the first link.
    #[must_use]
    pub fn l1(&self) -> f64 {
        self.l1
    }

    /// Length of the second link.
    #[must_use]
    pub fn l2(&self) -> f64 {
        self.l2
    }

    /// The annulus the tip can reach: (inner radius |l1 − l2|, outer radius l1 + l2).
    #[must_use]
    pub fn workspace(&self) -> (f64, f64) {
        ((self.l1 - self.l2).abs(), self.l1 + self.l2)
    }

    /// The tip position.
    #[must_use]
    pub fn tip(&self, q: &[f64; 2]) -> Point2<f64> {
        let ([s1, s12], [c1, c12]) = sin_cos_array([q[0], q[0] + q[1]]);
        Point2::new(self.l1 * c1 + self.l2 * c12, self.l1 * s1 + self.l2 * s12)
    }

    /// The tip as a planar pose: position and the second link's direction θ1 + θ2.
    #[must_use]
    pub fn pose(&self, q: &[f64; 2]) -> Isometry2<f64> {
        Isometry2::new(self.tip(q).coords, q[0] + q[1])
    }

    /// The elbow (the joint between the links).
    #[must_use]
    pub fn elbow(&self, q: &[f64; 2]) -> Point2<f64> {
        let (s1, c1) = q[0].sin_cos();
        Point2::new(self.l1 * c1, self.l1 * s1)
    }

    /// The Jacobian ∂(X, Y)/∂(θ1, θ2).
    #[must_use]
    pub fn jacobian(&self, q: &[f64; 2]) -> Matrix2<f64> {
        let ([s1, s12], [c1, c12]) = sin_cos_array([q[0], q[0] + q[1]]);
        Matrix2::new(
            -self.l1 * s1 - self.l2 * s12,
            -self.l2 * s12,
            self.l1 * c1 + self.l2 * c12,
            self.l2 * c12,
        )
    }

    /// det J = l1 l2 sin θ2: zero when the arm is stretched or folded.
    #[must_use]
    pub fn jacobian_determinant(&self, q: &[f64; 2]) -> f64 {
        self.l1 * self.l2 * q[1].sin()
    }

    /// Joint rates that give the tip velocity `tip_velocity` at `q`: J⁻¹ v.
    ///
    /// # Errors
    /// Non-finite input, or [`KinematicsError::Singular`] with
    /// [`Singularity::Elbow`](crate::Singularity::Elbow) when |sin θ2| ≤ `1e-12`, where J has
    /// no inverse.
    pub fn joint_rates(
        &self,
        q: &[f64; 2],
        tip_velocity: &Vector2<f64>,
    ) -> Result<Vector2<f64>, KinematicsError> {
        all_finite(&["θ1", "θ2"], q)?;
        all_finite(
            &["tip velocity x", "tip velocity y"],
            tip_velocity.as_slice(),
        )?;
        let det = self.jacobian_determinant(q);
        if det.abs() <= SINGULAR_SINE * self.l1 * self.l2 {
            return Err(KinematicsError::Singular(crate::Singularity::Elbow));
        }
        let j = self.jacobian(q);
        // Cramer's rule for the 2 × 2 system.
        Ok(Vector2::new(
            (tip_velocity.x * j.m22 - tip_velocity.y * j.m12) / det,
            (j.m11 * tip_velocity.y - j.m21 * tip_velocity.x) / det,
        ))
    }

    /// Both joints' axes (z) through the base and the elbow, and the tip, in space.
    fn screws(&self, q: &[f64; 2]) -> ([JointScrew; 2], Point3<f64>) {
        let elbow = self.elbow(q);
        let tip = self.tip(q);
        (
            [
                (Vector3::z(), Point3::origin()),
                (Vector3::z(), Point3::new(elbow.x, elbow.y, 0.0)),
            ],
            Point3::new(tip.x, tip.y, 0.0),
        )
    }

    fn solve(&self, target: &Point2<f64>, elbow: Elbow) -> Result<[f64; 2], KinematicsError> {
        all_finite(&["target x", "target y"], target.coords.as_slice())?;
        let sign = if elbow == Elbow::Down { 1.0 } else { -1.0 };
        two_link::solve(self.l1, self.l2, target.x, target.y, sign)
    }
}

/// |sin θ2| at or below which the 2R Jacobian is treated as singular.
const SINGULAR_SINE: f64 = 1e-12;

impl Arm for Planar2R {
    const JOINTS: usize = 2;
    type Joints = [f64; 2];
    type Target = Point2<f64>;
    type Configuration = Elbow;

    fn forward(&self, joints: &[f64; 2]) -> Point2<f64> {
        self.tip(joints)
    }

    /// [`Planar2R::pose`] in space: the tip at z = 0, turned about z by θ1 + θ2.
    fn tool_pose(&self, joints: &[f64; 2]) -> Isometry3<f64> {
        let pose = self.pose(joints);
        Isometry3::from_parts(
            Translation3::new(pose.translation.x, pose.translation.y, 0.0),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), pose.rotation.angle()),
        )
    }

    /// The geometric Jacobian of [`Arm::tool_pose`]'s frame (6 × 2): its rows x and y are
    /// [`Planar2R::jacobian`] (the inherent method, which `arm.jacobian(&q)` calls), z and the
    /// angular x and y are zero, the angular z is (1, 1).
    fn jacobian(&self, joints: &[f64; 2]) -> Option<Matrix6xX<f64>> {
        let (screws, tip) = self.screws(joints);
        Some(jacobian::columns(&screws, &tip))
    }

    fn jacobian_derivative(&self, joints: &[f64; 2], rates: &[f64; 2]) -> Option<Matrix6xX<f64>> {
        let (screws, tip) = self.screws(joints);
        Some(jacobian::derivative(&screws, &tip, rates))
    }

    fn inverse(&self, target: &Point2<f64>, elbow: Elbow) -> Result<[f64; 2], KinematicsError> {
        let mut q = self.solve(target, elbow)?;
        fit_or_fail(&mut q, &self.limits)?;
        Ok(q)
    }

    fn inverse_all(&self, target: &Point2<f64>) -> Solutions<[f64; 2], Elbow> {
        let mut all = Solutions::empty();
        for elbow in [Elbow::Down, Elbow::Up] {
            if let Ok(mut q) = self.solve(target, elbow) {
                let inside = fit_to_limits(&mut q, &self.limits);
                all.push(q, elbow, inside);
            }
        }
        all
    }

    fn configuration(&self, joints: &[f64; 2]) -> Elbow {
        if joints[1].sin() >= 0.0 {
            Elbow::Down
        } else {
            Elbow::Up
        }
    }

    stored_limits!();

    /// The elbow's margin |sin θ2| (stretched or folded at 0); the 2R has no other.
    fn singularity_margins(&self, joints: &[f64; 2]) -> SingularityMargins {
        SingularityMargins {
            elbow: Some(joints[1].sin().abs()),
            ..SingularityMargins::default()
        }
    }
}
