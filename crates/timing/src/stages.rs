//! The check of a grid law at fixed instants of every stage, for the refinement: the path's
//! derivatives there are sampled once ([`StageSamples`]), and each round finds every
//! stage's worst ratio over limit from them ([`check_stages`]).
//!
//! A stage's ratio is a largest value, the same whatever the order it is found in, so a round
//! computes the ratios joint by joint over all the instants at once: the stages' first
//! instants (grid points), their inner ones, their last ones (grid points again). Only the
//! worst stage of all is then scanned instant by instant, in the order that names its first
//! worst instant and limit ([`stage_worst`]).

use knotpath_profiles::{Profile, State, Trajectory};

use crate::check::{Checked, Excess, Worst, rates_at, rates_from, speed_rates};
use crate::columns::{Columns, sample};
use crate::error::TimingError;
use crate::law::TimeLaw;
use crate::path::GridPath;

/// The most path derivatives [`StageSamples`] keeps (joints × instants, 24 MB of them);
/// beyond, it evaluates the path at every check.
const MAX_CACHED: usize = 1 << 20;

/// The instants at which every stage is checked: `per_stage` evenly spaced values of s on
/// each stage, both ends included, with the path's derivatives there, evaluated once for all
/// the refinement rounds (the check happens at fixed s, so only the law changes).
pub(crate) struct StageSamples {
    per_stage: usize,
    /// Every instant, stage by stage.
    s: Vec<f64>,
    /// The path's derivatives at the instants inside the stages (`per_stage − 2` a stage),
    /// when cached; a stage's ends are the grid's.
    inside: Option<Columns>,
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
        if s.len() * (joints + limits.speeds.len()) > MAX_CACHED {
            return Ok(Self {
                per_stage,
                s,
                inside: None,
                rates: Vec::new(),
            });
        }
        let inner: Vec<f64> = s
            .chunks(per_stage)
            .flat_map(|stage| &stage[1..per_stage - 1])
            .copied()
            .collect();
        let (inside, non_finite) = sample(path, (grid.start, grid.span), &inner);
        if let Some((k, joint)) = non_finite {
            return Err(TimingError::NonFinitePath {
                joint,
                s: inner[k],
                time: grid.time_at(inner[k]),
            });
        }
        let mut rates = Vec::with_capacity(s.len() * limits.speeds.len());
        if !limits.speeds.is_empty() {
            let mut buffer = Vec::new();
            for (at, &si) in s.iter().enumerate() {
                match at % per_stage {
                    0 => rates.extend_from_slice(grid.speed_rates(at / per_stage)),
                    k if k + 1 == per_stage => {
                        rates.extend_from_slice(grid.speed_rates(at / per_stage + 1));
                    }
                    _ => {
                        speed_rates(grid, limits, si, &mut buffer);
                        rates.extend_from_slice(&buffer);
                    }
                }
            }
        }
        Ok(Self {
            per_stage,
            s,
            inside: Some(inside),
            rates,
        })
    }

    /// Joint j's state (position 0) at instant k of stage i, from the cache.
    fn state(&self, grid: &GridPath, inside: &Columns, joint: usize, i: usize, k: usize) -> State {
        let inner = self.per_stage - 2;
        match k {
            0 => grid.columns.state(joint, i),
            _ if k + 1 == self.per_stage => grid.columns.state(joint, i + 1),
            _ => inside.state(joint, i * inner + k - 1),
        }
    }
}

/// The grid law's path speed ṡ at instant k of stage i, at path parameter `s`: on stage i,
/// ṡ² = xᵢ + 2uᵢ(s − sᵢ) exactly (the stage's own acceleration at both its ends).
#[inline]
fn speed_at(grid: &GridPath, law: &TimeLaw, i: usize, s: f64) -> f64 {
    let (sd, u) = (law.grid_speeds(), law.stage_accelerations());
    (sd[i] * sd[i] + 2.0 * u[i] * (s - grid.s[i]))
        .max(0.0)
        .sqrt()
}

