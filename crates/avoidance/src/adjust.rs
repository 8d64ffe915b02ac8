//! The adjustment of one sample of the straight path in each mode (the paper's steps 3 to 11),
//! and the held lift that mode 0 falls back on when its per-sample adjustment jumps.

use std::f64::consts::{FRAC_PI_2, PI};

use knotpath_kinematics::{Sir1, wrap_angle};

use crate::clearance::{LINKS, nan_min, sphere_clearances};
use crate::obstacle::Sphere;
use crate::plane::ArmPlane;

/// Bisection steps for mode 1's offset: (the range's half-width) / 2⁶⁰, below rounding.
const BISECTION_STEPS: usize = 60;

/// The smallest of the link clearances, NaN if any is.
pub(crate) fn min(values: &[f64; LINKS]) -> f64 {
    values.iter().copied().fold(f64::INFINITY, nan_min)
}

/// The azimuth of the sphere's centre as the arm's plane at `theta1` meets it, and θ1's
/// offset from it: the centre's own azimuth if the arm reaches towards it (|Δ| ≤ π/2), else
/// the opposite one, where the other half of the plane cuts the sphere.
pub(crate) fn facing_offset(sphere: &Sphere, theta1: f64) -> (f64, f64) {
    let offset = ArmPlane::new(sphere, theta1).offset;
    if offset.abs() <= FRAC_PI_2 {
        (sphere.azimuth(), offset)
    } else {
        (sphere.azimuth() + PI, wrap_angle(offset - PI))
    }
}

/// Adjusts samples against the sphere grown by the margin.
pub(crate) struct Adjuster<'a> {
    pub(crate) arm: &'a Sir1,
    pub(crate) grown: Sphere,
}

impl Adjuster<'_> {
    /// Whether the arm at `q` cuts the grown sphere (or its clearance is not a number).
    pub(crate) fn collides(&self, q: &[f64; 3]) -> bool {
        let clearance = min(&sphere_clearances(self.arm, &self.grown, q));
        clearance.is_nan() || clearance < 0.0
    }

    /// Whether link 1 (on the base axis) cuts the grown sphere, or the sphere reaches the
    /// axis: then no plane of the arm misses it.
    pub(crate) fn reaches_axis(&self, q: &[f64; 3]) -> bool {
        let link1 = sphere_clearances(self.arm, &self.grown, q)[0];
        link1.is_nan() || link1 < 0.0 || self.grown.radius >= self.grown.axis_distance()
    }

    /// Mode 1: an offset of θ1 from the centre's azimuth (or the opposite one, if the arm's
    /// plane meets the sphere behind the axis), on the sample's side, at which every link
    /// clears the grown sphere. At the range's edge asin(R/D) the plane touches the sphere, so
    /// every link clears there; the offset is bisected between the sample's and that edge,
    /// keeping the clear end. That is the least such offset where the clearance grows with
    /// the offset (for links reaching towards the centre; not always, since the circle's
    /// centre d = D cos Δ moves too). A sample exactly at the azimuth turns positive.
    pub(crate) fn around(&self, q: [f64; 3]) -> [f64; 3] {
        let (azimuth, offset) = facing_offset(&self.grown, q[0]);
        let side = if offset < 0.0 { -1.0 } else { 1.0 };
        let edge = (self.grown.radius / self.grown.axis_distance()).asin();
        let at = |magnitude: f64| {
            let theta1 = azimuth + side * magnitude;
            [q[0] + wrap_angle(theta1 - q[0]), q[1], q[2]]
        };
        let (mut lo, mut hi) = (offset.abs().min(edge), edge);
        for _ in 0..BISECTION_STEPS {
            let mid = 0.5 * (lo + hi);
            if self.collides(&at(mid)) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        at(hi)
    }

    /// Mode 0: if link 2 hits, θ2 to the edge of its colliding directions that lifts it over
    /// the disc (the paper's θ2min, or where the elbow leaves the circle); then, from the new
    /// elbow, if link 3 hits, θ3 likewise. `Err(link)` if that link starts inside the circle.
    pub(crate) fn over(&self, q: [f64; 3]) -> Result<[f64; 3], usize> {
        let (d1, a2, a3) = (self.arm.d1(), self.arm.a2(), self.arm.a3());
        let plane = ArmPlane::new(&self.grown, q[0]);
        let [theta1, mut theta2, mut theta3] = q;
        if plane.link2(d1, a2, theta2).hits {
            theta2 = near(plane.theta2_over(d1, a2).ok_or(2_usize)?, theta2);
        }
        if plane.link3(d1, a2, a3, theta2, theta3).hits {
            theta3 = near(
                plane.theta3_over(d1, a2, a3, theta2).ok_or(3_usize)?,
                theta3,
            );
        }
        Ok([theta1, theta2, theta3])
    }

    /// The upper edges for `q` where its plane cuts the sphere, as (θ2 edge, θ3 edge from
    /// the elbow of `theta2`), each the representative nearest the sample's own angle.
    fn edges(&self, q: &[f64; 3], theta2: f64) -> (Option<f64>, Option<f64>) {
        let (d1, a2, a3) = (self.arm.d1(), self.arm.a2(), self.arm.a3());
        let plane = ArmPlane::new(&self.grown, q[0]);
        (
            plane.theta2_over(d1, a2).map(|e| near(e, q[1])),
            plane.theta3_over(d1, a2, a3, theta2).map(|e| near(e, q[2])),
        )
    }
}

