//! The dense check of a time law against the limits, and the jerk it gives.

use knotpath_profiles::{Profile, State, Trajectory};

use crate::bound::Bound;
use crate::error::TimingError;
use crate::law::TimeLaw;
use crate::options::SpeedLimit;
use crate::path::GridPath;

/// The limits a law is checked against (unscaled).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Checked<'a> {
    /// 1 / each joint's velocity limit.
    pub inverse_velocity: &'a [f64],
    /// 1 / each joint's acceleration limit.
    pub inverse_acceleration: &'a [f64],
    pub speeds: &'a [SpeedLimit<'a>],
}

/// The largest value over limit found, and where.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Excess {
    /// Peak over limit (1 is at the limit).
    pub ratio: f64,
    /// The limit.
    pub bound: Bound,
    /// The time, s from the start of the law.
    pub time: f64,
    /// The path parameter.
    pub s: f64,
}

impl Excess {
    const NONE: Self = Self {
        ratio: 0.0,
        bound: Bound::EndSpeed,
        time: 0.0,
        s: 0.0,
    };

    #[inline]
    fn keep(&mut self, ratio: f64, bound: Bound, time: f64, s: f64) {
        if ratio > self.ratio || ratio.is_nan() {
            *self = Self {
                ratio,
                bound,
                time,
                s,
            };
        }
    }
}

/// The worst speed-type (velocity, speed limit) and acceleration excesses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Worst {
    pub speed: Excess,
    pub acceleration: Excess,
}

impl Worst {
    pub const NONE: Self = Self {
        speed: Excess::NONE,
        acceleration: Excess::NONE,
    };

    /// The larger of the two.
    pub fn overall(&self) -> Excess {
        if self.acceleration.ratio > self.speed.ratio {
            self.acceleration
        } else {
            self.speed
        }
    }
}

/// Every joint's velocity and acceleration over its limit (and each speed limit's) at path
/// parameter `s` moving with (ṡ, s̈), from the path's derivatives there (`states`, with
/// respect to s) and the speed limits' |dp/ds| (`rates`); the worst kept in `worst`.
fn rates_from(
    states: &[State],
    rates: &[f64],
    limits: &Checked<'_>,
    [s, sd, sdd]: [f64; 3],
    time: f64,
    worst: &mut Worst,
) {
    let x = sd * sd;
    for (joint, ((q, &iv), &ia)) in states
        .iter()
        .zip(limits.inverse_velocity)
        .zip(limits.inverse_acceleration)
        .enumerate()
    {
        let velocity = (q.velocity * sd).abs() * iv;
        let acceleration = (q.acceleration * x + q.velocity * sdd).abs() * ia;
        worst
            .speed
            .keep(velocity, Bound::Velocity { joint }, time, s);
        worst
            .acceleration
            .keep(acceleration, Bound::Acceleration { joint }, time, s);
    }
    for (index, (limit, rate)) in limits.speeds.iter().zip(rates).enumerate() {
        worst
            .speed
            .keep(rate * sd / limit.limit, Bound::Speed { index }, time, s);
    }
}

/// [`rates_from`] with the path evaluated at `s`.
#[allow(clippy::too_many_arguments)]
fn rates_at<P: Profile>(
    path: &Trajectory<P>,
    grid: &GridPath,
    limits: &Checked<'_>,
    motion: [f64; 3],
    time: f64,
    states: &mut [State],
    rates: &mut Vec<f64>,
    worst: &mut Worst,
) -> Result<(), TimingError> {
    grid.derivatives(path, motion[0], states)?;
    speed_rates(grid, limits, motion[0], rates);
    rates_from(states, rates, limits, motion, time, worst);
    Ok(())
}

/// Each speed limit's |dp/ds| at `s`, into `rates`.
fn speed_rates(grid: &GridPath, limits: &Checked<'_>, s: f64, rates: &mut Vec<f64>) {
    rates.clear();
    if !limits.speeds.is_empty() {
        let tau = grid.time_at(s);
        rates.extend(
            limits
                .speeds
                .iter()
                .map(|l| (l.rate)(tau).abs() * grid.span),
        );
    }
}

