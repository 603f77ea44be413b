//! The Rust expression of each op, with CasADi's meaning: the one table from
//! ops to Rust (`op.rs` has their meaning as `f64` arithmetic).
//!
//! Operands are always atoms (a local name, `T::one()`, `T::literal(..)`),
//! so no expression here needs parentheses around its operands. Relational
//! and logical ops yield `bool`, where CasADi's yield 1 or 0: an
//! [`Operand`] knows which it holds, a condition reads a `bool` as it is and
//! a number as `x != 0` (truth follows C, so NaN is true), and a number
//! reads a `bool` through an explicit `if b { T::one() } else { T::zero() }`.

use proc_macro2::TokenStream;
use quote::quote;

use super::literal;
use crate::op::{BinaryOp, UnaryOp};

/// A value as an expression reads it: an atom, and whether it is a `bool`.
#[derive(Clone, Debug)]
pub(crate) struct Operand {
    atom: TokenStream,
    is_bool: bool,
}

impl Operand {
    /// A `T` value.
    pub(crate) fn number(atom: TokenStream) -> Self {
        Operand {
            atom,
            is_bool: false,
        }
    }

    /// A `bool` value.
    pub(crate) fn truth(atom: TokenStream) -> Self {
        Operand {
            atom,
            is_bool: true,
        }
    }

