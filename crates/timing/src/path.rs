//! [`GridPath`]: a multi-joint path read as q(s), s ∈ [0, 1], and its derivatives at the
//! grid points.

use knotpath_profiles::{Profile, State, Trajectory};

use crate::columns::{Columns, finite_at};
use crate::error::TimingError;
use crate::options::SpeedLimit;

/// Below this fraction of the path's peak rate, a point where every joint's dq/ds vanishes
/// is a rest.
const REST_FRACTION: f64 = 1e-9;

/// Newton steps towards a stage's least rate when looking for a rest.
const REST_NEWTON_STEPS: usize = 12;

/// τ₀ + s·L, exactly τ₀ + L at s ≥ 1: the path's own time at parameter `s`.
#[inline]
pub(crate) fn time_at(start: f64, span: f64, s: f64) -> f64 {
    if s >= 1.0 {
        start + span
    } else {
        start + s * span
    }
}

/// The path q(s) = Q(τ₀ + s·L) of a trajectory Q over [τ₀, τ₀ + L] on its own clock, and per
/// grid point sᵢ = i/N each joint's q′ = L·Q̇ and q″ = L²·Q̈, and each speed limit's
/// |dp/ds| = L·rate(τ).
#[derive(Debug, Clone)]
pub(crate) struct GridPath {
    /// Joints n.
    pub joints: usize,
    /// The path's own start time τ₀, s.
    pub start: f64,
    /// Its span L, s.
    pub span: f64,
    /// The grid s₀ … s_N.
    pub s: Vec<f64>,
    /// q′ⱼ, q″ⱼ and q‴ⱼ at the grid points, joint by joint.
    pub columns: Columns,
    /// |dp/ds| of speed limit k at sᵢ, at `i * speeds + k`.
    pub speed_rates: Vec<f64>,
    /// Speed limits.
    pub speeds: usize,
}

impl GridPath {
    /// Samples `path` on `points` evenly spaced grid points.
    pub fn new<P: Profile>(
        path: &Trajectory<P>,
        points: usize,
        breakpoints: &[f64],
        speed_limits: &[SpeedLimit<'_>],
    ) -> Result<Self, TimingError> {
        let (start, end) = (path.start_time(), path.end_time());
        let span = end - start;
        if !(span.is_finite() && span > 0.0) {
            return Err(TimingError::EmptyPath { start, end });
        }
        let joints = path.len();
        let last = (points - 1) as f64;
        let mut s: Vec<f64> = (0..points).map(|i| i as f64 / last).collect();
        // The path's own breakpoints (its pieces' ends, on its clock) join the grid, so that
        // every stage lies inside one piece, where the path is smooth.
        let gap = 1e-6 / last;
        for &tau in breakpoints {
            let b = (tau - start) / span;
            if b.is_finite() && b > gap && b < 1.0 - gap {
                s.push(b);
            }
        }
        s.sort_by(f64::total_cmp);
        s.dedup_by(|b, a| *b - *a < gap);
        let points = s.len();
        let (columns, non_finite) = Columns::sample(path, (start, span), &s);
        let mut speed_rates = Vec::with_capacity(points * speed_limits.len());
        for (k, &si) in s.iter().enumerate() {
            let tau = time_at(start, span, si);
            if let Some((_, joint)) = non_finite.filter(|&(at, _)| at == k) {
                return Err(TimingError::NonFinitePath {
                    joint,
                    s: si,
                    time: tau,
                });
            }
            for limit in speed_limits {
                let rate = (limit.rate)(tau);
                if !rate.is_finite() {
                    return Err(TimingError::NonFinite {
                        what: "a speed limit's rate along the path",
                        value: rate,
                    });
                }
                speed_rates.push(rate.abs() * span);
            }
        }
        let grid = Self {
            joints,
            start,
            span,
            s,
            columns,
            speed_rates,
            speeds: speed_limits.len(),
        };
        grid.check_no_rest(path, &mut vec![State::default(); joints])?;
        Ok(grid)
    }

    /// The path's own time at parameter `s` (exactly its end at s = 1).
    #[inline]
    pub fn time_at(&self, s: f64) -> f64 {
        time_at(self.start, self.span, s)
    }

    /// Each joint's (q, q′, q″, q‴) at `s`, derivatives with respect to s, into `out`.
    pub fn derivatives<P: Profile>(
        &self,
        path: &Trajectory<P>,
        s: f64,
        out: &mut [State],
    ) -> Result<(), TimingError> {
        let tau = self.time_at(s);
        let (l1, l2) = (self.span, self.span * self.span);
        let l3 = l2 * self.span;
        for (slot, profile) in out.iter_mut().zip(path.iter()) {
            let st = profile.state(tau);
            *slot = State {
                position: st.position,
                velocity: st.velocity * l1,
                acceleration: st.acceleration * l2,
                jerk: st.jerk * l3,
            };
        }
        finite_at(out, s, tau)
    }

    /// q′ⱼ at grid point i, in joint order.
    #[inline]
    pub fn d1(&self, i: usize) -> impl Iterator<Item = f64> + Clone + '_ {
        let points = self.s.len();
        (0..self.joints).map(move |j| self.columns.d1[j * points + i])
    }

