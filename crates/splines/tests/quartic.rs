//! The quartic splines: Procedures 1 and 2 and Chang's method on a worked example whose exact
//! answer was computed independently (sympy, exact rationals, from the stated criterion and
//! constraints rather than the printed constants), on uneven knots, and on bad input.

mod common;

use common::*;
use knotpath_profiles::Profile;
use knotpath_splines::{
    EndState, POSITION_GROWTH_RATIO_THRESHOLD, QuarticMethod, QuarticSpline, SplineError,
    VELOCITY_GROWTH_RATIO_THRESHOLD,
};

/// Uneven knots with non-zero end states, for the continuity checks.
const UNEVEN_T: [f64; 8] = [0.0, 0.12, 0.25, 0.41, 0.55, 0.7, 0.86, 1.0];
const UNEVEN_Y: [f64; 8] = [-2.92, -2.93, -2.97, -2.99, -3.02, -3.03, -3.05, -3.06];
const UNEVEN_START: EndState = EndState {
    velocity: 0.2,
    acceleration: -0.5,
};
const UNEVEN_END: EndState = EndState {
    velocity: -0.3,
    acceleration: 0.4,
};

fn all_methods(
    times: &[f64],
    values: &[f64],
    start: EndState,
    end: EndState,
) -> [QuarticSpline; 3] {
    [
        QuarticSpline::procedure1(times, values, start, end).expect("valid knots"),
        QuarticSpline::procedure2(times, values, start, end).expect("valid knots"),
        QuarticSpline::chang(times, values, start, start, end).expect("valid knots"),
    ]
}

#[test]
fn procedure1_worked_example_matches_the_exact_answer() {
    let q = QuarticSpline::procedure1(&TIMES, &VALUES, START, END).unwrap();
    let c = q.piecewise().coefficients();
    assert_eq!(c.len(), 4);
    // [a, b, c, d, e] per piece, exact rationals from sympy.
    assert_piece(&c[0], [-5.0 / 4.0, 9.0 / 4.0, 0.0, 0.0, 0.0], 1e-14);
    assert_piece(
        &c[1],
        [35.0 / 16.0, -59.0 / 16.0, -3.0 / 4.0, 7.0 / 4.0, 1.0],
        1e-14,
    );
    assert_piece(
        &c[2],
        [-19.0 / 3.0, 103.0 / 12.0, 21.0 / 16.0, -33.0 / 16.0, 0.5],
        1e-13,
    );
    assert_piece(
        &c[3],
        [-263.0 / 48.0, 231.0 / 16.0, -175.0 / 16.0, 47.0 / 48.0, 2.0],
        1e-13,
    );
    let te = q.chord_deviation();
    let exact = [
        881.0 / 20160.0,
        60917.0 / 322560.0,
        86573.0 / 290304.0,
        3751.0 / 82944.0,
    ];
    for (x, y) in te.per_interval.iter().zip(exact) {
        close(*x, y, 1e-13);
    }
    close(te.total, exact.iter().sum(), 1e-13);
}

#[test]
fn procedure2_worked_example_matches_the_exact_answer() {
    let q = QuarticSpline::procedure2(&TIMES, &VALUES, START, END).unwrap();
    assert_eq!(q.piecewise().times(), &[0.0, 1.0, 2.0, 2.5, 3.0, 3.5, 4.0]);
    let c = q.piecewise().coefficients();
    assert_piece(&c[0], [-5.0 / 4.0, 9.0 / 4.0, 0.0, 0.0, 0.0], 1e-14);
    assert_piece(
        &c[1],
        [35.0 / 16.0, -59.0 / 16.0, -3.0 / 4.0, 7.0 / 4.0, 1.0],
        1e-14,
    );
    let rows = [
        [
            -4795.0 / 48.0,
            2849.0 / 32.0,
            21.0 / 16.0,
            -33.0 / 16.0,
            0.5,
        ],
        [
            10525.0 / 64.0,
            -52999.0 / 384.0,
            -959.0 / 64.0,
            6173.0 / 384.0,
            899.0 / 192.0,
        ],
        [
            -14935.0 / 192.0,
            857.0 / 16.0,
            6315.0 / 256.0,
            -31021.0 / 1536.0,
            2.0,
        ],
        [
            -10.0 / 3.0,
            4139.0 / 384.0,
            -2987.0 / 256.0,
            8833.0 / 1536.0,
            -299.0 / 3072.0,
        ],
    ];
    for (piece, row) in c[2..].iter().zip(rows) {
        assert_piece(piece, row, 1e-12);
    }
    let pseudo = q.pseudo_knots();
    assert_eq!((pseudo[0].time, pseudo[1].time), (2.5, 3.5));
    close(pseudo[0].value, 899.0 / 192.0, 1e-13);
    close(pseudo[1].value, -299.0 / 3072.0, 1e-13);
}

