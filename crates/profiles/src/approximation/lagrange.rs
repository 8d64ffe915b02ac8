//! Lagrange interpolation (the slides call it "Legendre").

use std::f64::consts::PI;

use crate::error::{all_finite, finite, interval, samples};
use crate::profile::local_time;
use crate::{Profile, ProfileError, State};

/// Where [`Lagrange::from_fn`] samples the function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NodeSpacing {
    /// t_i = t0 + i T / n: the slides' choice; beware Runge's oscillation at high degree.
    Equispaced,
    /// Chebyshev–Lobatto points t_i = t0 + T (1 − cos(π i / n)) / 2: both ends included,
    /// clustered towards them, which keeps the interpolation error near its best.
    Chebyshev,
}

/// The interpolating polynomial q_n(t) = Σ L_i(t) q(t_i), L_i(t) = Π_{j≠i} (t − t_j)/(t_i − t_j),
/// through n + 1 samples, on [t_first, t_last].
///
/// Held in Newton's divided-difference form over Leja-ordered nodes (the same polynomial as
/// the slides' Lagrange formula), in τ = t − t0, which gives position, velocity, acceleration
/// and jerk in one pass.
///
/// # Example: three samples of t² reproduce it exactly
/// ```
/// use knotpath_profiles::{Lagrange, Profile};
/// let q = Lagrange::from_samples(&[0.0, 1.0, 3.0], &[0.0, 1.0, 9.0])?;
/// assert!((q.position(2.0) - 4.0).abs() < 1e-12);
/// assert!((q.acceleration(0.5) - 2.0).abs() < 1e-12);
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Lagrange {
    /// Sample times, absolute.
    times: Vec<f64>,
    /// Sample times minus t0, in Leja order (see [`leja_order`]).
    nodes: Vec<f64>,
    /// Divided differences q[τ_0], q[τ_0, τ_1], ….
    newton: Vec<f64>,
}

impl Lagrange {
    /// The interpolant through the samples (t_i, q_i), times strictly increasing.
    ///
    /// # Errors
    /// [`ProfileError::TooFew`] for fewer than two samples, [`ProfileError::LengthMismatch`],
    /// [`ProfileError::NonFinite`], [`ProfileError::UnorderedTimes`].
    pub fn from_samples(times: &[f64], values: &[f64]) -> Result<Self, ProfileError> {
        samples("Lagrange interpolation (samples)", times, values, 2)?;
        let t0 = times[0];
        let order = leja_order(times);
        let nodes: Vec<f64> = order.iter().map(|&i| times[i] - t0).collect();
        let mut newton: Vec<f64> = order.iter().map(|&i| values[i]).collect();
        for k in 1..nodes.len() {
            for i in (k..nodes.len()).rev() {
                newton[i] = (newton[i] - newton[i - 1]) / (nodes[i] - nodes[i - k]);
            }
        }
        all_finite("divided difference", &newton)?;
        Ok(Self {
            times: times.to_vec(),
            nodes,
            newton,
        })
    }

    /// The interpolant of `f` at `points` nodes (degree `points − 1`) over [t0, tf].
    ///
    /// # Errors
    /// [`ProfileError::EmptyInterval`], [`ProfileError::TooFew`] for fewer than two points,
    /// [`ProfileError::NonFinite`] when `f` returns a NaN or infinite value.
    pub fn from_fn(
        t0: f64,
        tf: f64,
        points: usize,
        spacing: NodeSpacing,
        mut f: impl FnMut(f64) -> f64,
    ) -> Result<Self, ProfileError> {
        let t = interval(t0, tf)?;
        if points < 2 {
            return Err(ProfileError::TooFew {
                what: "Lagrange interpolation (points)",
                needed: 2,
                given: points,
            });
        }
        let n = (points - 1) as f64;
        let times: Vec<f64> = (0..points)
            .map(|i| {
                let fraction = match spacing {
                    NodeSpacing::Equispaced => i as f64 / n,
                    NodeSpacing::Chebyshev => 0.5 * (1.0 - (PI * i as f64 / n).cos()),
                };
                t0 + t * fraction
            })
            .collect();
        let values = times
            .iter()
            .map(|&ti| finite("function value", f(ti)))
            .collect::<Result<Vec<_>, _>>()?;
        Self::from_samples(&times, &values)
    }

    /// The sample times t_0..t_n.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// The degree n (samples − 1).
    pub fn degree(&self) -> usize {
        self.nodes.len() - 1
    }
}

/// The Leja ordering of the nodes: start from the one farthest from the centre, then take
/// each time the node that maximises the product of distances to those already taken. Newton's
/// form evaluated in this order is numerically stable (Reichel 1990); in increasing order its
/// rounding grows with the divided differences.
fn leja_order(times: &[f64]) -> Vec<usize> {
    let n = times.len();
    let centre = 0.5 * (times[0] + times[n - 1]);
    let mut order = Vec::with_capacity(n);
    let mut log_product = vec![0.0f64; n];
    let mut taken = vec![false; n];
    let mut next = if (times[0] - centre).abs() >= (times[n - 1] - centre).abs() {
        0
    } else {
        n - 1
    };
    for _ in 0..n {
        order.push(next);
        taken[next] = true;
        let picked = times[next];
        let mut best = None;
        for (i, lp) in log_product.iter_mut().enumerate() {
            if taken[i] {
                continue;
            }
            // Sums of logarithms: the products themselves under- or overflow at high degree.
            *lp += (times[i] - picked).abs().ln();
            if best.is_none_or(|(_, b)| *lp > b) {
                best = Some((i, *lp));
            }
        }
        next = best.map_or(next, |(i, _)| i);
    }
    order
}

impl Profile for Lagrange {
    fn start_time(&self) -> f64 {
        self.times[0]
    }

    fn end_time(&self) -> f64 {
        self.times[self.times.len() - 1]
    }

    fn state(&self, t: f64) -> State {
        let tau = local_time(t, self.start_time(), self.end_time());
        let n = self.newton.len() - 1;
        let (mut p, mut d1, mut d2, mut d3) = (self.newton[n], 0.0, 0.0, 0.0);
        // p_k(τ) = c_k + (τ − τ_k) p_{k+1}(τ), differentiated term by term.
        for k in (0..n).rev() {
            let x = tau - self.nodes[k];
            d3 = d3 * x + 3.0 * d2;
            d2 = d2 * x + 2.0 * d1;
            d1 = d1 * x + p;
            p = p * x + self.newton[k];
        }
        State {
            position: p,
            velocity: d1,
            acceleration: d2,
            jerk: d3,
        }
    }
}
