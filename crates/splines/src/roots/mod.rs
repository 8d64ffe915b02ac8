//! The real roots of a polynomial piece on (0, h], from which
//! [`PiecewisePolynomial::peak`](crate::PiecewisePolynomial::peak) takes its candidates:
//! closed forms up to degree 4, bisection between critical points beyond.
//!
//! # How
//! p(s) = Σ cₖ sᵏ is read in u = s/h ∈ (0, 1] as q(u) = Σ aₖ uᵏ, aₖ = cₖ hᵏ, whose
//! coefficients are of the size of the values they make on the interval, scaled by a power of
//! two (exactly) so that the largest is in [1, 2).
//!
//! 1. **Degree.** A leading coefficient with |aₙ| ≤ [`NEGLIGIBLE_LEADING`] · maxₖ|aₖ|
//!    (4ε = 2⁻⁵⁰, repeatedly) is dropped: on [0, 1] it changes q by at most that, no more than
//!    the rounding of evaluating q by Horner's rule (about nε · maxₖ|aₖ|). A larger one is
//!    kept, however small: the closed forms take the far root it makes (near −aₙ₋₁/aₙ, up to
//!    1/(4ε) ≈ 10¹⁵ away) first and deflate it, so the roots in [0, 1] do not pay for its
//!    distance.
//! 2. **No roots.** If the Bernstein coefficients of q/u^l on [0, 1] (a_l the lowest nonzero
//!    coefficient) all have one sign, q has no root in (0, 1]: most pieces of a smooth spline
//!    end here.
//! 3. **Closed form** ([`closed_form`]) for the degree left after dividing out u^l (roots at 0
//!    are piece ends, candidates already): linear, the quadratic without cancellation,
//!    the trigonometric form or Cardano for the cubic, Ferrari for the quartic.
//! 4. **Polish.** A root of a cubic or quartic within 10⁻³ of [0, 1] takes Newton steps on
//!    the whole q/u^l (dropped terms included) while they reduce |q| (at most four; one or two
//!    in practice); the line's root and the quadratic's are within a few ulps already. A root
//!    is kept if 0 < u h ≤ h.
//!
//! Degree 5 and above (pieces of 7 or 8 coefficients) isolate their roots between the roots
//! of p′ (found the same way) and bisect each stretch that changes sign to the last bit, as
//! do polynomials whose scaled coefficients overflow. Non-finite coefficients have no roots
//! (the piece's end values, NaN or infinite, carry them), nor has a non-finite or
//! non-positive h. Nothing allocates.

mod closed_form;

use crate::MAX_COEFFICIENTS;

/// Storage for the roots of one piece, in increasing order.
pub(crate) type Roots = [f64; MAX_COEFFICIENTS];

/// A leading coefficient at most this fraction of the largest coefficient (in u = s/h) is
/// dropped before a closed form: 4ε = 2⁻⁵⁰ (module docs).
pub(crate) const NEGLIGIBLE_LEADING: f64 = 4.0 * f64::EPSILON;

/// Roots of a closed form farther than this outside [0, 1] (in u) are dropped unpolished:
/// they cannot move into the interval, as the closed forms are accurate to far better.
const POLISH_MARGIN: f64 = 1e-3;

/// Newton steps at most per root after a closed form (each only if it reduces |q|; one or
/// two suffice unless the closed form was poor).
const NEWTON_STEPS: usize = 4;

/// The roots of the polynomial `c` (ascending powers of s) in (0, h], in increasing order,
/// written to `out`; returns their number. Roots of even multiplicity (where the polynomial
/// touches zero without changing sign) may or may not be among them: they are not extrema of
/// the antiderivative, and a point of the interval is a harmless extra candidate.
#[inline]
pub(crate) fn roots_in(c: &[f64], h: f64, out: &mut Roots) -> usize {
    if !(h > 0.0 && h.is_finite()) {
        return 0;
    }
    // One instance per length, so that the loops over the coefficients unroll.
    match c.len() {
        0 | 1 => 0,
        2 => sized::<2>(c, h, out),
        3 => sized::<3>(c, h, out),
        4 => sized::<4>(c, h, out),
        5 => sized::<5>(c, h, out),
        6 => sized::<6>(c, h, out),
        7 => sized::<7>(c, h, out),
        _ => sized::<MAX_COEFFICIENTS>(c, h, out),
    }
}