#[test]
fn chang_worked_example_matches_the_exact_answer() {
    let second = EndState {
        velocity: 1.0,
        acceleration: 0.0,
    };
    let q = QuarticSpline::chang(&TIMES, &VALUES, START, second, END).unwrap();
    assert_eq!(q.piecewise().times(), &[0.0, 0.5, 1.0, 2.0, 3.0, 3.5, 4.0]);
    let rows = [
        [-277.0 / 20.0, 337.0 / 30.0, 0.0, 0.0, 0.0],
        [
            -117.0 / 20.0,
            127.0 / 15.0,
            -157.0 / 40.0,
            1.5,
            517.0 / 960.0,
        ],
        [15.0 / 8.0, -27.0 / 8.0, 0.0, 1.0, 1.0],
        [-95.0 / 32.0, 159.0 / 32.0, 9.0 / 8.0, -13.0 / 8.0, 0.5],
        [
            23459.0 / 480.0,
            -19381.0 / 480.0,
            -57.0 / 32.0,
            117.0 / 32.0,
            2.0,
        ],
        [
            1459.0 / 480.0,
            -1709.0 / 160.0,
            877.0 / 80.0,
            -1525.0 / 384.0,
            3559.0 / 2560.0,
        ],
    ];
    for (piece, row) in q.piecewise().coefficients().iter().zip(rows) {
        assert_piece(piece, row, 1e-13);
    }
    // The state at the second knot is the one given.
    close(q.velocity(1.0), 1.0, 1e-13);
    close(q.acceleration(1.0), 0.0, 1e-13);
}

#[test]
fn worked_example_snapshot() {
    let second = EndState {
        velocity: 1.0,
        acceleration: 0.0,
    };
    let mut out =
        String::from("knots t = 0 1 2 3 4, y = 0 1 0.5 2 1; start at rest; end v = 0.5, a = -1\n");
    for q in [
        QuarticSpline::procedure1(&TIMES, &VALUES, START, END).unwrap(),
        QuarticSpline::procedure2(&TIMES, &VALUES, START, END).unwrap(),
        QuarticSpline::chang(&TIMES, &VALUES, START, second, END).unwrap(),
    ] {
        out += &format!("\n{:?}\n", q.method());
        for s in q.segments() {
            out += &format!(
                "  [{}, {}]  a {}  b {}  c {}  d {}  e {}\n",
                fmt(s.start),
                fmt(s.end),
                fmt(s.a),
                fmt(s.b),
                fmt(s.c),
                fmt(s.d),
                fmt(s.e)
            );
        }
        for p in q.pseudo_knots() {
            out += &format!("  pseudo knot t {} y {}\n", fmt(p.time), fmt(p.value));
        }
        let te = q.chord_deviation();
        let per: Vec<String> = te.per_interval.iter().map(|&x| fmt(x)).collect();
        out += &format!("  tracking error {} = {}\n", per.join(" + "), fmt(te.total));
        let s = q.stability();
        out += &format!(
            "  stability: max ratio {} flagged {}\n    position: factor {} amplification {} exceeds {}\n    velocity: factor {} amplification {} exceeds {}\n",
            fmt(s.max_ratio),
            s.flagged(),
            fmt(s.position.factor),
            fmt(s.position.amplification),
            s.position.exceeds_threshold,
            fmt(s.velocity.factor),
            fmt(s.velocity.amplification),
            s.velocity.exceeds_threshold
        );
    }
    insta::assert_snapshot!(out);
}

#[test]
fn every_method_is_c2_interpolates_and_meets_the_end_states() {
    for q in all_methods(&UNEVEN_T, &UNEVEN_Y, UNEVEN_START, UNEVEN_END) {
        assert_continuous(q.piecewise(), 2, 1e-9);
        assert_interpolates(&q, &UNEVEN_T, &UNEVEN_Y, 1e-12);
        assert_end_states(q.piecewise(), UNEVEN_START, UNEVEN_END, 1e-9);
        assert_eq!(q.knot_times(), &UNEVEN_T);
    }
}

