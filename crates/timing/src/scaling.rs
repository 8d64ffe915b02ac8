//! [`time_optimal`]: the whole time scaling, from a path and limits to a [`TimeScaling`].

use std::sync::Arc;

use knotpath_profiles::{Limits, Profile, State, Trajectory};

use crate::bound::Bound;
use crate::check::{Checked, Excess, check_times, grid_jerk};
use crate::error::{TimingError, non_negative, other_path, positive};
use crate::law::{Smoothing, TimeLaw};
use crate::options::{MAX_GRID_POINTS, SpeedLimit, TimingOptions};
use crate::path::GridPath;
use crate::reachability::{self, GridLaw};
use crate::retimed::{Retimed, path_time};
use crate::stages::{StageSamples, check_stages};

/// The most instants per stage the check may ask for.
pub const MAX_CHECK_SAMPLES: usize = 1000;

/// Smoothing rounds that widen the window before the law is stretched instead.
const WINDOW_ROUNDS: usize = 6;

/// A path's time-optimal time law, how it was found and what it gives.
///
/// [`apply`](Self::apply) turns the path into a trajectory in time; [`path_time`](Self::path_time)
/// gives the path's own time τ(t) at which that trajectory is, for comparing it with the
/// path at the same path parameter.
#[derive(Debug, Clone)]
pub struct TimeScaling {
    law: Arc<TimeLaw>,
    start: f64,
    span: f64,
    joints: usize,
    report: TimingReport,
}

/// What a time scaling found.
#[derive(Debug, Clone, PartialEq)]
pub struct TimingReport {
    /// The duration of the time law, s (smoothing included).
    pub duration: f64,
    /// The duration of the time-optimal grid law, before any smoothing, s.
    pub optimal_duration: f64,
    /// The grid s₀ … s_N.
    pub grid: Vec<f64>,
    /// Per stage [sᵢ, sᵢ₊₁], the limit that bounds its path acceleration (for a braking
    /// stage, the limit ahead that it brakes for).
    pub active: Vec<Bound>,
    /// Refinement rounds done (0: the first solution met every limit at every checked
    /// instant).
    pub rounds: usize,
    /// The largest value over limit at the checked instants of the result (`None` when
    /// nothing was checked).
    pub worst: Option<Excess>,
    /// The result's jerk.
    pub jerk: JerkReport,
}

/// The jerk of a time-scaled path, per joint.
#[derive(Debug, Clone, PartialEq)]
pub struct JerkReport {
    /// The peak |q⃛ⱼ| at the checked instants, rad/s³ (inside the stages, for the grid law).
    pub peak: Vec<f64>,
    /// The largest step of q̈ⱼ, rad/s²: the grid law's path acceleration steps at the grid
    /// points, so its jerk there is unbounded (0 for a smoothed law, whose q̈ is continuous).
    pub acceleration_steps: Vec<f64>,
    /// The smoothing that bounds the jerk, when a jerk limit was given.
    pub smoothing: Option<Smoothing>,
}

impl TimeScaling {
    /// The time law s(t), t from 0.
    #[must_use]
    pub fn law(&self) -> &TimeLaw {
        &self.law
    }

    /// What the scaling found.
    #[must_use]
    pub fn report(&self) -> &TimingReport {
        &self.report
    }

    /// The duration, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        self.report.duration
    }

    /// The start time: the path's own start τ₀, s.
    #[must_use]
    pub fn start_time(&self) -> f64 {
        self.start
    }

    /// The end time τ₀ + duration, s.
    #[must_use]
    pub fn end_time(&self) -> f64 {
        self.start + self.report.duration
    }

    /// τ(t) = τ₀ + L·s(t − τ₀): the path's own time at time `t` of the scaled motion.
    #[must_use]
    pub fn path_time(&self, t: f64) -> f64 {
        path_time(&self.law, self.start, self.span, t)
    }

    /// The path in time: each joint driven by the law ([`Retimed`]).
    ///
    /// # Errors
    /// [`TimingError::LengthMismatch`] or [`TimingError::OtherSpan`] for a path of another
    /// joint count or span than the one the scaling was found for.
    pub fn apply<P: Profile>(
        &self,
        path: Trajectory<P>,
    ) -> Result<Trajectory<Retimed<P>>, TimingError> {
        if path.len() != self.joints {
            return Err(other_path(path.len(), self.joints));
        }
        let (start, end) = (path.start_time(), path.end_time());
        if start != self.start || end - start != self.span {
            return Err(TimingError::OtherSpan {
                start,
                end,
                expected_start: self.start,
                expected_end: self.start + self.span,
            });
        }
        let joints = path
            .into_joints()
            .into_iter()
            .map(|p| Retimed::new(p, Arc::clone(&self.law), self.start, self.span))
            .collect();
        Trajectory::synchronized(joints).map_err(|_| other_path(0, self.joints))
    }
}

