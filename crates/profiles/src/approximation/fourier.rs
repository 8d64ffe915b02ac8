//! Fourier-series time laws.

use std::f64::consts::{PI, TAU};

use super::quadrature;
use crate::error::{all_finite, finite, interval};
use crate::profile::local_time;
use crate::{Profile, ProfileError, State};

/// A truncated Fourier series over one period [t0, tf]:
/// q(t) = A0/2 + Σ_{n=1}^{N} (A_n cos(n x) + B_n sin(n x)), with x = −π + 2π (t − t0)/(tf − t0)
/// running over [−π, π] as in the slides.
///
/// A Fourier series is periodic: a law with q(t0) ≠ q(tf) converges to the mean of the two
/// at the ends (Gibbs), so this approximation suits periodic or nearly periodic motions.
///
/// # Example: the series of x on [−π, π] has B_n = 2 (−1)^(n+1) / n
/// ```
/// use std::f64::consts::PI;
/// use knotpath_profiles::Fourier;
/// let f = Fourier::from_fn(-PI, PI, 3, |t| t)?;
/// assert!((f.sine()[0] - 2.0).abs() < 1e-12);
/// assert!((f.sine()[1] + 1.0).abs() < 1e-12);
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Fourier {
    t0: f64,
    tf: f64,
    /// A_0..A_N.
    cosine: Vec<f64>,
    /// B_1..B_N.
    sine: Vec<f64>,
}

impl Fourier {
    /// The series with cosine coefficients A_0..A_N (`cosine`, N + 1 values) and sine
    /// coefficients B_1..B_N (`sine`, N values).
    ///
    /// # Errors
    /// [`ProfileError::EmptyInterval`], [`ProfileError::NonFinite`],
    /// [`ProfileError::TooFew`] for no A_0, [`ProfileError::LengthMismatch`] when
    /// `sine.len() + 1 != cosine.len()`.
    pub fn new(t0: f64, tf: f64, cosine: Vec<f64>, sine: Vec<f64>) -> Result<Self, ProfileError> {
        interval(t0, tf)?;
        if cosine.is_empty() {
            return Err(ProfileError::TooFew {
                what: "a Fourier series (cosine coefficients)",
                needed: 1,
                given: 0,
            });
        }
        if sine.len() + 1 != cosine.len() {
            return Err(ProfileError::LengthMismatch {
                what: "sine coefficients B_1..B_N",
                expected: cosine.len() - 1,
                given: sine.len(),
            });
        }
        all_finite("cosine coefficient", &cosine)?;
        all_finite("sine coefficient", &sine)?;
        Ok(Self {
            t0,
            tf,
            cosine,
            sine,
        })
    }

    /// The first `harmonics` harmonics of `f` (a function of time) over [t0, tf], from the
    /// slides' integrals A_n = (1/π) ∫ q cos(nx) dx, B_n = (1/π) ∫ q sin(nx) dx, evaluated by
    /// composite 8-point Gauss–Legendre quadrature on max(16, 4(N + 1)) panels.
    ///
    /// # Errors
    /// [`ProfileError::EmptyInterval`], and [`ProfileError::NonFinite`] when `f` returns a
    /// NaN or infinite value.
    pub fn from_fn(
        t0: f64,
        tf: f64,
        harmonics: usize,
        mut f: impl FnMut(f64) -> f64,
    ) -> Result<Self, ProfileError> {
        let t = interval(t0, tf)?;
        let panels = (4 * (harmonics + 1)).max(16);
        let mut cosine = vec![0.0; harmonics + 1];
        let mut sine = vec![0.0; harmonics];
        for (x, w) in quadrature::composite(-PI, PI, panels) {
            let q = finite("function value", f(t0 + (x + PI) * t / TAU))? * w / PI;
            cosine[0] += q;
            for n in 1..=harmonics {
                let (s, c) = (n as f64 * x).sin_cos();
                cosine[n] += q * c;
                sine[n - 1] += q * s;
            }
        }
        Ok(Self {
            t0,
            tf,
            cosine,
            sine,
        })
    }

    /// The first `harmonics` harmonics from M equally spaced samples of one period,
    /// `samples[j]` = q(t0 + j (tf − t0)/M), j = 0..M (tf itself, the start of the next period,
    /// is not a sample): A_n = (2/M) Σ q_j cos(n x_j), B_n = (2/M) Σ q_j sin(n x_j).
    /// With M = 2N + 1 the series interpolates the samples.
    ///
    /// # Errors
    /// [`ProfileError::EmptyInterval`], [`ProfileError::NonFinite`], [`ProfileError::TooFew`]
    /// when M < 2N + 1.
    pub fn from_samples(
        t0: f64,
        tf: f64,
        samples: &[f64],
        harmonics: usize,
    ) -> Result<Self, ProfileError> {
        interval(t0, tf)?;
        let m = samples.len();
        if m < 2 * harmonics + 1 {
            return Err(ProfileError::TooFew {
                what: "a Fourier series of N harmonics (2N + 1 samples)",
                needed: 2 * harmonics + 1,
                given: m,
            });
        }
        all_finite("sample", samples)?;
        let scale = 2.0 / m as f64;
        let mut cosine = vec![0.0; harmonics + 1];
        let mut sine = vec![0.0; harmonics];
        for (j, &q) in samples.iter().enumerate() {
            let x = -PI + TAU * j as f64 / m as f64;
            cosine[0] += scale * q;
            for n in 1..=harmonics {
                let (s, c) = (n as f64 * x).sin_cos();
                cosine[n] += scale * q * c;
                sine[n - 1] += scale * q * s;
            }
        }
        Ok(Self {
            t0,
            tf,
            cosine,
            sine,
        })
    }

    /// A_0..A_N.
    pub fn cosine(&self) -> &[f64] {
        &self.cosine
    }

    /// B_1..B_N.
    pub fn sine(&self) -> &[f64] {
        &self.sine
    }

    /// N, the number of harmonics.
    pub fn harmonics(&self) -> usize {
        self.sine.len()
    }
}

impl Profile for Fourier {
    crate::profile::stored_interval!();

    fn state(&self, t: f64) -> State {
        let w = TAU / (self.tf - self.t0);
        let x = -PI + w * local_time(t, self.t0, self.tf);
        let (s1, c1) = x.sin_cos();
        let (mut s, mut c) = (s1, c1);
        let (mut q, mut v, mut a, mut j) = (0.5 * self.cosine[0], 0.0, 0.0, 0.0);
        for (n, (&an, &bn)) in self.cosine[1..].iter().zip(&self.sine).enumerate() {
            let n = (n + 1) as f64;
            // even = A cos + B sin; d/dx even = n·odd; d/dx odd = −n·even.
            let even = an * c + bn * s;
            let odd = -an * s + bn * c;
            q += even;
            v += n * odd;
            a -= n * n * even;
            j -= n * n * n * odd;
            (c, s) = (c * c1 - s * s1, s * c1 + c * s1);
        }
        State {
            position: q,
            velocity: w * v,
            acceleration: w * w * a,
            jerk: w * w * w * j,
        }
    }
}