#[test]
fn three_knots_are_enough() {
    let t = [0.0, 0.4, 1.0];
    let y = [0.0, 0.3, -0.2];
    for q in all_methods(&t, &y, UNEVEN_START, UNEVEN_END) {
        assert_continuous(q.piecewise(), 2, 1e-9);
        assert_interpolates(&q, &t, &y, 1e-12);
        assert_end_states(q.piecewise(), UNEVEN_START, UNEVEN_END, 1e-9);
    }
}

#[test]
fn procedure1_on_three_knots_is_the_unique_c2_pair_of_quartics() {
    // Three knots leave Procedure 1 no free choice: 10 coefficients, 10 linear conditions.
    // sympy: t = 0, 1, 2; y = 0, 1, 0; at rest at both ends.
    let q = QuarticSpline::procedure1(
        &[0.0, 1.0, 2.0],
        &[0.0, 1.0, 0.0],
        EndState::REST,
        EndState::REST,
    )
    .unwrap();
    let c = q.piecewise().coefficients();
    assert_piece(&c[0], [-3.0, 4.0, 0.0, 0.0, 0.0], 1e-14);
    assert_piece(&c[1], [-3.0, 8.0, -6.0, 0.0, 1.0], 1e-14);
}

#[test]
fn pieces_and_pseudo_knots_per_method() {
    let [p1, p2, chang] = all_methods(&UNEVEN_T, &UNEVEN_Y, UNEVEN_START, UNEVEN_END);
    let n = UNEVEN_T.len() - 1;
    assert_eq!(p1.method(), QuarticMethod::Procedure1);
    assert_eq!(p1.piecewise().piece_count(), n);
    assert!(p1.pseudo_knots().is_empty());
    for q in [&p2, &chang] {
        assert_eq!(q.piecewise().piece_count(), n + 2);
        assert_eq!(q.pseudo_knots().len(), 2);
        for p in q.pseudo_knots() {
            close(q.position(p.time), p.value, 1e-13);
        }
    }
    let mid = |i: usize| 0.5 * (UNEVEN_T[i] + UNEVEN_T[i + 1]);
    assert_eq!(p2.pseudo_knots()[0].time, mid(n - 2));
    assert_eq!(p2.pseudo_knots()[1].time, mid(n - 1));
    assert_eq!(chang.pseudo_knots()[0].time, mid(0));
    assert_eq!(chang.pseudo_knots()[1].time, mid(n - 1));
}

#[test]
fn chord_deviation_agrees_with_simpson() {
    for q in all_methods(&UNEVEN_T, &UNEVEN_Y, UNEVEN_START, UNEVEN_END) {
        let exact = q.chord_deviation();
        let simpson = simpson_chord_deviation(&q, &UNEVEN_T, &UNEVEN_Y, 2000);
        for (x, y) in exact.per_interval.iter().zip(&simpson) {
            // Simpson's error at 2000 panels is far below this bound.
            assert!((x - y).abs() <= 1e-10 * y.abs().max(1e-12), "{x} vs {y}");
        }
    }
}

#[test]
fn cursor_agrees_with_binary_search_in_any_order() {
    let [q, ..] = all_methods(&UNEVEN_T, &UNEVEN_Y, UNEVEN_START, UNEVEN_END);
    let mut cursor = q.cursor();
    let mut rng = Lcg::new(7);
    let times: Vec<f64> = (0..=500)
        .map(|k| -0.1 + 1.2 * k as f64 / 500.0)
        .chain((0..200).map(|_| rng.uniform(-0.2, 1.2)))
        .chain(UNEVEN_T)
        .collect();
    for &t in &times {
        assert_eq!(cursor.state(t), q.state(t), "t = {t}");
        assert_eq!(cursor.position(t), q.state(t).position, "t = {t}");
    }
    assert!(cursor.state(f64::NAN).position.is_nan());
    // The grid sampler walks the same pieces: bit for bit the binary-search positions.
    let mut sampled = vec![0.0; times.len()];
    q.sample_positions(&times, &mut sampled);
    for (&t, &p) in times.iter().zip(&sampled) {
        assert_eq!(p, q.state(t).position, "t = {t}");
    }
}

#[test]
fn outside_the_knots_the_end_states_are_held() {
    let [q, ..] = all_methods(&UNEVEN_T, &UNEVEN_Y, UNEVEN_START, UNEVEN_END);
    assert_eq!(q.state(-1.0), q.state(0.0));
    assert_eq!(q.state(5.0), q.state(1.0));
}

