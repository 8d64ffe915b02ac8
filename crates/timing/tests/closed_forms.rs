//! The time scaling against closed forms: a straight joint-space line under box limits is a
//! trapezoid (or a triangle); a monotone reparametrisation of one joint's line changes
//! nothing; a circle under velocity limits alone takes ∫ max(|sin|, |cos|) dφ / v.

#![allow(clippy::unwrap_used)] // helpers of tests: a failure is the test failing

mod common;

use common::{Circle, Warped, trapezoid_duration, worst_ratios};
use knotpath_profiles::{Limits, Polynomial, Profile, Trajectory};
use knotpath_timing::{Bound, TimingOptions, time_optimal};

fn line(ends: &[(f64, f64)]) -> Trajectory<Polynomial> {
    Trajectory::new(
        ends.iter()
            .map(|&(q0, q1)| Polynomial::from_coefficients(0.0, 1.0, &[q0, q1 - q0]).unwrap())
            .collect(),
    )
    .unwrap()
}

fn options(points: usize) -> TimingOptions {
    TimingOptions {
        grid_points: points,
        ..TimingOptions::default()
    }
}

/// The straight line: joint 1 moves 2 rad, joint 2 −1.5 rad, joint 3 0.5 rad; the slowest
/// joint in time sets the pace and every joint's share of it is fixed by the line.
#[test]
fn a_straight_line_is_the_slowest_joints_trapezoid() {
    let path = line(&[(0.0, 2.1), (1.0, -0.5), (0.0, 0.5)]);
    let limits = [
        Limits {
            velocity: 1.0,
            acceleration: 2.0,
        },
        Limits {
            velocity: 1.0,
            acceleration: 0.5,
        },
        Limits {
            velocity: 3.0,
            acceleration: 3.0,
        },
    ];
    // Along s the line allows ṡ ≤ min vⱼ/|dⱼ| and s̈ ≤ min aⱼ/|dⱼ|.
    let v = (1.0 / 2.1_f64).min(1.0 / 1.5).min(3.0 / 0.5);
    let a = (2.0 / 2.1_f64).min(0.5 / 1.5).min(3.0 / 0.5);
    let want = trapezoid_duration(1.0, v, a);
    let mut previous = f64::INFINITY;
    for points in [101, 1001, 10_001, 100_001] {
        let scaling = time_optimal(&path, &limits, &options(points)).unwrap();
        let error = (scaling.duration() - want) / want;
        eprintln!(
            "line, {points} points: {} s, relative error {error:e}",
            scaling.duration()
        );
        // The grid law is never faster than the optimum, and converges to it.
        assert!(error >= -1e-12, "{error}");
        assert!(
            error < previous || error < 1e-12,
            "{error} after {previous}"
        );
        previous = error;
    }
    assert!(previous < 1e-6, "{previous}");
}

#[test]
fn a_short_line_is_a_triangle() {
    let path = line(&[(0.0, 0.5)]);
    let limits = [Limits {
        velocity: 1.0,
        acceleration: 1.0,
    }];
    let scaling = time_optimal(&path, &limits, &options(20_001)).unwrap();
    let want = 2.0 * 0.5_f64.sqrt();
    assert!((scaling.duration() / want - 1.0).abs() < 1e-6);
    // Never at the velocity limit: every stage accelerates or brakes at the limit.
    assert!(
        scaling
            .report()
            .active
            .iter()
            .all(|b| *b == Bound::Acceleration { joint: 0 })
    );
}

#[test]
fn the_active_constraints_are_acceleration_cruise_braking() {
    let path = line(&[(0.0, 2.0)]);
    let limits = [Limits {
        velocity: 1.0,
        acceleration: 1.0,
    }];
    let scaling = time_optimal(&path, &limits, &options(1001)).unwrap();
    let active = &scaling.report().active;
    let (acc, vel) = (
        Bound::Acceleration { joint: 0 },
        Bound::Velocity { joint: 0 },
    );
    // Accelerating to 1 rad/s takes 0.5 rad (s = 0.25), braking the last 0.5 rad.
    assert_eq!(active[0], acc);
    assert_eq!(active[500], vel);
    assert_eq!(active[999], acc);
    let switches = active.windows(2).filter(|w| w[0] != w[1]).count();
    assert_eq!(switches, 2, "{active:?}");
}

