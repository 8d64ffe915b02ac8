//! The check of a grid law at fixed instants of every stage, for the refinement
//! ([`check_stages`]).
//!
//! A stage's ratio over limit is a largest value, the same whatever the order it is found
//! in, so a check computes the ratios joint by joint over all the instants at once: the
//! stages' first instants (grid points), their inner ones, sampled from the path as the check
//! goes (one [`Profile::sample_states`] call per joint and chunk, nothing kept), and their
//! last ones (grid points again). Only the worst stage of all is then scanned instant by
//! instant, in the order that names its first worst instant and limit ([`stage_worst`]).

use knotpath_profiles::{Profile, State, Trajectory};

use crate::check::{Checked, Excess, Worst, rates_from, speed_rates};
use crate::columns::{CHUNK, sample_chunks};
use crate::error::TimingError;
use crate::law::TimeLaw;
use crate::path::GridPath;

/// The instants at which every stage is checked: `per_stage` evenly spaced values of s on
/// each stage, both ends included, and the speed limits' rates there, evaluated once for all
/// the refinement rounds (the check happens at fixed s, so only the law changes).
pub(crate) struct StageSamples {
    per_stage: usize,
    /// The instants inside the stages, `per_stage − 2` a stage (a stage's ends are grid
    /// points).
    inner: Vec<f64>,
    /// Each speed limit's |dp/ds| at each instant, stage by stage, both ends included.
    rates: Vec<f64>,
}

impl StageSamples {
    /// `per_stage` (at least 2) instants per stage of `grid`.
    pub fn new(grid: &GridPath, limits: &Checked<'_>, per_stage: usize) -> Self {
        let per_stage = per_stage.max(2);
        let mut inner = Vec::with_capacity((grid.s.len() - 1) * (per_stage - 2));
        for w in grid.s.windows(2) {
            for k in 1..per_stage - 1 {
                inner.push(w[0] + (w[1] - w[0]) * k as f64 / (per_stage - 1) as f64);
            }
        }
        let mut samples = Self {
            per_stage,
            inner,
            rates: Vec::new(),
        };
        if !limits.speeds.is_empty() {
            let mut buffer = Vec::new();
            for i in 0..grid.s.len() - 1 {
                for k in 0..per_stage {
                    match samples.inner_index(i, k) {
                        None => {
                            let end = if k == 0 { i } else { i + 1 };
                            samples.rates.extend_from_slice(grid.speed_rates(end));
                        }
                        Some(n) => {
                            speed_rates(grid, limits, samples.inner[n], &mut buffer);
                            samples.rates.extend_from_slice(&buffer);
                        }
                    }
                }
            }
        }
        samples
    }

    /// The index among the inner instants of instant k of stage i (`None` at its ends).
    #[inline]
    fn inner_index(&self, i: usize, k: usize) -> Option<usize> {
        (k > 0 && k + 1 < self.per_stage).then(|| i * (self.per_stage - 2) + k - 1)
    }

    /// The path parameter of instant k of stage i.
    #[inline]
    fn s(&self, grid: &GridPath, i: usize, k: usize) -> f64 {
        match self.inner_index(i, k) {
            Some(n) => self.inner[n],
            None if k == 0 => grid.s[i],
            None => grid.s[i + 1],
        }
    }

    /// The first (instant, joint), in instant order, of the inner instants where the path is
    /// not finite, as the error it is.
    pub fn non_finite<P: Profile>(
        &self,
        path: &Trajectory<P>,
        grid: &GridPath,
    ) -> Option<TimingError> {
        let first = sample_chunks(path, (grid.start, grid.span), &self.inner, |_, _, _| {});
        first.map(|(n, joint)| self.non_finite_at(grid, n, joint))
    }

    /// The error for joint `joint` not finite at inner instant n.
    fn non_finite_at(&self, grid: &GridPath, n: usize, joint: usize) -> TimingError {
        TimingError::NonFinitePath {
            joint,
            s: self.inner[n],
            time: grid.time_at(self.inner[n]),
        }
    }
}