/// Knots at geometric times with constant interval ratio `ratio`.
fn geometric(ratio: f64, intervals: usize) -> (Vec<f64>, Vec<f64>) {
    let mut times = vec![0.0];
    let mut h = 1e-2;
    for _ in 0..intervals {
        let last = times[times.len() - 1];
        times.push(last + h);
        h *= ratio;
    }
    let values = times.iter().map(|t| (0.3 * t).sin()).collect();
    (times, values)
}

/// The scaled error (δd, δc·h) reaching knot n − 2 of Procedure 1 from a perturbation of the
/// start acceleration, relative to the scaled perturbation at the start.
fn measured_growth(times: &[f64], values: &[f64]) -> (f64, f64) {
    // The recursion is linear in the start state, so the size of the perturbation does not
    // matter; a large one keeps the propagated difference far above rounding.
    let delta = 1.0;
    let a = QuarticSpline::procedure1(times, values, EndState::REST, EndState::REST)
        .expect("valid knots");
    let perturbed = EndState {
        velocity: 0.0,
        acceleration: 2.0 * delta,
    };
    let b =
        QuarticSpline::procedure1(times, values, perturbed, EndState::REST).expect("valid knots");
    let n = times.len() - 1;
    let (sa, sb) = (
        a.segments().nth(n - 2).expect("piece n − 2"),
        b.segments().nth(n - 2).expect("piece n − 2"),
    );
    let h = times[n - 1] - times[n - 2];
    let reached = (sb.d - sa.d).hypot((sb.c - sa.c) * h);
    let initial = delta * (times[1] - times[0]);
    (reached / initial, a.stability().velocity.amplification)
}

#[test]
fn velocity_error_growth_below_and_above_seven_thirds() {
    // 7/3 = 2.333…: at 2.2 the recursion damps the velocity error, at 2.5 it amplifies it.
    // Both ratios are above 1.5616, so both splines are flagged in the position sense.
    let (t, y) = geometric(2.2, 16);
    let below = QuarticSpline::procedure1(&t, &y, EndState::REST, EndState::REST).unwrap();
    let s = below.stability();
    assert!(!s.velocity.exceeds_threshold && s.max_ratio < VELOCITY_GROWTH_RATIO_THRESHOLD);
    assert!(s.flagged());
    close(s.max_ratio, 2.2, 1e-9);
    assert!(s.velocity.factor < 1.0 && s.velocity.amplification < 1.0);
    let (measured, bound) = measured_growth(&t, &y);
    assert!(
        measured < 1.0,
        "measured growth {measured} below the threshold"
    );
    assert!(
        measured <= bound * (1.0 + 1e-6),
        "{measured} > bound {bound}"
    );

    let (t, y) = geometric(2.5, 16);
    let above = QuarticSpline::procedure1(&t, &y, EndState::REST, EndState::REST).unwrap();
    let s = above.stability();
    assert!(s.velocity.exceeds_threshold && s.velocity.factor > 1.0);
    assert!(s.velocity.amplification > 1.0 && s.flagged());
    let (measured, bound) = measured_growth(&t, &y);
    assert!(
        measured > 1.0,
        "measured growth {measured} above the threshold"
    );
    assert!(
        measured <= bound * (1.0 + 1e-6),
        "{measured} > bound {bound}"
    );
}

#[test]
fn shrinking_intervals_report_their_largest_ratio() {
    // Every interval half the one before: the largest ratio is 1/2, not a default of 1.
    let (t, y) = geometric(0.5, 8);
    let s = QuarticSpline::procedure1(&t, &y, EndState::REST, EndState::REST)
        .unwrap()
        .stability();
    close(s.max_ratio, 0.5, 1e-12);
    close(s.velocity.factor, 0.683012701892, 1e-11); // (1 + √3)/4 at ρ = 1/2
    close(s.position.factor, 0.341506350946, 1e-11); // (1 + √3)/8
    assert!(!s.velocity.exceeds_threshold && !s.flagged());
}

