//! The C² interpolating cubic against scipy's `CubicSpline` (tests/data/scipy_cubic_spline.txt,
//! written by the script beside it), the small cases by hand, cubics reproduced, the
//! multi-joint trajectories, and the refusals.

mod common;

use common::*;
use knotpath_profiles::{Endpoint, Polynomial, Profile, State};
use knotpath_splines::{CubicBoundary, InterpolatingCubic, SplineError};

/// One case of the reference file.
struct Case {
    name: String,
    boundary: CubicBoundary,
    times: Vec<f64>,
    values: Vec<f64>,
    /// t and scipy's q, q′, q″, q‴ at t.
    samples: Vec<[f64; 5]>,
}

fn numbers(words: &[&str]) -> Vec<f64> {
    words
        .iter()
        .map(|w| w.parse().unwrap_or_else(|e| panic!("{w:?}: {e}")))
        .collect()
}

/// The cases of the reference file, parsed line by line.
fn reference_cases() -> Vec<Case> {
    let text = include_str!("data/scipy_cubic_spline.txt");
    let mut cases: Vec<Case> = Vec::new();
    let mut ended = false;
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let words: Vec<&str> = line.split_whitespace().collect();
        let Some((&key, rest)) = words.split_first() else {
            continue;
        };
        if key == "case" {
            cases.push(Case {
                name: rest.join(" "),
                boundary: CubicBoundary::NotAKnot,
                times: Vec::new(),
                values: Vec::new(),
                samples: Vec::new(),
            });
            continue;
        }
        if key == "end" {
            ended = true;
            continue;
        }
        let case = cases.last_mut().expect("a case before its lines");
        match key {
            "boundary" => {
                case.boundary = match rest {
                    ["not-a-knot"] => CubicBoundary::NotAKnot,
                    ["natural"] => CubicBoundary::Natural,
                    ["clamped", start, end] => CubicBoundary::Clamped {
                        start: start.parse().expect("a number"),
                        end: end.parse().expect("a number"),
                    },
                    _ => panic!("unknown boundary {rest:?}"),
                }
            }
            "times" => case.times = numbers(rest),
            "values" => case.values = numbers(rest),
            "sample" => {
                let n = numbers(rest);
                case.samples.push([n[0], n[1], n[2], n[3], n[4]]);
            }
            _ => panic!("unknown line {line:?}"),
        }
    }
    assert!(ended, "the reference file is complete");
    cases
}

fn derivatives(s: State) -> [f64; 4] {
    [s.position, s.velocity, s.acceleration, s.jerk]
}

#[test]
fn matches_scipy_to_the_last_digits() {
    let cases = reference_cases();
    // 2, 3, 4, 5 and 12 knots, each with not-a-knot, natural, clamped at rest and clamped
    // with nonzero velocities.
    assert_eq!(cases.len(), 20);
    for case in &cases {
        let q = InterpolatingCubic::new(&case.times, &case.values, case.boundary)
            .unwrap_or_else(|e| panic!("{}: {e}", case.name));
        assert_eq!(q.boundary(), case.boundary);
        // Each derivative against the largest magnitude scipy gives it in the case.
        for k in 0..4 {
            let scale = case
                .samples
                .iter()
                .fold(1.0f64, |m, s| m.max(s[1 + k].abs()));
            for s in &case.samples {
                let actual = derivatives(q.state(s[0]))[k];
                let expected = s[1 + k];
                assert!(
                    (actual - expected).abs() <= 1e-12 * scale,
                    "{}: derivative {k} at t = {}: {actual} vs scipy's {expected} (scale {scale})",
                    case.name,
                    s[0]
                );
            }
        }
        // The velocities at the knots are scipy's first derivatives there.
        for (v, t) in q.velocities().iter().zip(&case.times) {
            let s = case
                .samples
                .iter()
                .find(|s| s[0] == *t)
                .expect("knots sampled");
            close(*v, s[2], 1e-12);
        }
    }
}