    /// q″ⱼ at grid point i, in joint order.
    #[inline]
    pub fn d2(&self, i: usize) -> impl Iterator<Item = f64> + Clone + '_ {
        let points = self.s.len();
        (0..self.joints).map(move |j| self.columns.d2[j * points + i])
    }

    /// q‴ⱼ at grid point i, in joint order.
    #[inline]
    pub fn d3(&self, i: usize) -> impl Iterator<Item = f64> + Clone + '_ {
        let points = self.s.len();
        (0..self.joints).map(move |j| self.columns.d3[j * points + i])
    }

    /// Speed-limit rates |dp/ds| at grid point i.
    #[inline]
    pub fn speed_rates(&self, i: usize) -> &[f64] {
        &self.speed_rates[i * self.speeds..(i + 1) * self.speeds]
    }

    /// Refuses a path whose every joint rate vanishes at one interior s: on each stage, the
    /// least ‖q′‖ of the linear model q′ᵢ + q″ᵢ·δ, refined by Newton steps on the path
    /// itself where the model comes near zero.
    fn check_no_rest<P: Profile>(
        &self,
        path: &Trajectory<P>,
        states: &mut [State],
    ) -> Result<(), TimingError> {
        let norms: Vec<f64> = (0..self.s.len())
            .map(|i| self.d1(i).map(|x| x * x).sum::<f64>().sqrt())
            .collect();
        let peak = norms.iter().copied().fold(0.0, f64::max);
        if peak == 0.0 {
            // Nothing moves: a path of one point, which no time law turns into a motion.
            return Err(TimingError::PathRests {
                s: 0.5,
                time: self.time_at(0.5),
                speed: 0.0,
                peak,
            });
        }
        let stages = self.s.len() - 1;
        for i in 0..stages {
            let delta = self.s[i + 1] - self.s[i];
            let (v, a) = (self.d1(i), self.d2(i));
            let aa: f64 = a.clone().map(|x| x * x).sum();
            let va: f64 = v.clone().zip(a.clone()).map(|(x, y)| x * y).sum();
            let shift = if aa > 0.0 {
                (-va / aa).clamp(0.0, delta)
            } else {
                0.0
            };
            let model = v
                .zip(a)
                .map(|(x, y)| (x + y * shift).powi(2))
                .sum::<f64>()
                .sqrt();
            let ends = norms[i].min(norms[i + 1]);
            if model > 0.1 * peak && ends > 0.1 * peak {
                continue;
            }
            // Newton on g(s) = ‖q′(s)‖² inside the stage.
            let mut s = if ends < model {
                if norms[i] < norms[i + 1] {
                    self.s[i]
                } else {
                    self.s[i + 1]
                }
            } else {
                self.s[i] + shift
            };
            let (lo, hi) = (self.s[i], self.s[i + 1]);
            for _ in 0..REST_NEWTON_STEPS {
                self.derivatives(path, s, states)?;
                let vv: f64 = states.iter().map(|x| x.velocity * x.velocity).sum();
                let va: f64 = states.iter().map(|x| x.velocity * x.acceleration).sum();
                let aa: f64 = states.iter().map(|x| x.acceleration * x.acceleration).sum();
                if vv == 0.0 || aa == 0.0 {
                    break;
                }
                s = (s - va / aa).clamp(lo, hi);
            }
            self.derivatives(path, s, states)?;
            let speed = states
                .iter()
                .map(|x| x.velocity * x.velocity)
                .sum::<f64>()
                .sqrt();
            let first = self.s[1] - self.s[0];
            let final_ = self.s[stages] - self.s[stages - 1];
            let interior = s > 0.5 * first && s < 1.0 - 0.5 * final_;
            if interior && speed <= REST_FRACTION * peak {
                return Err(TimingError::PathRests {
                    s,
                    time: self.time_at(s),
                    speed,
                    peak,
                });
            }
        }
        Ok(())
    }
}
