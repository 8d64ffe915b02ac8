//! One stage's two-variable linear program, solved exactly.
//!
//! A stage [sᵢ, sᵢ₊₁] has two unknowns, the path acceleration u and the squared path speed x
//! at sᵢ, and constraints of the form lo ≤ α·u + β·x ≤ hi. Each constraint with α ≠ 0 bounds
//! u between two lines in x, ℓ(x) = c + d·x below and r(x) = e + f·x above; one with α = 0
//! bounds x alone. A speed x is feasible exactly when every lower line lies below every upper
//! line there, max ℓₚ(x) ≤ min r_q(x), that is when (dₚ − f_q)·x ≤ e_q − cₚ for every pair
//! (p, q): an intersection of half-lines, so the feasible speeds are an interval, found
//! exactly in O(pairs) without a general LP solver. At a given x, the feasible u are
//! [max ℓₚ(x), min r_q(x)].

use crate::bound::Bound;

/// What a constraint stands for: a limit, or the next stage's controllable set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) enum Tag {
    /// A limit of the problem.
    Limit(Bound),
    /// x + 2Δu inside the next grid point's controllable set.
    #[default]
    Next,
}

/// u ≥ c + d·x (a lower line) or u ≤ c + d·x (an upper line).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Line {
    pub c: f64,
    pub d: f64,
    pub tag: Tag,
}

impl Line {
    #[inline]
    fn at(&self, x: f64) -> f64 {
        self.c + self.d * x
    }
}

/// The constraints of one stage, as lines in u over x and bounds on x alone. The buffers are
/// reused from stage to stage.
#[derive(Debug, Default)]
pub(crate) struct Stage {
    pub lower: Vec<Line>,
    pub upper: Vec<Line>,
    /// The least x and what sets it.
    pub x_lo: (f64, Tag),
    /// The largest x and what sets it.
    pub x_hi: (f64, Tag),
}

/// A feasible interval of x, and what bounds it from above.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Interval {
    pub lo: f64,
    pub hi: f64,
    pub hi_tag: Tag,
}

/// Relative width within which an empty interval counts as one point (rounding).
const COLLAPSE: f64 = 1e-9;

impl Stage {
    /// Starts a stage whose x lies in [0, `x_max`].
    pub fn reset(&mut self, x_max: f64, x_max_tag: Tag) {
        self.lower.clear();
        self.upper.clear();
        self.x_lo = (0.0, Tag::Next);
        self.x_hi = (x_max, x_max_tag);
    }

    /// Adds lo ≤ α·u + β·x ≤ hi.
    #[inline]
    pub fn add(&mut self, alpha: f64, beta: f64, lo: f64, hi: f64, tag: Tag) {
        if alpha == 0.0 {
            // lo ≤ β·x ≤ hi bounds x alone (lo ≤ 0 ≤ hi holds for every limit here).
            if beta > 0.0 {
                self.bound_x_above(hi / beta, tag);
                self.bound_x_below(lo / beta, tag);
            } else if beta < 0.0 {
                self.bound_x_above(lo / beta, tag);
                self.bound_x_below(hi / beta, tag);
            }
            return;
        }
        let d = -beta / alpha;
        let (below, above) = if alpha > 0.0 { (lo, hi) } else { (hi, lo) };
        self.lower.push(Line {
            c: below / alpha,
            d,
            tag,
        });
        self.upper.push(Line {
            c: above / alpha,
            d,
            tag,
        });
    }

    fn bound_x_above(&mut self, x: f64, tag: Tag) {
        if x < self.x_hi.0 {
            self.x_hi = (x, tag);
        }
    }

    fn bound_x_below(&mut self, x: f64, tag: Tag) {
        if x > self.x_lo.0 {
            self.x_lo = (x, tag);
        }
    }

    /// The interval of x for which some u meets every constraint; `Err` with the tag that
    /// closed it when there is none.
    ///
    /// g(x) = max ℓₚ(x) − min r_q(x) is convex and piecewise linear, and the feasible x are
    /// where g ≤ 0. From each end of the x-range, Newton steps along the active pair of lines
    /// reach the nearest root exactly: each step lands on the root of the pair's line, which
    /// lies between the start and the root of g (g is above its tangents), and the active pair
    /// changes at most once per line, so the walk ends in a few steps.
    pub fn feasible_x(&self) -> Result<Interval, Tag> {
        let (x_lo, lo_tag) = self.x_lo;
        let (x_hi, hi_tag) = self.x_hi;
        if x_lo > x_hi {
            let scale = x_lo.abs().max(x_hi.abs());
            if x_lo - x_hi > COLLAPSE * scale + f64::MIN_POSITIVE {
                return Err(lo_tag);
            }
        }
        let (hi, hi_tag) = self.walk(x_hi, hi_tag, true)?;
        let (lo, _) = self.walk(x_lo.min(hi), lo_tag, false)?;
        Ok(Interval {
            lo: lo.min(hi).max(0.0),
            hi: hi.max(0.0),
            hi_tag,
        })
    }

    /// The active lower and upper lines at x and g(x).
    #[inline]
    fn active(&self, x: f64) -> (Option<&Line>, Option<&Line>, f64) {
        let (mut lower, mut lo) = (None, f64::NEG_INFINITY);
        for p in &self.lower {
            let v = p.at(x);
            if v > lo {
                lo = v;
                lower = Some(p);
            }
        }
        let (mut upper, mut hi) = (None, f64::INFINITY);
        for q in &self.upper {
            let v = q.at(x);
            if v < hi {
                hi = v;
                upper = Some(q);
            }
        }
        (lower, upper, lo - hi)
    }

