//! The roots on (0, h] against roots known by construction and against bisection.
//!
//! # The bound on root positions
//! A root u of q (in u = s/h) that the closed form and the polish leave with the residual of
//! Horner's rule, |q(û)| ≲ γ₂ₙ Σₖ |aₖ| |u|ᵏ, is off by at most that over |q′(u)|; building q
//! from its roots rounds its coefficients by about nε relative as well. The tests assert
//! |û − u| ≤ [`ROOT_TOLERANCE`] · ε · κ with κ = Σₖ |aₖ| |u|ᵏ / |q′(u)|, the root's condition
//! number, in units of h. ROOT_TOLERANCE = 32 covers that 2n + n for degree 7 with a margin
//! (200,000 random cases of the property below gave at most 1.5, bisection 1.1).

use proptest::prelude::*;

use super::*;

/// The factor of ε κ within which a root must be found (module docs).
const ROOT_TOLERANCE: f64 = 32.0;

/// Ascending coefficients of lead · Π (s − rᵢ).
fn from_roots(lead: f64, roots: &[f64]) -> Vec<f64> {
    let mut p = vec![lead];
    for &r in roots {
        let mut next = vec![0.0; p.len() + 1];
        for (i, a) in p.iter().enumerate() {
            next[i] -= a * r;
            next[i + 1] += a;
        }
        p = next;
    }
    p
}

/// q(s) and q′(s) by Horner's rule.
fn value_and_slope(q: &[f64], s: f64) -> (f64, f64) {
    q.iter()
        .rev()
        .fold((0.0, 0.0), |(f, df), &qk| (f * s + qk, df * s + f))
}

fn found(c: &[f64], h: f64) -> Vec<f64> {
    let mut out = [0.0; MAX_COEFFICIENTS];
    let n = roots_in(c, h, &mut out);
    out[..n].to_vec()
}

/// The condition number of the root `s` of `c` on [0, h], in units of h.
fn condition(c: &[f64], h: f64, s: f64) -> f64 {
    let absolute: f64 = c
        .iter()
        .enumerate()
        .map(|(k, ck)| (ck * s.powi(k as i32)).abs())
        .sum();
    let (_, slope) = value_and_slope(c, s);
    absolute / (slope * h).abs()
}

#[test]
fn roots_of_a_cubic_with_three_roots() {
    // (s − 0.2)(s − 0.5)(s − 0.9) = s³ − 1.6 s² + 0.73 s − 0.09
    let roots = found(&[-0.09, 0.73, -1.6, 1.0], 1.0);
    assert_eq!(roots.len(), 3);
    for (r, e) in roots.iter().zip([0.2, 0.5, 0.9]) {
        assert!((r - e).abs() < 1e-15, "{r} vs {e}");
    }
}

#[test]
fn two_close_roots_in_one_stretch_are_both_found() {
    // (s − 0.5)(s − 0.501). (Closer roots are ill-conditioned: a root moves by about
    // ε / |p′(r)| = ε / (r₂ − r₁).)
    let (r1, r2) = (0.5, 0.501);
    let roots = found(&[r1 * r2, -(r1 + r2), 1.0], 1.0);
    assert_eq!(roots.len(), 2);
    assert!((roots[0] - r1).abs() < 1e-12 && (roots[1] - r2).abs() < 1e-12);
}

#[test]
fn constants_and_zero_have_no_roots() {
    assert!(found(&[3.0], 1.0).is_empty());
    assert!(found(&[0.0, 0.0], 1.0).is_empty());
    assert!(found(&[], 1.0).is_empty());
}

