//! `awd`: the workbench's command line, in its own crate so the library and
//! the Python extension do not build its dependencies (clap, indicatif,
//! ctrlc, anyhow). Subcommands `trim`, `linearize`, `simulate`, `compare`,
//! `sweep`, `regress` and `reproduce`, one file each in `cli/`; their JSON
//! output is the contract other tools rely on. Paths are relative to the
//! current directory (run from the repository root). Errors go to stderr; the
//! exit codes are documented in [`cli::EXIT_CODES_HELP`] (0 ok, 1 bad input,
//! 2 usage, 3 a run failed).

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
