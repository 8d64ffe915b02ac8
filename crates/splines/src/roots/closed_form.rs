//! Closed forms for the real roots of polynomials of degree 1 to 4, in ascending coefficients
//! whose leading one is not zero (the caller has dropped negligible leading coefficients).
//!
//! Each routine returns its roots unsorted (the cubic and the quartic polish their largest
//! root before deflating by it, the rest not), and may return a double root of a pair whose
//! discriminant rounding has pushed just below zero: an extra candidate is harmless for the
//! extrema (any point of the interval is one), a missed one is not. The caller polishes the
//! roots of cubics and quartics by Newton's method on the full polynomial.

/// √3 / 2.
const HALF_SQRT_3: f64 = 0.866_025_403_784_438_6;

/// Up to four roots, and how many.
pub(super) type Found = ([f64; 4], usize);

/// The root of a₁u + a₀.
pub(super) fn linear(a: [f64; 2]) -> Found {
    ([-a[0] / a[1], 0.0, 0.0, 0.0], 1)
}

/// The real roots of a₂u² + a₁u + a₀ by the formula without cancellation: q = −(a₁ ± √D)/2
/// with the sign of a₁, roots q/a₂ and a₀/q. A discriminant D = a₁² − 4a₂a₀ below zero only
/// by its rounding (at most 4ε(a₁² + 4|a₂a₀|)) gives the double root −a₁/(2a₂). The
/// coefficients come near 1 in size from the caller, and at most about (4ε)⁻⁶ ≈ 10⁹⁰ from the
/// deflations in [`cubic`] and [`quartic`], so the squares do not overflow.
pub(super) fn quadratic(a: [f64; 3]) -> Found {
    let [c, b, lead] = a;
    let disc = b * b - 4.0 * lead * c;
    if disc < 0.0 {
        let tolerance = 4.0 * f64::EPSILON * (b * b + 4.0 * (lead * c).abs());
        if disc >= -tolerance {
            return ([-0.5 * b / lead, 0.0, 0.0, 0.0], 1);
        }
        return ([0.0; 4], 0);
    }
    let q = -0.5 * (b + disc.sqrt().copysign(b));
    if q == 0.0 {
        // b = 0 and D = 0, so c = 0: the double root 0.
        return ([0.0; 4], 1);
    }
    ([q / lead, c / q, 0.0, 0.0], 2)
}

/// The real roots of a₃u³ + a₂u² + a₁u + a₀: for the monic u³ + bu² + cu + d, with
/// Q = (b² − 3c)/9 and R = (2b³ − 9bc + 27d)/54, the largest of three real roots is
/// −2√Q cos((θ + 2πk)/3) − b/3 with cos θ = R/√Q³ when R² < Q³ (the trigonometric form, the
/// k for which the two terms add), otherwise the one real root is A + B − b/3 of Cardano's
/// formula with A = −sgn R ∛(|R| + √(R² − Q³)) and B = Q/A, taken so that nothing cancels.
///
/// That root r is polished by Newton's method on the monic cubic, and the other two are the
/// roots of the deflated quadratic u² + βu + γ. Deflation runs from the constant term,
/// γ = −d/r and β = (γ − c)/r, when r is the largest root (|r|³ ≥ |d|, the product of the
/// three), and from the leading one, β = b + r and γ = c + rβ, when it is the smallest: each
/// is stable that way. The formula alone would give the other roots only to about ε|b|, which
/// is poor when a tiny leading coefficient puts r far away, and the branch (R² < Q³ or not)
/// is rounding where two roots nearly coincide: the quadratic's own discriminant decides.
pub(super) fn cubic(a: [f64; 4]) -> Found {
    let inv = 1.0 / a[3];
    let monic = [a[0] * inv, a[1] * inv, a[2] * inv, 1.0];
    let [d, c, b, _] = monic;
    let b3 = b / 3.0;
    let q = b3 * b3 - c / 3.0;
    let r = (b3 * b3 - 0.5 * c) * b3 + 0.5 * d;
    let (q3, r2) = (q * q * q, r * r);
    let root = if r2 < q3 {
        let sqrt_q = q.sqrt();
        let cos_theta = (r / (sqrt_q * q)).clamp(-1.0, 1.0);
        let phi = cos_theta.acos() / 3.0;
        let k = -2.0 * sqrt_q;
        // k cos φ − b/3 (cos φ ≥ 1/2) is the largest root for b ≥ 0, and
        // k cos(φ + 2π/3) − b/3 (that cosine ≤ −1/2) for b < 0.
        if b >= 0.0 {
            k * phi.cos() - b3
        } else {
            let (sin_phi, cos_phi) = phi.sin_cos();
            k * (-0.5 * cos_phi - HALF_SQRT_3 * sin_phi) - b3
        }
    } else {
        let big_a = -(r.abs() + (r2 - q3).sqrt()).cbrt().copysign(r);
        let big_b = if big_a == 0.0 { 0.0 } else { q / big_a };
        big_a + big_b - b3
    };
    let root = newton(&monic, root, 4);
    let (beta, gamma) = if root == 0.0 {
        (b, c) // d = 0
    } else if root.abs().powi(3) >= d.abs() {
        let gamma = -d / root;
        ((gamma - c) / root, gamma)
    } else {
        let beta = b + root;
        (beta, c + root * beta)
    };
    let (rest, count) = quadratic([gamma, beta, 1.0]);
    ([root, rest[0], rest[1], 0.0], 1 + count)
}

