//! The bench's report: one JSON document (`--json`) and its table.

use crate::cases::KERNELS;
use crate::codegen_timing::CodegenTimes;
use crate::kernel_timing::{KernelRow, TOL};
use crate::python::PythonAnalysis;
use crate::repeat::with_spread;
use serde_json::{json, Value};

/// The sweep's figures.
pub struct SweepTimes {
    /// Conditions in the grid.
    pub conditions: usize,
    /// Conditions that trimmed.
    pub trimmed: usize,
    /// Worker threads.
    pub threads: usize,
    /// Wall time of the whole sweep, in ns.
    pub ns: f64,
}

/// A sweep's figures as JSON.
pub fn sweep_json(sweep: &SweepTimes) -> Value {
    json!({
        "conditions": sweep.conditions,
        "trimmed": sweep.trimmed,
        "threads": sweep.threads,
        "seconds": sweep.ns * 1e-9,
    })
}

/// The whole report as JSON (`scripts/bench --json` prints it as is).
pub fn to_json(
    rows: &[KernelRow],
    trim_linearize_modes_ns: f64,
    sweep: &SweepTimes,
    python: Option<&PythonAnalysis>,
    codegen: &CodegenTimes,
) -> Value {
    json!({
        "kernels": KERNELS.iter().zip(rows).map(|(kernel, row)| json!({
            "name": kernel.name,
            "ns": {
                "generated": row.generated,
                "casadi_c": row.casadi_c,
                "reference": row.reference,
                "casadi_python": row.python,
            },
            "floor_ns": {"generated": row.floor, "all_layers": row.floor_all_layers},
            // Per run, so that --repeat gives the median of the ratios.
            "generated_over_casadi_c": row.casadi_c.map(|c| row.generated / c),
            "worst_relative_difference": {
                "casadi_c": row.error_c,
                "reference": row.error_reference,
                "casadi_python": row.error_python,
            },
        })).collect::<Vec<_>>(),
        "tolerance": TOL,
        "trim_linearize_modes_ns": trim_linearize_modes_ns,
        "sweep": sweep_json(sweep),
        "casadi_python_analysis": python.map(|p| json!({
            "trim_linearize_eig_ns": p.figures["trim_linearize_eig_ns"],
            // CasADi from Python's time over flightgen's, in this run.
            "speedup": p.figures["trim_linearize_eig_ns"].as_f64().map(|ns| ns / trim_linearize_modes_ns),
            "sweep_seconds": p.figures["sweep_seconds"],
            "sweep_timed_conditions": p.figures["sweep_timed_conditions"],
            "flightgen_python": p.figures["flightgen_python"],
            "trim_difference": p.trim_difference,
            "eigenvalue_difference": p.eigenvalue_difference,
        })),
        "codegen": {
            "all_kernels_seconds": codegen.all_kernels_ns * 1e-9,
            "kernels": codegen.kernels,
            "synthetic": codegen.synthetic.iter().map(|(count, ns, stats)| json!({
                "instructions": count,
                "seconds": ns * 1e-9,
                "ns_per_instruction": ns / *count as f64,
                "emitted_ops": stats.operations,
            })).collect::<Vec<_>>(),
            "synthetic_release_compile_seconds": codegen.release_compile_seconds,
        },
    })
}

/// The report as tables for people; `spread` mirrors `report` with the
/// `[min, max]` of each figure over the runs (`repeat.rs`).
pub fn print_table(report: &Value, spread: &Value) {
    let runs = report["runs"].as_u64().unwrap_or(1);
    if runs > 1 {
        println!("median of {runs} runs of the whole bench, (min–max) over the runs");
    }
    println!("ns per call, median of interleaved rounds; floor = the kernel's transcendental calls alone");
    println!("(generated: the calls it makes; all layers: every atmosphere layer's, as CasADi's if_else evaluates them)");
    println!();
    let w = if runs > 1 { 22 } else { 10 };
    println!(
        "{:<22} {:>w$} {:>w$} {:>w$} {:>w$} {:>w$} {:>w$} {:>w$}",
        "kernel", "generated", "casadi_c", "reference", "python", "floor", "floor(all)", "gen/C"
    );
    print_kernels(report, spread, w);
    print_analysis(report, spread);
    print_codegen(report, spread);
}

/// Each kernel's timings beside its peers', then their agreement.
fn print_kernels(report: &Value, spread: &Value, w: usize) {
    let kernels = report["kernels"].as_array().unwrap();
    for (k, kernel) in kernels.iter().enumerate() {
        let s = &spread["kernels"][k];
        let cell = |path: &[&str], digits: usize| {
            let (mut v, mut r) = (kernel, s);
            for key in path {
                v = &v[*key];
                r = &r[*key];
            }
            with_spread(v, r, digits)
        };
        println!(
            "{:<22} {:>w$} {:>w$} {:>w$} {:>w$} {:>w$} {:>w$} {:>w$}",
            kernel["name"].as_str().unwrap(),
            cell(&["ns", "generated"], 1),
            cell(&["ns", "casadi_c"], 1),
            cell(&["ns", "reference"], 1),
            cell(&["ns", "casadi_python"], 0),
            cell(&["floor_ns", "generated"], 1),
            cell(&["floor_ns", "all_layers"], 1),
            cell(&["generated_over_casadi_c"], 2),
        );
    }
    println!();
    println!(
        "agreement with the generated kernel, worst |a − b|/max(1, |b|) (must be ≤ {:e}):",
        TOL
    );
    for kernel in kernels {
        let d = &kernel["worst_relative_difference"];
        let e = |v: &Value| {
            v.as_f64()
                .map_or_else(|| "n/a".to_owned(), |x| format!("{x:.1e}"))
        };
        println!(
            "  {:<22} casadi_c {:>8}  reference {:>8}  python {:>8}",
            kernel["name"].as_str().unwrap(),
            e(&d["casadi_c"]),
            e(&d["reference"]),
            e(&d["casadi_python"])
        );
    }
    println!();
}

