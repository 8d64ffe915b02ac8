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
//!
//! Every constraint here is a band, lo ≤ α·u + β·x ≤ hi: its two lines share the slope
//! −β/α ([`Band`]). A limit's band is symmetric, −lim ≤ α·u + β·x ≤ lim, a width and a slope
//! ([`Limit`]); they do not depend on the next set, so the solver makes them once for both
//! passes, and the next set's band closes the stage.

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

/// The two lines of a constraint lo ≤ α·u + β·x ≤ hi with α ≠ 0: u ≥ `lower` + `slope`·x and
/// u ≤ `upper` + `slope`·x (the next set's).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Band {
    pub lower: f64,
    pub upper: f64,
    pub slope: f64,
}

impl Band {
    /// lo ≤ α·u + β·x ≤ hi, α ≠ 0.
    #[inline]
    pub fn new(alpha: f64, beta: f64, lo: f64, hi: f64) -> Self {
        let (below, above) = if alpha > 0.0 { (lo, hi) } else { (hi, lo) };
        Self {
            lower: below / alpha,
            upper: above / alpha,
            slope: -beta / alpha,
        }
    }
}

/// A limit's band, −lim ≤ α·u + β·x ≤ lim with α ≠ 0: u within `width` of `slope`·x. The
/// offsets of its lines are ∓lim/|α| exactly ([`Band::new`]'s, division being symmetric in
/// sign). A constraint with α = 0 bounds x alone and is [`Limit::NONE`] here, its bound on x
/// kept apart.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Limit {
    pub width: f64,
    pub slope: f64,
}

impl Limit {
    /// No constraint on u (its slope NaN): never an active line, nor counted as one.
    pub const NONE: Self = Self {
        width: f64::INFINITY,
        slope: f64::NAN,
    };

    /// −lim ≤ α·u + β·x ≤ lim, α ≠ 0.
    #[inline]
    pub fn new(alpha: f64, beta: f64, lim: f64) -> Self {
        Self {
            width: lim / alpha.abs(),
            slope: -beta / alpha,
        }
    }

    /// As a [`Band`].
    #[inline]
    fn band(self) -> Band {
        Band {
            lower: -self.width,
            upper: self.width,
            slope: self.slope,
        }
    }

    /// Whether it bounds u.
    #[inline]
    fn is_line(&self) -> bool {
        !self.slope.is_nan()
    }
}

/// The least and largest x that −lim ≤ β·x ≤ lim allows alone (lo ≤ 0 ≤ hi), as updates of
/// `x_lo` and `x_hi`: a bound replaces one it tightens.
pub(crate) fn bound_x(
    beta: f64,
    lo: f64,
    hi: f64,
    tag: Tag,
    x_lo: &mut (f64, Tag),
    x_hi: &mut (f64, Tag),
) {
    let (above, below) = if beta > 0.0 {
        (hi / beta, lo / beta)
    } else if beta < 0.0 {
        (lo / beta, hi / beta)
    } else {
        return;
    };
    if above < x_hi.0 {
        *x_hi = (above, tag);
    }
    if below > x_lo.0 {
        *x_lo = (below, tag);
    }
}

/// The larger of two values, NaN ignored (as [`f64::max`], in fewer instructions).
#[inline]
fn larger(a: f64, b: f64) -> f64 {
    if b > a || a.is_nan() { b } else { a }
}

/// The constraints of one stage: its limit bands (`limits[k]` standing for `tags[k]`), the
/// next set's band and the bounds on x alone.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Stage<'a> {
    pub limits: &'a [Limit],
    pub tags: &'a [Tag],
    /// x + 2Δu inside the next set.
    pub next: Band,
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

