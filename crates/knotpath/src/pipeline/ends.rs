//! The joint end states of the splines: at rest (the thesis's practice), given, or the
//! path's own motion at its ends mapped into joint space.

use knotpath_cartesian::{CartesianPath, Knot, TaskTarget, knot_at};
use knotpath_kinematics::Arm;
use std::f64::consts::PI;

use knotpath_splines::EndState;

use super::PipelineError;

/// The step of the one-sided difference stencils of [`EndStates::Path`], as a fraction of the
/// path's duration: the nine samples (the stencils at h and at 2h) span 8 × 1e-4 = 0.08 % of
/// it. The stencils are exact for quartics; for a smooth path the step keeps truncation
/// (h⁴ for the velocity, h³ for the acceleration) and rounding (ε/h, ε/h²) both small, and
/// it does not shrink with the knot spacing (tighter tolerances do not cost accuracy).
pub const END_STATE_STEP: f64 = 1e-4;

/// How far the stencils at h and at 2h may disagree before the path's joint motion at an end
/// is refused as not smooth (a singularity or a corner there). The estimates are compared in
/// the path's own time scale T (its duration): |v − v₂|·T and |a − a₂|·T² against this times
/// 1 + |q| + |v|·T (or |a|·T²), so the test means the same on a 1 ms path and a 1 h one, and
/// the rounding noise (about 27ε|q|/h² · T² = 6e-7 |q|) stays far below it; a singular end
/// disagrees by O(1).
pub const END_STATE_AGREEMENT: f64 = 1e-4;

/// The most of the path's duration the nine samples may span when the time's rounding forces
/// a step above [`END_STATE_STEP`]: beyond it the path is too short for its time.
pub const END_STATE_MAX_SPAN: f64 = 0.01;

/// What each joint's spline does at the ends of the path.
///
/// With the `serde` feature: `"rest"`, `"path"` (the job file's spelling) or
/// `{"given": [{"start": {"velocity": …, "acceleration": …}, "end": {…}}, …]}`, one entry per
/// joint.
#[derive(Debug, Clone, PartialEq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "kebab-case")
)]
pub enum EndStates {
    /// Every joint at rest at both ends (velocity and acceleration zero): the thesis's
    /// practice. Right for a path that starts and ends at rest with zero acceleration; on a
    /// path that moves at its ends it forces a stop the path does not make.
    Rest,
    /// The joint velocity and acceleration of the path itself at each end: the inverse
    /// kinematics of the path differentiated by one-sided five-point stencils (step
    /// [`END_STATE_STEP`] of the path's duration) inside the path, checked against the same
    /// stencils at twice the step. For a path at rest at its ends the velocities are zero
    /// (to rounding) and the accelerations are the path's (a rest-to-rest cubic has nonzero
    /// end acceleration). The default.
    #[default]
    Path,
    /// Given per joint: (start, end).
    Given(#[cfg_attr(feature = "serde", serde(with = "given_serde"))] Vec<(EndState, EndState)>),
}

/// The serde form of [`EndStates::Given`]: one `{start, end}` table per joint, each end a
/// `{velocity, acceleration}` table (knotpath-splines' `EndState` has no serde form of its own).
#[cfg(feature = "serde")]
mod given_serde {
    use knotpath_splines::EndState;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// One end state.
    #[derive(Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct End {
        velocity: f64,
        acceleration: f64,
    }

    /// One joint's two ends.
    #[derive(Serialize, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Joint {
        start: End,
        end: End,
    }

    fn end(state: &EndState) -> End {
        End {
            velocity: state.velocity,
            acceleration: state.acceleration,
        }
    }

    fn state(end: End) -> EndState {
        EndState::new(end.velocity, end.acceleration)
    }

    pub(super) fn serialize<S: Serializer>(
        given: &[(EndState, EndState)],
        serializer: S,
    ) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(given.iter().map(|(start, stop)| Joint {
            start: end(start),
            end: end(stop),
        }))
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>>(
        deserializer: D,
    ) -> Result<Vec<(EndState, EndState)>, D::Error> {
        Ok(Vec::<Joint>::deserialize(deserializer)?
            .into_iter()
            .map(|j| (state(j.start), state(j.end)))
            .collect())
    }
}

