//! # flightgen-codegen
//!
//! Turns flightgen's JSON IR of CasADi SX functions (`ir/*.json`, format
//! version 2, specified in `ARCHITECTURE.md`) into flat, allocation-free Rust
//! kernels (`core/src/generated/*.rs`).
//!
//! ## Pipeline
//!
//! ```text
//! JSON text ──decode──▶ Ir ──ssa::build──▶ Graph ──passes──▶ Graph ──emit──▶ quote! ──syn──▶ prettyplease ──▶ text
//! ```
//!
//! 1. **Decode** (`ir`): the text is parsed into a `serde_json::Value`, then
//!    each field is deserialized on its own, so every error can name its
//!    field path (`inputs[0].colind`) or instruction (`instruction 17 (mul)`).
//!    Field-local rules are checked here: format and version, identifiers,
//!    sparsity patterns, label lengths, op names and arity, constants.
//! 2. **SSA** (`ssa`): CasADi's slot program (slots may be reused) becomes a
//!    graph of values, checking slot liveness, input and output indices, and
//!    that every output nonzero is written exactly once.
//! 3. **Passes** (`passes`): `&Graph -> Graph` functions, each in its own
//!    module, run in the order of one registry; [`pass_list`] (printed by
//!    `flightgen-codegen --list-passes`) is the list, with what each does and
//!    which may move the last bit ([`Options::exact`] skips those).
//! 4. **Emit** (`emit`): a schedule (`emit/schedule.rs`) places each value
//!    at the top level or in the real branch of an `if_else_zero`; tokens are
//!    built with `quote!`, parsed with `syn::parse2::<syn::File>` (the syntax
//!    check), printed with `prettyplease::unparse`, and prefixed with the
//!    `@generated` header.
//!
//! ## Determinism
//!
//! The same IR bytes and [`Options`] always give the same output bytes.
//! Nothing iterates a hash map: passes walk nodes in order and use
//! `BTreeMap`s; names are assigned in emission order; constant folding never
//! folds anything whose bits could depend on the machine (transcendental
//! functions, NaN results). rustfmt is never run: prettyplease's output is
//! the output.
//!
//! ## Robustness
//!
//! Every input is either accepted or rejected with a [`CodegenError`]; none
//! makes codegen panic, and none makes it allocate in proportion to a number
//! read from the file (such as `n_slots` or `nrow`) rather than to the file's
//! size.
//!
//! ## The emitted kernel
//!
//! ```rust,ignore
//! //! <IR doc, provenance, one table per argument: array index → row, column, label, unit>
//! #![allow(clippy::all, clippy::pedantic, ...)]
//! pub const X_NROW: usize = 12;  // and _NCOL, _NNZ, _COLIND, _ROW, _ROW_LABELS, ...
//! /// <IR doc>  Operations: 210 — 80 mul, 60 add, ..., 7 sin_cos.
//! #[inline]
//! pub fn rigid_body_xdot<T: crate::Real>(x: &[T; 12], u: &[T; 6], p: &[T; 6], xdot: &mut [T; 12]) {
//!     let x_u = x[0];                       // loads, named after row labels
//!     let (w0, w1) = x_phi.poly_sin_cos();  // one let per operation
//!     let w2 = w0 * T::literal(1.5f64);     // constants inline, exact; 1 and 0 as T::one(), T::zero()
//!     let w3 = x_z_d < T::zero();           // conditions are bool
//!     xdot[0] = w2;                         // stores, in CCS order
//!     // a Jacobian's stores say which entry they fill: dxdot_dx[2] = w9; // ∂xdot[w]/∂x[u]
//! }
//! ```

#![deny(missing_docs)]

mod emit;
mod error;
mod graph;
mod ir;
mod op;
mod passes;
mod ssa;
mod stats;
pub mod sync;

use std::path::Path;

pub use emit::{BATCHED_FEATURE, GENERATED_MARKER};
pub use error::{CodegenError, ErrorKind, Location};
pub use stats::KernelStats;