#[test]
fn uniform_knots_damp_errors_by_the_predicted_factor() {
    // Spectral radius at ρ = 1: (1 + √17)/8.
    let (t, y) = geometric(1.0, 30);
    let q = QuarticSpline::procedure1(&t, &y, EndState::REST, EndState::REST).unwrap();
    // At ρ = 1 the two senses coincide.
    close(
        q.stability().velocity.factor,
        (1.0 + 17f64.sqrt()) / 8.0,
        1e-15,
    );
    // (Rounding leaves the ratios a few 1e-15 off 1, to which the position factor is more
    // sensitive: its slope is 0.57 there, the velocity factor's −0.07.)
    close(
        q.stability().position.factor,
        (1.0 + 17f64.sqrt()) / 8.0,
        1e-14,
    );
    // The same first 20 intervals, so the errors reaching knots 18 and 28 differ by ten steps
    // of the map, whose dominant eigenvalue is then all that is left.
    let (t20, y20) = geometric(1.0, 20);
    let per_step = (measured_growth(&t, &y).0 / measured_growth(&t20, &y20).0).powf(0.1);
    // The other eigenvalue, 0.390, leaves a relative trace of (0.390/0.640)^18 ≈ 1e-4.
    assert!(
        (per_step - 0.640_388_203).abs() < 1e-4,
        "per step {per_step}"
    );
}

#[test]
fn doubling_intervals_are_flagged_in_the_position_sense_only() {
    // ρ = 2 lies between 1.5616 and 7/3: one step amplifies an error's effect on the position
    // (factor (1 + √33)/4 ≈ 1.686) but damps the velocity error (factor ≈ 0.843).
    for intervals in [13, 16] {
        let (t, y) = geometric(2.0, intervals);
        let s = QuarticSpline::procedure1(&t, &y, EndState::REST, EndState::REST)
            .unwrap()
            .stability();
        close(s.max_ratio, 2.0, 1e-9);
        assert!(s.max_ratio > POSITION_GROWTH_RATIO_THRESHOLD);
        assert!(s.max_ratio < VELOCITY_GROWTH_RATIO_THRESHOLD);
        assert!(s.flagged() && s.position.exceeds_threshold, "{s:?}");
        assert!(
            s.position.factor > 1.0 && s.position.amplification > 1.0,
            "{s:?}"
        );
        assert!(
            !s.velocity.exceeds_threshold && s.velocity.factor < 1.0,
            "{s:?}"
        );
        assert!(s.velocity.amplification < 1.0, "{s:?}");
    }
    // ρ = 3/2 is below both thresholds.
    for intervals in [13, 16] {
        let (t, y) = geometric(1.5, intervals);
        let s = QuarticSpline::procedure1(&t, &y, EndState::REST, EndState::REST)
            .unwrap()
            .stability();
        close(s.max_ratio, 1.5, 1e-9);
        assert!(!s.flagged() && !s.velocity.exceeds_threshold, "{s:?}");
        assert!(
            s.position.factor < 1.0 && s.position.amplification < 1.0,
            "{s:?}"
        );
    }
}

/// Samples per piece for the largest change of position.
const EFFECT_SAMPLES: usize = 400;

/// Procedure 1 through the knots at rest at the end, once from rest and once with the start
/// acceleration raised by `delta`; the largest |ΔQ(t)| over each piece, sampled at
/// [`EFFECT_SAMPLES`] + 1 points per piece.
fn position_effect_per_piece(times: &[f64], values: &[f64], delta: f64) -> Vec<f64> {
    let a = QuarticSpline::procedure1(times, values, EndState::REST, EndState::REST)
        .expect("valid knots");
    let b = QuarticSpline::procedure1(times, values, EndState::new(0.0, delta), EndState::REST)
        .expect("valid knots");
    times
        .windows(2)
        .map(|w| {
            (0..=EFFECT_SAMPLES)
                .map(|j| {
                    let t = w[0] + (w[1] - w[0]) * j as f64 / EFFECT_SAMPLES as f64;
                    (b.position(t) - a.position(t)).abs()
                })
                .fold(0.0, f64::max)
        })
        .collect()
}

