//! Paths with known time-optimal laws, and an independent check of a retimed trajectory.

#![allow(clippy::unwrap_used)] // helpers of tests: a failure is the test failing
#![allow(dead_code)]

pub mod thesis;
pub mod toppra;

use knotpath_profiles::{Limits, Profile, State, Trajectory};

/// q(s) = q0 + d·g(s) on the clock τ = s (over [0, 1]), g(s) = s + c·sin(2πs)/(2π): a
/// monotone reparametrisation of a straight line when |c| < 1.
#[derive(Debug, Clone)]
pub struct Warped {
    pub q0: f64,
    pub d: f64,
    pub c: f64,
}

impl Profile for Warped {
    fn start_time(&self) -> f64 {
        0.0
    }
    fn end_time(&self) -> f64 {
        1.0
    }
    fn state(&self, t: f64) -> State {
        let s = t.clamp(0.0, 1.0);
        let w = 2.0 * std::f64::consts::PI;
        State {
            position: self.q0 + self.d * (s + self.c * (w * s).sin() / w),
            velocity: self.d * (1.0 + self.c * (w * s).cos()),
            acceleration: -self.d * self.c * w * (w * s).sin(),
            jerk: -self.d * self.c * w * w * (w * s).cos(),
        }
    }
}

/// Two warped lines of different lengths, warps and directions.
pub fn two_warped() -> Trajectory<Warped> {
    Trajectory::new(vec![
        Warped {
            q0: 0.0,
            d: 1.0,
            c: 0.5,
        },
        Warped {
            q0: 1.0,
            d: -2.0,
            c: -0.3,
        },
    ])
    .unwrap()
}

/// Limits for [`two_warped`].
pub const TWO_LIMITS: [Limits; 2] = [
    Limits {
        velocity: 1.0,
        acceleration: 2.0,
    },
    Limits {
        velocity: 1.5,
        acceleration: 3.0,
    },
];

/// One coordinate of a circle of radius `r` run once in the clock's unit time:
/// r·cos(2πτ + phase).
#[derive(Debug, Clone)]
pub struct Circle {
    pub r: f64,
    pub phase: f64,
}

impl Profile for Circle {
    fn start_time(&self) -> f64 {
        0.0
    }
    fn end_time(&self) -> f64 {
        1.0
    }
    fn state(&self, t: f64) -> State {
        let w = 2.0 * std::f64::consts::PI;
        let a = w * t.clamp(0.0, 1.0) + self.phase;
        State {
            position: self.r * a.cos(),
            velocity: -self.r * w * a.sin(),
            acceleration: -self.r * w * w * a.cos(),
            jerk: self.r * w * w * w * a.sin(),
        }
    }
}

/// The rest-to-rest time-optimal duration of a distance `d` under |v| ≤ `v`, |a| ≤ `a`:
/// a trapezoid, or a triangle when the top speed is never reached.
pub fn trapezoid_duration(d: f64, v: f64, a: f64) -> f64 {
    let d = d.abs();
    if v * v / a >= d {
        2.0 * (d / a).sqrt()
    } else {
        d / v + v / a
    }
}

/// The largest |q̇ⱼ|/vⱼ and |q̈ⱼ|/aⱼ over `samples` instants of `trajectory` at a rate
/// unrelated to any grid (an irrational fraction of its duration).
pub fn worst_ratios<P: Profile>(
    trajectory: &Trajectory<P>,
    limits: &[Limits],
    samples: usize,
) -> (f64, f64) {
    let (t0, t1) = (trajectory.start_time(), trajectory.end_time());
    let step = (t1 - t0) / (samples as f64 + std::f64::consts::SQRT_2 - 1.0);
    let mut states = vec![State::default(); trajectory.len()];
    let (mut v, mut a) = (0.0_f64, 0.0_f64);
    let mut t = t0;
    while t <= t1 {
        trajectory.state_into(t, &mut states).unwrap();
        for (q, l) in states.iter().zip(limits) {
            v = v.max(q.velocity.abs() / l.velocity);
            a = a.max(q.acceleration.abs() / l.acceleration);
        }
        t += step;
    }
    (v, a)
}
