//! One step time of one joint: the thesis's step choice ([`choose_step`]) and the motor's step
//! generator ([`Ramp`]), which keeps the target within the pulse-rate and acceleration limits.
//!
//! Positions here are in steps of the motor (joint angle / resolution), rates in steps/s.

/// Steps 3 and 4 of the thesis's tracking algorithm (section 4.2): from the shaft at `shaft`
/// steps, which of "n pulses one way", "n pulses the other way" and "no step" comes closest to
/// `target` (in steps)?
///
/// n is the distance divided by the resolution, rounded to whole pulses, and at most
/// `max_pulses` (the pulses the motor can give in one step time). The option with the least
/// squared distance to the target wins; a tie keeps the shaft where it is. The result is the
/// new shaft position, so the pulses issued are `result − shaft`.
///
/// ```
/// use knotpath_tracking::choose_step;
/// assert_eq!(choose_step(10, 12.4, 5), 12); // two pulses forward
/// assert_eq!(choose_step(10, 12.4, 1), 11); // the motor gives one per step time
/// assert_eq!(choose_step(10, 9.6, 5), 10); // closer without a step
/// assert_eq!(choose_step(10, 9.5, 5), 10); // a tie keeps the shaft
/// ```
#[must_use]
#[inline]
pub fn choose_step(shaft: i64, target: f64, max_pulses: u32) -> i64 {
    let distance = target - shaft as f64;
    let length = distance.abs();
    if length <= 0.5 {
        // n = 0, or n = 1 tied with staying: no step. (The common case, decided first.)
        return shaft;
    }
    // Distance in whole pulses (rounded half up by truncation, which is one instruction where
    // `round` is a library call), capped by the motor. A NaN target caps to the maximum and
    // then loses to "no step" below, whose squared distance is also NaN.
    let pulses = (length + 0.5).min(f64::from(max_pulses)) as i64;
    let n = pulses as f64;
    // The squared misses of the three options, with the target at `length` on the forward
    // side: one way (towards the target), the other way, and no step.
    let one_way = (n - length) * (n - length);
    let other_way = (n + length) * (n + length);
    let no_step = length * length;
    let forward = if distance < 0.0 { -pulses } else { pulses };
    // "No step" wins ties, so a tie keeps the shaft.
    if one_way < no_step && one_way <= other_way {
        shaft + forward
    } else if other_way < no_step {
        shaft - forward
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
/// the speed from which the lag can still close at half the acceleration, so that a motor that
/// has fallen behind catches up without overshooting.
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
            // Within the slack of a limit: hold the rate at the limit.
            self.rate = if exact > self.max_rate {
                self.max_rate
            } else if exact < -self.max_rate {
                -self.max_rate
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
        let braking = (self.max_acceleration * lag.abs()).sqrt();
        let deadbeat = lag.abs() * per_dt;
        let catch_up = if braking < deadbeat {
            braking
        } else {
            deadbeat
        };
        let aim = feed + catch_up.copysign(lag);
        let rate = if aim > high {
            high
        } else if aim < low {
            low
        } else {
            aim
        };
        self.rate = rate;
        self.position += rate * dt;
        Some(limit)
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
