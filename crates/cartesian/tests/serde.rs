//! The serde forms of the plain data (with the `serde` feature): round trips through JSON,
//! the spellings, the defaults of a partial settings table, and unknown fields refused.
#![cfg(feature = "serde")]

use knotpath_cartesian::thesis::{THESIS_SEGMENTATION, THESIS_TOLERANCES, thesis_settings};
use knotpath_cartesian::{
    KnotCheck, KnotSearch, Segmentation, SegmentationTolerances, Settings, Tolerances,
};
use knotpath_testkit::round_trip;

#[test]
fn plain_data_round_trips() {
    assert_eq!(round_trip(&THESIS_TOLERANCES), THESIS_TOLERANCES);
    assert_eq!(round_trip(&THESIS_SEGMENTATION), THESIS_SEGMENTATION);
    assert_eq!(round_trip(&thesis_settings()), thesis_settings());
    assert_eq!(round_trip(&Settings::default()), Settings::default());
    let odd = Settings {
        segmentation: Segmentation {
            curvature: None,
            polygon_area: Some(0.05),
            angle: Some(0.003),
        },
        search: KnotSearch::Scaled,
        check: KnotCheck::Midpoint,
        divisor: 3,
        max_knots: 1234,
        ..Settings::default()
    };
    assert_eq!(round_trip(&odd), odd);
    let awkward = Tolerances::new(0.1 + 0.2, 1.0 / 3.0);
    assert_eq!(round_trip(&awkward), awkward);
}

#[test]
fn spellings_match_the_job_file() {
    assert_eq!(
        serde_json::to_string(&KnotCheck::Midpoint).expect("ok"),
        "\"midpoint\""
    );
    assert_eq!(
        serde_json::to_string(&KnotSearch::Bisection).expect("ok"),
        "\"bisection\""
    );
    let tolerances: Tolerances =
        serde_json::from_str(r#"{"position": 1e-5, "orientation": 1e-3}"#).expect("valid");
    assert_eq!(tolerances, THESIS_TOLERANCES);
    let segmentation: SegmentationTolerances =
        serde_json::from_str(r#"{"curvature": 50, "polygon_area": 0.01, "angle": 0.01}"#)
            .expect("valid");
    assert_eq!(segmentation, THESIS_SEGMENTATION);
}

#[test]
fn a_partial_settings_table_takes_the_defaults() {
    let settings: Settings =
        serde_json::from_str(r#"{"check": "midpoint", "segmentation": {"curvature": 50}}"#)
            .expect("valid");
    assert_eq!(
        settings,
        Settings {
            check: KnotCheck::Midpoint,
            segmentation: Segmentation {
                curvature: Some(50.0),
                ..Segmentation::DERIVED
            },
            ..Settings::default()
        }
    );
    let empty: Settings = serde_json::from_str("{}").expect("valid");
    assert_eq!(empty, Settings::default());
}

#[test]
fn unknown_fields_are_refused() {
    for text in [
        r#"{"position": 1e-5, "orientation": 1e-3, "curvature": 50}"#,
        r#"{"position": 1e-5}"#,
    ] {
        assert!(serde_json::from_str::<Tolerances>(text).is_err(), "{text}");
    }
    assert!(serde_json::from_str::<Settings>(r#"{"divisr": 2}"#).is_err());
    assert!(serde_json::from_str::<Segmentation>(r#"{"area": 0.1}"#).is_err());
    assert!(serde_json::from_str::<KnotCheck>(r#""Dense""#).is_err());
}