/// The representative of `angle` (mod 2π) nearest `reference`.
fn near(angle: f64, reference: f64) -> f64 {
    reference + wrap_angle(angle - reference)
}

/// Mode 0's fallback: over each stretch of samples whose plane cuts the grown sphere, one
/// raised pose held, reached by a smooth ramp over the samples before the stretch (where the
/// plane misses the sphere, so any pose is clear) and left by one after it.
pub(crate) struct Lift {
    windows: Vec<Window>,
}

/// One held stretch: the ramp up over [`ramp_in`, `hold_start`], the pose held over
/// [`hold_start`, `hold_end`], the ramp down over [`hold_end`, `ramp_out`].
struct Window {
    ramp_in: f64,
    hold_start: f64,
    hold_end: f64,
    ramp_out: f64,
    /// The held θ2, if link 2 hits somewhere in the stretch.
    theta2: Option<f64>,
    /// The held θ3, if link 3 hits somewhere in the stretch (with θ2 held).
    theta3: Option<f64>,
    /// +1 if "over" is counter-clockwise in the plane (the disc in front of the axis), −1 if
    /// clockwise (behind it): held angles are extremes in that sense.
    sense: f64,
}

impl Lift {
    /// The windows of the straight path's `samples` at `times` (the first and last are the
    /// start and goal).
    pub(crate) fn new(adjuster: &Adjuster<'_>, times: &[f64], samples: &[[f64; 3]]) -> Self {
        let cuts = |q: &[f64; 3]| ArmPlane::new(&adjuster.grown, q[0]).radius.is_some();
        let mut stretches: Vec<(usize, usize)> = Vec::new();
        let mut k = 0;
        while k < samples.len() {
            if cuts(&samples[k]) {
                let first = k;
                while k + 1 < samples.len() && cuts(&samples[k + 1]) {
                    k += 1;
                }
                stretches.push((first, k));
            }
            k += 1;
        }
        let last = times.len() - 1;
        let mut windows = Vec::new();
        for (n, &(first, end)) in stretches.iter().enumerate() {
            let sense = ArmPlane::new(&adjuster.grown, samples[first][0]).over_sense();
            let Some((theta2, theta3)) = held_pose(adjuster, &samples[first..=end], sense) else {
                continue;
            };
            // The plane misses the sphere at the samples just outside the stretch: the pose
            // is held from there, ramped over as long again as the stretch before and after,
            // within the motion and up to the split point half-way between this stretch and
            // the next (the same point for both, so windows never overlap).
            let hold_start = times[first.saturating_sub(1)];
            let hold_end = times[(end + 1).min(last)];
            let length = (hold_end - hold_start).max(times[1] - times[0]);
            let split_before = if n == 0 {
                times[0]
            } else {
                0.5 * (times[stretches[n - 1].1] + times[first])
            };
            let split_after = stretches
                .get(n + 1)
                .map_or(times[last], |next| 0.5 * (times[end] + times[next.0]));
            windows.push(Window {
                ramp_in: (hold_start - length).max(split_before).min(hold_start),
                hold_start,
                hold_end,
                ramp_out: (hold_end + length).min(split_after).max(hold_end),
                theta2,
                theta3,
                sense,
            });
        }
        Self { windows }
    }

