//! The thesis's PUMA 560 (Srinivasan 1994, chapter 2, after Elgazzar 1985 and Featherstone
//! 1983): joint angles θ1…θ6, the Cartesian vector R = (rx, ry, rz, r_φ, r_θ, r_ψ) and the arm
//! configuration k1, k2, k3.
//!
//! Conventions, as the thesis's equations fix them (section 2.1.1; checked numerically in the
//! tests):
//! - θ1 turns about the base Z axis, counter-clockwise, from the +Y axis: at θ1 = 0 the arm
//!   plane is the Y–Z plane, and the net shoulder offset d = d1 − d2 points along −X.
//! - θ2 is the upper arm l2's angle from the vertical, towards the arm's reach direction
//!   (−sin θ1, cos θ1, 0); θ3 is the forearm axis's angle from the upper arm, so that
//!   θ2 + θ3 is the forearm axis's angle from the vertical. The wrist centre lies at the angle
//!   θ2 + θ3′ with θ3′ = θ3 − δ, δ = asin(l0 / l3): the forearm's offset l0 tilts l3 back by δ.
//! - The tool rotation is Rz(θ1)·Rx(−(θ2 + θ3))·Rz(θ4)·Rx(−θ5)·Rz(θ6)
//!   = Rz(r_φ)·Rx(−r_θ)·Rz(r_ψ): "rotations about the Z axis, the new negative X axis and the
//!   new Z axis".
//! - The flange is l4 from the wrist centre along the tool Z axis.

use nalgebra::{Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, Vector3};

use crate::arm::{
    JointLimits, RateLimits, SingularityMargins, Solutions, check_limits, wrap_angle,
};
use crate::configuration::{Elbow, Puma560Configuration, Shoulder, Wrist};
use crate::error::{KinematicsError, all_finite, finite, non_negative, positive};
use crate::jacobian::JointScrew;
use crate::trig::{sin_cos, sin_cos_array};
use crate::two_link;
use crate::wrist::{self, Keep};

use super::{
    BendAxis, Branch, PUMA560_ACCELERATION_LIMITS, PUMA560_VELOCITY_LIMITS, PumaModel,
    chain_rotation, double, isometry, joint_axes, offset_reach, puma_arm, transpose_times, z_axis,
};

/// The thesis's link dimensions, metres, under the thesis's symbols (figures 2 to 5).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct Puma560Dimensions {
    /// l0: offset between the centrelines of the forearm's two parts (DH a3).
    pub l0: f64,
    /// l1: height of the shoulder (joint 2 axis) above the base (DH d1).
    pub l1: f64,
    /// l2: the upper arm, shoulder to elbow (DH a2).
    pub l2: f64,
    /// l3: elbow axis to wrist centre, the vector sum of the forearm's two parts
    /// (√(l0² + DH d4²)).
    pub l3: f64,
    /// l4: wrist centre to flange (DH d6).
    pub l4: f64,
    /// d1: the shoulder offset between trunk and upper arm.
    pub d1: f64,
    /// d2: the offset of the forearm from the upper arm, back towards the trunk. Only
    /// d = d1 − d2 enters the equations (DH d3).
    pub d2: f64,
}

impl Puma560Dimensions {
    /// The standard PUMA 560 (the thesis prints no dimensions). Sources:
    ///
    /// | symbol | value | source |
    /// |---|---|---|
    /// | l2 | 431.8 mm | upper arm, Craig, *Introduction to Robotics*, PUMA 560 (a2) |
    /// | l0 | 20.32 mm | forearm offset, Craig (a3) |
    /// | d1 − d2 | 149.09 mm | net shoulder offset, Craig (d3); all of it put in d1, d2 = 0 |
    /// | l3 | √(20.32² + 433.07²) mm | forearm 433.07 mm, Craig (d4), with the offset l0 |
    /// | l4 | 56.25 mm | wrist centre to flange, Fu, Gonzalez and Lee (d6) |
    /// | l1 | 671.83 mm | shoulder height with the pedestal, the classic DH set's d1 (Corke), so both PUMA models stand equally high |
    #[must_use]
    pub fn standard() -> Self {
        Self {
            l0: 0.020_32,
            l1: 0.671_83,
            l2: 0.431_8,
            l3: 0.020_32_f64.hypot(0.433_07),
            l4: 0.056_25,
            d1: 0.149_09,
            d2: 0.0,
        }
    }

    /// The net shoulder offset d = d1 − d2.
    #[must_use]
    pub fn d(&self) -> f64 {
        self.d1 - self.d2
    }

