//! The Rust expression of each op, with CasADi's meaning.
//!
//! Operands are always atoms (a local name or a `T::literal(..)` call), so no
//! expression here needs parentheses around its operands. Relational and
//! logical ops yield `T::one()` or `T::zero()`, as CasADi's yield 1 or 0.
//! Truth follows C: a value is true when it is not zero, so NaN is true.

use proc_macro2::TokenStream;
use quote::quote;

use crate::op::{BinaryOp, UnaryOp};

/// `op(a)`.
pub(crate) fn unary(op: UnaryOp, a: &TokenStream) -> TokenStream {
    let method = |name: &str| {
        let name = proc_macro2::Ident::new(name, proc_macro2::Span::call_site());
        quote!(#a.#name())
    };
    match op {
        UnaryOp::Neg => quote!(-#a),
        // CasADi prints `2.*x`; `x + x` is the same value, exactly.
        UnaryOp::Twice => quote!(#a + #a),
        UnaryOp::Sq => quote!(#a * #a),
        UnaryOp::Inv => quote!(T::one() / #a),
        UnaryOp::Sqrt => method("sqrt"),
        UnaryOp::Exp => method("exp"),
        UnaryOp::Log => method("ln"),
        UnaryOp::Log1p => method("ln_1p"),
        UnaryOp::Expm1 => method("exp_m1"),
        UnaryOp::Sin => method("sin"),
        UnaryOp::Cos => method("cos"),
        UnaryOp::Tan => method("tan"),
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
        UnaryOp::Sign => quote! {
            if #a < T::zero() { -T::one() } else if #a > T::zero() { T::one() } else { #a }
        },
        UnaryOp::Not => quote!(if #a == T::zero() { T::one() } else { T::zero() }),
    }
}

/// `op(a, b)`.
pub(crate) fn binary(op: BinaryOp, a: &TokenStream, b: &TokenStream) -> TokenStream {
    let truth = |condition: TokenStream| quote!(if #condition { T::one() } else { T::zero() });
    match op {
        BinaryOp::Add => quote!(#a + #b),
        BinaryOp::Sub => quote!(#a - #b),
        BinaryOp::Mul => quote!(#a * #b),
        BinaryOp::Div => quote!(#a / #b),
        BinaryOp::Pow | BinaryOp::ConstPow => quote!(#a.powf(#b)),
        BinaryOp::Atan2 => quote!(#a.atan2(#b)),
        BinaryOp::Copysign => quote!(#a.copysign(#b)),
        BinaryOp::Fmin => quote!(#a.min(#b)),
        BinaryOp::Fmax => quote!(#a.max(#b)),
        // Rust's `%` on floats is C's `fmod`.
        BinaryOp::Fmod => quote!(#a % #b),
        BinaryOp::Hypot => quote!(#a.hypot(#b)),
        BinaryOp::Lt => truth(quote!(#a < #b)),
        BinaryOp::Le => truth(quote!(#a <= #b)),
        BinaryOp::Eq => truth(quote!(#a == #b)),
        BinaryOp::Ne => truth(quote!(#a != #b)),
        BinaryOp::And => truth(quote!(#a != T::zero() && #b != T::zero())),
        BinaryOp::Or => truth(quote!(#a != T::zero() || #b != T::zero())),
        BinaryOp::IfElseZero => quote!(if #a != T::zero() { #b } else { T::zero() }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every expression must parse as a Rust expression.
    #[test]
    fn every_op_is_an_expression() {
        let (a, b) = (quote!(w1), quote!(T::literal(-2.0f64)));
        for &op in UnaryOp::ALL {
            syn::parse2::<syn::Expr>(unary(op, &a)).unwrap();
            syn::parse2::<syn::Expr>(unary(op, &b)).unwrap();
        }
        for &op in BinaryOp::ALL {
            syn::parse2::<syn::Expr>(binary(op, &a, &b)).unwrap();
            syn::parse2::<syn::Expr>(binary(op, &b, &a)).unwrap();
        }
    }

    #[test]
    fn casadi_forms() {
        let (a, b) = (quote!(a), quote!(b));
        assert_eq!(unary(UnaryOp::Twice, &a).to_string(), "a + a");
        assert_eq!(unary(UnaryOp::Inv, &a).to_string(), "T :: one () / a");
        assert_eq!(unary(UnaryOp::Log, &a).to_string(), "a . ln ()");
        assert_eq!(binary(BinaryOp::Atan2, &a, &b).to_string(), "a . atan2 (b)");
        assert_eq!(binary(BinaryOp::Fmod, &a, &b).to_string(), "a % b");
        assert_eq!(
            binary(BinaryOp::IfElseZero, &a, &b).to_string(),
            "if a != T :: zero () { b } else { T :: zero () }"
        );
    }
}
