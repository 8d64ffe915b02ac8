//! The planar two-link subproblem every arm of the crate reduces to: links of lengths `l1`
//! and `l2` from the origin, the far end at (x, y); find the first link's angle from the x
//! axis and the second link's angle relative to the first.

use crate::error::{Boundary, KinematicsError, Singularity};
use crate::trig::atan2_array;

/// Relative tolerance on the reach: a target within `REACH_TOLERANCE`·(l1 + l2) outside the
/// workspace boundary (rounding in a forward-kinematics result, say) is taken as on it.
pub const REACH_TOLERANCE: f64 = 1e-12;

/// One solution of the two-link subproblem, with its two angles still as arctangent
/// arguments so that a caller can batch them with others.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Unresolved {
    /// (y, x) of the first link's angle.
    pub first: (f64, f64),
    /// (y, x) of the relative angle.
    pub second: (f64, f64),
    /// cos of the first angle.
    pub cos_first: f64,
    /// sin of the first angle.
    pub sin_first: f64,
    /// cos of the relative angle.
    pub cos_second: f64,
    /// sin of the relative angle.
    pub sin_second: f64,
}

impl Unresolved {
    /// (sin, cos) of first + second + an offset given by its sine and cosine: the direction of
    /// the second link, turned by the offset.
    #[inline]
    pub(crate) fn total(&self, sin_offset: f64, cos_offset: f64) -> (f64, f64) {
        let c = self.cos_first * self.cos_second - self.sin_first * self.sin_second;
        let s = self.sin_first * self.cos_second + self.cos_first * self.sin_second;
        (
            s * cos_offset + c * sin_offset,
            c * cos_offset - s * sin_offset,
        )
    }
}

/// Solves the subproblem: [first, second], each in (−π, π]; `sign` (+1 or −1) picks the branch
/// with sin(second) of that sign.
///
/// The sine of the relative angle comes from the product ((l1 + l2)² − n²)(n² − (l1 − l2)²),
/// which keeps full relative precision near the stretched and folded boundaries where
/// 1 − cos² would cancel.
pub(crate) fn solve(
    l1: f64,
    l2: f64,
    x: f64,
    y: f64,
    sign: f64,
) -> Result<[f64; 2], KinematicsError> {
    let u = solve_unresolved(l1, l2, x, y, sign)?;
    Ok(atan2_array(
        [u.first.0, u.second.0],
        [u.first.1, u.second.1],
    ))
}

/// [`solve`] without its two arctangents.
#[inline]
pub(crate) fn solve_unresolved(
    l1: f64,
    l2: f64,
    x: f64,
    y: f64,
    sign: f64,
) -> Result<Unresolved, KinematicsError> {
    let n2 = x * x + y * y;
    let outer = l1 + l2;
    let inner = (l1 - l2).abs();
    let slack = REACH_TOLERANCE * outer;
    // Squares are compared so that no square root stands on the hot path.
    if n2 > (outer + slack) * (outer + slack) {
        return Err(KinematicsError::Unreachable {
            boundary: Boundary::Outer,
            by: n2.sqrt() - outer,
        });
    }
    if inner > slack && n2 < (inner - slack) * (inner - slack) {
        return Err(KinematicsError::Unreachable {
            boundary: Boundary::Inner,
            by: inner - n2.sqrt(),
        });
    }
    if n2 == 0.0 {
        // l1 = l2 and the target at the origin: the first angle is arbitrary.
        return Err(KinematicsError::Singular(Singularity::Shoulder));
    }
    // 2 l1 l2 · (sin, cos) of the relative angle; atan2 needs no normalisation.
    let sine =
        sign.signum() * ((outer * outer - n2).max(0.0) * (n2 - inner * inner).max(0.0)).sqrt();
    let cosine = n2 - l1 * l1 - l2 * l2;
    let scale = 1.0 / (2.0 * l1 * l2);
    let sin_second = sine * scale;
    let cos_second = (cosine * scale).clamp(-1.0, 1.0);
    // first = atan2(y, x) − atan2(l2 s, l1 + l2 c), as one atan2 of the difference. The
    // vector (cx, sy) has length n·|l1 + l2 e^{i·second}| = n², so no square root either.
    let a = l1 + l2 * cos_second;
    let b = l2 * sin_second;
    let sy = y * a - x * b;
    let cx = x * a + y * b;
    let inverse_n2 = 1.0 / n2;
    Ok(Unresolved {
        first: (sy, cx),
        second: (sine, cosine),
        cos_first: cx * inverse_n2,
        sin_first: sy * inverse_n2,
        cos_second,
        sin_second,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tip(l1: f64, l2: f64, [first, second]: [f64; 2]) -> (f64, f64) {
        (
            l1 * first.cos() + l2 * (first + second).cos(),
            l1 * first.sin() + l2 * (first + second).sin(),
        )
    }

    #[test]
    fn both_branches_reach_the_target() {
        for &(x, y) in &[(0.3, 0.2), (-0.4, 0.1), (0.0, -0.5), (0.45, 0.0)] {
            for sign in [1.0, -1.0] {
                let angles = solve(0.3, 0.25, x, y, sign).expect("reachable");
                let (px, py) = tip(0.3, 0.25, angles);
                assert!((px - x).abs() < 1e-15 && (py - y).abs() < 1e-15);
                // The sines and cosines handed to the PUMA models match the angles.
                let u = solve_unresolved(0.3, 0.25, x, y, sign).expect("reachable");
                let [first, second] = angles;
                assert!(u.sin_second * sign >= 0.0);
                assert!((u.cos_first - first.cos()).abs() < 1e-15);
                assert!((u.sin_first - first.sin()).abs() < 1e-15);
                assert!((u.cos_second - second.cos()).abs() < 1e-15);
                assert!((u.sin_second - second.sin()).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn boundaries() {
        // Stretched: one solution, second = 0 on both branches.
        let [first, second] = solve(0.3, 0.25, 0.55, 0.0, -1.0).expect("on the boundary");
        assert_eq!(second, 0.0);
        assert_eq!(first, 0.0);
        // A hair outside, within the tolerance: clamped onto the boundary.
        assert!(solve(0.3, 0.25, 0.55 * (1.0 + 1e-13), 0.0, 1.0).is_ok());
        match solve(0.3, 0.25, 0.6, 0.0, 1.0) {
            Err(KinematicsError::Unreachable {
                boundary: Boundary::Outer,
                by,
            }) => {
                assert!((by - 0.05).abs() < 1e-15);
            }
            other => panic!("expected outer, got {other:?}"),
        }
        match solve(0.3, 0.25, 0.01, 0.0, 1.0) {
            Err(KinematicsError::Unreachable {
                boundary: Boundary::Inner,
                by,
            }) => {
                assert!((by - 0.04).abs() < 1e-15);
            }
            other => panic!("expected inner, got {other:?}"),
        }
        assert_eq!(
            solve(0.25, 0.25, 0.0, 0.0, 1.0),
            Err(KinematicsError::Singular(Singularity::Shoulder))
        );
    }
}