/// The largest |δQ| over a smooth-step piece for a unit (D, C) = (δd h, δc h²) in any
/// direction, over that for the direction (0, 1) of a start-acceleration perturbation. The
/// piece is δQ = A σ⁴ + B σ³ + C σ² + D σ with A = (5/4)D + (5/6)C, B = −(9/4)D − (11/6)C
/// (sympy, as in docs/splines.md §1). sympy's exact maxima over 720 directions give 4.149.
fn piece_norm_constant() -> f64 {
    let piece_max = |d: f64, c: f64| {
        let (a, b) = (1.25 * d + c * 5.0 / 6.0, -2.25 * d - c * 11.0 / 6.0);
        (0..=2000)
            .map(|j| {
                let s = j as f64 / 2000.0;
                (((a * s + b) * s + c) * s + d) * s
            })
            .fold(0.0, |m: f64, x| m.max(x.abs()))
    };
    let widest = (0..1440)
        .map(|k| {
            let theta = std::f64::consts::PI * k as f64 / 1440.0;
            piece_max(theta.cos(), theta.sin())
        })
        .fold(0.0, f64::max);
    widest / piece_max(0.0, 1.0)
}

#[test]
fn position_effect_of_a_start_perturbation_piece_by_piece() {
    // Raise the start acceleration by 1e-3 rad/s², fit twice, and compare the positions.
    let delta = 1e-3;
    let constant = piece_norm_constant();
    assert!((constant - 4.149).abs() < 0.01, "constant {constant}");
    for (ratio, intervals) in [(2.0, 13), (2.0, 16), (1.5, 13), (1.5, 16)] {
        let (t, y) = geometric(ratio, intervals);
        let effect = position_effect_per_piece(&t, &y, delta);
        let relative: Vec<f64> = effect.iter().map(|e| e / effect[0]).collect();
        let n = intervals;
        println!(
            "ρ = {ratio}, {n} intervals: max |ΔQ| per piece / piece 0's ({:.3e}):",
            effect[0]
        );
        for (k, r) in relative.iter().enumerate() {
            println!("  piece {k:2}: {r:10.3}");
        }
        // The pieces the recursion builds are 0 … n − 3; n − 2 and n − 1 are solved for the
        // end state.
        let last = relative[n - 3];
        // Over an even number of steps: the two eigenvalues are of opposite sign, and at
        // ρ = 3/2 of equal size, so odd and even pieces follow separate sequences.
        let even = (n - 3) & !1;
        println!(
            "  per step over pieces 0 … {even}: {:.4}",
            relative[even].powf(1.0 / even as f64)
        );
        if ratio == 2.0 {
            assert!(
                last > 100.0,
                "ρ = 2, {n} intervals: piece {} at {last}",
                n - 3
            );
            assert!(
                relative[n - 2] > 100.0 && relative[n - 1] > 100.0,
                "{relative:?}"
            );
            // Both eigenvalues of the step exceed 1 in magnitude (1.686 and −1.186), so the
            // effect alternates in its growth from one piece to the next; over two pieces it
            // grows every time (1.686² = 2.84 once the dominant eigenvalue takes over).
            assert!(
                (0..n - 4).all(|k| relative[k + 2] > 2.0 * relative[k]),
                "{relative:?}"
            );
        } else {
            assert!(
                relative[1..].iter().all(|&r| r < 1.0),
                "ρ = 1.5, {n} intervals: {relative:?}"
            );
        }
        // Within the reported position amplification. Piece k's change is a fixed shape of
        // the state (D, C) at knot k, which the report's product over knots 0 … k bounds in
        // the 2-norm; the spline on knots 0 … k + 2 runs exactly that product (the recursion
        // only looks forward), and `constant` converts between the piece's largest |δQ| and
        // the 2-norm of (D, C).
        for k in 1..=n - 3 {
            let bound =
                QuarticSpline::procedure1(&t[..k + 3], &y[..k + 3], EndState::REST, EndState::REST)
                    .unwrap()
                    .stability()
                    .position
                    .amplification;
            assert!(
                relative[k] <= constant * bound * (1.0 + 1e-3),
                "ρ = {ratio}, piece {k}: {} > {constant} × {bound}",
                relative[k]
            );
        }
    }
}

