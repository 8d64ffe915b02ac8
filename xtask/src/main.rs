//! Project automation for knotpath, run as `cargo xtask <command>`.
//!
//! - `cargo xtask ci`: the steps of `.ci/run` (format check, clippy with warnings denied, the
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

/// The CI steps, in order, as argument lists for `cargo`.
const CI_STEPS: &[&[&str]] = &[
    &["fmt", "--all", "--check"],
    &[
        "clippy",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ],
    &["test", "--workspace"],
    &["xtask", "figures"],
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
        let line = format!("cargo {}", step.join(" "));
        println!("xtask ci: {line}");
        let step_started = Instant::now();
        let status = Command::new(&cargo).args(*step).status();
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
    use super::CI_STEPS;

    #[test]
    fn ci_script_runs_the_same_steps_in_the_same_order() {
        let script = include_str!("../../.ci/run");
        let commands: Vec<String> = script
            .lines()
            .map(str::trim)
            .filter(|l| l.starts_with("cargo "))
            .map(str::to_owned)
            .collect();
        let expected: Vec<String> = CI_STEPS
            .iter()
            .map(|s| format!("cargo {}", s.join(" ")))
            .collect();
        assert_eq!(commands, expected, ".ci/run and xtask's CI_STEPS differ");
    }
}
