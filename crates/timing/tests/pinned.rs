//! The results of the time scaling pinned (tests/data/pinned.txt): a faster solver must give
//! the same law to rounding. The data were made by this test from the code before the speed
//! work of issue 23 (branch `timing` at 5ec3b32), with
//!
//! ```text
//! KNOTPATH_TIMING_PIN_WRITE=1 cargo test -p knotpath-timing --test pinned
//! ```
//!
//! Bounds, relative: [`SCALAR`] for the durations, the worst excess's ratio, time and s and
//! the smoothing, and per entry of each vector (ṡ per grid point, s̈ per stage, jerk peaks
//! and acceleration steps) [`VECTOR`] of the vector's largest magnitude. The grid, the rounds and
//! every stage's active limit are compared exactly. Why these: the law is a chain of about a
//! thousand stages, each x from the next by a few operations whose rounding (a few 10⁻¹⁶) is
//! not amplified (a stage adds the next set's bound and a limit times 2Δ), so a solver that
//! orders its operations differently moves the results by about 10⁻¹⁴; a real change of the
//! method (a stage solved differently, a limit missed) moves them by far more than 10⁻¹².
//! The cases' splines, though, are fitted here by the quintic reference, whose solve changed
//! in the same issue (block Cholesky for faer's sparse Cholesky, which made the data): its
//! coefficients agree with the old ones to κ·ε (κ the system's condition number, about 10⁴
//! on these knots, so about 10⁻¹²), and the worst excess's ratio, within 10⁻¹¹ of 1, moved by
//! 1.3e-12; the case with a tool-speed limit, whose rate differences the tool's positions
//! over 10⁻⁶ of the duration, amplifies it to 1.5e-10 in s̈. So the bounds are 10⁻⁹, still
//! far below a change of method.

#![allow(clippy::unwrap_used, clippy::panic)] // a failure is the test failing

mod common;

use std::fmt::Write as _;

use common::thesis::thesis;
use common::toppra::reference;
use knotpath_profiles::{Limits, Profile, Trajectory};
use knotpath_timing::{
    Bound, Discretization, SpeedLimit, TimeScaling, TimingOptions, time_optimal, time_optimal_with,
};

/// Relative bound on the scalars.
const SCALAR: f64 = 1e-9;
/// Bound on each vector entry, relative to the vector's largest magnitude.
const VECTOR: f64 = 1e-9;

const DATA: &str = "tests/data/pinned.txt";

fn code(b: Bound) -> String {
    match b {
        Bound::Velocity { joint } => format!("v{joint}"),
        Bound::Acceleration { joint } => format!("a{joint}"),
        Bound::Speed { index } => format!("s{index}"),
        Bound::EndSpeed => "e".to_owned(),
    }
}

fn list(v: &[f64]) -> String {
    v.iter().map(|x| format!(" {x:?}")).collect()
}

/// One case's results as text, a keyed line each.
fn describe(name: &str, scaling: &TimeScaling) -> String {
    let r = scaling.report();
    let law = scaling.law();
    let mut out = String::new();
    writeln!(out, "case {name}").unwrap();
    writeln!(out, "duration {:?}", r.duration).unwrap();
    writeln!(out, "optimal {:?}", r.optimal_duration).unwrap();
    writeln!(out, "rounds {}", r.rounds).unwrap();
    match r.worst {
        Some(w) => writeln!(
            out,
            "worst {:?} {} {:?} {:?}",
            w.ratio,
            code(w.bound),
            w.time,
            w.s
        )
        .unwrap(),
        None => writeln!(out, "worst none").unwrap(),
    }
    match r.jerk.smoothing {
        Some(s) => writeln!(out, "smoothing {:?} {:?}", s.window, s.stretch).unwrap(),
        None => writeln!(out, "smoothing none").unwrap(),
    }
    writeln!(out, "peak{}", list(&r.jerk.peak)).unwrap();
    writeln!(out, "steps{}", list(&r.jerk.acceleration_steps)).unwrap();
    writeln!(out, "grid{}", list(&r.grid)).unwrap();
    writeln!(out, "speeds{}", list(law.grid_speeds())).unwrap();
    writeln!(out, "accelerations{}", list(law.stage_accelerations())).unwrap();
    let active: String = r.active.iter().map(|&b| format!(" {}", code(b))).collect();
    writeln!(out, "active{active}").unwrap();
    out
}

