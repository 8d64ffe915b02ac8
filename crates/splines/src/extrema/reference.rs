//! The peaks and ranges from the closed-form roots against those from bisection to the last
//! bit (the reference), on random pieces of degree 2 to 5.
//!
//! # The bound
//! Let S = Σₖ |cₖ| hᵏ for a piece's q⁽ᵈ⁾ (ascending cₖ on [0, h]): it bounds |q⁽ᵈ⁾| on the
//! piece and the rounding of Horner's rule there, γ₂ₙS ≈ 2nεS ≤ 2.3e-15 S for degree 5. A
//! root ŝ of q⁽ᵈ⁺¹⁾ off by δ from a simple root r changes the value by
//! ½ |q⁽ᵈ⁺²⁾(r)| δ² (second order, as q⁽ᵈ⁺¹⁾(r) = 0), below rounding for δ/h ≲ 10⁻⁸; a pair of
//! close roots that one method finds and the other not differs by at most
//! max|q⁽ᵈ⁺¹⁾| · δ over the stretch between them, which is as small. Both methods evaluate
//! the same Horner's rule at the piece ends, so the two peaks differ by at most about
//! 2γ₂ₙS ≈ 5e-15 S. The test asserts [`PEAK_TOLERANCE`] = 1e-14 S, twice that (200,000
//! random cases of these strategies gave at most 2.2e-16 S); larger differences would mean a
//! missed or misplaced root.

use proptest::prelude::*;

use crate::PiecewisePolynomial;
use crate::roots::bisection_roots_in;

/// |closed form − bisection| ≤ this × S for peak and range values (module docs).
const PEAK_TOLERANCE: f64 = 1e-14;

/// Ascending coefficients of lead · Π (s − rᵢ) · Π ((s − α)² + β²).
fn from_roots(lead: f64, roots: &[f64], pairs: &[(f64, f64)]) -> Vec<f64> {
    let mut p = vec![lead];
    let mut times = |factor: &[f64]| {
        let mut next = vec![0.0; p.len() + factor.len() - 1];
        for (i, a) in p.iter().enumerate() {
            for (j, b) in factor.iter().enumerate() {
                next[i + j] += a * b;
            }
        }
        p = next;
    };
    for &r in roots {
        times(&[-r, 1.0]);
    }
    for &(alpha, beta) in pairs {
        times(&[alpha * alpha + beta * beta, -2.0 * alpha, 1.0]);
    }
    p
}

/// The antiderivative of `g` with constant term `constant`.
fn integrate(g: &[f64], constant: f64) -> Vec<f64> {
    std::iter::once(constant)
        .chain(g.iter().enumerate().map(|(k, gk)| gk / (k + 1) as f64))
        .collect()
}

/// One piece of degree 2 to 5 (6 coefficients, zero-padded) and its duration.
fn piece() -> impl Strategy<Value = ([f64; 6], f64)> {
    prop_oneof![random_coefficients(), placed_roots()]
}

/// Coefficients of the size of the values they make (cₖhᵏ in [−1, 1]), sometimes with a
/// leading one 10⁻¹⁴ to 1 times that.
fn random_coefficients() -> impl Strategy<Value = ([f64; 6], f64)> {
    (
        2usize..=5,
        proptest::array::uniform6(-1.0f64..1.0),
        0.02f64..3.0,
        prop_oneof![Just(0.0), 0.0f64..14.0],
    )
        .prop_map(|(n, raw, h, tiny)| {
            let mut c = [0.0; 6];
            for k in 0..=n {
                c[k] = raw[k] / h.powi(k as i32);
            }
            c[n] *= 10f64.powf(-tiny);
            (c, h)
        })
}

/// How one root of q⁽ᵈ⁺¹⁾ is placed, as a fraction of the piece.
#[derive(Debug, Clone)]
enum Place {
    /// Uniform inside.
    Inside(f64),
    /// Exactly at a piece end (0 or 1).
    End(bool),
    /// 10⁻ᵍ after the previous root (a close pair).
    Close(f64),
    /// Outside the piece.
    Outside(f64),
}

