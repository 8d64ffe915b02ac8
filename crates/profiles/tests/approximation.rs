//! The slides' function approximations: Fourier, Lagrange, Chebyshev, from functions and from
//! samples, checked against closed forms.

mod common;

use std::f64::consts::{PI, TAU};

use common::close;
use knotpath_profiles::{Chebyshev, Fourier, Lagrange, NodeSpacing, Profile, ProfileError};

#[test]
fn fourier_series_of_a_sawtooth_has_the_textbook_coefficients() {
    // On [−π, π], x = t: A_n = 0, B_n = 2 (−1)^(n+1) / n.
    let f = Fourier::from_fn(-PI, PI, 8, |t| t).unwrap();
    for (n, b) in f.sine().iter().enumerate() {
        let n = (n + 1) as f64;
        let sign = if n as usize % 2 == 1 { 1.0 } else { -1.0 };
        close(*b, 2.0 * sign / n, 1e-12);
    }
    for a in f.cosine() {
        assert!(a.abs() < 1e-12, "{a}");
    }
}

#[test]
fn fourier_series_of_a_parabola_over_a_shifted_period() {
    // t² − 1 on [1, 3] is x²/π² with x = π (t − 2): A_0 = 2/3, A_n = 4 (−1)^n / (π² n²).
    let f = Fourier::from_fn(1.0, 3.0, 6, |t| (t - 2.0) * (t - 2.0)).unwrap();
    close(f.cosine()[0], 2.0 / 3.0, 1e-12);
    for n in 1..=6 {
        let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
        close(
            f.cosine()[n],
            4.0 * sign / (PI * PI * (n * n) as f64),
            1e-12,
        );
        assert!(f.sine()[n - 1].abs() < 1e-12);
    }
}

#[test]
fn fourier_from_samples_recovers_a_trigonometric_polynomial() {
    // q = 1 + 0.5 cos x − 2 sin 2x + 0.25 cos 3x over [0, 2] with 7 samples (2N + 1).
    let (t0, tf) = (0.0, 2.0);
    let law = |t: f64| {
        let x = -PI + TAU * (t - t0) / (tf - t0);
        1.0 + 0.5 * x.cos() - 2.0 * (2.0 * x).sin() + 0.25 * (3.0 * x).cos()
    };
    let samples: Vec<f64> = (0..7)
        .map(|j| law(t0 + (tf - t0) * j as f64 / 7.0))
        .collect();
    let f = Fourier::from_samples(t0, tf, &samples, 3).unwrap();
    let expected_cos = [2.0, 0.5, 0.0, 0.25];
    let expected_sin = [0.0, -2.0, 0.0];
    for (a, e) in f.cosine().iter().zip(expected_cos) {
        close(*a, e, 1e-13);
    }
    for (b, e) in f.sine().iter().zip(expected_sin) {
        close(*b, e, 1e-13);
    }
    for i in 0..=20 {
        let t = 0.1 * i as f64;
        close(f.position(t), law(t), 1e-13);
    }
    // Velocity: d/dt = (2π/T) d/dx; at x = 0 (t = 1): −2·2 cos 0 · π = −4π.
    close(f.velocity(1.0), -4.0 * PI, 1e-12);
}

#[test]
fn fourier_bad_input() {
    assert_eq!(
        Fourier::from_samples(0.0, 1.0, &[1.0, 2.0, 3.0, 4.0], 2),
        Err(ProfileError::TooFew {
            what: "a Fourier series of N harmonics (2N + 1 samples)",
            needed: 5,
            given: 4
        })
    );
    assert!(matches!(
        Fourier::new(0.0, 1.0, vec![1.0, 2.0], vec![]),
        Err(ProfileError::LengthMismatch {
            expected: 1,
            given: 0,
            ..
        })
    ));
    assert!(matches!(
        Fourier::from_fn(0.0, 1.0, 2, |_| f64::NAN),
        Err(ProfileError::NonFinite {
            name: "function value",
            ..
        })
    ));
}

#[test]
fn lagrange_reproduces_polynomials_of_its_degree() {
    // A cubic through 4 unevenly spaced samples, late start time.
    let p = |t: f64| 2.0 - 0.5 * (t - 100.0) + 0.25 * (t - 100.0).powi(3);
    let times = [100.0, 100.3, 101.1, 102.0];
    let values: Vec<f64> = times.iter().map(|&t| p(t)).collect();
    let q = Lagrange::from_samples(&times, &values).unwrap();
    assert_eq!(q.degree(), 3);
    for i in 0..=10 {
        let t = 100.0 + 0.2 * i as f64;
        let s = t - 100.0;
        let state = q.state(t);
        close(state.position, p(t), 1e-12);
        close(state.velocity, -0.5 + 0.75 * s * s, 1e-11);
        close(state.acceleration, 1.5 * s, 1e-11);
        close(state.jerk, 1.5, 1e-10);
    }
}

