//! Poses as the arms' closed forms use them: a rotation matrix and a position, checked finite
//! on the way in, an `Isometry3` on the way out.

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};

use crate::error::{KinematicsError, all_finite};

/// An isometry from a rotation matrix known to be orthonormal (to rounding) and a position.
#[inline]
pub(crate) fn isometry(rotation: Matrix3<f64>, position: Vector3<f64>) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::from(position),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(rotation)),
    )
}

/// The pose's rotation matrix and position, after checking that both are finite.
pub(crate) fn pose_parts(
    pose: &Isometry3<f64>,
) -> Result<(Matrix3<f64>, Vector3<f64>), KinematicsError> {
    let p = pose.translation.vector;
    all_finite(&["pose x", "pose y", "pose z"], p.as_slice())?;
    let q = pose.rotation.quaternion();
    all_finite(
        &[
            "pose quaternion i",
            "pose quaternion j",
            "pose quaternion k",
            "pose quaternion w",
        ],
        q.coords.as_slice(),
    )?;
    Ok((*pose.rotation.to_rotation_matrix().matrix(), p))
}

/// The rotation vector (axis times angle, the angle in [0, π]) of a unit quaternion, as
/// nalgebra's `scaled_axis` (the angle 2·atan2(|v|, |w|), the axis v/|v| turned to w ≥ 0) with
/// the crate's arctangent kernel ([`atan2`](crate::trig::atan2)); zero for the identity.
///
/// ```
/// use nalgebra::{UnitQuaternion, Vector3};
/// let q = UnitQuaternion::from_scaled_axis(Vector3::new(0.1, -0.2, 0.3));
/// let v = knotpath_kinematics::rotation_vector(&q);
/// assert!((v - Vector3::new(0.1, -0.2, 0.3)).norm() < 1e-16);
/// ```
#[must_use]
#[inline]
pub fn rotation_vector(rotation: &UnitQuaternion<f64>) -> Vector3<f64> {
    let q = rotation.quaternion();
    let v = if q.w >= 0.0 { q.imag() } else { -q.imag() };
    let sine = v.norm();
    if sine == 0.0 {
        return Vector3::zeros();
    }
    v * (2.0 * crate::trig::atan2(sine, q.w.abs()) / sine)
}

/// The angle of a unit quaternion's rotation, in [0, π]: 2·atan2(|v|, |w|) (as nalgebra's
/// `angle`, with the crate's arctangent kernel), the norm of [`rotation_vector`].
///
/// ```
/// use nalgebra::{UnitQuaternion, Vector3};
/// let q = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 1e-9);
/// assert!((knotpath_kinematics::rotation_angle(&q) - 1e-9).abs() < 1e-24);
/// ```
#[must_use]
#[inline]
pub fn rotation_angle(rotation: &UnitQuaternion<f64>) -> f64 {
    let q = rotation.quaternion();
    2.0 * crate::trig::atan2(q.imag().norm(), q.w.abs())
}

#[cfg(test)]
mod tests {
    use super::*;

    use knotpath_testkit::Lcg;
    use nalgebra::Quaternion;

    #[test]
    fn rotation_vector_and_angle_agree_with_nalgebra_to_rounding() {
        let mut rng = Lcg::new(29);
        for k in 0..100_000 {
            // Random unit quaternions, a tenth of them within 1e-6 rad of the identity.
            let scale = if k % 10 == 0 { 1e-6 } else { 1.0 };
            let q = UnitQuaternion::from_quaternion(Quaternion::new(
                if k % 10 == 0 {
                    1.0
                } else {
                    rng.uniform(-1.0, 1.0)
                },
                scale * rng.uniform(-1.0, 1.0),
                scale * rng.uniform(-1.0, 1.0),
                scale * rng.uniform(-1.0, 1.0),
            ));
            let (v, reference) = (rotation_vector(&q), q.scaled_axis());
            // Both are angle·axis with the angle in [0, π]: the kernel's arctangent is within
            // 1.5 ulps, the axis normalisation within a few ulps of each component.
            let bound = 1e-15 * reference.norm().max(1e-300);
            assert!(
                (v - reference).norm() <= bound,
                "{q:?}: {v:?} vs {reference:?}"
            );
            let angle = rotation_angle(&q);
            assert!(
                (angle - q.angle()).abs() <= 1e-15 * q.angle().max(1e-300),
                "{q:?}"
            );
        }
        assert_eq!(
            rotation_vector(&UnitQuaternion::identity()),
            Vector3::zeros()
        );
        assert_eq!(rotation_angle(&UnitQuaternion::identity()), 0.0);
    }
}
