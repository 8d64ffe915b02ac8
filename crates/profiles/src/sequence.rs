//! [`Sequence`]: profiles end to end in time, as one profile.

use crate::{Profile, ProfileError, State};

/// Profiles joined end to end: each segment starts exactly when the one before it ends, and
/// the sequence runs from the first segment's start to the last one's end.
///
/// At `t` the sequence is the last segment that starts at or before `t` (before the start,
/// the first): at a joint between two segments, the later one. A segment holds its end state
/// after its end like every profile, so the sequence holds the last segment's end after its
/// end, and before its start the first segment's start. The joints between segments are
/// continuous in whatever the segments agree on: rest-to-rest laws through waypoints
/// ([`RestToRestLaw`](crate::RestToRestLaw)) give a move that stops at every waypoint.
///
/// ```
/// use knotpath_profiles::{Polynomial, Profile, Sequence};
/// let there = Polynomial::rest_to_rest_quintic(0.0, 1.0, 0.0, 1.0)?;
/// let back = Polynomial::rest_to_rest_cubic(1.0, 3.0, 1.0, -1.0)?;
/// let stops = Sequence::new(vec![there, back])?;
/// assert_eq!((stops.start_time(), stops.end_time()), (0.0, 3.0));
/// assert_eq!(stops.position(0.5), 0.5);
/// assert_eq!(stops.position(1.0), 1.0); // the second segment's start
/// assert_eq!(stops.position(9.0), -1.0); // held after the end
/// # Ok::<(), knotpath_profiles::ProfileError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Sequence<P> {
    segments: Vec<P>,
}

impl<P: Profile> Sequence<P> {
    /// Joins `segments`, consecutive in time: segment i + 1 must start at exactly the time
    /// segment i ends (segments built from one list of waypoint times are).
    ///
    /// # Errors
    /// [`ProfileError::TooFew`] for no segment, [`ProfileError::NotConsecutive`] naming the
    /// first segment that does not start where the one before it ends.
    pub fn new(segments: Vec<P>) -> Result<Self, ProfileError> {
        if segments.is_empty() {
            return Err(ProfileError::TooFew {
                what: "a sequence (segments)",
                needed: 1,
                given: 0,
            });
        }
        if let Some((index, pair)) = segments
            .windows(2)
            .enumerate()
            .find(|(_, pair)| pair[1].start_time() != pair[0].end_time())
        {
            return Err(ProfileError::NotConsecutive {
                index: index + 1,
                start: pair[1].start_time(),
                previous_end: pair[0].end_time(),
            });
        }
        Ok(Self { segments })
    }

    /// The segments, in time order (at least one).
    #[must_use]
    pub fn segments(&self) -> &[P] {
        &self.segments
    }

    /// The segments, taken out.
    #[must_use]
    pub fn into_segments(self) -> Vec<P> {
        self.segments
    }

    /// The number of segments (at least 1).
    #[must_use]
    pub fn len(&self) -> usize {
        self.segments.len()
    }

    /// Always false: a sequence has at least one segment.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.segments.is_empty()
    }

    /// The segment in force at `t`: the last one starting at or before `t`, the first before
    /// the start (and for a NaN `t`, which then gives NaN).
    fn segment_at(&self, t: f64) -> &P {
        let i = self
            .segments
            .partition_point(|s| s.start_time() <= t)
            .saturating_sub(1);
        // `i < len`: `partition_point` is at most len, and len >= 1.
        &self.segments[i]
    }
}

impl<P: Profile> Profile for Sequence<P> {
    fn start_time(&self) -> f64 {
        self.segments[0].start_time()
    }

    fn end_time(&self) -> f64 {
        self.segments[self.segments.len() - 1].end_time()
    }

    fn state(&self, t: f64) -> State {
        self.segment_at(t).state(t)
    }

    fn position(&self, t: f64) -> f64 {
        self.segment_at(t).position(t)
    }
}
