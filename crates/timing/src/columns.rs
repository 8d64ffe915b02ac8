//! [`Columns`]: the path's derivatives with respect to s at a list of path parameters, joint
//! by joint, sampled with one [`Profile::sample_states`] call per joint ([`sample`]).

use knotpath_profiles::{Profile, State, Trajectory};

use crate::error::TimingError;
use crate::path::time_at;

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

/// Samples every joint of `path` at each path parameter of `s`, one joint at a time (one
/// [`Profile::sample_states`] call each): the derivatives with respect to s,
/// (q′, q″, q‴) = (L·Q̇, L²·Q̈, L³·Q⃛), and the first (instant, joint), in instant order,
/// whose state (q = Q included) is not finite.
pub(crate) fn sample<P: Profile>(
    path: &Trajectory<P>,
    (start, span): (f64, f64),
    s: &[f64],
) -> (Columns, Option<(usize, usize)>) {
    let taus: Vec<f64> = s.iter().map(|&s| time_at(start, span, s)).collect();
    let mut column = vec![State::default(); s.len()];
    let (l1, l2) = (span, span * span);
    let l3 = l2 * span;
    let size = s.len() * path.len();
    let mut columns = Columns {
        len: s.len(),
        d1: Vec::with_capacity(size),
        d2: Vec::with_capacity(size),
        d3: Vec::with_capacity(size),
    };
    let mut non_finite: Option<(usize, usize)> = None;
    for (joint, profile) in path.iter().enumerate() {
        profile.sample_states(&taus, &mut column);
        columns.d1.extend(column.iter().map(|q| q.velocity * l1));
        columns
            .d2
            .extend(column.iter().map(|q| q.acceleration * l2));
        columns.d3.extend(column.iter().map(|q| q.jerk * l3));
        // 0·x is ±0 for a finite x and NaN otherwise: sums of them, lane by lane, say whether
        // every value is finite.
        let [d1, d2, d3] = columns.joint(joint);
        let mut finite = [0.0_f64; 4];
        for (((q, &v), &a), &j) in column.iter().zip(d1).zip(d2).zip(d3) {
            for (lane, x) in finite.iter_mut().zip([q.position, v, a, j]) {
                *lane += 0.0 * x;
            }
        }
        if finite != [0.0; 4] {
            let state = |k: usize| State {
                position: column[k].position,
                ..columns.state(joint, k)
            };
            let first = (0..s.len()).find(|&k| finite_at(&[state(k)], 0.0, 0.0).is_err());
            if let Some(k) = first.filter(|&k| non_finite.is_none_or(|(at, _)| k < at)) {
                non_finite = Some((k, joint));
            }
        }
    }
    (columns, non_finite)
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
