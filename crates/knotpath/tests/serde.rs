//! The serde forms of the pipeline's plain data (with the `serde` feature), in the job
//! file's spellings, and the member crates' forms forwarded by the facade's feature.

use knotpath::cartesian::Settings;
use knotpath::cartesian::thesis::{THESIS_TOLERANCES, thesis_settings};
use knotpath::pipeline::{EndStates, OutputChecks, SplineChoice};
use knotpath::splines::EndState;
use knotpath_testkit::round_trip;

#[test]
fn the_pipeline_choices_are_spelled_as_in_the_job_file() {
    for (choice, word) in [
        (SplineChoice::Procedure1, "\"procedure1\""),
        (SplineChoice::Procedure2, "\"procedure2\""),
        (SplineChoice::Reference, "\"reference\""),
    ] {
        assert_eq!(serde_json::to_string(&choice).expect("ok"), word);
        assert_eq!(round_trip(&choice), choice);
    }
    for (ends, word) in [(EndStates::Path, "\"path\""), (EndStates::Rest, "\"rest\"")] {
        assert_eq!(serde_json::to_string(&ends).expect("ok"), word);
        assert_eq!(round_trip(&ends), ends);
    }
    for (checks, word) in [
        (OutputChecks::Enforce, "\"enforce\""),
        (OutputChecks::Report, "\"report\""),
    ] {
        assert_eq!(serde_json::to_string(&checks).expect("ok"), word);
        assert_eq!(round_trip(&checks), checks);
    }
    assert!(serde_json::from_str::<SplineChoice>("\"procedure-1\"").is_err());
}

#[test]
fn given_end_states_round_trip_per_joint() {
    let given = EndStates::Given(vec![
        (EndState::REST, EndState::new(0.1, -0.2)),
        (EndState::new(1.0 / 3.0, 2.5), EndState::REST),
    ]);
    assert_eq!(round_trip(&given), given);
    let text = r#"{"given": [{"start": {"velocity": 0, "acceleration": 0},
                              "end": {"velocity": 0.1, "acceleration": -0.2}}]}"#;
    assert_eq!(
        serde_json::from_str::<EndStates>(text).expect("valid"),
        EndStates::Given(vec![(EndState::REST, EndState::new(0.1, -0.2))])
    );
    let unknown = r#"{"given": [{"start": {"velocity": 0, "acceleration": 0, "jerk": 1},
                                 "end": {"velocity": 0, "acceleration": 0}}]}"#;
    assert!(serde_json::from_str::<EndStates>(unknown).is_err());
}

#[test]
fn the_member_crates_forms_are_forwarded() {
    assert_eq!(round_trip(&THESIS_TOLERANCES), THESIS_TOLERANCES);
    assert_eq!(round_trip(&thesis_settings()), thesis_settings());
    assert_eq!(round_trip(&Settings::default()), Settings::default());
    #[cfg(feature = "tracking")]
    {
        let motors = knotpath::tracking::table_iv::thesis_motors();
        assert_eq!(round_trip(&motors), motors);
    }
    #[cfg(feature = "avoidance")]
    {
        let settings = knotpath::avoidance::Settings::default();
        assert_eq!(round_trip(&settings), settings);
    }
}
