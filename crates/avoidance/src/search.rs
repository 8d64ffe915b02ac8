//! One planning problem: the straight path, the mode's via points, the fit, the dense check
//! and the refinement loop.

use knotpath_kinematics::{Arm, Sir1};
use knotpath_splines::ViaPointTrajectory;

use crate::adjust::{Adjuster, Lift, facing_offset, min};
use crate::clearance::{Verification, pose_clearance, sphere_clearances, verify};
use crate::error::{AvoidanceError, End, Failure, non_negative, positive};
use crate::mode::Mode;
use crate::obstacle::Obstacle;
use crate::plane::theta1_half_range;
use crate::planner::{
    Adjustment, DEFAULT_MARGIN_RATIO, MAX_DURATION, MAX_VIA_POINTS, MIN_DURATION, MIN_SAMPLES,
    Settings, ViaPoint, straight_path,
};

/// Samples per via interval when looking for the intervals to halve.
const PROBES_PER_INTERVAL: usize = 16;

/// What a successful attempt returns.
pub(crate) struct Found {
    pub(crate) via_points: Vec<ViaPoint>,
    pub(crate) trajectory: ViaPointTrajectory,
    pub(crate) verification: Verification,
    pub(crate) refinements: usize,
    pub(crate) held: bool,
}

/// How mode 0 adjusts: the paper's per-sample lift, or the held lift.
enum Style<'a> {
    PerSample,
    Held(&'a Lift),
}

/// One planning problem, checked.
pub(crate) struct Problem<'a> {
    arm: &'a Sir1,
    obstacle: &'a Obstacle,
    settings: &'a Settings,
    adjuster: Adjuster<'a>,
    /// The margin (m).
    pub(crate) margin: f64,
    /// The straight joint path.
    pub(crate) straight: ViaPointTrajectory,
    /// The sample times 0, T/n, …, T.
    pub(crate) times: Vec<f64>,
    /// The straight path at those times.
    pub(crate) samples: Vec<[f64; 3]>,
}

impl<'a> Problem<'a> {
    /// Checks the settings, the obstacle and both ends.
    pub(crate) fn new(
        arm: &'a Sir1,
        obstacle: &'a Obstacle,
        start: [f64; 3],
        goal: [f64; 3],
        settings: &'a Settings,
    ) -> Result<Self, AvoidanceError> {
        let duration = positive("duration", settings.duration)?;
        if !(MIN_DURATION..=MAX_DURATION).contains(&duration) {
            return Err(AvoidanceError::OutOfRange {
                name: "duration",
                lower: MIN_DURATION,
                upper: MAX_DURATION,
                value: duration,
            });
        }
        if settings.samples > MAX_VIA_POINTS {
            return Err(AvoidanceError::TooMany {
                name: "samples",
                limit: MAX_VIA_POINTS,
                given: settings.samples,
            });
        }
        if settings.samples < MIN_SAMPLES {
            return Err(AvoidanceError::TooFew {
                name: "samples",
                needed: MIN_SAMPLES,
                given: settings.samples,
            });
        }
        let sphere = obstacle.sphere();
        let margin = match settings.margin {
            Some(margin) => non_negative("margin", margin)?,
            None => DEFAULT_MARGIN_RATIO * sphere.radius,
        };
        theta1_half_range(sphere)?;
        for (end, q) in [(End::Start, &start), (End::Goal, &goal)] {
            arm.check_joints(q)
                .map_err(|source| AvoidanceError::Kinematics { end, source })?;
            let (link, clearance) = pose_clearance(arm, obstacle, q).worst_sphere();
            if !clearance.is_finite() {
                return Err(AvoidanceError::NonFinite {
                    name: match end {
                        End::Start => "clearance at the start",
                        End::Goal => "clearance at the goal",
                    },
                    value: clearance,
                });
            }
            if clearance < 0.0 {
                return Err(AvoidanceError::Blocked {
                    end,
                    link,
                    clearance,
                });
            }
        }
        let straight = straight_path(&start, &goal, settings.duration)?;
        let times: Vec<f64> = (0..=settings.samples)
            .map(|i| settings.duration * i as f64 / settings.samples as f64)
            .collect();
        let samples = times.iter().map(|&t| at(&straight, t)).collect();
        Ok(Self {
            arm,
            obstacle,
            settings,
            adjuster: Adjuster {
                arm,
                grown: sphere.grown(margin),
            },
            margin,
            straight,
            times,
            samples,
        })
    }

    /// The motion's duration (s).
    pub(crate) fn duration(&self) -> f64 {
        self.settings.duration
    }

    /// The straight path at `t`.
    pub(crate) fn straight_at(&self, t: f64) -> [f64; 3] {
        at(&self.straight, t)
    }

