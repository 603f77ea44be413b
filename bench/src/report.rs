//! The bench's report: one JSON document (`--json`) and its table.

use crate::cases::KERNELS;
use crate::codegen_timing::CodegenTimes;
use crate::kernel_timing::{KernelRow, TOL};
use crate::python::PythonAnalysis;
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
            "worst_relative_difference": {
                "casadi_c": row.error_c,
                "reference": row.error_reference,
                "casadi_python": row.error_python,
            },
        })).collect::<Vec<_>>(),
        "tolerance": TOL,
        "trim_linearize_modes_ns": trim_linearize_modes_ns,
        "sweep": {
            "conditions": sweep.conditions,
            "trimmed": sweep.trimmed,
            "threads": sweep.threads,
            "seconds": sweep.ns * 1e-9,
        },
        "casadi_python_analysis": python.map(|p| json!({
            "trim_linearize_eig_ns": p.figures["trim_linearize_eig_ns"],
            "sweep_seconds": p.figures["sweep_seconds"],
            "sweep_timed_conditions": p.figures["sweep_timed_conditions"],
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

/// The report as tables for people.
pub fn print_table(report: &Value) {
    let f = |v: &Value| {
        v.as_f64()
            .map_or_else(|| "n/a".to_owned(), |x| format!("{x:.1}"))
    };
    println!("ns per call, median of interleaved rounds; floor = the kernel's transcendental calls alone");
    println!("(generated: the calls it makes; all layers: every atmosphere layer's, as CasADi's if_else evaluates them)");
    println!();
    println!(
        "{:<22} {:>10} {:>10} {:>10} {:>10} {:>10} {:>12} {:>9}",
        "kernel", "generated", "casadi_c", "reference", "python", "floor", "floor(all)", "gen/C"
    );
    for kernel in report["kernels"].as_array().unwrap() {
        let ns = &kernel["ns"];
        let ratio = match (ns["generated"].as_f64(), ns["casadi_c"].as_f64()) {
            (Some(g), Some(c)) => format!("{:.2}", g / c),
            _ => "n/a".to_owned(),
        };
        println!(
            "{:<22} {:>10} {:>10} {:>10} {:>10} {:>10} {:>12} {:>9}",
            kernel["name"].as_str().unwrap(),
            f(&ns["generated"]),
            f(&ns["casadi_c"]),
            f(&ns["reference"]),
            f(&ns["casadi_python"]),
            f(&kernel["floor_ns"]["generated"]),
            f(&kernel["floor_ns"]["all_layers"]),
            ratio,
        );
    }
    println!();
    println!(
        "agreement with the generated kernel, worst |a − b|/max(1, |b|) (must be ≤ {:e}):",
        TOL
    );
    for kernel in report["kernels"].as_array().unwrap() {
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
    let sweep = &report["sweep"];
    println!(
        "trim + linearization + modes, one condition: {:.2} µs",
        report["trim_linearize_modes_ns"].as_f64().unwrap() / 1e3
    );
    println!(
        "sweep of {} conditions ({} trimmed) on {} threads: {:.4} s",
        sweep["conditions"],
        sweep["trimmed"],
        sweep["threads"],
        sweep["seconds"].as_f64().unwrap()
    );
    if let Some(python) = report["casadi_python_analysis"].as_object() {
        println!(
            "CasADi from Python (rootfinder + Jacobian + numpy eig, warm): one condition {:.1} µs; sweep {:.2} s (timed {} conditions, scaled)",
            python["trim_linearize_eig_ns"].as_f64().unwrap() / 1e3,
            python["sweep_seconds"].as_f64().unwrap(),
            python["sweep_timed_conditions"],
        );
        println!(
            "  agreement: trim (α, δe, δT) {:.1e}, body-axis eigenvalues {:.1e}",
            python["trim_difference"].as_f64().unwrap(),
            python["eigenvalue_difference"].as_f64().unwrap()
        );
    }
    println!();
    let codegen = &report["codegen"];
    println!(
        "codegen, all {} kernels of ir/: {:.3} s",
        codegen["kernels"],
        codegen["all_kernels_seconds"].as_f64().unwrap()
    );
    for entry in codegen["synthetic"].as_array().unwrap() {
        println!(
            "codegen, synthetic {:>7} instructions: {:.3} s ({:.0} ns/instruction, {} ops emitted)",
            entry["instructions"],
            entry["seconds"].as_f64().unwrap(),
            entry["ns_per_instruction"].as_f64().unwrap(),
            entry["emitted_ops"]
        );
    }
    if let Some(seconds) = codegen["synthetic_release_compile_seconds"].as_f64() {
        println!("release compile of the largest synthetic kernel: {seconds:.1} s");
    }
}
