//! Project automation for knotpath, run as `cargo xtask <command>`.
//!
//! - `cargo xtask ci`: the steps of `.ci/run` (format check, clippy with warnings denied, the
//!   documentation with warnings denied, the facade under each of its features alone, the
//!   test suite, the figures), each timed, stopping at the first failure.
//! - `cargo xtask figures`: the documents' figures, redrawn from the library as SVG files in
//!   `target/figures/` with an index (`index.md`, `index.html`); see [`figures`].
//!
//! The steps are listed once, in [`CI_STEPS`]; a unit test checks that `.ci/run` runs the same
//! commands, so the two cannot drift apart.

/// `cargo xtask figures`.
mod figures;

use std::process::{Command, ExitCode};
use std::time::Instant;

/// One CI step: environment variables, then the arguments of `cargo`.
struct Step {
    /// Variables set for the step (name, value).
    env: &'static [(&'static str, &'static str)],
    /// The arguments of `cargo`.
    args: &'static [&'static str],
}

impl Step {
    /// A step without variables.
    const fn cargo(args: &'static [&'static str]) -> Self {
        Self { env: &[], args }
    }

    /// The step as a shell line, as `.ci/run` writes it.
    fn line(&self) -> String {
        let mut line = String::new();
        for (name, value) in self.env {
            line.push_str(&format!("{name}=\"{value}\" "));
        }
        line.push_str("cargo ");
        line.push_str(&self.args.join(" "));
        line
    }
}

/// The facade's features, each of which must build alone (a test checks the manifest and
/// [`CI_STEPS`] against this list).
#[cfg(test)]
const FACADE_FEATURES: [&str; 11] = [
    "profiles",
    "kinematics",
    "urdf",
    "cartesian",
    "splines",
    "timing",
    "tracking",
    "avoidance",
    "pipeline",
    "parallel",
    "serde",
];

/// `cargo clippy -p knotpath --no-default-features --features <feature> -- -D warnings`: the
/// facade with only that feature on, what a user who takes one crate of the workspace builds.
macro_rules! alone {
    ($feature:literal) => {
        Step::cargo(&[
            "clippy",
            "-p",
            "knotpath",
            "--no-default-features",
            "--features",
            $feature,
            "--",
            "-D",
            "warnings",
        ])
    };
}

/// The CI steps, in order.
const CI_STEPS: &[Step] = &[
    Step::cargo(&["fmt", "--all", "--check"]),
    Step::cargo(&[
        "clippy",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ]),
    Step {
        env: &[("RUSTDOCFLAGS", "-D warnings")],
        args: &["doc", "--workspace", "--no-deps", "--exclude", "xtask"],
    },
    alone!("profiles"),
    alone!("kinematics"),
    alone!("urdf"),
    alone!("cartesian"),
    alone!("splines"),
    alone!("timing"),
    alone!("tracking"),
    alone!("avoidance"),
    alone!("pipeline"),
    alone!("parallel"),
    alone!("serde"),
    Step::cargo(&["test", "--workspace"]),
    Step::cargo(&["xtask", "figures"]),
];

/// Runs the command named by the first argument.
fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("ci") => ci(),
        Some("figures") => draw_figures(),
        Some("help") | Some("--help") | None => {
            println!(
                "usage: cargo xtask <command>\n\ncommands:\n  ci       run the CI steps of .ci/run\n  \
                 figures  draw the documents' figures into target/figures/"
            );
            ExitCode::SUCCESS
        }
        Some(other) => {
            eprintln!("xtask: unknown command `{other}` (try `cargo xtask help`)");
            ExitCode::FAILURE
        }
    }
}

/// Draws every figure and its index, and says where they are and how long it took.
fn draw_figures() -> ExitCode {
    let started = Instant::now();
    match figures::run() {
        Ok(written) => {
            println!(
                "xtask figures: {} figures in {}",
                written.files.len(),
                written.dir.display()
            );
            println!("xtask figures: index {}", written.markdown.display());
            println!("xtask figures: index {}", written.html.display());
            println!(
                "xtask figures: done in {:.2} s",
                started.elapsed().as_secs_f64()
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("xtask figures: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Runs every CI step; the first that fails ends the run with its exit status.
fn ci() -> ExitCode {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let started = Instant::now();
    for step in CI_STEPS {
        let line = step.line();
        println!("xtask ci: {line}");
        let step_started = Instant::now();
        let status = Command::new(&cargo)
            .args(step.args)
            .envs(step.env.iter().copied())
            .status();
        match status {
            Ok(s) if s.success() => {
                println!(
                    "xtask ci: ok ({:.1} s)",
                    step_started.elapsed().as_secs_f64()
                );
            }
            Ok(s) => {
                eprintln!("xtask ci: `{line}` failed ({s})");
                return ExitCode::FAILURE;
            }
            Err(e) => {
                eprintln!("xtask ci: could not run `{line}`: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    println!(
        "xtask ci: all steps passed in {:.1} s",
        started.elapsed().as_secs_f64()
    );
    ExitCode::SUCCESS
}

#[cfg(test)]
mod tests {
    use super::{CI_STEPS, FACADE_FEATURES};

    #[test]
    fn ci_script_runs_the_same_steps_in_the_same_order() {
        let script = include_str!("../../.ci/run");
        let commands: Vec<String> = script
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with('#'))
            .filter(|l| l.starts_with("cargo ") || l.contains(" cargo "))
            .map(str::to_owned)
            .collect();
        let expected: Vec<String> = CI_STEPS.iter().map(super::Step::line).collect();
        assert_eq!(commands, expected, ".ci/run and xtask's CI_STEPS differ");
    }

    #[test]
    fn every_facade_feature_is_built_alone() {
        let manifest = include_str!("../../crates/knotpath/Cargo.toml");
        let features = manifest
            .split("[features]")
            .nth(1)
            .and_then(|rest| rest.split("\n[").next())
            .expect("a [features] table");
        let declared: Vec<&str> = features
            .lines()
            .filter_map(|l| l.split_once(" = "))
            .map(|(name, _)| name.trim())
            .filter(|name| *name != "default")
            .collect();
        assert_eq!(declared, FACADE_FEATURES, "the facade's features");
        for feature in FACADE_FEATURES {
            assert!(
                CI_STEPS
                    .iter()
                    .any(|s| s.args.windows(2).any(|w| w == ["--features", feature])),
                "no CI step builds the facade with only `{feature}`"
            );
        }
    }
}