/// f′(0) from f(kh), k = 0..4, exact for quartics: (−25, 48, −36, 16, −3) / 12h.
const VELOCITY: [f64; 5] = [-25.0, 48.0, -36.0, 16.0, -3.0];
/// f″(0) from f(kh), k = 0..4, exact for quartics: (35, −104, 114, −56, 11) / 12h².
const ACCELERATION: [f64; 5] = [35.0, -104.0, 114.0, -56.0, 11.0];

/// Which end of the path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PathEnd {
    /// The first knot.
    Start,
    /// The last knot.
    End,
}

impl std::fmt::Display for PathEnd {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Start => "start",
            Self::End => "end",
        })
    }
}

impl EndStates {
    /// The (start, end) state of each joint for splines along `path`, as [`Pipeline::plan`]
    /// resolves them, without planning: for checking a request first. The ends' joints are
    /// the inverse kinematics of the path's first and last poses in `configuration`.
    ///
    /// # Errors
    /// As the end-state stage of [`Pipeline::plan`]: a pose the arm cannot reach at an end,
    /// a jump, motion that is not smooth at an end, a path too short for its time, a count of
    /// given states other than the arm's joints.
    ///
    /// [`Pipeline::plan`]: super::Pipeline::plan
    pub fn for_path<A, P>(
        &self,
        arm: &A,
        configuration: A::Configuration,
        path: &P,
    ) -> Result<Vec<(EndState, EndState)>, PipelineError>
    where
        A: Arm,
        A::Target: TaskTarget,
        P: CartesianPath + ?Sized,
    {
        let first = knot_at(arm, configuration, path, path.start_time(), None)?;
        let last = knot_at(
            arm,
            configuration,
            path,
            path.end_time(),
            Some(&first.joints),
        )?;
        let joints = A::Joints::default().as_ref().len();
        self.resolve(arm, configuration, path, &[first, last], joints)
    }

    /// The (start, end) state of each of `joints` joints for the splines through `knots`.
    pub(crate) fn resolve<A, P>(
        &self,
        arm: &A,
        configuration: A::Configuration,
        path: &P,
        knots: &[Knot<A::Joints>],
        joints: usize,
    ) -> Result<Vec<(EndState, EndState)>, PipelineError>
    where
        A: Arm,
        A::Target: TaskTarget,
        P: CartesianPath + ?Sized,
    {
        match (self, knots) {
            (Self::Rest, _) => Ok(vec![(EndState::REST, EndState::REST); joints]),
            (Self::Given(states), _) if states.len() == joints => Ok(states.clone()),
            (Self::Given(states), _) => Err(PipelineError::EndStateCount {
                joints,
                given: states.len(),
            }),
            (Self::Path, [first, .., last]) => {
                let duration = last.time - first.time;
                let at = |knot, end| differentiate(arm, configuration, path, knot, end, duration);
                let start = at(first, PathEnd::Start)?;
                let end = at(last, PathEnd::End)?;
                Ok(start.into_iter().zip(end).collect())
            }
            // The Cartesian stage always gives two knots or more.
            (Self::Path, _) => Ok(vec![(EndState::REST, EndState::REST); joints]),
        }
    }
}

/// The joint velocity and acceleration at `knot`'s time, by the stencils on samples at
/// steps of [`END_STATE_STEP`] × `duration` (forward at the start, backward at the end),
/// checked against the stencils at twice the step.
fn differentiate<A, P>(
    arm: &A,
    configuration: A::Configuration,
    path: &P,
    knot: &Knot<A::Joints>,
    end: PathEnd,
    duration: f64,
) -> Result<Vec<EndState>, PipelineError>
where
    A: Arm,
    A::Target: TaskTarget,
    P: CartesianPath + ?Sized,
{
    let step = exact_step(knot.time, END_STATE_STEP * duration, end, duration)?;
    let mut samples = [knot.joints; 9];
    for k in 1..samples.len() {
        let near = samples[k - 1];
        let t = knot.time + step * k as f64;
        samples[k] = knot_at(arm, configuration, path, t, Some(&near))?.joints;
        for (joint, (&from, &to)) in near.as_ref().iter().zip(samples[k].as_ref()).enumerate() {
            if (to - from).abs() > PI {
                return Err(PipelineError::EndState {
                    end,
                    joint,
                    reason: EndStateFailure::Jump { from, to, time: t },
                });
            }
        }
    }
    let joints = knot.joints.as_ref().len();
    (0..joints)
        .map(|j| {
            let stencil = |stride: usize, h: f64| {
                let (mut v, mut a) = (0.0, 0.0);
                for k in 0..5 {
                    let q = samples[k * stride].as_ref()[j];
                    v += VELOCITY[k] * q;
                    a += ACCELERATION[k] * q;
                }
                (v / (12.0 * h), a / (12.0 * h * h))
            };
            let (v, a) = stencil(1, step);
            let (v2, a2) = stencil(2, 2.0 * step);
            // In the path's time scale: velocity × T and acceleration × T² are angles.
            let q = knot.joints.as_ref()[j].abs();
            let agree = |x: f64, y: f64, scale: f64| {
                (x - y).abs() * scale <= END_STATE_AGREEMENT * (1.0 + q + x.abs() * scale)
            };
            if !(agree(v, v2, duration) && agree(a, a2, duration * duration)) {
                return Err(PipelineError::EndState {
                    end,
                    joint: j,
                    reason: EndStateFailure::NotSmooth {
                        velocity: [v, v2],
                        acceleration: [a, a2],
                    },
                });
            }
            Ok(EndState {
                velocity: v,
                acceleration: a,
            })
        })
        .collect()
}

