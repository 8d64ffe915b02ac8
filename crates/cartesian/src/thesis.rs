//! The thesis's test case (section 4.3): the cycloid of section 4.3.1 on the PUMA 560 in the
//! righty / elbow up / flip configuration of Table III, with every value the thesis leaves
//! out chosen here, in one place. The reconstruction is documented in `docs/errata.md` and
//! `docs/cartesian.md`.
//!
//! The fixtures are reached through this module (`knotpath_cartesian::thesis::…`); the path
//! type [`ThesisCycloid`] is a path like any other and is also at the crate root.
//!
//! ```
//! use knotpath_cartesian::thesis::{THESIS_SEGMENTATION, THESIS_TOLERANCES, thesis_settings};
//! use knotpath_cartesian::Segmentation;
//!
//! assert_eq!(THESIS_TOLERANCES.position, 1e-5);
//! assert_eq!(thesis_settings().segmentation, Segmentation::given(THESIS_SEGMENTATION));
//! ```

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, TAU};

use knotpath_kinematics::trig::{sin_cos, sin_cos_array};
use knotpath_kinematics::{Elbow, Puma560, Puma560Configuration, Shoulder, Wrist};
use nalgebra::{Point3, Quaternion, UnitQuaternion, Vector3};

use crate::error::{CartesianError, interval, positive};
use crate::options::{Segmentation, SegmentationTolerances, Settings, Tolerances};
use crate::path::{AngularState, CartesianPath, PathState, clamp_time};

/// Ts: the thesis's path starts at t = 0.01 s, off the cycloid's cusp at t = 0.
pub const THESIS_START_TIME: f64 = 0.01;

/// Tg: the path ends at t = 1 s, on the cusp that closes the first arch (θ = 2π).
pub const THESIS_END_TIME: f64 = 1.0;

/// The cycloid's scale, metres per unit of its formula. The thesis's formula (Px = θ − sin θ,
/// Py = 1 − cos θ) carries no unit; the only lengths it prints, H(Ts) = [40, 400, 600], are in
/// millimetres, so the formula is read in millimetres too: an arch 2π mm long and 2 mm high.
/// `docs/cartesian.md` compares this reading with 5 mm and 10 mm against Figure 8.
pub const THESIS_CYCLOID_SCALE: f64 = 0.001;

/// H(Ts), position part: [40, 400, 600] mm, the flange position at Ts in base coordinates.
pub const THESIS_START_POSITION: [f64; 3] = [0.040, 0.400, 0.600];

/// H(Ts), orientation part: (r_φ, r_θ, r_ψ) = (90°, 90°, 90°), the PUMA model's angles
/// (tool rotation Rz(r_φ)·Rx(−r_θ)·Rz(r_ψ)).
pub const THESIS_START_ANGLES: [f64; 3] = [FRAC_PI_2, FRAC_PI_2, FRAC_PI_2];

/// dr_φ/dt: the orientation law r_φ(t) = π/2 − π(t − Ts)/4 (the extraction's "π/2 − m/4",
/// in which "m" stands for πt as in its "θ(t) = 2m"), rad/s.
pub const THESIS_PHI_RATE: f64 = -FRAC_PI_4;

/// Table III: k1 = −1 (righty), k2 = +1 (elbow up), k3 = −1 (flip).
pub const THESIS_CONFIGURATION: Puma560Configuration =
    Puma560Configuration::new(Shoulder::Right, Elbow::Up, Wrist::Flip);

/// The tolerances of the thesis case (the thesis states none): position 10 µm, orientation
/// 1 mrad. Its segmentation is [`THESIS_SEGMENTATION`].
pub const THESIS_TOLERANCES: Tolerances = Tolerances::new(1e-5, 1e-3);

