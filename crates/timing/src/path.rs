//! [`GridPath`]: a multi-joint path read as q(s), s ∈ [0, 1], and its derivatives at the
//! grid points.

use knotpath_profiles::{Profile, State, Trajectory};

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
    /// q′ⱼ(sᵢ) at `i * joints + j`.
    pub d1: Vec<f64>,
    /// q″ⱼ(sᵢ) at `i * joints + j`.
    pub d2: Vec<f64>,
    /// q‴ⱼ(sᵢ) at `i * joints + j`.
    pub d3: Vec<f64>,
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
        let mut d1 = Vec::with_capacity(points * joints);
        let mut d2 = Vec::with_capacity(points * joints);
        let mut d3 = Vec::with_capacity(points * joints);
        let mut speed_rates = Vec::with_capacity(points * speed_limits.len());
        let mut states = vec![State::default(); joints];
        let this = Self {
            joints,
            start,
            span,
            s: Vec::new(),
            d1: Vec::new(),
            d2: Vec::new(),
            d3: Vec::new(),
            speed_rates: Vec::new(),
            speeds: speed_limits.len(),
        };
        for &si in &s {
            let tau = this.time_at(si);
            this.derivatives(path, si, &mut states)?;
            for st in &states {
                d1.push(st.velocity);
                d2.push(st.acceleration);
                d3.push(st.jerk);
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
            s,
            d1,
            d2,
            d3,
            speed_rates,
            ..this
        };
        grid.check_no_rest(path, &mut states)?;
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
        for (joint, (slot, profile)) in out.iter_mut().zip(path.iter()).enumerate() {
            let st = profile.state(tau);
            *slot = State {
                position: st.position,
                velocity: st.velocity * l1,
                acceleration: st.acceleration * l2,
                jerk: st.jerk * l3,
            };
            if !(slot.position.is_finite()
                && slot.velocity.is_finite()
                && slot.acceleration.is_finite()
                && slot.jerk.is_finite())
            {
                return Err(TimingError::NonFinitePath {
                    joint,
                    s,
                    time: tau,
                });
            }
        }
        Ok(())
    }

    /// q′ⱼ at grid point i.
    #[inline]
    pub fn d1(&self, i: usize) -> &[f64] {
        &self.d1[i * self.joints..(i + 1) * self.joints]
    }

    /// q″ⱼ at grid point i.
    #[inline]
    pub fn d2(&self, i: usize) -> &[f64] {
        &self.d2[i * self.joints..(i + 1) * self.joints]
    }

    /// q‴ⱼ at grid point i.
    #[inline]
    pub fn d3(&self, i: usize) -> &[f64] {
        &self.d3[i * self.joints..(i + 1) * self.joints]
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
        let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let peak = (0..self.s.len())
            .map(|i| norm(self.d1(i)))
            .fold(0.0, f64::max);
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
            let aa: f64 = a.iter().map(|x| x * x).sum();
            let va: f64 = v.iter().zip(a).map(|(x, y)| x * y).sum();
            let shift = if aa > 0.0 {
                (-va / aa).clamp(0.0, delta)
            } else {
                0.0
            };
            let model = v
                .iter()
                .zip(a)
                .map(|(x, y)| (x + y * shift).powi(2))
                .sum::<f64>()
                .sqrt();
            let ends = norm(v).min(norm(self.d1(i + 1)));
            if model > 0.1 * peak && ends > 0.1 * peak {
                continue;
            }
            // Newton on g(s) = ‖q′(s)‖² inside the stage.
            let mut s = if ends < model {
                if norm(v) < norm(self.d1(i + 1)) {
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
