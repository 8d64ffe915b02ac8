//! The serde forms of the plain data (with the `serde` feature): round trips through JSON,
//! the job file's spellings of the modes, the defaults of a partial settings table, unknown
//! fields refused.
#![cfg(feature = "serde")]

use knotpath_avoidance::{Mode, ModeChoice, Settings, Sphere, paper};
use knotpath_testkit::round_trip;
use nalgebra::Point3;

#[test]
fn plain_data_round_trips() {
    assert_eq!(round_trip(&Settings::default()), Settings::default());
    let odd = Settings {
        mode: ModeChoice::Only(Mode::Over),
        duration: 2.5,
        samples: 17,
        margin: Some(0.1 / 3.0),
        verify_samples: 3001,
        max_refinements: 2,
    };
    assert_eq!(round_trip(&odd), odd);
    let sphere = *paper::obstacle().expect("valid").sphere();
    assert_eq!(round_trip(&sphere), sphere);
    for choice in [
        ModeChoice::Auto,
        ModeChoice::Only(Mode::Around),
        ModeChoice::Only(Mode::Over),
    ] {
        assert_eq!(round_trip(&choice), choice);
    }
}

#[test]
fn the_modes_are_spelled_as_in_the_job_file() {
    for (choice, word) in [
        (ModeChoice::Auto, "\"auto\""),
        (ModeChoice::Only(Mode::Around), "\"around\""),
        (ModeChoice::Only(Mode::Over), "\"over\""),
    ] {
        assert_eq!(serde_json::to_string(&choice).expect("ok"), word);
        assert_eq!(
            serde_json::from_str::<ModeChoice>(word).expect("ok"),
            choice
        );
    }
    assert_eq!(
        serde_json::to_string(&Mode::Around).expect("ok"),
        "\"around\""
    );
    assert!(serde_json::from_str::<ModeChoice>("\"Auto\"").is_err());
    assert!(serde_json::from_str::<ModeChoice>("{\"only\": \"over\"}").is_err());
}

#[test]
fn a_partial_table_takes_the_defaults_and_unknown_fields_are_refused() {
    let settings: Settings =
        serde_json::from_str(r#"{"mode": "over", "margin": 0.2}"#).expect("valid");
    assert_eq!(
        settings,
        Settings {
            mode: ModeChoice::Only(Mode::Over),
            margin: Some(0.2),
            ..Settings::default()
        }
    );
    assert!(serde_json::from_str::<Settings>(r#"{"modes": "over"}"#).is_err());
    let sphere: Sphere =
        serde_json::from_str(r#"{"centre": [4, 0, 0], "radius": 2}"#).expect("valid");
    assert_eq!(
        sphere,
        Sphere {
            centre: Point3::new(4.0, 0.0, 0.0),
            radius: 2.0,
        }
    );
    assert!(
        serde_json::from_str::<Sphere>(r#"{"centre": [4, 0, 0], "radius": 2, "edge": 1}"#).is_err()
    );
}