#[test]
fn bernstein_coefficients_decide_the_sign() {
    // 1 − 3u + 3u²: Bernstein coefficients 1, −1/2, 1 change sign, although q > 0 on [0, 1]
    // (its minimum 1/4 at u = 1/2): the test is sufficient, not necessary.
    assert!(!one_signed(&[1.0, -3.0, 3.0]));
    // (u + 0.5)(u + 2) > 0 on [0, 1]: coefficients 1, 1 + 2.5/2, 1 + 2.5 + 1, all positive.
    assert!(one_signed(&[1.0, 2.5, 1.0]));
    // −(u − 0.3)² − 0.01 < 0: coefficients −0.1, −0.1 + 0.3 = 0.2 (> 0): not decided.
    assert!(!one_signed(&[-0.1, 0.6, -1.0]));
    // −2 + u³ on [0, 1]: all Bernstein coefficients −2 except the last, −1.
    assert!(one_signed(&[-2.0, 0.0, 0.0, 1.0]));
    // A root at u = 1 exactly (1 − u): the last coefficient is 0, so not excluded.
    assert!(!one_signed(&[1.0, -1.0]));
}

#[test]
fn derivatives_of_ascending_coefficients() {
    let mut out = [0.0; MAX_COEFFICIENTS];
    // p = 1 + 2s + 3s² + 4s³: p'' = 6 + 24 s
    let m = derive(&[1.0, 2.0, 3.0, 4.0], 2, &mut out);
    assert_eq!(&out[..m], &[6.0, 24.0]);
}

#[test]
fn every_degree_on_an_uneven_interval() {
    // Roots 0.03, 0.11, 0.17, 0.26, 0.29, 0.31, 0.38 of s ∈ (0, 0.4], and one outside at
    // 0.55, for degrees 1 to 7 (the last two by bisection), leading coefficient −250.
    let inside = [0.03, 0.11, 0.17, 0.26, 0.29, 0.31, 0.38];
    for degree in 1..=7 {
        let mut roots = inside[..degree - 1].to_vec();
        roots.push(0.55);
        let c = from_roots(-250.0, &roots);
        let got = found(&c, 0.4);
        assert_eq!(got.len(), degree - 1, "degree {degree}: {got:?}");
        for (g, e) in got.iter().zip(&roots) {
            let bound = ROOT_TOLERANCE * f64::EPSILON * condition(&c, 0.4, *e) * 0.4;
            assert!((g - e).abs() <= bound, "degree {degree}: {g} vs {e}");
        }
    }
}

#[test]
fn roots_at_the_ends_are_kept_only_at_h() {
    // s (s − 0.5)(s − 1) on (0, 1]: 0 is not in the interval, 1 is (or is the end anyway).
    let got = found(&from_roots(2.0, &[0.0, 0.5, 1.0]), 1.0);
    assert!(got == [0.5, 1.0] || got == [0.5], "{got:?}");
    // A quadratic whose roots are exactly 0 and h.
    let got = found(&[0.0, -0.75, 1.0], 0.75);
    assert!(got.is_empty() || got == [0.75], "{got:?}");
}

#[test]
fn a_tiny_leading_coefficient_is_kept_and_a_negligible_one_dropped() {
    // λ s³ + (s − 0.25)(s − 0.75) on (0, 1]: a third root near −1/λ, the other two within
    // about λ of 0.25 and 0.75, to rounding of the whole cubic's value (a residual within
    // Horner's rounding, 4ε here), from λ = 0.1 down to below the threshold 4ε (dropped).
    let mut c = from_roots(1.0, &[0.25, 0.75]);
    c.push(0.0);
    for lead in [
        1e-1,
        1e-4,
        3e-8,
        1e-10,
        1e-13,
        8.0 * NEGLIGIBLE_LEADING,
        NEGLIGIBLE_LEADING,
        1e-17,
    ] {
        c[3] = lead;
        let got = found(&c, 1.0);
        assert_eq!(got.len(), 2, "{lead:e}: {got:?}");
        for g in &got {
            let (value, _) = value_and_slope(&c, *g);
            assert!(
                value.abs() <= 4.0 * f64::EPSILON,
                "{lead:e}, {g}: {value:e}"
            );
        }
    }
    // The same for a quartic: λ s⁴ + (s − 0.1)(s − 0.4)(s − 0.8), and with a negative λ.
    let mut c = from_roots(1.0, &[0.1, 0.4, 0.8]);
    c.push(0.0);
    for lead in [0.01, 2.7e-8, -1e-9, 1e-12, -3.0 * NEGLIGIBLE_LEADING, 1e-18] {
        c[4] = lead;
        let got = found(&c, 1.0);
        assert_eq!(got.len(), 3, "{lead:e}: {got:?}");
        for g in &got {
            let (value, _) = value_and_slope(&c, *g);
            assert!(
                value.abs() <= 4.0 * f64::EPSILON,
                "{lead:e}, {g}: {value:e}"
            );
        }
    }
}