    /// Whether some sample of the straight path cuts the grown sphere.
    pub(crate) fn any_sample_collides(&self) -> bool {
        self.samples.iter().any(|q| self.adjuster.collides(q))
    }

    /// Step 2: around, unless θ1 crosses the centre's azimuth within a stretch of
    /// collision.
    pub(crate) fn decide(&self) -> Mode {
        if self.crossing().is_some() {
            Mode::Over
        } else {
            Mode::Around
        }
    }

    /// The first time at which, within a stretch of colliding samples, θ1 passes from one
    /// side of the centre's azimuth to the other.
    /// (A change from the centre's azimuth to the opposite one, where the plane misses the
    /// sphere, ends a stretch.)
    fn crossing(&self) -> Option<f64> {
        let mut side_in_run: Option<(f64, f64)> = None;
        for (&t, q) in self.times.iter().zip(&self.samples) {
            if !self.adjuster.collides(q) {
                side_in_run = None;
                continue;
            }
            let (base, offset) = facing_offset(&self.adjuster.grown, q[0]);
            if offset == 0.0 {
                continue;
            }
            match side_in_run {
                Some((b, side)) if b == base && side != offset.signum() => return Some(t),
                _ => side_in_run = Some((base, offset.signum())),
            }
        }
        None
    }

    /// Steps 3 to 12 in one mode; mode 0 falls back on the held lift when the per-sample
    /// one fails.
    pub(crate) fn attempt(&self, mode: Mode) -> Result<Found, Failure> {
        match mode {
            Mode::Around => {
                let grown = &self.adjuster.grown;
                if grown.radius >= grown.axis_distance() {
                    return Err(Failure::MarginReachesAxis {
                        distance: grown.axis_distance(),
                        radius: grown.radius,
                    });
                }
                if let Some(time) = self.crossing() {
                    return Err(Failure::CrossesAzimuth { time });
                }
                self.refine(mode, &Style::PerSample)
            }
            Mode::Over => self.refine(mode, &Style::PerSample).or_else(|paper| {
                let lift = Lift::new(&self.adjuster, &self.times, &self.samples);
                // If the held lift fails too, the paper's own failure is the one reported.
                self.refine(mode, &Style::Held(&lift)).map_err(|_| paper)
            }),
        }
    }

    /// Via points, fit, check, and halving of the intervals that come too close, until the
    /// check certifies or the rounds run out.
    fn refine(&self, mode: Mode, style: &Style<'_>) -> Result<Found, Failure> {
        let mut via = self
            .times
            .iter()
            .map(|&t| self.via_point(mode, style, t))
            .collect::<Result<Vec<_>, _>>()?;
        let mut refinements = 0;
        loop {
            let times: Vec<f64> = via.iter().map(|v| v.time).collect();
            let joints: Vec<[f64; 3]> = via.iter().map(|v| v.joints).collect();
            let not_finite = Failure::NotFinite { refinements };
            let trajectory =
                ViaPointTrajectory::with_heuristic(&times, &joints).map_err(|_| not_finite)?;
            let check = verify(
                self.arm,
                self.obstacle,
                &trajectory,
                self.settings.verify_samples,
            )
            .map_err(|_| not_finite)?;
            if check.certified().is_nan() {
                return Err(Failure::NotFinite { refinements });
            }
            let outside = self.limit_violation(&check);
            if check.is_clear() && outside.is_none() {
                return Ok(Found {
                    via_points: via,
                    trajectory,
                    verification: check,
                    refinements,
                    held: matches!(style, Style::Held(_)),
                });
            }
            let (bad, limit) = self.probe(&trajectory, &check);
            if refinements == self.settings.max_refinements
                || bad.is_empty()
                || via.len() + bad.len() > MAX_VIA_POINTS
            {
                if let Some(failure) = limit.or(outside) {
                    return Err(failure);
                }
                return Err(Failure::Collides {
                    clearance: check.certified(),
                    time: check.min_sphere().1.time,
                    refinements,
                });
            }
            via = self.halve(mode, style, &via, &bad)?;
            refinements += 1;
        }
    }

    /// The via point at `t`: the straight sample, adjusted in `mode` if its arm cuts the
    /// grown sphere (the start and goal are kept).
    fn via_point(&self, mode: Mode, style: &Style<'_>, t: f64) -> Result<ViaPoint, Failure> {
        let straight = at(&self.straight, t);
        let (joints, adjustment) = if t <= 0.0 || t >= self.settings.duration {
            (straight, Adjustment::Kept)
        } else {
            self.adjust(mode, style, straight, t)?
        };
        for (joint, (&value, limits)) in joints.iter().zip(self.arm.limits()).enumerate() {
            if !limits.contains(value) {
                return Err(Failure::JointLimit {
                    joint,
                    value,
                    time: t,
                });
            }
        }
        Ok(ViaPoint {
            time: t,
            joints,
            straight,
            adjustment,
        })
    }

