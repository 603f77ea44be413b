//! `flightgen`: trim, linearize and find the modes of an aircraft file.
//!
//! Human-readable tables by default, `--json` for machines. Errors go to
//! stderr; the exit code is 2 for bad input (usage, unreadable or invalid
//! files) and 1 when the analysis fails (no trim exists, modes cannot be
//! labelled).

mod analysis;
mod report;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand, ValueEnum};

#[derive(Parser)]
#[command(
    name = "flightgen",
    version,
    about = "Trim, linearize and find the modes of an aircraft"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Trim for steady wings-level flight: α, θ, δe and δT.
    Trim(ConditionArgs),
    /// Linearize at trim: A and B with state and input names.
    Linearize {
        #[command(flatten)]
        condition: ConditionArgs,
        /// Axes of the velocity, rate and attitude states.
        #[arg(long, value_enum, default_value_t = AxesArg::Body)]
        axes: AxesArg,
    },
    /// The five flight modes: short period, phugoid, roll, spiral, dutch roll.
    Modes(ConditionArgs),
}

/// The aircraft and the flight condition; each option overrides the file's
/// default condition.
#[derive(Args)]
struct ConditionArgs {
    /// Aircraft file (TOML): coefficient form, or a derivative table for `modes`.
    aircraft: PathBuf,
    /// True airspeed, m/s.
    #[arg(long, value_name = "M_S")]
    speed: Option<f64>,
    /// Altitude, m.
    #[arg(long, value_name = "M")]
    altitude: Option<f64>,
    /// Flight-path angle, degrees (climb positive).
    #[arg(long, value_name = "DEG")]
    gamma: Option<f64>,
    /// Print JSON instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(Clone, Copy, ValueEnum)]
enum AxesArg {
    Body,
    Stability,
}

/// A failure, with the exit code it maps to.
pub enum Failure {
    /// Bad input: exit code 2.
    Input(String),
    /// The analysis found no answer: exit code 1.
    Analysis(String),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Trim(args) => report::trim(args),
        Command::Linearize { condition, axes } => report::linearize(condition, *axes),
        Command::Modes(args) => report::modes(args),
    };
    match result {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(Failure::Input(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
        Err(Failure::Analysis(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(1)
        }
    }
}
