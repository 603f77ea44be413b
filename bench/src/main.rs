//! `flightgen-bench`: the side-by-side benchmark behind `scripts/bench`.
//!
//! ```text
//! flightgen-bench [--json] [--quick] [--python PATH] [--no-compile]
//! ```
//!
//! For each rigid-body and aircraft kernel (ẋ, ∂ẋ/∂x, ∂ẋ/∂u, fused) it times,
//! interleaved on the same perturbed samples: the generated Rust, CasADi's
//! own C (when build.rs compiled it: `FLIGHTGEN_BENCH_CASADI_C_DIR`), the
//! hand-written reference (ẋ only), CasADi from Python (`--python`, a
//! subprocess on the same samples), and the floor (the kernel's
//! transcendental calls alone). Every implementation must agree with the
//! generated kernel to 1e-12 (|a − b| ≤ 1e-12·max(1, |b|)) before anything is
//! timed. Then one trim + linearization + modes, a sweep of 10,000
//! conditions, and codegen times (the repository's IR; synthetic IR up to
//! 100,000 instructions, and the release compile of the largest).

mod analysis;
#[cfg(casadi_c)]
mod casadi_c;
mod cases;
mod harness;
mod synthetic;

use cases::{Buffer, Family, Kernel, Sample, KERNELS};
use flightgen::aircraft::Aircraft;
use flightgen::trim::TrimRequest;
use harness::{Candidate, Plan};
use serde_json::{json, Value};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// Agreement tolerance between implementations: |a − b| ≤ TOL·max(1, |b|).
const TOL: f64 = 1e-12;
/// Samples per kernel.
const SAMPLES: usize = 64;
/// Conditions in the sweep.
const SWEEP: usize = 10_000;
/// The condition of the single trim + linearization + modes.
const CONDITION: TrimRequest = TrimRequest {
    speed: 236.0,
    altitude: 12_192.0,
    gamma: 0.0,
};

struct Args {
    json: bool,
    quick: bool,
    python: Option<PathBuf>,
    compile: bool,
}

fn parse_args() -> Args {
    let mut args = Args {
        json: false,
        quick: false,
        python: None,
        compile: true,
    };
    let mut iter = std::env::args().skip(1);
    while let Some(arg) = iter.next() {
        match arg.as_str() {
            "--json" => args.json = true,
            "--quick" => args.quick = true,
            "--no-compile" => args.compile = false,
            "--python" => {
                args.python = Some(
                    iter.next()
                        .unwrap_or_else(|| usage("--python needs a path"))
                        .into(),
                )
            }
            "-h" | "--help" => {
                println!("flightgen-bench [--json] [--quick] [--python PATH] [--no-compile]");
                std::process::exit(0);
            }
            other => usage(&format!("unknown argument '{other}'")),
        }
    }
    args
}

fn usage(message: &str) -> ! {
    eprintln!("error: {message} (see --help)");
    std::process::exit(2)
}

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("bench/ has a parent")
        .to_path_buf()
}

/// Perturbed states, not trim: rigid body anywhere in a wide envelope; the
/// aircraft around the 747's cruise (236 m/s, 12,192 m: the isothermal
/// layer), every state perturbed.
fn samples(family: Family, params: &[f64; 44], rng: &mut fastrand::Rng) -> Vec<Sample> {
    let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
    (0..SAMPLES)
        .map(|_| match family {
            Family::RigidBody => Sample {
                x: [
                    range(100.0, 250.0),
                    range(-20.0, 20.0),
                    range(-30.0, 30.0),
                    range(-1.0, 1.0),
                    range(-1.0, 1.0),
                    range(-1.0, 1.0),
                    range(-1.2, 1.2),
                    range(-1.0, 1.0),
                    range(-3.1, 3.1),
                    range(-1e4, 1e4),
                    range(-1e4, 1e4),
                    range(-1.2e4, -100.0),
                ],
                u: vec![
                    range(-2e5, 2e5),
                    range(-5e4, 5e4),
                    range(-3e6, 0.0),
                    range(-1e6, 1e6),
                    range(-1e6, 1e6),
                    range(-1e6, 1e6),
                ],
                p: vec![288_773.0, 9.80665, 2.4676e7, 4.4878e7, 6.7384e7, 1.3151e6],
            },
            Family::Aircraft => {
                let speed = range(200.0, 260.0);
                let (alpha, beta) = (range(0.0, 0.12), range(-0.05, 0.05));
                Sample {
                    x: [
                        speed * alpha.cos() * beta.cos(),
                        speed * beta.sin(),
                        speed * alpha.sin() * beta.cos(),
                        range(-0.1, 0.1),
                        range(-0.05, 0.05),
                        range(-0.05, 0.05),
                        range(-0.4, 0.4),
                        alpha + range(-0.1, 0.1),
                        range(-3.1, 3.1),
                        range(-1e4, 1e4),
                        range(-1e4, 1e4),
                        -range(11_300.0, 13_000.0),
                    ],
                    u: vec![
                        range(-0.1, 0.05),
                        range(-0.05, 0.05),
                        range(-0.05, 0.05),
                        range(0.2, 0.8),
                    ],
                    p: params.to_vec(),
                }
            }
        })
        .collect()
}