    /// From `x` (the range's top when `down`, its bottom otherwise) to the nearest x where
    /// g ≤ 0, and what bounds it there.
    fn walk(&self, mut x: f64, mut tag: Tag, down: bool) -> Result<(f64, Tag), Tag> {
        // Each step changes the active pair; there are at most as many as lines.
        for _ in 0..=self.lower.len() + self.upper.len() + 2 {
            let (Some(p), Some(q), g) = self.active(x) else {
                return Ok((x, tag));
            };
            let scale =
                p.c.abs()
                    .max(q.c.abs())
                    .max((p.d * x).abs())
                    .max((q.d * x).abs());
            if g <= COLLAPSE * scale {
                return Ok((x, tag));
            }
            // g rises with slope dₚ − f_q along the pair; it must fall towards the root.
            let slope = p.d - q.d;
            if (down && slope <= 0.0) || (!down && slope >= 0.0) {
                return Err(pair_tag(p.tag, q.tag));
            }
            let next = (q.c - p.c) / slope;
            if (down && next >= x) || (!down && next <= x) {
                // Rounding: no progress is possible.
                return Ok((x, tag));
            }
            x = next;
            tag = pair_tag(p.tag, q.tag);
            if (down && x < self.x_lo.0) || (!down && x > self.x_hi.0) {
                return Err(tag);
            }
        }
        Ok((x, tag))
    }

    /// The largest u at `x` and the constraint that names it.
    ///
    /// Where the next set bounds u, a limit that binds as tightly (within rounding) is named
    /// instead: an acceleration limit as high, or the lower bound when the interval of u is
    /// one point (braking into the end at the acceleration limit is that limit's doing).
    pub fn largest_u(&self, x: f64) -> (f64, Tag) {
        let mut hi = f64::INFINITY;
        let mut hi_tag = Tag::Next;
        for q in &self.upper {
            let u = q.at(x);
            if u < hi {
                hi = u;
                hi_tag = q.tag;
            }
        }
        if hi_tag != Tag::Next {
            return (hi, hi_tag);
        }
        let near = COLLAPSE * hi.abs().max(f64::MIN_POSITIVE);
        let tight = |l: &&Line, value: f64| l.tag != Tag::Next && (value - hi).abs() <= near;
        if let Some(q) = self.upper.iter().find(|q| tight(q, q.at(x))) {
            return (hi, q.tag);
        }
        if let Some(p) = self.lower.iter().find(|p| tight(p, p.at(x))) {
            return (hi, p.tag);
        }
        (hi, hi_tag)
    }

    /// The least u at `x`.
    #[cfg(test)]
    pub fn least_u(&self, x: f64) -> f64 {
        self.lower
            .iter()
            .map(|p| p.at(x))
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// The limit of a pair, where one of them is a limit: the other may be the next stage.
fn pair_tag(p: Tag, q: Tag) -> Tag {
    match (p, q) {
        (Tag::Limit(_), _) => p,
        (Tag::Next, _) => q,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Brute force: the feasible x on a fine grid, each by the u-interval test.
    fn brute(stage: &Stage) -> Option<(f64, f64)> {
        let (x0, x1) = (stage.x_lo.0.max(0.0), stage.x_hi.0);
        let mut found: Option<(f64, f64)> = None;
        let steps = 200_000;
        for k in 0..=steps {
            let x = x0 + (x1 - x0) * k as f64 / steps as f64;
            let (hi, _) = stage.largest_u(x);
            if stage.least_u(x) <= hi {
                found = Some(found.map_or((x, x), |(a, _)| (a, x)));
            }
        }
        found
    }

    #[test]
    fn the_feasible_speeds_match_a_brute_force_search() {
        // Two joints' acceleration limits and a next-stage set, hand-made.
        let mut stage = Stage::default();
        stage.reset(4.0, Tag::Limit(Bound::Velocity { joint: 0 }));
        let acc0 = Tag::Limit(Bound::Acceleration { joint: 0 });
        let acc1 = Tag::Limit(Bound::Acceleration { joint: 1 });
        stage.add(0.8, 1.5, -2.0, 2.0, acc0);
        stage.add(-0.3, -0.7, -1.0, 1.0, acc1);
        stage.add(0.02, 1.0, 0.5, 1.2, Tag::Next);
        let exact = stage.feasible_x().unwrap();
        let (lo, hi) = brute(&stage).unwrap();
        let step = 4.0 / 200_000.0;
        assert!((exact.lo - lo).abs() <= step, "{exact:?} vs {lo}");
        assert!((exact.hi - hi).abs() <= step, "{exact:?} vs {hi}");
    }

    #[test]
    fn crossing_limits_leave_no_speed() {
        let mut stage = Stage::default();
        stage.reset(10.0, Tag::Next);
        let acc = Tag::Limit(Bound::Acceleration { joint: 0 });
        stage.add(1.0, 1.0, -1.0, 1.0, acc);
        // x + 2Δu must reach 5 with Δ = 0.01: u ≥ (5 − x)/0.02 while u ≤ 1 − x.
        stage.add(0.02, 1.0, 5.0, 6.0, Tag::Next);
        assert!(stage.feasible_x().is_ok());
        let mut tight = Stage::default();
        tight.reset(1.0, Tag::Next);
        tight.add(1.0, 1.0, -1.0, 1.0, acc);
        tight.add(0.02, 1.0, 5.0, 6.0, Tag::Next);
        assert_eq!(tight.feasible_x().unwrap_err(), acc);
    }
}