/// The time-optimal time law of `path` within each joint's velocity and acceleration
/// `limits` (one per joint, in joint order), by TOPP-RA.
///
/// The path is the trajectory read as a function of its parameter: s ∈ [0, 1] runs along its
/// own clock τ from its start to its end, q(s) = Q(τ₀ + s·L). The result keeps the geometry
/// and chooses s(t): the fastest law, on the grid of `options`, with |q̇ⱼ| ≤ vⱼ and
/// |q̈ⱼ| ≤ aⱼ, from the start pace to the end pace.
///
/// **What holds between grid points.** The grid law meets the limits exactly at the grid
/// points (at both ends of every stage, with interpolation). Between them the path's
/// derivatives change, so the result is then checked at `check_samples` values of s per
/// stage, and wherever a check exceeds a limit by a ratio r beyond 1 + `slack` the limits at
/// that stage's ends are divided by r^1.5 and the problem solved again, up to `max_rounds`
/// times. The result meets every limit within the slack at every checked
/// instant, or the call fails with [`TimingError::LimitsNotMet`].
///
/// # Errors
/// Bad limits or options ([`TimingError::BadLimit`], [`TimingError::LengthMismatch`],
/// [`TimingError::GridPoints`], …), a path that stands still inside its span
/// ([`TimingError::PathRests`]) or is not finite, a start or end pace the limits do not
/// allow, no feasible law, limits not met after the refinement, a jerk limit not met.
///
/// ```
/// use knotpath_profiles::{Limits, Polynomial, Trajectory};
/// use knotpath_timing::{TimingOptions, time_optimal};
/// // A straight joint-space line: the optimum is the trapezoid of the slower joint.
/// let line = Trajectory::new(vec![
///     Polynomial::from_coefficients(0.0, 1.0, &[0.0, 2.0])?, // joint 1: 0 → 2 rad
///     Polynomial::from_coefficients(0.0, 1.0, &[0.0, 1.0])?, // joint 2: 0 → 1 rad
/// ])?;
/// let limits = [Limits { velocity: 1.0, acceleration: 1.0 }; 2];
/// let options = TimingOptions { grid_points: 2001, ..TimingOptions::default() };
/// let scaling = time_optimal(&line, &limits, &options)?;
/// // Joint 1: 2 rad at 1 rad/s with 1 rad/s² ramps takes 2/1 + 1/1 = 3 s.
/// assert!((scaling.duration() - 3.0).abs() < 1e-5);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn time_optimal<P: Profile>(
    path: &Trajectory<P>,
    limits: &[Limits],
    options: &TimingOptions,
) -> Result<TimeScaling, TimingError> {
    time_optimal_with(path, limits, &[], &[], options)
}

