//! Clearances of the arm's links to the obstacle, for one pose and, densely and with a
//! certified bound between the samples, along a trajectory.

use std::fmt;

use knotpath_kinematics::Sir1;
use knotpath_splines::{CubicSpline, PiecewisePolynomial, ViaPointTrajectory};

use crate::error::AvoidanceError;
use crate::obstacle::{Obstacle, Sphere};

/// The links of the arm: 1 base–shoulder, 2 upper arm (shoulder–elbow), 3 forearm
/// (elbow–tip).
pub const LINKS: usize = 3;

/// The fewest uniform samples [`verify`] accepts.
pub const MIN_VERIFY_SAMPLES: usize = 1000;

/// The most uniform samples [`verify`] accepts.
pub const MAX_VERIFY_SAMPLES: usize = 10_000_000;

/// How many times [`verify`] may halve one sample interval to certify it.
pub const MAX_HALVINGS: u32 = 24;

/// How many instants [`verify`] may add by halving, per uniform sample: a link that stays on
/// the surface while it moves (clearance 0 at every instant) can never be certified by
/// halving, and this budget stops the attempt.
pub const HALVING_BUDGET_PER_SAMPLE: usize = 16;

/// The smaller of two values, NaN if either is (`f64::min` would drop the NaN).
pub(crate) fn nan_min(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.min(b)
    }
}

/// Every link's signed clearance (m, negative inside) in one pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseClearance {
    /// To the sphere: distance of the link from the centre minus R.
    pub sphere: [f64; LINKS],
    /// To the cube: distance of the link from the cube, or minus the depth of its deepest
    /// point.
    pub cube: [f64; LINKS],
}

impl PoseClearance {
    /// The smallest sphere clearance and its link (1-based); NaN if one is.
    #[must_use]
    pub fn worst_sphere(&self) -> (usize, f64) {
        worst(&self.sphere)
    }
}

/// The smallest entry and its 1-based index; the first NaN if there is one.
fn worst(values: &[f64; LINKS]) -> (usize, f64) {
    if let Some(k) = values.iter().position(|v| v.is_nan()) {
        return (k + 1, f64::NAN);
    }
    values
        .iter()
        .enumerate()
        .fold((1, f64::INFINITY), |(link, value), (k, &v)| {
            if v < value { (k + 1, v) } else { (link, value) }
        })
}

/// Every link's clearance to the sphere and to the cube in the pose `q`.
#[must_use]
pub fn pose_clearance(arm: &Sir1, obstacle: &Obstacle, q: &[f64; 3]) -> PoseClearance {
    let links = arm.joint_positions(q).links();
    PoseClearance {
        sphere: links.map(|(a, b)| obstacle.sphere().clearance(&a, &b)),
        cube: links.map(|(a, b)| obstacle.cube().clearance(&a, &b)),
    }
}

/// Every link's clearance to `sphere` alone.
pub(crate) fn sphere_clearances(arm: &Sir1, sphere: &Sphere, q: &[f64; 3]) -> [f64; LINKS] {
    arm.joint_positions(q)
        .links()
        .map(|(a, b)| sphere.clearance(&a, &b))
}

/// A minimum and when it happens.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremum {
    /// The value (m).
    pub value: f64,
    /// The time (s).
    pub time: f64,
}

impl Extremum {
    pub(crate) const NONE: Self = Self {
        value: f64::INFINITY,
        time: f64::NAN,
    };

    /// No maximum yet.
    const NONE_ABOVE: Self = Self {
        value: f64::NEG_INFINITY,
        time: f64::NAN,
    };

    /// Raises to `value` if larger; a NaN `value` sticks.
    fn raise(&mut self, value: f64, time: f64) {
        if self.value.is_nan() {
            return;
        }
        if value > self.value || value.is_nan() {
            *self = Self { value, time };
        }
    }

    /// Lowers to `value` if smaller; a NaN `value` sticks, so a non-finite pose is never
    /// hidden.
    fn lower(&mut self, value: f64, time: f64) {
        if self.value.is_nan() {
            return;
        }
        if value < self.value || value.is_nan() {
            *self = Self { value, time };
        }
    }
}

/// One link's clearances along a trajectory.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinkClearance {
    /// The least sampled clearance to the sphere.
    pub sphere: Extremum,
    /// The least sampled clearance to the cube.
    pub cube: Extremum,
    /// A lower bound on the sphere clearance over the whole span, not only at the samples
    /// (see [`verify`]); at most `sphere.value`.
    pub certified: f64,
}

/// The clearances of every link along a trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct Verification {
    /// The span checked (s).
    pub span: (f64, f64),
    /// Instants evaluated: the uniform samples plus those added to certify intervals.
    pub samples: usize,
    /// Per link (index 0 is link 1).
    pub links: [LinkClearance; LINKS],
    /// Each joint's sampled range (min, max), rad, with when each is reached.
    pub joint_range: [(Extremum, Extremum); 3],
    /// Whether the halving budget ([`HALVING_BUDGET_PER_SAMPLE`]) ran out, leaving some
    /// intervals with a negative bound although every sample is clear.
    pub budget_spent: bool,
}

