//! `flightgen-bench`: the side-by-side benchmark behind `scripts/bench`.
//!
//! For each rigid-body and aircraft kernel (ẋ, ∂ẋ/∂x, ∂ẋ/∂u, fused) it times,
//! interleaved on the same perturbed samples: the generated Rust, CasADi's
//! own C (when build.rs compiled it: `FLIGHTGEN_BENCH_CASADI_C_DIR`), the
//! hand-written reference (ẋ only), CasADi from Python (`--python`, a
//! subprocess on the same samples), and the floor (the kernel's
//! transcendental calls alone). Every implementation must agree with the
//! generated kernel to [`kernel_timing::TOL`] before anything is timed. Then
//! one trim + linearization + modes, a sweep of 10,000 conditions, the
//! WGS-84 ẋ kernel beside CasADi's C and the NESC check cases 1–10
//! simulated end to end, and
//! codegen times (the repository's IR; synthetic IR up to 100,000
//! instructions, and the release compile of the largest). `--repeat N` runs
//! all of it N times and reports each figure as the median over the runs,
//! with its spread (`repeat.rs`).

mod analysis;
mod batch_timing;
#[cfg(casadi_c)]
mod casadi_c;
mod cases;
mod codegen_timing;
mod earth_timing;
mod harness;
mod jsbsim_timing;
mod kernel_timing;
mod machine;
mod python;
mod repeat;
mod report;
mod synthetic;
mod table_lookup;

use clap::Parser;
use flightgen::aircraft::Aircraft;
use flightgen::trim::TrimRequest;
use harness::Plan;
use std::hint::black_box;
use std::path::{Path, PathBuf};

/// Runs of the Monte Carlo ensemble.
const MONTECARLO_RUNS: u64 = 1_000;

/// Conditions in the sweep.
const SWEEP: usize = 10_000;
/// The condition of the single trim + linearization + modes.
const CONDITION: TrimRequest = TrimRequest {
    speed: 236.0,
    altitude: 12_192.0,
    gamma: 0.0,
};

/// Side-by-side benchmark of the generated kernels (docs/performance.md).
#[derive(Parser)]
#[command(name = "flightgen-bench")]
struct Args {
    /// Print the report as JSON instead of tables.
    #[arg(long)]
    json: bool,
    /// Short rounds: a smoke run whose figures are noisy.
    #[arg(long)]
    quick: bool,
    /// Python with CasADi, to time CasADi from Python on the same samples.
    #[arg(long, value_name = "PATH")]
    python: Option<PathBuf>,
    /// Skip the release compile of the largest synthetic kernel.
    #[arg(long)]
    no_compile: bool,
    /// Run the whole bench this many times; each figure is the median over
    /// the runs, with its spread (min–max).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..))]
    repeat: u32,
}

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("bench/ has a parent")
        .to_path_buf()
}

fn main() {
    let args = Args::parse();
    let runs: Vec<serde_json::Value> = (1..=args.repeat)
        .map(|run| {
            if args.repeat > 1 {
                eprintln!("==> run {run} of {}", args.repeat);
            }
            run_once(&args)
        })
        .collect();
    let (mut report, spread) = repeat::combine(&runs);
    report["runs"] = runs.len().into();
    report["spread"] = spread;
    report["machine"] = machine::describe();
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report).unwrap());
    } else {
        let spread = &report["spread"];
        machine::print(&report["machine"]);
        machine::print_load(&report["load_average"], &spread["load_average"]);
        report::print_table(&report, spread);
        earth_timing::print(&report["round_earth"], &spread["round_earth"]);
        table_lookup::print(&report["table_lookup"], &spread["table_lookup"]);
        batch_timing::print(&report["batch"], &spread["batch"]);
        jsbsim_timing::print(&report["jsbsim"], &spread["jsbsim"]);
    }
}

/// One run of the whole bench: its report.
fn run_once(args: &Args) -> serde_json::Value {
    let plan = Plan::new(args.quick);
    let root = repo_root();
    let aircraft =
        Aircraft::load(root.join("core/aircraft/b747.toml")).expect("the shipped 747 loads");
    let params = aircraft.params();
    let mut rng = fastrand::Rng::with_seed(20_240_605);
    let samples = kernel_timing::Samples::draw(&params, &mut rng);
    let (mut rows, generated_outputs) = kernel_timing::time_all(plan, &samples);

    // One condition, then the sweep.
    let (one_ns, ok) = harness::once(if args.quick { 201 } else { 2001 }, || {
        analysis::trim_linearize_modes(&aircraft, black_box(&CONDITION))
    });
    assert!(ok, "the 747 trims at the benchmark condition");
    let outcome = analysis::analyse(&aircraft, &CONDITION).expect("trims");
    let grid = analysis::sweep_grid(SWEEP);
    let (sweep_ns, trimmed) = harness::once(if args.quick { 3 } else { 7 }, || {
        analysis::sweep(&aircraft, &grid)
    });
    let sweep = report::SweepTimes {
        conditions: SWEEP,
        trimmed,
        threads: rayon::current_num_threads(),
        ns: sweep_ns,
    };
    let (batched_ns, batched_trimmed) = harness::once(if args.quick { 3 } else { 7 }, || {
        analysis::sweep_batched(&aircraft, &grid)
    });
    let sweep_batched = report::SweepTimes {
        conditions: SWEEP,
        trimmed: batched_trimmed,
        threads: rayon::current_num_threads(),
        ns: batched_ns,
    };
    eprintln!("  timed trim, linearization, modes and the sweeps");
    let mc =
        flightgen::simulate::montecarlo::MonteCarlo::load(root.join(analysis::MONTECARLO_SCENARIO))
            .expect("the shipped Monte Carlo scenario loads");
    let (montecarlo_ns, completed) = harness::once(if args.quick { 1 } else { 3 }, || {
        analysis::montecarlo(&mc, MONTECARLO_RUNS)
    });
    assert_eq!(
        completed as u64, MONTECARLO_RUNS,
        "every Monte Carlo run completes"
    );
    eprintln!("  timed {MONTECARLO_RUNS} Monte Carlo runs");

    let python = args.python.as_ref().map(|python| {
        let result = python::run_python(python, &root, args.quick, &samples, &params, &grid);
        python::compare(&result, &mut rows, &generated_outputs, &outcome)
    });
    let jsbsim = args
        .python
        .as_ref()
        .map(|python| jsbsim_timing::time(plan, &root, python, args.quick));
    let codegen = codegen_timing::time_codegen(&root, !args.no_compile);

    let round_earth = earth_timing::time_all(plan, &root, args.quick, &mut rng);
    let table = table_lookup::time(plan);
    eprintln!("  timed the table lookup");
    let batch = batch_timing::time(plan, &samples.aircraft);
    eprintln!("  timed the batched kernels");

    let mut report = report::to_json(&rows, one_ns, &sweep, python.as_ref(), &codegen);
    report["round_earth"] = round_earth;
    report["table_lookup"] = table;
    report["batch"] = batch;
    report["jsbsim"] = jsbsim.into();
    report["sweep_batched"] = report::sweep_json(&sweep_batched);
    report["montecarlo"] = serde_json::json!({
        "scenario": analysis::MONTECARLO_SCENARIO,
        "runs": MONTECARLO_RUNS,
        "threads": rayon::current_num_threads(),
        "seconds": montecarlo_ns * 1e-9,
    });
    report["load_average"] = machine::load_average().into();
    report
}