/// Trim, linearization and modes, the sweeps, Monte Carlo and the Python figures.
fn print_analysis(report: &Value, spread: &Value) {
    let micro = |v: &Value| Value::from(v.as_f64().map(|x| x / 1e3));
    let micro_spread = |v: &Value| {
        Value::from(
            v.as_array()
                .map(|r| r.iter().map(&micro).collect::<Vec<_>>()),
        )
    };
    println!(
        "trim + linearization + modes, one condition: {} µs",
        with_spread(
            &micro(&report["trim_linearize_modes_ns"]),
            &micro_spread(&spread["trim_linearize_modes_ns"]),
            2
        )
    );
    for (key, how) in [
        ("sweep", "scalar trim + linearize + modes per condition"),
        (
            "sweep_batched",
            "batched, as `flightgen sweep`; target ≤ 0.010 s",
        ),
    ] {
        let sweep = &report[key];
        println!(
            "sweep of {} conditions ({} trimmed) on {} threads, {how}: {} s",
            sweep["conditions"],
            sweep["trimmed"],
            sweep["threads"],
            with_spread(&sweep["seconds"], &spread[key]["seconds"], 4)
        );
    }
    let mc = &report["montecarlo"];
    println!(
        "Monte Carlo: {} runs of {} on {} threads, as `flightgen montecarlo` flies them: {} s (target ≤ 1 s)",
        mc["runs"],
        mc["scenario"].as_str().unwrap_or("?"),
        mc["threads"],
        with_spread(&mc["seconds"], &spread["montecarlo"]["seconds"], 3)
    );
    if let Some(python) = report["casadi_python_analysis"].as_object() {
        let s = &spread["casadi_python_analysis"];
        println!(
            "CasADi from Python (rootfinder + Jacobian + numpy eig, warm): one condition {} µs; sweep {} s (timed {} conditions, scaled)",
            with_spread(
                &micro(&python["trim_linearize_eig_ns"]),
                &micro_spread(&s["trim_linearize_eig_ns"]),
                1
            ),
            with_spread(&python["sweep_seconds"], &s["sweep_seconds"], 2),
            python["sweep_timed_conditions"],
        );
        println!(
            "  flightgen is {}× faster for one condition (CasADi's time / flightgen's, per run)",
            with_spread(&python["speedup"], &s["speedup"], 1)
        );
        println!(
            "  agreement: trim (α, δe, δT) {:.1e}, body-axis eigenvalues {:.1e}",
            python["trim_difference"].as_f64().unwrap(),
            python["eigenvalue_difference"].as_f64().unwrap()
        );
        print_python_package(&python["flightgen_python"], &report["batch"]);
    }
    println!();
}

/// Codegen's own time, for the real kernels and the synthetic ones.
fn print_codegen(report: &Value, spread: &Value) {
    let codegen = &report["codegen"];
    let codegen_spread = &spread["codegen"];
    println!(
        "codegen, all {} kernels of ir/: {} s",
        codegen["kernels"],
        with_spread(
            &codegen["all_kernels_seconds"],
            &codegen_spread["all_kernels_seconds"],
            3
        )
    );
    for (k, entry) in codegen["synthetic"].as_array().unwrap().iter().enumerate() {
        let s = &codegen_spread["synthetic"][k];
        println!(
            "codegen, synthetic {:>7} instructions: {} s ({} ns/instruction, {} ops emitted)",
            entry["instructions"],
            with_spread(&entry["seconds"], &s["seconds"], 3),
            with_spread(&entry["ns_per_instruction"], &s["ns_per_instruction"], 0),
            entry["emitted_ops"]
        );
    }
    if codegen["synthetic_release_compile_seconds"].is_number() {
        println!(
            "release compile of the largest synthetic kernel: {} s",
            with_spread(
                &codegen["synthetic_release_compile_seconds"],
                &codegen_spread["synthetic_release_compile_seconds"],
                1
            )
        );
    }
}

/// The flightgen Python package's figures beside CasADi from Python (the
/// same process) and the Rust batched kernel (this run).
fn print_python_package(package: &Value, batch: &Value) {
    let Some(package) = package.as_object() else {
        println!(
            "flightgen from Python: not in .venv (scripts/bench builds it; see docs/python.md)"
        );
        return;
    };
    println!(
        "flightgen from Python (python/, release): trim + linearize + modes {:.2} µs, {:.1}× faster than CasADi from Python (target ≥ 30×)",
        package["trim_linearize_modes_ns"].as_f64().unwrap_or(f64::NAN) / 1e3,
        package["speedup_over_casadi_python"].as_f64().unwrap_or(f64::NAN),
    );
    let rust = batch
        .as_array()
        .and_then(|rows| rows.iter().find(|row| row["name"] == "aircraft_xdot"))
        .and_then(|row| row["ns_per_point"]["batched"].as_f64());
    let python = package["xdot_batch_ns_per_point"]
        .as_f64()
        .unwrap_or(f64::NAN);
    println!(
        "  aircraft_xdot on {} points from numpy: {python:.1} ns per point; Rust's batched f64 {} ns: {:.2}× (target ≤ 2×)",
        package["xdot_batch_points"],
        rust.map_or("?".to_owned(), |ns| format!("{ns:.1}")),
        rust.map_or(f64::NAN, |ns| python / ns),
    );
}
