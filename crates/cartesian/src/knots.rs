//! The thesis's section 3.4: knot points by the joint-space midpoint test, and, beyond the
//! thesis, the dense measure of the deviation between knots and the refinement that makes
//! it meet the bounds.

use std::f64::consts::{PI, TAU};

use knotpath_kinematics::{Arm, JointLimits};
use nalgebra::Isometry3;

use crate::error::{CartesianError, KnotExcess};
use crate::options::KnotSearch;
use crate::path::CartesianPath;
use crate::target::{Deviation, TaskTarget, compared_pose};

/// A knot point: a time, the path's pose there and the joint vector reaching it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Knot<J> {
    /// t, s.
    pub time: f64,
    /// The path's pose at t.
    pub pose: Isometry3<f64>,
    /// The joint vector, rad, in the configuration held.
    pub joints: J,
}

/// The times of a knot table, s.
#[must_use]
pub fn knot_times<J>(knots: &[Knot<J>]) -> Vec<f64> {
    knots.iter().map(|k| k.time).collect()
}

/// One joint's angle at every knot of a table, rad (the values a joint spline interpolates).
/// Empty for a joint the arm does not have.
#[must_use]
pub fn knot_joint<J: AsRef<[f64]>>(knots: &[Knot<J>], joint: usize) -> Vec<f64> {
    knots
        .iter()
        .filter_map(|k| k.joints.as_ref().get(joint).copied())
        .collect()
}

/// The largest deviation measured over a set of knot intervals, and where.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DeviationReport {
    /// The largest position deviation, metres.
    pub position: f64,
    /// The time it occurs, s.
    pub position_time: f64,
    /// The largest orientation deviation, rad.
    pub orientation: f64,
    /// The time it occurs, s.
    pub orientation_time: f64,
    /// Instants sampled.
    pub samples: usize,
}

impl DeviationReport {
    /// Takes a sample; a NaN deviation (the path not finite there) sticks as the maximum, at
    /// its time, so that it is reported rather than dropped.
    pub(crate) fn record(&mut self, t: f64, d: Deviation) {
        if bigger(d.position, self.position) {
            self.position = d.position;
            self.position_time = t;
        }
        if bigger(d.orientation, self.orientation) {
            self.orientation = d.orientation;
            self.orientation_time = t;
        }
        self.samples += 1;
    }

    /// Both maxima as a [`Deviation`].
    #[must_use]
    pub fn deviation(&self) -> Deviation {
        Deviation {
            position: self.position,
            orientation: self.orientation,
        }
    }
}

/// Refined knots and their deviations.
pub(crate) type Refined<J> = (Vec<Knot<J>>, Measured);

/// The dense and the midpoint deviation of a set of knot intervals.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Measured {
    pub(crate) dense: DeviationReport,
    pub(crate) midpoint: DeviationReport,
}

/// What the knot search needs, bundled: the arm, its configuration, the path and the bounds.
pub(crate) struct Problem<'a, A: Arm, P: ?Sized> {
    pub(crate) arm: &'a A,
    pub(crate) configuration: A::Configuration,
    pub(crate) path: &'a P,
    pub(crate) position: f64,
    pub(crate) orientation: f64,
}

