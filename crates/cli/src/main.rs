//! The `knotpath` command (see the knotpath-cli crate for what it does).

fn main() -> std::process::ExitCode {
    knotpath_cli::main()
}
