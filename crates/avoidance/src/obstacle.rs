//! The obstacle: a cube, and the sphere that encloses it, which is what the paper plans
//! against (section 6: "for any cube in the work area, we can always find a sphere to cover
//! it completely").

use nalgebra::{Point3, UnitQuaternion};

use crate::distance::{segment_cube_signed_distance, segment_point_distance};
use crate::error::{AvoidanceError, finite, positive};

/// A sphere: centre and radius (m).
///
/// With the `serde` feature: `{"centre": [x, y, z], "radius": R}`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct Sphere {
    /// The centre.
    pub centre: Point3<f64>,
    /// The radius R.
    pub radius: f64,
}

impl Sphere {
    /// D: the distance of the centre from the base z axis.
    #[must_use]
    pub fn axis_distance(&self) -> f64 {
        self.centre.x.hypot(self.centre.y)
    }

    /// The azimuth of the centre about the base z axis, from +x (the θ1 at which the arm's
    /// plane passes through the centre).
    #[must_use]
    pub fn azimuth(&self) -> f64 {
        self.centre.y.atan2(self.centre.x)
    }

    /// The signed clearance of the segment [a, b]: its distance from the centre minus R
    /// (negative inside).
    #[must_use]
    pub fn clearance(&self, a: &Point3<f64>, b: &Point3<f64>) -> f64 {
        segment_point_distance(a, b, &self.centre) - self.radius
    }

    /// The same sphere with the radius grown by `margin`.
    #[must_use]
    pub fn grown(&self, margin: f64) -> Self {
        Self {
            centre: self.centre,
            radius: self.radius + margin,
        }
    }
}

/// A cube: centre, half the edge length (m) and orientation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cube {
    centre: Point3<f64>,
    half_edge: f64,
    rotation: UnitQuaternion<f64>,
}

impl Cube {
    /// An axis-aligned cube of edge `edge` (m) centred at `centre`.
    ///
    /// # Errors
    /// A non-finite centre or an edge that is not positive.
    pub fn new(centre: Point3<f64>, edge: f64) -> Result<Self, AvoidanceError> {
        for (name, value) in ["cube centre x", "cube centre y", "cube centre z"]
            .into_iter()
            .zip(centre.coords.iter())
        {
            finite(name, *value)?;
        }
        let edge = positive("cube edge", edge)?;
        Ok(Self {
            centre,
            half_edge: 0.5 * edge,
            rotation: UnitQuaternion::identity(),
        })
    }

    /// The same cube turned by `rotation` about its centre (its axes are the rotated x, y, z).
    /// The quaternion is normalised again, so one built with `new_unchecked` from a
    /// non-unit quaternion still rotates.
    ///
    /// # Errors
    /// A rotation with non-finite components, or of zero norm.
    pub fn with_rotation(mut self, rotation: UnitQuaternion<f64>) -> Result<Self, AvoidanceError> {
        for (name, value) in ["rotation i", "rotation j", "rotation k", "rotation w"]
            .into_iter()
            .zip(rotation.coords.iter())
        {
            finite(name, *value)?;
        }
        let norm = rotation.coords.norm();
        positive("rotation norm", norm)?;
        self.rotation = UnitQuaternion::new_unchecked(rotation.into_inner() / norm);
        Ok(self)
    }

    /// The centre.
    #[must_use]
    pub fn centre(&self) -> Point3<f64> {
        self.centre
    }

    /// The edge length.
    #[must_use]
    pub fn edge(&self) -> f64 {
        2.0 * self.half_edge
    }

    /// The orientation.
    #[must_use]
    pub fn rotation(&self) -> UnitQuaternion<f64> {
        self.rotation
    }

    /// The eight corners.
    #[must_use]
    pub fn corners(&self) -> [Point3<f64>; 8] {
        let h = self.half_edge;
        std::array::from_fn(|k| {
            let sign = |bit: usize| if k >> bit & 1 == 1 { h } else { -h };
            self.centre + self.rotation * nalgebra::Vector3::new(sign(0), sign(1), sign(2))
        })
    }

    /// The smallest sphere that encloses the cube: the circumscribed one, centred at the
    /// cube's centre with radius √3 · edge / 2.
    #[must_use]
    pub fn enclosing_sphere(&self) -> Sphere {
        Sphere {
            centre: self.centre,
            radius: 3_f64.sqrt() * self.half_edge,
        }
    }

    /// The signed clearance of the segment [a, b] to the cube: the distance when it misses,
    /// minus the depth of its deepest point when it cuts the cube.
    #[must_use]
    pub fn clearance(&self, a: &Point3<f64>, b: &Point3<f64>) -> f64 {
        let to_local = |p: &Point3<f64>| self.rotation.inverse_transform_vector(&(p - self.centre));
        segment_cube_signed_distance(&to_local(a), &to_local(b), self.half_edge)
    }
}

/// The obstacle: a cube and its enclosing sphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Obstacle {
    cube: Cube,
    sphere: Sphere,
}

impl Obstacle {
    /// The obstacle of a cube; the planner avoids its enclosing sphere.
    #[must_use]
    pub fn new(cube: Cube) -> Self {
        Self {
            sphere: cube.enclosing_sphere(),
            cube,
        }
    }

    /// The obstacle whose sphere has radius R and centre D from the base axis in the base
    /// plane on +x, (D, 0, 0): the paper's placement as reconstructed in docs/avoidance.md
    /// (the cube is axis aligned, edge 2R/√3).
    ///
    /// # Errors
    /// A non-finite D or a radius that is not positive.
    pub fn paper(distance: f64, radius: f64) -> Result<Self, AvoidanceError> {
        let distance = finite("D", distance)?;
        let radius = positive("R", radius)?;
        let cube = Cube::new(Point3::new(distance, 0.0, 0.0), 2.0 * radius / 3_f64.sqrt())?;
        Ok(Self {
            cube,
            sphere: Sphere {
                centre: cube.centre,
                radius,
            },
        })
    }

    /// The cube.
    #[must_use]
    pub fn cube(&self) -> &Cube {
        &self.cube
    }

    /// The enclosing sphere.
    #[must_use]
    pub fn sphere(&self) -> &Sphere {
        &self.sphere
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sphere_encloses_the_cube_and_touches_its_corners() {
        let cube = Cube::new(Point3::new(1.0, -2.0, 0.5), 0.8)
            .unwrap()
            .with_rotation(UnitQuaternion::from_euler_angles(0.3, -0.7, 1.1))
            .unwrap();
        let sphere = cube.enclosing_sphere();
        for corner in cube.corners() {
            assert!(((corner - sphere.centre).norm() - sphere.radius).abs() < 1e-15);
            assert!(cube.clearance(&corner, &corner).abs() < 1e-15);
        }
        let paper = Obstacle::paper(4.0, 2.0).unwrap();
        assert!((paper.cube().enclosing_sphere().radius - 2.0).abs() < 1e-15);
    }

    #[test]
    fn rotated_cube_clearance_is_measured_in_its_frame() {
        // A cube turned 45° about z: its corner (√2 h, 0, ·) points along +x.
        let cube = Cube::new(Point3::origin(), 2.0)
            .unwrap()
            .with_rotation(UnitQuaternion::from_euler_angles(
                0.0,
                0.0,
                std::f64::consts::FRAC_PI_4,
            ))
            .unwrap();
        let a = Point3::new(3.0, -5.0, 0.0);
        let b = Point3::new(3.0, 5.0, 0.0);
        assert!((cube.clearance(&a, &b) - (3.0 - 2_f64.sqrt())).abs() < 1e-15);
    }
}
