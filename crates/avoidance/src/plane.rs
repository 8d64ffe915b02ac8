//! The paper's section 7 geometry, rebuilt: the sphere seen in the plane of the arm.
//!
//! The links of the SIR-1 arm lie in the vertical plane through the base z axis at angle θ1
//! (links 2 and 3; link 1 lies on the axis). That plane is D |sin Δ| from the sphere's
//! centre, Δ = θ1 − (the centre's azimuth), and cuts the sphere in a circle of radius
//! r = √(R² − D² sin² Δ) centred at reach d = D cos Δ and the centre's height h (the paper's
//! "r² = R² − D² sin²(θ1), d = D cos(θ1)", with the centre on +x in the base plane, h = 0).
//! A link clears the sphere exactly when, in the plane, it clears that disc: the distance in
//! space is √(in-plane distance² + D² sin² Δ). So the paper reduces the 3-D problem to 2-D.
//!
//! In the plane, with reach ρ along the arm's direction and height z:
//! - the shoulder S = (0, d1) sees the centre C = (d, h) at distance D′ = √(d² + (d1 − h)²)
//!   in the direction −δ, δ = atan2(d1 − h, d) (the paper's δ = arctan(d, d1), D′ = √(d1² + d²));
//! - link 2 (direction θ2) passes L2 = D′ sin(θ2 + δ) above C (the paper's L2), the foot of
//!   the perpendicular at f2 = D′ cos(θ2 + δ) along it, and enters the disc at
//!   K2 = f2 − √(r² − L2²) (the paper's K2, with √(D′² − L2²) = f2 for an obstacle ahead);
//! - the elbow E = S + a2 (cos θ2, sin θ2) sees C at distance P = √(a2² − 2 a2 f2 + D′²) (the
//!   paper's P) in the direction β; link 3 (direction θ2 + θ3) passes L3 = P sin(θ2 + θ3 − β)
//!   above C and enters the disc at K3 = f3 − √(r² − L3²), f3 = P cos(θ2 + θ3 − β).
//!
//! The link clears the disc iff |L| ≥ r, or the chord [K, K′] (K′ = f + √(r² − L²)) misses
//! [0, a]: the paper's "L ≥ r" (link avoidance) and "K > a" (point avoidance), plus the case
//! of a disc behind the link's start (K′ < 0), which the paper, whose arm faces the
//! obstacle, leaves out. The tests check each formula against the distance in space.

use std::f64::consts::FRAC_PI_2;

use crate::error::AvoidanceError;
use crate::obstacle::Sphere;

/// How close to the circle (relative) a link's start counts as on it.
const ON_CIRCLE: f64 = 1e-12;

/// The half-width of the paper's θ1 range: the arm's plane cuts the sphere only while
/// |θ1 − azimuth| < asin(R/D) (the paper's "|θ1| ≤ arctan(√(D² − R²), R)"), near the centre's
/// azimuth (and near the opposite azimuth, where the plane's other half cuts it).
///
/// # Errors
/// [`AvoidanceError::SphereAroundAxis`] when D ≤ R: every plane cuts the sphere.
pub fn theta1_half_range(sphere: &Sphere) -> Result<f64, AvoidanceError> {
    let distance = sphere.axis_distance();
    if distance <= sphere.radius {
        return Err(AvoidanceError::SphereAroundAxis {
            distance,
            radius: sphere.radius,
        });
    }
    Ok((sphere.radius / distance).asin())
}

/// The paper's θ1min for a link at in-plane distance `link_distance` (L2 or L3) from the
/// circle's centre: the θ1 offset at which the circle's radius r(θ1) = √(R² − D² sin² Δ) has
/// shrunk to L, asin(√(R² − L²)/D) (the paper's "arctan(√(D² + L² − R²), √(R² − L²))").
/// `None` when L ≥ R (no plane offset needed) or D ≤ R.
///
/// The formula holds L fixed, but L itself depends on θ1 (through d = D cos Δ): it is one
/// step of a fixed-point iteration whose fixed point is the exact offset, where the link's
/// distance in space equals R. The planner solves that condition directly.
#[must_use]
pub fn paper_theta1_min(sphere: &Sphere, link_distance: f64) -> Option<f64> {
    let distance = sphere.axis_distance();
    let radius = sphere.radius;
    if link_distance.abs() >= radius || distance <= radius {
        return None;
    }
    Some(
        (radius * radius - link_distance * link_distance)
            .sqrt()
            .atan2((distance * distance + link_distance * link_distance - radius * radius).sqrt()),
    )
}