#[test]
fn a_double_root_that_is_an_exact_zero() {
    // (s − 0.5)² on (0, 1]: not an extremum of the antiderivative, found or not; nothing else.
    let got = found(&[0.25, -1.0, 1.0], 1.0);
    assert!(got.is_empty() || got == [0.5], "{got:?}");
}

#[test]
fn non_finite_coefficients_have_no_roots_and_do_not_hang() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for k in 0..5 {
            let mut c = [0.0144, -0.234, 1.07, -1.8, 1.0];
            c[k] = bad;
            assert!(found(&c, 1.0).is_empty());
        }
        // A non-finite or negative duration: no interval.
        assert!(found(&[-0.25, 1.0], bad).is_empty());
    }
    assert!(found(&[-0.25, 1.0], -1.0).is_empty());
    // Coefficients whose scaled form overflows: bisection on the unscaled polynomial.
    let roots = [1e60, 2e60, 3e60, 4e60];
    let c = from_roots(1.0, &roots);
    let got = found(&c, 1e80);
    assert_eq!(got.len(), 4, "{got:?}");
    for (g, e) in got.iter().zip(roots) {
        assert!((g - e).abs() <= 1e-12 * e, "{g:e} vs {e:e}");
    }
}

/// Roots as fractions of the piece, at least 10⁻³ apart and from the ends, a degree 1 to 7.
fn separated_roots() -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(0.001f64..0.999, 1..=7).prop_filter("separated", |f| {
        let mut sorted = f.clone();
        sorted.sort_by(f64::total_cmp);
        sorted.windows(2).all(|w| w[1] - w[0] >= 1e-3)
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2048))]

    #[test]
    fn roots_by_construction_are_found_to_their_condition(
        fractions in separated_roots(),
        outside in proptest::collection::vec(prop_oneof![-2.0f64..-0.01, 1.01f64..3.0], 0..=2),
        lead in -4.0f64..4.0,
        negative in any::<bool>(),
        h in 0.01f64..4.0,
    ) {
        let mut roots: Vec<f64> = fractions.iter().map(|f| f * h).collect();
        roots.truncate(7 - outside.len());
        roots.sort_by(f64::total_cmp);
        let inside = roots.clone();
        roots.extend(outside.iter().map(|f| f * h));
        let lead = 10f64.powf(lead) * if negative { -1.0 } else { 1.0 };
        let c = from_roots(lead, &roots);
        // Roots so ill-conditioned that rounding may merge them are not counted on.
        let worst = inside.iter().map(|&e| condition(&c, h, e)).fold(0.0, f64::max);
        prop_assume!(ROOT_TOLERANCE * f64::EPSILON * worst < 1e-4);
        let got = found(&c, h);
        let mut reference = [0.0; MAX_COEFFICIENTS];
        let n = bisection_roots_in(&c, h, &mut reference);
        prop_assert_eq!(got.len(), inside.len(), "{:?} vs {:?}", got, inside);
        prop_assert_eq!(n, inside.len());
        for ((g, e), r) in got.iter().zip(&inside).zip(&reference) {
            let bound = ROOT_TOLERANCE * f64::EPSILON * condition(&c, h, *e) * h;
            prop_assert!((g - e).abs() <= bound, "{} vs {}, bound {:e}", g, e, bound);
            prop_assert!((g - r).abs() <= 2.0 * bound, "{} vs bisection {}", g, r);
        }
    }
}