fn place() -> impl Strategy<Value = Place> {
    prop_oneof![
        4 => (0.0f64..1.0).prop_map(Place::Inside),
        1 => any::<bool>().prop_map(Place::End),
        1 => (3.0f64..10.0).prop_map(Place::Close),
        1 => prop_oneof![-1.0f64..-0.01, 1.01f64..2.0].prop_map(Place::Outside),
    ]
}

/// A piece q of degree n whose derivative q⁽ᵈ⁺¹⁾ (degree 1 to 4) has roots placed by
/// construction, some of them possibly a complex pair α ± iβ (β down to 10⁻⁸: nearly a double
/// root), integrated back with random constants.
fn placed_roots() -> impl Strategy<Value = ([f64; 6], f64)> {
    (
        2usize..=5,
        0usize..4,
        proptest::collection::vec(place(), 4),
        prop_oneof![Just(None), (0.0f64..1.0, 1.0f64..8.0).prop_map(Some)],
        (-3.0f64..3.0, any::<bool>()),
        proptest::array::uniform4(-1.0f64..1.0),
        0.02f64..3.0,
    )
        .prop_map(|(n, d, places, pair, (lead, negative), constants, h)| {
            let d = d.min(n - 2);
            let count = n - d - 1;
            let mut roots: Vec<f64> = Vec::new();
            for place in &places[..count] {
                let f = match *place {
                    Place::Inside(f) | Place::Outside(f) => f,
                    Place::End(right) => f64::from(u8::from(right)),
                    Place::Close(g) => roots.last().map_or(0.5, |r| r / h) + 10f64.powf(-g),
                };
                roots.push(f * h);
            }
            let mut pairs = Vec::new();
            if let (Some((alpha, g)), true) = (pair, count >= 2) {
                roots.truncate(count - 2);
                pairs.push((alpha * h, 10f64.powf(-g) * h));
            }
            let lead = 10f64.powf(lead).copysign(if negative { -1.0 } else { 1.0 });
            let mut p = from_roots(lead, &roots, &pairs);
            for constant in &constants[..=d] {
                p = integrate(&p, *constant);
            }
            let mut c = [0.0; 6];
            c[..p.len()].copy_from_slice(&p);
            (c, h)
        })
}

/// S = Σₖ |cₖ| hᵏ of each piece's derivative `d`, the largest over the pieces.
fn scale(spline: &PiecewisePolynomial<6>, d: usize) -> f64 {
    let mut out = [0.0; crate::MAX_COEFFICIENTS];
    spline
        .coefficients()
        .iter()
        .zip(spline.times().windows(2))
        .map(|(c, t)| {
            let m = crate::roots::derive(c, d, &mut out);
            let h = t[1] - t[0];
            out[..m]
                .iter()
                .enumerate()
                .map(|(k, x)| x.abs() * h.powi(k as i32))
                .sum::<f64>()
        })
        .fold(0.0, f64::max)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4096))]

    #[test]
    fn closed_forms_give_the_peaks_and_ranges_of_bisection(
        pieces in proptest::collection::vec(piece(), 1..=3), t0 in -2.0f64..2.0
    ) {
        let mut times = vec![t0];
        for (_, h) in &pieces {
            let last = times[times.len() - 1];
            times.push(last + h);
        }
        let spline = PiecewisePolynomial::from_parts(
            times,
            pieces.iter().map(|(c, _)| *c).collect(),
        );
        for d in 0..=5 {
            let bound = PEAK_TOLERANCE * scale(&spline, d);
            let (fast, reference) = (
                spline.peak(d),
                spline.peak_by(d, bisection_roots_in),
            );
            prop_assert!(
                (fast.value.abs() - reference.value.abs()).abs() <= bound,
                "peak({}) {:?} vs {:?}, bound {:e}", d, fast, reference, bound
            );
            let ((low, high), (ref_low, ref_high)) =
                (spline.range(d), spline.range_by(d, bisection_roots_in));
            prop_assert!(
                (low.value - ref_low.value).abs() <= bound
                    && (high.value - ref_high.value).abs() <= bound,
                "range({}) {:?} {:?} vs {:?} {:?}, bound {:e}",
                d, low, high, ref_low, ref_high, bound
            );
        }
    }
}
