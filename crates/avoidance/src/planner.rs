//! The public planner: the paper's algorithm (section 8, steps 1 to 12) with its two modes,
//! made to deliver a trajectory that is certified clear.
//!
//! 1. Start and goal in joint space (inverse kinematics, or given).
//! 2. The straight joint path (the paper's cubic from rest to rest over the duration),
//!    sampled at `samples` + 1 instants; the mode (see [`ModeChoice::Auto`]).
//! 3. to 11. At each sample whose arm cuts the sphere grown by the margin, the paper's tests
//!    (θ1 in range, L ≥ r or K > a per link) and its adjustment. Mode 1 (around) turns θ1
//!    out to the least offset that clears every link; mode 0 (over) turns link 2
//!    counter-clockwise to the upper edge of its colliding directions (θ2min), then link 3
//!    likewise (θ3min), falling back on a held lift where that jumps.
//! 12. The samples, adjusted, are the via points; the via-point cubics of
//!     `knotpath-splines` join them with common times.
//!
//! Beyond the paper, the trajectory is checked densely with a certified bound between
//! samples ([`verify`]). Where it comes closer than half the margin, the via intervals are
//! halved with new adjusted samples and the fit repeated, up to `max_refinements` rounds. A
//! plan is returned only if its certified clearance is non-negative; otherwise the mode's
//! [`Failure`](crate::Failure) says why.

use knotpath_kinematics::{Arm, Sir1, Sir1Configuration};
use knotpath_splines::ViaPointTrajectory;
use nalgebra::Point3;

use crate::clearance::{Verification, pose_clearance, verify};
use crate::error::{AvoidanceError, End, positive};
use crate::mode::{Mode, ModeChoice};
use crate::obstacle::Obstacle;
use crate::search::{Found, Problem};

/// The default margin, as a fraction of R: via points keep 5 % of the radius clear.
pub const DEFAULT_MARGIN_RATIO: f64 = 0.05;

/// The fewest intervals the straight path is sampled in.
pub const MIN_SAMPLES: usize = 2;

/// The most via points a plan may grow to by refinement (and the most intervals the straight
/// path may be sampled in).
pub const MAX_VIA_POINTS: usize = 1 << 14;

/// The shortest duration accepted (s): below it the cubics' coefficients (∝ 1/T³) lose
/// their range.
pub const MIN_DURATION: f64 = 1e-6;

/// The longest duration accepted (s).
pub const MAX_DURATION: f64 = 1e6;

/// How to plan.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(default, deny_unknown_fields)
)]
pub struct Settings {
    /// The mode.
    pub mode: ModeChoice,
    /// Duration of the motion (s), within [`MIN_DURATION`], [`MAX_DURATION`]. The paper gives
    /// none; 1 s by default.
    pub duration: f64,
    /// Intervals the straight path is sampled in (its samples become the via points).
    pub samples: usize,
    /// Clearance the adjusted via points keep from the sphere (m); `None` for
    /// [`DEFAULT_MARGIN_RATIO`] · R.
    pub margin: Option<f64>,
    /// Uniform samples of the dense check (at least [`MIN_VERIFY_SAMPLES`](crate::MIN_VERIFY_SAMPLES)).
    pub verify_samples: usize,
    /// Rounds of halving via intervals that come too close.
    pub max_refinements: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            mode: ModeChoice::Auto,
            duration: 1.0,
            samples: 32,
            margin: None,
            verify_samples: 2000,
            max_refinements: 8,
        }
    }
}

/// What the planner did to a via point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Adjustment {
    /// Kept the straight path's sample (it clears the grown sphere).
    Kept,
    /// Mode 1: θ1 turned out of the sphere's way.
    Around,
    /// Mode 0: θ2 and/or θ3 turned over the sphere.
    Over {
        /// θ2 was changed (link 2 hit).
        theta2: bool,
        /// θ3 was changed (link 3 hit).
        theta3: bool,
    },
}

/// One via point of a plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViaPoint {
    /// Its time (s).
    pub time: f64,
    /// The joints the trajectory passes through (rad).
    pub joints: [f64; 3],
    /// The straight path's joints at that time (rad).
    pub straight: [f64; 3],
    /// What was changed.
    pub adjustment: Adjustment,
}

