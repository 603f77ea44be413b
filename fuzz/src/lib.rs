//! The fuzz harness, as a library so the target and the stable-toolchain
//! corpus test (`codegen/tests/fuzz_corpus.rs`, which includes `harness.rs`
//! by path) run exactly the same check.

#[path = "harness.rs"]
mod harness;

pub use harness::check_ir_bytes;
