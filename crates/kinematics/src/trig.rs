//! Sine-and-cosine and arctangent for the kinematics hot paths, over arrays of angles.
//!
//! `f64::sin_cos` and `f64::atan2` go through the C library and cost about 13 ns and 22 ns
//! here (2-core EPYC, baseline x86-64; `cargo bench -p knotpath-kinematics -- library`); six
//! of each would take the PUMA forward and inverse kinematics past their 100 ns and 200 ns
//! budgets. These evaluate the classic minimax
//! kernels of Sun's fdlibm (their coefficients; within one ulp on the reduced range) without
//! branches, over a fixed-size array, so that the compiler runs two lanes at a time (SSE2):
//!
//! - [`sin_cos_array`] reduces each argument by k·π/2 with a two-part constant (Cody and
//!   Waite) and evaluates the sine and cosine kernels on [−π/4, π/4]; the quadrant swaps and
//!   signs are bit operations. For |x| ≤ [`FAST_RANGE`] it agrees with the library to 2.3e-16
//!   (one ulp of 1); beyond, and for non-finite x, that lane is the library's.
//! - [`atan2_array`] reduces min(|x|, |y|)/max(|x|, |y|) about 0 or 1 (the arctangent of 1 in
//!   two parts) to below tan(π/8) and evaluates the arctangent kernel; within 1.5 ulps of the
//!   library. Lanes of 0/0, ∞/∞ or NaN are the library's, so every IEEE special case is too.
//!
//! The scalar [`sin_cos`] and [`atan2`] are the one-lane arrays.

// The kernel constants are written with fdlibm's 21 significant digits; each rounds to the
// double fdlibm means.
#![allow(clippy::excessive_precision)]

use std::f64::consts::{FRAC_2_PI, PI};

/// Largest |x| handled by the fast path. Beyond it the two-part reduction constant would lose
/// exactness (k·π/2 must stay exact in the first part).
pub const FAST_RANGE: f64 = 1.0e5;

/// 1.5·2^52: adding it rounds a double of magnitude below 2^51 to an integer, which then sits
/// in the low bits of the sum (`f64::round` is a library call on baseline x86-64).
const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// First 33 bits of π/2: k·PIO2_HI is exact for |k| < 2^20.
const PIO2_HI: f64 = 1.570_796_326_734_125_614_17;
/// π/2 − PIO2_HI, to double precision.
const PIO2_LO: f64 = 6.077_100_506_506_192_249_32e-11;

const S1: f64 = -1.666_666_666_666_663_243_48e-01;
const S2: f64 = 8.333_333_333_322_489_461_24e-03;
const S3: f64 = -1.984_126_982_985_794_931_34e-04;
const S4: f64 = 2.755_731_370_707_006_767_89e-06;
const S5: f64 = -2.505_076_025_340_686_341_95e-08;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;

const C1: f64 = 4.166_666_666_666_660_190_37e-02;
const C2: f64 = -1.388_888_888_887_410_957_49e-03;
const C3: f64 = 2.480_158_728_947_672_941_78e-05;
const C4: f64 = -2.755_731_435_139_066_330_35e-07;
const C5: f64 = 2.087_572_321_298_174_827_90e-09;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// (sin, cos) of every element: within 2.3e-16 of `f64::sin_cos` for |x| ≤ 1e5, the
/// library's own value beyond and for NaN.
///
/// ```
/// let (s, c) = knotpath_kinematics::trig::sin_cos_array([0.5, -2.0]);
/// assert!((s[0] - 0.5f64.sin()).abs() <= 2.3e-16 && (c[1] - (-2.0f64).cos()).abs() <= 2.3e-16);
/// ```
#[inline(always)]
pub fn sin_cos_array<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    let mut sin = [0.0; N];
    let mut cos = [0.0; N];
    for i in 0..N {
        let shifted = x[i] * FRAC_2_PI + ROUNDER;
        let quadrant = shifted.to_bits();
        let k = shifted - ROUNDER;
        // x − k·π/2 as a head y and a tail t: the first product is exact, the second tiny.
        let r = x[i] - k * PIO2_HI;
        let w = k * PIO2_LO;
        let y = r - w;
        let t = (r - y) - w;
        let z = y * y;
        let v = z * y;
        let rs = S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)));
        // sin(y + t) ≈ sin y + t·(1 − z/2).
        let s = y - ((z * (0.5 * t - v * rs) - t) - v * S1);
        let rc = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
        let hz = 0.5 * z;
        let one_minus = 1.0 - hz;
        // cos(y + t) ≈ cos y − y·t.
        let c = one_minus + (((1.0 - one_minus) - hz) + (z * rc - y * t));
        // Quadrant k mod 4: odd k swaps sine and cosine; the sine is negated for k = 2, 3,
        // the cosine for k = 1, 2.
        let swap = 0u64.wrapping_sub(quadrant & 1);
        let (sb, cb) = (s.to_bits(), c.to_bits());
        let sin_bits = (sb & !swap) | (cb & swap);
        let cos_bits = (cb & !swap) | (sb & swap);
        let sin_sign = ((quadrant >> 1) & 1) << 63;
        let cos_sign = ((quadrant.wrapping_add(1) >> 1) & 1) << 63;
        sin[i] = f64::from_bits(sin_bits ^ sin_sign);
        cos[i] = f64::from_bits(cos_bits ^ cos_sign);
    }
    for i in 0..N {
        if x[i].is_nan() || x[i].abs() > FAST_RANGE {
            (sin[i], cos[i]) = x[i].sin_cos();
        }
    }
    (sin, cos)
}

