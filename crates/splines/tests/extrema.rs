//! Exact peaks and breakpoint jumps of the splines, against closed forms and brute force.

use knotpath_profiles::Profile;
use knotpath_splines::{EndState, QuarticSpline, QuinticSpline};

/// A single rest-to-rest quintic from 0 to 1 over T: q = 10τ³ − 15τ⁴ + 6τ⁵ (τ = t/T), with
/// peak velocity 15/(8T) at τ = 1/2 and peak acceleration 10/(√3 T²) at τ = (3 ∓ √3)/6 (by
/// hand: q″ = (60τ − 180τ² + 120τ³)/T², zero of q‴ where 1 − 6τ + 6τ² = 0).
#[test]
fn one_quintic_piece_has_its_closed_form_peaks() {
    let t = 2.0;
    let q = QuinticSpline::clamped(&[0.0, t], &[0.0, 1.0], EndState::REST, EndState::REST)
        .expect("two knots");
    let v = q.piecewise().peak(1);
    assert!((v.value - 15.0 / (8.0 * t)).abs() < 1e-14, "{v:?}");
    assert!((v.time - 1.0).abs() < 1e-12);
    let a = q.piecewise().peak(2);
    assert!(
        (a.value.abs() - 10.0 / (3f64.sqrt() * t * t)).abs() < 1e-14,
        "{a:?}"
    );
    let tau = a.time / t;
    assert!(
        (tau - (3.0 - 3f64.sqrt()) / 6.0).abs() < 1e-12
            || (tau - (3.0 + 3f64.sqrt()) / 6.0).abs() < 1e-12,
        "{tau}"
    );
    // The position's peak is the end value; the fifth derivative is the constant 720/T⁵.
    assert_eq!(q.piecewise().peak(0).value, 1.0);
    assert!((q.piecewise().peak(5).value - 720.0 / t.powi(5)).abs() < 1e-12);
    assert_eq!(q.piecewise().peak(6).value, 0.0);
}

/// On uneven knots the exact peak bounds every sample from above and is approached by them
/// within the sampling error: a step δ misses a smooth maximum of q′ by at most
/// max|q‴| δ²/8, and one of q″ by at most max|q‴| δ/2.
#[test]
fn quartic_peaks_bound_dense_samples_and_are_reached() {
    let times = [0.0, 0.13, 0.41, 0.5, 0.92, 1.3];
    let values = [0.2, -0.4, 0.1, 0.35, -0.2, 0.0];
    for q in [
        QuarticSpline::procedure1(&times, &values, EndState::REST, EndState::REST),
        QuarticSpline::procedure2(&times, &values, EndState::REST, EndState::REST),
    ] {
        let q = q.expect("valid knots");
        let n = 200_000;
        let (mut v, mut a) = (0.0f64, 0.0f64);
        for k in 0..=n {
            let s = q.state(1.3 * k as f64 / n as f64);
            v = v.max(s.velocity.abs());
            a = a.max(s.acceleration.abs());
        }
        let (pv, pa) = (q.piecewise().peak(1), q.piecewise().peak(2));
        // The jerk of a quartic is linear on each piece: its largest magnitude is at a piece's
        // end, read here from the coefficients (q‴ = 6 c3 + 24 c4 s).
        let pieces = q.piecewise();
        let jerk = pieces
            .coefficients()
            .iter()
            .zip(pieces.times().windows(2))
            .map(|(c, w)| {
                (6.0 * c[3])
                    .abs()
                    .max((6.0 * c[3] + 24.0 * c[4] * (w[1] - w[0])).abs())
            })
            .fold(0.0, f64::max);
        let delta = 1.3 / n as f64;
        // Rounding of the two evaluation routes: 1e-12 (the values are up to 200).
        let (gv, ga) = (pv.value.abs() - v, pa.value.abs() - a);
        assert!(
            gv >= -1e-12 && gv <= jerk * delta * delta / 8.0 + 1e-12,
            "{gv}"
        );
        assert!(ga >= -1e-12 && ga <= jerk * delta / 2.0 + 1e-12, "{ga}");
        assert!((q.velocity(pv.time) - pv.value).abs() < 1e-12);
    }
}

/// Quartic splines are C²: position, velocity and acceleration jumps are rounding; the jerk
/// jumps. The jerk jump at a breakpoint is measured against the pieces' own values.
#[test]
fn quartic_splines_are_c2_and_their_jerk_jumps() {
    let times = [0.0, 0.13, 0.41, 0.5, 0.92, 1.3];
    let values = [0.2, -0.4, 0.1, 0.35, -0.2, 0.0];
    let q = QuarticSpline::procedure1(&times, &values, EndState::REST, EndState::REST)
        .expect("valid knots");
    let c = q.piecewise().continuity();
    assert!(c.position.value.abs() < 1e-14, "{c:?}");
    assert!(c.velocity.value.abs() < 1e-12, "{c:?}");
    assert!(c.acceleration.value.abs() < 1e-10, "{c:?}");
    // Every jerk jump from the coefficients (left piece at its end, right piece at 0): the
    // reported one is the largest, at its breakpoint, with its sign.
    let pieces = q.piecewise();
    let (c3, t) = (pieces.coefficients(), pieces.times());
    let largest = (1..pieces.piece_count())
        .map(|i| {
            let left = 6.0 * c3[i - 1][3] + 24.0 * c3[i - 1][4] * (t[i] - t[i - 1]);
            (6.0 * c3[i][3] - left, t[i])
        })
        .fold((0.0f64, f64::NAN), |a, b| {
            if b.0.abs() > a.0.abs() { b } else { a }
        });
    assert!(largest.0.abs() > 1.0);
    assert!(
        (c.jerk.value - largest.0).abs() < 1e-9 * largest.0.abs(),
        "{c:?} {largest:?}"
    );
    assert_eq!(c.jerk.time, largest.1);
    // One piece: nothing to jump.
    let one = QuinticSpline::clamped(&[0.0, 1.0], &[0.0, 1.0], EndState::REST, EndState::REST)
        .expect("two knots");
    assert_eq!(one.piecewise().continuity().jerk.value, 0.0);
}

/// A C¹ cubic (given velocities) jumps in acceleration: at t = 1 the Hermite pieces through
/// (0, 0), (1, 1), (3, 0) with velocities 0, 0.5, 0 end with q″ = (−6Δ/h + 2v0 + 4v1)/h = −4
/// and start with q″ = (6Δ/h − 4v0 − 2v1)/h = −2.5 (by hand): a jump of +1.5, right minus left.
#[test]
fn a_c1_cubic_jumps_in_acceleration_by_the_hermite_values() {
    let q = knotpath_splines::CubicSpline::with_velocities(
        &[0.0, 1.0, 3.0],
        &[0.0, 1.0, 0.0],
        &[0.0, 0.5, 0.0],
    )
    .expect("valid");
    let c = q.piecewise().continuity();
    assert!(
        c.position.value.abs() < 1e-15 && c.velocity.value.abs() < 1e-15,
        "{c:?}"
    );
    assert!((c.acceleration.value - 1.5).abs() < 1e-14, "{c:?}");
    assert_eq!(c.acceleration.time, 1.0);
}