/// Why the path's joint motion at an end could not be taken ([`EndStates::Path`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EndStateFailure {
    /// A joint turns by more than half a turn between two samples (it crosses a joint limit
    /// where no equivalent angle fits).
    Jump {
        /// The angle at the earlier sample, rad.
        from: f64,
        /// The angle at the later sample, rad.
        to: f64,
        /// The later sample's time, s.
        time: f64,
    },
    /// The stencils at h and at 2h disagree by more than [`END_STATE_AGREEMENT`]: the joint
    /// motion is not smooth there (a singularity, a corner, or an end that is not C² in
    /// joint space).
    NotSmooth {
        /// The velocity estimates at h and 2h, rad/s.
        velocity: [f64; 2],
        /// The acceleration estimates at h and 2h, rad/s².
        acceleration: [f64; 2],
    },
}

impl std::fmt::Display for EndStateFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Jump { from, to, time } => write!(
                f,
                "it jumps from {from} rad to {to} rad at {time} s (a joint limit crossed)"
            ),
            Self::NotSmooth {
                velocity,
                acceleration,
            } => write!(
                f,
                "its motion is not smooth there (velocity {:e} vs {:e} rad/s, acceleration {:e} vs {:e} rad/s^2 at steps h and 2h: a singularity or a corner?); give the end states instead",
                velocity[0], velocity[1], acceleration[0], acceleration[1]
            ),
        }
    }
}

/// A step near `nominal` (signed: forward from the start, backward from the end) that the
/// end's time `t` carries exactly, so that the sample offsets are k·step however late the
/// path starts: the nominal step rounded at t, doubled while the rounding loses it.
///
/// # Errors
/// [`PipelineError::TooShort`] when the nine samples would span more than
/// [`END_STATE_MAX_SPAN`] of the duration.
fn exact_step(t: f64, nominal: f64, end: PathEnd, duration: f64) -> Result<f64, PipelineError> {
    let signed = match end {
        PathEnd::Start => nominal,
        PathEnd::End => -nominal,
    };
    let mut step = (t + signed) - t;
    let mut doublings = 0;
    while step == 0.0 && doublings < 1100 {
        doublings += 1;
        let wider = signed * 2f64.powi(doublings);
        step = (t + wider) - t;
    }
    if !step.is_finite() || step == 0.0 || 8.0 * step.abs() > END_STATE_MAX_SPAN * duration {
        return Err(PipelineError::TooShort {
            end,
            time: t,
            duration,
        });
    }
    Ok(step)
}

#[cfg(test)]
mod tests {
    use super::{ACCELERATION, VELOCITY};

    /// The stencils are exact on 1, x, …, x⁴ (checked on integers, so exactly).
    #[test]
    fn stencils_are_exact_for_quartics() {
        for power in 0..=4 {
            let f = |k: usize| (k as f64).powi(power);
            let v: f64 = (0..5).map(|k| VELOCITY[k] * f(k)).sum::<f64>() / 12.0;
            let a: f64 = (0..5).map(|k| ACCELERATION[k] * f(k)).sum::<f64>() / 12.0;
            assert_eq!(v, if power == 1 { 1.0 } else { 0.0 }, "x^{power}");
            assert_eq!(a, if power == 2 { 2.0 } else { 0.0 }, "x^{power}");
        }
    }
}
