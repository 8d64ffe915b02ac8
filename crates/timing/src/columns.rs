//! The path's derivatives with respect to s at a list of path parameters, sampled joint by
//! joint with [`Profile::sample_states`], a [`Chunk`] at a time ([`sample_chunks`]), or kept
//! whole ([`Columns`]).

use knotpath_profiles::{Profile, State, Trajectory};

use crate::error::TimingError;
use crate::path::time_at;

/// Instants sampled at a time (their states stay in the first-level cache).
pub(crate) const CHUNK: usize = 256;

/// One joint's (q′, q″, q‴) = (L·Q̇, L²·Q̈, L³·Q⃛) at up to [`CHUNK`] consecutive instants,
/// and the first of them whose state (q = Q included) is not finite.
pub(crate) struct Chunk {
    pub d1: [f64; CHUNK],
    pub d2: [f64; CHUNK],
    pub d3: [f64; CHUNK],
    /// Instants in the chunk.
    pub len: usize,
    pub non_finite: Option<usize>,
}

impl Chunk {
    /// The chunk's q′, q″ and q‴.
    #[inline]
    pub fn derivatives(&self) -> [&[f64]; 3] {
        [
            &self.d1[..self.len],
            &self.d2[..self.len],
            &self.d3[..self.len],
        ]
    }
}

/// Samples every joint of `path` (its span `(start, span)` on its own clock) at the path
/// parameters `s`, joint after joint, [`CHUNK`] instants at a time (one
/// [`Profile::sample_states`] call each), handing `each(joint, first instant, chunk)` the
/// derivatives there. Returns the first (instant, joint), in instant order, whose state is
/// not finite.
pub(crate) fn sample_chunks<P: Profile>(
    path: &Trajectory<P>,
    (start, span): (f64, f64),
    s: &[f64],
    mut each: impl FnMut(usize, usize, &Chunk),
) -> Option<(usize, usize)> {
    let (l1, l2) = (span, span * span);
    let l3 = l2 * span;
    let mut taus = [0.0; CHUNK];
    let mut states = [State::default(); CHUNK];
    let mut chunk = Chunk {
        d1: [0.0; CHUNK],
        d2: [0.0; CHUNK],
        d3: [0.0; CHUNK],
        len: 0,
        non_finite: None,
    };
    let mut first: Option<(usize, usize)> = None;
    for (joint, profile) in path.iter().enumerate() {
        for (c, part) in s.chunks(CHUNK).enumerate() {
            let len = part.len();
            for (tau, &s) in taus.iter_mut().zip(part) {
                *tau = time_at(start, span, s);
            }
            profile.sample_states(&taus[..len], &mut states[..len]);
            // 0·x is ±0 for a finite x and NaN otherwise: sums of them, lane by lane, say
            // whether every value is finite.
            let mut finite = [0.0_f64; 4];
            let slots = chunk.d1.iter_mut().zip(&mut chunk.d2).zip(&mut chunk.d3);
            for (((d1, d2), d3), q) in slots.zip(&states[..len]) {
                (*d1, *d2, *d3) = (q.velocity * l1, q.acceleration * l2, q.jerk * l3);
                for (lane, x) in finite.iter_mut().zip([q.position, *d1, *d2, *d3]) {
                    *lane += 0.0 * x;
                }
            }
            chunk.len = len;
            chunk.non_finite = None;
            if finite != [0.0; 4] {
                chunk.non_finite = (0..len).find(|&k| {
                    let q = State {
                        position: states[k].position,
                        velocity: chunk.d1[k],
                        acceleration: chunk.d2[k],
                        jerk: chunk.d3[k],
                    };
                    finite_at(&[q], 0.0, 0.0).is_err()
                });
            }
            if let Some(k) = chunk.non_finite {
                let at = c * CHUNK + k;
                if first.is_none_or(|(n, _)| at < n) {
                    first = Some((at, joint));
                }
            }
            each(joint, c * CHUNK, &chunk);
        }
    }
    first
}

/// q′, q″ and q‴ of every joint at every instant of a list, joint by joint: joint j's at
/// instant k at `j * len + k`.
#[derive(Debug, Clone)]
pub(crate) struct Columns {
    /// Instants per joint.
    pub len: usize,
    pub d1: Vec<f64>,
    pub d2: Vec<f64>,
    pub d3: Vec<f64>,
}

impl Columns {
    /// Every joint of `path` at the path parameters `s` ([`sample_chunks`]), and the first
    /// (instant, joint) whose state is not finite.
    pub fn sample<P: Profile>(
        path: &Trajectory<P>,
        span: (f64, f64),
        s: &[f64],
    ) -> (Self, Option<(usize, usize)>) {
        let size = s.len() * path.len();
        let mut columns = Self {
            len: s.len(),
            d1: Vec::with_capacity(size),
            d2: Vec::with_capacity(size),
            d3: Vec::with_capacity(size),
        };
        let non_finite = sample_chunks(path, span, s, |_, _, chunk| {
            let [d1, d2, d3] = chunk.derivatives();
            columns.d1.extend_from_slice(d1);
            columns.d2.extend_from_slice(d2);
            columns.d3.extend_from_slice(d3);
        });
        (columns, non_finite)
    }

    /// Joint j's q′, q″ and q‴ at every instant.
    #[inline]
    pub fn joint(&self, joint: usize) -> [&[f64]; 3] {
        let range = joint * self.len..(joint + 1) * self.len;
        [
            &self.d1[range.clone()],
            &self.d2[range.clone()],
            &self.d3[range],
        ]
    }

    /// Joint j's state (position 0) at instant k.
    #[inline]
    pub fn state(&self, joint: usize, k: usize) -> State {
        let at = joint * self.len + k;
        State {
            position: 0.0,
            velocity: self.d1[at],
            acceleration: self.d2[at],
            jerk: self.d3[at],
        }
    }
}

/// The error for the first joint of `states` (one instant's, at path parameter `s` and time
/// `tau`) whose state is not finite.
pub(crate) fn finite_at(states: &[State], s: f64, tau: f64) -> Result<(), TimingError> {
    let finite = |q: &State| {
        q.position.is_finite()
            && q.velocity.is_finite()
            && q.acceleration.is_finite()
            && q.jerk.is_finite()
    };
    match states.iter().position(|q| !finite(q)) {
        None => Ok(()),
        Some(joint) => Err(TimingError::NonFinitePath {
            joint,
            s,
            time: tau,
        }),
    }
}