/// The segmentation of the thesis case (the thesis states none), chosen for a path 8 mm long
/// (the arch's length, 8 × scale): curvature ε1 = 50 m⁻¹ (the arch's curvature runs from
/// 250 m⁻¹ at its top to 7958 m⁻¹ at Ts), area tolerance E = 0.01 (N* = 26), angle band
/// ε2 = 0.01 rad around θ* = π/26. The derived defaults ([`Segmentation`]) are close to
/// these on this path (ε1 = 0.4 / 7.998 mm = 50.01 m⁻¹, ε2 = θ*/12 = 0.01007 rad), but the
/// thesis's results are computed with these.
pub const THESIS_SEGMENTATION: SegmentationTolerances = SegmentationTolerances {
    curvature: 50.0,
    polygon_area: 0.01,
    angle: 0.01,
};

/// The settings of the thesis case: [`Settings::default`] with [`THESIS_SEGMENTATION`].
#[must_use]
pub fn thesis_settings() -> Settings {
    Settings {
        segmentation: Segmentation::given(THESIS_SEGMENTATION),
        ..Settings::default()
    }
}

/// The thesis's arm: the standard PUMA 560 dimensions with every joint free over one turn,
/// [−π, π], so that joint angles come out as the principal values the thesis's Figure 8
/// plots (θ1 ≈ −3 rad; the real arm's limits would map it to θ1 + 2π).
#[must_use]
pub fn thesis_arm() -> Puma560 {
    Puma560::standard().with_one_turn_limits()
}

/// The cycloid of the thesis's section 4.3.1, placed so that it starts at H(Ts):
///
/// - P(t) = H(Ts) + s·(c(t) − c(Ts)), c(t) = (θ − sin θ, 1 − cos θ, 0), θ = 2πt, s the
///   scale;
/// - orientation Rz(r_φ(t))·Rx(−π/2)·Rz(π/2), r_φ(t) = π/2 − π(t − Ts)/4.
///
/// ```
/// use knotpath_cartesian::{CartesianPath, ThesisCycloid};
///
/// let path = ThesisCycloid::thesis();
/// let p = path.position(0.01);
/// assert!((p.x - 0.040).abs() < 1e-15 && (p.y - 0.400).abs() < 1e-15);
/// // Curvature 1/(4 s |sin(θ/2)|): 250 m⁻¹ at the top of the arch.
/// assert!((path.curvature(0.5)? - 250.0).abs() < 1e-9);
/// # Ok::<(), knotpath_cartesian::CartesianError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThesisCycloid {
    scale: f64,
    start_time: f64,
    end_time: f64,
    /// H(Ts) − s·c(Ts).
    origin: Vector3<f64>,
    start_phi: f64,
    phi_rate: f64,
    /// Rx(−r_θ)·Rz(r_ψ), the part of the orientation that does not move.
    fixed: UnitQuaternion<f64>,
}

impl ThesisCycloid {
    /// The thesis's case: [`THESIS_CYCLOID_SCALE`], [`THESIS_START_TIME`] to
    /// [`THESIS_END_TIME`], starting at H(Ts).
    #[must_use]
    pub fn thesis() -> Self {
        Self::build(THESIS_CYCLOID_SCALE, THESIS_START_TIME, THESIS_END_TIME)
    }

    /// The same cycloid at another scale (metres per unit), start time and end time, still
    /// starting at H(Ts).
    ///
    /// # Errors
    /// A non-positive or non-finite scale; a non-finite or empty interval.
    pub fn with_scale(scale: f64, start_time: f64, end_time: f64) -> Result<Self, CartesianError> {
        positive("cycloid scale", scale)?;
        interval("cycloid", start_time, end_time)?;
        Ok(Self::build(scale, start_time, end_time))
    }