/// The worst excess of stage i at its instants, in their order, and each joint's peak |jerk|
/// there (kept in `jerk`): the path's derivatives from the cache, or evaluated into `states`.
#[allow(clippy::too_many_arguments)]
fn stage_worst<P: Profile>(
    path: &Trajectory<P>,
    grid: &GridPath,
    law: &TimeLaw,
    limits: &Checked<'_>,
    samples: &StageSamples,
    i: usize,
    (states, rates): (&mut [State], &mut Vec<f64>),
    jerk: &mut [f64],
) -> Result<Worst, TimingError> {
    let (t, sd, u) = (
        law.grid_times(),
        law.grid_speeds(),
        law.stage_accelerations(),
    );
    let speeds = limits.speeds.len();
    let mut worst = Worst::NONE;
    for k in 0..samples.per_stage {
        let at = i * samples.per_stage + k;
        let s = samples.s[at];
        let speed = speed_at(grid, law, i, s);
        let mean = sd[i] + speed;
        let time = t[i]
            + if mean > 0.0 {
                2.0 * (s - grid.s[i]) / mean
            } else {
                0.0
            };
        let motion = [s, speed, u[i]];
        match &samples.inside {
            Some(inside) => {
                for (joint, q) in states.iter_mut().enumerate() {
                    *q = samples.state(grid, inside, joint, i, k);
                }
                let here = &samples.rates[at * speeds..(at + 1) * speeds];
                rates_from(states, here, limits, motion, time, &mut worst);
            }
            None => rates_at(path, grid, limits, motion, time, states, rates, &mut worst)?,
        }
        for (peak, q) in jerk.iter_mut().zip(states.iter()) {
            let j = q.jerk * speed * speed * speed + 3.0 * q.acceleration * speed * u[i];
            *peak = peak.max(j.abs());
        }
    }
    Ok(worst)
}

/// The largest ratio over limit on each stage of the grid law at its [`StageSamples`] (into
/// `ratios`), the worst excess of all (that of the first stage with the largest ratio), and
/// each joint's peak |jerk| inside the stages there (into `jerk`).
#[allow(clippy::too_many_arguments)]
pub(crate) fn check_stages<P: Profile>(
    path: &Trajectory<P>,
    grid: &GridPath,
    law: &TimeLaw,
    limits: &Checked<'_>,
    samples: &StageSamples,
    states: &mut [State],
    jerk: &mut [f64],
    ratios: &mut Vec<f64>,
) -> Result<Option<Excess>, TimingError> {
    jerk.fill(0.0);
    ratios.clear();
    let stages = grid.s.len() - 1;
    let mut rates = Vec::with_capacity(limits.speeds.len());
    let Some(inside) = &samples.inside else {
        let mut worst: Option<Excess> = None;
        for i in 0..stages {
            let buffers = (&mut *states, &mut rates);
            let e = stage_worst(path, grid, law, limits, samples, i, buffers, jerk)?.overall();
            ratios.push(e.ratio);
            worst = match worst {
                Some(w) if w.ratio >= e.ratio => Some(w),
                _ => Some(e),
            };
        }
        return Ok(worst);
    };
    let [first, inner, last] = instant_ratios(grid, law, limits, samples, inside, jerk);
    let per_inner = samples.per_stage - 2;
    let mut best: Option<(usize, f64)> = None;
    for i in 0..stages {
        let range = i * per_inner..(i + 1) * per_inner;
        // Stage i's instants: its first, its last and its inner ones.
        let of = |which: fn(&Ratios) -> &[f64]| {
            let ends = [which(&first)[i], which(&last)[i]];
            ends.into_iter()
                .chain(which(&inner)[range.clone()].iter().copied())
        };
        let largest = |m: f64, r: f64| if r > m { r } else { m };
        let (sp, ac) = (
            of(|r| &r.fast).fold(0.0, largest),
            of(|r| &r.hard).fold(0.0, largest),
        );
        let nan = of(|r| &r.nan).sum::<f64>().is_nan();
        let ratio = if nan {
            // A NaN wins where it is found: the stage's own scan says which.
            let buffers = (&mut *states, &mut rates);
            stage_worst(path, grid, law, limits, samples, i, buffers, jerk)?
                .overall()
                .ratio
        } else if ac > sp {
            ac
        } else {
            sp
        };
        ratios.push(ratio);
        best = match best {
            Some((_, w)) if w >= ratio => best,
            _ => Some((i, ratio)),
        };
    }
    match best {
        None => Ok(None),
        Some((i, _)) => {
            let buffers = (&mut *states, &mut rates);
            let worst = stage_worst(path, grid, law, limits, samples, i, buffers, jerk)?;
            Ok(Some(worst.overall()))
        }
    }
}

/// Per instant, the largest speed-type and acceleration ratios over every joint and speed
/// limit, a sum of ratios that turns NaN with one, and the last joint's |jerk|.
struct Ratios {
    fast: Vec<f64>,
    hard: Vec<f64>,
    nan: Vec<f64>,
    jerk: Vec<f64>,
}

impl Ratios {
    fn new(len: usize) -> Self {
        Self {
            fast: vec![0.0; len],
            hard: vec![0.0; len],
            nan: vec![0.0; len],
            jerk: vec![0.0; len],
        }
    }
}

