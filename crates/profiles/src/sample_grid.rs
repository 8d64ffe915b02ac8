//! [`SampleGrid`]: the instants at which a trajectory is sampled at a fixed rate, both ends
//! included.

use crate::ProfileError;
use crate::error::{finite, positive};

/// The instants t0 + k/rate of [start, end], the last of them the end itself.
///
/// The regular instants run while they fall before the end by more than a millionth of a
/// period and more than 2 ns; then comes the end. So the start and the end are always
/// samples (when end > start), the last step is never a sliver, and instants printed to the
/// nanosecond stay distinct. A span of zero gives the one instant `start`.
///
/// Building the grid does the arithmetic once; [`instant`](Self::instant) is one
/// multiply-add, and [`instants`](Self::instants) iterates them without allocating.
///
/// ```
/// use knotpath_profiles::SampleGrid;
/// let grid = SampleGrid::new(0.0, 0.9, 4.0)?;
/// assert_eq!(grid.count(), 5);
/// assert_eq!(grid.instants().collect::<Vec<_>>(), [0.0, 0.25, 0.5, 0.75, 0.9]);
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampleGrid {
    start: f64,
    end: f64,
    rate: f64,
    count: usize,
}

impl SampleGrid {
    /// The grid over [`start`, `end`] at `rate` samples per unit of time (Hz for seconds).
    ///
    /// A span so long at this rate that its count passes 10¹⁵ (or overflows) gives
    /// [`count`](Self::count) = `usize::MAX`: a caller with a budget compares the count with
    /// it before sampling.
    ///
    /// # Errors
    /// [`ProfileError::NonFinite`] for a NaN or infinite `start`, `end` or `rate`,
    /// [`ProfileError::EmptyInterval`] when `end < start`, [`ProfileError::NotPositive`] for
    /// a rate of zero or below.
    pub fn new(start: f64, end: f64, rate: f64) -> Result<Self, ProfileError> {
        finite("sample grid start", start)?;
        finite("sample grid end", end)?;
        if end < start {
            return Err(ProfileError::EmptyInterval { t0: start, tf: end });
        }
        positive("sample rate", rate)?;
        Ok(Self {
            start,
            end,
            rate,
            count: count(start, end, rate),
        })
    }

    /// The first instant.
    #[must_use]
    pub fn start(&self) -> f64 {
        self.start
    }

    /// The last instant.
    #[must_use]
    pub fn end(&self) -> f64 {
        self.end
    }

    /// Samples per unit of time.
    #[must_use]
    pub fn rate(&self) -> f64 {
        self.rate
    }

    /// The number of instants: at least 1, and at least 2 when end > start.
    #[must_use]
    pub fn count(&self) -> usize {
        self.count
    }

    /// Instant `k`: start + k/rate, and the end for the last one (`k >= count − 1`, so an
    /// index past the grid gives the end too).
    #[must_use]
    pub fn instant(&self, k: usize) -> f64 {
        if k + 1 >= self.count {
            self.end
        } else {
            self.start + k as f64 / self.rate
        }
    }

    /// Every instant in order, without allocating.
    #[must_use]
    pub fn instants(&self) -> Instants {
        Instants {
            grid: *self,
            next: 0,
        }
    }
}

/// The instants of a [`SampleGrid`] in order ([`SampleGrid::instants`]).
#[derive(Debug, Clone)]
pub struct Instants {
    grid: SampleGrid,
    next: usize,
}

impl Iterator for Instants {
    type Item = f64;

    fn next(&mut self) -> Option<f64> {
        if self.next >= self.grid.count {
            return None;
        }
        let t = self.grid.instant(self.next);
        self.next += 1;
        Some(t)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = self.grid.count - self.next;
        (left, Some(left))
    }
}

impl ExactSizeIterator for Instants {}

/// The number of instants over [`t0`, `tf`] at `rate`; saturates at `usize::MAX` for an
/// absurd span.
fn count(t0: f64, tf: f64, rate: f64) -> usize {
    let span = (tf - t0) * rate;
    if !span.is_finite() || span < 0.0 {
        return usize::MAX;
    }
    if span == 0.0 {
        return 1;
    }
    let whole = span.floor();
    if whole >= 1e15 {
        return usize::MAX;
    }
    // Truncation is exact: 0 ≤ whole < 1e15 < 2^53.
    let steps = whole as usize;
    // The last regular instant is taken as tf when it falls within a millionth of a period
    // or within 2 ns of it (so that the nanosecond times stay distinct).
    let rest = span - whole;
    let regular = if rest <= 1e-6 || rest / rate < 2e-9 {
        steps
    } else {
        steps + 1
    };
    regular.max(1) + 1
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all(t0: f64, tf: f64, rate: f64) -> Vec<f64> {
        let grid = SampleGrid::new(t0, tf, rate).unwrap();
        let n = grid.count();
        let by_index: Vec<f64> = (0..n).map(|k| grid.instant(k)).collect();
        let iterated: Vec<f64> = grid.instants().collect();
        assert_eq!(by_index, iterated);
        assert_eq!(grid.instants().len(), n);
        by_index
    }

    #[test]
    fn instants_keep_both_ends() {
        assert_eq!(all(0.0, 1.0, 4.0), vec![0.0, 0.25, 0.5, 0.75, 1.0]);
        assert_eq!(all(0.0, 0.9, 4.0), vec![0.0, 0.25, 0.5, 0.75, 0.9]);
        // 0.99 × 100 is 98.99999999999999 in f64: the last regular instant is the end.
        let t = all(0.01, 1.0, 100.0);
        assert_eq!(t.len(), 100);
        assert_eq!((t[0], t[99]), (0.01, 1.0));
        // A rate too slow for the span still gives the start and the end.
        assert_eq!(all(0.0, 1.0, 1e-3), vec![0.0, 1.0]);
        // An absurd span saturates: 10¹⁶ periods, and a product that overflows.
        assert_eq!(SampleGrid::new(0.0, 1e9, 1e7).unwrap().count(), usize::MAX);
        assert_eq!(
            SampleGrid::new(0.0, 1e300, 1e300).unwrap().count(),
            usize::MAX
        );
        // 1 MHz over 10.000001 µs: the regular instant at 10 µs is 1 ps before the end, so
        // it is the end.
        let t = all(0.0, 1.0000001e-5, 1e6);
        assert_eq!(t.len(), 11);
        assert_eq!(t[10], 1.0000001e-5);
    }

    #[test]
    fn a_span_of_zero_is_one_instant() {
        assert_eq!(all(2.5, 2.5, 10.0), vec![2.5]);
    }

    #[test]
    fn bad_grids_are_refused_naming_the_value() {
        assert!(matches!(
            SampleGrid::new(0.0, 1e9, f64::INFINITY),
            Err(ProfileError::NonFinite {
                name: "sample rate",
                ..
            })
        ));
        assert!(matches!(
            SampleGrid::new(f64::NAN, 1.0, 1.0),
            Err(ProfileError::NonFinite {
                name: "sample grid start",
                ..
            })
        ));
        assert_eq!(
            SampleGrid::new(1.0, 0.5, 1.0),
            Err(ProfileError::EmptyInterval { t0: 1.0, tf: 0.5 })
        );
        assert_eq!(
            SampleGrid::new(0.0, 1.0, 0.0),
            Err(ProfileError::NotPositive {
                name: "sample rate",
                value: 0.0
            })
        );
    }
}
