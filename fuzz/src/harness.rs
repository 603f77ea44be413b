//! One fuzz input through the IR parser and the whole code generator.
//!
//! Shared by the cargo-fuzz target `ir_parser` (nightly) and by
//! `codegen/tests/fuzz_corpus.rs` (stable, part of `cargo test --workspace`),
//! which includes this file with `#[path]`. It depends only on
//! `flightgen_codegen` and `syn`.

use flightgen_codegen::{generate_kernel, ErrorKind, Options};

/// What one input did; the harness panics (which the fuzzer reports as a
/// crash) on anything that breaks codegen's contract.
#[derive(Debug, PartialEq, Eq)]
#[allow(dead_code)]
pub enum Outcome {
    /// Not UTF-8: codegen takes text (its directory reader rejects such files
    /// before parsing).
    NotText,
    /// Generated a kernel whose source parses with `syn`.
    Generated,
    /// Rejected with a specific input error.
    Rejected,
}

/// Runs `data` through `generate_kernel`. Panics if codegen panics, returns
/// an internal or empty error, or produces source that does not parse.
pub fn check_ir_bytes(data: &[u8]) -> Outcome {
    let Ok(text) = std::str::from_utf8(data) else {
        return Outcome::NotText;
    };
    match generate_kernel(text, "fuzz.json", &Options::default()) {
        Ok(kernel) => {
            if let Err(error) = syn::parse_file(&kernel.source) {
                panic!(
                    "generated source does not parse: {error}\n{}",
                    kernel.source
                );
            }
            Outcome::Generated
        }
        Err(error) => {
            assert_eq!(error.kind(), ErrorKind::InvalidInput, "{error}");
            assert_eq!(error.file(), "ir/fuzz.json", "{error}");
            assert!(!error.message().trim().is_empty(), "{error:?}");
            Outcome::Rejected
        }
    }
}