impl<A, P> Problem<'_, A, P>
where
    A: Arm,
    A::Target: TaskTarget,
    P: CartesianPath + ?Sized,
{
    /// The knot at `time`, its joints brought next to `near` (if given) by multiples of 2π.
    pub(crate) fn knot(
        &self,
        time: f64,
        near: Option<&A::Joints>,
    ) -> Result<Knot<A::Joints>, CartesianError> {
        let pose = self.path.pose(time);
        let target = A::Target::from_pose(&pose, time)?;
        let joints = solve_near(self.arm, self.configuration, &target, time, near)?;
        Ok(Knot { time, pose, joints })
    }

    /// The deviation at fraction `lambda` of the joint-space line from `left` to `right`.
    #[inline]
    pub(crate) fn deviation_at(
        &self,
        left: &Knot<A::Joints>,
        right: &Knot<A::Joints>,
        lambda: f64,
    ) -> (f64, Deviation) {
        let t = left.time + lambda * (right.time - left.time);
        let mut q = left.joints;
        for (q, (&a, &b)) in q
            .as_mut()
            .iter_mut()
            .zip(left.joints.as_ref().iter().zip(right.joints.as_ref()))
        {
            *q = a + lambda * (b - a);
        }
        let reached = self.arm.forward(&q);
        (
            t,
            reached.deviation(&compared_pose::<A::Target, P>(self.path, t)),
        )
    }

    /// The fraction of a failed interval to keep: the midpoint deviation grows as the square
    /// of the interval, so √(bound/deviation) of it would just meet the bound; 0.9 of that,
    /// kept within [0.1, 0.95] so that every failure shortens the interval.
    fn scaled_fraction(&self, d: Deviation) -> f64 {
        let ratio = (self.position / d.position).min(self.orientation / d.orientation);
        (0.9 * ratio.sqrt()).clamp(0.1, 0.95)
    }

    fn within(&self, d: Deviation) -> bool {
        d.within(self.position, self.orientation)
    }

    /// A deviation `d` at `time` beyond the tolerances, for [`CartesianError::KnotCapReached`].
    fn excess(&self, time: f64, d: Deviation) -> KnotExcess {
        KnotExcess {
            time,
            deviation: d,
            tolerance: Deviation {
                position: self.position,
                orientation: self.orientation,
            },
        }
    }

    /// Appends `knot` unless `knots` already holds `max`: then the cap's error, saying how far
    /// the knots had come and the last `excess` found.
    fn push_knot(
        &self,
        knots: &mut Vec<Knot<A::Joints>>,
        knot: Knot<A::Joints>,
        max: usize,
        excess: Option<KnotExcess>,
    ) -> Result<(), CartesianError> {
        if knots.len() >= max {
            return Err(CartesianError::KnotCapReached {
                max,
                reached: knots.last().map_or(knot.time, |k| k.time),
                end: self.path.end_time(),
                excess,
            });
        }
        knots.push(knot);
        Ok(())
    }

    /// The thesis's section 3.4 on one line segment, from the knot `left` (already in
    /// `knots`) to the time `goal`: test the joint midpoint; while it fails, move the right
    /// end back (to the middle, or by the scaled step); once it passes, the right end is a
    /// knot and the search restarts from it towards the goal. Intervals that hit the cap are
    /// appended to `unmet`.
    pub(crate) fn thesis_knots(
        &self,
        goal: f64,
        search: KnotSearch,
        max_bisections: u32,
        max_knots: usize,
        knots: &mut Vec<Knot<A::Joints>>,
        unmet: &mut Vec<(f64, f64)>,
    ) -> Result<(), CartesianError> {
        let mut left = last(knots);
        let mut goal_knot = self.knot(goal, Some(&left.joints))?;
        let mut excess = None;
        while left.time < goal {
            let mut right = goal_knot;
            let mut halvings = 0;
            loop {
                let (t, d) = self.deviation_at(&left, &right, 0.5);
                if self.within(d) {
                    break;
                }
                excess = Some(self.excess(t, d));
                if halvings == max_bisections {
                    unmet.push((left.time, right.time));
                    break;
                }
                let fraction = match search {
                    KnotSearch::Bisection => 0.5,
                    KnotSearch::Scaled => self.scaled_fraction(d),
                };
                let next = left.time + fraction * (right.time - left.time);
                if next <= left.time || next >= right.time {
                    unmet.push((left.time, right.time));
                    break;
                }
                right = self.knot(next, Some(&left.joints))?;
                halvings += 1;
            }
            self.check_jump(&left, &right)?;
            self.push_knot(knots, right, max_knots, excess)?;
            left = right;
            if left.time < goal {
                // The goal's angles, solved again from the new left knot: next to it by
                // whole turns, and for a numerical chain continued from it.
                goal_knot = self.knot(goal, Some(&left.joints))?;
            }
        }
        Ok(())
    }

    /// The largest deviation over `samples` interior instants k/(samples + 1) of the
    /// interval, recorded in `measured` (the instant λ = ½, sampled when `samples` is odd,
    /// also as the interval's midpoint deviation).
    pub(crate) fn dense_interval(
        &self,
        left: &Knot<A::Joints>,
        right: &Knot<A::Joints>,
        samples: usize,
        measured: &mut Measured,
    ) -> Deviation {
        let parts = (samples + 1) as f64;
        let middle = (samples % 2 == 1).then_some(samples.div_ceil(2));
        let mut worst = Deviation::default();
        for k in 1..=samples {
            // k/(S + 1) by division, so that the middle sample is exactly ½.
            let (t, d) = self.deviation_at(left, right, k as f64 / parts);
            measured.dense.record(t, d);
            if middle == Some(k) {
                measured.midpoint.record(t, d);
            }
            worst = worst.max(d);
        }
        if middle.is_none() {
            let (t, d) = self.deviation_at(left, right, 0.5);
            measured.midpoint.record(t, d);
        }
        worst
    }

    /// Halves every interval of `knots` whose dense deviation exceeds a bound until none
    /// does (or the cap is hit), returning the refined knots and the dense report.
    pub(crate) fn refine(
        &self,
        knots: &[Knot<A::Joints>],
        samples: usize,
        max_bisections: u32,
        max_knots: usize,
        unmet: &mut Vec<(f64, f64)>,
    ) -> Result<Refined<A::Joints>, CartesianError> {
        let mut report = Measured::default();
        let mut refined = Vec::with_capacity(knots.len());
        let Some(first) = knots.first() else {
            return Ok((refined, report));
        };
        refined.push(*first);
        // Right ends still to reach, with the halvings of the interval ending there.
        let mut pending: Vec<(Knot<A::Joints>, u32)> = Vec::new();
        let mut excess = None;
        for next in &knots[1..] {
            pending.push((*next, 0));
            while let Some(&(right, depth)) = pending.last() {
                let left = last(&refined);
                let mut trial = Measured::default();
                let worst = self.dense_interval(&left, &right, samples, &mut trial);
                let middle = 0.5 * (left.time + right.time);
                let splittable =
                    depth < max_bisections && middle > left.time && middle < right.time;
                if self.within(worst) || !splittable {
                    if !self.within(worst) {
                        unmet.push((left.time, right.time));
                    }
                    self.check_jump(&left, &right)?;
                    report.dense.merge(&trial.dense);
                    report.midpoint.merge(&trial.midpoint);
                    pending.pop();
                    self.push_knot(&mut refined, right, max_knots, excess)?;
                } else {
                    excess = Some(self.excess(trial.dense.worst_time(worst, self), worst));
                    let middle_knot = self.knot(middle, Some(&left.joints))?;
                    let top = pending.len() - 1;
                    pending[top].1 = depth + 1;
                    pending.push((middle_knot, depth + 1));
                }
            }
        }
        Ok((refined, report))
    }

    /// The dense and midpoint deviations of a knot table.
    pub(crate) fn measure(&self, knots: &[Knot<A::Joints>], samples: usize) -> Measured {
        let mut measured = Measured::default();
        for w in knots.windows(2) {
            self.dense_interval(&w[0], &w[1], samples, &mut measured);
        }
        measured
    }

    /// An error if a joint turns by more than half a turn between two knots.
    fn check_jump(
        &self,
        left: &Knot<A::Joints>,
        right: &Knot<A::Joints>,
    ) -> Result<(), CartesianError> {
        for (joint, (&from, &to)) in left
            .joints
            .as_ref()
            .iter()
            .zip(right.joints.as_ref())
            .enumerate()
        {
            if (to - from).abs() > PI {
                return Err(CartesianError::JointJump {
                    joint,
                    from,
                    to,
                    start: left.time,
                    end: right.time,
                });
            }
        }
        Ok(())
    }
}

