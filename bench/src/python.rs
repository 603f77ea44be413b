//! CasADi from Python on the same samples (`bench/python/casadi_bench.py`):
//! its kernel timings and outputs, and its trim and eigenvalues, which must
//! agree with flightgen's before its figures are reported.

use crate::analysis::Outcome;
use crate::cases::{Kernel, KERNELS};
use crate::kernel_timing::{agree, worst_error, KernelRow, Samples};
use crate::CONDITION;
use flightgen::trim::TrimRequest;
use serde_json::{json, Value};
use std::path::Path;
use std::process::Command;

/// Python's analysis figures and how far its answers are from flightgen's.
pub struct PythonAnalysis {
    /// `analysis` of Python's result file: timings of its trim and sweep.
    pub figures: Value,
    /// Worst relative difference of the trim unknowns (α, δe, δT).
    pub trim_difference: f64,
    /// Worst relative difference of the body-axis eigenvalues.
    pub eigenvalue_difference: f64,
}

/// Fills each row's Python timing after checking Python's outputs against
/// the generated ones, and checks Python's trim and eigenvalues against
/// flightgen's `outcome`.
pub fn compare(
    result: &Value,
    rows: &mut [KernelRow],
    generated_outputs: &[Vec<Vec<f64>>],
    outcome: &Outcome,
) -> PythonAnalysis {
    for ((kernel, row), generated) in KERNELS.iter().zip(rows).zip(generated_outputs) {
        compare_kernel(result, kernel, row, generated);
    }
    let analysis = &result["analysis"];
    let trim: Vec<f64> = serde_json::from_value(analysis["trim"].clone()).unwrap();
    let mine = [outcome.alpha, outcome.elevator, outcome.throttle];
    let trim_difference = worst_error(&trim, &mine);
    assert!(
        trim_difference < 1e-8,
        "trim differs from CasADi's rootfinder: {mine:?} vs {trim:?}"
    );
    let eig: Vec<(f64, f64)> =
        serde_json::from_value::<Vec<[f64; 2]>>(analysis["eigenvalues"].clone())
            .unwrap()
            .into_iter()
            .map(|[re, im]| (re, im))
            .collect();
    let eigenvalue_difference = eig
        .iter()
        .zip(&outcome.eigenvalues)
        .map(|(a, b)| ((a.0 - b.0).abs() + (a.1 - b.1).abs()) / (b.0.hypot(b.1)).max(1e-3))
        .fold(0.0, f64::max);
    assert!(
        eigenvalue_difference < 1e-6,
        "eigenvalues differ from numpy's: {eig:?} vs {:?}",
        outcome.eigenvalues
    );
    PythonAnalysis {
        figures: analysis.clone(),
        trim_difference,
        eigenvalue_difference,
    }
}

fn compare_kernel(result: &Value, kernel: &Kernel, row: &mut KernelRow, generated: &[Vec<f64>]) {
    let entry = result["kernels"]
        .as_array()
        .unwrap()
        .iter()
        .find(|k| k["name"] == kernel.name)
        .unwrap();
    row.python = entry["ns"].as_f64();
    let outputs: Vec<Vec<f64>> = serde_json::from_value(entry["outputs"].clone()).unwrap();
    row.error_python = Some(agree("CasADi from Python", kernel, generated, &outputs));
}

pub fn run_python(
    python: &Path,
    root: &Path,
    quick: bool,
    samples: &Samples,
    params: &[f64; 44],
    grid: &[TrimRequest],
) -> Value {
    let dir = root.join("target/bench");
    std::fs::create_dir_all(&dir).unwrap();
    let kernels: Vec<Value> = KERNELS
        .iter()
        .map(|kernel| {
            let samples = samples.of(kernel.family);
            json!({"name": kernel.name, "samples": samples.iter().map(|s| json!([s.x, s.u, s.p])).collect::<Vec<_>>()})
        })
        .collect();
    let spec = json!({
        "quick": quick,
        "kernels": kernels,
        "params": params.to_vec(),
        "trim": [CONDITION.speed, CONDITION.altitude, CONDITION.gamma],
        "sweep": grid.iter().map(|r| [r.speed, r.altitude]).collect::<Vec<_>>(),
    });
    let (input, output) = (
        dir.join("python-inputs.json"),
        dir.join("python-results.json"),
    );
    std::fs::write(&input, spec.to_string()).unwrap();
    eprintln!("  CasADi from Python ({})", python.display());
    let status = Command::new(python)
        .arg(root.join("bench/python/casadi_bench.py"))
        .arg("time")
        .arg(&input)
        .arg(&output)
        .status()
        .expect("Python runs");
    assert!(status.success(), "bench/python/casadi_bench.py failed");
    serde_json::from_str(&std::fs::read_to_string(&output).unwrap()).unwrap()
}
