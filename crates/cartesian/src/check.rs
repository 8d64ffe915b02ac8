//! Dense checks against the path: how far a joint trajectory strays from it in each knot
//! interval (with a bound between the samples), and the path's own joint motion (its inverse
//! kinematics differentiated at the same instants, and how near it passes to the arm's
//! singularities).
//!
//! Both sample the same instants: every time of a table and `samples` interior instants
//! k/(samples + 1) of each interval between them.

use knotpath_kinematics::{Arm, Singularity, SingularityMargins};

use crate::error::{CartesianError, increasing};
use crate::knots::{DeviationReport, solve_near};
use crate::path::CartesianPath;
use crate::target::{Deviation, ErrorVectors, TaskTarget, compared_pose};
use crate::uniform::{check_samples, within_path};

/// The step of the difference stencils of [`path_joint_motion`] where the sampled instants
/// are closer than it, as a fraction of the path's duration: small enough that truncation
/// (its square, 1e-10 of the path's time scale) is negligible, large enough that rounding
/// (about ε·|q|/step² in an acceleration, 2e-6 of the path's own scale) stays small.
pub const DIFFERENCE_STEP: f64 = 1e-5;

/// The singularity margin below which a path counts as passing through or near a singularity
/// ([`SingularityMargins`](knotpath_kinematics::SingularityMargins)): the joint rates it asks
/// there are about a thousand times those the same Cartesian motion asks far from it (they
/// grow like the inverse of the margin). The pipeline (with its output checks enforced) and
/// `knotpath check` refuse such a path.
pub const NEAR_SINGULARITY: f64 = 1e-3;

/// The margin below which an error about a joint's limits names the singularity as the
/// likely cause (rates about ten times those far from it).
pub const SINGULARITY_NOTE_MARGIN: f64 = 0.1;

/// Golden-section steps that refine each local minimum of a singularity margin between the
/// sampled instants (the bracket shrinks to 0.618^40 ≈ 4e-9 of two sample spacings).
const MARGIN_REFINEMENT_STEPS: usize = 40;

/// How many of the largest sampled local peaks of each joint's |q̇| and |q̈| are refined
/// between the samples where the path is near a singularity (a margin below
/// [`SINGULARITY_NOTE_MARGIN`] at the peak or a neighbour): the rates peak there on the scale
/// of the margin, which the samples may not resolve.
const REFINED_PEAKS: usize = 2;

/// How many of the smallest sampled local minima of each margin are refined (those below
/// [`SINGULARITY_NOTE_MARGIN`] only: a margin that stays above it at two neighbouring
/// samples leaves a singularity between them only where a joint turns by more than 0.2 rad
/// between them, which its rates show).
const REFINED_MINIMA: usize = 4;

/// One knot interval's deviation from the path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntervalDeviation {
    /// The interval's start, s.
    pub start: f64,
    /// Its end, s.
    pub end: f64,
    /// The largest deviations at its samples (both ends included).
    pub sampled: Deviation,
    /// When the largest sampled position deviation occurs, s.
    pub position_time: f64,
    /// When the largest sampled orientation deviation occurs, s.
    pub orientation_time: f64,
    /// A bound on the deviation anywhere in the interval: between two neighbouring samples
    /// the error vector e (position, rotation) is at most the larger of its two ends plus
    /// spacing²/8 times its curvature |e″|, and spacing²·|e″| is estimated by the second
    /// difference of e at the samples (the larger of the two ends'). Exact for quadratic
    /// errors; for a smooth error its own error is of order spacing⁴·|e⁗|.
    pub bound: Deviation,
}

/// A dense check of a joint trajectory against the path: the report over every sample, the
/// bound over every interval, and each interval on its own.
#[derive(Debug, Clone, PartialEq)]
pub struct TrajectoryCheck {
    /// The largest deviations at the samples, where, and how many samples.
    pub report: DeviationReport,
    /// The largest [`IntervalDeviation::bound`].
    pub bound: Deviation,
    /// One entry per interval of the times checked.
    pub intervals: Vec<IntervalDeviation>,
}