/// How to generate.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Options {
    /// The path of the crate that defines the `Real` trait, as seen from the
    /// generated module: `crate` inside flightgen's core, `flightgen` for a
    /// user's own crate.
    pub runtime_path: String,
    /// The IR directory as the headers and error messages show it (`ir`).
    pub ir_display_dir: String,
    /// The command the headers tell people to run (`scripts/regen`).
    pub regen_command: String,
    /// Keep CasADi's bits: skip the rewrites that may move the last bit
    /// (listed by [`pass_list`]). Off by default: those rewrites are what make
    /// the aircraft kernels fast, and the kernels then agree with CasADi's
    /// own evaluation to a few units in the last place instead of exactly.
    pub exact: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            runtime_path: "crate".to_owned(),
            ir_display_dir: "ir".to_owned(),
            regen_command: "scripts/regen".to_owned(),
            exact: false,
        }
    }
}

/// Every optimization pass in the order it runs, with what it does, and
/// which ones [`Options::exact`] skips: the one statement of the pass list
/// (`flightgen-codegen --list-passes` prints it).
pub fn pass_list() -> String {
    passes::describe()
}

/// The names of the rewrites that may move the last bit, in order: the
/// ones [`Options::exact`] skips.
pub fn inexact_rewrites() -> Vec<&'static str> {
    passes::inexact_names()
}

/// One generated kernel module.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GeneratedKernel {
    /// The module and function name (the IR `name`).
    pub module_name: String,
    /// `<module_name>.rs`.
    pub file_name: String,
    /// The complete file contents.
    pub source: String,
    /// The IR `doc`.
    pub doc: String,
    /// Operation counts.
    pub stats: KernelStats,
    /// The inputs, in argument order, as the module index's registry lists them.
    pub inputs: Vec<ArgumentSummary>,
    /// The outputs, in argument order.
    pub outputs: Vec<ArgumentSummary>,
    /// The cargo feature the kernel sits behind (the IR's `cargo_feature`), if any.
    pub cargo_feature: Option<String>,
}

/// One argument of a generated kernel: what the registry of the generated
/// `mod.rs` (`KERNELS`, `for_each_kernel!`) says of it. Its pattern and
/// labels are the kernel module's `<NAME>_COLIND`, `<NAME>_ROW`,
/// `<NAME>_ROW_LABELS`, … constants, which exist when the IR has them.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ArgumentSummary {
    /// The argument name (the IR's).
    pub name: String,
    /// Rows of its pattern.
    pub nrow: u64,
    /// Columns of its pattern.
    pub ncol: u64,
    /// Structural nonzeros: the length of its array.
    pub nnz: usize,
    /// Whether the IR labels its rows (`<NAME>_ROW_LABELS` exists).
    pub row_labels: bool,
    /// Whether the IR gives its rows' units (`<NAME>_ROW_UNITS` exists).
    pub row_units: bool,
    /// Whether the IR labels its columns (`<NAME>_COL_LABELS` exists).
    pub col_labels: bool,
}

impl ArgumentSummary {
    fn of(argument: &ir::Argument) -> Self {
        ArgumentSummary {
            name: argument.name.clone(),
            nrow: argument.sparsity.nrow,
            ncol: argument.sparsity.ncol,
            nnz: argument.sparsity.nnz(),
            row_labels: !argument.row_labels.is_empty(),
            row_units: !argument.row_units.is_empty(),
            col_labels: !argument.col_labels.is_empty(),
        }
    }
}

/// A file to put in the output directory.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GeneratedFile {
    /// The file name, without directory.
    pub file_name: String,
    /// The complete contents.
    pub contents: String,
}

/// Generates the kernel module for the IR text `ir_json`, read from the file
/// `ir_file_name` (a bare name such as `rigid_body_xdot.json`, shown in
/// errors and in the header under [`Options::ir_display_dir`]).
pub fn generate_kernel(
    ir_json: &str,
    ir_file_name: &str,
    options: &Options,
) -> Result<GeneratedKernel, CodegenError> {
    let ir_file = display_path(&options.ir_display_dir, ir_file_name);
    let ir = ir::decode(ir_json, &ir_file)?;
    let graph = ssa::build(&ir, &ir_file)?;
    let optimized = passes::optimize_with(&graph, options.exact);
    let stats = KernelStats::count(&optimized, ir.instructions.len());
    let source = emit::kernel_source(
        &ir,
        &optimized,
        &stats,
        options,
        &ir_file,
        &sha256_hex(ir_json.as_bytes()),
    )?;
    Ok(GeneratedKernel {
        file_name: format!("{}.rs", ir.name),
        inputs: ir.inputs.iter().map(ArgumentSummary::of).collect(),
        outputs: ir.outputs.iter().map(ArgumentSummary::of).collect(),
        module_name: ir.name,
        source,
        doc: ir.doc,
        stats,
        cargo_feature: ir.cargo_feature,
    })
}