/// The six angles of each of four inverse-kinematics branches from their (y, x) argument
/// pairs, in one [`atan2_array`] of 24 lanes; an absent branch (`None`) fills its lanes with
/// (1, 1), an ordinary argument, and gets `None` back.
pub(crate) fn branch_angles(pairs: [Option<&[(f64, f64); 6]>; 4]) -> [Option<[f64; 6]>; 4] {
    let mut ys = [1.0; 24];
    let mut xs = [1.0; 24];
    for (b, branch) in pairs.iter().enumerate() {
        if let Some(branch) = branch {
            for (lane, &(y, x)) in branch.iter().enumerate() {
                ys[6 * b + lane] = y;
                xs[6 * b + lane] = x;
            }
        }
    }
    let angles = atan2_array(ys, xs);
    std::array::from_fn(|b| pairs[b].map(|_| std::array::from_fn(|lane| angles[6 * b + lane])))
}

/// (sin x, cos x): [`sin_cos_array`] of one angle.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let ([s], [c]) = sin_cos_array([x]);
    (s, c)
}

const AT: [f64; 11] = [
    3.333_333_333_333_293_180_27e-01,
    -1.999_999_999_987_648_324_76e-01,
    1.428_571_427_250_346_637_11e-01,
    -1.111_111_040_546_235_578_80e-01,
    9.090_887_133_436_506_561_96e-02,
    -7.691_876_205_044_829_994_95e-02,
    6.661_073_137_387_531_206_69e-02,
    -5.833_570_133_790_573_486_45e-02,
    4.976_877_994_615_932_360_17e-02,
    -3.653_157_274_421_691_552_70e-02,
    1.628_582_011_536_578_236_23e-02,
];
/// tan(π/8): the reduction's split point.
const TAN_PI_8: f64 = 0.414_213_562_373_095_03;
/// π/4 in two parts.
const PIO4_HI: f64 = std::f64::consts::FRAC_PI_4;
const PIO4_LO: f64 = 3.061_616_997_868_383_017_93e-17;
/// π/2 in two parts.
const PIO2_HI_ATAN: f64 = std::f64::consts::FRAC_PI_2;
const PIO2_LO_ATAN: f64 = 6.123_233_995_736_766_035_87e-17;
/// π − PI, the low part of π.
const PI_LO: f64 = 1.224_646_799_147_353_207_2e-16;

/// The four-quadrant arctangent of every `y[i] / x[i]`, as `y[i].atan2(x[i])` (within 1.5 ulps;
/// the library's value for 0/0, ∞/∞ and NaN).
#[inline(always)]
pub fn atan2_array<const N: usize>(y: [f64; N], x: [f64; N]) -> [f64; N] {
    let mut out = [0.0; N];
    for i in 0..N {
        let (ax, ay) = (x[i].abs(), y[i].abs());
        // atan(ay/ax) = base + atan(t), |t| ≤ tan(π/8), with one division:
        // ay ≤ tan(π/8)·ax: t = ay/ax, base 0; ax ≤ tan(π/8)·ay: t = −ax/ay, base π/2;
        // otherwise t = (ay − ax)/(ay + ax), base π/4.
        let small = ay <= TAN_PI_8 * ax;
        let large = ax <= TAN_PI_8 * ay;
        let middle = !small && !large;
        let num = if middle {
            ay - ax
        } else if small {
            ay
        } else {
            -ax
        };
        let den = if middle {
            ay + ax
        } else if small {
            ax
        } else {
            ay
        };
        let hi = if middle {
            PIO4_HI
        } else if small {
            0.0
        } else {
            PIO2_HI_ATAN
        };
        let lo = if middle {
            PIO4_LO
        } else if small {
            0.0
        } else {
            PIO2_LO_ATAN
        };
        let t = num / den;
        let z = t * t;
        let w = z * z;
        let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
        let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
        let a = hi - ((t * (s1 + s2) - lo) - t);
        let r = if x[i] < 0.0 { PI - (a - PI_LO) } else { a };
        out[i] = r.copysign(y[i]);
    }
    // The reduction covers every lane but 0/0 and ∞/∞ (and NaN input), which come out NaN:
    // those lanes take the library's value, so its conventions for signed zeros and
    // infinities hold too.
    for i in 0..N {
        if out[i].is_nan() {
            out[i] = y[i].atan2(x[i]);
        }
    }
    out
}

