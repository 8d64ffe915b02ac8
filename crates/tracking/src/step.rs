//! One step time of one joint: the thesis's step choice ([`choose_step`]) and the motor's step
//! generator, which keeps the target within the pulse-rate and acceleration limits.
//!
//! The step generator is a position x (steps, fractional) moving at a rate v held over each
//! step time Δt, with |v| ≤ the top step rate at that period and |Δv| ≤ a·Δt between step
//! times (a the maximum step acceleration). When the profile's next position is reachable, x
//! lands on it. When it is not, a [`Limit`] binds and v goes as far as the window allows
//! towards feed ± min(√(a·|lag|), |lag|/Δt): the profile's rate over the step time plus a
//! catch-up term that closes the lag braking at a/2. A look-ahead then caps the speed so that
//! braking at a from the next step time would not carry x past the profile's position at the
//! end of that braking (read from the profile ahead, see [`crate::TrackingSettings::look_ahead`]):
//! a target that comes to rest within the look-ahead is not overshot. The shaft then takes
//! [`choose_step`] towards x. docs/tracking.md derives the model and its guarantees.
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
/// overshooting. The look-ahead ([`Ahead`], [`look_ahead_rate`]) then slows that rate so that
/// the motor, braking at a, would stop short of where the profile is when it has stopped: a
/// target that brakes harder than a/2 while the motor lags, and comes to rest within the
/// look-ahead, is not overshot. A reachable profile is left too, but only where the reading
/// proves it beyond the acceleration limit ahead ([`profile_can_reach`]), so a profile within
/// the limits is followed exactly as without the look-ahead.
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

/// The profile's position ahead, for the look-ahead of one step time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Horizon {
    /// The profile's position there, steps; NaN for no look-ahead (none asked for, or a
    /// reading that is not a usable number).
    pub(crate) position: f64,
    /// How many step times after the next step time.
    pub(crate) steps: f64,
    /// Whether the reading is at the last step time: the tracked span ends there, and every
    /// profile has reached its held end position, so the motor must be able to stop short of
    /// it however long that takes.
    pub(crate) at_end: bool,
}

impl Horizon {
    /// No look-ahead.
    #[cfg(test)]
    pub(crate) const NONE: Self = Self {
        position: f64::NAN,
        steps: 0.0,
        at_end: false,
    };
}

/// Where the step generator reads the profile ahead.
pub(crate) trait Ahead {
    /// The profile's position at a step time after `next` (the step time the generator is
    /// moving x to) that lies at least the braking time from `speed` steps/s later (the
    /// fastest the generator may move over this step time), within the look-ahead's cap and
    /// the tracked span; [`Horizon::position`] NaN for none. Called at every step time, with
    /// `next` counting up by one, and `speed` changing by at most a·Δt between calls.
    fn horizon(&mut self, next: usize, speed: f64) -> Horizon;
}

/// No look-ahead: the step generator of the catch-up law alone.
#[cfg(test)]
#[derive(Debug, Clone, Copy)]
pub(crate) struct NoLookAhead;

#[cfg(test)]
impl Ahead for NoLookAhead {
    #[inline]
    fn horizon(&mut self, _next: usize, _speed: f64) -> Horizon {
        Horizon::NONE
    }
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

