//! [`TimeLaw`]: the path parameter s(t) the time scaling found, and its derivatives.
//!
//! On the grid the law is piecewise quadratic in time: on stage i, from tᵢ, s = sᵢ + ṡᵢh +
//! uᵢh²/2 with h = t − tᵢ, ṡᵢ = √xᵢ and tᵢ₊₁ − tᵢ = 2Δᵢ/(ṡᵢ + ṡᵢ₊₁), which makes s and ṡ
//! continuous and s̈ = uᵢ a step function. Smoothed ([`TimeLaw::smoothed`]), s is the moving
//! average of that law over a window w, s_w(t) = (1/w)∫ s over [t − w/2, t + w/2], stretched
//! in time by a factor k ≥ 1.

/// The value and the first three time derivatives of s at one instant: (s, ṡ, s̈, s⃛).
pub type PathState = [f64; 4];

/// s(t) from rest or motion to rest or motion over [0, [`duration`](TimeLaw::duration)].
#[derive(Debug, Clone, PartialEq)]
pub struct TimeLaw {
    stages: Stages,
    smoothing: Option<Smoothing>,
}

/// A moving average of the grid law over `window` seconds, stretched by `stretch`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Smoothing {
    /// The averaging window w, s of the unstretched law.
    pub window: f64,
    /// The stretch k ≥ 1: the smoothed law runs k times slower.
    pub stretch: f64,
}

/// The grid law: per grid point its time, s, ṡ and ∫s dt; per stage u.
#[derive(Debug, Clone, PartialEq)]
struct Stages {
    t: Vec<f64>,
    s: Vec<f64>,
    sd: Vec<f64>,
    u: Vec<f64>,
    /// ∫₀^{tᵢ} s dt.
    integral: Vec<f64>,
}

impl TimeLaw {
    /// The law of grid `s` with squared speeds `x` and stage accelerations `u`. The caller
    /// has checked that no stage has ṡᵢ + ṡᵢ₊₁ = 0.
    pub(crate) fn from_grid(s: &[f64], x: &[f64], u: &[f64]) -> Self {
        let sd: Vec<f64> = x.iter().map(|x| x.max(0.0).sqrt()).collect();
        let mut t = Vec::with_capacity(s.len());
        let mut integral = Vec::with_capacity(s.len());
        t.push(0.0);
        integral.push(0.0);
        for i in 0..u.len() {
            let h = 2.0 * (s[i + 1] - s[i]) / (sd[i] + sd[i + 1]);
            t.push(t[i] + h);
            integral.push(integral[i] + s[i] * h + sd[i] * h * h / 2.0 + u[i] * h * h * h / 6.0);
        }
        Self {
            stages: Stages {
                t,
                s: s.to_vec(),
                sd,
                u: u.to_vec(),
                integral,
            },
            smoothing: None,
        }
    }

    /// This law's grid part smoothed over `window` s and stretched `stretch` times.
    #[must_use]
    pub(crate) fn smoothed(&self, window: f64, stretch: f64) -> Self {
        Self {
            stages: self.stages.clone(),
            smoothing: Some(Smoothing { window, stretch }),
        }
    }

    /// The smoothing, if any.
    #[must_use]
    pub fn smoothing(&self) -> Option<Smoothing> {
        self.smoothing
    }

    /// The grid law's duration, before any smoothing, s.
    #[must_use]
    pub fn grid_duration(&self) -> f64 {
        self.stages.t[self.stages.t.len() - 1]
    }

    /// The time at each grid point of the grid law, s (before any smoothing).
    #[must_use]
    pub fn grid_times(&self) -> &[f64] {
        &self.stages.t
    }

    /// The path speed ṡ at each grid point of the grid law, 1/s.
    #[must_use]
    pub fn grid_speeds(&self) -> &[f64] {
        &self.stages.sd
    }

    /// The path acceleration of each stage of the grid law, 1/s².
    #[must_use]
    pub fn stage_accelerations(&self) -> &[f64] {
        &self.stages.u
    }

    /// The law's duration, s.
    #[must_use]
    pub fn duration(&self) -> f64 {
        match self.smoothing {
            None => self.grid_duration(),
            Some(Smoothing { window, stretch }) => stretch * (self.grid_duration() + window),
        }
    }

    /// (s, ṡ, s̈, s⃛) at `t` ∈ [0, duration]; outside, the state at the nearer end. s⃛ is 0
    /// on the grid law (its s̈ steps at the grid points).
    #[must_use]
    pub fn state(&self, t: f64) -> PathState {
        match self.smoothing {
            None => self.stages.state(t.clamp(0.0, self.grid_duration())),
            Some(Smoothing { window, stretch }) => {
                let t = t.clamp(0.0, self.duration()) / stretch - window / 2.0;
                let (a, b) = (t - window / 2.0, t + window / 2.0);
                let (sa, sb) = (self.stages.extended(a), self.stages.extended(b));
                let (ia, ib) = (self.stages.integral_at(a), self.stages.integral_at(b));
                let k = 1.0 / stretch;
                [
                    (ib - ia) / window,
                    k * (sb[0] - sa[0]) / window,
                    k * k * (sb[1] - sa[1]) / window,
                    k * k * k * (sb[2] - sa[2]) / window,
                ]
            }
        }
    }
}

impl Stages {
    fn stage_at(&self, t: f64) -> (usize, f64) {
        let n = self.u.len();
        let i = self.t[1..n].partition_point(|&x| x <= t);
        (i, t - self.t[i])
    }

    #[inline]
    fn on_stage(&self, i: usize, h: f64) -> [f64; 3] {
        let h = h.clamp(0.0, self.t[i + 1] - self.t[i]);
        let sd = self.sd[i] + self.u[i] * h;
        // The mean speed times the time: exact for constant u, and lands on sᵢ₊₁.
        let s = (self.s[i] + 0.5 * (self.sd[i] + sd) * h).clamp(self.s[i], self.s[i + 1]);
        [s, sd.max(0.0), self.u[i]]
    }

    fn state(&self, t: f64) -> PathState {
        let (i, h) = self.stage_at(t);
        let [s, sd, sdd] = self.on_stage(i, h);
        [s, sd, sdd, 0.0]
    }

    /// (s, ṡ, s̈) with s held at its ends outside [0, T] (at rest there: a smoothed law
    /// needs rest ends).
    fn extended(&self, t: f64) -> [f64; 3] {
        let end = self.t[self.t.len() - 1];
        if t <= 0.0 {
            [self.s[0], 0.0, 0.0]
        } else if t >= end {
            [self.s[self.s.len() - 1], 0.0, 0.0]
        } else {
            let (i, h) = self.stage_at(t);
            self.on_stage(i, h)
        }
    }

    /// ∫₀ᵗ s dt with s held at its ends outside [0, T].
    fn integral_at(&self, t: f64) -> f64 {
        let last = self.t.len() - 1;
        let end = self.t[last];
        if t <= 0.0 {
            t * self.s[0]
        } else if t >= end {
            self.integral[last] + (t - end) * self.s[last]
        } else {
            let (i, h) = self.stage_at(t);
            self.integral[i]
                + self.s[i] * h
                + self.sd[i] * h * h / 2.0
                + self.u[i] * h * h * h / 6.0
        }
    }
}