/// The instants of a dense check: `times[0]`, then for each interval its `samples` interior
/// instants and its end.
fn instants(times: &[f64], samples: usize) -> impl Iterator<Item = f64> + '_ {
    let parts = (samples + 1) as f64;
    std::iter::once(times[0]).chain(times.windows(2).flat_map(move |w| {
        (1..=samples)
            .map(move |k| w[0] + (w[1] - w[0]) * k as f64 / parts)
            .chain(std::iter::once(w[1]))
    }))
}

/// The checks [`check_trajectory`] and [`path_joint_motion`] make on their input.
fn check_times<P: CartesianPath + ?Sized>(
    path: &P,
    times: &[f64],
    samples: usize,
) -> Result<(), CartesianError> {
    check_samples(samples)?;
    if times.len() < 2 {
        return Err(CartesianError::TooFew {
            name: "trajectory times",
            needed: 2,
            given: times.len(),
        });
    }
    increasing("trajectory times", times)?;
    within_path("trajectory times", path, times[0])?;
    within_path("trajectory times", path, times[times.len() - 1])?;
    Ok(())
}

/// The deviation from `path` of a joint trajectory given by `joints_at(t, q)` (which writes
/// the joint vector at t into q), at equal times: at every time of `times` and at `samples`
/// interior instants of each interval between them, interval by interval, with a bound
/// between the samples ([`IntervalDeviation::bound`]).
///
/// # Errors
/// Fewer than two times, times not strictly increasing, not finite or outside the path's
/// interval, zero samples or more than [`MAX_DENSE_SAMPLES`](crate::MAX_DENSE_SAMPLES).
pub fn check_trajectory<A, P, F>(
    arm: &A,
    path: &P,
    times: &[f64],
    samples: usize,
    mut joints_at: F,
) -> Result<TrajectoryCheck, CartesianError>
where
    A: Arm,
    A::Target: TaskTarget,
    P: CartesianPath + ?Sized,
    F: FnMut(f64, &mut A::Joints),
{
    check_times(path, times, samples)?;
    let mut q = A::Joints::default();
    let mut error_at = |t: f64| {
        joints_at(t, &mut q);
        arm.forward(&q)
            .error(&compared_pose::<A::Target, P>(path, t))
    };
    let mut report = DeviationReport::default();
    let mut bound = Deviation::default();
    let mut intervals = Vec::with_capacity(times.len() - 1);
    let mut interval = IntervalSamples::with_capacity(samples + 2);
    let mut instants = instants(times, samples);
    let mut at = |t: f64, interval: &mut IntervalSamples, report: &mut DeviationReport| {
        let error = error_at(t);
        let deviation = error.deviation();
        report.record(t, deviation);
        interval.errors.push(error);
        interval.deviations.push(deviation);
    };
    if let Some(t) = instants.next() {
        at(t, &mut interval, &mut report);
    }
    for w in times.windows(2) {
        interval.keep_last();
        for t in instants.by_ref().take(samples + 1) {
            at(t, &mut interval, &mut report);
        }
        let summary = interval.summarize(w[0], w[1]);
        bound = bound.max(summary.bound);
        intervals.push(summary);
    }
    Ok(TrajectoryCheck {
        report,
        bound,
        intervals,
    })
}

/// One interval's error vectors at equally spaced instants, ends included, with their norms
/// and (scratch) the norms of their second differences; reused from interval to interval.
struct IntervalSamples {
    errors: Vec<ErrorVectors>,
    deviations: Vec<Deviation>,
    seconds: Vec<Deviation>,
}

impl IntervalSamples {
    fn with_capacity(n: usize) -> Self {
        Self {
            errors: Vec::with_capacity(n),
            deviations: Vec::with_capacity(n),
            seconds: Vec::with_capacity(n),
        }
    }

    /// Keeps only the last sample: the next interval's first.
    fn keep_last(&mut self) {
        if let (Some(&e), Some(&d)) = (self.errors.last(), self.deviations.last()) {
            self.errors.clear();
            self.deviations.clear();
            self.errors.push(e);
            self.deviations.push(d);
        }
    }