#[test]
fn position_state_stays_within_the_reported_amplification() {
    // The state (δd h, δc h²) that reaches knot n − 2, against the whole spline's report, in
    // the same 2-norm: no constant needed.
    for (ratio, intervals) in [(2.0, 13), (2.0, 16), (1.5, 13), (2.5, 16), (1.0, 20)] {
        let (t, y) = geometric(ratio, intervals);
        let delta = 1e-3;
        let a = QuarticSpline::procedure1(&t, &y, EndState::REST, EndState::REST).unwrap();
        let b =
            QuarticSpline::procedure1(&t, &y, EndState::new(0.0, delta), EndState::REST).unwrap();
        let n = intervals;
        let (sa, sb) = (
            a.segments().nth(n - 2).unwrap(),
            b.segments().nth(n - 2).unwrap(),
        );
        let h = t[n - 1] - t[n - 2];
        let reached = ((sb.d - sa.d) * h).hypot((sb.c - sa.c) * h * h);
        let initial = 0.5 * delta * (t[1] - t[0]).powi(2);
        let bound = a.stability().position.amplification;
        println!(
            "ρ = {ratio}, {n} intervals: position state grew {:.4e}, amplification {bound:.4e}",
            reached / initial
        );
        assert!(
            reached / initial <= bound * (1.0 + 1e-6),
            "{} > {bound}",
            reached / initial
        );
        if ratio >= 2.0 {
            // Where it grows, the start perturbation comes close to the worst case.
            assert!(
                reached / initial >= 0.5 * bound,
                "{} ≪ {bound}",
                reached / initial
            );
        }
    }
}

#[test]
fn bad_input_names_index_and_value() {
    let (s, e) = (EndState::REST, EndState::REST);
    type Build = fn(&[f64], &[f64], EndState, EndState) -> Result<QuarticSpline, SplineError>;
    let builders: [(&str, Build); 3] = [
        ("procedure1", QuarticSpline::procedure1),
        ("procedure2", QuarticSpline::procedure2),
        ("chang", |t, y, s, e| QuarticSpline::chang(t, y, s, s, e)),
    ];
    for (name, build) in builders {
        assert_eq!(
            build(&[0.0, 1.0], &[0.0, 1.0], s, e),
            Err(SplineError::TooFewKnots {
                method: name,
                needed: 3,
                given: 2
            })
        );
        assert_eq!(
            build(&[0.0, 1.0, 1.0, 2.0], &[0.0; 4], s, e),
            Err(SplineError::UnorderedTimes {
                index: 2,
                previous: 1.0,
                value: 1.0
            })
        );
        assert_eq!(
            build(&[0.0, 2.0, 1.0], &[0.0; 3], s, e),
            Err(SplineError::UnorderedTimes {
                index: 2,
                previous: 2.0,
                value: 1.0
            })
        );
        let err = build(&[0.0, 1.0, 2.0], &[0.0, 1.0, f64::NAN], s, e).unwrap_err();
        assert!(matches!(
            err,
            SplineError::NonFiniteKnot {
                name: "values",
                index: 2,
                ..
            }
        ));
        assert_eq!(err.to_string(), "values[2] must be finite, got NaN");
        let err = build(&[0.0, f64::INFINITY, 2.0], &[0.0; 3], s, e).unwrap_err();
        assert_eq!(err.to_string(), "times[1] must be finite, got inf");
        assert_eq!(
            build(&[0.0, 1.0, 2.0], &[0.0; 2], s, e),
            Err(SplineError::LengthMismatch {
                name: "values",
                expected: 3,
                given: 2
            })
        );
        let bad = EndState {
            velocity: 0.0,
            acceleration: f64::NAN,
        };
        assert!(matches!(
            build(&[0.0, 1.0, 2.0], &[0.0; 3], s, bad),
            Err(SplineError::NonFinite {
                name: "end.acceleration",
                ..
            })
        ));
    }
    let err = QuarticSpline::procedure1(&[0.0, 2.0, 1.0], &[0.0; 3], s, e).unwrap_err();
    assert_eq!(
        err.to_string(),
        "times must increase strictly: times[2] = 1 is not after times[1] = 2"
    );
}

#[test]
fn changs_second_velocity_minimizes_the_second_intervals_tracking_error() {
    let (t, y) = (UNEVEN_T, UNEVEN_Y);
    let acceleration = 0.8;
    let best = QuarticSpline::chang_second_velocity(&t, &y, acceleration).unwrap();
    let second_te = |velocity: f64| {
        let second = EndState {
            velocity,
            acceleration,
        };
        let q = QuarticSpline::chang(&t, &y, UNEVEN_START, second, UNEVEN_END).unwrap();
        q.chord_deviation().per_interval[1]
    };
    let least = second_te(best);
    for delta in [1e-3, -1e-3, 0.1, -0.1] {
        assert!(second_te(best + delta) > least, "delta {delta}");
    }
    // The formula by hand: (y₂ − y₁)/h − (604/2643)(a/2)h.
    let h = t[2] - t[1];
    close(best, (y[2] - y[1]) / h - 604.0 / 2643.0 * 0.4 * h, 1e-15);
}
