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
    pub velocity: &'a [f64],
    pub acceleration: &'a [f64],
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
/// parameter `s` moving with (ṡ, s̈); the worst kept in `worst`.
#[allow(clippy::too_many_arguments)]
fn rates_at<P: Profile>(
    path: &Trajectory<P>,
    grid: &GridPath,
    limits: &Checked<'_>,
    [s, sd, sdd]: [f64; 3],
    time: f64,
    states: &mut [State],
    worst: &mut Worst,
) -> Result<(), TimingError> {
    grid.derivatives(path, s, states)?;
    for (joint, ((q, &v), &a)) in states
        .iter()
        .zip(limits.velocity)
        .zip(limits.acceleration)
        .enumerate()
    {
        let velocity = q.velocity * sd;
        let acceleration = q.acceleration * sd * sd + q.velocity * sdd;
        worst
            .speed
            .keep(velocity.abs() / v, Bound::Velocity { joint }, time, s);
        worst.acceleration.keep(
            acceleration.abs() / a,
            Bound::Acceleration { joint },
            time,
            s,
        );
    }
    if !limits.speeds.is_empty() {
        let tau = grid.time_at(s);
        for (index, limit) in limits.speeds.iter().enumerate() {
            let speed = (limit.rate)(tau).abs() * grid.span * sd;
            worst
                .speed
                .keep(speed / limit.limit, Bound::Speed { index }, time, s);
        }
    }
    Ok(())
}

/// The worst excess on each stage of the grid law, at `samples` instants per stage (both
/// ends, with the stage's own acceleration).
pub(crate) fn check_stages<P: Profile>(
    path: &Trajectory<P>,
    grid: &GridPath,
    law: &TimeLaw,
    limits: &Checked<'_>,
    samples: usize,
    states: &mut [State],
) -> Result<Vec<Worst>, TimingError> {
    let samples = samples.max(2);
    let stages = grid.s.len() - 1;
    let mut out = Vec::with_capacity(stages);
    let mut t0 = 0.0;
    for i in 0..stages {
        let dt = law.stage_duration(i);
        let mut worst = Worst::NONE;
        for k in 0..samples {
            let h = dt * k as f64 / (samples - 1) as f64;
            rates_at(
                path,
                grid,
                limits,
                law.on_stage(i, h),
                t0 + h,
                states,
                &mut worst,
            )?;
        }
        out.push(worst);
        t0 += dt;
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
    jerk.fill(0.0);
    for k in 0..count {
        let t = duration * k as f64 / (count - 1) as f64;
        let [s, sd, sdd, sddd] = law.state(t);
        rates_at(path, grid, limits, [s, sd, sdd], t, states, &mut worst)?;
        for (peak, q) in jerk.iter_mut().zip(states.iter()) {
            let j = q.jerk * sd * sd * sd + 3.0 * q.acceleration * sd * sdd + q.velocity * sddd;
            *peak = peak.max(j.abs());
        }
    }
    Ok(worst)
}

/// The jerk of the grid law: per joint the peak |q⃛| inside the stages (at `samples` per
/// stage) and the largest step of q̈ at a grid point, |q′ⱼ(sᵢ)|·|uᵢ − uᵢ₋₁|.
pub(crate) fn grid_jerk<P: Profile>(
    path: &Trajectory<P>,
    grid: &GridPath,
    law: &TimeLaw,
    samples: usize,
    states: &mut [State],
) -> Result<(Vec<f64>, Vec<f64>), TimingError> {
    let samples = samples.max(2);
    let joints = grid.joints;
    let mut inside = vec![0.0_f64; joints];
    let mut steps = vec![0.0_f64; joints];
    let u = law.stage_accelerations();
    for i in 0..u.len() {
        let dt = law.stage_duration(i);
        for k in 0..samples {
            let h = dt * k as f64 / (samples - 1) as f64;
            let [s, sd, sdd] = law.on_stage(i, h);
            grid.derivatives(path, s, states)?;
            for (peak, q) in inside.iter_mut().zip(states.iter()) {
                let j = q.jerk * sd * sd * sd + 3.0 * q.acceleration * sd * sdd;
                *peak = peak.max(j.abs());
            }
        }
        if i > 0 {
            let jump = (u[i] - u[i - 1]).abs();
            for (step, &d1) in steps.iter_mut().zip(grid.d1(i)) {
                *step = step.max(d1.abs() * jump);
            }
        }
    }
    Ok((inside, steps))
}
