//! The time laws a job names, mapped onto the profiles crate's rest-to-rest laws
//! ([`RestToRest`], one [`RestToRestLaw`] type for all of them); a joint's move that stops at
//! each waypoint is a [`Sequence`](knotpath::profiles::Sequence) of them.

use knotpath::profiles::{ProfileError, RestToRest, RestToRestLaw};

use crate::job::LawKind;

/// The rest-to-rest kind a job's law names, `blend` the trapezoidal law's blend as a fraction
/// of the duration; `None` for [`LawKind::ViaCubic`] and [`LawKind::Spline`], which join all
/// the waypoints at once and are not rest-to-rest laws.
#[must_use]
pub fn rest_to_rest_kind(kind: LawKind, blend: f64) -> Option<RestToRest> {
    Some(match kind {
        LawKind::Cubic => RestToRest::Cubic,
        LawKind::Quintic => RestToRest::Quintic,
        LawKind::Harmonic => RestToRest::Harmonic,
        LawKind::Cycloid => RestToRest::Cycloid,
        LawKind::Trapezoidal => RestToRest::Trapezoidal {
            blend_fraction: blend,
        },
        LawKind::ViaCubic | LawKind::Spline => return None,
    })
}

/// The law `kind` from (`t0`, `q0`) to (`tf`, `qf`), at rest at both ends (a quintic and
/// a cycloid also with zero accelerations). `blend` is the trapezoidal law's blend as a
/// fraction of the duration.
///
/// # Errors
/// The profile's own error for bad times or values, or for a trapezoidal blend that is not
/// in (0, 0.5]. `None` for [`LawKind::ViaCubic`] and [`LawKind::Spline`], which are not
/// rest-to-rest laws.
pub fn rest_to_rest(
    kind: LawKind,
    (t0, tf): (f64, f64),
    (q0, qf): (f64, f64),
    blend: f64,
) -> Result<Option<RestToRestLaw>, ProfileError> {
    rest_to_rest_kind(kind, blend)
        .map(|kind| RestToRestLaw::new(kind, t0, tf, q0, qf))
        .transpose()
}

#[cfg(test)]
mod tests {
    use super::*;
    use knotpath::profiles::Profile;

    #[test]
    fn every_rest_to_rest_kind_maps_and_the_waypoint_laws_do_not() {
        for (kind, want) in [
            (LawKind::Cubic, RestToRest::Cubic),
            (LawKind::Quintic, RestToRest::Quintic),
            (LawKind::Harmonic, RestToRest::Harmonic),
            (LawKind::Cycloid, RestToRest::Cycloid),
            (
                LawKind::Trapezoidal,
                RestToRest::Trapezoidal {
                    blend_fraction: 0.25,
                },
            ),
        ] {
            assert_eq!(rest_to_rest_kind(kind, 0.25), Some(want));
        }
        for kind in [LawKind::ViaCubic, LawKind::Spline] {
            assert_eq!(rest_to_rest_kind(kind, 0.0), None);
            assert_eq!(rest_to_rest(kind, (0.0, 1.0), (0.0, 1.0), 0.0), Ok(None));
        }
    }

    #[test]
    fn trapezoidal_blend_is_a_fraction_of_the_duration() {
        let law = rest_to_rest(LawKind::Trapezoidal, (0.0, 2.0), (0.0, 1.0), 0.25)
            .unwrap()
            .unwrap();
        // Blend 0.5 s of 2 s: cruise velocity 1 / (2 − 0.5).
        assert!((law.velocity(1.0) - 1.0 / 1.5).abs() < 1e-15);
    }
}