/// The real roots of a₄u⁴ + … + a₀ by Ferrari's method: the monic quartic
/// u⁴ + bu³ + cu² + du + e, depressed by u = t − b/4 to t⁴ + pt² + qt + r, is
/// (t² − st + β)(t² + st + δ) with s = √(2m) for the largest root m of the resolvent cubic
/// m³ + pm² + (p²/4 − r)m − q²/8 (positive where q ≠ 0; polished by Newton's method, as it
/// divides q), β, δ = p/2 + m ± q/(2s): the one of larger magnitude by that sum, the other as
/// r over it (βδ = r), so that neither cancels. Where q = 0, or the resolvent has no root
/// that stands clear of zero, the quartic is the quadratic z² + pz + r in z = t².
///
/// Depressing loses what the small coefficients say about small roots when b is large (a
/// tiny leading coefficient), so only the real root of largest magnitude is taken from
/// this, polished on the monic quartic, and the others come from the deflated cubic
/// (deflation from the constant term, as for [`cubic`]). No real root from Ferrari means
/// none at all.
pub(super) fn quartic(a: [f64; 5]) -> Found {
    let inv = 1.0 / a[4];
    let monic = [a[0] * inv, a[1] * inv, a[2] * inv, a[3] * inv, 1.0];
    let [e, d, c, b, _] = monic;
    let shift = 0.25 * b;
    let s2 = shift * shift;
    let p = c - 6.0 * s2;
    let q = d - shift * (2.0 * c - 8.0 * s2);
    let r = e - shift * (d - shift * (c - 3.0 * s2));
    let mut largest = f64::NAN;
    let mut offer = |t: f64| {
        let u = t - shift;
        if largest.is_nan() || u.abs() > largest.abs() {
            largest = u;
        }
    };
    let m = if q == 0.0 {
        0.0
    } else {
        resolvent_root([-0.125 * q * q, 0.25 * p * p - r, p])
    };
    // The size of the depressed quartic's terms at its roots, against which m is zero.
    let size = p.abs() + r.abs().sqrt();
    if m > f64::EPSILON * size {
        let s = (2.0 * m).sqrt();
        let k = q / (2.0 * s);
        let base = 0.5 * p + m;
        let big = base + k.copysign(base);
        let small = if big == 0.0 { 0.0 } else { r / big };
        let (beta, delta) = if (k >= 0.0) == (base >= 0.0) {
            (big, small)
        } else {
            (small, big)
        };
        for (slope, constant) in [(-s, beta), (s, delta)] {
            let (roots, count) = quadratic([constant, slope, 1.0]);
            roots[..count].iter().for_each(|&t| offer(t));
        }
    } else {
        let (roots, count) = quadratic([r, p, 1.0]);
        for &z in &roots[..count] {
            // z = t² may be a rounding below zero at a double root t = 0.
            if z >= -4.0 * f64::EPSILON * size {
                let t = z.max(0.0).sqrt();
                offer(t);
                offer(-t);
            }
        }
    }
    if largest.is_nan() {
        return ([0.0; 4], 0);
    }
    let root = newton(&monic, largest, 4);
    if root == 0.0 {
        // e = 0 (the caller divides out roots at 0): the cubic u³ + bu² + cu + d.
        return cubic([d, c, b, 1.0]);
    }
    let beta0 = -e / root;
    let beta1 = (beta0 - d) / root;
    let beta2 = (beta1 - c) / root;
    let (rest, count) = cubic([beta0, beta1, beta2, 1.0]);
    ([root, rest[0], rest[1], rest[2]], 1 + count.min(3))
}

/// Up to `steps` Newton steps on the ascending coefficients `q` from `u`, each taken only if
/// it reduces |q|.
pub(super) fn newton(q: &[f64], mut u: f64, steps: usize) -> f64 {
    let value = |u: f64| {
        q.iter().rev().fold((0.0, 0.0), |(f, df): (f64, f64), &qk| {
            (f * u + qk, df * u + f)
        })
    };
    let (mut f, mut df) = value(u);
    for _ in 0..steps {
        if f == 0.0 || df == 0.0 {
            break;
        }
        let next = u - f / df;
        let (nf, ndf) = value(next);
        if nf.is_nan() || nf.abs() >= f.abs() {
            break;
        }
        (u, f, df) = (next, nf, ndf);
    }
    u
}

