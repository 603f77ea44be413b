//! The batched twin of a kernel: the same graph, the same schedule and the
//! same names, each value a `Lanes<T, N>` (N independent points) instead of
//! a `T` (ARCHITECTURE.md, "Batched kernels").
//!
//! Each op is the scalar kernel's op in every lane: `+ - * /` on `Lanes`,
//! every other op the scalar expression of `expr.rs` applied lane by lane
//! (`map`, `zip`), so each lane computes the scalar kernel's bits. Relational
//! and logical ops yield a `Mask`; `if_else_zero` is a per-lane select. Where
//! the scalar kernel has a real branch (`schedule.rs`), the batched one
//! computes the branch for every lane when some lane takes it, then selects:
//! lanes that do not take it compute values nobody reads, which cannot reach
//! another lane. Table lookups call the scalar lookup once per lane.
//!
//! Three functions: `<k>_batch` (public) chooses, once per call, between
//! `<k>_batch_avx2` (the body compiled with AVX2 and FMA, on x86-64 when the
//! CPU has them) and the body as the target builds it, `<k>_batch_lanes`.

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote, ToTokens};

use super::expr::{self, Operand};
use super::kernel::Layout;
use super::literal;
use super::names::LocalNames;
use super::schedule::{Block, Schedule};
use crate::graph::{Graph, Node, ValueId};
use crate::ir::Ir;
use crate::op::{BinaryOp, UnaryOp};

/// A value as a batched expression reads it: an atom, and whether it is a
/// `Mask` (else `Lanes`).
struct Batched {
    atom: TokenStream,
    is_mask: bool,
}

/// What the emitted code spells `Lanes::splat(T::zero())` and friends.
struct Spelling {
    lanes: TokenStream,
}