fn worst_error(expected: &[f64], actual: &[f64]) -> f64 {
    expected
        .iter()
        .zip(actual)
        .map(|(b, a)| {
            if a.to_bits() == b.to_bits() {
                0.0
            } else {
                (a - b).abs() / b.abs().max(1.0)
            }
        })
        .fold(0.0, f64::max)
}

fn agree(what: &str, kernel: &Kernel, expected: &[Vec<f64>], actual: &[Vec<f64>]) -> f64 {
    let worst = expected
        .iter()
        .zip(actual)
        .map(|(e, a)| worst_error(e, a))
        .fold(0.0, f64::max);
    assert!(
        worst <= TOL,
        "{}: {what} disagrees with the generated kernel: relative error {worst:e} > {TOL:e}",
        kernel.name
    );
    worst
}

#[derive(Default)]
struct KernelRow {
    generated: f64,
    casadi_c: Option<f64>,
    reference: Option<f64>,
    python: Option<f64>,
    floor: f64,
    floor_all_layers: f64,
    error_c: Option<f64>,
    error_reference: Option<f64>,
    error_python: Option<f64>,
}

fn bench_kernel(
    kernel: &Kernel,
    samples: &[Sample],
    plan: Plan,
    row: &mut KernelRow,
) -> Vec<Vec<f64>> {
    let n = kernel.total_outputs();
    let evaluate = |f: &dyn Fn(&Sample, &mut Buffer)| -> Vec<Vec<f64>> {
        samples
            .iter()
            .map(|s| {
                let mut b = [f64::NAN; 128];
                f(s, &mut b);
                b[..n].to_vec()
            })
            .collect()
    };
    let generated = evaluate(&|s, b| cases::generated(kernel, s, b));
    if cases::reference(kernel, &samples[0], &mut [0.0; 128]) {
        let reference = evaluate(&|s, b| {
            cases::reference(kernel, s, b);
        });
        row.error_reference = Some(agree("the reference", kernel, &generated, &reference));
    }
    #[cfg(casadi_c)]
    let c_function = {
        let function =
            casadi_c::lookup(kernel.name).expect("C generated for every benchmarked kernel");
        let mut workspace = casadi_c::Workspace::new();
        function.check(3, kernel.outputs.len(), &workspace);
        let c = evaluate(&|s, b| call_c(&function, kernel, s, b, &mut casadi_c::Workspace::new()));
        row.error_c = Some(agree("CasADi's C", kernel, &generated, &c));
        black_box(&mut workspace);
        function
    };

    let cycle = |calls: usize, f: &mut dyn FnMut(&Sample)| {
        for k in 0..calls {
            f(black_box(&samples[k % samples.len()]));
        }
    };
    let mut buffer = [0.0; 128];
    let mut reference_buffer = [0.0; 128];
    #[cfg(casadi_c)]
    let mut c_buffer = [0.0; 128];
    #[cfg(casadi_c)]
    let mut workspace = casadi_c::Workspace::new();
    let mut candidates = vec![
        Candidate {
            label: "generated",
            run: Box::new(|calls| {
                cycle(calls, &mut |s| {
                    cases::generated(kernel, s, &mut buffer);
                    black_box(&mut buffer);
                })
            }),
        },
        Candidate {
            label: "floor",
            run: Box::new(|calls| {
                cycle(calls, &mut |s| {
                    black_box(cases::floor(kernel, s, false));
                })
            }),
        },
        Candidate {
            label: "floor_all_layers",
            run: Box::new(|calls| {
                cycle(calls, &mut |s| {
                    black_box(cases::floor(kernel, s, true));
                })
            }),
        },
    ];
    if row.error_reference.is_some() {
        candidates.push(Candidate {
            label: "reference",
            run: Box::new(|calls| {
                cycle(calls, &mut |s| {
                    cases::reference(kernel, s, &mut reference_buffer);
                    black_box(&mut reference_buffer);
                })
            }),
        });
    }
    #[cfg(casadi_c)]
    candidates.push(Candidate {
        label: "casadi_c",
        run: Box::new(|calls| {
            cycle(calls, &mut |s| {
                call_c(&c_function, kernel, s, &mut c_buffer, &mut workspace);
                black_box(&mut c_buffer);
            })
        }),
    });
    let labels: Vec<&str> = candidates.iter().map(|c| c.label).collect();
    let figures = harness::measure(plan, &mut candidates);
    for (label, ns) in labels.into_iter().zip(figures) {
        match label {
            "generated" => row.generated = ns,
            "floor" => row.floor = ns,
            "floor_all_layers" => row.floor_all_layers = ns,
            "reference" => row.reference = Some(ns),
            "casadi_c" => row.casadi_c = Some(ns),
            _ => unreachable!(),
        }
    }
    generated
}

