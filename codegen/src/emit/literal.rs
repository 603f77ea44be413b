//! Constants as Rust tokens: `T::literal(1.5f64)`, and `T::one()` and
//! `T::zero()` for 1 and +0, so each constant has one spelling whether the
//! IR or the emitter brings it in.
//!
//! Finite constants are written as the shortest decimal that round-trips
//! (Rust's float formatting), plain for moderate magnitudes and in exponent
//! form otherwise, so they are exact and readable. Negative ones get a
//! leading `-` token (`Literal::f64_suffixed` would panic on non-finite
//! values, and literals are never negative in Rust's grammar). Infinities,
//! NaNs (with their payload) and −0 are written as their bits,
//! `f64::from_bits(0x7ff0_0000_0000_0000)`, the only spelling that keeps them
//! exactly.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use crate::ir::Constant;

/// `T::one()`.
pub(crate) fn one() -> TokenStream {
    quote!(T::one())
}

/// `T::zero()`: +0.
pub(crate) fn zero() -> TokenStream {
    quote!(T::zero())
}

/// The expression for `constant` in a kernel generic over `T: Real`.
pub(crate) fn constant(constant: Constant) -> TokenStream {
    let value = constant.value();
    let is_minus_zero = value == 0.0 && value.is_sign_negative();
    if constant.bits() == 1f64.to_bits() {
        return one();
    }
    if constant.bits() == 0f64.to_bits() {
        return zero();
    }
    if value.is_finite() && !is_minus_zero {
        if let Some(magnitude) = decimal(value.abs()) {
            return if value < 0.0 {
                quote!(T::literal(-#magnitude))
            } else {
                quote!(T::literal(#magnitude))
            };
        }
    }
    let bits = hex_bits(constant.bits());
    quote!(T::literal(f64::from_bits(#bits)))
}

/// `magnitude` (finite, non-negative) as an `f64`-suffixed decimal literal,
/// if its text reads back as exactly the same number.
fn decimal(magnitude: f64) -> Option<Literal> {
    let text = if magnitude != 0.0 && !(1e-5..1e16).contains(&magnitude) {
        format!("{magnitude:e}")
    } else {
        let plain = magnitude.to_string();
        if plain.contains('.') {
            plain
        } else {
            plain + ".0"
        }
    };
    if text.parse::<f64>().ok()?.to_bits() != magnitude.to_bits() {
        return None;
    }
    format!("{text}f64").parse().ok()
}

/// `0x7ff8_0000_0000_0000`: the bits in groups of four hex digits.
fn hex_bits(bits: u64) -> Literal {
    let digits = format!("{bits:016x}");
    let groups: Vec<&str> = (0..4)
        .map(|group| &digits[4 * group..4 * group + 4])
        .collect();
    format!("0x{}", groups.join("_"))
        .parse()
        .unwrap_or_else(|_| Literal::u64_suffixed(bits))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(value: f64) -> String {
        constant(Constant::from_f64(value)).to_string()
    }

    #[test]
    fn finite_values_are_decimal() {
        assert_eq!(text(1.5), "T :: literal (1.5f64)");
        assert_eq!(text(-1.5), "T :: literal (- 1.5f64)");
        assert_eq!(text(2.0), "T :: literal (2.0f64)");
        assert_eq!(text(-1.0), "T :: literal (- 1.0f64)");
        assert_eq!(text(0.1), "T :: literal (0.1f64)");
        assert_eq!(text(9.80665), "T :: literal (9.80665f64)");
        assert_eq!(text(1e-5), "T :: literal (0.00001f64)");
        assert_eq!(text(1e-7), "T :: literal (1e-7f64)");
        assert_eq!(text(1e300), "T :: literal (1e300f64)");
        assert_eq!(text(-123456789e20), "T :: literal (- 1.23456789e28f64)");
        assert_eq!(text(5e-324), "T :: literal (5e-324f64)");
        assert_eq!(text(f64::MAX), "T :: literal (1.7976931348623157e308f64)");
        assert_eq!(
            text(std::f64::consts::PI),
            "T :: literal (3.141592653589793f64)"
        );
    }

    #[test]
    fn one_and_zero_have_one_spelling() {
        assert_eq!(text(1.0), "T :: one ()");
        assert_eq!(text(0.0), "T :: zero ()");
        assert_eq!(one().to_string(), "T :: one ()");
        assert_eq!(zero().to_string(), "T :: zero ()");
    }

    #[test]
    fn special_values_are_bits() {
        assert_eq!(
            text(-0.0),
            "T :: literal (f64 :: from_bits (0x8000_0000_0000_0000))"
        );
        assert_eq!(
            text(f64::INFINITY),
            "T :: literal (f64 :: from_bits (0x7ff0_0000_0000_0000))"
        );
        assert_eq!(
            text(f64::NEG_INFINITY),
            "T :: literal (f64 :: from_bits (0xfff0_0000_0000_0000))"
        );
        let payload = Constant::parse_bits("0x7ff800000000beef").unwrap();
        assert_eq!(
            constant(payload).to_string(),
            "T :: literal (f64 :: from_bits (0x7ff8_0000_0000_beef))"
        );
    }

    #[test]
    fn every_decimal_reads_back_exactly() {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        for _ in 0..10_000 {
            // xorshift: spread over all bit patterns, including subnormals.
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let value = f64::from_bits(state);
            if value.is_finite() && value != 0.0 {
                assert!(decimal(value.abs()).is_some(), "{value:e}");
            }
        }
    }
}
