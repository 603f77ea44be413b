//! The `flightgen` binary: the command line of [`flightgen_cli`].

fn main() -> std::process::ExitCode {
    flightgen_cli::main()
}
