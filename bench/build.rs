//! Compiles CasADi's own generated C for the benchmark, only when scripts/bench
//! has generated it and points `FLIGHTGEN_BENCH_CASADI_C_DIR` at it. Without
//! it (a machine without Python, `cargo test --workspace`, clippy) nothing is
//! compiled and the `casadi_c` cfg stays off.

use std::path::Path;

fn main() {
    println!("cargo::rustc-check-cfg=cfg(casadi_c)");
    println!("cargo:rerun-if-env-changed=FLIGHTGEN_BENCH_CASADI_C_DIR");
    let Some(dir) = std::env::var_os("FLIGHTGEN_BENCH_CASADI_C_DIR") else {
        return;
    };
    let dir = Path::new(&dir);
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|error| panic!("FLIGHTGEN_BENCH_CASADI_C_DIR={}: {error}", dir.display()))
        .map(|entry| entry.expect("readable directory entry").path())
        .filter(|path| path.extension().is_some_and(|ext| ext == "c"))
        .collect();
    files.sort();
    assert!(
        !files.is_empty(),
        "FLIGHTGEN_BENCH_CASADI_C_DIR={} holds no .c files (scripts/bench generates them)",
        dir.display()
    );
    let mut build = cc::Build::new();
    // -O3 as the baseline was measured; no -march=native and no contraction,
    // so the C computes what CasADi's own evaluation computes.
    build
        .opt_level(3)
        .flag_if_supported("-ffp-contract=off")
        .warnings(false);
    for file in &files {
        println!("cargo:rerun-if-changed={}", file.display());
        build.file(file);
    }
    build.compile("casadi_generated");
    println!("cargo:rustc-cfg=casadi_c");
}
