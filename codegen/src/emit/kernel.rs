//! One kernel module: pattern constants and one flat function.
//!
//! The function body is straight-line code in three blocks: the loads of
//! every input nonzero the outputs need, in argument and nonzero order; one
//! `let` per operation, in the graph's order; the stores of every output
//! nonzero, in output and nonzero order. Constants are written inline where
//! they are used.

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote, ToTokens};

use super::expr::Operand;
use super::ident;
use super::layout::{output_stores, pair_names, Layout};
use super::names::LocalNames;
use super::{docs, expr, format_sections, kernel_header, literal};
use std::collections::BTreeMap;

use super::schedule::{self, Block, Schedule};
use crate::graph::{Graph, Node, ValueId};
use crate::ir::{Argument, Ir};
use crate::op::BinaryOp;
use crate::stats::KernelStats;
use crate::{CodegenError, Options};

/// What a table axis's cell depends on besides its argument ([`super::table::axis_key`]).
type AxisKey = (Vec<u64>, &'static str);

/// The complete source of the kernel module of `ir` (displayed as `ir_file`).
pub(crate) fn kernel_source(
    ir: &Ir,
    graph: &Graph,
    stats: &KernelStats,
    options: &Options,
    ir_file: &str,
    ir_sha256: &str,
) -> Result<String, CodegenError> {
    let runtime = runtime_path(options)?;
    let math = expr::Math::new(options.exact);
    let schedule = schedule::build(graph);
    let layout = Layout::new(graph, &schedule);
    let order = layout.order();
    let names = LocalNames::assign(ir, graph, &order);
    let mut body = ScalarBody {
        ir,
        graph,
        schedule: &schedule,
        layout: &layout,
        names: &names,
        math,
        cells: BTreeMap::new(),
    };
    let mut statements = layout.top_statements(graph, &names, &mut |value, inner| {
        body.statement(value, inner)
    });
    statements.extend(body.output_stores());

    let mut sections = vec![module_head(ir, graph, ir_file, options)];
    sections.extend(ir.inputs.iter().chain(&ir.outputs).map(pattern_constants));
    if !graph.tables.is_empty() {
        sections.push(super::table::tables_module(graph, &runtime));
    }
    sections.push(kernel_function(ir, stats, &schedule, &runtime, &statements));
    sections.push(super::batch::batched_functions(
        ir, graph, &schedule, &layout, &names, &runtime, math,
    ));
    let header = kernel_header(ir_file, ir_sha256, &options.regen_command);
    let source = label_jacobian_stores(ir, &format_sections(&sections, ir_file)?, ir_file)?;
    Ok(header + &source)
}

/// The runtime path of the options (`crate`, `flightgen`) as a Rust path.
fn runtime_path(options: &Options) -> Result<syn::Path, CodegenError> {
    syn::parse_str(&options.runtime_path).map_err(|_| {
        CodegenError::invalid(
            "",
            None,
            format!(
                "runtime path {:?} is not a Rust path (such as `crate` or `flightgen`)",
                options.runtime_path
            ),
        )
    })
}

/// The module's documentation and the lints it allows.
fn module_head(ir: &Ir, graph: &Graph, ir_file: &str, options: &Options) -> TokenStream {
    // Generated code trips lints written for hand-written code: long
    // functions, many similar names, exact float comparisons (CasADi's
    // relational ops), `x - x` when the IR has it, float literals that look
    // like π, long exact literals, argument names that are not snake case.
    let mut allowed = quote! {
        clippy::all,
        clippy::pedantic,
        clippy::nursery,
        clippy::excessive_precision,
        clippy::approx_constant,
        non_snake_case,
    };
    if has_unused_argument(ir, graph) {
        allowed.extend(quote!(unused_variables,));
    }
    let module_doc = docs::attributes(&docs::module(ir, ir_file, &options.regen_command), true);
    quote! {
        #module_doc
        #![allow(#allowed)]
    }
}

/// The scalar kernel: its documentation, signature and `statements`.
fn kernel_function(
    ir: &Ir,
    stats: &KernelStats,
    schedule: &Schedule,
    runtime: &syn::Path,
    statements: &[TokenStream],
) -> TokenStream {
    let parameters = ir.inputs.iter().map(|input| {
        let (name, nnz) = (
            ident(&input.name),
            Literal::usize_unsuffixed(input.sparsity.nnz()),
        );
        quote!(#name: &[T; #nnz])
    });
    let results = ir.outputs.iter().map(|output| {
        let (name, nnz) = (
            ident(&output.name),
            Literal::usize_unsuffixed(output.sparsity.nnz()),
        );
        quote!(#name: &mut [T; #nnz])
    });
    let mut function_lines = docs::function(ir, stats);
    if schedule.branch_count() > 0 {
        function_lines.push(String::new());
        function_lines.push(format!(
            "Branches: {} `if_else_zero` emitted as real branches, {} operations sunk into them (computed only when taken).",
            schedule.branch_count(),
            schedule.sunk_count()
        ));
    }
    let function_doc = docs::attributes(&function_lines, false);
    let kernel = ident(&ir.name);
    quote! {
        #function_doc
        #[inline]
        pub fn #kernel<T: #runtime::Real>(#(#parameters,)* #(#results),*) {
            #(#statements)*
        }
    }
}

/// The scalar kernel's statements, from the graph, its schedule and the
/// locals' names.
struct ScalarBody<'a> {
    ir: &'a Ir,
    graph: &'a Graph,
    schedule: &'a Schedule,
    layout: &'a Layout,
    names: &'a LocalNames,
    math: expr::Math,
    /// The cells found so far: (axis key, argument) → the local that holds
    /// the cell, the block it was found in (usable there and in the
    /// branches nested in it, which come later in the text) and its chunk
    /// ([`Layout::top_statements`]: a cell is not reused across chunks).
    cells: BTreeMap<(AxisKey, ValueId), (Ident, Block, usize)>,
}

impl ScalarBody<'_> {
    /// A value as an operand: a constant, or its local (a truth value for
    /// relational and logical ops).
    fn local(&self, value: ValueId) -> Operand {
        let atom = || ident(self.names.get(value).unwrap_or("_")).into_token_stream();
        match *self.graph.node(value) {
            Node::Const(constant) => Operand::number(literal::constant(constant)),
            Node::Unary(op, _) if expr::unary_is_bool(op) => Operand::truth(atom()),
            Node::Binary(op, ..) if expr::binary_is_bool(op) => Operand::truth(atom()),
            _ => Operand::number(atom()),
        }
    }

    /// Whether a local defined in block `defined` is in scope in block `at`.
    fn in_scope(&self, defined: Block, mut at: Block) -> bool {
        loop {
            if at == defined {
                return true;
            }
            match at {
                Block::Top => return false,
                Block::Branch(owner) => at = self.schedule.block(owner),
            }
        }
    }

    /// The statement that computes `value` (`inner`: the statements of the
    /// branch it owns), or `None` for a value without a statement.
    fn statement(
        &mut self,
        value: ValueId,
        inner: Option<Vec<TokenStream>>,
    ) -> Option<TokenStream> {
        let math = self.math;
        let name = ident(self.names.get(value).unwrap_or("_"));
        let statement = match *self.graph.node(value) {
            Node::Input { arg, nz } => {
                let input = ident(&self.ir.inputs[arg].name);
                let nz = Literal::usize_unsuffixed(nz);
                quote!(let #name = #input[#nz];)
            }
            Node::Unary(op, a) => {
                let expression = expr::unary(op, &self.local(a), math);
                quote!(let #name = #expression;)
            }
            Node::Binary(BinaryOp::IfElseZero, c, y) if self.schedule.owns_branch(value) => {
                // A real branch: `y` and everything only it needs are
                // computed only when `c != 0` (emit/schedule.rs).
                let (c, y) = (self.local(c).condition(), self.local(y).value());
                let (zero, inner) = (literal::zero(), inner.unwrap_or_default());
                quote!(let #name = if #c { #(#inner)* #y } else { #zero };)
            }
            Node::Binary(op, a, b) => {
                let expression = expr::binary(op, &self.local(a), &self.local(b), math);
                quote!(let #name = #expression;)
            }
            Node::SinCos(a) => {
                let (sin, cos) = pair_names(self.graph, self.names, value);
                let a = self.local(a).value();
                if math == expr::Math::Own {
                    quote!(let (#sin, #cos) = #a.poly_sin_cos();)
                } else {
                    quote!(let (#sin, #cos) = #a.sin_cos();)
                }
            }
            Node::Lookup(table, ref args) => self.lookup(value, table, args.as_slice()),
            Node::Const(_) | Node::SinCosPart(..) | Node::TablePart(..) => return None,
        };
        Some(statement)
    }

    /// A table lookup. Each axis' cell once per argument: a lookup along an
    /// axis another lookup in scope already located reuses its cell.
    fn lookup(&mut self, value: ValueId, table: usize, args: &[ValueId]) -> TokenStream {
        let names = self.names;
        let (value_name, slope_names) = super::table::part_names(self.graph, value, |part| {
            names
                .get(part)
                .map_or_else(|| Ident::new("_", Span::call_site()), ident)
        });
        let table_spec = &self.graph.tables[table];
        let (block, chunk) = (self.schedule.block(value), self.layout.chunk_of(value));
        let mut finds = Vec::new();
        let mut arguments = Vec::new();
        for (i, &arg) in args.iter().enumerate() {
            let key = (super::table::axis_key(table_spec, i), arg);
            let reuse = self
                .cells
                .get(&key)
                .filter(|(_, defined, c)| *c == chunk && self.in_scope(*defined, block))
                .map(|(name, ..)| name.clone());
            let x = self.local(arg).value();
            let cell = reuse.unwrap_or_else(|| {
                let cell = format_ident!("cell{}_{}", value.0, i);
                let path = super::table::cell_path(table_spec, i);
                finds.push(quote!(let #cell = #path(#x);));
                self.cells.insert(key, (cell.clone(), block, chunk));
                cell
            });
            arguments.push(quote!(#x, #cell));
        }
        let function = super::table::lookup_at_path(table_spec);
        quote! {
            #(#finds)*
            let (#value_name, [#(#slope_names),*]) = #function(#(#arguments),*);
        }
    }

    /// Each output nonzero stored from its value.
    fn output_stores(&self) -> Vec<TokenStream> {
        output_stores(self.ir, self.graph, |output, nz, value| {
            let value = self.local(value).value();
            quote!(#output[#nz] = #value;)
        })
    }
}

/// What an entry of `output` is, for the comment on its store, when
/// `output` is a Jacobian: a matrix whose rows and columns are labelled.
/// derive names the Jacobian of `f` with respect to the input `x` `df_dx`
/// (`dxdot_dx`, `dr_dz`); its rows are labelled as `f`'s, its columns as
/// `x`'s, so entry (`u`, `w`) of `dxdot_dx` is `∂xdot[u]/∂x[w]`. Any other
/// labelled matrix gets `[row, column]`.
fn entry_labels(ir: &Ir, output: &Argument) -> Option<Vec<String>> {
    if output.sparsity.ncol < 2 || output.row_labels.is_empty() || output.col_labels.is_empty() {
        return None;
    }
    let of_and_wrt = output
        .name
        .strip_prefix('d')
        .and_then(|rest| rest.rsplit_once("_d"))
        .filter(|(of, wrt)| !of.is_empty() && ir.inputs.iter().any(|input| input.name == *wrt));
    let labels = output
        .sparsity
        .entries()
        .map(|(row, column)| {
            fn label(labels: &[String], index: u64) -> &str {
                usize::try_from(index)
                    .ok()
                    .and_then(|index| labels.get(index))
                    .map_or("?", String::as_str)
            }
            let (row, column) = (
                label(&output.row_labels, row),
                label(&output.col_labels, column),
            );
            match of_and_wrt {
                Some((of, wrt)) => format!("∂{of}[{row}]/∂{wrt}[{column}]"),
                None => format!("[{row}, {column}]"),
            }
        })
        .collect();
    Some(labels)
}

/// `source` with a trailing comment on every store into a Jacobian output
/// saying which entry it fills (see [`entry_labels`]). prettyplease prints
/// no comments, so they are added to its text: each store is one line,
/// `<output>[<nz>] = <atom>;`, and no other line of the body starts with an
/// output's name.
fn label_jacobian_stores(ir: &Ir, source: &str, ir_file: &str) -> Result<String, CodegenError> {
    let labelled: Vec<(&str, Vec<String>)> = ir
        .outputs
        .iter()
        .filter_map(|output| Some((output.name.as_str(), entry_labels(ir, output)?)))
        .collect();
    if labelled.is_empty() {
        return Ok(source.to_owned());
    }
    let mut annotated = 0;
    let mut text = String::with_capacity(source.len() + source.len() / 4);
    for line in source.lines() {
        text.push_str(line);
        let store = line.trim_start();
        for (name, labels) in &labelled {
            let Some(rest) = store
                .strip_prefix(name)
                .and_then(|rest| rest.strip_prefix('['))
            else {
                continue;
            };
            let Some((nz, assignment)) = rest.split_once(']') else {
                continue;
            };
            if let (Ok(nz), true) = (
                nz.parse::<usize>(),
                assignment.starts_with(" = ") && assignment.ends_with(';'),
            ) {
                if let Some(label) = labels.get(nz) {
                    text.push_str(" // ");
                    text.push_str(label);
                    annotated += 1;
                }
            }
        }
        text.push('\n');
    }
    // The scalar kernel and the batched body store each entry once.
    let expected: usize = 2 * labelled
        .iter()
        .map(|(_, labels)| labels.len())
        .sum::<usize>();
    if annotated != expected {
        return Err(CodegenError::internal(
            ir_file,
            format!("labelled {annotated} of the {expected} Jacobian stores"),
        ));
    }
    syn::parse_file(&text).map_err(|error| {
        CodegenError::internal(ir_file, format!("labelled code does not parse: {error}"))
    })?;
    Ok(text)
}

/// Whether some argument is never read or written (an input none of whose
/// nonzeros is needed, or an argument with no nonzeros at all).
fn has_unused_argument(ir: &Ir, graph: &Graph) -> bool {
    let mut read = vec![false; ir.inputs.len()];
    for (_, node) in graph.nodes() {
        if let Node::Input { arg, .. } = *node {
            read[arg] = true;
        }
    }
    read.contains(&false) || ir.outputs.iter().any(|output| output.sparsity.nnz() == 0)
}

/// `X_NROW`, `X_NCOL`, `X_NNZ`, `X_COLIND`, `X_ROW` and the label constants
/// of one argument.
fn pattern_constants(argument: &Argument) -> TokenStream {
    let prefix = argument.name.to_ascii_uppercase();
    let name = |suffix: &str| format_ident!("{}_{}", prefix, suffix);
    let of = format!("`{}`", argument.name);
    let doc = |text: String| quote!(#[doc = #text]);
    let sparsity = &argument.sparsity;
    let number = |n: u64| Literal::u64_unsuffixed(n);

    let (nrow, ncol, nnz) = (
        number(sparsity.nrow),
        number(sparsity.ncol),
        Literal::usize_unsuffixed(sparsity.nnz()),
    );
    let colind_len = Literal::usize_unsuffixed(sparsity.colind.len());
    let colind = sparsity.colind.iter().map(|&n| number(n));
    let row = sparsity.row.iter().map(|&n| number(n));
    let (nrow_name, ncol_name, nnz_name, colind_name, row_name) = (
        name("NROW"),
        name("NCOL"),
        name("NNZ"),
        name("COLIND"),
        name("ROW"),
    );
    let (nrow_doc, ncol_doc, nnz_doc) = (
        doc(format!(" Number of rows of {of}.")),
        doc(format!(" Number of columns of {of}.")),
        doc(format!(
            " Number of structural nonzeros of {of}: the length of its array."
        )),
    );
    let colind_doc = doc(format!(
        " Column pointers of {of} (CCS): column `j` holds nonzeros `COLIND[j]..COLIND[j + 1]`."
    ));
    let row_doc = doc(format!(" Row of each nonzero of {of} (CCS)."));
    let mut tokens = quote! {
        #nrow_doc
        pub const #nrow_name: usize = #nrow;
        #ncol_doc
        pub const #ncol_name: usize = #ncol;
        #nnz_doc
        pub const #nnz_name: usize = #nnz;
        #colind_doc
        pub const #colind_name: [usize; #colind_len] = [#(#colind),*];
        #row_doc
        pub const #row_name: [usize; #nnz] = [#(#row),*];
    };
    for (labels, suffix, what) in [
        (&argument.row_labels, "ROW_LABELS", "Label of each row"),
        (&argument.row_units, "ROW_UNITS", "Unit of each row"),
        (&argument.col_labels, "COL_LABELS", "Label of each column"),
    ] {
        if !labels.is_empty() {
            let (constant, len, text) = (
                name(suffix),
                Literal::usize_unsuffixed(labels.len()),
                doc(format!(" {what} of {of}.")),
            );
            tokens.extend(quote! {
                #text
                pub const #constant: [&str; #len] = [#(#labels),*];
            });
        }
    }
    tokens
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::op::UnaryOp;

    #[test]
    fn loads_are_hoisted_in_argument_order() {
        let mut graph = Graph::default();
        let b = graph.push(Node::Input { arg: 1, nz: 0 });
        let neg = graph.push(Node::Unary(UnaryOp::Neg, b));
        let a1 = graph.push(Node::Input { arg: 0, nz: 1 });
        let a0 = graph.push(Node::Input { arg: 0, nz: 0 });
        graph.outputs = vec![vec![neg, a0, a1]];
        let schedule = schedule::build(&graph);
        assert_eq!(Layout::new(&graph, &schedule).order(), [a0, a1, b, neg]);
    }

    #[test]
    fn jacobian_entries_are_named_by_what_they_differentiate() {
        let json = r#"{"format": "flightgen-ir", "format_version": 2, "name": "k", "doc": "",
            "inputs": [{"name": "x", "nrow": 2, "ncol": 1, "colind": [0, 2], "row": [0, 1],
                        "row_labels": ["u", "w"]}],
            "outputs": [{"name": "df_dx", "nrow": 2, "ncol": 2, "colind": [0, 1, 3], "row": [1, 0, 1],
                         "row_labels": ["a", "b"], "col_labels": ["u", "w"]},
                        {"name": "dg_dy", "nrow": 1, "ncol": 2, "colind": [0, 1, 2], "row": [0, 0],
                         "row_labels": ["c"], "col_labels": ["u", "w"]},
                        {"name": "df", "nrow": 2, "ncol": 1, "colind": [0, 2], "row": [0, 1],
                         "row_labels": ["a", "b"]}],
            "n_slots": 0, "instructions": []}"#;
        let ir = crate::ir::decode(json, "k.json").unwrap();
        assert_eq!(
            entry_labels(&ir, &ir.outputs[0]).unwrap(),
            ["∂f[b]/∂x[u]", "∂f[a]/∂x[w]", "∂f[b]/∂x[w]"]
        );
        // `y` is not an input: the entries are named by their labels only.
        assert_eq!(
            entry_labels(&ir, &ir.outputs[1]).unwrap(),
            ["[c, u]", "[c, w]"]
        );
        // A column vector is not a Jacobian.
        assert_eq!(entry_labels(&ir, &ir.outputs[2]), None);
    }

    #[test]
    fn pattern_constants_of_an_argument() {
        let argument = Argument {
            name: "m".to_owned(),
            doc: String::new(),
            sparsity: crate::ir::Sparsity {
                nrow: 2,
                ncol: 2,
                colind: vec![0, 1, 2],
                row: vec![1, 0],
            },
            row_labels: Vec::new(),
            row_units: Vec::new(),
            col_labels: vec!["a".to_owned(), "b".to_owned()],
        };
        let file: syn::File = syn::parse2(pattern_constants(&argument)).unwrap();
        let text = prettyplease::unparse(&file);
        assert!(
            text.contains("pub const M_COLIND: [usize; 3] = [0, 1, 2];"),
            "{text}"
        );
        assert!(
            text.contains("pub const M_ROW: [usize; 2] = [1, 0];"),
            "{text}"
        );
        assert!(
            text.contains("pub const M_COL_LABELS: [&str; 2] = [\"a\", \"b\"];"),
            "{text}"
        );
        assert!(!text.contains("M_ROW_LABELS"), "{text}");
    }
}