    /// One step time, to step time `next`: the profile was at `from` steps at the last step
    /// time and is at `to` at the next. Moves x and returns the limit that bound, if one did
    /// (an acceleration limit also where the reading through `ahead` proves the profile beyond
    /// the acceleration limit further on, and x leaves it).
    #[inline]
    pub(crate) fn advance(
        &mut self,
        from: f64,
        to: f64,
        next: usize,
        ahead: &mut impl Ahead,
    ) -> Option<Limit> {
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
        let feed = (to - from) * per_dt;
        let speed = if high > -low { high } else { -low };
        let horizon = ahead.horizon(next, speed);
        let reachable = exact <= high + slack && exact >= low - slack;
        // A profile that no motor within the acceleration limit could follow to the reading
        // ahead is not followed onto that course: the motor leaves it now, braking in time.
        if reachable && profile_can_reach(to, feed, horizon, self.max_acceleration, dt) {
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
        let limit = if reachable {
            Limit::Acceleration
        } else if exact > high {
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
        let lag = from - self.position;
        let mut rate = catch_up_rate(feed, lag, self.max_acceleration, per_dt, low, high);
        if !horizon.position.is_nan() {
            let braking = if horizon.at_end {
                f64::INFINITY
            } else {
                horizon.steps * dt
            };
            rate = look_ahead_rate(
                rate,
                horizon.position - self.position,
                self.max_acceleration,
                dt,
                braking,
                low,
                high,
            );
        }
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

/// Whether a motor that moves at `speed` steps/s (≥ 0) over the step time `dt` and then brakes
/// at `acceleration` covers at most `room` steps within `horizon` s after it: speed·Δt plus
/// the braking curve's reach, speed²/(2a) if it stops within the horizon, speed·H − a·H²/2 if
/// not. The continuous braking curve bounds the step generator's own (its rate is held over a
/// step time after it drops, so it covers less ground). Without a division: the test is on
/// the chain from one step time's position to the next.
#[inline]
fn stops_within(speed: f64, room: f64, acceleration: f64, dt: f64, horizon: f64) -> bool {
    let stop = acceleration * horizon;
    if speed <= stop {
        2.0 * acceleration * (room - speed * dt) >= speed * speed
    } else {
        (speed - 0.5 * stop) * horizon + speed * dt <= room
    }
}

/// The sign bit of an f64.
const SIGN: u64 = 1 << 63;

/// Whether a profile within the acceleration limit `acceleration` (steps/s²) could be at the
/// reading `horizon` ahead, from `to` (its position at the next step time, steps) and `feed`
/// (its mean rate over the step time before, steps/s); true without a reading.
///
/// With |q̈| ≤ a the profile's velocity at the next step time is at least feed − a·Δt/2 (the
/// mean of q̇ over the step time is feed), and from there q(t + τ) ≥ q(t) + q̇(t)·τ − a·τ²/2:
/// it can brake, and come back, no faster. A reading behind that curve (in the direction of
/// the feed) proves the profile beyond the limit somewhere within the look-ahead. The test
/// allows 16 ε of the positions, amplified by the horizon in step times (the rounding of the
/// feed, carried over the horizon), and of a·H², so that a profile exactly at the limit
/// passes. A NaN reading passes.
#[inline]
fn profile_can_reach(to: f64, feed: f64, horizon: Horizon, acceleration: f64, dt: f64) -> bool {
    // The room in the sense of the feed: the difference with the feed's sign bit folded in
    // (two bit operations where a branch on the sign would be one to mispredict).
    let speed = feed.abs();
    let room = f64::from_bits((horizon.position - to).to_bits() ^ (feed.to_bits() & SIGN));
    // The curve's farthest point is at most speed²/(2a) ahead: the common case, in three
    // operations. A NaN room (no reading) passes too.
    if 2.0 * acceleration * room >= speed * speed || room.is_nan() {
        return true;
    }
    let h = horizon.steps * dt;
    let least = (speed - 0.5 * acceleration * (dt + h)) * h;
    let rounding = 16.0
        * f64::EPSILON
        * ((to.abs() + horizon.position.abs() + 1.0) * (1.0 + horizon.steps)
            + acceleration * h * h);
    room >= least - rounding
}

/// The look-ahead: `rate` (in [`low`, `high`]) slowed, if need be, so that moving at it over
/// the step time `dt` and then braking at `acceleration` would not carry the motor past the
/// profile's position `room` steps ahead of x (signed) within `horizon` s: the largest speed w
/// in the direction of `rate` that [`stops_within`] the room (0 when the room is
/// behind the motor), but never below the window (the motor then brakes at a, the most it
/// can). The look-ahead only ever slows the motor, never turns it.
///
/// The largest w solves w²/(2a) + w·Δt = room when w ≤ a·H, w = √((a·Δt)² + 2a·room) − a·Δt,
/// and w·(Δt + H) − a·H²/2 = room beyond. The square root is taken only when the rate must
/// slow.
#[inline]
pub(crate) fn look_ahead_rate(
    rate: f64,
    room: f64,
    acceleration: f64,
    dt: f64,
    horizon: f64,
    low: f64,
    high: f64,
) -> f64 {
    let (speed, room) = if rate >= 0.0 {
        (rate, room)
    } else {
        (-rate, -room)
    };
    if stops_within(speed, room, acceleration, dt, horizon) {
        return rate;
    }
    let allowed = if room <= 0.0 {
        0.0
    } else {
        let step = acceleration * dt;
        // The root √((a·Δt)² + 2a·room) − a·Δt cancels for a room below a·Δt², but only to
        // an absolute error of ε·a·Δt in the rate, 10⁻¹⁸ steps/s for Table IV; a division
        // (on the chain from one position to the next) would cost more than it saves.
        let stopping = (step * step + 2.0 * acceleration * room).sqrt() - step;
        if stopping <= acceleration * horizon {
            stopping
        } else {
            (room + 0.5 * acceleration * horizon * horizon) / (dt + horizon)
        }
    };
    if rate >= 0.0 {
        if allowed > low { allowed } else { low }
    } else if -allowed < high {
        -allowed
    } else {
        high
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
        assert_eq!(ramp.advance(0.0, 0.05, 1, &mut NoLookAhead), None);
        assert_eq!(ramp.position, 0.05);
        // A jump to 10 steps: the rate may rise by 10 steps/s only.
        assert_eq!(
            ramp.advance(0.05, 10.0, 1, &mut NoLookAhead),
            Some(Limit::Acceleration)
        );
        assert!((ramp.rate - 15.0).abs() < 1e-12);
        // Near the top rate the rate limit binds.
        let mut fast = Ramp::at_rest(0.0, 100.0, 1000.0, 0.01);
        fast.rate = 95.0;
        assert_eq!(
            fast.advance(0.0, 10.0, 1, &mut NoLookAhead),
            Some(Limit::Rate)
        );
        assert_eq!(fast.rate, 100.0);
        // And in reverse.
        fast.rate = -95.0;
        fast.position = 0.0;
        assert_eq!(
            fast.advance(0.0, -10.0, 1, &mut NoLookAhead),
            Some(Limit::Rate)
        );
        assert_eq!(fast.rate, -100.0);
        assert_eq!(
            fast.advance(-1.0, 5.0, 1, &mut NoLookAhead),
            Some(Limit::Acceleration)
        );
        assert!((fast.rate + 90.0).abs() < 1e-12);
    }

    /// The ground a motor covers moving at `speed` over one step time and then braking at
    /// `a` for `horizon` s (or until it stops), by a midpoint sum of the braking speed (not
    /// the closed form the code uses).
    fn covered(speed: f64, a: f64, dt: f64, horizon: f64) -> f64 {
        let stop = speed / a;
        let span = if horizon < stop { horizon } else { stop };
        let n = 20_000;
        let h = span / f64::from(n);
        let braking: f64 = (0..n)
            .map(|i| {
                let t = (f64::from(i) + 0.5) * h;
                (speed - a * t) * h
            })
            .sum();
        speed * dt + braking
    }

    /// The look-ahead keeps a rate that stops within the room, and otherwise slows it to the
    /// fastest that does (the ground it covers, summed independently, is the room), never
    /// turning the motor and never leaving the window.
    #[test]
    fn look_ahead_slows_to_the_fastest_rate_that_stops_in_time() {
        let (a, dt) = (1110.0, 5e-5);
        let mut slowed = 0;
        for rate in [-900.0, -50.0, -0.5, 0.0, 0.3, 40.0, 412.0, 2000.0] {
            for room in [-30.0, -1.0, 0.0, 0.02, 3.0, 76.0, 500.0, 4000.0] {
                for horizon in [0.0, 0.01, 0.37, 5.0, f64::INFINITY] {
                    let change = a * dt;
                    let (low, high) = (rate - change, rate + change);
                    let signed_room = if rate < 0.0 { -room } else { room };
                    let got = look_ahead_rate(rate, signed_room, a, dt, horizon, low, high);
                    assert!(got >= low && got <= high, "{rate} {room} {horizon}: {got}");
                    assert!(got * rate >= 0.0 && got.abs() <= rate.abs());
                    let fits =
                        covered(rate.abs(), a, dt, horizon) <= room + 1e-6 * (1.0 + room.abs());
                    if got == rate {
                        assert!(fits || rate == 0.0, "{rate} {room} {horizon}: kept");
                        continue;
                    }
                    slowed += 1;
                    assert!(!fits, "{rate} {room} {horizon}: slowed a rate that fits");
                    let speed = got.abs();
                    if got == low || got == high {
                        // Braking at a is the most the motor can do.
                        assert!(covered(speed, a, dt, horizon) >= room - 1e-6 * (1.0 + room.abs()));
                    } else if room <= 0.0 {
                        assert_eq!(got, 0.0);
                    } else {
                        let ground = covered(speed, a, dt, horizon);
                        assert!(
                            (ground - room).abs() <= 1e-6 * (1.0 + room),
                            "{rate} {room} {horizon}: {got} covers {ground}"
                        );
                    }
                }
            }
        }
        assert!(slowed > 40, "{slowed}");
    }

    /// Samples of a rest-to-rest trapezoid in steps (t0 = 0, accelerating at `up`, braking
    /// at `down`, at most `cruise` steps/s, over `distance` steps), at step times `dt`
    /// apart.
    fn trapezoid(up: f64, down: f64, cruise: f64, distance: f64, dt: f64) -> Vec<f64> {
        let (t1, d1) = (cruise / up, cruise * cruise / (2.0 * up));
        let d3 = cruise * cruise / (2.0 * down);
        let t2 = t1 + (distance - d1 - d3) / cruise;
        let end = t2 + cruise / down;
        // Held at rest for 1 s after the end, so that no reading below falls off the end.
        let steps = ((end + 1.0) / dt).ceil() as usize;
        (0..steps)
            .map(|k| {
                let t = k as f64 * dt;
                if t < t1 {
                    0.5 * up * t * t
                } else if t < t2 {
                    d1 + cruise * (t - t1)
                } else if t < end {
                    let r = end - t;
                    distance - 0.5 * down * r * r
                } else {
                    distance
                }
            })
            .collect()
    }

    /// The test of a profile that cannot stop in time passes every step time and reading of
    /// a profile that brakes at exactly a (as any profile within the limit, however far ahead
    /// the reading), and fails, some time before the end, for one that brakes at 2a.
    #[test]
    fn only_a_profile_beyond_the_limit_fails_to_reach_its_reading() {
        let (a, dt) = (1110.0, 5e-5);
        let within = trapezoid(a, a, 400.0, 300.0, dt);
        let mut checked = 0;
        for k in 1..within.len() {
            let feed = (within[k] - within[k - 1]) / dt;
            for ahead in [1, 7, 64, 500, 3000, 9000] {
                let j = (k + ahead).min(within.len() - 1);
                let reading = Horizon {
                    position: within[j],
                    steps: (j - k) as f64,
                    at_end: false,
                };
                assert!(
                    profile_can_reach(within[k], feed, reading, a, dt),
                    "k {k}, j {j}"
                );
                checked += 1;
            }
        }
        assert!(checked > 100_000);
        let beyond = trapezoid(a, 2.0 * a, 400.0, 300.0, dt);
        // The profile cruises at 400 steps/s from 0.36 s and brakes from 0.84 s to rest at
        // 300 steps. At a it would need 400²/(2a) = 72.07 steps to stop, at 2a it needs
        // 36.04, so the test fails from when 72.07 steps remain: 36.03 steps (0.090 s) before
        // its braking, at 0.750 s (within the blind spot, a fraction of a step).
        let braking = (400.0 / a / dt) as usize;
        let first_failure = (1..beyond.len()).find(|&k| {
            let feed = (beyond[k] - beyond[k - 1]) / dt;
            let j = (k + braking + 64).min(beyond.len() - 1);
            let reading = Horizon {
                position: beyond[j],
                steps: (j - k) as f64,
                at_end: false,
            };
            !profile_can_reach(beyond[k], feed, reading, a, dt)
        });
        let t = first_failure.expect("a profile braking at 2a fails") as f64 * dt;
        assert!((0.7495..0.7505).contains(&t), "{t}");
        // No reading, no failure.
        assert!(profile_can_reach(10.0, 400.0, Horizon::NONE, a, dt));
    }

    /// A fixed reading, for the ramp alone.
    struct Reading(f64);

    impl Ahead for Reading {
        fn horizon(&mut self, _next: usize, _speed: f64) -> Horizon {
            Horizon {
                position: self.0,
                steps: 1e6,
                at_end: true,
            }
        }
    }

    /// Behind a target that has jumped to rest, the catch-up law alone brakes in time, so the
    /// look-ahead changes nothing; behind one still moving fast towards the same rest it
    /// brakes for the rest, where the catch-up law alone overshoots.
    #[test]
    fn the_ramp_brakes_for_the_rest_it_reads() {
        let (a, dt) = (1110.0, 5e-5);
        let run = |target: &dyn Fn(usize) -> f64, ahead: &mut dyn FnMut() -> Horizon| {
            struct Dyn<'a>(&'a mut dyn FnMut() -> Horizon);
            impl Ahead for Dyn<'_> {
                fn horizon(&mut self, _next: usize, _speed: f64) -> Horizon {
                    (self.0)()
                }
            }
            let mut ramp = Ramp::at_rest(0.0, 2e4, a, dt);
            let mut most = f64::NEG_INFINITY;
            for k in 1..40_000 {
                ramp.advance(target(k - 1), target(k), k, &mut Dyn(&mut *ahead));
                most = most.max(ramp.position);
            }
            (most, ramp.position)
        };
        // A jump to 100 steps: the same path with and without the reading (up to the last
        // millionth of a step, where the lag is below 4a·Δt² and the catch-up law closes it
        // in one step time, which the look-ahead spreads over a few).
        let jump = |k: usize| if k >= 20 { 100.0 } else { 5.0 * k as f64 };
        let mut plain = Ramp::at_rest(0.0, 2e4, a, dt);
        let mut read = Ramp::at_rest(0.0, 2e4, a, dt);
        for k in 1..40_000 {
            plain.advance(jump(k - 1), jump(k), k, &mut NoLookAhead);
            read.advance(jump(k - 1), jump(k), k, &mut Reading(100.0));
            assert!(
                (plain.position - read.position).abs() <= 1e-6,
                "k {k}: {} vs {}",
                plain.position,
                read.position
            );
        }
        // A target at 300 steps/s that stops dead at 150 steps (0.5 s): the catch-up law
        // overshoots by tens of steps; with the rest read ahead the ramp passes it by no more
        // than the rate it lands with can carry (a few a·Δt², 10⁻⁵ steps here).
        let dead_stop = |k: usize| (300.0 * k as f64 * dt).min(150.0);
        let (most, last) = run(&dead_stop, &mut || Horizon::NONE);
        assert!(most > 160.0, "{most}");
        assert!((last - 150.0).abs() < 1e-6);
        let (most, last) = run(&dead_stop, &mut || Horizon {
            position: 150.0,
            steps: 1e6,
            at_end: true,
        });
        assert!(most <= 150.0 + 5.0 * a * dt * dt, "{most}");
        assert!((last - 150.0).abs() < 1e-6);
    }
}
