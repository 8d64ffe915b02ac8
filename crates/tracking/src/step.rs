//! One step time of one joint: the thesis's step choice ([`choose_step`]) and the motor's step
//! generator, which keeps the target within the pulse-rate and acceleration limits.
//!
//! The step generator is a position x (steps, fractional) moving at a rate v held over each
//! step time Δt, with |v| ≤ the top step rate at that period and |Δv| ≤ a·Δt between step
//! times (a the maximum step acceleration). When the profile's next position is reachable, x
//! lands on it. When it is not, a [`Limit`] binds and v goes as far as the window allows
//! towards feed ± min(√(a·|lag|), |lag|/Δt): the profile's rate over the step time plus a
//! catch-up term that closes the lag braking at a/2 (no look-ahead: a target that brakes
//! harder than that while the motor lags is overshot). The shaft then takes
//! [`choose_step`] towards x. docs/tracking.md derives the model and its guarantee.
//!
//! Positions here are in steps of the motor (joint angle / resolution), rates in steps/s.

/// Steps 3 and 4 of the thesis's tracking algorithm (section 4.2): from the shaft at `shaft`
/// steps, which of "n pulses one way", "n pulses the other way" and "no step" comes closest to
/// `target` (in steps)?
///
/// n is the distance in steps rounded half up to whole pulses, and at most `max_pulses` (the
/// pulses the motor can give in one step time). The option with the least squared distance to
/// the target wins; a tie keeps the shaft where it is. The result is the new shaft position
/// (saturating at the ends of `i64`), so the pulses issued are `result − shaft`.
///
/// ```
/// use knotpath_tracking::choose_step;
/// assert_eq!(choose_step(10, 12.4, 5), 12); // two pulses forward
/// assert_eq!(choose_step(10, 12.4, 1), 11); // the motor gives one per step time
/// assert_eq!(choose_step(10, 9.6, 5), 10); // closer without a step
/// assert_eq!(choose_step(10, 9.5, 5), 10); // a tie keeps the shaft
/// assert_eq!(choose_step(0, 1e200, 5), 5); // as far as the motor goes
/// ```
#[must_use]
#[inline]
pub fn choose_step(shaft: i64, target: f64, max_pulses: u32) -> i64 {
    let distance = target - shaft as f64;
    let length = distance.abs();
    // With the target at L = |distance| on the forward side and n >= 0 pulses, the squared
    // misses are (n − L)² one way, (n + L)² the other way and L² for no step. The other way
    // never beats staying ((n + L)² >= L²), and one way beats it exactly when (n − L)² < L²,
    // that is 0 < n < 2L. Compared in that form the rule is exact at any magnitude, where the
    // squares would overflow or round.
    if length <= 0.5 || length.is_nan() {
        // n = 0, or n = 1 tied with staying (or a NaN target): no step. The common case.
        return shaft;
    }
    // Rounded half up by truncation (one instruction where `round` is a library call).
    let pulses = (length + 0.5).min(f64::from(max_pulses)) as i64;
    if pulses > 0 && (pulses as f64) < 2.0 * length {
        if distance < 0.0 {
            shaft.saturating_sub(pulses)
        } else {
            shaft.saturating_add(pulses)
        }
    } else {
        shaft
    }
}

/// Which motor limit kept the step generator from reaching the profile's next position.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Limit {
    /// The step rate would have exceeded the maximum pulse rate (or top speed).
    Rate,
    /// The step rate would have changed faster than the maximum acceleration.
    Acceleration,
}

