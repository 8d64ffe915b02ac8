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
use crate::stage::{Band, Limit, Stage, Tag, bound_x};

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
    let points = path.s.len();
    for (joint, &v) in limits.velocity.iter().enumerate() {
        let d1 = path.columns.d1[joint * points + i];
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

/// Every stage's limit bands (each joint's acceleration at sᵢ and, with interpolation, at
/// sᵢ₊₁ with x + 2Δu), made once for both passes, and the bounds on x alone.
struct StageLimits {
    /// Bands per stage.
    per_stage: usize,
    bands: Vec<Limit>,
    /// What each band of a stage stands for.
    tags: Vec<Tag>,
    /// Per stage, the least and the largest x and what sets them.
    x_lo: Vec<(f64, Tag)>,
    x_hi: Vec<(f64, Tag)>,
}

impl StageLimits {
    fn new(path: &GridPath, limits: &Limits<'_>, discretization: Discretization) -> Self {
        let stages = path.s.len() - 1;
        let ends = match discretization {
            Discretization::Interpolation => 2,
            Discretization::Collocation => 1,
        };
        let per_stage = ends * path.joints;
        let tags: Vec<Tag> = (0..per_stage)
            .map(|k| {
                Tag::Limit(Bound::Acceleration {
                    joint: k % path.joints,
                })
            })
            .collect();
        let points = path.s.len();
        let mut bands = Vec::with_capacity(stages * per_stage);
        let mut x_lo = Vec::with_capacity(stages);
        let mut x_hi = Vec::with_capacity(stages);
        for i in 0..stages {
            let delta = path.s[i + 1] - path.s[i];
            let mut lo = (0.0, Tag::Next);
            let mut hi = speed_bound(path, limits, i);
            for end in 0..ends {
                let kappa = limits.scale[i + end];
                for (joint, &lim) in limits.acceleration.iter().enumerate() {
                    let at = joint * points + i + end;
                    let (a, b) = (path.columns.d1[at], path.columns.d2[at]);
                    let lim = kappa * lim;
                    // At sᵢ₊₁ the squared speed is x + 2Δu: α = q′ + 2Δq″ there.
                    let alpha = if end == 0 { a } else { a + 2.0 * delta * b };
                    let band = if alpha == 0.0 {
                        let tag = Tag::Limit(Bound::Acceleration { joint });
                        bound_x(b, -lim, lim, tag, &mut lo, &mut hi);
                        Limit::NONE
                    } else {
                        Limit::new(alpha, b, lim)
                    };
                    bands.push(band);
                }
            }
            x_lo.push(lo);
            x_hi.push(hi);
        }
        Self {
            per_stage,
            bands,
            tags,
            x_lo,
            x_hi,
        }
    }

    /// Stage i with the next set [lo, hi] at sᵢ₊₁, Δ = sᵢ₊₁ − sᵢ.
    #[inline]
    fn stage(&self, i: usize, delta: f64, lo: f64, hi: f64) -> Stage<'_> {
        Stage {
            limits: &self.bands[i * self.per_stage..(i + 1) * self.per_stage],
            tags: &self.tags,
            next: Band::new(2.0 * delta, 1.0, lo, hi),
            x_lo: self.x_lo[i],
            x_hi: self.x_hi[i],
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
    let bands = StageLimits::new(path, limits, discretization);
    for i in (0..stages).rev() {
        let delta = path.s[i + 1] - path.s[i];
        let stage = bands.stage(i, delta, lo[i + 1], hi[i + 1]);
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
        let stage = bands.stage(i, delta, lo[i + 1], hi[i + 1]);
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
