//! `flightgen-codegen`: regenerates (or checks) the kernel modules of every
//! IR file in a directory.
//!
//! Everything is generated in memory first; only if every IR file is valid
//! is anything written, and then only the files whose contents changed.
//!
//! Exit codes: 0 success; 1 `--check` found differences, or a file operation
//! failed; 2 invalid input (an IR error, a bad option).

use std::path::{Component, Path, PathBuf};
use std::process::ExitCode;

use clap::Parser;
use flightgen_codegen::{sync, CodegenError, ErrorKind, GeneratedKernel, Options};

/// Generate Rust kernels from flightgen IR files.
#[derive(Parser, Debug)]
#[command(version, about)]
struct Cli {
    /// Directory of IR files (`*.json`).
    #[arg(long, value_name = "DIR")]
    ir_dir: PathBuf,
    /// Directory of the generated modules (one `.rs` per kernel, plus `mod.rs`).
    #[arg(long, value_name = "DIR")]
    out_dir: PathBuf,
    /// Write nothing; exit 1 if any generated file is missing, stale or extra.
    #[arg(long)]
    check: bool,
    /// Path of the crate defining `Real`, as seen from the generated modules.
    #[arg(long, value_name = "PATH", default_value = "crate")]
    runtime_path: String,
    /// The command the generated headers tell people to run.
    #[arg(long, value_name = "COMMAND", default_value = "scripts/regen")]
    regen_command: String,
    /// Print a table of kernels with their instruction and operation counts.
    #[arg(long)]
    summary: bool,
    /// Compute exactly the bits CasADi does: skip the rewrites that may move
    /// the last bit (division by a shared reciprocal, sin/cos of atan2 as
    /// ratios), which are on by default because they make the kernels faster.
    #[arg(long)]
    exact: bool,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(&cli) {
        Ok(code) => code,
        Err(error) => {
            eprintln!("flightgen-codegen: {error}");
            match error.kind() {
                ErrorKind::InvalidInput => ExitCode::from(2),
                _ => ExitCode::from(1),
            }
        }
    }
}

fn run(cli: &Cli) -> Result<ExitCode, CodegenError> {
    let options = Options {
        runtime_path: cli.runtime_path.clone(),
        ir_display_dir: display_dir(&cli.ir_dir),
        regen_command: cli.regen_command.clone(),
        exact: cli.exact,
    };
    let kernels = flightgen_codegen::generate_kernels(&cli.ir_dir, &options)?;
    let files = flightgen_codegen::generated_files(&kernels, &options)?;
    let changes = sync::plan(&cli.out_dir, &files)?;

    if cli.summary {
        print_summary(&kernels);
    }
    let out_dir = cli.out_dir.display();
    if cli.check {
        if changes.is_empty() {
            eprintln!("{out_dir}: {} generated files are up to date", files.len());
            return Ok(ExitCode::SUCCESS);
        }
        for change in &changes {
            eprintln!(
                "{}: {}",
                cli.out_dir.join(change.file_name()).display(),
                change.problem()
            );
        }
        eprintln!(
            "Generated code is out of date: run `{}`.",
            options.regen_command
        );
        return Ok(ExitCode::from(1));
    }
    sync::apply(&cli.out_dir, &changes)?;
    if changes.is_empty() {
        eprintln!("{out_dir}: {} generated files, all up to date", files.len());
    } else {
        for change in &changes {
            let action = match change {
                sync::Change::Create(_) => "created",
                sync::Change::Update(_) => "updated",
                sync::Change::Remove(_) => "removed",
            };
            eprintln!(
                "{action} {}",
                cli.out_dir.join(change.file_name()).display()
            );
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// The IR directory as headers show it: `./ir/` and `ir` are both `ir`, so
/// the generated files do not depend on how the directory was spelled.
fn display_dir(path: &Path) -> String {
    let parts: Vec<String> = path
        .components()
        .filter(|component| !matches!(component, Component::CurDir))
        .map(|component| component.as_os_str().to_string_lossy().into_owned())
        .collect();
    match parts.as_slice() {
        [] => ".".to_owned(),
        [root, rest @ ..] if root == "/" => format!("/{}", rest.join("/")),
        _ => parts.join("/"),
    }
}

/// `kernel | IR instructions | emitted ops | sin_cos pairs`, one row each.
fn print_summary(kernels: &[GeneratedKernel]) {
    let width = kernels
        .iter()
        .map(|kernel| kernel.module_name.len())
        .chain(["kernel".len()])
        .max()
        .unwrap_or(6);
    println!(
        "{:<width$}  {:>15}  {:>11}  {:>13}",
        "kernel", "IR instructions", "emitted ops", "sin_cos pairs"
    );
    for kernel in kernels {
        let stats = &kernel.stats;
        println!(
            "{:<width$}  {:>15}  {:>11}  {:>13}",
            kernel.module_name, stats.ir_instructions, stats.operations, stats.sin_cos_pairs
        );
    }
}