    /// δ = asin(l0 / l3): the angle between l3 and the forearm axis.
    #[must_use]
    pub fn delta(&self) -> f64 {
        (self.l0 / self.l3).asin()
    }

    fn check(&self) -> Result<(), KinematicsError> {
        non_negative("l0", self.l0)?;
        finite("l1", self.l1)?;
        positive("l2", self.l2)?;
        positive("l3", self.l3)?;
        non_negative("l4", self.l4)?;
        finite("d1", self.d1)?;
        finite("d2", self.d2)?;
        if self.l0 >= self.l3 {
            return Err(KinematicsError::InvalidDimension {
                name: "l0",
                requirement: "smaller than l3",
                value: self.l0,
            });
        }
        Ok(())
    }
}

/// The thesis's Cartesian vector R = (rx, ry, rz, r_φ, r_θ, r_ψ): the flange position and
/// the orientation angles with tool rotation Rz(r_φ)·Rx(−r_θ)·Rz(r_ψ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CartesianVector {
    /// (rx, ry, rz), metres.
    pub position: Vector3<f64>,
    /// r_φ: rotation about Z, radians.
    pub r_phi: f64,
    /// r_θ: rotation about the new −X axis, radians, in [0, π] as direct kinematics gives it.
    pub r_theta: f64,
    /// r_ψ: rotation about the new Z axis, radians.
    pub r_psi: f64,
}

impl CartesianVector {
    /// The vector of a pose, with r_θ ∈ [0, π]. Where sin r_θ = 0 (to
    /// [`WRIST_SINGULAR_SINE`](crate::WRIST_SINGULAR_SINE)) only r_φ ± r_ψ is defined: as in the thesis, r_ψ is set to zero
    /// and r_φ carries the rotation.
    #[must_use]
    pub fn from_isometry(pose: &Isometry3<f64>) -> Self {
        Self::from_parts(
            pose.rotation.to_rotation_matrix().matrix(),
            pose.translation.vector,
        )
    }

    pub(crate) fn from_parts(rotation: &Matrix3<f64>, position: Vector3<f64>) -> Self {
        let [r_phi, r_theta, r_psi] = wrist::decompose(rotation, Keep::Last(0.0));
        Self {
            position,
            r_phi,
            r_theta,
            r_psi,
        }
    }

    /// Rz(r_φ)·Rx(−r_θ)·Rz(r_ψ).
    #[must_use]
    pub fn rotation(&self) -> Matrix3<f64> {
        let (sa, ca) = self.r_phi.sin_cos();
        let (sb, cb) = self.r_theta.sin_cos();
        let (sc, cc) = self.r_psi.sin_cos();
        wrist::compose(sa, ca, sb, cb, sc, cc)
    }

    /// The pose this vector describes.
    #[must_use]
    pub fn to_isometry(&self) -> Isometry3<f64> {
        isometry(self.rotation(), self.position)
    }
}

/// The PUMA 560 of the thesis, with its dimensions and joint limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Puma560 {
    dims: Puma560Dimensions,
    d: f64,
    cos_delta: f64,
    sin_delta: f64,
    delta: f64,
    limits: [JointLimits; 6],
    rates: RateLimits<6>,
}

/// The joint limits of the real PUMA 560 (the classic DH set's) in the thesis's angles:
/// θᵗ = θᴰᴴ − offset, offsets (−90°, 90°, −90°, 0, 0, 90°) as in [`super::mapping`].
const THESIS_LIMITS_DEGREES: [(f64, f64); 6] = [
    (-70.0, 250.0),
    (-135.0, 135.0),
    (-135.0, 135.0),
    (-110.0, 170.0),
    (-100.0, 100.0),
    (-356.0, 176.0),
];

impl Puma560 {
    /// The standard PUMA 560: [`Puma560Dimensions::standard`], with the real arm's joint limits
    /// and its velocity and acceleration limits
    /// ([`PUMA560_VELOCITY_LIMITS`](crate::PUMA560_VELOCITY_LIMITS),
    /// [`PUMA560_ACCELERATION_LIMITS`](crate::PUMA560_ACCELERATION_LIMITS)).
    #[must_use]
    pub fn standard() -> Self {
        let limits = THESIS_LIMITS_DEGREES.map(|(lo, hi)| JointLimits::from_degrees(lo, hi));
        Self {
            limits,
            rates: RateLimits {
                velocity: PUMA560_VELOCITY_LIMITS,
                acceleration: PUMA560_ACCELERATION_LIMITS,
            },
            ..Self::from_valid(Puma560Dimensions::standard())
        }
    }