    /// The value as a `T` expression on its own (a `let`, a store, the tail
    /// of a block).
    pub(crate) fn value(&self) -> TokenStream {
        let atom = &self.atom;
        if self.is_bool {
            let (one, zero) = (literal::one(), literal::zero());
            quote!(if #atom { #one } else { #zero })
        } else {
            atom.clone()
        }
    }

    /// The value as an operand of a `T` operation: an atom.
    fn number_atom(&self) -> TokenStream {
        if self.is_bool {
            let value = self.value();
            quote!((#value))
        } else {
            self.atom.clone()
        }
    }

    /// The value as a condition: C's truth (`x != 0`) of a number.
    pub(crate) fn condition(&self) -> TokenStream {
        let atom = &self.atom;
        if self.is_bool {
            atom.clone()
        } else {
            let zero = literal::zero();
            quote!(#atom != #zero)
        }
    }
}

/// Which elementary functions the kernels call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Math {
    /// The standard library's (`libm` without `std`): CasADi's bits.
    Std,
    /// flightgen's own `sin_cos`, `exp`, `pow`, `atan2`, `asin`
    /// (`flightgen::batch::Elementary`), the same bits in the scalar and the
    /// batched kernels, which evaluate them in vector registers: the
    /// `polynomial_elementary` rewrite (`passes/mod.rs`).
    Own,
}

impl Math {
    /// The functions of a kernel generated with or without `--exact`.
    pub(crate) fn new(exact: bool) -> Self {
        if exact {
            Math::Std
        } else {
            Math::Own
        }
    }
}

/// Whether `op` yields a `bool` in the emitted code.
pub(crate) fn unary_is_bool(op: UnaryOp) -> bool {
    op == UnaryOp::Not
}

/// Whether `op` yields a `bool` in the emitted code.
pub(crate) fn binary_is_bool(op: BinaryOp) -> bool {
    use BinaryOp::*;
    matches!(op, Lt | Le | Eq | Ne | And | Or)
}

/// `op(a)`.
pub(crate) fn unary(op: UnaryOp, a: &Operand, math: Math) -> TokenStream {
    if op == UnaryOp::Not {
        return if a.is_bool {
            let a = &a.atom;
            quote!(!#a)
        } else {
            let (a, zero) = (&a.atom, literal::zero());
            quote!(#a == #zero)
        };
    }
    let a = a.number_atom();
    let method = |name: &str| {
        let name = proc_macro2::Ident::new(name, proc_macro2::Span::call_site());
        quote!(#a.#name())
    };
    let (one, zero) = (literal::one(), literal::zero());
    match op {
        UnaryOp::Neg => quote!(-#a),
        // CasADi prints `2.*x`; `x + x` is the same value, exactly.
        UnaryOp::Twice => quote!(#a + #a),
        UnaryOp::Sq => quote!(#a * #a),
        UnaryOp::Inv => quote!(#one / #a),
        UnaryOp::Sqrt => method("sqrt"),
        UnaryOp::Exp if math == Math::Own => method("poly_exp"),
        UnaryOp::Exp => method("exp"),
        UnaryOp::Log => method("ln"),
        UnaryOp::Log1p => method("ln_1p"),
        UnaryOp::Expm1 => method("exp_m1"),
        // A lone sine or cosine (its partner unused): half of flightgen's
        // pair, so that the batched kernels evaluate it in vector registers.
        UnaryOp::Sin if math == Math::Own => quote!(#a.poly_sin_cos().0),
        UnaryOp::Cos if math == Math::Own => quote!(#a.poly_sin_cos().1),
        UnaryOp::Sin => method("sin"),
        UnaryOp::Cos => method("cos"),
        UnaryOp::Tan => method("tan"),
        UnaryOp::Asin if math == Math::Own => method("poly_asin"),
        UnaryOp::Asin => method("asin"),
        UnaryOp::Acos => method("acos"),
        UnaryOp::Atan => method("atan"),
        UnaryOp::Sinh => method("sinh"),
        UnaryOp::Cosh => method("cosh"),
        UnaryOp::Tanh => method("tanh"),
        UnaryOp::Asinh => method("asinh"),
        UnaryOp::Acosh => method("acosh"),
        UnaryOp::Atanh => method("atanh"),
        UnaryOp::Fabs => method("abs"),
        UnaryOp::Floor => method("floor"),
        UnaryOp::Ceil => method("ceil"),
        // `x<0?-1:x>0?1:x`: keeps ±0 and NaN.
        UnaryOp::Sign => {
            let minus_one = literal::constant(crate::ir::Constant::from_f64(-1.0));
            quote! {
                if #a < #zero { #minus_one } else if #a > #zero { #one } else { #a }
            }
        }
        UnaryOp::Not => unreachable!("handled above"),
    }
}

/// `op(a, b)`.
pub(crate) fn binary(op: BinaryOp, a: &Operand, b: &Operand, math: Math) -> TokenStream {
    match op {
        BinaryOp::And => {
            let (a, b) = (a.condition(), b.condition());
            return quote!(#a && #b);
        }
        BinaryOp::Or => {
            let (a, b) = (a.condition(), b.condition());
            return quote!(#a || #b);
        }
        BinaryOp::IfElseZero => {
            let (c, y, zero) = (a.condition(), b.value(), literal::zero());
            return quote!(if #c { #y } else { #zero });
        }
        _ => {}
    }
    let (a, b) = (a.number_atom(), b.number_atom());
    match op {
        BinaryOp::Add => quote!(#a + #b),
        BinaryOp::Sub => quote!(#a - #b),
        BinaryOp::Mul => quote!(#a * #b),
        BinaryOp::Div => quote!(#a / #b),
        BinaryOp::Pow | BinaryOp::ConstPow if math == Math::Own => quote!(#a.poly_pow(#b)),
        BinaryOp::Pow | BinaryOp::ConstPow => quote!(#a.powf(#b)),
        BinaryOp::Atan2 if math == Math::Own => quote!(#a.poly_atan2(#b)),
        BinaryOp::Atan2 => quote!(#a.atan2(#b)),
        BinaryOp::Copysign => quote!(#a.copysign(#b)),
        BinaryOp::Fmin => quote!(#a.min(#b)),
        BinaryOp::Fmax => quote!(#a.max(#b)),
        // Rust's `%` on floats is C's `fmod`.
        BinaryOp::Fmod => quote!(#a % #b),
        BinaryOp::Hypot => quote!(#a.hypot(#b)),
        BinaryOp::Lt => quote!(#a < #b),
        BinaryOp::Le => quote!(#a <= #b),
        BinaryOp::Eq => quote!(#a == #b),
        BinaryOp::Ne => quote!(#a != #b),
        BinaryOp::And | BinaryOp::Or | BinaryOp::IfElseZero => unreachable!("handled above"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn number(tokens: TokenStream) -> Operand {
        Operand::number(tokens)
    }

    /// Every expression must parse as a Rust expression, whatever its
    /// operands hold.
    #[test]
    fn every_op_is_an_expression() {
        let operands = [
            number(quote!(w1)),
            number(quote!(T::literal(-2.0f64))),
            Operand::truth(quote!(w2)),
        ];
        for a in &operands {
            for &op in UnaryOp::ALL {
                for math in [Math::Std, Math::Own] {
                    syn::parse2::<syn::Expr>(unary(op, a, math)).unwrap();
                }
            }
            for b in &operands {
                for &op in BinaryOp::ALL {
                    for math in [Math::Std, Math::Own] {
                        syn::parse2::<syn::Expr>(binary(op, a, b, math)).unwrap();
                    }
                }
            }
        }
    }

    #[test]
    fn casadi_forms() {
        let (a, b) = (number(quote!(a)), number(quote!(b)));
        assert_eq!(unary(UnaryOp::Twice, &a, Math::Std).to_string(), "a + a");
        assert_eq!(
            unary(UnaryOp::Inv, &a, Math::Std).to_string(),
            "T :: one () / a"
        );
        assert_eq!(unary(UnaryOp::Log, &a, Math::Std).to_string(), "a . ln ()");
        assert_eq!(
            binary(BinaryOp::Atan2, &a, &b, Math::Std).to_string(),
            "a . atan2 (b)"
        );
        assert_eq!(
            binary(BinaryOp::Atan2, &a, &b, Math::Own).to_string(),
            "a . poly_atan2 (b)"
        );
        assert_eq!(
            binary(BinaryOp::Fmod, &a, &b, Math::Std).to_string(),
            "a % b"
        );
        assert_eq!(
            binary(BinaryOp::IfElseZero, &a, &b, Math::Std).to_string(),
            "if a != T :: zero () { b } else { T :: zero () }"
        );
    }

    #[test]
    fn conditions_are_bool() {
        let (a, b) = (number(quote!(a)), number(quote!(b)));
        let c = Operand::truth(quote!(c));
        assert_eq!(binary(BinaryOp::Lt, &a, &b, Math::Std).to_string(), "a < b");
        assert_eq!(unary(UnaryOp::Not, &c, Math::Std).to_string(), "! c");
        assert_eq!(
            unary(UnaryOp::Not, &a, Math::Std).to_string(),
            "a == T :: zero ()"
        );
        assert_eq!(
            binary(BinaryOp::And, &c, &a, Math::Std).to_string(),
            "c && a != T :: zero ()"
        );
        assert_eq!(
            binary(BinaryOp::IfElseZero, &c, &b, Math::Std).to_string(),
            "if c { b } else { T :: zero () }"
        );
        // A truth used as a number converts explicitly.
        assert_eq!(
            binary(BinaryOp::Mul, &c, &b, Math::Std).to_string(),
            "(if c { T :: one () } else { T :: zero () }) * b"
        );
        assert_eq!(
            binary(BinaryOp::IfElseZero, &a, &c, Math::Std).to_string(),
            "if a != T :: zero () { if c { T :: one () } else { T :: zero () } } else { T :: zero () }"
        );
    }
}