#[cfg(casadi_c)]
#[inline(always)]
fn call_c(
    function: &casadi_c::CFunction,
    kernel: &Kernel,
    s: &Sample,
    b: &mut Buffer,
    w: &mut casadi_c::Workspace,
) {
    let (first, rest) = b.split_at_mut(kernel.outputs[0]);
    if kernel.outputs.len() == 1 {
        function.call(&[&s.x, &s.u, &s.p], &mut [first], w);
    } else {
        let (second, rest) = rest.split_at_mut(kernel.outputs[1]);
        function.call(
            &[&s.x, &s.u, &s.p],
            &mut [first, second, &mut rest[..kernel.outputs[2]]],
            w,
        );
    }
}

fn main() {
    let args = parse_args();
    let plan = Plan::new(args.quick);
    let root = repo_root();
    let aircraft =
        Aircraft::load(root.join("core/aircraft/b747.toml")).expect("the shipped 747 loads");
    let params = aircraft.params();
    let mut rng = fastrand::Rng::with_seed(20_240_605);
    let rigid_samples = samples(Family::RigidBody, &params, &mut rng);
    let aircraft_samples = samples(Family::Aircraft, &params, &mut rng);
    let samples_of = |kernel: &Kernel| match kernel.family {
        Family::RigidBody => &rigid_samples,
        Family::Aircraft => &aircraft_samples,
    };

    let mut rows: Vec<KernelRow> = Vec::new();
    let mut generated_outputs = Vec::new();
    for kernel in KERNELS {
        let mut row = KernelRow::default();
        generated_outputs.push(bench_kernel(kernel, samples_of(kernel), plan, &mut row));
        rows.push(row);
        eprintln!("  timed {}", kernel.name);
    }

    // One condition, then the sweep.
    let (one_ns, ok) = harness::once(if args.quick { 201 } else { 2001 }, || {
        analysis::trim_linearize_modes(&aircraft, black_box(&CONDITION))
    });
    assert!(ok, "the 747 trims at the benchmark condition");
    let outcome = analysis::analyse(&aircraft, &CONDITION).expect("trims");
    let grid = analysis::sweep_grid(SWEEP);
    let threads = rayon::current_num_threads();
    let (sweep_ns, trimmed) = harness::once(if args.quick { 3 } else { 7 }, || {
        analysis::sweep(&aircraft, &grid)
    });
    eprintln!("  timed trim, linearization, modes and the sweep");

    // CasADi from Python, on the same samples.
    let python = args.python.as_ref().map(|python| {
        run_python(
            python,
            &root,
            args.quick,
            &rigid_samples,
            &aircraft_samples,
            &params,
            &grid,
        )
    });
    let mut python_analysis = None;
    if let Some(result) = &python {
        for ((kernel, row), generated) in KERNELS.iter().zip(&mut rows).zip(&generated_outputs) {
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
        let analysis = &result["analysis"];
        let trim: Vec<f64> = serde_json::from_value(analysis["trim"].clone()).unwrap();
        let mine = [outcome.alpha, outcome.elevator, outcome.throttle];
        let trim_error = worst_error(&trim, &mine);
        assert!(
            trim_error < 1e-8,
            "trim differs from CasADi's rootfinder: {mine:?} vs {trim:?}"
        );
        let eig: Vec<(f64, f64)> =
            serde_json::from_value::<Vec<[f64; 2]>>(analysis["eigenvalues"].clone())
                .unwrap()
                .into_iter()
                .map(|[re, im]| (re, im))
                .collect();
        let eig_error = eig
            .iter()
            .zip(&outcome.eigenvalues)
            .map(|(a, b)| ((a.0 - b.0).abs() + (a.1 - b.1).abs()) / (b.0.hypot(b.1)).max(1e-3))
            .fold(0.0, f64::max);
        assert!(
            eig_error < 1e-6,
            "eigenvalues differ from numpy's: {eig:?} vs {:?}",
            outcome.eigenvalues
        );
        python_analysis = Some((analysis.clone(), trim_error, eig_error));
    }

    // Codegen: the repository's kernels, then synthetic IR.
    let options = flightgen_codegen::Options::default();
    let (all_ns, files) = harness::once(5, || {
        flightgen_codegen::generate_all(&root.join("ir"), &options).expect("ir/ generates")
    });
    let mut scaling = Vec::new();
    let mut largest = String::new();
    for size in [12_500usize, 25_000, 50_000, 100_000] {
        let text = synthetic::ir(size, 7);
        let count = synthetic::instruction_count(&text);
        let (ns, kernel) = harness::once(3, || {
            flightgen_codegen::generate_kernel(
                &text,
                "synthetic.json",
                &flightgen_codegen::Options {
                    runtime_path: "flightgen".into(),
                    ..Default::default()
                },
            )
            .expect("synthetic IR generates")
        });
        scaling.push((count, ns, kernel.stats.clone()));
        largest = kernel.source;
    }
    let compile = args.compile.then(|| compile_synthetic(&root, &largest));

    let report = json!({
        "kernels": KERNELS.iter().zip(&rows).map(|(kernel, row)| json!({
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
        "trim_linearize_modes_ns": one_ns,
        "sweep": {"conditions": SWEEP, "trimmed": trimmed, "threads": threads, "seconds": sweep_ns * 1e-9},
        "casadi_python_analysis": python_analysis.as_ref().map(|(a, trim_error, eig_error)| json!({
            "trim_linearize_eig_ns": a["trim_linearize_eig_ns"],
            "sweep_seconds": a["sweep_seconds"],
            "sweep_timed_conditions": a["sweep_timed_conditions"],
            "trim_difference": trim_error,
            "eigenvalue_difference": eig_error,
        })),
        "codegen": {
            "all_kernels_seconds": all_ns * 1e-9,
            "kernels": files.len() - 1,
            "synthetic": scaling.iter().map(|(count, ns, stats)| json!({
                "instructions": count,
                "seconds": ns * 1e-9,
                "ns_per_instruction": ns / *count as f64,
                "emitted_ops": stats.operations,
            })).collect::<Vec<_>>(),
            "synthetic_release_compile_seconds": compile,
        },
    });
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report).unwrap());
    } else {
        print_table(&report);
    }
}

fn run_python(
    python: &Path,
    root: &Path,
    quick: bool,
    rigid: &[Sample],
    aircraft: &[Sample],
    params: &[f64; 44],
    grid: &[TrimRequest],
) -> Value {
    let dir = root.join("target/bench");
    std::fs::create_dir_all(&dir).unwrap();
    let kernels: Vec<Value> = KERNELS
        .iter()
        .map(|kernel| {
            let samples = match kernel.family {
                Family::RigidBody => rigid,
                Family::Aircraft => aircraft,
            };
            json!({"name": kernel.name, "samples": samples.iter().map(|s| json!([s.x.to_vec(), s.u, s.p])).collect::<Vec<_>>()})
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

/// Release-compiles the largest synthetic kernel in a scratch crate that
/// depends on flightgen (kernel layer only); returns the seconds of the
/// second build (dependencies already built by the first).
fn compile_synthetic(root: &Path, source: &str) -> f64 {
    let dir = root.join("target/bench/synthetic-crate");
    std::fs::create_dir_all(dir.join("src")).unwrap();
    std::fs::write(
        dir.join("Cargo.toml"),
        format!(
            "[package]\nname = \"flightgen-synthetic\"\nversion = \"0.0.0\"\nedition = \"2021\"\npublish = false\n\n\
             [dependencies]\nflightgen = {{ path = {:?}, default-features = false, features = [\"libm\"] }}\n\n[workspace]\n",
            root.join("core").display().to_string()
        ),
    )
    .unwrap();
    let lib = "#![no_std]\npub mod synthetic;\n/// Monomorphise the kernel for f64.\npub fn run(x: &[f64; 64], y: &mut [f64; 16]) { synthetic::synthetic(x, y) }\n";
    std::fs::write(dir.join("src/lib.rs"), lib).unwrap();
    std::fs::write(
        dir.join("src/synthetic.rs"),
        "pub fn synthetic<T>(_: &[T; 64], _: &mut [T; 16]) {}\n",
    )
    .unwrap();
    let build = || {
        let status = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
            .args(["build", "--release", "--quiet", "--offline"])
            .env(
                "CARGO_TARGET_DIR",
                root.join("target/bench/synthetic-target"),
            )
            .current_dir(&dir)
            .status()
            .expect("cargo runs");
        assert!(status.success(), "the synthetic crate builds");
    };
    build();
    std::fs::write(dir.join("src/synthetic.rs"), source).unwrap();
    let start = Instant::now();
    build();
    start.elapsed().as_secs_f64()
}

fn print_table(report: &Value) {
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
