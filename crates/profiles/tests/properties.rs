//! Property tests: random conditions are met, and every law's derivatives agree with central
//! finite differences of the quantity below them.

mod common;

use knotpath_profiles::{
    Boundary, Chebyshev, Condition, Cycloid, Endpoint, Fourier, Harmonic, Lagrange, Limits,
    NodeSpacing, Polynomial, Profile, Trapezoidal,
};
use proptest::prelude::*;

/// Relative tolerance of the finite-difference checks. The five-point stencil with
/// h = 5e-4 T has truncation error h⁴ |f⁽⁵⁾| / 30 and rounding error about 1.5 ε |f| / h; for
/// the laws generated here (at most two periods over T) both stay below 1e-9 of the scale
/// |f|/T + |f'|, so 1e-8 leaves a tenfold margin.
const FD_TOLERANCE: f64 = 1e-8;

/// Relative tolerance for conditions being met.
const CONDITION_TOLERANCE: f64 = 1e-9;

/// Checks q' against the five-point central difference of q, q'' against that of q', and q'''
/// against that of q'', at `t` (which must be 2h inside a smooth piece).
fn check_derivatives(p: &impl Profile, t: f64) -> Result<(), TestCaseError> {
    let h = 5e-4 * p.duration();
    let levels = |t: f64| {
        let s = p.state(t);
        [s.position, s.velocity, s.acceleration, s.jerk]
    };
    let stencil = [
        levels(t - 2.0 * h),
        levels(t - h),
        levels(t + h),
        levels(t + 2.0 * h),
    ];
    let here = levels(t);
    for k in 0..3 {
        let f: Vec<f64> = stencil.iter().map(|l| l[k]).collect();
        let numeric = (f[0] - 8.0 * f[1] + 8.0 * f[2] - f[3]) / (12.0 * h);
        let analytic = here[k + 1];
        let magnitude = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let scale = magnitude / p.duration() + analytic.abs();
        prop_assert!(
            (numeric - analytic).abs() <= FD_TOLERANCE * scale.max(1e-300),
            "derivative {} at t = {t}: analytic {analytic}, finite difference {numeric}",
            k + 1
        );
    }
    Ok(())
}

/// A start time, sometimes far from zero, and a duration.
fn interval() -> impl Strategy<Value = (f64, f64)> {
    (
        prop_oneof![Just(0.0), -5.0..5.0, 990.0..1010.0],
        0.2..5.0f64,
    )
}

/// Hermite-type conditions: 2 to 4 distinct times, the first with position and velocity, the
/// others with consecutive derivative orders 0..r (r = 1 or 2), values in [−10, 10]: 3 to 8
/// conditions (the most a `Polynomial` takes). Such a set always determines the polynomial.
fn hermite_conditions() -> impl Strategy<Value = Vec<Condition>> {
    (
        interval(),
        prop::collection::vec((0.05..1.0f64, 1usize..=2), 1..=3),
    )
        .prop_flat_map(|((t0, span), gaps)| {
            let total_gap: f64 = gaps.iter().map(|g| g.0).sum();
            let mut times = vec![(t0, 0)];
            let mut acc = 0.0;
            let mut orders = vec![];
            for (i, (gap, r)) in gaps.iter().enumerate() {
                acc += gap;
                times.push((t0 + span * acc / total_gap, i + 1));
                orders.push(*r);
            }
            orders.insert(0, 2);
            let count: usize = orders.iter().sum();
            prop::collection::vec(-10.0..10.0f64, count).prop_map(move |values| {
                let mut v = values.into_iter();
                times
                    .iter()
                    .zip(&orders)
                    .flat_map(|(&(t, _), &r)| (0..r).map(move |k| (t, k)))
                    .map(|(t, k)| Condition::new(t, k, v.next().unwrap_or(0.0)))
                    .collect()
            })
        })
}

/// Σ_j |c_j| · |d^k/dτ^k τ^j| at τ: the magnitude of the terms the k-th derivative sums.
fn term_magnitude(c: &[f64], tau: f64, k: usize) -> f64 {
    c.iter()
        .enumerate()
        .skip(k)
        .map(|(j, cj)| {
            let factor: f64 = (j + 1 - k..=j).map(|m| m as f64).product();
            (cj * factor * tau.powi((j - k) as i32)).abs()
        })
        .sum()
}