/// The grid law's path speed ṡ on stage i at path parameter `s`: on stage i,
/// ṡ² = xᵢ + 2uᵢ(s − sᵢ) exactly (the stage's own acceleration at both its ends).
#[inline]
fn speed_at(grid: &GridPath, law: &TimeLaw, i: usize, s: f64) -> f64 {
    let (sd, u) = (law.grid_speeds(), law.stage_accelerations());
    (sd[i] * sd[i] + 2.0 * u[i] * (s - grid.s[i]))
        .max(0.0)
        .sqrt()
}

/// The worst excess of stage i at its instants, in their order, and each joint's peak |jerk|
/// there (kept in `jerk`), the path evaluated into `states`.
#[allow(clippy::too_many_arguments)]
fn stage_worst<P: Profile>(
    path: &Trajectory<P>,
    grid: &GridPath,
    law: &TimeLaw,
    limits: &Checked<'_>,
    samples: &StageSamples,
    i: usize,
    states: &mut [State],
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
        let s = samples.s(grid, i, k);
        let speed = speed_at(grid, law, i, s);
        let mean = sd[i] + speed;
        let time = t[i]
            + if mean > 0.0 {
                2.0 * (s - grid.s[i]) / mean
            } else {
                0.0
            };
        match samples.inner_index(i, k) {
            Some(_) => grid.derivatives(path, s, states)?,
            None => {
                let end = if k == 0 { i } else { i + 1 };
                for (joint, q) in states.iter_mut().enumerate() {
                    *q = grid.columns.state(joint, end);
                }
            }
        }
        let here = &samples.rates[at * speeds..(at + 1) * speeds];
        rates_from(states, here, limits, [s, speed, u[i]], time, &mut worst);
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
///
/// # Errors
/// [`TimingError::NonFinitePath`] where the path is not finite at an inner instant.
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
    let [first, inner, last] = instant_ratios(path, grid, law, limits, samples, jerk)?;
    let per_inner = samples.per_stage - 2;
    let mut best: Option<(usize, f64)> = None;
    for i in 0..grid.s.len() - 1 {
        let range = i * per_inner..(i + 1) * per_inner;
        // Stage i's instants: its first, its last and its inner ones.
        let of = |which: fn(&Ratios) -> &[f64]| {
            let ends = [which(&first)[i], which(&last)[i]];
            ends.into_iter()
                .chain(which(&inner)[range.clone()].iter().copied())
        };
        let (sp, ac) = (
            of(|r| &r.fast).fold(0.0, larger),
            of(|r| &r.hard).fold(0.0, larger),
        );
        let ratio = if sp.is_nan() || ac.is_nan() {
            // A NaN wins where it is found: the stage's own scan says which.
            stage_worst(path, grid, law, limits, samples, i, states, jerk)?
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
            let worst = stage_worst(path, grid, law, limits, samples, i, states, jerk)?;
            Ok(Some(worst.overall()))
        }
    }
}

/// The larger of `m` and `r`, NaN kept: once NaN, NaN.
#[inline]
fn larger(m: f64, r: f64) -> f64 {
    if r > m || r.is_nan() { r } else { m }
}

/// Per instant of a list, the largest speed-type and acceleration ratios over every joint
/// and speed limit (NaN where one is NaN).
struct Ratios {
    fast: Vec<f64>,
    hard: Vec<f64>,
}

impl Ratios {
    fn new(len: usize) -> Self {
        Self {
            fast: vec![0.0; len],
            hard: vec![0.0; len],
        }
    }
}