    /// The interval's figures ([`IntervalDeviation`]).
    fn summarize(&mut self, start: f64, end: f64) -> IntervalDeviation {
        let (errors, deviations) = (&self.errors, &self.deviations);
        let m = errors.len();
        let time = |k: usize| {
            if k + 1 == m {
                end
            } else {
                start + (end - start) * k as f64 / (m - 1) as f64
            }
        };
        let mut sampled = Deviation::default();
        let (mut position_time, mut orientation_time) = (start, start);
        for (k, d) in deviations.iter().enumerate() {
            if d.position > sampled.position || (d.position.is_nan() && !sampled.position.is_nan())
            {
                sampled.position = d.position;
                position_time = time(k);
            }
            if d.orientation > sampled.orientation
                || (d.orientation.is_nan() && !sampled.orientation.is_nan())
            {
                sampled.orientation = d.orientation;
                orientation_time = time(k);
            }
        }
        let mut bound = Deviation::default();
        if m >= 3 {
            // The second differences at the interior samples (seconds[k − 1] at sample k),
            // carried to the ends.
            self.seconds.clear();
            self.seconds.extend(errors.windows(3).map(|w| Deviation {
                position: (w[0].position - 2.0 * w[1].position + w[2].position).norm(),
                orientation: (w[0].rotation - 2.0 * w[1].rotation + w[2].rotation).norm(),
            }));
            let second = |k: usize| self.seconds[k.clamp(1, m - 2) - 1];
            for k in 0..m - 1 {
                let ends = deviations[k].max(deviations[k + 1]);
                let curvature = second(k).max(second(k + 1));
                bound = bound.max(Deviation {
                    position: ends.position + curvature.position / 8.0,
                    orientation: ends.orientation + curvature.orientation / 8.0,
                });
            }
        } else {
            bound = sampled;
        }
        IntervalDeviation {
            start,
            end,
            sampled,
            position_time,
            orientation_time,
            bound,
        }
    }
}

/// A joint's largest |q̇| or |q̈| along the path.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct JointPeak {
    /// The value, with its sign (its magnitude is the peak); NaN sticks.
    pub value: f64,
    /// When, s.
    pub time: f64,
}

impl JointPeak {
    fn offer(&mut self, value: f64, time: f64) {
        if value.abs() > self.value.abs() || (value.is_nan() && !self.value.is_nan()) {
            *self = Self { value, time };
        }
    }
}

/// Where the path comes nearest to one of the arm's singularities.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingularityPass {
    /// Which singularity.
    pub singularity: Singularity,
    /// The smallest margin ([`SingularityMargins`](knotpath_kinematics::SingularityMargins)):
    /// 0 at the singularity.
    pub margin: f64,
    /// When, s.
    pub time: f64,
}

impl SingularityPass {
    /// Whether it is within [`NEAR_SINGULARITY`] of the singularity (or its margin is NaN).
    #[must_use]
    pub fn is_near(&self) -> bool {
        self.margin.is_nan() || self.margin < NEAR_SINGULARITY
    }
}

/// The path's joint state at one instant of [`path_joint_motion_with`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathJointState<'a> {
    /// The time, s.
    pub time: f64,
    /// The joints, rad.
    pub position: &'a [f64],
    /// Their rates, rad/s.
    pub velocity: &'a [f64],
    /// Their accelerations, rad/s².
    pub acceleration: &'a [f64],
}

/// The path's own joint motion: the inverse kinematics at the instants of a dense check,
/// differentiated there.
#[derive(Debug, Clone, PartialEq)]
pub struct PathJointMotion {
    /// Instants sampled.
    pub samples: usize,
    /// Per joint, the largest |q̇|.
    pub velocity: Vec<JointPeak>,
    /// Per joint, the largest |q̈|.
    pub acceleration: Vec<JointPeak>,
    /// For each singularity the arm has, the path's nearest approach (the sampled local
    /// minima of its margin refined between the samples), nearest first.
    pub singularities: Vec<SingularityPass>,
    /// The first place where a joint turns by more than half a turn between two neighbouring
    /// instants (it crosses its limit where no equivalent angle fits, or the inverse changes
    /// branch): no continuous joint motion follows the path there.
    pub jump: Option<JointJump>,
}