/// The four-quadrant arctangent of y/x, as `y.atan2(x)`: [`atan2_array`] of one pair.
#[inline(always)]
pub fn atan2(y: f64, x: f64) -> f64 {
    atan2_array([y], [x])[0]
}

#[cfg(test)]
mod tests {
    use super::*;

    use knotpath_testkit::Lcg;

    fn check(x: f64) {
        let (s, c) = sin_cos(x);
        let (rs, rc) = x.sin_cos();
        assert!((s - rs).abs() <= 2.3e-16, "sin({x}) = {s}, library {rs}");
        assert!((c - rc).abs() <= 2.3e-16, "cos({x}) = {c}, library {rc}");
    }

    #[test]
    fn agrees_with_the_library_within_one_ulp_of_one() {
        let mut rng = Lcg::new(7);
        for _ in 0..200_000 {
            check(rng.uniform(-7.0, 7.0));
        }
        for _ in 0..50_000 {
            check(rng.uniform(-FAST_RANGE, FAST_RANGE));
        }
    }

    #[test]
    fn exact_at_quadrant_boundaries_and_tiny_arguments() {
        for k in -8..=8 {
            let x = f64::from(k) * std::f64::consts::FRAC_PI_2;
            check(x);
            check(x + 1e-9);
            check(x - 1e-9);
        }
        for x in [0.0, -0.0, 1e-300, -1e-20, 1e-8, std::f64::consts::FRAC_PI_4] {
            check(x);
        }
        let (s, c) = sin_cos(0.0);
        assert_eq!((s, c), (0.0, 1.0));
    }

    #[test]
    fn atan2_agrees_with_the_library_within_one_and_a_half_ulps() {
        let mut rng = Lcg::new(9);
        let mut worst = 0.0f64;
        for i in 0..400_000 {
            let scale = if i % 2 == 0 {
                1.0
            } else {
                10f64.powf(rng.uniform(-8.0, 8.0))
            };
            let y = rng.uniform(-1.0, 1.0) * scale;
            let x = rng.uniform(-1.0, 1.0);
            let (ours, library) = (atan2(y, x), y.atan2(x));
            let ulp = library.abs().max(f64::MIN_POSITIVE) * f64::EPSILON;
            worst = worst.max((ours - library).abs() / ulp);
        }
        assert!(worst <= 1.5, "worst {worst} ulp");
        // Reduction boundaries and exact values.
        for t in [0.4375, 0.6875, 1.1875, 2.4375, 0.5, 1.0, 1.5, 1e-300, 1e300] {
            for (y, x) in [(t, 1.0), (-t, 1.0), (t, -1.0), (-t, -1.0), (1.0, t)] {
                let (ours, library) = (atan2(y, x), y.atan2(x));
                assert!(
                    (ours - library).abs() <= 2.0 * library.abs() * f64::EPSILON,
                    "atan2({y}, {x})"
                );
            }
        }
        for (y, x) in [
            (0.0, 1.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (1.0, 0.0),
            (0.0, 0.0),
            (f64::NAN, 1.0),
            (f64::INFINITY, 1.0),
            (1.0, f64::NEG_INFINITY),
        ] {
            let (ours, library) = (atan2(y, x), y.atan2(x));
            assert!(
                ours.to_bits() == library.to_bits() || (ours.is_nan() && library.is_nan()),
                "atan2({y}, {x})"
            );
        }
    }

    #[test]
    fn arrays_agree_with_the_scalar_lanes() {
        let x = [0.3, -2.0, 7.5, 1e6, f64::NAN, -0.0];
        let (s, c) = sin_cos_array(x);
        for i in 0..x.len() {
            let (rs, rc) = sin_cos(x[i]);
            assert!(s[i].to_bits() == rs.to_bits() || (s[i].is_nan() && rs.is_nan()));
            assert!(c[i].to_bits() == rc.to_bits() || (c[i].is_nan() && rc.is_nan()));
        }
        let y = [0.3, -2.0, 0.0, 1e-310, 5.0, -1.0];
        let a = atan2_array(y, x);
        for i in 0..x.len() {
            let r = atan2(y[i], x[i]);
            assert!(a[i].to_bits() == r.to_bits() || (a[i].is_nan() && r.is_nan()));
        }
    }

    #[test]
    fn defers_outside_the_fast_range() {
        for x in [2.0e5, -3.5e7, 1e300] {
            assert_eq!(sin_cos(x), x.sin_cos());
        }
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        let (s, _) = sin_cos(f64::INFINITY);
        assert!(s.is_nan());
    }
}