/// The [`Ratios`] at the stages' first, inner and last instants (each joint's peak |jerk|
/// kept in `jerk`).
fn instant_ratios<P: Profile>(
    path: &Trajectory<P>,
    grid: &GridPath,
    law: &TimeLaw,
    limits: &Checked<'_>,
    samples: &StageSamples,
    jerk: &mut [f64],
) -> Result<[Ratios; 3], TimingError> {
    let (per_stage, stages) = (samples.per_stage, grid.s.len() - 1);
    let u = law.stage_accelerations();
    // The path speed and acceleration at the three kinds of instants.
    let (mut first, mut inner, mut last) = (
        Vec::with_capacity(stages),
        Vec::with_capacity(samples.inner.len()),
        Vec::with_capacity(stages),
    );
    let mut inner_u = Vec::with_capacity(samples.inner.len());
    for (i, &u) in u.iter().enumerate() {
        first.push(speed_at(grid, law, i, grid.s[i]));
        for k in 1..per_stage - 1 {
            inner.push(speed_at(grid, law, i, samples.s(grid, i, k)));
            inner_u.push(u);
        }
        last.push(speed_at(grid, law, i, grid.s[i + 1]));
    }
    let mut out = [
        Ratios::new(stages),
        Ratios::new(samples.inner.len()),
        Ratios::new(stages),
    ];
    let inverse = |j: usize| [limits.inverse_velocity[j], limits.inverse_acceleration[j]];
    let points = grid.s.len();
    for (j, peak) in jerk.iter_mut().enumerate() {
        let at_grid = grid.columns.joint(j);
        let ends = [
            (at_grid.map(|c| &c[..points - 1]), [&first[..], u], 0),
            (at_grid.map(|c| &c[1..]), [&last[..], u], 2),
        ];
        for (path, motion, part) in ends {
            *peak = peak.max(joint_ratios(path, motion, inverse(j), &mut out[part], 0));
        }
    }
    let span = (grid.start, grid.span);
    let non_finite = sample_chunks(path, span, &samples.inner, |j, from, chunk| {
        if chunk.non_finite.is_none() {
            let motion = [
                &inner[from..from + chunk.len],
                &inner_u[from..from + chunk.len],
            ];
            let peak = joint_ratios(chunk.derivatives(), motion, inverse(j), &mut out[1], from);
            jerk[j] = jerk[j].max(peak);
        }
    });
    if let Some((n, joint)) = non_finite {
        return Err(samples.non_finite_at(grid, n, joint));
    }
    let count = limits.speeds.len();
    for (index, limit) in limits.speeds.iter().enumerate() {
        for (at, &rate) in samples.rates.iter().skip(index).step_by(count).enumerate() {
            let (i, k) = (at / per_stage, at % per_stage);
            let (part, n, speed) = match samples.inner_index(i, k) {
                None if k == 0 => (0, i, first[i]),
                None => (2, i, last[i]),
                Some(n) => (1, n, inner[n]),
            };
            let fast = &mut out[part].fast[n];
            *fast = larger(*fast, rate * speed / limit.limit);
        }
    }
    Ok(out)
}

/// One joint's ratios at instants `from`, `from + 1`, … of a list (its q′, q″, q‴ there in
/// `path`, the path speed and acceleration in `motion`, its inverse velocity and acceleration
/// limits in `inverse`), kept in `out`; its peak |jerk| there.
fn joint_ratios(
    path: [&[f64]; 3],
    motion: [&[f64]; 2],
    inverse: [f64; 2],
    out: &mut Ratios,
    from: usize,
) -> f64 {
    let [iv, ia] = inverse;
    let mut peak = 0.0_f64;
    let mut jerk = [0.0; CHUNK];
    for start in (0..path[0].len()).step_by(CHUNK) {
        let len = CHUNK.min(path[0].len() - start);
        let range = start..start + len;
        // Equal lengths up front, so that the loop runs without bounds checks (and in lanes).
        let [d1, d2, d3] = path.map(|c| &c[range.clone()]);
        let [speed, u] = motion.map(|c| &c[range.clone()]);
        let at = from + start..from + start + len;
        let (fast, hard) = (&mut out.fast[at.clone()], &mut out.hard[at]);
        let jerk = &mut jerk[..len];
        for k in 0..len {
            let (v, a, sd, u) = (d1[k], d2[k], speed[k], u[k]);
            let x = sd * sd;
            let velocity = (v * sd).abs() * iv;
            let acceleration = (a * x + v * u).abs() * ia;
            jerk[k] = (d3[k] * sd * sd * sd + 3.0 * a * sd * u).abs();
            fast[k] = larger(fast[k], velocity);
            hard[k] = larger(hard[k], acceleration);
        }
        peak = peak.max(largest(jerk));
    }
    peak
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