    /// The arm of dimensions already checked.
    fn from_valid(dims: Puma560Dimensions) -> Self {
        let delta = dims.delta();
        Self {
            dims,
            d: dims.d(),
            cos_delta: delta.cos(),
            sin_delta: delta.sin(),
            delta,
            limits: [JointLimits::FULL_TURN; 6],
            rates: RateLimits::NONE,
        }
    }

    /// An arm of the given dimensions, every joint free over one turn, [−π, π], with no
    /// velocity or acceleration limits.
    ///
    /// # Errors
    /// [`KinematicsError::InvalidDimension`] or [`KinematicsError::NonFinite`] for a bad
    /// dimension (l2, l3 positive; l0, l4 non-negative; l0 < l3).
    pub fn new(dims: Puma560Dimensions) -> Result<Self, KinematicsError> {
        dims.check()?;
        Ok(Self::from_valid(dims))
    }

    /// The same arm with other joint limits (radians, thesis angles).
    ///
    /// # Errors
    /// [`KinematicsError::InvalidLimits`] for a lower limit above its upper limit.
    pub fn with_limits(mut self, limits: [JointLimits; 6]) -> Result<Self, KinematicsError> {
        check_limits(&limits)?;
        self.limits = limits;
        Ok(self)
    }

    /// The same arm with every joint limited to one turn, [−π, π] (what [`Puma560::new`]
    /// gives): joint angles come out as principal values. The velocity and acceleration
    /// limits stay as they are.
    #[must_use]
    pub fn with_one_turn_limits(mut self) -> Self {
        self.limits = [JointLimits::FULL_TURN; 6];
        self
    }

    crate::arm::rate_limit_setters!(6);

    /// How far `q` is from the arm's three singularities: the shoulder's margin is |Wb|, the
    /// wrist centre's horizontal offset in the arm plane (0 where θ1 is undetermined; the
    /// boundary between k1 = ±1), over l2 + l3; the elbow's |sin θ3′| = |sin(θ3 − δ)| (0
    /// stretched or folded; the boundary between k2 = ±1); the wrist's |sin θ5| (the boundary
    /// between k3 = ±1).
    #[must_use]
    pub fn singularity_margins(&self, q: &[f64; 6]) -> SingularityMargins {
        let (s, c) = sin_cos_array([q[1], q[1] + q[2], q[2] - self.delta, q[4]]);
        let (_, wb) = self.wrist_in_arm_plane(s[0], c[0], s[1], c[1]);
        SingularityMargins {
            shoulder: Some(wb.abs() / (self.dims.l2 + self.dims.l3)),
            elbow: Some(s[2].abs()),
            wrist: Some(s[3].abs()),
        }
    }

    /// The dimensions.
    #[must_use]
    pub fn dimensions(&self) -> &Puma560Dimensions {
        &self.dims
    }

    /// (Wa, Wb): the wrist centre relative to the shoulder in the arm plane, vertical and
    /// horizontal (the thesis's section 2.1.2.2), from sin and cos of θ2 and θ2 + θ3.
    #[inline]
    fn wrist_in_arm_plane(&self, s2: f64, c2: f64, s23: f64, c23: f64) -> (f64, f64) {
        // θ2 + θ3′ = θ2 + θ3 − δ.
        let c = c23 * self.cos_delta + s23 * self.sin_delta;
        let s = s23 * self.cos_delta - c23 * self.sin_delta;
        (
            self.dims.l2 * c2 + self.dims.l3 * c,
            self.dims.l2 * s2 + self.dims.l3 * s,
        )
    }

    fn arm_plane(&self, q: &[f64; 6]) -> (f64, f64) {
        let (s2, c2) = sin_cos(q[1]);
        let (s23, c23) = sin_cos(q[1] + q[2]);
        self.wrist_in_arm_plane(s2, c2, s23, c23)
    }

