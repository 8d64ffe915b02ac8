//! Helpers shared by the integration tests.
#![allow(dead_code, unused_imports)]

pub use knotpath_testkit::{close, fmt, grid};