/// [`roots_in`] for the first `N` coefficients of `c` (it has at least `N`).
fn sized<const N: usize>(c: &[f64], h: f64, out: &mut Roots) -> usize {
    let Some(c) = c.first_chunk::<N>() else {
        return 0;
    };
    let mut a = [0.0; N];
    let mut power = 1.0;
    let mut size = 0.0_f64;
    let mut finite = true;
    for (ak, &ck) in a.iter_mut().zip(c) {
        *ak = ck * power;
        power *= h;
        size = size.max(ak.abs());
        finite &= ak.is_finite();
    }
    if !finite {
        if c.iter().all(|x| x.is_finite()) {
            return isolate(c, h, out, roots_in); // hᵏ overflows
        }
        return 0;
    }
    // An exact power of two brings the largest coefficient into [1, 2), so that no closed
    // form overflows or underflows in squares and cubes of them.
    let scale = power_of_two_reciprocal(size);
    a.iter_mut().for_each(|x| *x *= scale);
    let size = size * scale;
    if a[0] != 0.0 && a[N - 1].abs() > NEGLIGIBLE_LEADING * size {
        // The usual case, of full degree: the same steps as below, for a known length.
        if one_signed(&a) {
            return 0;
        }
        return match closed(&a) {
            Some((found, count)) => finish(&found[..count], &a, N > 3, h, out),
            None => isolate(c, h, out, roots_in),
        };
    }
    let mut n = N - 1;
    while n > 0 && a[n].abs() <= NEGLIGIBLE_LEADING * size {
        n -= 1;
    }
    let Some(low) = a[..=n].iter().position(|&x| x != 0.0) else {
        return 0; // the zero polynomial (or one negligible against nothing)
    };
    let q = &a[low..];
    if one_signed(q) {
        return 0;
    }
    let d = &a[low..=n];
    match closed(d) {
        Some((found, count)) => finish(&found[..count], q, d.len() > 3, h, out),
        None => isolate(c, h, out, roots_in),
    }
}

/// The closed form's roots of `d` (ascending, leading coefficient not zero), or `None`
/// beyond degree 4.
#[inline]
fn closed(d: &[f64]) -> Option<closed_form::Found> {
    Some(match *d {
        [_] => ([0.0; 4], 0),
        [a0, a1] => closed_form::linear([a0, a1]),
        [a0, a1, a2] => closed_form::quadratic([a0, a1, a2]),
        [a0, a1, a2, a3] => closed_form::cubic([a0, a1, a2, a3]),
        [a0, a1, a2, a3, a4] => closed_form::quartic([a0, a1, a2, a3, a4]),
        _ => return None,
    })
}

/// Polishes the closed form's roots `found` of `q` (in u) if `polish`, and writes those in
/// (0, h] to `out` as s = u h, sorted, without repeats; returns their number. The line's root
/// and the quadratic's by the stable formula are within a few ulps already (what was dropped
/// is below rounding), so only cubics and quartics are polished.
fn finish(found: &[f64], q: &[f64], polish: bool, h: f64, out: &mut Roots) -> usize {
    let mut n = 0;
    for &u in found {
        if !(u > -POLISH_MARGIN && u < 1.0 + POLISH_MARGIN) {
            continue;
        }
        let u = if polish {
            closed_form::newton(q, u, NEWTON_STEPS)
        } else {
            u
        };
        let s = u * h;
        if !(s > 0.0 && s <= h) {
            continue;
        }
        // Insertion into the sorted roots so far, without repeats.
        let mut j = n;
        while j > 0 && out[j - 1] > s {
            j -= 1;
        }
        if j > 0 && out[j - 1] == s {
            continue;
        }
        let mut k = n;
        while k > j {
            out[k] = out[k - 1];
            k -= 1;
        }
        out[j] = s;
        n += 1;
    }
    n
}

/// 2⁻ᵉ for the exponent e of `size` (so that 2⁻ᵉ size ∈ [1, 2)), or 1 where that would not
/// be a normal number (`size` zero, subnormal or beyond 2¹⁰²²).
fn power_of_two_reciprocal(size: f64) -> f64 {
    let biased = (size.to_bits() >> 52) & 0x7ff; // size ≥ 0
    if (1..2045).contains(&biased) {
        f64::from_bits((2046 - biased) << 52)
    } else {
        1.0
    }
}

/// C(j, k) / C(n, k) at `[n][j][k]` for k ≤ j ≤ n < [`MAX_COEFFICIENTS`]: the jth Bernstein
/// coefficient of Σ qₖ uᵏ (degree n) on [0, 1] is Σₖ₌₀ʲ C(j, k)/C(n, k) qₖ.
const BERNSTEIN: [[[f64; MAX_COEFFICIENTS]; MAX_COEFFICIENTS]; MAX_COEFFICIENTS] = {
    const fn binomial(n: usize, k: usize) -> f64 {
        let mut value = 1.0;
        let mut i = 0;
        while i < k {
            value = value * (n - i) as f64 / (i + 1) as f64;
            i += 1;
        }
        value
    }
    let mut table = [[[0.0; MAX_COEFFICIENTS]; MAX_COEFFICIENTS]; MAX_COEFFICIENTS];
    let mut n = 0;
    while n < MAX_COEFFICIENTS {
        let mut j = 0;
        while j <= n {
            let mut k = 0;
            while k <= j {
                table[n][j][k] = binomial(j, k) / binomial(n, k);
                k += 1;
            }
            j += 1;
        }
        n += 1;
    }
    table
};