    /// The cycloid of checked scale and interval, placed at H(Ts).
    fn build(scale: f64, start_time: f64, end_time: f64) -> Self {
        let [phi, theta, psi] = THESIS_START_ANGLES;
        let fixed = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), -theta)
            * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), psi);
        let (c, _, _) = unit_cycloid(start_time);
        Self {
            scale,
            start_time,
            end_time,
            origin: Vector3::from(THESIS_START_POSITION) - scale * c,
            start_phi: phi,
            phi_rate: THESIS_PHI_RATE,
            fixed,
        }
    }

    /// The scale, metres per unit.
    #[must_use]
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The closed-form curvature 1/(4s|sin(θ/2)|), 1/m (infinite at the cusps).
    #[must_use]
    pub fn closed_form_curvature(&self, t: f64) -> f64 {
        let t = clamp_time(t, self.start_time, self.end_time);
        1.0 / (4.0 * self.scale * (0.5 * TAU * t).sin().abs())
    }

    /// r_φ(t), rad.
    #[must_use]
    pub fn phi(&self, t: f64) -> f64 {
        let t = clamp_time(t, self.start_time, self.end_time);
        self.start_phi + self.phi_rate * (t - self.start_time)
    }
}

/// c(t) = (θ − sin θ, 1 − cos θ, 0) and its first two derivatives in t, θ = 2πt.
#[inline]
fn unit_cycloid(t: f64) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    let theta = TAU * t;
    // 1 − cos θ = 2 sin²(θ/2), without the cancellation near the cusps.
    let ([s, half], [c, _]) = sin_cos_array([theta, 0.5 * theta]);
    (
        Vector3::new(theta - s, 2.0 * half * half, 0.0),
        Vector3::new(TAU * 2.0 * half * half, TAU * s, 0.0),
        Vector3::new(TAU * TAU * s, TAU * TAU * c, 0.0),
    )
}

impl CartesianPath for ThesisCycloid {
    fn start_time(&self) -> f64 {
        self.start_time
    }

    fn end_time(&self) -> f64 {
        self.end_time
    }

    fn state(&self, t: f64) -> PathState {
        let t = clamp_time(t, self.start_time, self.end_time);
        let (c, dc, ddc) = unit_cycloid(t);
        PathState {
            position: Point3::from(self.origin + self.scale * c),
            velocity: self.scale * dc,
            acceleration: self.scale * ddc,
        }
    }

    fn orientation(&self, t: f64) -> UnitQuaternion<f64> {
        // Rz(φ) = (cos φ/2, 0, 0, sin φ/2), as nalgebra's from_axis_angle builds it.
        let (s, c) = sin_cos(0.5 * self.phi(t));
        UnitQuaternion::new_unchecked(Quaternion::new(c, 0.0, 0.0, s)) * self.fixed
    }

    /// ω = dr_φ/dt about Z ([`THESIS_PHI_RATE`] on the thesis's path), α = 0: the
    /// orientation Rz(r_φ(t))·(fixed) turns about the base Z axis at a constant rate (held, as
    /// the cycloid's velocity is, outside [Ts, Tg]).
    fn angular_state(&self, _t: f64) -> Option<AngularState> {
        Some(AngularState {
            velocity: Vector3::new(0.0, 0.0, self.phi_rate),
            acceleration: Vector3::zeros(),
        })
    }

    /// P(t) alone, without the derivatives.
    fn position(&self, t: f64) -> Point3<f64> {
        let theta = TAU * clamp_time(t, self.start_time, self.end_time);
        let ([s, half], _) = sin_cos_array([theta, 0.5 * theta]);
        let c = Vector3::new(theta - s, 2.0 * half * half, 0.0);
        Point3::from(self.origin + self.scale * c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn position_alone_is_the_state_position() {
        let path = ThesisCycloid::thesis();
        for k in 0..=100 {
            let t = 0.01 + 0.0099 * f64::from(k);
            let a = path.position(t);
            let b = path.state(t).position;
            assert!((a - b).norm() <= 1e-18, "{t}");
        }
    }

    #[test]
    fn thesis_arm_has_one_turn_limits() {
        let arm = thesis_arm();
        for l in knotpath_kinematics::Arm::limits(&arm) {
            assert_eq!(*l, knotpath_kinematics::JointLimits::FULL_TURN);
        }
    }
}