/// A joint turning by more than half a turn between two neighbouring instants.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointJump {
    /// The joint, from 0.
    pub joint: usize,
    /// Its angle at the earlier instant, rad.
    pub from: f64,
    /// Its angle at the later instant, rad.
    pub to: f64,
    /// The earlier instant, s.
    pub start: f64,
    /// The later instant, s.
    pub end: f64,
}

impl JointJump {
    /// The same as a [`CartesianError::JointJump`].
    #[must_use]
    pub fn error(&self) -> CartesianError {
        CartesianError::JointJump {
            joint: self.joint,
            from: self.from,
            to: self.to,
            start: self.start,
            end: self.end,
        }
    }
}

/// The first joint turning by more than half a turn between neighbouring instants.
fn largest_jump<J: AsRef<[f64]>>(ts: &[f64], qs: &[J]) -> Option<JointJump> {
    qs.windows(2).zip(ts.windows(2)).find_map(|(q, t)| {
        q[0].as_ref()
            .iter()
            .zip(q[1].as_ref())
            .enumerate()
            .find(|(_, (a, b))| (*b - *a).abs() > std::f64::consts::PI)
            .map(|(joint, (&from, &to))| JointJump {
                joint,
                from,
                to,
                start: t[0],
                end: t[1],
            })
    })
}

impl PathJointMotion {
    /// The nearest approach to any singularity.
    #[must_use]
    pub fn nearest_singularity(&self) -> Option<SingularityPass> {
        self.singularities.first().copied()
    }
}

/// [`path_joint_motion_with`] without a visitor.
///
/// # Errors
/// As [`path_joint_motion_with`].
pub fn path_joint_motion<A, P>(
    arm: &A,
    configuration: A::Configuration,
    path: &P,
    times: &[f64],
    samples: usize,
) -> Result<PathJointMotion, CartesianError>
where
    A: Arm,
    A::Target: TaskTarget,
    P: CartesianPath + ?Sized,
{
    path_joint_motion_with(arm, configuration, path, times, samples, |_| {})
}

