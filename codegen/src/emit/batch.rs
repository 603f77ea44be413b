//! The batched twin of a kernel: the same graph, the same schedule and the
//! same names, each value an `L: Lane<T, N>` (N independent points) instead
//! of a `T` (ARCHITECTURE.md, "Batched kernels").
//!
//! Each op computes the scalar kernel's bits in every lane: `+ - * /`,
//! `sqrt` and flightgen's own `sin_cos`, `exp`, `pow`, `atan2` and `asin`
//! (`L::poly_atan2`, the same code as the scalar kernel's `poly_atan2`) as
//! lane operations, every other
//! op the scalar expression of `expr.rs` applied lane by lane (`L::map`,
//! `L::zip`). Relational and logical ops yield a mask; `if_else_zero` is a
//! blend (`L::select`). Where
//! the scalar kernel has a real branch (`schedule.rs`), the batched one
//! computes the branch for every lane when some lane takes it, then selects:
//! lanes that do not take it compute values nobody reads, which cannot reach
//! another lane. Table lookups call the scalar lookup once per lane.
//!
//! The body, `<k>_batch_lanes`, is generic over its lane type `L`
//! (`flightgen::Lane`), every op an associated function of `L`. `<k>_batch`
//! (public) chooses, once per call: on x86-64 with AVX2 and FMA, the body on
//! `F64x4` registers for `f64 × 4`, on `F32x8` for `f32 × 8`, or on arrays
//! compiled with AVX2 for other shapes; otherwise `<k>_batch_portable`
//! (public), the body on arrays as the target builds it.

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote, ToTokens};

use super::expr::{self, Math, Operand};
use super::ident;
use super::layout::{output_stores, pair_names, Layout};
use super::literal;
use super::names::LocalNames;
use super::schedule::Schedule;
use super::BATCHED_FEATURE;
use crate::graph::{Graph, Node, ValueId};
use crate::ir::Ir;
use crate::op::{BinaryOp, UnaryOp};

/// A value as a batched expression reads it: an atom, and whether it is a
/// `Mask` (else `Lanes`).
struct Batched {
    atom: TokenStream,
    is_mask: bool,
}

/// What the emitted code spells the lane operations: associated functions
/// of the body's lane type `L` (`L::splat(..)`, `L::less(a, b)`), so the
/// body is the same text for every lane type.
struct Spelling {
    math: Math,
}