#[test]
fn two_knots_give_the_line_or_the_hermite_segment() {
    let (t, y) = ([0.5, 2.0], [1.0, -0.5]);
    // Slope −1: the line, exactly.
    for boundary in [CubicBoundary::NotAKnot, CubicBoundary::Natural] {
        let q = InterpolatingCubic::new(&t, &y, boundary).unwrap();
        assert_eq!(q.piecewise().coefficients(), &[[1.0, -1.0, 0.0, 0.0]]);
        assert_eq!(q.velocities(), &[-1.0, -1.0]);
    }
    // Clamped: the cubic Hermite segment, against the profiles crate's cubic.
    let q = InterpolatingCubic::new(
        &t,
        &y,
        CubicBoundary::Clamped {
            start: 0.7,
            end: -1.3,
        },
    )
    .unwrap();
    let reference =
        Polynomial::cubic(0.5, 2.0, Endpoint::new(1.0, 0.7), Endpoint::new(-0.5, -1.3)).unwrap();
    for &x in &grid(0.5, 2.0, 40) {
        let (a, b) = (q.state(x), reference.state(x));
        close(a.position, b.position, 1e-14);
        close(a.velocity, b.velocity, 1e-14);
        close(a.acceleration, b.acceleration, 1e-13);
        close(a.jerk, b.jerk, 1e-13);
    }
}

#[test]
fn three_knots_not_a_knot_give_the_parabola_through_them() {
    // Through (0, 0), (1, 1), (3, 0), by hand: q = a t + b t² with a + b = 1 and
    // 3a + 9b = 0, so a = 3/2, b = −1/2; q′ = 3/2 − t, q″ = −1.
    let q = InterpolatingCubic::new(&[0.0, 1.0, 3.0], &[0.0, 1.0, 0.0], CubicBoundary::NotAKnot)
        .unwrap();
    assert_eq!(
        q.piecewise().coefficients(),
        &[[0.0, 1.5, -0.5, 0.0], [1.0, 0.5, -0.5, 0.0]]
    );
    assert_eq!(q.velocities(), &[1.5, 0.5, -1.5]);
    for &x in &grid(0.0, 3.0, 30) {
        close(q.position(x), 1.5 * x - 0.5 * x * x, 1e-15);
        close(q.acceleration(x), -1.0, 1e-15);
        assert_eq!(q.jerk(x), 0.0);
    }
}

#[test]
fn cubic_data_give_the_cubic_back() {
    // p(t) = 0.3 − 1.2 t + 0.8 t² − 0.25 t³ at uneven knots: not-a-knot reproduces any cubic,
    // and so does clamped with p's own end velocities.
    let p = |t: f64| 0.3 - 1.2 * t + 0.8 * t * t - 0.25 * t * t * t;
    let dp = |t: f64| -1.2 + 1.6 * t - 0.75 * t * t;
    let ddp = |t: f64| 1.6 - 1.5 * t;
    let times = [-1.0, -0.3, 0.1, 1.2, 1.5, 2.7, 3.0];
    let values = times.map(p);
    for boundary in [
        CubicBoundary::NotAKnot,
        CubicBoundary::Clamped {
            start: dp(-1.0),
            end: dp(3.0),
        },
    ] {
        let q = InterpolatingCubic::new(&times, &values, boundary).unwrap();
        for &x in &grid(-1.0, 3.0, 200) {
            let s = q.state(x);
            close(s.position, p(x), 1e-13);
            close(s.velocity, dp(x), 1e-13);
            close(s.acceleration, ddp(x), 1e-12);
            close(s.jerk, -1.5, 1e-11);
        }
    }
    // A straight line is natural: the natural spline gives it back.
    let line = times.map(|t| 2.0 - 0.5 * t);
    let q = InterpolatingCubic::new(&times, &line, CubicBoundary::Natural).unwrap();
    for &x in &grid(-1.0, 3.0, 50) {
        close(q.position(x), 2.0 - 0.5 * x, 1e-14);
        close(q.velocity(x), -0.5, 1e-13);
    }
}

#[test]
fn holds_the_end_state_outside_the_knots() {
    let q = InterpolatingCubic::new(
        &[0.0, 1.0, 1.3, 3.0],
        &[0.0, 1.0, 0.5, 2.0],
        CubicBoundary::NotAKnot,
    )
    .unwrap();
    let (before, after) = (q.state(-5.0), q.state(9.0));
    assert_eq!(before, q.state(0.0));
    assert_eq!(after, q.state(3.0));
    assert_eq!((q.start_time(), q.end_time()), (0.0, 3.0));
}

