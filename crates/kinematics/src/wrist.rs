//! The spherical wrist: three intersecting axes whose rotation is Rz(a)·Rx(−b)·Rz(c).
//!
//! Both PUMA models end in such a wrist (the thesis's θ4, θ5, θ6 directly; the DH model's after
//! a quarter-turn shift of θ4 and θ6), and the thesis's orientation angles (r_φ, r_θ, r_ψ) are
//! the same decomposition of the tool rotation.
//!
//! The decomposition is given as arctangent arguments ([`WristArguments`]) so that the hot
//! paths can evaluate all their arctangents in one batch; [`decompose`] evaluates them.

use nalgebra::Matrix3;

use crate::trig::atan2_array;

/// |sin b| at or below which a and c are taken as coupled: only a + c (b ≈ 0) or a − c
/// (b ≈ π) is determined, and the caller's choice for one of them is kept.
///
/// Keeping an angle moves the pose by at most about |sin b|·π rad, so the threshold is set
/// where that is far below the crate's 1e-9 rad accuracy; above it, c is computed from the
/// whole matrix given a, which keeps the pose exact however noisy a is.
pub const WRIST_SINGULAR_SINE: f64 = 1e-12;

/// Which angle a singular decomposition keeps.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Keep {
    /// Keep a at this value; c absorbs the rest.
    First(f64),
    /// Keep c at this value; a absorbs the rest.
    Last(f64),
}

/// (y, x) pairs whose arctangents are a, b, c of the branch with sin b ≥ 0.
#[derive(Debug, Clone, Copy)]
pub(crate) struct WristArguments {
    /// Arguments of a, b, c.
    pub pairs: [(f64, f64); 3],
    /// Whether the wrist is singular (a and c coupled, one of them kept).
    pub coupled: bool,
}

/// Rz(a)·Rx(−b)·Rz(c) = [[ca cc − sa cb sc, −ca sc − sa cb cc, −sa sb],
///                       [sa cc + ca cb sc, −sa sc + ca cb cc,  ca sb],
///                       [−sb sc,           −sb cc,             cb   ]].
///
/// The arguments of (a, b, c) with b ∈ [0, π]. Where |sin b| ≤ [`WRIST_SINGULAR_SINE`] the
/// angle named by `keep` is kept and the other is computed from the whole matrix, so the
/// product of the three rotations reproduces `m` to rounding everywhere.
#[inline]
pub(crate) fn arguments(m: &Matrix3<f64>, keep: Keep) -> WristArguments {
    let sb = (m.m13 * m.m13 + m.m23 * m.m23).sqrt();
    if sb > WRIST_SINGULAR_SINE {
        // sb·(sa, ca) = (−m13, m23); atan2 takes the scaled pair as it is, and so does the
        // first row of Rz(−a)·m = Rx(−b)·Rz(c), (cc, −sc, 0), scaled by sb.
        let n11 = m.m23 * m.m11 - m.m13 * m.m21;
        let n12 = m.m23 * m.m12 - m.m13 * m.m22;
        WristArguments {
            pairs: [(-m.m13, m.m23), (sb, m.m33), (-n12, n11)],
            coupled: false,
        }
    } else {
        let pairs = match keep {
            Keep::First(a) => {
                let (sa, ca) = a.sin_cos();
                let n11 = ca * m.m11 + sa * m.m21;
                let n12 = ca * m.m12 + sa * m.m22;
                [(sa, ca), (sb, m.m33), (-n12, n11)]
            }
            Keep::Last(c) => {
                // m·Rz(−c) = Rz(a)·Rx(−b): its first column is (ca, sa, 0).
                let (sc, cc) = c.sin_cos();
                let x = m.m11 * cc - m.m12 * sc;
                let y = m.m21 * cc - m.m22 * sc;
                [(y, x), (sb, m.m33), (sc, cc)]
            }
        };
        WristArguments {
            pairs,
            coupled: true,
        }
    }
}

/// The other branch, (a + π, −b, c + π), or (a, −b, c) where coupled, from the angles of the
/// branch with sin b ≥ 0; all in (−π, π].
#[inline]
pub(crate) fn other_branch([a, b, c]: [f64; 3], coupled: bool) -> [f64; 3] {
    if coupled {
        [a, -b, c]
    } else {
        [flip(a), -b, flip(c)]
    }
}

/// (a, b, c) of `m` on the branch with sin b ≥ 0; [`other_branch`] gives the other.
pub(crate) fn decompose(m: &Matrix3<f64>, keep: Keep) -> [f64; 3] {
    let args = arguments(m, keep);
    atan2_array(args.pairs.map(|(y, _)| y), args.pairs.map(|(_, x)| x))
}

/// a + π wrapped into (−π, π].
#[inline]
fn flip(a: f64) -> f64 {
    if a > 0.0 {
        a - std::f64::consts::PI
    } else {
        a + std::f64::consts::PI
    }
}

/// Rz(a)·Rx(−b)·Rz(c) from the sines and cosines of the three angles.
#[inline]
pub(crate) fn compose(sa: f64, ca: f64, sb: f64, cb: f64, sc: f64, cc: f64) -> Matrix3<f64> {
    Matrix3::new(
        ca * cc - sa * cb * sc,
        -ca * sc - sa * cb * cc,
        -sa * sb,
        sa * cc + ca * cb * sc,
        -sa * sc + ca * cb * cc,
        ca * sb,
        -sb * sc,
        -sb * cc,
        cb,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rebuild(angles: [f64; 3]) -> Matrix3<f64> {
        let [a, b, c] = angles;
        compose(a.sin(), a.cos(), b.sin(), b.cos(), c.sin(), c.cos())
    }

    #[test]
    fn decomposition_reproduces_the_matrix_on_both_branches() {
        let mut rng = knotpath_testkit::Lcg::new(11);
        let mut next = || rng.uniform(-std::f64::consts::PI, std::f64::consts::PI);
        for _ in 0..10_000 {
            let m = rebuild([next(), next(), next()]);
            let positive = decompose(&m, Keep::First(0.0));
            let negative = other_branch(positive, arguments(&m, Keep::First(0.0)).coupled);
            assert!(positive[1] >= 0.0 && negative[1] <= 0.0);
            for angles in [positive, negative] {
                assert!((rebuild(angles) - m).amax() < 1e-14);
                assert!(angles.iter().all(|a| a.abs() <= std::f64::consts::PI));
            }
        }
    }

    #[test]
    fn the_other_branch_of_a_coupled_wrist_keeps_the_kept_angle() {
        let m = rebuild([0.7, 0.0, 0.0]);
        let args = arguments(&m, Keep::First(0.25));
        assert!(args.coupled);
        let positive = decompose(&m, Keep::First(0.25));
        let negative = other_branch(positive, true);
        assert_eq!(negative[0], positive[0]);
        assert!((rebuild(negative) - m).amax() < 1e-15);
    }

    #[test]
    fn singular_wrist_keeps_the_chosen_angle() {
        for (b, total) in [(0.0, 0.7), (1e-14, -2.0), (std::f64::consts::PI, 1.3)] {
            let m = rebuild([total, b, 0.0]);
            let kept = decompose(&m, Keep::First(0.25));
            assert!((kept[0] - 0.25).abs() < 1e-16);
            assert!((rebuild(kept) - m).amax() < 1e-13);
            let last = decompose(&m, Keep::Last(0.0));
            assert_eq!(last[2], 0.0);
            assert!((rebuild(last) - m).amax() < 1e-13);
        }
    }
}