/// The motor's step generator: a position x (steps, fractional) that moves at a rate v held
/// over each step time, with |v| ≤ the maximum step rate and |Δv| ≤ the maximum step
/// acceleration · Δt from one step time to the next. The shaft follows x step by step through
/// [`choose_step`].
///
/// When the profile's next position is reachable, x lands on it exactly. When it is not, the
/// rate goes as far towards it as the limits allow, aiming at v = profile rate ± √(a·|lag|),
/// the speed from which the lag can still close at half the acceleration. A motor that has
/// fallen behind a target that holds its speed (or stands still) so catches up without
/// overshooting. The law does not look ahead: a target that brakes harder than a/2 while the
/// motor lags is overshot.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Ramp {
    /// x, steps.
    pub(crate) position: f64,
    /// v, steps/s, held over the last step time.
    pub(crate) rate: f64,
    max_rate: f64,
    max_acceleration: f64,
    period: f64,
    per_period: f64,
}

impl Ramp {
    /// At rest at `position` steps.
    pub(crate) fn at_rest(
        position: f64,
        max_rate: f64,
        max_acceleration: f64,
        period: f64,
    ) -> Self {
        Self {
            position,
            rate: 0.0,
            max_rate,
            max_acceleration,
            period,
            per_period: 1.0 / period,
        }
    }

    /// One step time: the profile was at `from` steps at the last step time and is at `to` at
    /// the next. Moves x and returns the limit that bound, if one did.
    #[inline]
    pub(crate) fn advance(&mut self, from: f64, to: f64) -> Option<Limit> {
        let (dt, per_dt) = (self.period, self.per_period);
        let change = self.max_acceleration * dt;
        let (up, down) = (self.rate + change, self.rate - change);
        // Plain comparisons (one instruction each): every input here is finite.
        let high = if up < self.max_rate {
            up
        } else {
            self.max_rate
        };
        let low = if down > -self.max_rate {
            down
        } else {
            -self.max_rate
        };
        let exact = (to - self.position) * per_dt;
        // Rounding of the position difference, so a profile exactly at a limit still counts
        // as followed.
        let slack = 8.0 * f64::EPSILON * (to.abs() + self.position.abs() + 1.0) * per_dt;
        if exact <= high + slack && exact >= low - slack {
            // Within the slack of a limit the rate is held at the limit, so that rounding
            // never carries an excess into the next step time.
            self.rate = if exact > high {
                high
            } else if exact < low {
                low
            } else {
                exact
            };
            self.position = to;
            return None;
        }
        let limit = if exact > high {
            if up <= self.max_rate {
                Limit::Acceleration
            } else {
                Limit::Rate
            }
        } else if down >= -self.max_rate {
            Limit::Acceleration
        } else {
            Limit::Rate
        };
        let feed = (to - from) * per_dt;
        let lag = from - self.position;
        let rate = catch_up_rate(feed, lag, self.max_acceleration, per_dt, low, high);
        self.rate = rate;
        self.position += rate * dt;
        Some(limit)
    }
}