/// The [`Ratios`] at the stages' first, inner and last instants (each joint's peak |jerk|
/// kept in `jerk`).
fn instant_ratios(
    grid: &GridPath,
    law: &TimeLaw,
    limits: &Checked<'_>,
    samples: &StageSamples,
    inside: &Columns,
    jerk: &mut [f64],
) -> [Ratios; 3] {
    let (per_stage, stages) = (samples.per_stage, grid.s.len() - 1);
    let u = law.stage_accelerations();
    // The path speed and acceleration at the three kinds of instants.
    let (mut first, mut inner, mut last) = (
        Vec::with_capacity(stages),
        Vec::with_capacity(inside.len),
        Vec::with_capacity(stages),
    );
    let mut inner_u = Vec::with_capacity(inside.len);
    for (i, stage) in samples.s.chunks(per_stage).enumerate() {
        first.push(speed_at(grid, law, i, stage[0]));
        for &s in &stage[1..per_stage - 1] {
            inner.push(speed_at(grid, law, i, s));
            inner_u.push(u[i]);
        }
        last.push(speed_at(grid, law, i, stage[per_stage - 1]));
    }
    let mut out = [
        Ratios::new(stages),
        Ratios::new(inside.len),
        Ratios::new(stages),
    ];
    let points = grid.s.len();
    for (j, peak) in jerk.iter_mut().enumerate() {
        let inverse = [limits.inverse_velocity[j], limits.inverse_acceleration[j]];
        let at_grid = grid.columns.joint(j);
        let parts = [
            (at_grid.map(|c| &c[..points - 1]), [&first[..], u]),
            (inside.joint(j), [&inner[..], &inner_u[..]]),
            (at_grid.map(|c| &c[1..]), [&last[..], u]),
        ];
        for ((path, motion), out) in parts.into_iter().zip(&mut out) {
            joint_ratios(path, motion, inverse, out);
            *peak = peak.max(largest(&out.jerk));
        }
    }
    let count = limits.speeds.len();
    for (index, limit) in limits.speeds.iter().enumerate() {
        for (at, &rate) in samples.rates.iter().skip(index).step_by(count).enumerate() {
            let (i, k) = (at / per_stage, at % per_stage);
            let (part, n, speed) = match k {
                0 => (0, i, first[i]),
                _ if k + 1 == per_stage => (2, i, last[i]),
                _ => (
                    1,
                    i * (per_stage - 2) + k - 1,
                    inner[i * (per_stage - 2) + k - 1],
                ),
            };
            let ratio = rate * speed / limit.limit;
            let out = &mut out[part];
            out.fast[n] = if ratio > out.fast[n] {
                ratio
            } else {
                out.fast[n]
            };
            out.nan[n] += ratio;
        }
    }
    out
}

/// One joint's ratios at every instant of a list (its q′, q″, q‴ in `path`, the path speed
/// and acceleration in `motion`, its inverse velocity and acceleration limits in `inverse`),
/// kept in `out`, its |jerk| into `out.jerk`.
fn joint_ratios(path: [&[f64]; 3], motion: [&[f64]; 2], inverse: [f64; 2], out: &mut Ratios) {
    let [iv, ia] = inverse;
    let len = out.fast.len();
    // Equal lengths up front, so that the loop runs without bounds checks (and in lanes).
    let ([d1, d2, d3], [speed, u]) = (path.map(|c| &c[..len]), motion.map(|c| &c[..len]));
    let (fast, hard) = (&mut out.fast[..len], &mut out.hard[..len]);
    let (nan, jerk) = (&mut out.nan[..len], &mut out.jerk[..len]);
    for k in 0..len {
        let (v, a, sd, u) = (d1[k], d2[k], speed[k], u[k]);
        let x = sd * sd;
        let velocity = (v * sd).abs() * iv;
        let acceleration = (a * x + v * u).abs() * ia;
        jerk[k] = (d3[k] * sd * sd * sd + 3.0 * a * sd * u).abs();
        fast[k] = if velocity > fast[k] {
            velocity
        } else {
            fast[k]
        };
        hard[k] = if acceleration > hard[k] {
            acceleration
        } else {
            hard[k]
        };
        nan[k] += velocity + acceleration;
    }
}

/// The largest of `values` and 0, NaN ignored (as f64::max does), in lanes.
fn largest(values: &[f64]) -> f64 {
    let mut lanes = [0.0_f64; 4];
    let (chunks, rest) = values.as_chunks::<4>();
    for chunk in chunks {
        for (lane, &v) in lanes.iter_mut().zip(chunk) {
            *lane = if v > *lane { v } else { *lane };
        }
    }
    rest.iter().chain(&lanes).fold(0.0, |m, &v| m.max(v))
}