/// The joint motion the path itself asks of `arm` in `configuration`: the inverse kinematics
/// at the instants of a dense check (every time of `times` and `samples` interior instants
/// of each interval), each angle moved by whole turns next to the one before, then
/// differentiated at each instant by three-point differences on its neighbours (or, where
/// they are closer than [`DIFFERENCE_STEP`] of the path's duration, or at the path's ends, on
/// extra samples at that step: central inside, one-sided second-order at the ends).
/// `visit` sees each instant's state. The margins of the arm's singularities are tracked
/// at every instant and their smallest local minima refined between the samples.
///
/// Near a singularity the rates grow like the inverse of its margin; through one, a joint
/// turns by up to half a turn between neighbouring instants and the rates show it.
///
/// # Errors
/// As [`check_trajectory`], and a pose the arm cannot reach in `configuration` (naming its
/// time).
pub fn path_joint_motion_with<A, P, V>(
    arm: &A,
    configuration: A::Configuration,
    path: &P,
    times: &[f64],
    samples: usize,
    mut visit: V,
) -> Result<PathJointMotion, CartesianError>
where
    A: Arm,
    A::Target: TaskTarget,
    P: CartesianPath + ?Sized,
    V: FnMut(&PathJointState<'_>),
{
    check_times(path, times, samples)?;
    let solve = |t: f64, near: Option<&A::Joints>| -> Result<A::Joints, CartesianError> {
        let target = A::Target::from_pose(&compared_pose::<A::Target, P>(path, t), t)?;
        solve_near(arm, configuration, &target, t, near)
    };
    let ts: Vec<f64> = instants(times, samples).collect();
    let mut qs: Vec<A::Joints> = Vec::with_capacity(ts.len());
    for &t in &ts {
        let q = solve(t, qs.last())?;
        qs.push(q);
    }
    let (t0, tf) = (path.start_time(), path.end_time());
    let step = DIFFERENCE_STEP * (tf - t0);
    let joints = A::Joints::default().as_ref().len();
    let mut velocity = vec![JointPeak::default(); joints];
    let mut acceleration = vec![JointPeak::default(); joints];
    let (mut v, mut a) = (A::Joints::default(), A::Joints::default());
    let (mut vs, mut accs) = (Vec::with_capacity(ts.len()), Vec::with_capacity(ts.len()));
    let last = ts.len() - 1;
    for k in 0..=last {
        let (t, q) = (ts[k], &qs[k]);
        let spacing = |j: usize| ts[j] - ts[j - 1];
        if k > 0 && k < last && spacing(k).min(spacing(k + 1)) >= step {
            // Symmetric about t (second order): where the spacing changes (at a knot), the
            // farther neighbour is replaced by a sample at the nearer one's distance.
            let (back, ahead) = (spacing(k), spacing(k + 1));
            let h = back.min(ahead);
            let neighbour = |j: usize, offset: f64, far: bool| -> Result<_, CartesianError> {
                Ok(if far {
                    (t + offset, solve(t + offset, Some(q))?)
                } else {
                    (ts[j], qs[j])
                })
            };
            let (tb, before) = neighbour(k - 1, -h, back > h * (1.0 + 1e-9))?;
            let (ta, after) = neighbour(k + 1, h, ahead > h * (1.0 + 1e-9))?;
            three_point([tb, t, ta], [&before, q, &after], &mut v, &mut a);
        } else if t - step >= t0 && t + step <= tf {
            let before = solve(t - step, Some(q))?;
            let after = solve(t + step, Some(q))?;
            three_point(
                [t - step, t, t + step],
                [&before, q, &after],
                &mut v,
                &mut a,
            );
        } else {
            // One-sided, second order: towards the inside of the path.
            let h = if t + 3.0 * step <= tf { step } else { -step };
            let q1 = solve(t + h, Some(q))?;
            let q2 = solve(t + 2.0 * h, Some(&q1))?;
            let q3 = solve(t + 3.0 * h, Some(&q2))?;
            for j in 0..joints {
                let f = [
                    q.as_ref()[j],
                    q1.as_ref()[j],
                    q2.as_ref()[j],
                    q3.as_ref()[j],
                ];
                v.as_mut()[j] = (-3.0 * f[0] + 4.0 * f[1] - f[2]) / (2.0 * h);
                a.as_mut()[j] = (2.0 * f[0] - 5.0 * f[1] + 4.0 * f[2] - f[3]) / (h * h);
            }
        }
        for j in 0..joints {
            velocity[j].offer(v.as_ref()[j], t);
            acceleration[j].offer(a.as_ref()[j], t);
        }
        visit(&PathJointState {
            time: t,
            position: q.as_ref(),
            velocity: v.as_ref(),
            acceleration: a.as_ref(),
        });
        vs.push(v);
        accs.push(a);
    }
    let margins: Vec<SingularityMargins> = qs.iter().map(|q| arm.singularity_margins(q)).collect();
    // Near a singularity the rates peak on a scale the samples may not resolve: refine there.
    let near = |k: usize| {
        (k.saturating_sub(1)..=(k + 1).min(last))
            .filter_map(|i| margins[i].nearest())
            .any(|(_, m)| m.is_nan() || m < SINGULARITY_NOTE_MARGIN)
    };
    let rates_at = |t: f64, near_q: &A::Joints, h: f64| -> Option<(A::Joints, A::Joints)> {
        let q = solve(t, Some(near_q)).ok()?;
        let before = solve(t - h, Some(&q)).ok()?;
        let after = solve(t + h, Some(&q)).ok()?;
        let (mut v, mut a) = (A::Joints::default(), A::Joints::default());
        three_point([t - h, t, t + h], [&before, &q, &after], &mut v, &mut a);
        Some((v, a))
    };
    for (peaks, series, derivative) in [(&mut velocity, &vs, 0), (&mut acceleration, &accs, 1)] {
        for (j, peak) in peaks.iter_mut().enumerate() {
            let value = |k: usize| series[k].as_ref()[j].abs();
            let mut maxima: Vec<usize> = (1..last)
                .filter(|&k| value(k) >= value(k - 1) && value(k) >= value(k + 1) && near(k))
                .collect();
            maxima.sort_by(|&x, &y| value(y).total_cmp(&value(x)));
            maxima.truncate(REFINED_PEAKS);
            for k in maxima {
                let (lo, hi) = (ts[k - 1], ts[k + 1]);
                let h = ((hi - lo) * 1e-3).max(1e-3 * step);
                let mut best = (ts[k], series[k].as_ref()[j]);
                let mut minus_rate = |t: f64| match rates_at(t, &qs[k], h) {
                    Some((v, a)) => {
                        let r = if derivative == 0 { v } else { a }.as_ref()[j];
                        if r.abs() > best.1.abs() {
                            best = (t, r);
                        }
                        -r.abs()
                    }
                    None => 0.0,
                };
                golden_minimum(lo + h, hi - h, &mut minus_rate);
                peak.offer(best.1, best.0);
            }
        }
    }
    let jump = largest_jump(&ts, &qs);
    let singularities =
        nearest_singularities(arm, &ts, &qs, &margins, |t, near| solve(t, Some(near)));
    Ok(PathJointMotion {
        samples: ts.len(),
        jump,
        velocity,
        acceleration,
        singularities,
    })
}

/// q′ and q″ at the middle of three instants (not necessarily equally spaced), exact for
/// quadratics.
fn three_point<J: AsRef<[f64]> + AsMut<[f64]>>(
    [t0, t1, t2]: [f64; 3],
    [q0, q1, q2]: [&J; 3],
    v: &mut J,
    a: &mut J,
) {
    let (h0, h1) = (t1 - t0, t2 - t1);
    let sum = h0 + h1;
    for j in 0..q1.as_ref().len() {
        let back = (q1.as_ref()[j] - q0.as_ref()[j]) / h0;
        let ahead = (q2.as_ref()[j] - q1.as_ref()[j]) / h1;
        v.as_mut()[j] = (back * h1 + ahead * h0) / sum;
        a.as_mut()[j] = 2.0 * (ahead - back) / sum;
    }
}

/// The margin of one singularity among an arm's margins.
fn margin_of(margins: &SingularityMargins, which: Singularity) -> Option<f64> {
    match which {
        Singularity::Shoulder => margins.shoulder,
        Singularity::Elbow => margins.elbow,
        Singularity::Wrist => margins.wrist,
    }
}

/// For each singularity the arm has: the smallest margin along the sampled instants, its
/// [`REFINED_MINIMA`] smallest local minima refined by golden-section search between their
/// neighbouring instants (a pose the search cannot solve counts as on the singularity).
fn nearest_singularities<A, S>(
    arm: &A,
    ts: &[f64],
    qs: &[A::Joints],
    all: &[SingularityMargins],
    mut solve: S,
) -> Vec<SingularityPass>
where
    A: Arm,
    S: FnMut(f64, &A::Joints) -> Result<A::Joints, CartesianError>,
{
    let mut passes = Vec::new();
    for which in [
        Singularity::Shoulder,
        Singularity::Elbow,
        Singularity::Wrist,
    ] {
        let margins: Option<Vec<f64>> = all.iter().map(|m| margin_of(m, which)).collect();
        let Some(margins) = margins else { continue };
        let n = margins.len();
        let mut best = SingularityPass {
            singularity: which,
            margin: f64::INFINITY,
            time: ts[0],
        };
        let mut minima: Vec<usize> = (0..n)
            .filter(|&k| {
                (k == 0 || margins[k] <= margins[k - 1])
                    && (k + 1 == n || margins[k] <= margins[k + 1])
            })
            .collect();
        // The smallest sampled margin is the pass when nothing is near enough to refine.
        if let Some(&k) = minima
            .iter()
            .min_by(|&&a, &&b| margins[a].total_cmp(&margins[b]))
        {
            best.margin = margins[k];
            best.time = ts[k];
        }
        minima.retain(|&k| margins[k].is_nan() || margins[k] < SINGULARITY_NOTE_MARGIN);
        minima.sort_by(|&a, &b| margins[a].total_cmp(&margins[b]));
        minima.truncate(REFINED_MINIMA);
        for k in minima {
            if margins[k] < best.margin {
                best.margin = margins[k];
                best.time = ts[k];
            }
            let (lo, hi) = (k.saturating_sub(1), (k + 1).min(n - 1));
            let near = qs[k];
            let mut margin_at = |t: f64| match solve(t, &near) {
                Ok(q) => margin_of(&arm.singularity_margins(&q), which).unwrap_or(f64::INFINITY),
                Err(_) => 0.0,
            };
            let (t, m) = golden_minimum(ts[lo], ts[hi], &mut margin_at);
            if m < best.margin {
                best.margin = m;
                best.time = t;
            }
        }
        passes.push(best);
    }
    passes.sort_by(|a, b| a.margin.total_cmp(&b.margin));
    passes
}

/// The minimum of `f` on [a, b] by golden-section search (f unimodal there), and where.
fn golden_minimum(mut a: f64, mut b: f64, f: &mut impl FnMut(f64) -> f64) -> (f64, f64) {
    const INVERSE_PHI: f64 = 0.618_033_988_749_894_9;
    let mut c = b - INVERSE_PHI * (b - a);
    let mut d = a + INVERSE_PHI * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..MARGIN_REFINEMENT_STEPS {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - INVERSE_PHI * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + INVERSE_PHI * (b - a);
            fd = f(d);
        }
    }
    if fc < fd { (c, fc) } else { (d, fd) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_point_is_exact_for_quadratics() {
        // q = 2 + 3t − 5t² at uneven instants.
        let q = |t: f64| [2.0 + 3.0 * t - 5.0 * t * t];
        let (t0, t1, t2) = (0.1, 0.25, 0.7);
        let (mut v, mut a) = ([0.0], [0.0]);
        three_point([t0, t1, t2], [&q(t0), &q(t1), &q(t2)], &mut v, &mut a);
        assert!((v[0] - (3.0 - 10.0 * t1)).abs() < 1e-13, "{v:?}");
        assert!((a[0] + 10.0).abs() < 1e-12, "{a:?}");
    }

    #[test]
    fn golden_section_finds_a_v_shaped_minimum() {
        let (t, m) = golden_minimum(0.0, 1.0, &mut |t| (t - 0.3141).abs());
        assert!((t - 0.3141).abs() < 1e-8 && m < 1e-8, "{t} {m}");
    }

    #[test]
    fn the_bound_is_exact_for_a_quadratic_error() {
        // e(t) = (1 − (2t − 1)²) along x: zero at the ends, 1 at t = ½. With 2 interior
        // samples (t = 1/3, 2/3: e = 8/9) the bound must reach 1.
        let e = |t: f64| ErrorVectors {
            position: nalgebra::Vector3::new(1.0 - (2.0 * t - 1.0).powi(2), 0.0, 0.0),
            rotation: nalgebra::Vector3::zeros(),
        };
        let mut interval = IntervalSamples::with_capacity(4);
        for k in 0..4 {
            let error = e(f64::from(k) / 3.0);
            interval.deviations.push(error.deviation());
            interval.errors.push(error);
        }
        let s = interval.summarize(0.0, 1.0);
        assert!((s.sampled.position - 8.0 / 9.0).abs() < 1e-15);
        assert!(s.bound.position >= 1.0 - 1e-15, "{s:?}");
        assert!(s.bound.position <= 1.0 + 1.0 / 9.0, "{s:?}");
    }
}