#[test]
fn four_knots_not_a_knot_give_the_one_cubic_through_them() {
    // Both not-a-knot conditions make all three pieces one cubic: Lagrange's, evaluated here
    // by its own formula.
    let (t, y) = ([0.0, 1.0, 1.3, 3.0], [0.0, 1.0, 0.5, 2.0]);
    let lagrange = |x: f64| {
        (0..4)
            .map(|i| {
                let basis: f64 = (0..4)
                    .filter(|&j| j != i)
                    .map(|j| (x - t[j]) / (t[i] - t[j]))
                    .product();
                y[i] * basis
            })
            .sum::<f64>()
    };
    let q = InterpolatingCubic::new(&t, &y, CubicBoundary::NotAKnot).unwrap();
    for &x in &grid(0.0, 3.0, 90) {
        close(q.position(x), lagrange(x), 1e-13);
    }
    let jerks: Vec<f64> = q
        .piecewise()
        .coefficients()
        .iter()
        .map(|c| 6.0 * c[3])
        .collect();
    close(jerks[1], jerks[0], 1e-12);
    close(jerks[2], jerks[0], 1e-12);
}

/// The worked case of docs/splines.md §9. Its numbers are scipy's to 1e-12: the reference
/// file's `four-*` cases are these knots and boundaries.
#[test]
fn worked_example_snapshot() {
    let times = [0.0, 1.0, 1.3, 3.0];
    let values = [0.0, 1.0, 0.5, 2.0];
    let mut out =
        String::from("knots t = 0 1 1.3 3, y = 0 1 0.5 2; pieces a0 a1 a2 a3 (ascending)\n");
    for (name, boundary) in [
        ("not-a-knot", CubicBoundary::NotAKnot),
        ("natural", CubicBoundary::Natural),
        (
            "clamped v0 = 0.5, vn = -1",
            CubicBoundary::Clamped {
                start: 0.5,
                end: -1.0,
            },
        ),
    ] {
        let q = InterpolatingCubic::new(&times, &values, boundary).unwrap();
        out.push_str(&format!("\n{name}\n"));
        let t = q.piecewise().times();
        for (i, c) in q.piecewise().coefficients().iter().enumerate() {
            out.push_str(&format!(
                "  [{}, {}]  {}  {}  {}  {}\n",
                fmt(t[i]),
                fmt(t[i + 1]),
                fmt(c[0]),
                fmt(c[1]),
                fmt(c[2]),
                fmt(c[3])
            ));
        }
        let velocities: Vec<String> = q.velocities().iter().map(|&v| fmt(v)).collect();
        out.push_str(&format!("  knot velocities {}\n", velocities.join(" ")));
        let peak = q.piecewise().peak(2);
        out.push_str(&format!(
            "  peak |q''| {} at t = {}\n",
            fmt(peak.value.abs()),
            fmt(peak.time)
        ));
    }
    insta::assert_snapshot!(out);
}

#[test]
fn trajectories_join_every_joint_through_common_times() {
    let times = [0.0, 1.0, 2.5, 3.0, 4.2];
    let waypoints = [
        [0.0, 1.0, -0.5],
        [0.4, 1.2, -0.1],
        [0.9, 0.8, 0.3],
        [1.0, 0.5, 0.2],
        [0.7, 0.6, 0.0],
    ];
    let column = |j: usize| waypoints.map(|w| w[j]);
    for boundary in [
        CubicBoundary::NotAKnot,
        CubicBoundary::Natural,
        CubicBoundary::REST,
    ] {
        let path = InterpolatingCubic::trajectory(&times, &waypoints, boundary).unwrap();
        assert_eq!(path.len(), 3);
        assert_eq!((path.start_time(), path.end_time()), (0.0, 4.2));
        for j in 0..3 {
            let alone = InterpolatingCubic::new(&times, &column(j), boundary).unwrap();
            assert_eq!(path.joints()[j], alone);
        }
        let mut q = [0.0; 3];
        for (t, w) in times.iter().zip(&waypoints) {
            path.positions_into(*t, &mut q).unwrap();
            for (a, b) in q.iter().zip(w) {
                close(*a, *b, 1e-15);
            }
        }
    }
    let (start, end) = ([0.1, -0.2, 0.3], [0.0, 0.5, -1.0]);
    let path = InterpolatingCubic::trajectory_clamped(&times, &waypoints, &start, &end).unwrap();
    for j in 0..3 {
        let boundary = CubicBoundary::Clamped {
            start: start[j],
            end: end[j],
        };
        let alone = InterpolatingCubic::new(&times, &column(j), boundary).unwrap();
        assert_eq!(path.joints()[j], alone);
        close(path.joints()[j].velocity(0.0), start[j], 1e-15);
        close(path.joints()[j].velocity(4.2), end[j], 1e-13);
    }
}