/// A link seen against the disc in the arm's plane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkView {
    /// L: the signed distance of the disc's centre from the link's line, positive when the
    /// link passes above (counter-clockwise of) the centre.
    pub distance: f64,
    /// f: where along the link (from its start) the perpendicular from the centre falls.
    pub foot: f64,
    /// The chord (K, K′): where along the link's line it enters and leaves the disc, if
    /// |L| < r.
    pub chord: Option<(f64, f64)>,
    /// Whether the link (of its length) cuts the open disc.
    pub hits: bool,
}

/// The sphere seen in the vertical plane of the arm at one θ1 (the paper's Figures 2, 3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmPlane {
    /// Δ = θ1 − azimuth of the centre, wrapped into (−π, π].
    pub offset: f64,
    /// D sin Δ: the signed distance of the centre from the plane.
    pub off_plane: f64,
    /// d = D cos Δ: the reach of the circle's centre along the arm's direction.
    pub reach: f64,
    /// h: the height of the centre (and of the circle's centre).
    pub height: f64,
    /// r = √(R² − D² sin² Δ), or `None` if the plane misses the sphere.
    pub radius: Option<f64>,
}

impl ArmPlane {
    /// The plane of the arm at `theta1`.
    #[must_use]
    pub fn new(sphere: &Sphere, theta1: f64) -> Self {
        let distance = sphere.axis_distance();
        let offset = knotpath_kinematics::wrap_angle(theta1 - sphere.azimuth());
        let (sin, cos) = offset.sin_cos();
        let off_plane = distance * sin;
        let radius_squared = sphere.radius * sphere.radius - off_plane * off_plane;
        Self {
            offset,
            off_plane,
            reach: distance * cos,
            height: sphere.centre.z,
            radius: (radius_squared > 0.0).then(|| radius_squared.sqrt()),
        }
    }

    /// The shoulder's view of the circle's centre: (D′, δ), the distance and the angle below
    /// the horizontal, for a shoulder at height `d1`.
    #[must_use]
    pub fn shoulder_view(&self, d1: f64) -> (f64, f64) {
        let drop = d1 - self.height;
        (self.reach.hypot(drop), drop.atan2(self.reach))
    }

    /// Link 2 (from the shoulder at height `d1`, length `a2`, direction `theta2`).
    #[must_use]
    pub fn link2(&self, d1: f64, a2: f64, theta2: f64) -> LinkView {
        self.view([0.0, d1], theta2, a2)
    }

    /// The elbow's view of the circle's centre: (P, β), the distance and the absolute
    /// direction, for link 2 at `theta2`.
    #[must_use]
    pub fn elbow_view(&self, d1: f64, a2: f64, theta2: f64) -> (f64, f64) {
        let elbow = elbow(d1, a2, theta2);
        let (dr, dz) = (self.reach - elbow[0], self.height - elbow[1]);
        (dr.hypot(dz), dz.atan2(dr))
    }

    /// Link 3 (from the elbow, length `a3`, direction θ2 + θ3).
    #[must_use]
    pub fn link3(&self, d1: f64, a2: f64, a3: f64, theta2: f64, theta3: f64) -> LinkView {
        self.view(elbow(d1, a2, theta2), theta2 + theta3, a3)
    }

    /// The paper's θ2min: the θ2 whose link-2 line touches the circle from above,
    /// asin(r/D′) − δ. `None` if the plane misses the sphere or the shoulder is inside.
    #[must_use]
    pub fn theta2_tangent(&self, d1: f64) -> Option<f64> {
        let r = self.radius?;
        let (distance, delta) = self.shoulder_view(d1);
        (distance > r).then(|| (r / distance).asin() - delta)
    }

    /// θ3min rebuilt: the θ3 whose link-3 line touches the circle from above,
    /// β + asin(r/P) − θ2. `None` if the plane misses the sphere or the elbow is inside.
    #[must_use]
    pub fn theta3_tangent(&self, d1: f64, a2: f64, theta2: f64) -> Option<f64> {
        let r = self.radius?;
        let (distance, beta) = self.elbow_view(d1, a2, theta2);
        (distance > r).then(|| beta + (r / distance).asin() - theta2)
    }