/// The most path derivatives [`StageSamples`] keeps (joints × instants, 32 MB of them);
/// beyond, it evaluates the path at every check.
const MAX_CACHED: usize = 1 << 20;

/// The instants at which every stage is checked: `per_stage` evenly spaced values of s on
/// each stage, both ends included, with the path's derivatives there, evaluated once for all
/// the refinement rounds (the check happens at fixed s, so only the law changes).
pub(crate) struct StageSamples {
    per_stage: usize,
    s: Vec<f64>,
    /// The path's derivatives at each instant, `joints` per instant, when cached.
    states: Option<Vec<State>>,
    /// Each speed limit's |dp/ds| at each instant, when cached.
    rates: Vec<f64>,
}

impl StageSamples {
    /// `per_stage` (at least 2) instants per stage of `grid`.
    pub fn new<P: Profile>(
        path: &Trajectory<P>,
        grid: &GridPath,
        limits: &Checked<'_>,
        per_stage: usize,
    ) -> Result<Self, TimingError> {
        let per_stage = per_stage.max(2);
        let stages = grid.s.len() - 1;
        let mut s = Vec::with_capacity(stages * per_stage);
        for w in grid.s.windows(2) {
            for k in 0..per_stage {
                s.push(if k + 1 == per_stage {
                    w[1]
                } else {
                    w[0] + (w[1] - w[0]) * k as f64 / (per_stage - 1) as f64
                });
            }
        }
        let joints = grid.joints;
        let (states, rates) = if s.len() * (joints + limits.speeds.len()) <= MAX_CACHED {
            let mut states = vec![State::default(); s.len() * joints];
            let mut rates = Vec::with_capacity(s.len() * limits.speeds.len());
            let mut buffer = Vec::new();
            for (at, (slot, &si)) in states.chunks_mut(joints).zip(&s).enumerate() {
                // A stage's ends are grid points, whose derivatives the grid holds.
                let (stage, k) = (at / per_stage, at % per_stage);
                let end = match k {
                    0 => Some(stage),
                    _ if k + 1 == per_stage => Some(stage + 1),
                    _ => None,
                };
                match end {
                    Some(i) => {
                        for (j, q) in slot.iter_mut().enumerate() {
                            *q = State {
                                position: 0.0,
                                velocity: grid.d1(i)[j],
                                acceleration: grid.d2(i)[j],
                                jerk: grid.d3(i)[j],
                            };
                        }
                        rates.extend_from_slice(grid.speed_rates(i));
                    }
                    None => {
                        grid.derivatives(path, si, slot)?;
                        speed_rates(grid, limits, si, &mut buffer);
                        rates.extend_from_slice(&buffer);
                    }
                }
            }
            (Some(states), rates)
        } else {
            (None, Vec::new())
        };
        Ok(Self {
            per_stage,
            s,
            states,
            rates,
        })
    }
}

