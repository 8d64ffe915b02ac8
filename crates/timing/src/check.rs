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
    pub(crate) const NONE: Self = Self {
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
pub(crate) fn rates_from(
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
pub(crate) fn rates_at<P: Profile>(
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
pub(crate) fn speed_rates(grid: &GridPath, limits: &Checked<'_>, s: f64, rates: &mut Vec<f64>) {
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
                for (peak, (d2, d3)) in inside.iter_mut().zip(grid.d2(k).zip(grid.d3(k))) {
                    let v = sd[k];
                    let j = d3 * v * v * v + 3.0 * d2 * v * u[i];
                    *peak = peak.max(j.abs());
                }
            }
        }
        if i > 0 {
            let jump = (u[i] - u[i - 1]).abs();
            for (step, d1) in steps.iter_mut().zip(grid.d1(i)) {
                *step = step.max(d1.abs() * jump);
            }
        }
    }
}
