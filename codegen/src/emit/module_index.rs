//! The generated `mod.rs`: one `pub mod` per kernel, and its function
//! re-exported; then the registry of every kernel, `KERNELS` (names,
//! patterns and labels of each argument, read from the kernel modules'
//! constants) and `for_each_kernel!` (the argument names, for code that
//! must call each kernel), both from the same IR data and in the same
//! sorted order.

use proc_macro2::TokenStream;
use quote::quote;

use super::{docs, format_sections, GENERATED_MARKER};
use crate::{ArgumentSummary, CodegenError, GeneratedKernel, Options};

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
                "| [`{0}`](mod@{0}) | {1} | {summary} |",
                kernel.module_name, kernel.stats.operations
            ));
        }
    }
    let doc = docs::attributes(&lines, true);
    let module = |kernel: &&GeneratedKernel| quote::format_ident!("{}", kernel.module_name);
    let modules = kernels.iter().map(module);
    let reexports = kernels.iter().map(module);
    let gates: Vec<TokenStream> = kernels.iter().map(|kernel| feature_gate(kernel)).collect();
    let sections = [
        doc,
        quote!(#(#gates pub mod #modules;)*),
        quote!(#(#gates pub use #reexports::#reexports;)*),
        registry_types(),
    ];
    let header = format!(
        "{GENERATED_MARKER} from {ir_dir}/*.json — do not edit.\n// Regenerate with: {}\n",
        options.regen_command
    );
    let source = header + &format_sections(&sections, "mod.rs")? + &registry_text(&kernels);
    syn::parse_file(&source).map_err(|error| {
        CodegenError::internal("mod.rs", format!("generated code does not parse: {error}"))
    })?;
    Ok(source)
}

/// `#[cfg(feature = "…")]` for a kernel behind a cargo feature, else nothing.
fn feature_gate(kernel: &GeneratedKernel) -> TokenStream {
    match &kernel.cargo_feature {
        Some(feature) => quote!(#[cfg(feature = #feature)]),
        None => TokenStream::new(),
    }
}

/// The same gate as text, for the registry's lines.
fn feature_gate_text(kernel: &GeneratedKernel) -> String {
    match &kernel.cargo_feature {
        Some(feature) => format!("#[cfg(feature = \"{feature}\")] "),
        None => String::new(),
    }
}

/// `#[cfg(all(…))]` of every feature a kernel sits behind, and the batched
/// twins' (`for_each_kernel!` names every kernel and twin, so it exists only
/// when all of them do), or nothing when no kernel sits behind one.
fn every_feature_gate(kernels: &[&GeneratedKernel]) -> String {
    let features: std::collections::BTreeSet<&str> = kernels
        .iter()
        .filter_map(|kernel| kernel.cargo_feature.as_deref())
        .collect();
    if features.is_empty() {
        return String::new();
    }
    let all = features
        .iter()
        .chain([&super::BATCHED_FEATURE])
        .map(|feature| format!("feature = \"{feature}\""))
        .collect::<Vec<_>>()
        .join(", ");
    format!("#[cfg(all({all}))]\n")
}

/// The two types `KERNELS` is made of.
fn registry_types() -> TokenStream {
    quote! {
        /// One argument of a kernel in [`KERNELS`]: its name, pattern and labels, which are
        /// the kernel module's constants (`<NAME>_COLIND`, `<NAME>_ROW`, `<NAME>_ROW_LABELS`,
        /// `<NAME>_ROW_UNITS`, `<NAME>_COL_LABELS`; empty when the IR has none).
        #[derive(Clone, Copy, Debug)]
        pub struct ArgumentInfo {
            /// The parameter name in the kernel's signature.
            pub name: &'static str,
            /// Rows of the pattern.
            pub nrow: usize,
            /// Columns of the pattern.
            pub ncol: usize,
            /// Column pointers (CCS): column `j` holds nonzeros `colind[j]..colind[j + 1]`.
            pub colind: &'static [usize],
            /// Row of each nonzero (CCS); its length is the array's.
            pub row: &'static [usize],
            /// Label of each row.
            pub row_labels: &'static [&'static str],
            /// Unit of each row.
            pub row_units: &'static [&'static str],
            /// Label of each column.
            pub col_labels: &'static [&'static str],
        }

        impl ArgumentInfo {
            /// The number of structural nonzeros: the length of the kernel's array.
            pub const fn nnz(&self) -> usize {
                self.row.len()
            }
        }

        /// [`ArgumentInfo`] in the order of its fields, for the one-line entries of [`KERNELS`]
        /// (none when every kernel's cargo feature is off).
        #[allow(clippy::too_many_arguments, dead_code)]
        const fn argument(
            name: &'static str,
            nrow: usize,
            ncol: usize,
            colind: &'static [usize],
            row: &'static [usize],
            row_labels: &'static [&'static str],
            row_units: &'static [&'static str],
            col_labels: &'static [&'static str],
        ) -> ArgumentInfo {
            ArgumentInfo { name, nrow, ncol, colind, row, row_labels, row_units, col_labels }
        }

        /// One kernel in [`KERNELS`]: its module and function name, and its arguments in
        /// signature order (inputs, then outputs).
        #[derive(Clone, Copy, Debug)]
        pub struct KernelInfo {
            /// The module and function name; `<name>_batch` and `<name>_batch_portable` are
            /// its batched twins.
            pub name: &'static str,
            /// The inputs, `&[T; nnz]` each.
            pub inputs: &'static [ArgumentInfo],
            /// The outputs, `&mut [T; nnz]` each.
            pub outputs: &'static [ArgumentInfo],
        }
    }
}