    /// Rotation and flange position (eqs 5 to 7).
    #[inline]
    fn forward_parts(&self, q: &[f64; 6]) -> (UnitQuaternion<f64>, Vector3<f64>) {
        let (s, c) = sin_cos_array([
            0.5 * q[0],
            q[1],
            0.5 * (q[1] + q[2]),
            0.5 * q[3],
            0.5 * q[4],
            0.5 * q[5],
        ]);
        let half = |i: usize| (s[i], c[i]);
        let rotation = chain_rotation(BendAxis::X, half(0), half(2), half(3), half(4), half(5));
        let (s1, c1) = double(half(0));
        let (s23, c23) = double(half(2));
        let (wa, wb) = self.wrist_in_arm_plane(s[1], c[1], s23, c23);
        let z = z_axis(&rotation);
        let (l4, d) = (self.dims.l4, self.d);
        let p = Vector3::new(
            -wb * s1 - d * c1 + l4 * z.x,
            wb * c1 - d * s1 + l4 * z.y,
            wa + self.dims.l1 + l4 * z.z,
        );
        (rotation, p)
    }

    /// Forward kinematics: the flange pose.
    #[must_use]
    pub fn forward(&self, q: &[f64; 6]) -> Isometry3<f64> {
        let (rotation, p) = self.forward_parts(q);
        Isometry3::from_parts(Translation3::from(p), rotation)
    }

    /// The thesis's direct kinematics (section 2.1.2): the Cartesian vector (eqs 1 to 7, with
    /// r_ψ = 0 where sin r_θ = 0) and the arm configuration (section 2.1.2.3).
    #[must_use]
    pub fn direct(&self, q: &[f64; 6]) -> (CartesianVector, Puma560Configuration) {
        let (rotation, p) = self.forward_parts(q);
        let r = rotation.to_rotation_matrix();
        (
            CartesianVector::from_parts(r.matrix(), p),
            self.configuration(q),
        )
    }

    /// The wrist centre w1 (the thesis's section 2.1.3).
    #[must_use]
    pub fn wrist_centre(&self, q: &[f64; 6]) -> Vector3<f64> {
        let (s1, c1) = sin_cos(q[0]);
        let (wa, wb) = self.arm_plane(q);
        Vector3::new(
            -wb * s1 - self.d * c1,
            wb * c1 - self.d * s1,
            wa + self.dims.l1,
        )
    }

    /// The joints' axes, each through a point on it (the base origin, the shoulder l1 above
    /// it, the elbow l2 from the shoulder in the arm plane, the wrist centre for the three
    /// wrist joints), and the flange, l4 past the wrist centre along the last axis.
    fn screws(&self, q: &[f64; 6]) -> ([JointScrew; 6], Point3<f64>) {
        let z = joint_axes(BendAxis::X, q);
        let l = &self.dims;
        let (s1, c1) = sin_cos(q[0]);
        let (s2, c2) = sin_cos(q[1]);
        let shoulder = Point3::new(0.0, 0.0, l.l1);
        let elbow = Point3::new(-l.l2 * s2 * s1, l.l2 * s2 * c1, l.l1 + l.l2 * c2);
        let wrist = Point3::from(self.wrist_centre(q));
        super::puma_screws(&z, shoulder, elbow, wrist, l.l4)
    }

    /// The arm configuration of a joint vector (section 2.1.2.3): k1 = +1 if Wb ≥ 0; k2 = +1
    /// if k1·θ3′ ≥ 0, θ3′ = θ3 − δ taken in (−π, π] (the thesis's table I prints θ3: the
    /// elbow's side of the shoulder–wrist line is θ3′'s sign, which differs from θ3's for
    /// 0 < θ3 < δ); k3 = +1 if θ5 ≥ 0, θ5 in (−π, π].
    #[must_use]
    pub fn configuration(&self, q: &[f64; 6]) -> Puma560Configuration {
        let (_, wb) = self.arm_plane(q);
        let shoulder = if wb >= 0.0 {
            Shoulder::Left
        } else {
            Shoulder::Right
        };
        let k1 = if wb >= 0.0 { 1.0 } else { -1.0 };
        let elbow = if k1 * (q[2] - self.delta).sin() >= 0.0 {
            Elbow::Up
        } else {
            Elbow::Down
        };
        let wrist = if q[4].sin() >= 0.0 {
            Wrist::NoFlip
        } else {
            Wrist::Flip
        };
        Puma560Configuration::new(shoulder, elbow, wrist)
    }

    /// Inverse kinematics (eqs 8 to 15) in the given configuration. At a wrist singularity
    /// (|sin θ5| ≤ [`WRIST_SINGULAR_SINE`](crate::WRIST_SINGULAR_SINE)) θ4 is set to 0 and θ6 absorbs the rotation; see
    /// [`Puma560::inverse_keeping_theta4`].
    ///
    /// # Errors
    /// Non-finite pose; [`KinematicsError::Unreachable`] (|cos θ3′| > 1, the thesis's
    /// "unobtainable" position, or the wrist centre inside the shoulder-offset cylinder);
    /// [`KinematicsError::OutOfLimits`].
    pub fn inverse(
        &self,
        pose: &Isometry3<f64>,
        config: Puma560Configuration,
    ) -> Result<[f64; 6], KinematicsError> {
        self.inverse_keeping_theta4(pose, config, 0.0)
    }