impl Spelling {
    fn splat(&self, scalar: TokenStream) -> TokenStream {
        let lanes = &self.lanes;
        quote!(#lanes::splat(#scalar))
    }

    /// The operand as `Lanes`.
    fn value(&self, operand: &Batched) -> TokenStream {
        let atom = &operand.atom;
        if operand.is_mask {
            let (one, zero) = (self.splat(literal::one()), self.splat(literal::zero()));
            quote!(#atom.select(#one, #zero))
        } else {
            atom.clone()
        }
    }

    /// The operand as an atom of a `Lanes` operation.
    fn number_atom(&self, operand: &Batched) -> TokenStream {
        let value = self.value(operand);
        if operand.is_mask {
            quote!((#value))
        } else {
            value
        }
    }

    /// The operand as a `Mask`: C's truth (`x != 0`) of a number.
    fn condition(&self, operand: &Batched) -> TokenStream {
        let atom = &operand.atom;
        if operand.is_mask {
            atom.clone()
        } else {
            let zero = self.splat(literal::zero());
            quote!(#atom.test(#zero, |a, b| a != b))
        }
    }

    fn unary(&self, op: UnaryOp, a: &Batched) -> TokenStream {
        if op == UnaryOp::Not {
            return if a.is_mask {
                let a = &a.atom;
                quote!(!#a)
            } else {
                let (a, zero) = (&a.atom, self.splat(literal::zero()));
                quote!(#a.test(#zero, |a, b| a == b))
            };
        }
        let a = self.number_atom(a);
        match op {
            UnaryOp::Neg => quote!(-#a),
            UnaryOp::Twice => quote!(#a + #a),
            UnaryOp::Sq => quote!(#a * #a),
            UnaryOp::Inv => {
                let one = self.splat(literal::one());
                quote!(#one / #a)
            }
            _ => {
                let scalar = expr::unary(op, &Operand::number(quote!(a)));
                quote!(#a.map(|a| #scalar))
            }
        }
    }

    fn binary(&self, op: BinaryOp, a: &Batched, b: &Batched) -> TokenStream {
        match op {
            BinaryOp::And => {
                let (a, b) = (self.condition(a), self.condition(b));
                return quote!(#a & #b);
            }
            BinaryOp::Or => {
                let (a, b) = (self.condition(a), self.condition(b));
                return quote!(#a | #b);
            }
            BinaryOp::IfElseZero => {
                let (c, y, zero) = (
                    self.condition(a),
                    self.value(b),
                    self.splat(literal::zero()),
                );
                return quote!(#c.select(#y, #zero));
            }
            _ => {}
        }
        let (a, b) = (self.number_atom(a), self.number_atom(b));
        match op {
            BinaryOp::Add => quote!(#a + #b),
            BinaryOp::Sub => quote!(#a - #b),
            BinaryOp::Mul => quote!(#a * #b),
            BinaryOp::Div => quote!(#a / #b),
            BinaryOp::Lt => quote!(#a.test(#b, |a, b| a < b)),
            BinaryOp::Le => quote!(#a.test(#b, |a, b| a <= b)),
            BinaryOp::Eq => quote!(#a.test(#b, |a, b| a == b)),
            BinaryOp::Ne => quote!(#a.test(#b, |a, b| a != b)),
            _ => {
                let scalar =
                    expr::binary(op, &Operand::number(quote!(a)), &Operand::number(quote!(b)));
                quote!(#a.zip(#b, |a, b| #scalar))
            }
        }
    }
}

/// The three functions of the batched kernel of `ir`, for the module that
/// holds its scalar kernel (same locals, tables and schedule).
pub(super) fn batched_functions(
    ir: &Ir,
    graph: &Graph,
    schedule: &Schedule,
    layout: &Layout,
    names: &LocalNames,
    runtime: &syn::Path,
) -> TokenStream {
    let spelling = Spelling {
        lanes: quote!(#runtime::Lanes),
    };
    let lanes = &spelling.lanes;
    let local = |value: ValueId| -> Batched {
        let atom = || ident(names.get(value).unwrap_or("_")).into_token_stream();
        match *graph.node(value) {
            Node::Const(constant) => Batched {
                atom: spelling.splat(literal::constant(constant)),
                is_mask: false,
            },
            Node::Unary(op, _) if expr::unary_is_bool(op) => Batched {
                atom: atom(),
                is_mask: true,
            },
            Node::Binary(op, ..) if expr::binary_is_bool(op) => Batched {
                atom: atom(),
                is_mask: true,
            },
            _ => Batched {
                atom: atom(),
                is_mask: false,
            },
        }
    };

    let mut statements = layout.statements(Block::Top, &mut |value, inner| {
        let name = ident(names.get(value).unwrap_or("_"));
        let statement = match *graph.node(value) {
            Node::Input { arg, nz } => {
                let input = ident(&ir.inputs[arg].name);
                let nz = Literal::usize_unsuffixed(nz);
                quote!(let #name = #lanes(#input[#nz]);)
            }
            Node::Unary(op, a) => {
                let expression = spelling.unary(op, &local(a));
                quote!(let #name = #expression;)
            }
            Node::Binary(BinaryOp::IfElseZero, c, y) if schedule.owns_branch(value) => {
                // The branch is computed for every lane when some lane
                // takes it; the select keeps it only in those lanes.
                let c = spelling.condition(&local(c));
                let y = spelling.value(&local(y));
                let zero = spelling.splat(literal::zero());
                let inner = inner.unwrap_or_default();
                quote! {
                    let #name = if #c.any() { #(#inner)* #c.select(#y, #zero) } else { #zero };
                }
            }
            Node::Binary(op, a, b) => {
                let expression = spelling.binary(op, &local(a), &local(b));
                quote!(let #name = #expression;)
            }
            Node::SinCos(a) => {
                let (sin, cos) = super::kernel::pair_names(graph, names, value);
                let a = spelling.value(&local(a));
                quote!(let (#sin, #cos) = #a.sin_cos();)
            }
            Node::Lookup(table, args) => {
                let (value_name, slope_names) = super::table::part_names(graph, value, |part| {
                    names
                        .get(part)
                        .map_or_else(|| Ident::new("_", Span::call_site()), ident)
                });
                let function = super::table::function_path(&graph.tables[table]);
                let args: Vec<TokenStream> = args
                    .as_slice()
                    .iter()
                    .map(|&a| spelling.value(&local(a)))
                    .collect();
                let params: Vec<Ident> = (0..args.len()).map(|i| format_ident!("a{}", i)).collect();
                quote! {
                    let (#value_name, [#(#slope_names),*]) =
                        #lanes::lookup([#(#args),*], |[#(#params),*]| #function(#(#params),*));
                }
            }
            Node::Const(_) | Node::SinCosPart(..) | Node::TablePart(..) => return None,
        };
        Some(statement)
    });
    for (output, values) in ir.outputs.iter().zip(&graph.outputs) {
        let output_name = ident(&output.name);
        for (nz, &value) in values.iter().enumerate() {
            let nz = Literal::usize_unsuffixed(nz);
            let value = spelling.number_atom(&local(value));
            statements.push(quote!(#output_name[#nz] = #value.0;));
        }
    }

    let parameters: Vec<TokenStream> = ir
        .inputs
        .iter()
        .map(|input| {
            let (name, nnz) = (
                ident(&input.name),
                Literal::usize_unsuffixed(input.sparsity.nnz()),
            );
            quote!(#name: &[[T; N]; #nnz])
        })
        .chain(ir.outputs.iter().map(|output| {
            let (name, nnz) = (
                ident(&output.name),
                Literal::usize_unsuffixed(output.sparsity.nnz()),
            );
            quote!(#name: &mut [[T; N]; #nnz])
        }))
        .collect();
    let arguments: Vec<Ident> = ir
        .inputs
        .iter()
        .chain(&ir.outputs)
        .map(|argument| ident(&argument.name))
        .collect();

    let scalar = &ir.name;
    let public = format_ident!("{}_batch", scalar);
    let avx2 = format_ident!("{}_batch_avx2", scalar);
    let body = format_ident!("{}_batch_lanes", scalar);
    let doc = [
        format!(
            " [`{scalar}`] at `N` independent points at once (N = 4 for `f64`, 8 for `f32` fill an AVX2 register)."
        ),
        String::new(),
        " Structure of arrays: nonzero `i` of point `j` is `x[i][j]`. Each lane computes".to_owned(),
        format!(" exactly what [`{scalar}`] computes at that point, bit for bit; lanes never"),
        " interact (conditions are per-lane masks, lookups fetch per lane, a NaN stays in its lane).".to_owned(),
        " Uses AVX2 when the CPU has it (detected at run time with `std`), portable code otherwise.".to_owned(),
    ];
    let doc = doc.iter().map(|line| quote!(#[doc = #line]));
    let avx2_doc =
        " The body compiled with AVX2 and FMA enabled; called only when the CPU has both.";
    let body_doc = " The body of the batched kernel, inlined into each instruction-set copy.";
    quote! {
        #(#doc)*
        #[inline]
        pub fn #public<T: #runtime::Real, const N: usize>(#(#parameters),*) {
            #[cfg(target_arch = "x86_64")]
            {
                if #runtime::avx2_available() {
                    unsafe { #avx2(#(#arguments),*) };
                    return;
                }
            }
            #body(#(#arguments),*);
        }

        #[doc = #avx2_doc]
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = "avx2,fma")]
        fn #avx2<T: #runtime::Real, const N: usize>(#(#parameters),*) {
            #body(#(#arguments),*);
        }

        #[doc = #body_doc]
        #[inline(always)]
        fn #body<T: #runtime::Real, const N: usize>(#(#parameters),*) {
            #(#statements)*
        }
    }
}

/// An identifier that codegen has made sure is valid.
fn ident(name: &str) -> Ident {
    Ident::new(name, Span::call_site())
}