    /// The smallest turn of link 2 over the disc that clears it: the edge of the directions in
    /// which the link (of length a2) hits it, β₂ ± w with β₂ = −δ and
    /// w = asin(r/D′) (the paper's θ2min, tangent) when the tangent point is within reach
    /// (a2 ≥ √(D′² − r²)), else w = acos((a2² + D′² − r²)/(2 a2 D′)), where the elbow leaves
    /// the circle (the paper's K2 = a2). "Over" is the upper edge, + w (counter-clockwise in
    /// (ρ, z), the paper's case), when the disc is in front of the base axis (d ≥ 0), and the
    /// lower edge, − w (clockwise, which lifts a link reaching backwards), when it is behind.
    /// Returned as an absolute direction; `None` if the plane misses the sphere, the shoulder
    /// is inside the circle, or link 2 cannot reach it.
    #[must_use]
    pub fn theta2_over(&self, d1: f64, a2: f64) -> Option<f64> {
        let r = self.radius?;
        let (distance, delta) = self.shoulder_view(d1);
        over_edge(distance, -delta, a2, r, self.over_sense())
    }

    /// The same for link 3 from the elbow of `theta2` (the same sense): returned as θ3
    /// (relative to link 2).
    #[must_use]
    pub fn theta3_over(&self, d1: f64, a2: f64, a3: f64, theta2: f64) -> Option<f64> {
        let r = self.radius?;
        let (distance, beta) = self.elbow_view(d1, a2, theta2);
        over_edge(distance, beta, a3, r, self.over_sense()).map(|direction| direction - theta2)
    }

    /// The sense of "over": +1 (counter-clockwise in (ρ, z)) when the disc is in front of the
    /// base axis (d ≥ 0), −1 (clockwise) when it is behind.
    #[must_use]
    pub fn over_sense(&self) -> f64 {
        if self.reach >= 0.0 { 1.0 } else { -1.0 }
    }

    /// A link from `start` (ρ, z) in direction `angle` of length `length` against the disc.
    fn view(&self, start: [f64; 2], angle: f64, length: f64) -> LinkView {
        let (dr, dz) = (self.reach - start[0], self.height - start[1]);
        let (sin, cos) = angle.sin_cos();
        let distance = dr * sin - dz * cos;
        let foot = dr * cos + dz * sin;
        let chord = self.radius.and_then(|r| {
            let half = r * r - distance * distance;
            (half > 0.0).then(|| {
                let half = half.sqrt();
                (foot - half, foot + half)
            })
        });
        // A link that starts on the circle and leaves it has far = 0 up to rounding.
        let on_circle = ON_CIRCLE * self.radius.unwrap_or(0.0);
        let hits = chord.is_some_and(|(near, far)| near < length && far > on_circle);
        LinkView {
            distance,
            foot,
            chord,
            hits,
        }
    }
}

/// The elbow (ρ, z) of link 2 at `theta2`.
fn elbow(d1: f64, a2: f64, theta2: f64) -> [f64; 2] {
    let (sin, cos) = theta2.sin_cos();
    [a2 * cos, d1 + a2 * sin]
}

/// From a start `distance` from the disc's centre in direction `towards`, a link of length
/// `length` hits the disc of radius `r` for directions within w of `towards`; the edge
/// towards + `sense` · w. A start on the circle (within rounding, one part in 10¹²) has
/// w = π/2, the tangent there; `None` if the start is inside, or if the link is too short to
/// reach the disc in any direction (distance − r ≥ length).
fn over_edge(distance: f64, towards: f64, length: f64, r: f64, sense: f64) -> Option<f64> {
    if distance - r >= length {
        return None;
    }
    if distance <= r {
        return (distance >= r * (1.0 - ON_CIRCLE)).then_some(towards + sense * FRAC_PI_2);
    }
    let tangent_reach = (distance * distance - r * r).sqrt();
    let half_width = if length >= tangent_reach {
        (r / distance).asin()
    } else {
        ((length * length + distance * distance - r * r) / (2.0 * length * distance))
            .clamp(-1.0, 1.0)
            .acos()
    };
    Some(towards + sense * half_width)
}