/// Every case: the facade's thesis case with its options and variations of them, and the
/// toppra reference problem.
fn cases() -> String {
    let (path, limits, knots) = thesis();
    let mut out = String::new();
    let run = |out: &mut String, name: &str, speeds: &[SpeedLimit<'_>], options: TimingOptions| {
        let scaling = time_optimal_with(&path, &limits, &knots, speeds, &options).unwrap();
        out.push_str(&describe(name, &scaling));
    };
    let default = TimingOptions::default;
    run(&mut out, "thesis", &[], default());
    run(
        &mut out,
        "thesis plain",
        &[],
        TimingOptions {
            check_samples: 0,
            ..default()
        },
    );
    run(
        &mut out,
        "thesis collocation",
        &[],
        TimingOptions {
            discretization: Discretization::Collocation,
            ..default()
        },
    );
    run(
        &mut out,
        "thesis moving ends",
        &[],
        TimingOptions {
            start_rate: 0.5,
            end_rate: 0.3,
            grid_points: 400,
            ..default()
        },
    );
    run(
        &mut out,
        "thesis jerk",
        &[],
        TimingOptions {
            jerk_limits: Some(vec![4.0, 4.0, 6.0, 8.0, 8.0, 8.0]),
            ..default()
        },
    );
    // A speed along the path: the first three joints' rate, limited below what the joints
    // allow on part of the path.
    let rate = |tau: f64| {
        path.iter()
            .take(3)
            .map(|q| q.velocity(tau).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let speed = [SpeedLimit {
        limit: 0.1,
        rate: &rate,
    }];
    run(&mut out, "thesis speed", &speed, default());
    let scaling = time_optimal(&path, &limits, &default()).unwrap();
    out.push_str(&describe("thesis without breakpoints", &scaling));
    let (path, limits, _): (Trajectory<_>, Vec<Limits>, _) = reference();
    let options = TimingOptions {
        grid_points: 100,
        ..default()
    };
    let scaling = time_optimal(&path, &limits, &options).unwrap();
    out.push_str(&describe("toppra 100", &scaling));
    out
}

/// The keyed lines of one case block.
fn lines(block: &str) -> Vec<(&str, &str)> {
    block
        .lines()
        .map(|l| l.split_once(' ').unwrap_or((l, "")))
        .collect()
}

fn numbers(text: &str) -> Vec<f64> {
    text.split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect()
}

/// Asserts |got − want| ≤ bound; returns the share of the bound used.
fn close(name: &str, key: &str, got: f64, want: f64, bound: f64) -> f64 {
    assert!(
        (got - want).abs() <= bound,
        "{name}, {key}: {got:?} against the pinned {want:?} (off {:.3e}, bound {bound:.3e})",
        (got - want).abs()
    );
    if got == want {
        0.0
    } else {
        (got - want).abs() / bound
    }
}

/// Compares one case; returns the largest share of a bound used.
fn compare(name: &str, got: &str, want: &str) -> f64 {
    let mut used = 0.0_f64;
    for ((key, g), (wkey, w)) in lines(got).into_iter().zip(lines(want)) {
        assert_eq!(key, wkey, "{name}: the line order");
        match key {
            "case" | "rounds" | "active" => assert_eq!(g, w, "{name}, {key}"),
            "grid" => assert_eq!(numbers(g), numbers(w), "{name}, the grid"),
            "worst" | "smoothing" => {
                let (mut gs, mut ws): (Vec<&str>, Vec<&str>) =
                    (g.split(' ').collect(), w.split(' ').collect());
                assert_eq!(gs.len(), ws.len(), "{name}, {key}");
                // A law that rides a limit reaches it, to rounding, at many instants: where the
                // worst ratio is 1 to rounding, which of them comes first is rounding too, and
                // only the ratio and the limit are compared.
                let at_limit =
                    |v: &[&str]| v[0].parse::<f64>().is_ok_and(|r| (r - 1.0).abs() < 1e-9);
                if key == "worst" && at_limit(&gs) && at_limit(&ws) {
                    gs.truncate(2);
                    ws.truncate(2);
                }
                for (a, b) in gs.iter().zip(&ws) {
                    match (a.parse::<f64>(), b.parse::<f64>()) {
                        (Ok(a), Ok(b)) => {
                            used = used.max(close(name, key, a, b, SCALAR * b.abs().max(1e-300)));
                        }
                        _ => assert_eq!(a, b, "{name}, {key}"),
                    }
                }
            }
            "duration" | "optimal" => {
                let (a, b) = (numbers(g)[0], numbers(w)[0]);
                used = used.max(close(name, key, a, b, SCALAR * b.abs()));
            }
            _ => {
                let (a, b) = (numbers(g), numbers(w));
                assert_eq!(a.len(), b.len(), "{name}, {key}: the length");
                let scale = b.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
                for (x, y) in a.iter().zip(&b) {
                    used = used.max(close(name, key, *x, *y, VECTOR * scale));
                }
            }
        }
    }
    used
}

#[test]
fn the_results_match_the_pinned_ones() {
    let got = cases();
    if std::env::var_os("KNOTPATH_TIMING_PIN_WRITE").is_some() {
        std::fs::write(DATA, &got).unwrap();
        return;
    }
    let want = std::fs::read_to_string(DATA).unwrap();
    let (got_cases, want_cases): (Vec<&str>, Vec<&str>) = (
        got.split("case ").skip(1).collect(),
        want.split("case ").skip(1).collect(),
    );
    assert_eq!(got_cases.len(), want_cases.len(), "the cases");
    for (g, w) in got_cases.iter().zip(&want_cases) {
        let name = g.lines().next().unwrap_or_default();
        let used = compare(name, &format!("case {g}"), &format!("case {w}"));
        eprintln!("{name}: at most {used:.3e} of a bound off (0: identical)");
    }
}
