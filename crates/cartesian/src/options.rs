//! The tolerances and settings of the approximation.

use crate::error::{CartesianError, positive};

/// What the approximation must achieve. All five are required: the thesis states none, and
/// each depends on the scale of the path and the precision of the task.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// ε1 of the segmentation (eq 18): the largest change of curvature within a segment,
    /// 1/m.
    pub curvature: f64,
    /// E of eq (17): the relative area error 1 − A(polygon)/A(circle) the polygon of each
    /// segment may have; in (0, 1). Gives N* and θ* = π/N*.
    pub polygon_area: f64,
    /// ε2 of the line search: a line is accepted when |θ* − θ| < ε2, rad.
    pub angle: f64,
    /// δp_max: the largest position deviation of the joint-space interpolation from the
    /// path, metres.
    pub position: f64,
    /// δr_max: the largest orientation deviation (the angle of the rotation between the two
    /// orientations), rad. Ignored for arms that do not control orientation.
    pub orientation: f64,
}

impl Tolerances {
    /// Checks every tolerance: positive and finite, the area tolerance below 1.
    ///
    /// # Errors
    /// The first tolerance that is not.
    pub fn check(&self) -> Result<(), CartesianError> {
        positive("curvature tolerance", self.curvature)?;
        positive("polygon area tolerance", self.polygon_area)?;
        if self.polygon_area >= 1.0 {
            return Err(CartesianError::OutOfRange {
                name: "polygon area tolerance",
                requirement: "below 1",
                value: self.polygon_area,
            });
        }
        positive("angle tolerance", self.angle)?;
        positive("position tolerance", self.position)?;
        positive("orientation tolerance", self.orientation)?;
        Ok(())
    }
}

/// Most interior samples per knot interval the dense measure takes.
pub const MAX_DENSE_SAMPLES: usize = 1_000_000;

/// Most knots any table may have (also the cap of [`uniform_knots`](crate::uniform_knots)).
pub const MAX_KNOTS: usize = 100_000_000;

/// How the knots are checked against the tolerances.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum KnotCheck {
    /// The thesis's section 3.4: only the joint-space midpoint of each interval is checked.
    /// The dense deviation is still measured and reported, so an underestimate shows.
    Midpoint,
    /// The thesis's procedure, then every interval whose densely sampled deviation exceeds a
    /// bound is halved until none does: the tolerance holds at every sampled instant.
    #[default]
    Dense,
}

/// Where the knot search of section 3.4 moves the right end of an interval whose midpoint
/// test fails.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum KnotSearch {
    /// To the middle: the thesis's bisection.
    #[default]
    Bisection,
    /// By the step the deviation's growth predicts: the midpoint deviation grows as the
    /// square of the interval, so the interval is scaled by 0.9·√(bound/deviation) (within
    /// [0.1, 0.95]). Intervals end up just inside the bound instead of anywhere from a
    /// quarter of it, so fewer knots meet the same tolerance.
    Scaled,
}

/// How the algorithm runs. [`Settings::default`] is the thesis's df = 2 with caps that no
/// reasonable input reaches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// df: the segmentation steps forward by (tg − ts)/df and back by a df-th of that; the
    /// line search steps forward by (Tf − T0)/df and back to T0 + (Tf − T0)/df. At least 2
    /// (the thesis: "usually 2").
    pub divisor: u32,
    /// Cap on the line search's iterations per line; when hit, the longest line found whose
    /// angle is below θ* is kept and the line is flagged in the report.
    pub max_line_iterations: usize,
    /// Where the knot search moves a failed interval's right end.
    pub search: KnotSearch,
    /// Cap on the halvings of one knot interval; when hit, the interval is kept and reported
    /// as unmet.
    pub max_bisections: u32,
    /// Interior samples per knot interval of the dense deviation measure (odd numbers include
    /// the midpoint).
    pub dense_samples: usize,
    /// Midpoint only (the thesis) or dense (guaranteed at the samples).
    pub check: KnotCheck,
    /// Cap on the number of knots.
    pub max_knots: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            divisor: 2,
            max_line_iterations: 64,
            search: KnotSearch::Bisection,
            max_bisections: 30,
            dense_samples: 7,
            check: KnotCheck::Dense,
            max_knots: 100_000,
        }
    }
}

impl Settings {
    /// Checks the settings.
    ///
    /// # Errors
    /// A divisor below 2, a zero cap, more than [`MAX_DENSE_SAMPLES`] samples or a knot cap
    /// above [`MAX_KNOTS`].
    pub fn check(&self) -> Result<(), CartesianError> {
        let checks = [
            ("divisor df", self.divisor as usize, 2),
            ("max_line_iterations", self.max_line_iterations, 1),
            ("max_bisections", self.max_bisections as usize, 1),
            ("dense_samples", self.dense_samples, 1),
            ("max_knots", self.max_knots, 2),
        ];
        if self.dense_samples > MAX_DENSE_SAMPLES {
            return Err(CartesianError::OutOfRange {
                name: "dense_samples",
                requirement: "at most MAX_DENSE_SAMPLES (1e6)",
                value: self.dense_samples as f64,
            });
        }
        if self.max_knots > MAX_KNOTS {
            return Err(CartesianError::OutOfRange {
                name: "max_knots",
                requirement: "at most MAX_KNOTS (1e8)",
                value: self.max_knots as f64,
            });
        }
        for (name, value, least) in checks {
            if value < least {
                return Err(CartesianError::OutOfRange {
                    name,
                    requirement: if least == 1 {
                        "at least 1"
                    } else {
                        "at least 2"
                    },
                    value: value as f64,
                });
            }
        }
        Ok(())
    }
}