    /// Steps 3 to 11 for one sample.
    fn adjust(
        &self,
        mode: Mode,
        style: &Style<'_>,
        straight: [f64; 3],
        t: f64,
    ) -> Result<([f64; 3], Adjustment), Failure> {
        let q = match style {
            Style::Held(lift) => lift.apply(t, straight),
            Style::PerSample => straight,
        };
        if !self.adjuster.collides(&q) {
            return Ok((q, tag(mode, &straight, &q)));
        }
        if self.adjuster.reaches_axis(&q) {
            return Err(Failure::MarginReachesAxis {
                distance: self.adjuster.grown.axis_distance(),
                radius: self.adjuster.grown.radius,
            });
        }
        let adjusted = match mode {
            Mode::Around => self.adjuster.around(q),
            Mode::Over => self
                .adjuster
                .over(q)
                .map_err(|link| Failure::Inside { link, time: t })?,
        };
        Ok((adjusted, tag(mode, &straight, &adjusted)))
    }

    /// A sampled joint of the check outside its limits.
    fn limit_violation(&self, check: &Verification) -> Option<Failure> {
        for (joint, ((lo, hi), limits)) in
            check.joint_range.iter().zip(self.arm.limits()).enumerate()
        {
            for extreme in [lo, hi] {
                if !limits.contains(extreme.value) {
                    return Some(Failure::JointLimit {
                        joint,
                        value: extreme.value,
                        time: extreme.time,
                    });
                }
            }
        }
        None
    }

    /// Probes every via interval of `trajectory` at [`PROBES_PER_INTERVAL`] + 1 instants:
    /// the intervals where it comes closer to the sphere than half the margin or leaves a
    /// joint limit (if none does although `check` failed, the interval of the check's worst
    /// instant), and the first limit violation seen.
    fn probe(
        &self,
        trajectory: &ViaPointTrajectory,
        check: &Verification,
    ) -> (Vec<usize>, Option<Failure>) {
        let times = trajectory.times();
        let floor = 0.5 * self.margin;
        let mut bad = Vec::new();
        let mut limit = None;
        for k in 0..times.len() - 1 {
            let (a, b) = (times[k], times[k + 1]);
            let mut offending = false;
            for i in 0..=PROBES_PER_INTERVAL {
                let time = a + (b - a) * i as f64 / PROBES_PER_INTERVAL as f64;
                let q = at(trajectory, time);
                offending |= min(&sphere_clearances(self.arm, self.obstacle.sphere(), &q)) < floor;
                for (joint, (&value, limits)) in q.iter().zip(self.arm.limits()).enumerate() {
                    if !limits.contains(value) {
                        offending = true;
                        limit.get_or_insert(Failure::JointLimit { joint, value, time });
                    }
                }
            }
            if offending {
                bad.push(k);
            }
        }
        if bad.is_empty() {
            let worst = check.min_sphere().1.time;
            if worst.is_finite() {
                bad.push(times[1..times.len() - 1].partition_point(|&x| x <= worst));
            }
        }
        (bad, limit)
    }

    /// The via points with a new adjusted sample in the middle of every interval in `bad`.
    fn halve(
        &self,
        mode: Mode,
        style: &Style<'_>,
        via: &[ViaPoint],
        bad: &[usize],
    ) -> Result<Vec<ViaPoint>, Failure> {
        let mut out = Vec::with_capacity(via.len() + bad.len());
        let mut next = bad.iter().peekable();
        for (k, point) in via.iter().enumerate() {
            out.push(*point);
            if next.peek() == Some(&&k) {
                next.next();
                if let Some(after) = via.get(k + 1) {
                    out.push(self.via_point(mode, style, 0.5 * (point.time + after.time))?);
                }
            }
        }
        Ok(out)
    }
}

/// A trajectory's joints at `t`.
fn at(trajectory: &ViaPointTrajectory, t: f64) -> [f64; 3] {
    let mut q = [0.0; 3];
    trajectory.positions_into(t, &mut q);
    q
}

/// What changed from the straight sample.
fn tag(mode: Mode, straight: &[f64; 3], q: &[f64; 3]) -> Adjustment {
    if straight == q {
        return Adjustment::Kept;
    }
    match mode {
        Mode::Around => Adjustment::Around,
        Mode::Over => Adjustment::Over {
            theta2: q[1] != straight[1],
            theta3: q[2] != straight[2],
        },
    }
}
