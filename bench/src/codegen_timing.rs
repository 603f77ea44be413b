//! Codegen's own speed: every kernel of `ir/`, synthetic IR up to 100,000
//! instructions, and the release compile of the largest synthetic kernel.

use crate::harness;
use crate::synthetic;
use flightgen_codegen::KernelStats;
use std::path::Path;
use std::process::Command;
use std::time::Instant;

/// Codegen timings.
pub struct CodegenTimes {
    /// Generating every kernel of the repository's `ir/`, in ns.
    pub all_kernels_ns: f64,
    /// Kernels generated from `ir/` (without the module index).
    pub kernels: usize,
    /// (instructions, ns, statistics of the emitted kernel) per synthetic size.
    pub synthetic: Vec<(usize, f64, KernelStats)>,
    /// Seconds of the release compile of the largest synthetic kernel, if run.
    pub release_compile_seconds: Option<f64>,
}

/// Times codegen on `root`'s `ir/` and on synthetic IR; `compile` adds the
/// release compile of the largest synthetic kernel.
pub fn time_codegen(root: &Path, compile: bool) -> CodegenTimes {
    let options = flightgen_codegen::Options::default();
    let (all_kernels_ns, files) = harness::once(5, || {
        flightgen_codegen::generate_all(&root.join("ir"), &options).expect("ir/ generates")
    });
    let mut synthetic = Vec::new();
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
        synthetic.push((count, ns, kernel.stats.clone()));
        largest = kernel.source;
    }
    CodegenTimes {
        all_kernels_ns,
        kernels: files.len() - 1,
        synthetic,
        release_compile_seconds: compile.then(|| compile_synthetic(root, &largest)),
    }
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
