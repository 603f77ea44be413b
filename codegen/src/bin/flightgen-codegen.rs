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

use clap::{CommandFactory, Parser};
use flightgen_codegen::{sync, CodegenError, ErrorKind, GeneratedKernel, Options};

/// Generate Rust kernels from flightgen IR files.
#[derive(Parser, Debug)]
#[command(version, about)]
struct Cli {
    /// Directory of IR files (`*.json`).
    #[arg(long, value_name = "DIR", required_unless_present = "list_passes")]
    ir_dir: Option<PathBuf>,
    /// Directory of the generated modules (one `.rs` per kernel, plus `mod.rs`).
    #[arg(long, value_name = "DIR", required_unless_present = "list_passes")]
    out_dir: Option<PathBuf>,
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
    #[arg(long, help = exact_help())]
    exact: bool,
    /// Print every optimization pass in order, with what it does, and exit.
    #[arg(long)]
    list_passes: bool,
}

/// The `--exact` help, naming the rewrites from the pass registry.
fn exact_help() -> String {
    let rewrites = flightgen_codegen::inexact_rewrites();
    format!(
        "Compute exactly the bits CasADi does: skip the {} rewrites that may move the last bit ({}), \
         which are on by default because they make the kernels faster; --list-passes says what each does",
        rewrites.len(),
        rewrites.join(", ")
    )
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
    if cli.list_passes {
        print!("{}", flightgen_codegen::pass_list());
        return Ok(ExitCode::SUCCESS);
    }
    let (Some(ir_dir), Some(out_dir)) = (&cli.ir_dir, &cli.out_dir) else {
        // clap's `required_unless_present` already rejects this (exit 2).
        Cli::command()
            .error(
                clap::error::ErrorKind::MissingRequiredArgument,
                "--ir-dir and --out-dir are required",
            )
            .exit()
    };
    let options = Options {
        runtime_path: cli.runtime_path.clone(),
        ir_display_dir: display_dir(ir_dir),
        regen_command: cli.regen_command.clone(),
        exact: cli.exact,
    };
    let kernels = flightgen_codegen::generate_kernels(ir_dir, &options)?;
    let files = flightgen_codegen::generated_files(&kernels, &options)?;
    let changes = sync::plan(out_dir, &files)?;

    if cli.summary {
        print_summary(&kernels);
    }
    let shown_out_dir = out_dir.display();
    if cli.check {
        if changes.is_empty() {
            eprintln!(
                "{shown_out_dir}: {} generated files are up to date",
                files.len()
            );
            return Ok(ExitCode::SUCCESS);
        }
        for change in &changes {
            eprintln!(
                "{}: {}",
                out_dir.join(change.file_name()).display(),
                change.problem()
            );
        }
        eprintln!(
            "Generated code is out of date: run `{}`.",
            options.regen_command
        );
        return Ok(ExitCode::from(1));
    }
    sync::apply(out_dir, &changes)?;
    if changes.is_empty() {
        eprintln!(
            "{shown_out_dir}: {} generated files, all up to date",
            files.len()
        );
    } else {
        for change in &changes {
            let action = match change {
                sync::Change::Create(_) => "created",
                sync::Change::Update(_) => "updated",
                sync::Change::Remove(_) => "removed",
            };
            eprintln!("{action} {}", out_dir.join(change.file_name()).display());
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