/// A motion planned around the obstacle: its via points, the trajectory through them and its
/// certified check, beside the straight path it replaces.
#[derive(Debug, Clone, PartialEq)]
pub struct AvoidancePlan {
    /// The mode that produced it; `None` if the straight path was already clear.
    pub mode: Option<Mode>,
    /// Mode 0 only: the paper's per-sample lift jumped from one side of the sphere to the
    /// other between via points, so one raised pose was held over each stretch where the
    /// arm's plane cuts the sphere, ramped in and out where it misses it.
    pub held: bool,
    /// The via points, in time order.
    pub via_points: Vec<ViaPoint>,
    /// The via-point cubics through them, all joints with common times.
    pub trajectory: ViaPointTrajectory,
    /// The straight joint path: the path without the obstacle.
    pub straight_path: ViaPointTrajectory,
    /// The dense check of the straight path.
    pub straight: Verification,
    /// The dense check of the planned trajectory: certified clear.
    pub verification: Verification,
    /// Rounds of refinement used.
    pub refinements: usize,
    /// The margin used (m).
    pub margin: f64,
    /// The configurations of start and goal, when planned from points.
    pub configurations: Option<[Sir1Configuration; 2]>,
}

/// The straight joint path: each joint on the paper's cubic from rest to rest
/// (section 5 with zero end velocities) over [0, `duration`].
///
/// # Errors
/// Non-finite joints or a duration that is not positive.
pub fn straight_path(
    start: &[f64; 3],
    goal: &[f64; 3],
    duration: f64,
) -> Result<ViaPointTrajectory, AvoidanceError> {
    let duration = positive("duration", duration)?;
    Ok(ViaPointTrajectory::with_velocities(
        &[0.0, duration],
        &[start, goal],
        &[[0.0; 3]; 2],
    )?)
}

/// Plans from joint angles `start` to `goal` around `obstacle`.
///
/// # Errors
/// Bad settings or joints; [`AvoidanceError::SphereAroundAxis`] when D ≤ R;
/// [`AvoidanceError::Blocked`] when the arm at the start or goal cuts the sphere;
/// [`AvoidanceError::CannotPass`] or [`AvoidanceError::NoPath`] when no mode finds a path
/// with a non-negative certified clearance. (If no mode keeps the margin but the straight
/// path is itself certified clear, that path is the plan, with `mode: None`.)
pub fn plan(
    arm: &Sir1,
    obstacle: &Obstacle,
    start: [f64; 3],
    goal: [f64; 3],
    settings: &Settings,
) -> Result<AvoidancePlan, AvoidanceError> {
    let problem = Problem::new(arm, obstacle, start, goal, settings)?;
    let straight = verify(arm, obstacle, &problem.straight, settings.verify_samples)?;
    if !problem.any_sample_collides() && straight.is_clear() {
        return Ok(unadjusted(&problem, straight));
    }
    let first = match settings.mode {
        ModeChoice::Only(mode) => mode,
        ModeChoice::Auto => problem.decide(),
    };
    let error = match problem.attempt(first) {
        Ok(found) => return Ok(assemble(first, found, &problem, straight)),
        Err(failure) => match settings.mode {
            ModeChoice::Only(mode) => AvoidanceError::CannotPass { mode, failure },
            ModeChoice::Auto => {
                let second = match first {
                    Mode::Around => Mode::Over,
                    Mode::Over => Mode::Around,
                };
                match problem.attempt(second) {
                    Ok(found) => return Ok(assemble(second, found, &problem, straight)),
                    Err(other) => {
                        let (around, over) = match first {
                            Mode::Around => (failure, other),
                            Mode::Over => (other, failure),
                        };
                        AvoidanceError::NoPath { around, over }
                    }
                }
            }
        },
    };
    // No mode keeps the margin, but the straight path itself may be certified clear.
    if straight.is_clear() {
        return Ok(unadjusted(&problem, straight));
    }
    Err(error)
}

/// The straight path as the plan.
fn unadjusted(problem: &Problem<'_>, straight: Verification) -> AvoidancePlan {
    let via_points = [0.0, problem.duration()]
        .map(|time| {
            let joints = problem.straight_at(time);
            ViaPoint {
                time,
                joints,
                straight: joints,
                adjustment: Adjustment::Kept,
            }
        })
        .to_vec();
    AvoidancePlan {
        mode: None,
        held: false,
        via_points,
        trajectory: problem.straight.clone(),
        straight_path: problem.straight.clone(),
        verification: straight.clone(),
        straight,
        refinements: 0,
        margin: problem.margin,
        configurations: None,
    }
}