/// Generates a kernel for every `*.json` file in `ir_dir`, sorted by file
/// name. Each file's `name` must be its file name without `.json`
/// (ARCHITECTURE.md: `ir/<name>.json`). Fails on the first error.
pub fn generate_kernels(
    ir_dir: &Path,
    options: &Options,
) -> Result<Vec<GeneratedKernel>, CodegenError> {
    let shown_dir = if options.ir_display_dir.is_empty() {
        ir_dir.display().to_string()
    } else {
        options.ir_display_dir.clone()
    };
    let entries = std::fs::read_dir(ir_dir)
        .map_err(|error| CodegenError::io(&shown_dir, "read the IR directory", &error))?;
    let mut file_names = Vec::new();
    for entry in entries {
        let entry =
            entry.map_err(|error| CodegenError::io(&shown_dir, "read the IR directory", &error))?;
        let file_name = entry.file_name();
        let Some(file_name) = file_name.to_str() else {
            let shown = display_path(&shown_dir, &file_name.to_string_lossy());
            return Err(CodegenError::invalid(
                &shown,
                None,
                "file name is not valid UTF-8",
            ));
        };
        if file_name.ends_with(".json") && entry.path().is_file() {
            file_names.push(file_name.to_owned());
        }
    }
    file_names.sort();

    let mut kernels = Vec::with_capacity(file_names.len());
    for file_name in file_names {
        let shown = display_path(&options.ir_display_dir, &file_name);
        let bytes = std::fs::read(ir_dir.join(&file_name))
            .map_err(|error| CodegenError::io(&shown, "read", &error))?;
        let text = String::from_utf8(bytes).map_err(|error| {
            CodegenError::invalid(&shown, None, format!("not valid UTF-8: {error}"))
        })?;
        let kernel = generate_kernel(&text, &file_name, options)?;
        let stem = file_name.trim_end_matches(".json");
        if kernel.module_name != stem {
            return Err(CodegenError::invalid(
                &shown,
                Some(Location::Field("name".to_owned())),
                format!(
                    "{:?} does not match the file name: expected {stem:?}",
                    kernel.module_name
                ),
            ));
        }
        kernels.push(kernel);
    }
    Ok(kernels)
}

/// Generates every kernel file of `ir_dir` plus `mod.rs`, sorted by file
/// name. Fails on the first error, producing nothing.
pub fn generate_all(ir_dir: &Path, options: &Options) -> Result<Vec<GeneratedFile>, CodegenError> {
    let kernels = generate_kernels(ir_dir, options)?;
    generated_files(&kernels, options)
}

/// The files for `kernels`: one per kernel plus `mod.rs`, sorted by name.
pub fn generated_files(
    kernels: &[GeneratedKernel],
    options: &Options,
) -> Result<Vec<GeneratedFile>, CodegenError> {
    let mut files: Vec<GeneratedFile> = kernels
        .iter()
        .map(|kernel| GeneratedFile {
            file_name: kernel.file_name.clone(),
            contents: kernel.source.clone(),
        })
        .collect();
    files.push(GeneratedFile {
        file_name: "mod.rs".to_owned(),
        contents: emit::module_index_source(kernels, options)?,
    });
    files.sort_by(|a, b| a.file_name.cmp(&b.file_name));
    Ok(files)
}

/// `dir/file`, or `file` alone when `dir` is empty.
fn display_path(dir: &str, file: &str) -> String {
    let dir = dir.trim_end_matches('/');
    if dir.is_empty() {
        file.to_owned()
    } else {
        format!("{dir}/{file}")
    }
}

/// Lower-case hex SHA-256 of `bytes`.
fn sha256_hex(bytes: &[u8]) -> String {
    use sha2::Digest;
    sha2::Sha256::digest(bytes)
        .iter()
        .map(|byte| format!("{byte:02x}"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sha256_of_known_text() {
        assert_eq!(
            sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }

    #[test]
    fn display_paths() {
        assert_eq!(display_path("ir", "a.json"), "ir/a.json");
        assert_eq!(display_path("ir/", "a.json"), "ir/a.json");
        assert_eq!(display_path("", "a.json"), "a.json");
    }
}
