//! Runs the thesis case many times, for profiling: `perf record` on
//! `cargo run --release -p knotpath-cartesian --example profile_thesis`.

use knotpath_cartesian::{
    Settings, THESIS_CONFIGURATION, THESIS_TOLERANCES, ThesisCycloid, approximate, thesis_arm,
};

fn main() -> Result<(), knotpath_cartesian::CartesianError> {
    let arm = thesis_arm();
    let path = ThesisCycloid::thesis();
    let mut knots = 0;
    for _ in 0..20_000 {
        let plan = approximate(
            &arm,
            THESIS_CONFIGURATION,
            &path,
            &THESIS_TOLERANCES,
            &Settings::default(),
        )?;
        knots += plan.knots.len();
    }
    println!("{knots}");
    Ok(())
}
