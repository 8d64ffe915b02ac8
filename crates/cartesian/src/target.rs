//! How a path pose becomes an arm's inverse-kinematics target, and how far a reached target
//! is from a pose.

use nalgebra::{Isometry3, Point2, Point3, UnitQuaternion, Vector3};

use knotpath_kinematics::{rotation_angle, rotation_vector};

use crate::error::CartesianError;
use crate::path::CartesianPath;

/// Heights |z| up to this (metres) count as the plane z = 0 of a planar arm: rounding residue
/// of a path computed in 3D.
pub const PLANE_TOLERANCE: f64 = 1e-9;

/// How far a reached pose is from the desired one.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Deviation {
    /// Euclidean distance of the positions, metres.
    pub position: f64,
    /// Angle of the rotation between the orientations, rad (0 for arms that do not control
    /// orientation).
    pub orientation: f64,
}

impl Deviation {
    /// The larger of each component; NaN if either is NaN (a deviation that could not be
    /// measured is never taken for a small one).
    #[must_use]
    pub fn max(self, other: Self) -> Self {
        Self {
            position: nan_max(self.position, other.position),
            orientation: nan_max(self.orientation, other.orientation),
        }
    }

    /// Whether both components are within the bounds (inclusive).
    #[must_use]
    pub fn within(&self, position: f64, orientation: f64) -> bool {
        self.position <= position && self.orientation <= orientation
    }
}

/// How far a reached pose is from the desired one, as vectors: the smooth quantities whose
/// norms are a [`Deviation`] (a norm has a kink where it is zero; its vector does not, which
/// is what a bound between samples needs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ErrorVectors {
    /// Reached minus desired position, metres.
    pub position: Vector3<f64>,
    /// The rotation vector (axis times angle) of reached · desired⁻¹, rad; zero for arms that
    /// do not control orientation.
    pub rotation: Vector3<f64>,
}

impl ErrorVectors {
    /// Their norms.
    #[must_use]
    pub fn deviation(&self) -> Deviation {
        Deviation {
            position: self.position.norm(),
            orientation: self.rotation.norm(),
        }
    }
}

/// The larger of two numbers, NaN if either is NaN.
pub(crate) fn nan_max(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

/// The path's pose at `t` as a target of type `T` compares with it: the whole pose for an
/// oriented target, the position alone (and the identity rotation, which such a target
/// ignores) for a point, so that no orientation is computed that nothing reads.
#[inline]
pub(crate) fn compared_pose<T: TaskTarget, P: CartesianPath + ?Sized>(
    path: &P,
    t: f64,
) -> Isometry3<f64> {
    if T::ORIENTED {
        path.pose(t)
    } else {
        Isometry3::from_parts(path.position(t).into(), UnitQuaternion::identity())
    }
}

/// An arm's inverse-kinematics target as the Cartesian crate sees it: built from a path pose,
/// compared with one. Implemented for the targets of the kinematics crate's arms: a full pose
/// (`Isometry3`, the PUMA 560), a point in space (`Point3`, the SIR-1) and a point in the
/// plane (`Point2`, the planar 2R).
///
/// The deviation is frame-invariant: the Euclidean distance and the rotation angle (the
/// thesis sums absolute differences of coordinates and of orientation angles instead; that
/// sum depends on the frame and wraps at ±π).
pub trait TaskTarget: Sized {
    /// Whether the target fixes the orientation. A target that does not must not read the
    /// rotation of the poses it is built from or compared with: the dense checks pass the
    /// path's position with the identity rotation.
    const ORIENTED: bool;

    /// The rows of the geometric Jacobian (`Arm::jacobian`: the tool point's linear velocity
    /// x, y, z, then the angular velocity x, y, z) that the target fixes, so the rows a joint
    /// motion must match to follow a path: all six for a pose, the position's three for a
    /// point in space, x and y for a point in the plane. The default is all six for an
    /// oriented target, the three position rows otherwise.
    const TASK_ROWS: &'static [usize] = if Self::ORIENTED {
        &[0, 1, 2, 3, 4, 5]
    } else {
        &[0, 1, 2]
    };

    /// The target for a path pose at `time`.
    ///
    /// # Errors
    /// [`CartesianError::OffPlane`] for a planar target off z = 0.
    fn from_pose(pose: &Isometry3<f64>, time: f64) -> Result<Self, CartesianError>;

    /// How far this (reached) target is from `pose`.
    fn deviation(&self, pose: &Isometry3<f64>) -> Deviation;

    /// The same as vectors ([`ErrorVectors`]): their norms are [`TaskTarget::deviation`].
    fn error(&self, pose: &Isometry3<f64>) -> ErrorVectors;
}

impl TaskTarget for Isometry3<f64> {
    const ORIENTED: bool = true;

    fn from_pose(pose: &Isometry3<f64>, _time: f64) -> Result<Self, CartesianError> {
        Ok(*pose)
    }

    fn deviation(&self, pose: &Isometry3<f64>) -> Deviation {
        Deviation {
            position: (self.translation.vector - pose.translation.vector).norm(),
            orientation: rotation_angle(&(pose.rotation * self.rotation.inverse())),
        }
    }

    fn error(&self, pose: &Isometry3<f64>) -> ErrorVectors {
        ErrorVectors {
            position: self.translation.vector - pose.translation.vector,
            rotation: rotation_vector(&(self.rotation * pose.rotation.inverse())),
        }
    }
}

impl TaskTarget for Point3<f64> {
    const ORIENTED: bool = false;

    fn from_pose(pose: &Isometry3<f64>, _time: f64) -> Result<Self, CartesianError> {
        Ok(Point3::from(pose.translation.vector))
    }

    fn deviation(&self, pose: &Isometry3<f64>) -> Deviation {
        Deviation {
            position: (self.coords - pose.translation.vector).norm(),
            orientation: 0.0,
        }
    }

    fn error(&self, pose: &Isometry3<f64>) -> ErrorVectors {
        ErrorVectors {
            position: self.coords - pose.translation.vector,
            rotation: Vector3::zeros(),
        }
    }
}

impl TaskTarget for Point2<f64> {
    const ORIENTED: bool = false;
    /// x and y: the plane's; the height and the turn about z are not fixed.
    const TASK_ROWS: &'static [usize] = &[0, 1];

    fn from_pose(pose: &Isometry3<f64>, time: f64) -> Result<Self, CartesianError> {
        let p = pose.translation.vector;
        if p.z.abs() > PLANE_TOLERANCE {
            return Err(CartesianError::OffPlane { time, z: p.z });
        }
        Ok(Point2::new(p.x, p.y))
    }

    fn deviation(&self, pose: &Isometry3<f64>) -> Deviation {
        let p = pose.translation.vector;
        Deviation {
            position: (self.x - p.x).hypot(self.y - p.y),
            orientation: 0.0,
        }
    }

    /// In the plane: the height of the pose (zero on a planar path) is not an error.
    fn error(&self, pose: &Isometry3<f64>) -> ErrorVectors {
        let p = pose.translation.vector;
        ErrorVectors {
            position: Vector3::new(self.x - p.x, self.y - p.y, 0.0),
            rotation: Vector3::zeros(),
        }
    }
}
