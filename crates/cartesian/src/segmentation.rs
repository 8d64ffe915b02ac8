//! The thesis's section 3.2: the division of a path into segments of nearly constant
//! curvature, with the thesis's fix to step 3.

use crate::error::{CartesianError, interval, positive};
use crate::options::derived_curvature;
use crate::path::CartesianPath;

/// The equal time steps over which [`path_length`] sums its chords.
pub const PATH_LENGTH_INTERVALS: usize = 256;

/// The length of the path's curve, m: the sum of the chords between its positions at
/// [`PATH_LENGTH_INTERVALS`] + 1 equally spaced instants of [t0, tf] (the curve's length to
/// about (κh)²/24 relative, h the chord; a lower bound). The scale the derived segmentation
/// values are taken from ([`Segmentation`](crate::Segmentation)): a path scaled by s has s
/// times its length, to rounding.
///
/// ```
/// use knotpath_cartesian::{path_length, LinePath};
/// use knotpath_profiles::Polynomial;
/// use nalgebra::Isometry3;
///
/// let law = Polynomial::rest_to_rest_cubic(0.0, 2.0, 0.0, 1.0)?;
/// let line = LinePath::new(Isometry3::translation(0.0, 0.0, 0.0),
///                          Isometry3::translation(0.3, 0.4, 0.0), law)?;
/// assert!((path_length(&line)? - 0.5).abs() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// A path with an empty interval; a position that is not finite, naming its time.
pub fn path_length<P: CartesianPath + ?Sized>(path: &P) -> Result<f64, CartesianError> {
    let (t0, tf) = (path.start_time(), path.end_time());
    interval("path", t0, tf)?;
    let step = (tf - t0) / PATH_LENGTH_INTERVALS as f64;
    let at = |k: usize| -> Result<nalgebra::Point3<f64>, CartesianError> {
        let t = if k == PATH_LENGTH_INTERVALS {
            tf
        } else {
            t0 + k as f64 * step
        };
        let p = path.position(t);
        if p.coords.iter().all(|c| c.is_finite()) {
            Ok(p)
        } else {
            Err(CartesianError::NonFinitePath { time: t })
        }
    };
    let mut previous = at(0)?;
    let mut length = 0.0;
    for k in 1..=PATH_LENGTH_INTERVALS {
        let p = at(k)?;
        length += (p - previous).norm();
        previous = p;
    }
    Ok(length)
}

/// A piece of the path found by section 3.2: its curvature at the grid points the backward
/// search visited differs from κ(Tsi) by less than ε1, except where the thesis's fix kept the
/// original Tf (the search came back to Tsi), and the last segment, whose end is not sampled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathSegment {
    /// Tsi, s.
    pub start: f64,
    /// Tgi, s.
    pub end: f64,
    /// κ(Tsi), 1/m.
    pub curvature: f64,
}

/// Divides `path` into segments (section 3.2, steps 1 to 5), with the curvature tolerance ε1
/// given, or, for `None`, derived from the path's length as the approximation derives it
/// ([`Segmentation::curvature`](crate::Segmentation::curvature)).
///
/// With δt = (Tg − Ts)/df and δt′ = δt/df: from T0, step 2 advances Tf = T0 + nδt until
/// |κ(T0) − κ(Tf)| > ε1 (eq 18) or Tf reaches Tg (then the last segment ends at Tg, where
/// κ is never evaluated, so a cusp at the path's end does no harm); step 3 comes back,
/// Tf′ = Tf − mδt′, until |κ(T0) − κ(Tf′)| < ε1 (eq 20). The thesis's fix: the backward
/// search stops at T0, and if it gets there, the segment ends at the original Tf. Every
/// segment is a whole number of δt′ long, at least one, so there are at most df² segments;
/// times are computed as T0 + k·δt′ from integers, so they do not drift.
///
/// # Errors
/// A given tolerance that is not positive or not finite, a divisor below 2, an empty path interval; a
/// curvature that cannot be evaluated where the algorithm needs it (a stationary point inside
/// the path), naming its time.
pub fn segment_by_curvature<P: CartesianPath + ?Sized>(
    path: &P,
    curvature_tolerance: Option<f64>,
    divisor: u32,
) -> Result<Vec<PathSegment>, CartesianError> {
    if let Some(tolerance) = curvature_tolerance {
        positive("curvature tolerance", tolerance)?;
    }
    if divisor < 2 {
        return Err(CartesianError::OutOfRange {
            name: "divisor df",
            requirement: "at least 2",
            value: f64::from(divisor),
        });
    }
    interval("path", path.start_time(), path.end_time())?;
    let curvature_tolerance = match curvature_tolerance {
        Some(tolerance) => tolerance,
        None => derived_curvature(path)?,
    };
    segments(path, curvature_tolerance, divisor)
}

/// [`segment_by_curvature`] on checked input (a tolerance that is positive, possibly
/// infinite; a divisor of at least 2; a path interval that is not empty).
pub(crate) fn segments<P: CartesianPath + ?Sized>(
    path: &P,
    curvature_tolerance: f64,
    divisor: u32,
) -> Result<Vec<PathSegment>, CartesianError> {
    let (ts, tg) = (path.start_time(), path.end_time());
    let df = u64::from(divisor);
    // Steps of δt′; δt = df steps; the path is df² steps long.
    let total = df * df;
    let small = (tg - ts) / total as f64;
    let at = |k: u64| {
        if k >= total {
            tg
        } else {
            ts + k as f64 * small
        }
    };
    let mut segments = Vec::new();
    let mut k0 = 0_u64;
    while k0 < total {
        let t0 = at(k0);
        let kappa0 = path.curvature(t0)?;
        // Step 2: forward in steps of δt.
        let mut kf = k0 + df;
        let exceeded = loop {
            if kf >= total {
                break false;
            }
            if (kappa0 - path.curvature(at(kf))?).abs() > curvature_tolerance {
                break true;
            }
            kf += df;
        };
        if !exceeded {
            segments.push(PathSegment {
                start: t0,
                end: tg,
                curvature: kappa0,
            });
            break;
        }
        // Step 3, with the fix: back in steps of δt′, never to T0 itself.
        let mut kb = kf - 1;
        while kb > k0 && (kappa0 - path.curvature(at(kb))?).abs() >= curvature_tolerance {
            kb -= 1;
        }
        let end = if kb > k0 { kb } else { kf };
        segments.push(PathSegment {
            start: t0,
            end: at(end),
            curvature: kappa0,
        });
        k0 = end;
    }
    Ok(segments)
}