/// `KERNELS` and `for_each_kernel!`, as text: one line per argument and
/// one per kernel. prettyplease would give each field of each argument a
/// line of its own (ten times the length); the text is parsed back with the
/// rest of the file, and rustfmt leaves `@generated` files alone.
fn registry_text(kernels: &[&GeneratedKernel]) -> String {
    let mut text = format!(
        "\n/// Every generated kernel ({}), sorted by name: the registry that tests and tools\n\
         /// iterate instead of keeping lists of their own. Each argument's pattern and labels\n\
         /// are its module's constants. [`for_each_kernel!`](crate::for_each_kernel) lists the\n\
         /// same kernels in the same order, for code that calls them.\n\
         pub const KERNELS: &[KernelInfo] = &[\n",
        kernels.len()
    );
    let arguments = |text: &mut String, arguments: &[ArgumentSummary]| {
        for argument in arguments {
            let prefix = argument.name.to_ascii_uppercase();
            let constant = |suffix: &str, present: bool| {
                if present {
                    format!("&k::{prefix}_{suffix}")
                } else {
                    "&[]".to_owned()
                }
            };
            text.push_str(&format!(
                "        argument(\"{}\", {}, {}, {}, {}, {}, {}, {}),\n",
                argument.name,
                argument.nrow,
                argument.ncol,
                constant("COLIND", true),
                constant("ROW", true),
                constant("ROW_LABELS", argument.row_labels),
                constant("ROW_UNITS", argument.row_units),
                constant("COL_LABELS", argument.col_labels),
            ));
        }
    };
    for kernel in kernels {
        let name = &kernel.module_name;
        text.push_str(&format!(
            "    {}{{ use {name} as k; KernelInfo {{ name: \"{name}\", inputs: &[\n",
            feature_gate_text(kernel)
        ));
        arguments(&mut text, &kernel.inputs);
        text.push_str("    ], outputs: &[\n");
        arguments(&mut text, &kernel.outputs);
        text.push_str("    ] } },\n");
    }
    text.push_str("];\n\n");
    text.push_str(
        "/// Calls `$callback! { … }` once with every kernel of [`KERNELS`], in its order, as\n\
         /// `name, name_batch, name_batch_portable, (inputs), (outputs);` with the names of the\n\
         /// kernel's parameters: `rigid_body_xdot, rigid_body_xdot_batch,\n\
         /// rigid_body_xdot_batch_portable, (x, u, p), (xdot);`. The functions are in the module\n\
         /// `generated::name`, with its constants (`X_NNZ`, …). A callback matching\n\
         /// `$($k:ident, $b:ident, $p:ident, ($($i:ident),*), ($($o:ident),*);)*` receives every\n\
         /// kernel. It exists when every kernel does: with every cargo feature a kernel sits\n\
         /// behind.\n",
    );
    text.push_str(&every_feature_gate(kernels));
    text.push_str(
        "#[macro_export]\n\
         macro_rules! for_each_kernel {\n    ($callback:ident) => {\n        $callback! {\n",
    );
    let names = |arguments: &[ArgumentSummary]| -> String {
        let names: Vec<&str> = arguments.iter().map(|a| a.name.as_str()).collect();
        names.join(", ")
    };
    for kernel in kernels {
        let name = &kernel.module_name;
        text.push_str(&format!(
            "            {name}, {name}_batch, {name}_batch_portable, ({}), ({});\n",
            names(&kernel.inputs),
            names(&kernel.outputs)
        ));
    }
    text.push_str("        }\n    };\n}\n");
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kernel(name: &str) -> GeneratedKernel {
        GeneratedKernel {
            module_name: name.to_owned(),
            file_name: format!("{name}.rs"),
            source: String::new(),
            doc: format!("Computes {name}.\nSecond line."),
            stats: Default::default(),
            inputs: vec![ArgumentSummary {
                name: "x".to_owned(),
                nrow: 2,
                ncol: 1,
                nnz: 2,
                row_labels: true,
                ..Default::default()
            }],
            outputs: vec![ArgumentSummary {
                name: "dy_dx".to_owned(),
                nrow: 1,
                ncol: 2,
                nnz: 2,
                col_labels: true,
                ..Default::default()
            }],
            cargo_feature: None,
        }
    }

    #[test]
    fn the_registry_lists_every_kernel_with_its_module_constants() {
        let source =
            module_index_source(&[kernel("zeta"), kernel("alpha")], &Options::default()).unwrap();
        let entry = |k: &str| {
            format!(
                "    {{ use {k} as k; KernelInfo {{ name: \"{k}\", inputs: &[\n\
                 \x20       argument(\"x\", 2, 1, &k::X_COLIND, &k::X_ROW, &k::X_ROW_LABELS, &[], &[]),\n\
                 \x20   ], outputs: &[\n\
                 \x20       argument(\"dy_dx\", 1, 2, &k::DY_DX_COLIND, &k::DY_DX_ROW, &[], &[], &k::DY_DX_COL_LABELS),\n\
                 \x20   ] }} }},\n"
            )
        };
        assert!(
            source.contains(&format!(
                "pub const KERNELS: &[KernelInfo] = &[\n{}{}];\n",
                entry("alpha"),
                entry("zeta")
            )),
            "{source}"
        );
        assert!(
            source.contains(
                "        $callback! {\n\
                 \x20           alpha, alpha_batch, alpha_batch_portable, (x), (dy_dx);\n\
                 \x20           zeta, zeta_batch, zeta_batch_portable, (x), (dy_dx);\n\
                 \x20       }\n"
            ),
            "{source}"
        );
        assert!(source.contains("/// Every generated kernel (2), sorted by name"));
        assert!(source.contains("#[macro_export]\nmacro_rules! for_each_kernel {"));
    }

    #[test]
    fn a_kernel_behind_a_feature_is_gated_everywhere_it_is_named() {
        let gated = GeneratedKernel {
            cargo_feature: Some("wings".to_owned()),
            ..kernel("alpha")
        };
        let source = module_index_source(&[gated, kernel("zeta")], &Options::default()).unwrap();
        for item in [
            "#[cfg(feature = \"wings\")]\npub mod alpha;\npub mod zeta;",
            "#[cfg(feature = \"wings\")]\npub use alpha::alpha;\npub use zeta::zeta;",
            "    #[cfg(feature = \"wings\")] { use alpha as k;",
            "    { use zeta as k;",
            "#[cfg(all(feature = \"wings\", feature = \"batched\"))]\n#[macro_export]",
        ] {
            assert!(source.contains(item), "{item:?} missing from\n{source}");
        }
        let ungated = module_index_source(&[kernel("zeta")], &Options::default()).unwrap();
        assert!(!ungated.contains("#[cfg("), "{ungated}");
    }

    #[test]
    fn modules_are_sorted_and_reexported() {
        let source =
            module_index_source(&[kernel("zeta"), kernel("alpha")], &Options::default()).unwrap();
        let items: Vec<&str> = source
            .lines()
            .filter(|line| line.starts_with("pub mod ") || line.starts_with("pub use "))
            .collect();
        assert_eq!(
            items,
            [
                "pub mod alpha;",
                "pub mod zeta;",
                "pub use alpha::alpha;",
                "pub use zeta::zeta;"
            ]
        );
        assert!(source.contains("//! | [`alpha`](mod@alpha) | 0 | Computes alpha. |\n"));
        assert!(source.starts_with(
            "// @generated by flightgen-codegen from ir/*.json — do not edit.\n// Regenerate with: scripts/regen\n//! "
        ));
    }
}