/// A plan from a successful attempt.
fn assemble(
    mode: Mode,
    found: Found,
    problem: &Problem<'_>,
    straight: Verification,
) -> AvoidancePlan {
    AvoidancePlan {
        mode: Some(mode),
        held: found.held,
        via_points: found.via_points,
        trajectory: found.trajectory,
        straight_path: problem.straight.clone(),
        straight,
        verification: found.verification,
        refinements: found.refinements,
        margin: problem.margin,
        configurations: None,
    }
}

/// Plans from the point `p0` to `pf`: for each end, the configurations whose arm clears the
/// sphere; the pairs are tried nearest first (least largest joint change; the same
/// configuration at both ends first among equals) until one plans.
///
/// # Errors
/// [`AvoidanceError::Kinematics`] if an end is unreachable, [`AvoidanceError::Blocked`] if
/// every configuration of an end cuts the sphere, and the first pair's error of [`plan`] if
/// no pair plans.
pub fn plan_points(
    arm: &Sir1,
    obstacle: &Obstacle,
    p0: &Point3<f64>,
    pf: &Point3<f64>,
    settings: &Settings,
) -> Result<AvoidancePlan, AvoidanceError> {
    let starts = clear_solutions(arm, obstacle, p0, End::Start)?;
    let goals = clear_solutions(arm, obstacle, pf, End::Goal)?;
    let mut pairs: Vec<_> = starts
        .iter()
        .flat_map(|s| goals.iter().map(move |g| (*s, *g)))
        .collect();
    let key = |((qs, cs), (qg, cg)): &(Solved, Solved)| {
        let change = qs
            .iter()
            .zip(qg)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        (change, cs != cg)
    };
    pairs.sort_by(|a, b| {
        let (ka, kb) = (key(a), key(b));
        ka.0.total_cmp(&kb.0).then(ka.1.cmp(&kb.1))
    });
    let mut first_error = None;
    for ((qs, cs), (qg, cg)) in pairs {
        match plan(arm, obstacle, qs, qg, settings) {
            Ok(mut found) => {
                found.configurations = Some([cs, cg]);
                return Ok(found);
            }
            Err(error) => {
                first_error.get_or_insert(error);
            }
        }
    }
    Err(first_error.unwrap_or(AvoidanceError::TooFew {
        name: "clear configuration pairs",
        needed: 1,
        given: 0,
    }))
}

/// An end's joints and their configuration.
type Solved = ([f64; 3], Sir1Configuration);

/// The inverse kinematics of `p` in every configuration within the limits whose arm clears
/// the sphere, in the order of [`Sir1Configuration::ALL`].
fn clear_solutions(
    arm: &Sir1,
    obstacle: &Obstacle,
    p: &Point3<f64>,
    end: End,
) -> Result<Vec<Solved>, AvoidanceError> {
    let all = arm.inverse_all(p);
    let reachable: Vec<_> = all
        .detailed()
        .filter(|s| s.within_limits)
        .map(|s| (s.joints, s.configuration))
        .collect();
    if reachable.is_empty() {
        // No solution within the limits, so the default configuration's call fails and says
        // why (unreachable, singular, out of limits); the fallback is never taken.
        let source = arm
            .inverse(p, Sir1Configuration::default())
            .err()
            .unwrap_or(knotpath_kinematics::KinematicsError::NonFinite {
                name: "target",
                value: f64::NAN,
            });
        return Err(AvoidanceError::Kinematics { end, source });
    }
    let mut deepest = (1, f64::INFINITY);
    let mut clear = Vec::with_capacity(reachable.len());
    for (q, configuration) in reachable {
        let (link, value) = pose_clearance(arm, obstacle, &q).worst_sphere();
        if value.is_nan() {
            return Err(AvoidanceError::NonFinite {
                name: "clearance of an end's pose",
                value,
            });
        }
        if value >= 0.0 {
            clear.push((q, configuration));
        } else if value < deepest.1 {
            deepest = (link, value);
        }
    }
    if clear.is_empty() {
        return Err(AvoidanceError::Blocked {
            end,
            link: deepest.0,
            clearance: deepest.1,
        });
    }
    Ok(clear)
}