/// The largest real root of the monic cubic m³ + a₂m² + a₁m + a₀ with a₀ < 0 (so one root is
/// positive), by [`cubic`] and then Newton's method while it reduces the residual (from 0 if
/// rounding has put the root at or below it).
fn resolvent_root(a: [f64; 3]) -> f64 {
    let (roots, count) = cubic([a[0], a[1], a[2], 1.0]);
    let m = roots[..count].iter().copied().fold(0.0, f64::max);
    newton(&[a[0], a[1], a[2], 1.0], m, 4)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The found roots, sorted, without repeats.
    fn sorted((mut roots, n): Found) -> Vec<f64> {
        let roots = &mut roots[..n];
        roots.sort_by(f64::total_cmp);
        let mut out = roots.to_vec();
        out.dedup();
        out
    }

    fn assert_roots(found: Found, expected: &[f64], tolerance: f64) {
        let found = sorted(found);
        assert_eq!(found.len(), expected.len(), "{found:?} vs {expected:?}");
        for (x, y) in found.iter().zip(expected) {
            assert!((x - y).abs() <= tolerance, "{found:?} vs {expected:?}");
        }
    }

    #[test]
    fn a_line() {
        // 4u − 1
        assert_roots(linear([-1.0, 4.0]), &[0.25], 0.0);
    }

    #[test]
    fn quadratics_without_cancellation() {
        // (u − 0.25)(u − 0.5) = u² − 0.75u + 0.125, exact in binary.
        assert_roots(quadratic([0.125, -0.75, 1.0]), &[0.25, 0.5], 0.0);
        // (u − 1e-9)(u − 1): the small root is not lost to cancellation.
        let r = 1e-9;
        let (roots, n) = quadratic([r, -(1.0 + r), 1.0]);
        let small = sorted((roots, n))[0];
        assert!((small - r).abs() <= 1e-24, "{small}");
        // No real root; a double root; the double root 0.
        assert_eq!(quadratic([1.0, 0.0, 1.0]).1, 0);
        assert_roots(quadratic([0.25, -1.0, 1.0]), &[0.5], 0.0);
        assert_roots(quadratic([0.0, 0.0, 1.0]), &[0.0], 0.0);
    }

    #[test]
    fn cubics_with_three_and_one_real_roots() {
        // (u − 0.2)(u − 0.5)(u − 0.9) = u³ − 1.6u² + 0.73u − 0.09
        assert_roots(cubic([-0.09, 0.73, -1.6, 1.0]), &[0.2, 0.5, 0.9], 1e-15);
        // 2(u − 0.5)(u² + 1) = 2u³ − u² + 2u − 1: one real root.
        assert_roots(cubic([-1.0, 2.0, -1.0, 2.0]), &[0.5], 1e-15);
        // u³ − 1/8: one real root, 1/2.
        assert_roots(cubic([-0.125, 0.0, 0.0, 1.0]), &[0.5], 1e-16);
    }

    #[test]
    fn a_cubic_with_a_double_root_gives_it() {
        // (u − 0.25)²(u − 0.75) = u³ − 1.25u² + 0.4375u − 0.046875, exact in binary.
        let found = sorted(cubic([-0.046875, 0.4375, -1.25, 1.0]));
        assert!((found[found.len() - 1] - 0.75).abs() < 1e-15, "{found:?}");
        assert!(
            found.iter().any(|r| (r - 0.25).abs() < 1e-7),
            "{found:?} misses the double root"
        );
        // A triple root: u³ − 0.75u² + 0.1875u − 0.015625 = (u − 0.25)³.
        let found = sorted(cubic([-0.015625, 0.1875, -0.75, 1.0]));
        assert!(found.iter().all(|r| (r - 0.25).abs() < 1e-5), "{found:?}");
    }

    #[test]
    fn quartics_with_four_two_and_no_real_roots() {
        // (u − 0.1)(u − 0.3)(u − 0.6)(u − 0.8), expanded by hand:
        // u⁴ − 1.8u³ + 1.07u² − 0.234u + 0.0144
        assert_roots(
            quartic([0.0144, -0.234, 1.07, -1.8, 1.0]),
            &[0.1, 0.3, 0.6, 0.8],
            1e-13,
        );
        // (u² − 0.25)(u² + 1) = u⁴ + 0.75u² − 0.25: roots ±1/2 (biquadratic, q = 0).
        assert_roots(quartic([-0.25, 0.0, 0.75, 0.0, 1.0]), &[-0.5, 0.5], 1e-15);
        // (u − 0.5)(u − 2)(u² + u + 1) = u⁴ − 1.5u³ − 0.5u² − 1.5u + 1
        assert_roots(quartic([1.0, -1.5, -0.5, -1.5, 1.0]), &[0.5, 2.0], 1e-14);
        // (u² + 1)(u² + 2u + 2): none.
        assert_eq!(quartic([2.0, 2.0, 3.0, 2.0, 1.0]).1, 0);
    }

    #[test]
    fn a_quartic_with_double_roots() {
        // (u − 0.25)²(u − 0.75)² = u⁴ − 2u³ + 1.375u² − 0.375u + 0.03515625
        let found = sorted(quartic([0.035_156_25, -0.375, 1.375, -2.0, 1.0]));
        for root in [0.25, 0.75] {
            assert!(
                found.iter().any(|r| (r - root).abs() < 1e-7),
                "{found:?} misses {root}"
            );
        }
    }
}
