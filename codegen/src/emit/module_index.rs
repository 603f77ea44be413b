//! The generated `mod.rs`: one `pub mod` per kernel, and its function
//! re-exported.

use quote::quote;

use super::{docs, format_sections, GENERATED_MARKER};
use crate::{CodegenError, GeneratedKernel, Options};

/// The source of `mod.rs` for `kernels` (in any order; it sorts them).
pub(crate) fn module_index_source(
    kernels: &[GeneratedKernel],
    options: &Options,
) -> Result<String, CodegenError> {
    let mut kernels: Vec<&GeneratedKernel> = kernels.iter().collect();
    kernels.sort_by(|a, b| a.module_name.cmp(&b.module_name));

    let ir_dir = &options.ir_display_dir;
    let mut lines = vec![
        format!("The generated kernels: one module per IR file in `{ir_dir}/`, each with one function of the"),
        "same name, re-exported here.".to_owned(),
        String::new(),
        format!("Do not edit: change the derivation and run `{}`.", options.regen_command),
    ];
    if !kernels.is_empty() {
        lines.push(String::new());
        lines.push("| kernel | operations | computes |".to_owned());
        lines.push("|---|---:|---|".to_owned());
        for kernel in &kernels {
            let summary = kernel.doc.lines().next().unwrap_or("").replace('|', "\\|");
            lines.push(format!(
                "| [`{}`] | {} | {summary} |",
                kernel.module_name, kernel.stats.operations
            ));
        }
    }
    let doc = docs::attributes(&lines, true);
    let modules = kernels
        .iter()
        .map(|kernel| quote::format_ident!("{}", kernel.module_name));
    let reexports = modules.clone();
    let sections = [
        doc,
        quote!(#(pub mod #modules;)*),
        quote!(#(pub use #reexports::#reexports;)*),
    ];
    let header = format!(
        "{GENERATED_MARKER} from {ir_dir}/*.json — do not edit.\n// Regenerate with: {}\n",
        options.regen_command
    );
    Ok(header + &format_sections(&sections, "mod.rs")?)
}