/// Whether every Bernstein coefficient of `q` (ascending powers of u, `q[0]` ≠ 0) on [0, 1]
/// has the sign of `q[0]`: then q, a convex combination of them at each u, has no root in
/// [0, 1]. (Rounding of the coefficients is about nε·maxₖ|qₖ|: a root it hides lies where
/// |q| is that small, and changes an extremum of the antiderivative by no more.)
#[inline]
fn one_signed(q: &[f64]) -> bool {
    let n = q.len() - 1;
    let positive = q[0] > 0.0;
    (1..=n).all(|j| {
        let weights = &BERNSTEIN[n][j];
        let b: f64 = q[..=j].iter().zip(weights).map(|(qk, w)| qk * w).sum();
        b != 0.0 && (b > 0.0) == positive
    })
}

/// `c` at `s` by Horner's rule.
#[inline]
pub(crate) fn horner(c: &[f64], s: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &ck| acc * s + ck)
}

/// The `order`-th derivative of the ascending coefficients `c` into `out`; returns how many
/// coefficients it has (0 for the zero polynomial).
#[inline]
pub(crate) fn derive(c: &[f64], order: usize, out: &mut [f64; MAX_COEFFICIENTS]) -> usize {
    let m = c.len().min(MAX_COEFFICIENTS).saturating_sub(order);
    if m == 0 {
        return 0;
    }
    let factors = &FALLING[order];
    for ((slot, &ck), factor) in out.iter_mut().zip(&c[order..]).zip(factors).take(m) {
        *slot = ck * factor;
    }
    m
}

/// (k + 1)(k + 2) … (k + d) for k = 0, 1, …: the factors of c_d, c_{d+1}, … in the dth
/// derivative (none beyond the largest degree).
#[inline]
pub(crate) fn falling(order: usize) -> &'static [f64] {
    FALLING.get(order).map_or(&[], |row| row.as_slice())
}

/// (k + 1)(k + 2) … (k + d) at `[d][k]`: the factor of c_{k+d} in the dth derivative.
const FALLING: [[f64; MAX_COEFFICIENTS]; MAX_COEFFICIENTS] = {
    let mut table = [[1.0; MAX_COEFFICIENTS]; MAX_COEFFICIENTS];
    let mut d = 1;
    while d < MAX_COEFFICIENTS {
        let mut k = 0;
        while k < MAX_COEFFICIENTS {
            table[d][k] = table[d - 1][k] * (k + d) as f64;
            k += 1;
        }
        d += 1;
    }
    table
};

/// The roots of `c` in (0, h] by isolation: the roots of c′ (from `critical`) split (0, h)
/// into stretches on which c is monotone, and each whose ends differ in sign holds exactly
/// one root, found by bisection to the last bit; a critical point where c is exactly zero is
/// a root too.
fn isolate(
    c: &[f64],
    h: f64,
    out: &mut Roots,
    critical: fn(&[f64], f64, &mut Roots) -> usize,
) -> usize {
    // Trailing zero coefficients do not raise the degree.
    let m = c.iter().rposition(|&x| x != 0.0).map_or(0, |i| i + 1);
    let c = &c[..m];
    if m <= 1 {
        return 0; // a nonzero constant, or the zero polynomial (no isolated roots)
    }
    let mut dc = [0.0; MAX_COEFFICIENTS];
    let dm = derive(c, 1, &mut dc);
    let mut points = [0.0; MAX_COEFFICIENTS];
    let nc = critical(&dc[..dm], h, &mut points);
    let mut n = 0;
    let mut a = 0.0;
    for &b in points[..nc].iter().chain(std::iter::once(&h)) {
        let (fa, fb) = (horner(c, a), horner(c, b));
        if fb == 0.0 && b < h {
            push(out, &mut n, b);
        } else if fa != 0.0 && fa.signum() != fb.signum() {
            push(out, &mut n, bisect(c, a, b, fa));
        }
        a = b;
    }
    n
}

/// Appends `x` if it is after the last root (and there is room).
fn push(out: &mut Roots, n: &mut usize, x: f64) {
    if *n < MAX_COEFFICIENTS && (*n == 0 || out[*n - 1] < x) {
        out[*n] = x;
        *n += 1;
    }
}

/// The root of `c` in (a, b), where `c(a)` = `fa` and `c(b)` differ in sign: bisection until
/// the interval cannot shrink.
fn bisect(c: &[f64], mut a: f64, mut b: f64, mut fa: f64) -> f64 {
    if a.is_nan() || b.is_nan() || a >= b {
        return f64::NAN;
    }
    loop {
        let mid = 0.5 * (a + b);
        if mid <= a || mid >= b {
            return mid;
        }
        let fm = horner(c, mid);
        if fm == 0.0 {
            return mid;
        }
        if fm.signum() == fa.signum() {
            a = mid;
            fa = fm;
        } else {
            b = mid;
        }
    }
}

/// The reference for the tests: isolation and bisection at every degree (what the crate did
/// before the closed forms).
#[cfg(test)]
pub(crate) fn bisection_roots_in(c: &[f64], h: f64, out: &mut Roots) -> usize {
    isolate(c, h, out, bisection_roots_in)
}

#[cfg(test)]
mod tests;
