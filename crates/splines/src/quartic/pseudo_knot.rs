//! Chang's end treatment (thesis eqs 27–31): two quartic pieces over one knot interval,
//! split at a pseudo knot in its middle, meeting a known state at both ends.
//!
//! # The rebuilt system
//! Over [t_l, t_r] with H = (t_r − t_l)/2 and the pseudo knot at t_l + H, the unknowns are
//! X = [a_L, b_L, a_R, b_R, c_M, d_M, e_M] (the left piece's free coefficients, the right
//! piece's, and the state at the pseudo knot). Six rows are the stated constraints:
//! position, velocity and acceleration continuity at the pseudo knot, and position, velocity
//! and acceleration at t_r. The seventh fixes the one degree of freedom left: the pseudo value
//! e_M minimizes the tracking error ∫ (Q − L)² over the interval, L the chord between the two
//! real knots. Solved in closed form (sympy; docs/splines.md):
//!
//! e_M* = (e_l + y_r)/2 − (c_l + c_r) H²/48 + 37 (v_r − d_l) H / 480,
//!
//! with c = half the acceleration; for any e_M the constraints give
//! a_L H⁴ = 2e_l − 3e_M + y_r + (3/2)d_l H − (1/2)v_r H + (5/6)c_l H² + (1/6)c_r H² and
//! a_R H⁴ = e_l − 3e_M + 2y_r + (1/2)d_l H − (3/2)v_r H + (1/6)c_l H² + (5/6)c_r H²,
//! the b's following from the positions at the pseudo knot and at t_r.

use super::smoothness::{KnotState, end_state, piece_with_quartic};

/// The two pieces and the pseudo knot's state of a block.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Block {
    /// The piece over [t_l, t_l + H], ascending coefficients.
    pub left: [f64; 5],
    /// The piece over [t_l + H, t_r].
    pub right: [f64; 5],
    /// The pseudo knot's value.
    pub pseudo_value: f64,
}

/// The tracking-error-minimizing pseudo value e_M* for a block from `left` to the state
/// (`y_r`, velocity `v_r`, half-acceleration `c_r`) over half-width `h`.
pub(crate) fn optimal_pseudo_value(left: KnotState, y_r: f64, v_r: f64, c_r: f64, h: f64) -> f64 {
    0.5 * (left.e + y_r) - (left.c + c_r) * h * h / 48.0 + 37.0 * (v_r - left.d) * h / 480.0
}

/// The block with a given pseudo value `e_m` (every constraint met; optimal only for
/// [`optimal_pseudo_value`]).
pub(crate) fn block_with_pseudo_value(
    left: KnotState,
    y_r: f64,
    v_r: f64,
    c_r: f64,
    h: f64,
    e_m: f64,
) -> Block {
    let (dh, vh, h2) = (left.d * h, v_r * h, h * h);
    let a_left =
        2.0 * left.e - 3.0 * e_m + y_r + 1.5 * dh - 0.5 * vh + (5.0 * left.c + c_r) * h2 / 6.0;
    let a_right =
        left.e - 3.0 * e_m + 2.0 * y_r + 0.5 * dh - 1.5 * vh + (left.c + 5.0 * c_r) * h2 / 6.0;
    let left_piece = piece_with_quartic(left, e_m, h, a_left);
    let middle = end_state(&left_piece, h, e_m);
    Block {
        left: left_piece,
        right: piece_with_quartic(middle, y_r, h, a_right),
        pseudo_value: e_m,
    }
}

/// The block of Chang's end treatment: [`block_with_pseudo_value`] at [`optimal_pseudo_value`].
pub(crate) fn pseudo_knot_block(left: KnotState, y_r: f64, v_r: f64, c_r: f64, h: f64) -> Block {
    let e_m = optimal_pseudo_value(left, y_r, v_r, c_r, h);
    block_with_pseudo_value(left, y_r, v_r, c_r, h, e_m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chord_deviation::squared_deviation;
    use knotpath_profiles::evaluate_power_series;

    const LEFT: KnotState = KnotState {
        e: 0.4,
        d: -0.7,
        c: 1.3,
    };
    const Y_R: f64 = -0.2;
    const V_R: f64 = 0.5;
    const C_R: f64 = -0.9;
    const H: f64 = 0.6;

    /// ∫ (Q − L)² over the block, L the chord from LEFT.e to Y_R over [0, 2H].
    fn block_error(b: &Block) -> f64 {
        let slope = (Y_R - LEFT.e) / (2.0 * H);
        squared_deviation(&b.left, H, LEFT.e, slope)
            + squared_deviation(&b.right, H, LEFT.e + slope * H, slope)
    }

    #[test]
    fn every_pseudo_value_meets_the_six_constraints() {
        for e_m in [-1.0, 0.0, 0.3, 2.5] {
            let b = block_with_pseudo_value(LEFT, Y_R, V_R, C_R, H, e_m);
            let l = evaluate_power_series(&b.left, H);
            let r0 = evaluate_power_series(&b.right, 0.0);
            let r1 = evaluate_power_series(&b.right, H);
            for (x, y) in [
                (l[0], r0[0]),
                (l[1], r0[1]),
                (l[2], r0[2]),
                (r0[0], e_m),
                (r1[0], Y_R),
                (r1[1], V_R),
                (r1[2], 2.0 * C_R),
            ] {
                assert!((x - y).abs() < 1e-12, "{x} vs {y} at e_m = {e_m}");
            }
        }
    }

    #[test]
    fn the_optimal_pseudo_value_minimizes_the_tracking_error() {
        let best = pseudo_knot_block(LEFT, Y_R, V_R, C_R, H);
        let least = block_error(&best);
        for delta in [1e-4, -1e-4, 1e-2, -1e-2] {
            let other = block_with_pseudo_value(LEFT, Y_R, V_R, C_R, H, best.pseudo_value + delta);
            assert!(block_error(&other) > least, "delta {delta}");
        }
    }
}