impl Spelling {
    fn splat(&self, scalar: TokenStream) -> TokenStream {
        quote!(L::splat(#scalar))
    }

    /// The operand as `L`.
    fn value(&self, operand: &Batched) -> TokenStream {
        let atom = &operand.atom;
        if operand.is_mask {
            let (one, zero) = (self.splat(literal::one()), self.splat(literal::zero()));
            quote!(L::select(#atom, #one, #zero))
        } else {
            atom.clone()
        }
    }

    /// The operand as an atom of an `L` operation.
    fn number_atom(&self, operand: &Batched) -> TokenStream {
        let value = self.value(operand);
        if operand.is_mask {
            quote!((#value))
        } else {
            value
        }
    }

    /// The operand as a mask: C's truth (`x != 0`) of a number.
    fn condition(&self, operand: &Batched) -> TokenStream {
        let atom = &operand.atom;
        if operand.is_mask {
            atom.clone()
        } else {
            let zero = self.splat(literal::zero());
            quote!(L::not_equal(#atom, #zero))
        }
    }

    fn unary(&self, op: UnaryOp, a: &Batched) -> TokenStream {
        if op == UnaryOp::Not {
            return if a.is_mask {
                let a = &a.atom;
                quote!(L::not(#a))
            } else {
                let (a, zero) = (&a.atom, self.splat(literal::zero()));
                quote!(L::equal(#a, #zero))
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
            // Correctly rounded in every instruction set: the scalar bits.
            UnaryOp::Sqrt => quote!(L::sqrt(#a)),
            // flightgen's own functions, in vector registers where `L` is one.
            UnaryOp::Asin if self.math == Math::Own => quote!(L::poly_asin(#a)),
            UnaryOp::Exp if self.math == Math::Own => quote!(L::poly_exp(#a)),
            UnaryOp::Sin if self.math == Math::Own => quote!(L::poly_sin_cos(#a).0),
            UnaryOp::Cos if self.math == Math::Own => quote!(L::poly_sin_cos(#a).1),
            _ => {
                let scalar = expr::unary(op, &Operand::number(quote!(a)), self.math);
                quote!(L::map(#a, |a| #scalar))
            }
        }
    }

    fn binary(&self, op: BinaryOp, a: &Batched, b: &Batched) -> TokenStream {
        match op {
            BinaryOp::And => {
                let (a, b) = (self.condition(a), self.condition(b));
                return quote!(L::and(#a, #b));
            }
            BinaryOp::Or => {
                let (a, b) = (self.condition(a), self.condition(b));
                return quote!(L::or(#a, #b));
            }
            BinaryOp::IfElseZero => {
                let (c, y, zero) = (
                    self.condition(a),
                    self.value(b),
                    self.splat(literal::zero()),
                );
                return quote!(L::select(#c, #y, #zero));
            }
            _ => {}
        }
        let (a, b) = (self.number_atom(a), self.number_atom(b));
        match op {
            BinaryOp::Add => quote!(#a + #b),
            BinaryOp::Sub => quote!(#a - #b),
            BinaryOp::Mul => quote!(#a * #b),
            BinaryOp::Div => quote!(#a / #b),
            BinaryOp::Lt => quote!(L::less(#a, #b)),
            BinaryOp::Le => quote!(L::less_eq(#a, #b)),
            BinaryOp::Eq => quote!(L::equal(#a, #b)),
            BinaryOp::Ne => quote!(L::not_equal(#a, #b)),
            BinaryOp::Atan2 if self.math == Math::Own => quote!(L::poly_atan2(#a, #b)),
            BinaryOp::Pow | BinaryOp::ConstPow if self.math == Math::Own => {
                quote!(L::poly_pow(#a, #b))
            }
            _ => {
                let scalar = expr::binary(
                    op,
                    &Operand::number(quote!(a)),
                    &Operand::number(quote!(b)),
                    self.math,
                );
                quote!(L::zip(#a, #b, |a, b| #scalar))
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
    math: Math,
) -> TokenStream {
    let body = Body {
        ir,
        graph,
        schedule,
        names,
        spelling: Spelling { math },
    };
    let mut statements = layout.top_statements(graph, names, &mut |value, inner| {
        body.statement(value, inner)
    });
    statements.extend(body.output_stores());
    copies(ir, runtime, &statements)
}

/// The batched body's statements, from the scalar kernel's graph, schedule
/// and names.
struct Body<'a> {
    ir: &'a Ir,
    graph: &'a Graph,
    schedule: &'a Schedule,
    names: &'a LocalNames,
    spelling: Spelling,
}

impl Body<'_> {
    /// A value as an operand: a splatted constant, or its local (a mask for
    /// relational and logical ops).
    fn local(&self, value: ValueId) -> Batched {
        let atom = || ident(self.names.get(value).unwrap_or("_")).into_token_stream();
        let (atom, is_mask) = match *self.graph.node(value) {
            Node::Const(constant) => (self.spelling.splat(literal::constant(constant)), false),
            Node::Unary(op, _) if expr::unary_is_bool(op) => (atom(), true),
            Node::Binary(op, ..) if expr::binary_is_bool(op) => (atom(), true),
            _ => (atom(), false),
        };
        Batched { atom, is_mask }
    }

    /// The statement that computes `value` (`inner`: the statements of the
    /// branch it owns), or `None` for a value without a statement.
    fn statement(&self, value: ValueId, inner: Option<Vec<TokenStream>>) -> Option<TokenStream> {
        let (graph, spelling) = (self.graph, &self.spelling);
        let name = ident(self.names.get(value).unwrap_or("_"));
        let statement = match *graph.node(value) {
            Node::Input { arg, nz } => {
                let input = ident(&self.ir.inputs[arg].name);
                let nz = Literal::usize_unsuffixed(nz);
                quote!(let #name = L::load(&#input[#nz]);)
            }
            Node::Unary(op, a) => {
                let expression = spelling.unary(op, &self.local(a));
                quote!(let #name = #expression;)
            }
            Node::Binary(BinaryOp::IfElseZero, c, y) if self.schedule.owns_branch(value) => {
                // The branch is computed for every lane when some lane
                // takes it; the select keeps it only in those lanes.
                let c = spelling.condition(&self.local(c));
                let y = spelling.value(&self.local(y));
                let zero = spelling.splat(literal::zero());
                let inner = inner.unwrap_or_default();
                quote! {
                    let #name = if L::any(#c) { #(#inner)* L::select(#c, #y, #zero) } else { #zero };
                }
            }
            Node::Binary(op, a, b) => {
                let expression = spelling.binary(op, &self.local(a), &self.local(b));
                quote!(let #name = #expression;)
            }
            Node::SinCos(a) => self.sin_cos(value, a),
            Node::Lookup(table, ref args) => self.lookup(value, table, args.as_slice()),
            Node::Const(_) | Node::SinCosPart(..) | Node::TablePart(..) => return None,
        };
        Some(statement)
    }

    fn sin_cos(&self, value: ValueId, a: ValueId) -> TokenStream {
        let (sin, cos) = pair_names(self.graph, self.names, value);
        let a = self.spelling.value(&self.local(a));
        if self.spelling.math == Math::Own {
            quote!(let (#sin, #cos) = L::poly_sin_cos(#a);)
        } else {
            quote!(let (#sin, #cos) = L::sin_cos(#a);)
        }
    }

    /// A table lookup: the scalar lookup once per lane.
    fn lookup(&self, value: ValueId, table: usize, args: &[ValueId]) -> TokenStream {
        let (value_name, slope_names) = super::table::part_names(self.graph, value, |part| {
            self.names
                .get(part)
                .map_or_else(|| Ident::new("_", Span::call_site()), ident)
        });
        let function = super::table::function_path(&self.graph.tables[table]);
        let args: Vec<TokenStream> = args
            .iter()
            .map(|&a| self.spelling.value(&self.local(a)))
            .collect();
        let params: Vec<Ident> = (0..args.len()).map(|i| format_ident!("a{}", i)).collect();
        quote! {
            let (#value_name, [#(#slope_names),*]) =
                L::lookup([#(#args),*], |[#(#params),*]| #function(#(#params),*));
        }
    }

    /// Each output nonzero stored from its value.
    fn output_stores(&self) -> Vec<TokenStream> {
        output_stores(self.ir, self.graph, |output, nz, value| {
            let value = self.spelling.number_atom(&self.local(value));
            quote!(#output[#nz] = L::to_array(#value);)
        })
    }
}

/// Every argument of `ir` (inputs, then outputs) with whether it is an output.
fn arguments_of(ir: &Ir) -> impl Iterator<Item = (&crate::ir::Argument, bool)> {
    ir.inputs
        .iter()
        .map(|input| (input, false))
        .chain(ir.outputs.iter().map(|output| (output, true)))
}

/// The parameters at lane shape `[[t; n]; NNZ]`: the generic `[[T; N]; NNZ]`,
/// or one register's, `&[[f64; 4]; NNZ]`.
fn parameters_at(ir: &Ir, t: TokenStream, n: TokenStream) -> Vec<TokenStream> {
    arguments_of(ir)
        .map(|(argument, output)| {
            let (name, nnz) = (
                ident(&argument.name),
                Literal::usize_unsuffixed(argument.sparsity.nnz()),
            );
            let reference = if output { quote!(&mut) } else { quote!(&) };
            quote!(#name: #reference [[#t; #n]; #nnz])
        })
        .collect()
}

/// [`parameters_at`] the generic shape.
fn generic_parameters(ir: &Ir) -> Vec<TokenStream> {
    parameters_at(ir, quote!(T), quote!(N))
}

/// Each argument reinterpreted at that shape, once the caller has checked
/// that `[T; N]` is `[t; n]`.
fn recast_arguments(ir: &Ir, t: TokenStream, n: usize) -> Vec<TokenStream> {
    let n = Literal::usize_unsuffixed(n);
    arguments_of(ir)
        .map(|(argument, output)| {
            let (name, nnz) = (
                ident(&argument.name),
                Literal::usize_unsuffixed(argument.sparsity.nnz()),
            );
            if output {
                quote!(&mut *(#name as *mut [[T; N]; #nnz] as *mut [[#t; #n]; #nnz]))
            } else {
                quote!(&*(#name as *const [[T; N]; #nnz] as *const [[#t; #n]; #nnz]))
            }
        })
        .collect()
}

/// The public kernel's documentation.
fn public_doc(scalar: &str, portable: &Ident) -> [String; 7] {
    [
        format!(
            " [`{scalar}`] at `N` independent points at once (N = 4 for `f64`, 8 for `f32` fill an AVX2 register)."
        ),
        String::new(),
        " Structure of arrays: nonzero `i` of point `j` is `x[i][j]`. Each lane computes".to_owned(),
        format!(" exactly what [`{scalar}`] computes at that point, bit for bit; lanes never"),
        " interact (conditions are per-lane masks, lookups fetch per lane, a NaN stays in its lane).".to_owned(),
        " Runs in AVX registers when the CPU has AVX2 (detected at run time with `std`),".to_owned(),
        format!(" portable code ([`{portable}`]) otherwise."),
    ]
}

/// The names of a batched kernel's copies.
struct Copies {
    public: Ident,
    portable: Ident,
    avx2: Ident,
    f64x4: Ident,
    f32x8: Ident,
    body: Ident,
}

impl Copies {
    fn of(scalar: &str) -> Self {
        Copies {
            public: format_ident!("{}_batch", scalar),
            portable: format_ident!("{}_batch_portable", scalar),
            avx2: format_ident!("{}_batch_avx2", scalar),
            f64x4: format_ident!("{}_batch_f64x4", scalar),
            f32x8: format_ident!("{}_batch_f32x8", scalar),
            body: format_ident!("{}_batch_lanes", scalar),
        }
    }
}

/// `#[cfg(feature = "batched")]` for a kernel behind a feature, else nothing.
fn feature_gate(ir: &Ir) -> TokenStream {
    match ir.cargo_feature {
        Some(_) => quote!(#[cfg(feature = #BATCHED_FEATURE)]),
        None => TokenStream::new(),
    }
}

/// The public kernel: on x86-64 with AVX2 and FMA the copy for the lane
/// shape, else the portable copy.
fn dispatcher(ir: &Ir, runtime: &syn::Path, copies: &Copies) -> TokenStream {
    let parameters = generic_parameters(ir);
    let arguments: Vec<Ident> = arguments_of(ir).map(|(a, _)| ident(&a.name)).collect();
    let Copies {
        public,
        portable,
        avx2,
        f64x4,
        f32x8,
        ..
    } = copies;
    let f64x4_arguments = recast_arguments(ir, quote!(f64), 4);
    let f32x8_arguments = recast_arguments(ir, quote!(f32), 8);
    let doc = public_doc(&ir.name, portable);
    let doc = doc.iter().map(|line| quote!(#[doc = #line]));
    quote! {
        #(#doc)*
        #[inline]
        pub fn #public<T: #runtime::Real, const N: usize>(#(#parameters),*) {
            #[cfg(target_arch = "x86_64")]
            {
                if #runtime::avx2_available() {
                    if #runtime::batch::lanes_are::<T, f64, N, 4>() {
                        // SAFETY: `[T; N]` is `[f64; 4]`, so each cast keeps the
                        // type and the borrow; the CPU has AVX2 and FMA.
                        unsafe { #f64x4(#(#f64x4_arguments),*) };
                    } else if #runtime::batch::lanes_are::<T, f32, N, 8>() {
                        // SAFETY: as above, with `[f32; 8]`.
                        unsafe { #f32x8(#(#f32x8_arguments),*) };
                    } else {
                        // SAFETY: the CPU has AVX2 and FMA.
                        unsafe { #avx2(#(#arguments),*) };
                    }
                    return;
                }
            }
            #portable(#(#arguments),*);
        }
    }
}

/// The copies of the body `statements`: the public dispatcher, the portable
/// copy, and the AVX2 copies (arrays, `F64x4`, `F32x8`).
fn copies(ir: &Ir, runtime: &syn::Path, statements: &[TokenStream]) -> TokenStream {
    let parameters = generic_parameters(ir);
    let arguments: Vec<Ident> = arguments_of(ir).map(|(a, _)| ident(&a.name)).collect();
    let copies = Copies::of(&ir.name);
    let dispatcher = dispatcher(ir, runtime, &copies);
    let Copies {
        public,
        portable,
        avx2,
        f64x4,
        f32x8,
        body,
    } = &copies;
    let f64x4_parameters = parameters_at(ir, quote!(f64), quote!(4));
    let f32x8_parameters = parameters_at(ir, quote!(f32), quote!(8));
    let portable_doc = format!(
        " [`{public}`] in its portable copy, on any CPU: the lanes as arrays (`Lanes<T, N>`)."
    );
    let avx2_doc =
        " The portable body compiled with AVX2 and FMA enabled, for shapes without a register type.";
    let f64x4_doc = " The body on `F64x4` registers; called only when the CPU has AVX2 and FMA.";
    let f32x8_doc = " The body on `F32x8` registers; called only when the CPU has AVX2 and FMA.";
    let body_doc = " The body of the batched kernel, inlined into each copy with its lane type.";
    let gate = feature_gate(ir);
    quote! {
        #gate
        #dispatcher

        #gate
        #[doc = #portable_doc]
        #[inline]
        pub fn #portable<T: #runtime::Real, const N: usize>(#(#parameters),*) {
            #body::<T, N, #runtime::Lanes<T, N>>(#(#arguments),*);
        }

        #[doc = #avx2_doc]
        #gate
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = "avx2,fma")]
        fn #avx2<T: #runtime::Real, const N: usize>(#(#parameters),*) {
            #body::<T, N, #runtime::Lanes<T, N>>(#(#arguments),*);
        }

        #[doc = #f64x4_doc]
        #gate
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = "avx2,fma")]
        fn #f64x4(#(#f64x4_parameters),*) {
            #body::<f64, 4, #runtime::batch::F64x4>(#(#arguments),*);
        }

        #[doc = #f32x8_doc]
        #gate
        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = "avx2,fma")]
        fn #f32x8(#(#f32x8_parameters),*) {
            #body::<f32, 8, #runtime::batch::F32x8>(#(#arguments),*);
        }

        #gate
        #[doc = #body_doc]
        #[inline(always)]
        fn #body<T: #runtime::Real, const N: usize, L: #runtime::Lane<T, N>>(#(#parameters),*) {
            #(#statements)*
        }
    }
}