impl Verification {
    /// The least sampled sphere clearance over the links, with its link (1-based).
    #[must_use]
    pub fn min_sphere(&self) -> (usize, Extremum) {
        self.least(|l| l.sphere)
    }

    /// The least sampled cube clearance over the links, with its link (1-based).
    #[must_use]
    pub fn min_cube(&self) -> (usize, Extremum) {
        self.least(|l| l.cube)
    }

    /// The certified lower bound on every link's sphere clearance over the span (NaN if a
    /// sample was not finite).
    #[must_use]
    pub fn certified(&self) -> f64 {
        self.links
            .iter()
            .map(|l| l.certified)
            .fold(f64::INFINITY, nan_min)
    }

    /// Whether no link comes inside the sphere at any instant of the span (the certified
    /// bound is non-negative, and not NaN), hence none inside the cube.
    #[must_use]
    pub fn is_clear(&self) -> bool {
        self.certified() >= 0.0
    }

    fn least(&self, pick: impl Fn(&LinkClearance) -> Extremum) -> (usize, Extremum) {
        self.links
            .iter()
            .enumerate()
            .fold((1, Extremum::NONE), |(link, best), (k, l)| {
                let e = pick(l);
                if e.value < best.value {
                    (k + 1, e)
                } else {
                    (link, best)
                }
            })
    }
}

impl fmt::Display for Verification {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} samples over [{}, {}] s; certified sphere clearance {:.6} m",
            self.samples,
            self.span.0,
            self.span.1,
            self.certified()
        )?;
        for (k, l) in self.links.iter().enumerate() {
            write!(
                f,
                "; link {}: sphere {:.6} m at {:.6} s, cube {:.6} m",
                k + 1,
                l.sphere.value,
                l.sphere.time,
                l.cube.value
            )?;
        }
        Ok(())
    }
}

/// Samples `trajectory` (three joints) at `samples` + 1 uniform instants and measures every
/// link's clearance to the obstacle's sphere and cube, exactly at each instant.
///
/// Between two instants a and b the sphere clearance c of a link cannot fall below
/// (c(a) + c(b) − V (b − a))/2, where V bounds the speed of the link's end points over
/// [a, b]: the distance from a point to a segment moves no faster than the segment's ends.
/// With the largest joint rates |θ̇ⱼ| of the cubic pieces over [a, b] (exact: each rate is a
/// quadratic), the elbow moves at most a2 √(θ̇1² + θ̇2²) and the tip at most
/// √(((a2 + a3) θ̇1)² + (a2 |θ̇2| + a3 (|θ̇2| + |θ̇3|))²). An interval whose bound is negative
/// while both its ends are clear is halved (up to [`MAX_HALVINGS`] times). The least bound
/// over the intervals is the certified clearance: if it is non-negative, no link touches the
/// sphere anywhere on the span, and so none the cube inside it. At most
/// [`HALVING_BUDGET_PER_SAMPLE`] instants per uniform sample are added in all. A pose or
/// bound that is not finite makes the certified clearance NaN, never clear.
///
/// # Errors
/// Fewer than [`MIN_VERIFY_SAMPLES`] or more than [`MAX_VERIFY_SAMPLES`] samples, or a
/// trajectory without three joints.
pub fn verify(
    arm: &Sir1,
    obstacle: &Obstacle,
    trajectory: &ViaPointTrajectory,
    samples: usize,
) -> Result<Verification, AvoidanceError> {
    if samples < MIN_VERIFY_SAMPLES {
        return Err(AvoidanceError::TooFew {
            name: "verification samples",
            needed: MIN_VERIFY_SAMPLES,
            given: samples,
        });
    }
    if samples > MAX_VERIFY_SAMPLES {
        return Err(AvoidanceError::TooMany {
            name: "verification samples",
            limit: MAX_VERIFY_SAMPLES,
            given: samples,
        });
    }
    let [j1, j2, j3] = trajectory.joints() else {
        return Err(AvoidanceError::JointCount {
            given: trajectory.joint_count(),
        });
    };
    let speeds = PieceSpeeds::new(arm, [j1, j2, j3]);
    let (t0, tf) = (trajectory.start_time(), trajectory.end_time());
    let mut check = Checker {
        arm,
        obstacle,
        trajectory,
        links: [LinkClearance {
            sphere: Extremum::NONE,
            cube: Extremum::NONE,
            certified: f64::INFINITY,
        }; LINKS],
        joint_range: [(Extremum::NONE, Extremum::NONE_ABOVE); 3],
        samples: 0,
    };
    let budget = samples.saturating_mul(HALVING_BUDGET_PER_SAMPLE);
    let mut budget_spent = false;
    let mut added = 0_usize;
    let at = |i: usize| t0 + (tf - t0) * i as f64 / samples as f64;
    let mut previous = check.sample(t0);
    let mut stack = Vec::new();
    for i in 1..=samples {
        let t = at(i);
        let current = check.sample(t);
        stack.push((at(i - 1), previous, t, current, 0));
        while let Some((a, ca, b, cb, depth)) = stack.pop() {
            let bound = speeds.bound(a, b);
            let mut split = false;
            for k in 0..LINKS {
                let lower = 0.5 * (ca[k] + cb[k] - bound[k] * (b - a));
                if lower < 0.0 && ca[k] >= 0.0 && cb[k] >= 0.0 && depth < MAX_HALVINGS {
                    split = true;
                }
            }
            if split && added >= budget {
                budget_spent = true;
                split = false;
            }
            if split {
                added += 1;
                let m = 0.5 * (a + b);
                let cm = check.sample(m);
                stack.push((m, cm, b, cb, depth + 1));
                stack.push((a, ca, m, cm, depth + 1));
            } else {
                for k in 0..LINKS {
                    let lower = 0.5 * (ca[k] + cb[k] - bound[k] * (b - a));
                    let link = &mut check.links[k];
                    link.certified = nan_min(nan_min(link.certified, lower), nan_min(ca[k], cb[k]));
                }
            }
        }
        previous = current;
    }
    Ok(Verification {
        span: (t0, tf),
        samples: check.samples,
        links: check.links,
        joint_range: check.joint_range,
        budget_spent,
    })
}