    /// [`Puma560::inverse`], keeping θ4 = `theta4` at a wrist singularity (so that a path
    /// through it does not jerk θ4): θ6 takes the rest.
    ///
    /// # Errors
    /// As [`Puma560::inverse`], and a non-finite `theta4`.
    pub fn inverse_keeping_theta4(
        &self,
        pose: &Isometry3<f64>,
        config: Puma560Configuration,
        theta4: f64,
    ) -> Result<[f64; 6], KinematicsError> {
        super::inverse(self, pose, config, theta4)
    }

    /// Inverse kinematics from the thesis's Cartesian vector.
    ///
    /// # Errors
    /// As [`Puma560::inverse`].
    pub fn inverse_vector(
        &self,
        vector: &CartesianVector,
        config: Puma560Configuration,
    ) -> Result<[f64; 6], KinematicsError> {
        all_finite(&["rx", "ry", "rz"], vector.position.as_slice())?;
        all_finite(
            &["r_phi", "r_theta", "r_psi"],
            &[vector.r_phi, vector.r_theta, vector.r_psi],
        )?;
        self.inverse(&vector.to_isometry(), config)
    }

    /// All eight solutions (fewer at a boundary of the workspace, none if unreachable), in the
    /// order of [`Puma560Configuration::ALL`], each flagged for the joint limits.
    #[must_use]
    pub fn inverse_all(&self, pose: &Isometry3<f64>) -> Solutions<[f64; 6], Puma560Configuration> {
        super::inverse_all(self, pose)
    }
}

impl PumaModel for Puma560 {
    fn branch(
        &self,
        r: &Matrix3<f64>,
        p: &Vector3<f64>,
        k1: f64,
        k2: f64,
        keep: f64,
    ) -> Result<Branch, KinematicsError> {
        // The wrist centre w1 = r − l4 (section 2.1.3).
        let w1 = p - self.dims.l4 * r.column(2);
        // θ1 (eq 8): w1 = (−Wb s1 − d c1, Wb c1 − d s1) solved for (c1, s1), Wb = k1 l,
        // l = √(w1x² + w1y² − d²); the same angle as θ1 = atan2(−k1 w1x, k1 w1y) − k1
        // atan2(d, l), without the two arctangents.
        let d = self.d;
        let (rho2, l) = offset_reach(w1.x, w1.y, d)?;
        let wb = k1 * l;
        let (cx, sy) = (wb * w1.y - d * w1.x, -wb * w1.x - d * w1.y);
        let inverse = 1.0 / rho2;
        let (c1, s1) = (cx * inverse, sy * inverse);
        // θ2 and θ3′ (eqs 9 to 11): in the arm plane with x = Wa (vertical) and y = Wb, the
        // first angle is θ2 and the relative one θ3′ (eq 9 is its cosine), sin θ3′ of sign
        // k1 k2 (eq 10 and the γ of eq 11).
        let elbow = two_link::solve_unresolved(
            self.dims.l2,
            self.dims.l3,
            w1.z - self.dims.l1,
            wb,
            k1 * k2,
        )?;
        // θ2 + θ3 = θ2 + θ3′ + δ.
        let (s23, c23) = elbow.total(self.sin_delta, self.cos_delta);
        // The wrist (eqs 12 to 15): Rz(θ4)·Rx(−θ5)·Rz(θ6) = Aᵀ·R with A = Rz(θ1)·Rx(−θ23),
        // by columns.
        let arm = [
            [c1, s1, 0.0],
            [-s1 * c23, c1 * c23, -s23],
            [-s1 * s23, c1 * s23, c23],
        ];
        let wrist = wrist::arguments(&transpose_times(arm, r), Keep::First(keep));
        Ok(Branch::new((sy, cx), &elbow, wrist))
    }

    fn wrist_first(&self, theta4: f64) -> f64 {
        theta4
    }

    fn joints(&self, [t1, t2, e, a, b, c]: [f64; 6]) -> [f64; 6] {
        [t1, t2, wrap_angle(e + self.delta), a, b, c]
    }

    fn joint_limits(&self) -> &[JointLimits; 6] {
        &self.limits
    }
}

puma_arm!(Puma560);