proptest! {
    #[test]
    fn random_conditions_are_met(conditions in hermite_conditions()) {
        let q = Polynomial::from_conditions(&conditions).unwrap();
        prop_assert_eq!(q.degree() + 1, conditions.len());
        for c in &conditions {
            let s = q.state(c.time);
            let got = [s.position, s.velocity, s.acceleration, s.jerk][c.derivative];
            // Relative to the size of the terms summed at that point (the condition of
            // evaluating the polynomial there): a zero velocity between two steep flanks is
            // a difference of terms of order 1e3, and is met to that scale.
            let scale = term_magnitude(&q.local_coefficients(), c.time - q.start_time(), c.derivative);
            prop_assert!(
                (got - c.value).abs() <= CONDITION_TOLERANCE * c.value.abs().max(scale),
                "derivative {} at {}: wanted {}, got {} (scale {})", c.derivative, c.time, c.value, got, scale
            );
        }
    }

    #[test]
    fn cubic_and_quintic_meet_their_ends(
        (t0, span) in interval(),
        ends in prop::array::uniform6(-10.0..10.0f64),
    ) {
        let [q0, qf, v0, vf, a0, af] = ends;
        let tf = t0 + span;
        let q = Polynomial::quintic(t0, tf, Boundary::new(q0, v0, a0), Boundary::new(qf, vf, af)).unwrap();
        let (s0, s1) = (q.state(t0), q.state(tf));
        for (got, want) in [
            (s0.position, q0), (s0.velocity, v0), (s0.acceleration, a0),
            (s1.position, qf), (s1.velocity, vf), (s1.acceleration, af),
        ] {
            prop_assert!((got - want).abs() <= CONDITION_TOLERANCE * want.abs().max(1.0));
        }
        let c = Polynomial::cubic(t0, tf, Endpoint::new(q0, v0), Endpoint::new(qf, vf)).unwrap();
        let (s0, s1) = (c.state(t0), c.state(tf));
        for (got, want) in [(s0.position, q0), (s0.velocity, v0), (s1.position, qf), (s1.velocity, vf)] {
            prop_assert!((got - want).abs() <= CONDITION_TOLERANCE * want.abs().max(1.0));
        }
    }

    #[test]
    fn polynomial_derivatives_match_finite_differences(
        (t0, span) in interval(),
        ends in prop::array::uniform6(-10.0..10.0f64),
        at in 0.01..0.99f64,
    ) {
        let [q0, qf, v0, vf, a0, af] = ends;
        let q = Polynomial::quintic(
            t0, t0 + span, Boundary::new(q0, v0, a0), Boundary::new(qf, vf, af),
        ).unwrap();
        check_derivatives(&q, t0 + at * span)?;
        let c = Polynomial::cubic(t0, t0 + span, Endpoint::new(q0, v0), Endpoint::new(qf, vf)).unwrap();
        check_derivatives(&c, t0 + at * span)?;
    }

    #[test]
    fn harmonic_and_cycloid_derivatives_match_finite_differences(
        (t0, span) in interval(),
        a in prop::array::uniform4(-10.0..10.0f64),
        periods in 0.1..2.0f64,
        at in 0.01..0.99f64,
    ) {
        let w = std::f64::consts::TAU * periods / span;
        let t = t0 + at * span;
        check_derivatives(&Harmonic::new(t0, t0 + span, a[0], a[1], w, a[3]).unwrap(), t)?;
        check_derivatives(&Harmonic::rest_to_rest(t0, t0 + span, a[0], a[1]).unwrap(), t)?;
        check_derivatives(&Cycloid::new(t0, t0 + span, a[0], a[1], a[2], w).unwrap(), t)?;
        check_derivatives(&Cycloid::rest_to_rest(t0, t0 + span, a[0], a[1]).unwrap(), t)?;
    }

    #[test]
    fn rest_to_rest_laws_meet_their_ends((t0, span) in interval(), q0 in -10.0..10.0f64, qf in -10.0..10.0f64) {
        let tf = t0 + span;
        let h = Harmonic::rest_to_rest(t0, tf, q0, qf).unwrap();
        let c = Cycloid::rest_to_rest(t0, tf, q0, qf).unwrap();
        for p in [&h as &dyn Profile, &c] {
            prop_assert!((p.position(t0) - q0).abs() <= 1e-12 * q0.abs().max(1.0));
            prop_assert!((p.position(tf) - qf).abs() <= 1e-12 * qf.abs().max(1.0));
            prop_assert!(p.velocity(t0).abs() <= 1e-12 * (qf - q0).abs().max(1.0) / span);
            prop_assert!(p.velocity(tf).abs() <= 1e-12 * (qf - q0).abs().max(1.0) / span);
        }
        // The cycloid also starts and stops with zero acceleration.
        prop_assert!(c.acceleration(t0).abs() <= 1e-12 * (qf - q0).abs().max(1.0) / (span * span));
        prop_assert!(c.acceleration(tf).abs() <= 1e-11 * (qf - q0).abs().max(1.0) / (span * span));
    }

    #[test]
    fn trapezoidal_derivatives_match_finite_differences_within_pieces(
        (t0, span) in interval(),
        q0 in -10.0..10.0f64,
        qf in -10.0..10.0f64,
        blend_fraction in 0.05..0.5f64,
        at in 0.0..1.0f64,
    ) {
        let p = Trapezoidal::with_blend(t0, t0 + span, q0, qf, blend_fraction * span).unwrap();
        let tb = p.blend_time();
        let h = 5e-4 * span;
        // A point of one of the three pieces, 2h clear of the switches.
        let margin = 2.5 * h;
        let t = t0 + margin + at * (span - 2.0 * margin);
        let switches = [t0 + tb, t0 + span - tb];
        prop_assume!(switches.iter().all(|s| (t - s).abs() > margin));
        check_derivatives(&p, t)?;
        // The move arrives, and at rest.
        prop_assert!((p.position(t0 + span) - qf).abs() <= 1e-12 * qf.abs().max(1.0));
        prop_assert!(p.velocity(t0 + span).abs() <= 1e-12);
    }

    #[test]
    fn trapezoidal_limits_are_respected(
        q0 in -10.0..10.0f64,
        qf in -10.0..10.0f64,
        v in 0.1..5.0f64,
        a in 0.1..20.0f64,
        stretch in 1.0..3.0f64,
    ) {
        let limits = Limits { velocity: v, acceleration: a };
        let fastest = Trapezoidal::time_optimal(0.0, q0, qf, limits).unwrap();
        let tf = fastest.end_time() * stretch;
        prop_assume!(tf > 0.0);
        let slower = Trapezoidal::with_limits(0.0, tf, q0, qf, limits).unwrap();
        for p in [fastest, slower] {
            prop_assert!(p.cruise_velocity().abs() <= v * (1.0 + 1e-12));
            prop_assert!(p.blend_acceleration().abs() <= a * (1.0 + 1e-12));
            prop_assert!((p.position(p.end_time()) - qf).abs() <= 1e-12 * qf.abs().max(1.0));
        }
        // Any shorter duration is infeasible for the same limits.
        if fastest.duration() > 0.0 {
            let tight = Trapezoidal::with_limits(0.0, fastest.duration() * 0.999, q0, qf, limits);
            prop_assert!(tight.is_err());
        }
    }

    #[test]
    fn approximation_derivatives_match_finite_differences(
        (t0, span) in interval(),
        coefficients in prop::collection::vec(-5.0..5.0f64, 5),
        at in 0.01..0.99f64,
    ) {
        let tf = t0 + span;
        let t = t0 + at * span;
        let fourier = Fourier::new(t0, tf, coefficients[..3].to_vec(), coefficients[3..].to_vec()).unwrap();
        check_derivatives(&fourier, t)?;
        check_derivatives(&Chebyshev::new(t0, tf, coefficients.clone()).unwrap(), t)?;
        let lagrange = Lagrange::from_fn(t0, tf, 5, NodeSpacing::Chebyshev, |s| {
            ((s - t0) / span * coefficients[0]).sin()
        }).unwrap();
        check_derivatives(&lagrange, t)?;
    }
}