/// The running state of [`verify`].
struct Checker<'a> {
    arm: &'a Sir1,
    obstacle: &'a Obstacle,
    trajectory: &'a ViaPointTrajectory,
    links: [LinkClearance; LINKS],
    joint_range: [(Extremum, Extremum); 3],
    samples: usize,
}

impl Checker<'_> {
    /// Evaluates the pose at `t`, records its clearances and returns the sphere ones.
    fn sample(&mut self, t: f64) -> [f64; LINKS] {
        let mut q = [0.0; 3];
        self.trajectory.positions_into(t, &mut q);
        for (range, &value) in self.joint_range.iter_mut().zip(&q) {
            range.0.lower(value, t);
            range.1.raise(value, t);
        }
        let pose = pose_clearance(self.arm, self.obstacle, &q);
        for (k, link) in self.links.iter_mut().enumerate() {
            link.sphere.lower(pose.sphere[k], t);
            link.cube.lower(pose.cube[k], t);
        }
        self.samples += 1;
        pose.sphere
    }
}

/// Per cubic piece, bounds on the speeds of the links' end points.
struct PieceSpeeds<'a> {
    /// The pieces (of joint 1; all joints share the times).
    times: &'a PiecewisePolynomial<4>,
    /// Per piece: the bound for links 1, 2, 3 (m/s).
    pieces: Vec<[f64; LINKS]>,
}

impl<'a> PieceSpeeds<'a> {
    fn new(arm: &Sir1, joints: [&'a CubicSpline; 3]) -> Self {
        let (a2, a3) = (arm.a2(), arm.a3());
        let count = joints[0].piecewise().piece_count();
        let pieces = (0..count)
            .map(|k| {
                let [w1, w2, w3] = joints.map(|j| max_rate(j, k));
                let elbow = a2 * w1.hypot(w2);
                let tip = ((a2 + a3) * w1).hypot(a2 * w2 + a3 * (w2 + w3));
                [0.0, elbow, elbow.max(tip)]
            })
            .collect();
        Self {
            times: joints[0].piecewise(),
            pieces,
        }
    }

    /// The largest bound over the pieces [a, b] overlaps.
    fn bound(&self, a: f64, b: f64) -> [f64; LINKS] {
        let (first, last) = (self.times.piece_index(a), self.times.piece_index(b));
        let mut out = [0.0_f64; LINKS];
        for piece in &self.pieces[first..=last] {
            for (o, &p) in out.iter_mut().zip(piece) {
                *o = o.max(p);
            }
        }
        out
    }
}

/// The largest |θ̇| of piece `k` of a cubic: θ̇(s) = c1 + 2 c2 s + 3 c3 s² on [0, h] peaks at
/// an end or at s = −c2/(3 c3).
fn max_rate(spline: &CubicSpline, k: usize) -> f64 {
    let piecewise = spline.piecewise();
    let [_, c1, c2, c3] = piecewise.coefficients()[k];
    let h = piecewise.times()[k + 1] - piecewise.times()[k];
    let rate = |s: f64| (c1 + s * (2.0 * c2 + 3.0 * c3 * s)).abs();
    let mut best = rate(0.0).max(rate(h));
    if c3 != 0.0 {
        let s = -c2 / (3.0 * c3);
        if s > 0.0 && s < h {
            best = best.max(rate(s));
        }
    }
    // One part in 10¹² for the rounding of the evaluation.
    best * (1.0 + 1e-12)
}
