//! Between the thesis's PUMA 560 ([`Puma560`]) and the standard-DH one ([`Puma560Dh`]).
//!
//! With equal dimensions ([`dh_dimensions`], [`thesis_dimensions`]) the two models put the
//! flange at the same pose when
//!
//! θᴰᴴ = θᵗ + (−π/2, +π/2, −π/2, 0, 0, +π/2),
//!
//! for these reasons (derived in `docs/ARCHITECTURE.md`, checked to 1e-12 by the tests):
//! - θ1: the thesis measures from +Y, DH from +X, and the thesis's reach direction
//!   (−sin θ1, cos θ1) is DH's −x1: θ1ᴰᴴ = θ1ᵗ − π/2 makes the offsets coincide
//!   (thesis −d·(cos θ1, sin θ1), DH d3·(sin θ1, −cos θ1)).
//! - θ2: the thesis measures the upper arm from the vertical towards its reach Wb = −r, DH
//!   from the horizontal x1 towards z0: θ2ᴰᴴ = θ2ᵗ + π/2.
//! - θ3: at θ3ᵗ = 0 the forearm axis is along the upper arm; at θ3ᴰᴴ = 0 it is perpendicular
//!   (a3 along the upper arm): θ3ᴰᴴ = θ3ᵗ − π/2. Equivalently θ3ᴰᴴ + φ3 = θ3ᵗ − δ = θ3′,
//!   since δ + φ3 = asin(l0/l3) + atan2(d4, a3) = π/2 when l0 = a3 and l3 = √(a3² + d4²).
//! - θ4, θ5 are the same angles; the thesis's wrist is Rz(θ4)·Rx(−θ5)·Rz(θ6) after
//!   Rz(θ1ᵗ)·Rx(−θ23), DH's Rz(θ4)·Ry(−θ5)·Rz(θ6) after Rz(θ1ᴰᴴ)·Ry(−θ23), and conjugating
//!   by the quarter turn of θ1 leaves the tool frame a quarter turn about its z axis apart,
//!   which θ6ᴰᴴ = θ6ᵗ + π/2 takes up.
//!
//! The configurations agree under the mapping: the thesis's lefty (Wb ≥ 0) is DH's
//! [`Shoulder::Left`](crate::Shoulder::Left) (r ≤ 0), elbow and wrist carry over unchanged.

use std::f64::consts::FRAC_PI_2;

#[cfg(doc)]
use super::Puma560;
use super::{Puma560Dh, Puma560DhDimensions, Puma560Dimensions};

/// θᴰᴴ − θᵗ for each joint, radians.
pub const THESIS_TO_DH_OFFSETS: [f64; 6] = [-FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, 0.0, 0.0, FRAC_PI_2];

/// Thesis joint angles to DH joint angles (not wrapped).
#[must_use]
pub fn thesis_to_dh(q: &[f64; 6]) -> [f64; 6] {
    std::array::from_fn(|i| q[i] + THESIS_TO_DH_OFFSETS[i])
}

/// DH joint angles to thesis joint angles (not wrapped).
#[must_use]
pub fn dh_to_thesis(q: &[f64; 6]) -> [f64; 6] {
    std::array::from_fn(|i| q[i] - THESIS_TO_DH_OFFSETS[i])
}

/// The DH dimensions of the arm the thesis's dimensions describe: d1 = l1, a2 = l2,
/// d3 = d1 − d2, a3 = l0, d4 = √(l3² − l0²), d6 = l4.
#[must_use]
pub fn dh_dimensions(t: &Puma560Dimensions) -> Puma560DhDimensions {
    Puma560DhDimensions {
        d1: t.l1,
        a2: t.l2,
        d3: t.d(),
        a3: t.l0,
        d4: ((t.l3 - t.l0) * (t.l3 + t.l0)).sqrt(),
        d6: t.l4,
    }
}

/// The thesis's dimensions of a DH arm: l0 = a3, l1 = d1, l2 = a2, l3 = √(a3² + d4²),
/// l4 = d6, d1 = d3 (the whole net offset), d2 = 0.
#[must_use]
pub fn thesis_dimensions(dh: &Puma560DhDimensions) -> Puma560Dimensions {
    Puma560Dimensions {
        l0: dh.a3,
        l1: dh.d1,
        l2: dh.a2,
        l3: dh.a3.hypot(dh.d4),
        l4: dh.d6,
        d1: dh.d3,
        d2: 0.0,
    }
}

impl Puma560Dh {
    /// The DH model of the same arm as a thesis model's dimensions (free joints).
    ///
    /// # Errors
    /// As [`Puma560Dh::new`].
    pub fn from_thesis(dims: &Puma560Dimensions) -> Result<Self, crate::KinematicsError> {
        Self::new(dh_dimensions(dims))
    }
}
