//! TOPP-RA's two passes over the grid (Pham and Pham 2018): the controllable sets
//! backwards from the end, then the greedy forward pass.
//!
//! Kᵢ, the controllable set at sᵢ, holds the squared path speeds x from which some sequence
//! of path accelerations meets every constraint and reaches the end speed. K_N = {x_end};
//! Kᵢ is the x of the stage's linear program with x + 2Δuᵢ ∈ Kᵢ₊₁ (see [`crate::stage`]).
//! The forward pass starts at x_start ∈ K₀ and takes at each stage the largest u that keeps
//! the next speed inside Kᵢ₊₁: the time-optimal law on the grid.

use crate::bound::Bound;
use crate::error::TimingError;
use crate::options::Discretization;
use crate::path::GridPath;
use crate::stage::{Stage, Tag};

/// Per joint velocity and acceleration limits and the extra speed limits, with the scale
/// κᵢ ≤ 1 that the refinement applies at each grid point.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Limits<'a> {
    pub velocity: &'a [f64],
    pub acceleration: &'a [f64],
    pub speed: &'a [f64],
    pub scale: &'a [f64],
}

/// The law at the grid points: squared speeds x₀ … x_N, stage accelerations u₀ … u_{N−1},
/// and what limits each stage.
#[derive(Debug, Clone)]
pub(crate) struct GridLaw {
    pub x: Vec<f64>,
    pub u: Vec<f64>,
    pub active: Vec<Bound>,
}

/// The largest squared speed the velocity and speed limits allow at grid point i, and which.
fn speed_bound(path: &GridPath, limits: &Limits<'_>, i: usize) -> (f64, Tag) {
    let kappa = limits.scale[i];
    let mut best = (f64::INFINITY, Tag::Next);
    for (joint, (&d1, &v)) in path.d1(i).iter().zip(limits.velocity).enumerate() {
        if d1 != 0.0 {
            let x = (kappa * v / d1).powi(2);
            if x < best.0 {
                best = (x, Tag::Limit(Bound::Velocity { joint }));
            }
        }
    }
    for (index, (&rate, &v)) in path.speed_rates(i).iter().zip(limits.speed).enumerate() {
        if rate != 0.0 {
            let x = (kappa * v / rate).powi(2);
            if x < best.0 {
                best = (x, Tag::Limit(Bound::Speed { index }));
            }
        }
    }
    best
}

/// Fills `stage` with stage i's limits (not the next set).
fn limits_of_stage(
    stage: &mut Stage,
    path: &GridPath,
    limits: &Limits<'_>,
    discretization: Discretization,
    i: usize,
    delta: f64,
) {
    let (x_max, tag) = speed_bound(path, limits, i);
    stage.reset(x_max, tag);
    let kappa = limits.scale[i];
    for (joint, ((&a, &b), &lim)) in path
        .d1(i)
        .iter()
        .zip(path.d2(i))
        .zip(limits.acceleration)
        .enumerate()
    {
        let lim = kappa * lim;
        stage.add(a, b, -lim, lim, Tag::Limit(Bound::Acceleration { joint }));
    }
    if discretization == Discretization::Interpolation {
        let kappa = limits.scale[i + 1];
        for (joint, ((&a, &b), &lim)) in path
            .d1(i + 1)
            .iter()
            .zip(path.d2(i + 1))
            .zip(limits.acceleration)
            .enumerate()
        {
            let lim = kappa * lim;
            stage.add(
                a + 2.0 * delta * b,
                b,
                -lim,
                lim,
                Tag::Limit(Bound::Acceleration { joint }),
            );
        }
    }
}

/// Solves the grid problem: controllable sets, then the forward pass from `x_start` to
/// `x_end`.
pub(crate) fn solve(
    path: &GridPath,
    limits: &Limits<'_>,
    discretization: Discretization,
    x_start: f64,
    x_end: f64,
) -> Result<GridLaw, TimingError> {
    let points = path.s.len();
    let stages = points - 1;
    let mut lo = vec![0.0; points];
    let mut hi = vec![0.0; points];
    // What bounds each set from above, resolved to a limit.
    let mut hi_bound = vec![Bound::EndSpeed; points];
    let (x_max_end, _) = speed_bound(path, limits, stages);
    if x_end > x_max_end * (1.0 + 1e-12) {
        return Err(TimingError::InfeasibleEnd {
            rate: x_end.sqrt() * path.span,
            max: x_max_end.sqrt() * path.span,
        });
    }
    lo[stages] = x_end;
    hi[stages] = x_end;
    let mut stage = Stage::default();
    for i in (0..stages).rev() {
        let delta = path.s[i + 1] - path.s[i];
        limits_of_stage(&mut stage, path, limits, discretization, i, delta);
        stage.add(2.0 * delta, 1.0, lo[i + 1], hi[i + 1], Tag::Next);
        let set = stage.feasible_x().map_err(|tag| TimingError::Infeasible {
            s: path.s[i],
            time: path.time_at(path.s[i]),
            bound: resolve(tag, hi_bound[i + 1]),
        })?;
        lo[i] = set.lo;
        hi[i] = set.hi;
        hi_bound[i] = resolve(set.hi_tag, hi_bound[i + 1]);
    }
    if x_start > hi[0] * (1.0 + 1e-9) || x_start < lo[0] * (1.0 - 1e-9) {
        return Err(TimingError::InfeasibleStart {
            rate: x_start.sqrt() * path.span,
            max: hi[0].sqrt() * path.span,
            speed: x_start.sqrt(),
            max_speed: hi[0].sqrt(),
        });
    }
    let mut x = vec![0.0; points];
    let mut u = vec![0.0; stages];
    let mut active = vec![Bound::EndSpeed; stages];
    x[0] = x_start.clamp(lo[0], hi[0]);
    for i in 0..stages {
        let delta = path.s[i + 1] - path.s[i];
        limits_of_stage(&mut stage, path, limits, discretization, i, delta);
        stage.add(2.0 * delta, 1.0, lo[i + 1], hi[i + 1], Tag::Next);
        let (u_hi, tag) = stage.largest_u(x[i]);
        let next = (x[i] + 2.0 * delta * u_hi).clamp(lo[i + 1], hi[i + 1]);
        x[i + 1] = next;
        u[i] = (next - x[i]) / (2.0 * delta);
        active[i] = resolve(tag, hi_bound[i + 1]);
        if x[i] <= 0.0 && next <= 0.0 {
            return Err(TimingError::Infeasible {
                s: path.s[i],
                time: path.time_at(path.s[i]),
                bound: active[i],
            });
        }
    }
    Ok(GridLaw { x, u, active })
}

/// A stage's tag as a limit: the next set stands for what bounds it.
fn resolve(tag: Tag, next: Bound) -> Bound {
    match tag {
        Tag::Limit(bound) => bound,
        Tag::Next => next,
    }
}