#[test]
fn a_warped_line_of_one_joint_is_still_its_trapezoid() {
    let path = Trajectory::new(vec![Warped {
        q0: 0.3,
        d: 1.0,
        c: 0.6,
    }])
    .unwrap();
    let limits = [Limits {
        velocity: 0.8,
        acceleration: 1.0,
    }];
    let want = trapezoid_duration(1.0, 0.8, 1.0);
    let mut table = Vec::new();
    for points in [101, 1001, 10_001, 100_001, 1_000_001] {
        let scaling = time_optimal(&path, &limits, &options(points)).unwrap();
        table.push((points, scaling.duration(), scaling.duration() / want - 1.0));
    }
    eprintln!("warped line: {table:?}");
    let (_, _, finest) = table[table.len() - 1];
    assert!(finest.abs() < 1e-6, "{table:?}");
    assert!(
        table.windows(2).all(|w| w[1].2.abs() < w[0].2.abs()),
        "{table:?}"
    );
}

/// A circle of radius 1 in two joints, at the top speed from start to end (the pace given),
/// accelerations allowed far beyond what the turn needs: φ̇ ≤ v / max(|sin φ|, |cos φ|), so
/// T = (1/v)∫₀^{2π} max(|sin φ|, |cos φ|) dφ = 4√2 / v.
#[test]
fn a_circle_under_velocity_limits_takes_four_root_two_over_v() {
    let path = Trajectory::new(vec![
        Circle { r: 1.0, phase: 0.0 },
        Circle {
            r: 1.0,
            phase: -std::f64::consts::FRAC_PI_2,
        },
    ])
    .unwrap();
    let v = 0.5;
    let limits = [Limits {
        velocity: v,
        acceleration: 100.0,
    }; 2];
    // At φ = 0 joint 1 stands still and joint 2 moves at 2π per unit of the clock: the pace
    // at the top speed is v/2π.
    let pace = v / (2.0 * std::f64::consts::PI);
    let want = 4.0 * 2.0_f64.sqrt() / v;
    let mut table = Vec::new();
    for points in [101, 1001, 10_001, 100_001] {
        // The plain grid law (nothing checked, nothing tightened): at its speed bound at
        // every grid point.
        let o = TimingOptions {
            grid_points: points,
            start_rate: pace,
            end_rate: pace,
            check_samples: 0,
            ..TimingOptions::default()
        };
        let scaling = time_optimal(&path, &limits, &o).unwrap();
        table.push((points, scaling.duration() / want - 1.0));
        if points == 10_001 {
            // Checked: between grid points x is linear where the bound (v/2π cos φ)² is
            // convex, so the grid law exceeds it by O(Δ²) there until refined.
            let checked = TimingOptions {
                check_samples: 9,
                ..o.clone()
            };
            let scaling = time_optimal(&path, &limits, &checked).unwrap();
            assert!(scaling.duration() >= want * (1.0 - 1e-6));
            let moving = scaling.apply(path.clone()).unwrap();
            let (vr, ar) = worst_ratios(&moving, &limits, 100_000);
            assert!(vr <= 1.0 + 1e-6 && ar <= 1.0 + 1e-6, "{vr} {ar}");
        }
    }
    eprintln!("circle: {table:?}");
    assert!(table[table.len() - 1].1.abs() < 1e-6, "{table:?}");
}

/// The scaled trajectory's positions are the path's at the path's own time, its
/// derivatives agree with finite differences of those positions, and the limits hold at a
/// rate unrelated to the grid.
#[test]
fn the_scaled_trajectory_is_the_path_in_new_time() {
    let (path, limits) = (common::two_warped(), common::TWO_LIMITS);
    let scaling = time_optimal(&path, &limits, &options(500)).unwrap();
    let moving = scaling.apply(path.clone()).unwrap();
    assert_eq!(moving.start_time(), 0.0);
    assert_eq!(moving.end_time(), scaling.duration());
    let (vr, ar) = worst_ratios(&moving, &limits, 200_000);
    assert!(vr <= 1.0 + 1e-6 && ar <= 1.0 + 1e-6, "{vr} {ar}");
    assert!(
        vr > 0.999 && ar > 0.999,
        "the limits are reached: {vr} {ar}"
    );
    let grid_times = scaling.law().grid_times();
    let h = 1e-6;
    for k in 1..200 {
        let t = scaling.duration() * (k as f64 + 0.37) / 200.0;
        let tau = scaling.path_time(t);
        for j in 0..2 {
            assert_eq!(moving[j].position(t), path[j].position(tau));
        }
        // Away from the grid times, where q̈ steps.
        if grid_times.iter().any(|&g| (g - t).abs() < 4.0 * h) {
            continue;
        }
        for j in 0..2 {
            let q = |t: f64| moving[j].position(t);
            let fd_v = (q(t + h) - q(t - h)) / (2.0 * h);
            let fd_a = (q(t + h) - 2.0 * q(t) + q(t - h)) / (h * h);
            let st = moving[j].state(t);
            assert!((fd_v - st.velocity).abs() < 1e-8, "{fd_v} {}", st.velocity);
            assert!(
                (fd_a - st.acceleration).abs() < 1e-3,
                "{fd_a} {}",
                st.acceleration
            );
        }
    }
}
