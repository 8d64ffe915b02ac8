//! The serde forms (with the `serde` feature): the options round-trip, take their defaults
//! and refuse unknown fields; the bounds read as tagged tables.
#![cfg(feature = "serde")]

use knotpath_testkit::round_trip;
use knotpath_timing::{Bound, Discretization, TimingOptions};

#[test]
fn options_round_trip_and_default() {
    let options = TimingOptions {
        grid_points: 250,
        start_rate: 0.5,
        discretization: Discretization::Collocation,
        jerk_limits: Some(vec![1.0, 2.0]),
        ..TimingOptions::default()
    };
    assert_eq!(round_trip(&options), options);
    let read: TimingOptions =
        serde_json::from_str(r#"{ "grid_points": 100, "discretization": "collocation" }"#).unwrap();
    assert_eq!(
        read,
        TimingOptions {
            grid_points: 100,
            discretization: Discretization::Collocation,
            ..TimingOptions::default()
        }
    );
    assert!(serde_json::from_str::<TimingOptions>(r#"{ "grid": 100 }"#).is_err());
}

#[test]
fn bounds_are_tagged() {
    let bound = Bound::Acceleration { joint: 3 };
    assert_eq!(round_trip(&bound), bound);
    assert_eq!(
        serde_json::to_string(&bound).unwrap(),
        r#"{"kind":"acceleration","joint":3}"#
    );
}