impl DeviationReport {
    /// The time of the component of `worst` (this report's maxima) that misses the
    /// tolerances of `problem` by the larger factor.
    fn worst_time<A: Arm, P: ?Sized>(&self, worst: Deviation, problem: &Problem<'_, A, P>) -> f64 {
        if worst.position / problem.position >= worst.orientation / problem.orientation {
            self.position_time
        } else {
            self.orientation_time
        }
    }

    fn merge(&mut self, other: &Self) {
        if bigger(other.position, self.position) {
            self.position = other.position;
            self.position_time = other.position_time;
        }
        if bigger(other.orientation, self.orientation) {
            self.orientation = other.orientation;
            self.orientation_time = other.orientation_time;
        }
        self.samples += other.samples;
    }
}

/// Whether `value` replaces `current` as a maximum: larger, or the first NaN.
fn bigger(value: f64, current: f64) -> bool {
    value > current || (value.is_nan() && !current.is_nan())
}

fn last<J: Copy>(knots: &[Knot<J>]) -> Knot<J> {
    knots[knots.len() - 1]
}

/// The inverse kinematics of `target` (the path's pose at `time`) in `configuration`,
/// continued from `near` where given ([`Arm::inverse_near`]) and brought next to it by
/// multiples of 2π.
pub(crate) fn solve_near<A: Arm>(
    arm: &A,
    configuration: A::Configuration,
    target: &A::Target,
    time: f64,
    near: Option<&A::Joints>,
) -> Result<A::Joints, CartesianError> {
    let solved = match near {
        Some(near) => arm.inverse_near(target, configuration, near),
        None => arm.inverse(target, configuration),
    };
    let mut joints = solved.map_err(|source| CartesianError::Kinematics { time, source })?;
    if let Some(near) = near {
        unwrap_near(near.as_ref(), joints.as_mut(), arm.limits());
    }
    Ok(joints)
}

/// Moves every angle of `joints` by the multiple of 2π that brings it nearest to `near`,
/// when the moved angle is inside the joint's limits.
pub(crate) fn unwrap_near(near: &[f64], joints: &mut [f64], limits: &[JointLimits]) {
    for (i, (q, &n)) in joints.iter_mut().zip(near).enumerate() {
        let turns = (*q - n) / TAU;
        // Within half a turn (nearly always) nothing moves: no rounding call.
        if turns.abs() >= 0.5 {
            let turns = turns.round();
            let moved = *q - turns * TAU;
            if limits.get(i).is_none_or(|l| l.contains(moved)) {
                *q = moved;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unwrap_moves_by_whole_turns_inside_the_limits() {
        let limits = [JointLimits::new(-10.0, 10.0), JointLimits::FULL_TURN];
        let mut q = [3.0 - TAU, 3.1];
        unwrap_near(&[3.1, -3.1], &mut q, &limits);
        // Joint 0 comes back next to 3.1; joint 1 would leave [−π, π] and stays.
        assert!((q[0] - 3.0).abs() < 1e-15);
        assert_eq!(q[1], 3.1);
        let mut r = [0.5, 0.2];
        unwrap_near(&[0.4, 0.1], &mut r, &limits);
        assert_eq!(r, [0.5, 0.2]);
    }
}