/// The catch-up rate feed ± min(√(a·|lag|), |lag|/Δt) (the sign of the lag), clamped to
/// [low, high].
///
/// The clamp is decided on squares, so the square root (the slowest operation of the step
/// time, and on the chain from one step time's position to the next) is taken only when the
/// rate lands inside the window.
#[inline]
fn catch_up_rate(feed: f64, lag: f64, acceleration: f64, per_dt: f64, low: f64, high: f64) -> f64 {
    let size = lag.abs();
    let deadbeat = size * per_dt;
    let braking_square = acceleration * size;
    let square = if braking_square < deadbeat * deadbeat {
        braking_square
    } else {
        deadbeat * deadbeat
    };
    // Room for the catch-up term c >= 0 on the side of the lag (beyond it the rate saturates
    // there) and on the other side (below it the rate saturates at the other limit).
    let (ahead, behind, ahead_limit, behind_limit) = if lag >= 0.0 {
        (high - feed, low - feed, high, low)
    } else {
        (feed - low, feed - high, low, high)
    };
    if ahead < 0.0 || square > ahead * ahead {
        ahead_limit
    } else if behind > 0.0 && square < behind * behind {
        behind_limit
    } else {
        feed + square.sqrt().copysign(lag)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The choice is the best whole step within the cap (brute force over every reachable
    /// step), and a tie with staying keeps the shaft.
    #[test]
    fn choice_is_the_nearest_step_within_the_cap() {
        for shaft in [-7_i64, 0, 3] {
            for k in -400..=400 {
                let target = shaft as f64 + f64::from(k) * 0.0125;
                for cap in [1_u32, 2, 10] {
                    let chosen = choose_step(shaft, target, cap);
                    let reach = i64::from(cap);
                    assert!(
                        (chosen - shaft).abs() <= reach,
                        "target {target}, cap {cap}"
                    );
                    let best = (shaft - reach..=shaft + reach)
                        .map(|m| (m as f64 - target).abs())
                        .fold(f64::INFINITY, f64::min);
                    assert_eq!(
                        (chosen as f64 - target).abs(),
                        best,
                        "target {target}, cap {cap}"
                    );
                    if (target - shaft as f64).abs() <= 0.5 {
                        assert_eq!(chosen, shaft, "target {target}");
                    }
                }
            }
        }
        assert_eq!(choose_step(4, f64::NAN, 3), 4);
    }

    /// The squares-first clamp gives the direct formula's rate: clamp(feed ± min(√(a|lag|),
    /// |lag|/Δt), low, high), over a grid of lags, feeds and windows.
    #[test]
    fn catch_up_rate_is_the_clamped_formula() {
        let (a, per_dt) = (1110.0, 2.0e4);
        let mut checked = 0;
        for lag in [
            -300.0, -5.0, -0.3, -1e-7, -1e-12, 0.0, 1e-12, 1e-7, 0.3, 5.0, 300.0,
        ] {
            for feed in [-500.0, -30.0, -0.01, 0.0, 0.02, 40.0, 600.0] {
                for (low, high) in [(-20.0, -19.9), (-0.05, 0.05), (10.0, 10.1), (-1e4, 1e4)] {
                    let c = (a * f64::abs(lag)).sqrt().min(f64::abs(lag) * per_dt);
                    let direct = (feed + c.copysign(lag)).clamp(low, high);
                    let fast = catch_up_rate(feed, lag, a, per_dt, low, high);
                    let scale = 1.0 + direct.abs();
                    assert!(
                        (fast - direct).abs() <= 1e-12 * scale,
                        "{lag} {feed} {low} {high}: {fast} vs {direct}"
                    );
                    checked += 1;
                }
            }
        }
        assert_eq!(checked, 11 * 7 * 4);
    }

    /// A reachable position is met exactly; an unreachable one moves the rate by at most
    /// a·Δt, never past the maximum rate, and names the limit.
    #[test]
    fn ramp_meets_reachable_positions_and_names_the_binding_limit() {
        let mut ramp = Ramp::at_rest(0.0, 100.0, 1000.0, 0.01);
        // Reachable: 0.05 steps in 0.01 s is 5 steps/s, a change of 5 <= 1000·0.01 = 10.
        assert_eq!(ramp.advance(0.0, 0.05), None);
        assert_eq!(ramp.position, 0.05);
        // A jump to 10 steps: the rate may rise by 10 steps/s only.
        assert_eq!(ramp.advance(0.05, 10.0), Some(Limit::Acceleration));
        assert!((ramp.rate - 15.0).abs() < 1e-12);
        // Near the top rate the rate limit binds.
        let mut fast = Ramp::at_rest(0.0, 100.0, 1000.0, 0.01);
        fast.rate = 95.0;
        assert_eq!(fast.advance(0.0, 10.0), Some(Limit::Rate));
        assert_eq!(fast.rate, 100.0);
        // And in reverse.
        fast.rate = -95.0;
        fast.position = 0.0;
        assert_eq!(fast.advance(0.0, -10.0), Some(Limit::Rate));
        assert_eq!(fast.rate, -100.0);
        assert_eq!(fast.advance(-1.0, 5.0), Some(Limit::Acceleration));
        assert!((fast.rate + 90.0).abs() < 1e-12);
    }
}