/// The worst excess on each stage of the grid law at its [`StageSamples`] (both ends with
/// the stage's own acceleration: on stage i, x(s) = xᵢ + 2uᵢ(s − sᵢ) exactly), and each
/// joint's peak |jerk| inside the stages there (into `jerk`).
#[allow(clippy::too_many_arguments)]
pub(crate) fn check_stages<P: Profile>(
    path: &Trajectory<P>,
    grid: &GridPath,
    law: &TimeLaw,
    limits: &Checked<'_>,
    samples: &StageSamples,
    states: &mut [State],
    jerk: &mut [f64],
) -> Result<Vec<Worst>, TimingError> {
    jerk.fill(0.0);
    let stages = grid.s.len() - 1;
    let (t, sd, u) = (
        law.grid_times(),
        law.grid_speeds(),
        law.stage_accelerations(),
    );
    let joints = grid.joints;
    let speeds = limits.speeds.len();
    let mut out = Vec::with_capacity(stages);
    let mut rates = Vec::with_capacity(speeds);
    for i in 0..stages {
        let mut worst = Worst::NONE;
        let x0 = sd[i] * sd[i];
        for k in 0..samples.per_stage {
            let at = i * samples.per_stage + k;
            let s = samples.s[at];
            let speed = (x0 + 2.0 * u[i] * (s - grid.s[i])).max(0.0).sqrt();
            let mean = sd[i] + speed;
            let time = t[i]
                + if mean > 0.0 {
                    2.0 * (s - grid.s[i]) / mean
                } else {
                    0.0
                };
            let motion = [s, speed, u[i]];
            let here: &[State] = match &samples.states {
                Some(cached) => {
                    let here = &cached[at * joints..(at + 1) * joints];
                    rates_from(
                        here,
                        &samples.rates[at * speeds..(at + 1) * speeds],
                        limits,
                        motion,
                        time,
                        &mut worst,
                    );
                    here
                }
                None => {
                    rates_at(
                        path, grid, limits, motion, time, states, &mut rates, &mut worst,
                    )?;
                    states
                }
            };
            for (peak, q) in jerk.iter_mut().zip(here) {
                let j = q.jerk * speed * speed * speed + 3.0 * q.acceleration * speed * u[i];
                *peak = peak.max(j.abs());
            }
        }
        out.push(worst);
    }
    Ok(out)
}

/// The worst excess and each joint's peak |jerk| of `law` at `count` evenly spaced instants.
pub(crate) fn check_times<P: Profile>(
    path: &Trajectory<P>,
    grid: &GridPath,
    law: &TimeLaw,
    limits: &Checked<'_>,
    count: usize,
    states: &mut [State],
    jerk: &mut [f64],
) -> Result<Worst, TimingError> {
    let count = count.max(2);
    let duration = law.duration();
    let mut worst = Worst::NONE;
    let mut rates = Vec::with_capacity(limits.speeds.len());
    jerk.fill(0.0);
    for k in 0..count {
        let t = duration * k as f64 / (count - 1) as f64;
        let [s, sd, sdd, sddd] = law.state(t);
        rates_at(
            path,
            grid,
            limits,
            [s, sd, sdd],
            t,
            states,
            &mut rates,
            &mut worst,
        )?;
        for (peak, q) in jerk.iter_mut().zip(states.iter()) {
            let j = q.jerk * sd * sd * sd + 3.0 * q.acceleration * sd * sdd + q.velocity * sddd;
            *peak = peak.max(j.abs());
        }
    }
    Ok(worst)
}

/// The largest step of each joint's q̈ at a grid point, |q′ⱼ(sᵢ)|·|uᵢ − uᵢ₋₁|, into
/// `steps`; and with `at_grid`, the peak |q⃛| at the ends of every stage from the grid's own
/// derivatives, into `inside` (for a law that was not checked between grid points).
pub(crate) fn grid_jerk(
    grid: &GridPath,
    law: &TimeLaw,
    at_grid: bool,
    inside: &mut [f64],
    steps: &mut [f64],
) {
    let u = law.stage_accelerations();
    let sd = law.grid_speeds();
    steps.fill(0.0);
    if at_grid {
        inside.fill(0.0);
    }
    for i in 0..u.len() {
        if at_grid {
            for k in [i, i + 1] {
                for (peak, (&d2, &d3)) in inside.iter_mut().zip(grid.d2(k).iter().zip(grid.d3(k))) {
                    let v = sd[k];
                    let j = d3 * v * v * v + 3.0 * d2 * v * u[i];
                    *peak = peak.max(j.abs());
                }
            }
        }
        if i > 0 {
            let jump = (u[i] - u[i - 1]).abs();
            for (step, &d1) in steps.iter_mut().zip(grid.d1(i)) {
                *step = step.max(d1.abs() * jump);
            }
        }
    }
}