#[test]
fn lagrange_of_runge_at_chebyshev_nodes_converges_and_at_equispaced_does_not() {
    // Runge's function 1/(1 + 25 x²) on [−1, 1], degree 16.
    let runge = |x: f64| 1.0 / (1.0 + 25.0 * x * x);
    let max_error = |q: &Lagrange| {
        (0..=400)
            .map(|i| {
                let x = -1.0 + i as f64 / 200.0;
                (q.position(x) - runge(x)).abs()
            })
            .fold(0.0, f64::max)
    };
    let cheb = Lagrange::from_fn(-1.0, 1.0, 17, NodeSpacing::Chebyshev, runge).unwrap();
    let equi = Lagrange::from_fn(-1.0, 1.0, 17, NodeSpacing::Equispaced, runge).unwrap();
    // Known values: the Chebyshev interpolant's error is about 0.03 at degree 16 (it decays
    // like 1.22^−n); the equispaced one exceeds 10 near the ends.
    assert!(max_error(&cheb) < 0.05, "{}", max_error(&cheb));
    assert!(max_error(&equi) > 10.0, "{}", max_error(&equi));
    // Both hit every node.
    for q in [&cheb, &equi] {
        for &t in q.times() {
            close(q.position(t), runge(t), 1e-12);
        }
    }
}

#[test]
fn lagrange_bad_input() {
    assert_eq!(
        Lagrange::from_samples(&[0.0, 1.0, 1.0], &[0.0, 1.0, 2.0]),
        Err(ProfileError::UnorderedTimes {
            index: 2,
            time: 1.0,
            previous: 1.0
        })
    );
    assert!(matches!(
        Lagrange::from_samples(&[0.0], &[0.0]),
        Err(ProfileError::TooFew {
            needed: 2,
            given: 1,
            ..
        })
    ));
    assert!(matches!(
        Lagrange::from_samples(&[0.0, 1.0], &[0.0]),
        Err(ProfileError::LengthMismatch {
            expected: 2,
            given: 1,
            ..
        })
    ));
}

#[test]
fn chebyshev_interpolation_is_exact_for_polynomials_and_spectral_for_smooth_laws() {
    // A quintic on [2, 5] is reproduced exactly at degree 5.
    let p = |t: f64| 1.0 - t + 0.5 * t * t * t - 0.01 * t.powi(5);
    let q = Chebyshev::from_fn(2.0, 5.0, 5, p).unwrap();
    for i in 0..=30 {
        let t = 2.0 + 0.1 * i as f64;
        close(q.position(t), p(t), 1e-12);
        close(q.velocity(t), -1.0 + 1.5 * t * t - 0.05 * t.powi(4), 1e-11);
        close(q.acceleration(t), 3.0 * t - 0.2 * t.powi(3), 1e-10);
        close(q.jerk(t), 3.0 - 0.6 * t * t, 1e-9);
    }
    // exp on [0, 1] at degree 12: the truncation error is below 1e-15 · e.
    let e = Chebyshev::from_fn(0.0, 1.0, 12, f64::exp).unwrap();
    for i in 0..=50 {
        let t = i as f64 / 50.0;
        close(e.position(t), t.exp(), 1e-14);
    }
    // T_k coefficients of a known series: x³ = (3 T_1 + T_3)/4 on [−1, 1].
    let cube = Chebyshev::from_fn(-1.0, 1.0, 3, |x| x * x * x).unwrap();
    for (c, expected) in cube.coefficients().iter().zip([0.0, 0.75, 0.0, 0.25]) {
        assert!((c - expected).abs() < 1e-15, "{c} vs {expected}");
    }
}

#[test]
fn chebyshev_least_squares_from_samples() {
    // Noise-free samples of a quadratic at 11 times, fitted at degree 2: exact.
    let times: Vec<f64> = (0..11).map(|i| 0.3 * i as f64).collect();
    let values: Vec<f64> = times.iter().map(|t| 2.0 - t + 0.5 * t * t).collect();
    let q = Chebyshev::from_samples(&times, &values, 2).unwrap();
    for (t, v) in times.iter().zip(&values) {
        close(q.position(*t), *v, 1e-13);
    }
    close(q.acceleration(1.0), 1.0, 1e-12);
    // A line fitted to ±1 alternating noise about zero: the fit is the mean (a known
    // least-squares answer), here 1/11 for 6 ones and 5 minus-ones at even and odd places.
    let noise: Vec<f64> = (0..11)
        .map(|i| if i % 2 == 0 { 1.0 } else { -1.0 })
        .collect();
    let flat = Chebyshev::from_samples(&times, &noise, 0).unwrap();
    close(flat.position(1.7), 1.0 / 11.0, 1e-14);
    // Too few samples for the degree.
    assert!(matches!(
        Chebyshev::from_samples(&times[..3], &values[..3], 3),
        Err(ProfileError::TooFew {
            needed: 4,
            given: 3,
            ..
        })
    ));
    assert!(matches!(
        Chebyshev::from_fn(0.0, 1.0, 0, f64::exp),
        Err(ProfileError::TooFew { .. })
    ));
}