impl Stage<'_> {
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
        // Each step changes the active pair; there are at most as many as lines.
        let lines = self.limits.iter().filter(|b| b.is_line()).count() + 1;
        let steps = 2 * lines + 2;
        let (hi, hi_tag) = self.walk(x_hi, hi_tag, true, steps)?;
        let (lo, _) = self.walk(x_lo.min(hi), lo_tag, false, steps)?;
        Ok(Interval {
            lo: lo.min(hi).max(0.0),
            hi: hi.max(0.0),
            hi_tag,
        })
    }

    /// Band k in order, the next set's last.
    #[inline]
    fn band(&self, k: usize) -> Band {
        self.limits.get(k).map_or(self.next, |limit| limit.band())
    }

    /// What band k stands for.
    #[inline]
    fn tag(&self, k: usize) -> Tag {
        self.tags.get(k).copied().unwrap_or(Tag::Next)
    }

    /// The limit of the pair of bands (p, q), where one of them is a limit: the other may be
    /// the next set.
    #[inline]
    fn pair_tag(&self, (p, q): (usize, usize)) -> Tag {
        match self.tag(p) {
            Tag::Next => self.tag(q),
            limit => limit,
        }
    }

    /// The bands of the active lower and upper lines at x (the first of equals) and g(x);
    /// `None` when no line is active (x not finite).
    #[inline]
    fn active(&self, x: f64) -> Option<(usize, usize, f64)> {
        let (mut lower, mut lo) = (usize::MAX, f64::NEG_INFINITY);
        let (mut upper, mut hi) = (usize::MAX, f64::INFINITY);
        for (k, limit) in self.limits.iter().enumerate() {
            let dx = limit.slope * x;
            // −w + dx, exactly.
            let (v, w) = (dx - limit.width, limit.width + dx);
            if v > lo {
                (lo, lower) = (v, k);
            }
            if w < hi {
                (hi, upper) = (w, k);
            }
        }
        let dx = self.next.slope * x;
        let (v, w) = (self.next.lower + dx, self.next.upper + dx);
        if v > lo {
            (lo, lower) = (v, self.limits.len());
        }
        if w < hi {
            (hi, upper) = (w, self.limits.len());
        }
        (lower != usize::MAX && upper != usize::MAX).then_some((lower, upper, lo - hi))
    }

    /// From `x` (the range's top when `down`, its bottom otherwise) to the nearest x where
    /// g ≤ 0 in at most `steps` steps, and what bounds it there (`tag` where it does not
    /// move).
    fn walk(&self, mut x: f64, tag: Tag, down: bool, steps: usize) -> Result<(f64, Tag), Tag> {
        let mut pair = None;
        let at = |x: f64, pair: Option<(usize, usize)>| (x, pair.map_or(tag, |p| self.pair_tag(p)));
        for _ in 0..=steps {
            let Some((k_p, k_q, g)) = self.active(x) else {
                return Ok(at(x, pair));
            };
            let (p, q) = (self.band(k_p), self.band(k_q));
            let (p_c, q_c) = (p.lower, q.upper);
            let scale = larger(
                larger(p_c.abs(), q_c.abs()),
                larger((p.slope * x).abs(), (q.slope * x).abs()),
            );
            if g <= COLLAPSE * scale {
                return Ok(at(x, pair));
            }
            // g rises with slope dₚ − f_q along the pair; it must fall towards the root.
            let slope = p.slope - q.slope;
            if (down && slope <= 0.0) || (!down && slope >= 0.0) {
                return Err(self.pair_tag((k_p, k_q)));
            }
            let next = (q_c - p_c) / slope;
            if (down && next >= x) || (!down && next <= x) {
                // Rounding: no progress is possible.
                return Ok(at(x, pair));
            }
            x = next;
            pair = Some((k_p, k_q));
            if (down && x < self.x_lo.0) || (!down && x > self.x_hi.0) {
                return Err(self.pair_tag((k_p, k_q)));
            }
        }
        Ok(at(x, pair))
    }

    /// The largest u at `x` and the constraint that names it.
    ///
    /// Where the next set bounds u, a limit that binds as tightly (within rounding) is named
    /// instead: an acceleration limit as high, or the lower bound when the interval of u is
    /// one point (braking into the end at the acceleration limit is that limit's doing).
    pub fn largest_u(&self, x: f64) -> (f64, Tag) {
        let (mut hi, mut upper) = (f64::INFINITY, usize::MAX);
        let mut keep = |k: usize, band: Band| {
            let u = band.upper + band.slope * x;
            if u < hi {
                (hi, upper) = (u, k);
            }
        };
        for (k, limit) in self.limits.iter().enumerate() {
            keep(k, limit.band());
        }
        keep(self.limits.len(), self.next);
        let hi_tag = self.tag(upper);
        if hi_tag != Tag::Next {
            return (hi, hi_tag);
        }
        let near = COLLAPSE * hi.abs().max(f64::MIN_POSITIVE);
        let tight = |side: fn(&Band) -> f64| {
            self.limits
                .iter()
                .zip(self.tags)
                .find(|(limit, tag)| {
                    let band = limit.band();
                    **tag != Tag::Next && (side(&band) + band.slope * x - hi).abs() <= near
                })
                .map(|(_, &tag)| tag)
        };
        if let Some(tag) = tight(|b| b.upper).or_else(|| tight(|b| b.lower)) {
            return (hi, tag);
        }
        (hi, hi_tag)
    }

    /// The least u at `x`.
    #[cfg(test)]
    pub fn least_u(&self, x: f64) -> f64 {
        self.limits
            .iter()
            .map(|l| l.band())
            .chain([self.next])
            .map(|b| b.lower + b.slope * x)
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Brute force: the feasible x on a fine grid, each by the u-interval test.
    fn brute(stage: &Stage<'_>) -> Option<(f64, f64)> {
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

    const ACC0: Tag = Tag::Limit(Bound::Acceleration { joint: 0 });
    const ACC1: Tag = Tag::Limit(Bound::Acceleration { joint: 1 });

    #[test]
    fn the_feasible_speeds_match_a_brute_force_search() {
        // Two joints' acceleration limits and a next-stage set, hand-made.
        let limits = [Limit::new(0.8, 1.5, 2.0), Limit::new(-0.3, -0.7, 1.0)];
        let stage = Stage {
            limits: &limits,
            tags: &[ACC0, ACC1],
            next: Band::new(0.02, 1.0, 0.5, 1.2),
            x_lo: (0.0, Tag::Next),
            x_hi: (4.0, Tag::Limit(Bound::Velocity { joint: 0 })),
        };
        let exact = stage.feasible_x().unwrap();
        let (lo, hi) = brute(&stage).unwrap();
        let step = 4.0 / 200_000.0;
        assert!((exact.lo - lo).abs() <= step, "{exact:?} vs {lo}");
        assert!((exact.hi - hi).abs() <= step, "{exact:?} vs {hi}");
    }

    #[test]
    fn crossing_limits_leave_no_speed() {
        let limits = [Limit::new(1.0, 1.0, 1.0)];
        // x + 2Δu must reach 5 with Δ = 0.01: u ≥ (5 − x)/0.02 while u ≤ 1 − x.
        let stage = Stage {
            limits: &limits,
            tags: &[ACC0],
            next: Band::new(0.02, 1.0, 5.0, 6.0),
            x_lo: (0.0, Tag::Next),
            x_hi: (10.0, Tag::Next),
        };
        assert!(stage.feasible_x().is_ok());
        let tight = Stage {
            x_hi: (1.0, Tag::Next),
            ..stage
        };
        assert_eq!(tight.feasible_x().unwrap_err(), ACC0);
    }

    #[test]
    fn a_limit_is_its_band() {
        // −2 ≤ −0.5u + 3x ≤ 2: u between (3x − 2)/0.5 and (3x + 2)/0.5.
        let limit = Limit::new(-0.5, 3.0, 2.0);
        assert_eq!(limit.band(), Band::new(-0.5, 3.0, -2.0, 2.0));
        assert_eq!((limit.width, limit.slope), (4.0, 6.0));
        assert!(!Limit::NONE.is_line());
    }
}