/// [`time_optimal`] with the path's breakpoints and extra speed limits along the path (a
/// tool speed, say).
///
/// `breakpoints` are times of the path's own clock where its derivatives jump (a spline's
/// knots): they join the grid, so that every stage lies
/// inside one piece of the path. The acceleration of a path whose third derivative jumps has
/// a kink there; inside a stage, it could peak between the checked instants.
///
/// # Errors
/// As [`time_optimal`]; a speed limit that is not positive and finite, or whose rate is not
/// finite along the path.
pub fn time_optimal_with<P: Profile>(
    path: &Trajectory<P>,
    limits: &[Limits],
    breakpoints: &[f64],
    speeds: &[SpeedLimit<'_>],
    options: &TimingOptions,
) -> Result<TimeScaling, TimingError> {
    let (velocity, acceleration) = check_limits(path.len(), limits)?;
    let speed: Vec<f64> = speeds
        .iter()
        .map(|s| positive("a speed limit", s.limit))
        .collect::<Result<_, _>>()?;
    check_options(path.len(), options)?;
    let grid = GridPath::new(path, options.grid_points, breakpoints, speeds)?;
    let (start_rate, end_rate) = (options.start_rate, options.end_rate);
    let x_start = (start_rate / grid.span).powi(2);
    let x_end = (end_rate / grid.span).powi(2);
    let inverse = |v: &[f64]| v.iter().map(|l| 1.0 / l).collect::<Vec<f64>>();
    let (inverse_velocity, inverse_acceleration) = (inverse(&velocity), inverse(&acceleration));
    let checked = Checked {
        inverse_velocity: &inverse_velocity,
        inverse_acceleration: &inverse_acceleration,
        speeds,
    };
    let mut states = vec![State::default(); path.len()];
    let mut peak = vec![0.0; path.len()];
    let mut steps = vec![0.0; path.len()];
    let refined = refined(
        path,
        &grid,
        &reachability::Limits {
            velocity: &velocity,
            acceleration: &acceleration,
            speed: &speed,
            scale: &[],
        },
        &checked,
        options,
        (x_start, x_end),
        (&mut states, &mut peak),
    )?;
    let Refined {
        grid_law,
        law,
        worst,
        rounds,
    } = refined;
    let optimal_duration = law.duration();
    grid_jerk(
        &grid,
        &law,
        options.check_samples == 0,
        &mut peak,
        &mut steps,
    );
    let (law, worst, jerk) = match &options.jerk_limits {
        None => (
            law,
            worst,
            JerkReport {
                peak,
                acceleration_steps: steps,
                smoothing: None,
            },
        ),
        Some(jerk_limits) => smooth(
            path,
            &grid,
            law,
            &checked,
            jerk_limits,
            &steps,
            options,
            &mut states,
        )?,
    };
    Ok(TimeScaling {
        report: TimingReport {
            duration: law.duration(),
            optimal_duration,
            grid: grid.s.clone(),
            active: grid_law.active,
            rounds,
            worst,
            jerk,
        },
        law: Arc::new(law),
        start: grid.start,
        span: grid.span,
        joints: path.len(),
    })
}

/// A grid law that met the check, and how.
struct Refined {
    grid_law: GridLaw,
    law: TimeLaw,
    worst: Option<Excess>,
    rounds: usize,
}

/// Solves the grid problem, checks the law at its stage samples and, while a stage exceeds a
/// limit by a ratio r beyond 1 + slack, divides the limits at the ends of such stages by r^1.5
/// (the largest r of the stages at a point) and solves again. `limits.scale` is ignored: the
/// refinement keeps its own. `peak` receives the jerk at the checked instants.
#[allow(clippy::too_many_arguments)]
fn refined<P: Profile>(
    path: &Trajectory<P>,
    grid: &GridPath,
    limits: &reachability::Limits<'_>,
    checked: &Checked<'_>,
    options: &TimingOptions,
    (x_start, x_end): (f64, f64),
    (states, peak): (&mut [State], &mut [f64]),
) -> Result<Refined, TimingError> {
    let points = grid.s.len();
    let mut scale = vec![1.0; points];
    let mut factor = vec![1.0_f64; points];
    let mut ratios = Vec::with_capacity(points);
    let samples = (options.check_samples > 0)
        .then(|| StageSamples::new(grid, checked, options.check_samples));
    let limit = 1.0 + options.slack;
    for rounds in 0..=options.max_rounds {
        let solved = reachability::solve(
            grid,
            &reachability::Limits {
                scale: &scale,
                ..*limits
            },
            options.discretization,
            x_start,
            x_end,
        )
        .and_then(|grid_law| Ok((law_of(grid, &grid_law)?, grid_law)));
        let (law, grid_law) = match solved {
            Ok(solved) => solved,
            // A path that is not finite inside a stage is the first fault (the check of the
            // first round finds it otherwise).
            Err(e) => {
                let inside = samples.as_ref().filter(|_| rounds == 0);
                return Err(inside.and_then(|s| s.non_finite(path, grid)).unwrap_or(e));
            }
        };
        let Some(samples) = &samples else {
            return Ok(Refined {
                grid_law,
                law,
                worst: None,
                rounds,
            });
        };
        let worst = check_stages(
            path,
            grid,
            &law,
            checked,
            samples,
            states,
            peak,
            &mut ratios,
        )?;
        if !ratios.iter().any(|&r| r > limit) {
            return Ok(Refined {
                grid_law,
                law,
                worst,
                rounds,
            });
        }
        if rounds == options.max_rounds {
            let w = worst.unwrap_or(Excess {
                ratio: f64::NAN,
                bound: Bound::EndSpeed,
                time: 0.0,
                s: 0.0,
            });
            return Err(TimingError::LimitsNotMet {
                bound: w.bound,
                ratio: w.ratio,
                time: w.time,
                s: w.s,
                rounds,
            });
        }
        factor.fill(1.0);
        for (i, &ratio) in ratios.iter().enumerate() {
            if ratio > limit {
                factor[i] = factor[i].max(ratio);
                factor[i + 1] = factor[i + 1].max(ratio);
            }
        }
        let last = points - 1;
        for (k, (kappa, &r)) in scale.iter_mut().zip(&factor).enumerate() {
            // An end whose speed is given keeps its limits: tightened, it could not have
            // that speed. Past the excess: a tightened grid point passes about a third of
            // its tightening on to the stage's inside, so the exact ratio takes several
            // rounds; r^1.5 takes one or two for about 10⁻³ of the duration
            // (docs/timing.md).
            let given = (k == 0 && x_start > 0.0) || (k == last && x_end > 0.0);
            if r > 1.0 && !given {
                *kappa /= r.powf(1.5);
            }
        }
    }
    // The loop returns at its last round at the latest.
    Err(TimingError::LimitsNotMet {
        bound: Bound::EndSpeed,
        ratio: f64::NAN,
        time: 0.0,
        s: 0.0,
        rounds: options.max_rounds,
    })
}

/// The time law of a grid solution.
fn law_of(grid: &GridPath, solution: &GridLaw) -> Result<TimeLaw, TimingError> {
    let law = TimeLaw::from_grid(&grid.s, &solution.x, &solution.u);
    let t = law.grid_times();
    if let Some(i) = t
        .windows(2)
        .position(|w| !(w[1] > w[0] && w[1].is_finite()))
    {
        return Err(TimingError::Infeasible {
            s: grid.s[i],
            time: grid.time_at(grid.s[i]),
            bound: solution.active[i],
        });
    }
    Ok(law)
}

/// The law smoothed and stretched until every joint's jerk is within its limit and the
/// velocity and acceleration limits still hold at the checked instants.
#[allow(clippy::too_many_arguments)]
fn smooth<P: Profile>(
    path: &Trajectory<P>,
    grid: &GridPath,
    law: TimeLaw,
    checked: &Checked<'_>,
    jerk_limits: &[f64],
    steps: &[f64],
    options: &TimingOptions,
    states: &mut [State],
) -> Result<(TimeLaw, Option<Excess>, JerkReport), TimingError> {
    // The smoothed law is checked in time, four times as densely as the stages are in s:
    // its jerk steps wherever s̈ steps a half window away, anywhere between grid times.
    let count = 4 * options.check_samples.max(2) * (grid.s.len() - 1) + 1;
    let mut jerk = vec![0.0; grid.joints];
    // A step Δq̈ spread over w gives a jerk of about Δq̈/w.
    let mut window = steps
        .iter()
        .zip(jerk_limits)
        .map(|(step, limit)| step / limit)
        .fold(0.0, f64::max)
        .max(law.grid_duration() * 1e-6);
    let slack = 1.0 + options.slack;
    let mut round = 0;
    loop {
        let smoothed = law.smoothed(window, 1.0);
        let worst = check_times(path, grid, &smoothed, checked, count, states, &mut jerk)?;
        // Stretching by k divides velocities by k, accelerations by k², jerks by k³.
        let stretch = 1.0_f64
            .max(worst.speed.ratio * (1.0 + 1e-12))
            .max((worst.acceleration.ratio * (1.0 + 1e-12)).sqrt());
        let ratio = jerk
            .iter()
            .zip(jerk_limits)
            .map(|(j, limit)| j / (stretch.powi(3) * limit))
            .fold(0.0, f64::max);
        let stretch = if ratio <= slack {
            stretch
        } else if round < WINDOW_ROUNDS {
            window *= ratio;
            round += 1;
            continue;
        } else {
            // The window alone did not do it: stretch until the jerk is within the limit.
            stretch * (ratio * (1.0 + 1e-12)).cbrt()
        };
        let final_law = law.smoothed(window, stretch);
        let worst = check_times(path, grid, &final_law, checked, count, states, &mut jerk)?;
        if let Some((joint, (&j, &limit))) = jerk
            .iter()
            .zip(jerk_limits)
            .enumerate()
            .find(|(_, (j, limit))| **j > **limit * slack)
        {
            return Err(TimingError::JerkNotMet {
                joint,
                jerk: j,
                limit,
                window,
            });
        }
        let overall = worst.overall();
        if overall.ratio > slack {
            return Err(TimingError::LimitsNotMet {
                bound: overall.bound,
                ratio: overall.ratio,
                time: overall.time,
                s: overall.s,
                rounds: round,
            });
        }
        return Ok((
            final_law,
            Some(overall),
            JerkReport {
                peak: jerk,
                acceleration_steps: vec![0.0; grid.joints],
                smoothing: Some(Smoothing { window, stretch }),
            },
        ));
    }
}

/// The velocity and acceleration limits, checked.
fn check_limits(joints: usize, limits: &[Limits]) -> Result<(Vec<f64>, Vec<f64>), TimingError> {
    if limits.len() != joints {
        return Err(TimingError::LengthMismatch {
            what: "joint limits",
            given: limits.len(),
            joints,
        });
    }
    let check = |joint, what, value: f64| {
        if value.is_finite() && value > 0.0 {
            Ok(value)
        } else {
            Err(TimingError::BadLimit { joint, what, value })
        }
    };
    let mut velocity = Vec::with_capacity(joints);
    let mut acceleration = Vec::with_capacity(joints);
    for (joint, l) in limits.iter().enumerate() {
        velocity.push(check(joint, "velocity", l.velocity)?);
        acceleration.push(check(joint, "acceleration", l.acceleration)?);
    }
    Ok((velocity, acceleration))
}

/// The options, checked.
fn check_options(joints: usize, options: &TimingOptions) -> Result<(), TimingError> {
    if !(2..=MAX_GRID_POINTS).contains(&options.grid_points) {
        return Err(TimingError::GridPoints {
            points: options.grid_points,
            min: 2,
            max: MAX_GRID_POINTS,
        });
    }
    non_negative("the start rate", options.start_rate)?;
    non_negative("the end rate", options.end_rate)?;
    non_negative("the slack", options.slack)?;
    if options.check_samples > MAX_CHECK_SAMPLES {
        return Err(TimingError::CheckSamples {
            samples: options.check_samples,
            max: MAX_CHECK_SAMPLES,
        });
    }
    if let Some(jerk) = &options.jerk_limits {
        if jerk.len() != joints {
            return Err(TimingError::LengthMismatch {
                what: "jerk limits",
                given: jerk.len(),
                joints,
            });
        }
        for (joint, &value) in jerk.iter().enumerate() {
            if !(value.is_finite() && value > 0.0) {
                return Err(TimingError::BadLimit {
                    joint,
                    what: "jerk",
                    value,
                });
            }
        }
        if options.start_rate != 0.0 || options.end_rate != 0.0 {
            return Err(TimingError::SmoothingNeedsRest {
                start: options.start_rate,
                end: options.end_rate,
            });
        }
    }
    Ok(())
}
