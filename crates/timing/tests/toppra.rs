//! Against toppra itself on the same problem (tests/data/toppra_reference.py): a 6-joint
//! path through 10 random waypoints by the not-a-knot spline, velocity limits 3, 3, 3, 6, 6, 6
//! rad/s, acceleration limits 10, 10, 10, 20, 20, 20 rad/s², at 100, 1000 and 10000 grid
//! points, both discretizations.
//!
//! toppra shrinks every forward step by 10⁻⁴ (x ← max(x − 10⁻⁸, 0.9999x)) and rounds the
//! velocity bound to single precision; knotpath solves each stage exactly. So knotpath's
//! plain grid law (nothing checked or tightened) is within 2·10⁻⁵ of toppra's duration and
//! path speeds (the file's script measured toppra without the shrink: 4·10⁻⁷ apart at 100
//! points, 10⁻⁵ at 10000).

#![allow(clippy::unwrap_used)] // helpers of tests: a failure is the test failing

mod common;

use common::toppra::reference;
use knotpath_timing::{Discretization, TimingOptions, time_optimal, time_optimal_with};

fn scheme(name: &str) -> Discretization {
    match name {
        "interpolation" => Discretization::Interpolation,
        "collocation" => Discretization::Collocation,
        other => panic!("unknown scheme {other}"),
    }
}

#[test]
fn the_durations_match_toppra() {
    let (path, limits, cases) = reference();
    assert_eq!(cases.len(), 6);
    for case in &cases {
        let options = TimingOptions {
            grid_points: case.points,
            discretization: scheme(&case.scheme),
            check_samples: 0,
            ..TimingOptions::default()
        };
        let ours = time_optimal(&path, &limits, &options).unwrap();
        let relative = ours.duration() / case.duration - 1.0;
        eprintln!(
            "{} {:>5} points: knotpath {:.12} s, toppra {:.12} s, relative {relative:+.3e}",
            case.scheme,
            case.points,
            ours.duration(),
            case.duration
        );
        assert!(relative.abs() < 2e-5, "{relative}");
        // Collocation's speeds oscillate from stage to stage (a known trait of the scheme),
        // so its profile is compared through the duration only.
        if let Some(sd) = case.sd.as_ref().filter(|_| case.scheme == "interpolation") {
            let speeds = ours.law().grid_speeds();
            assert_eq!(speeds.len(), sd.len());
            let peak = sd.iter().copied().fold(0.0, f64::max);
            for (i, (a, b)) in speeds.iter().zip(sd).enumerate() {
                assert!((a - b).abs() <= 2e-5 * peak, "grid point {i}: {a} vs {b}");
            }
        }
    }
}

/// The checked and refined law (the default), the spline's knots on the grid (its third
/// derivative steps there): within the limits at every checked instant and, at a rate
/// unrelated to the grid, within 10⁻⁵; slower than toppra's plain law by what the refinement
/// takes (at most 0.5 %).
#[test]
fn the_checked_law_holds_the_limits_between_grid_points() {
    let (path, limits, cases) = reference();
    for case in cases
        .iter()
        .filter(|c| c.scheme == "interpolation" && c.points <= 1000)
    {
        let options = TimingOptions {
            grid_points: case.points,
            ..TimingOptions::default()
        };
        let knots = path[0].piecewise().times().to_vec();
        let ours = time_optimal_with(&path, &limits, &knots, &[], &options).unwrap();
        eprintln!(
            "checked, {} points: {:.9} s ({} rounds), toppra {:.9} s",
            case.points,
            ours.duration(),
            ours.report().rounds,
            case.duration
        );
        assert!(ours.report().worst.unwrap().ratio <= 1.0 + 1e-6);
        assert!(ours.duration() < case.duration * 1.005);
        let moving = ours.apply(path.clone()).unwrap();
        let (v, a) = common::worst_ratios(&moving, &limits, 200_000);
        eprintln!("  at 200000 instants: velocity {v:.9}, acceleration {a:.9} of the limits");
        // Between the checked instants the excess is of second order in their spacing, and
        // the refinement tightens past the excess: none at 100 points, 3.1e-6 at 1000.
        assert!(v <= 1.0 + 1e-5 && a <= 1.0 + 1e-5, "{v} {a}");
    }
}