    /// The sample `q` (at `t`) moved towards the held pose by the ramp's weight.
    pub(crate) fn apply(&self, t: f64, q: [f64; 3]) -> [f64; 3] {
        let Some(w) = self
            .windows
            .iter()
            .find(|w| (t > w.ramp_in && t < w.ramp_out) || (t >= w.hold_start && t <= w.hold_end))
        else {
            return q;
        };
        let weight = if t < w.hold_start {
            smoothstep((t - w.ramp_in) / (w.hold_start - w.ramp_in))
        } else if t > w.hold_end {
            smoothstep((w.ramp_out - t) / (w.ramp_out - w.hold_end))
        } else {
            1.0
        };
        let sense = w.sense;
        let raise = |own: f64, held: Option<f64>| {
            held.map_or(own, |held| own + weight * (beyond(held, own, sense) - own))
        };
        [q[0], raise(q[1], w.theta2), raise(q[2], w.theta3)]
    }
}

/// Of two angles, the one farther in the sense `sense` (+1 the larger, −1 the smaller).
fn beyond(a: f64, b: f64, sense: f64) -> f64 {
    if (a - b) * sense >= 0.0 { a } else { b }
}

/// 3u² − 2u³ on [0, 1].
fn smoothstep(u: f64) -> f64 {
    let u = u.clamp(0.0, 1.0);
    u * u * (3.0 - 2.0 * u)
}

/// The pose held over one stretch: θ2 the farthest "over" edge of link 2 over the stretch's
/// samples (in the sense `sense`) if link 2 hits at any of them, then θ3 likewise from the
/// elbows of the raised θ2. `None` if no link hits in the stretch.
fn held_pose(
    adjuster: &Adjuster<'_>,
    samples: &[[f64; 3]],
    sense: f64,
) -> Option<(Option<f64>, Option<f64>)> {
    let (d1, a2, a3) = (adjuster.arm.d1(), adjuster.arm.a2(), adjuster.arm.a3());
    let hits2 = samples.iter().any(|q| {
        ArmPlane::new(&adjuster.grown, q[0])
            .link2(d1, a2, q[1])
            .hits
    });
    let farthest = |edges: &mut dyn Iterator<Item = f64>| {
        edges.fold(f64::NEG_INFINITY * sense, |a, b| beyond(a, b, sense))
    };
    let theta2 =
        hits2.then(|| farthest(&mut samples.iter().filter_map(|q| adjuster.edges(q, q[1]).0)));
    let raised = |q: &[f64; 3]| theta2.map_or(q[1], |held| beyond(held, q[1], sense));
    let hits3 = samples.iter().any(|q| {
        ArmPlane::new(&adjuster.grown, q[0])
            .link3(d1, a2, a3, raised(q), q[2])
            .hits
    });
    let theta3 = hits3.then(|| {
        farthest(
            &mut samples
                .iter()
                .filter_map(|q| adjuster.edges(q, raised(q)).1),
        )
    });
    (hits2 || hits3).then_some((theta2, theta3))
}