#[test]
fn bad_input_names_index_and_value() {
    let boundary = CubicBoundary::NotAKnot;
    assert_eq!(
        InterpolatingCubic::new(&[0.0], &[0.0], boundary),
        Err(SplineError::TooFewKnots {
            method: "InterpolatingCubic",
            needed: 2,
            given: 1
        })
    );
    assert_eq!(
        InterpolatingCubic::new(&[0.0, 1.0, 2.0], &[0.0, 1.0], boundary),
        Err(SplineError::LengthMismatch {
            name: "values",
            expected: 3,
            given: 2
        })
    );
    assert!(matches!(
        InterpolatingCubic::new(&[0.0, f64::NAN], &[0.0, 1.0], boundary),
        Err(SplineError::NonFiniteKnot {
            name: "times",
            index: 1,
            ..
        })
    ));
    assert!(matches!(
        InterpolatingCubic::new(&[0.0, 1.0], &[f64::INFINITY, 1.0], boundary),
        Err(SplineError::NonFiniteKnot {
            name: "values",
            index: 0,
            ..
        })
    ));
    assert_eq!(
        InterpolatingCubic::new(&[0.0, 1.0, 0.5], &[0.0, 1.0, 2.0], boundary),
        Err(SplineError::UnorderedTimes {
            index: 2,
            previous: 1.0,
            value: 0.5
        })
    );
    let clamped = CubicBoundary::Clamped {
        start: 0.0,
        end: f64::NAN,
    };
    assert!(matches!(
        InterpolatingCubic::new(&[0.0, 1.0], &[0.0, 1.0], clamped),
        Err(SplineError::NonFinite {
            name: "end_velocity",
            ..
        })
    ));
    let times = [0.0, 1.0, 2.0];
    let waypoints = [[0.0, 1.0], [0.5, 1.5], [1.0, 1.0]];
    assert_eq!(
        InterpolatingCubic::trajectory_clamped(&times, &waypoints, &[0.0], &[0.0, 0.0]),
        Err(SplineError::JointLengthMismatch {
            name: "start_velocities",
            joints: 2,
            given: 1
        })
    );
    assert!(matches!(
        InterpolatingCubic::trajectory_clamped(&times, &waypoints, &[0.0, 0.0], &[0.0, f64::NAN]),
        Err(SplineError::NonFiniteKnot {
            name: "end_velocities",
            index: 1,
            ..
        })
    ));
    let ragged: [&[f64]; 3] = [&[0.0, 1.0], &[0.5, 1.0], &[1.0]];
    assert_eq!(
        InterpolatingCubic::trajectory(&times, &ragged, boundary),
        Err(SplineError::JointCountMismatch {
            index: 2,
            expected: 2,
            given: 1
        })
    );
    let empty: [&[f64]; 3] = [&[], &[], &[]];
    assert_eq!(
        InterpolatingCubic::trajectory(&times, &empty, boundary),
        Err(SplineError::NoJoints)
    );
    assert_eq!(
        InterpolatingCubic::trajectory(&times, &waypoints[..2], boundary),
        Err(SplineError::LengthMismatch {
            name: "waypoints",
            expected: 3,
            given: 2
        })
    );
    assert_eq!(
        InterpolatingCubic::trajectory(&[0.0], &waypoints[..1], boundary),
        Err(SplineError::TooFewKnots {
            method: "InterpolatingCubic::trajectory",
            needed: 2,
            given: 1
        })
    );
    // The message names the value.
    let message = InterpolatingCubic::new(&[0.0, 1.0], &[0.0, 1.0], clamped)
        .unwrap_err()
        .to_string();
    assert_eq!(message, "end_velocity must be finite, got NaN");
}
