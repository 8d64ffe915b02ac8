//! [`TimingOptions`], [`Discretization`] and the extra [`SpeedLimit`]s of a problem.

/// The most grid points a problem may ask for (10⁷): the solver keeps a few numbers per
/// point and joint.
pub const MAX_GRID_POINTS: usize = 10_000_000;

/// How the constraints of a stage [sᵢ, sᵢ₊₁] are imposed on its path acceleration uᵢ and
/// squared path speed xᵢ (Pham and Pham 2018, section 3.3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "kebab-case")
)]
pub enum Discretization {
    /// At sᵢ with (uᵢ, xᵢ) and at sᵢ₊₁ with (uᵢ, xᵢ + 2Δᵢuᵢ): both ends of every stage
    /// (the default, and toppra's).
    #[default]
    Interpolation,
    /// At sᵢ with (uᵢ, xᵢ) only.
    Collocation,
}

/// How to time-scale a path.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(default, deny_unknown_fields)
)]
pub struct TimingOptions {
    /// Grid points s₀ = 0 < s₁ < … < s_N = 1, evenly spaced, both ends included (default
    /// 1000, at least 2, at most [`MAX_GRID_POINTS`]).
    pub grid_points: usize,
    /// The path's pace at the start, dτ/dt, τ the path's own clock: 0 (the default) starts at
    /// rest, 1 at the path's own speed.
    pub start_rate: f64,
    /// The path's pace at the end, dτ/dt (0, rest, by default).
    pub end_rate: f64,
    /// How each stage's constraints are imposed (interpolation by default).
    pub discretization: Discretization,
    /// Instants per stage, both ends included, at which the result is checked against the
    /// limits (default 5; 0 checks nothing and refines nothing: the plain TOPP-RA result).
    pub check_samples: usize,
    /// How far, relative to a limit, a checked instant may exceed it (default 1e-6).
    pub slack: f64,
    /// Refinement rounds at most (default 12): each tightens the limits at the ends of the
    /// stages where the check found an excess beyond the slack, and solves again.
    pub max_rounds: usize,
    /// Per joint, the largest |d³q/dt³|, rad/s³ (default none: the plain time-optimal law,
    /// whose acceleration steps at grid points). Given, the time law is smoothed until every
    /// joint's jerk is within its limit; the motion must then start and end at rest.
    pub jerk_limits: Option<Vec<f64>>,
}

impl Default for TimingOptions {
    fn default() -> Self {
        Self {
            grid_points: 1000,
            start_rate: 0.0,
            end_rate: 0.0,
            discretization: Discretization::Interpolation,
            check_samples: 5,
            slack: 1e-6,
            max_rounds: 12,
            jerk_limits: None,
        }
    }
}

/// An extra speed limit along the path, such as the tool's: |ṗ| ≤ `limit`, where
/// `rate(τ)` = |dp/dτ| is the quantity's rate when the path runs at its own pace, at its own
/// time τ (for the tool, its speed along the Cartesian path's own time law).
///
/// ```
/// use knotpath_timing::SpeedLimit;
/// let tool_rate = |_tau: f64| 0.5; // m/s at the path's own pace
/// let limit = SpeedLimit { limit: 0.25, rate: &tool_rate };
/// assert_eq!((limit.rate)(0.0), 0.5);
/// ```
#[derive(Clone, Copy)]
pub struct SpeedLimit<'a> {
    /// The largest speed, in the quantity's unit per s.
    pub limit: f64,
    /// The quantity's rate at the path's own pace, at the path's own time.
    pub rate: &'a dyn Fn(f64) -> f64,
}

impl std::fmt::Debug for SpeedLimit<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SpeedLimit")
            .field("limit", &self.limit)
            .finish_non_exhaustive()
    }
}
