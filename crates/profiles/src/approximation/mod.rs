//! The function approximations of the slides' section III: Fourier series, Lagrange
//! interpolation and Chebyshev series, each a [`Profile`](crate::Profile) built from a function
//! or from samples.

mod chebyshev;
mod fourier;
mod lagrange;
mod quadrature;

pub use chebyshev::Chebyshev;
pub use fourier::Fourier;
pub use lagrange::{Lagrange, NodeSpacing};
