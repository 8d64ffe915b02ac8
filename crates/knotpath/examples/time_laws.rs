//! The time-law stage: the slides' worked time-law examples, computed from their stated
//! conditions (`knotpath::slides`), beside what the slides print.
//!
//! `cargo run -p knotpath --example time_laws`

use knotpath::profiles::{Polynomial, Profile};
use knotpath::slides::{self, DEG, ExampleError};

/// One example: its name, the stated conditions, the law computed from them, and the printed
/// answer of the slides for comparison.
struct Example {
    name: &'static str,
    conditions: &'static str,
    law: Polynomial,
    unit: (&'static str, f64),
    printed: &'static str,
}

fn main() -> Result<(), ExampleError> {
    let examples = [
        Example {
            name: "Example 348 (rest-to-rest cubic)",
            conditions: "q(0) = 10 deg, q(1) = 45 deg, q'(0) = q'(1) = 0",
            law: slides::example_348()?,
            unit: ("deg", 1.0 / DEG),
            printed: "a = [10, 0, 105, -70]",
        },
        Example {
            name: "Example 349 (to-rest cubic)",
            conditions: "θ(0) = 10 deg, θ'(0) = 12 deg/s, θ(2) = 45 deg, θ'(2) = 0",
            law: slides::example_349()?,
            unit: ("deg", 1.0 / DEG),
            printed: "a = [10, 12, 40.5, -14.5]  (WRONG: gives θ(2) = 80 deg; see docs/errata.md)",
        },
        Example {
            name: "Example 352 (rest-to-rest quintic)",
            conditions: "q(0) = 10 deg, q(1) = 45 deg, zero velocity and acceleration at both ends",
            law: slides::example_352()?,
            unit: ("deg", 1.0 / DEG),
            printed: "a = [10, 0, 0, 350, -525, 210]",
        },
        Example {
            name: "Example 363 (time law of X along the line)",
            conditions: "X(0) = 0.41122, X(10) = -2.8188e-2, rest to rest",
            law: slides::example_363_law()?,
            unit: ("m", 1.0),
            printed: "a = [0.41122, 0, -0.01149096, 0.000766064]  (WRONG: ends at +0.028188; see docs/errata.md)",
        },
        Example {
            name: "Example 364 (rotation angle about Z)",
            conditions: "α(0) = 0, α(10) = π rad, rest to rest",
            law: slides::example_364_law()?,
            unit: ("rad", 1.0),
            printed: "a = [0, 0, 3π/100, -π/500] = [0, 0, 0.0942477796, -0.0062831853]",
        },
        Example {
            name: "Example 366 (time law of X along Y = 1.5)",
            conditions: "X(0) = 1, X(1) = -1, rest to rest",
            law: slides::example_366_law()?,
            unit: ("m", 1.0),
            printed: "a = [1, 0, -6, 4]",
        },
    ];
    for e in &examples {
        let (unit, scale) = e.unit;
        let computed: Vec<String> = e
            .law
            .coefficients()
            .iter()
            .map(|a| format!("{:.10}", a * scale))
            .collect();
        println!("{}\n  stated:   {}", e.name, e.conditions);
        println!("  computed: a = [{}] ({unit})", computed.join(", "));
        println!("  printed:  {}", e.printed);
        let end = e.law.state(e.law.end_time());
        println!(
            "  at tf:    q = {:.10}, q' = {:.10} ({unit}, {unit}/s)\n",
            end.position * scale,
            end.velocity * scale
        );
    }

    let harmonic = slides::example_358()?;
    println!("Example 358 (rest-to-rest harmonic), the plot of slide 13.15");
    println!("  q(t) = 27.5 - 17.5 cos(π t) deg; computed:");
    println!("      t      q (deg)    q' (deg/s)   q'' (deg/s²)");
    for i in 0..=10 {
        let t = i as f64 / 10.0;
        let s = harmonic.state(t);
        println!(
            "  {t:5.2} {:11.6} {:12.6} {:14.6}",
            s.position / DEG,
            s.velocity / DEG,
            s.acceleration / DEG
        );
    }
    Ok(())
}
