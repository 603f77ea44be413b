//! IEEE-754 binary64 constants, carried by their bit pattern.
//!
//! The IR's `bits` field is authoritative: NaN payloads, infinities and −0
//! must survive, and bits compare exactly where floats do not (NaN ≠ NaN,
//! −0 = +0). So constants are stored, compared and value-numbered as bits.

use std::fmt;

/// A binary64 constant, as its bit pattern.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) struct Constant(u64);

impl Constant {
    /// The constant with this value (and these bits).
    pub(crate) fn from_f64(value: f64) -> Self {
        Constant(value.to_bits())
    }

    /// The constant's value.
    pub(crate) fn value(self) -> f64 {
        f64::from_bits(self.0)
    }

    /// The bit pattern.
    pub(crate) fn bits(self) -> u64 {
        self.0
    }

    /// Parses the IR's `bits` syntax: `0x` and exactly 16 hex digits.
    pub(crate) fn parse_bits(text: &str) -> Option<Self> {
        let digits = text.strip_prefix("0x")?;
        if digits.len() != 16 || !digits.bytes().all(|b| b.is_ascii_hexdigit()) {
            return None;
        }
        u64::from_str_radix(digits, 16).ok().map(Constant)
    }

    /// Whether the human-readable `value` field (Python's `repr` of the
    /// float: `1.5`, `1e-05`, `-0.0`, `inf`, `nan`) denotes this constant.
    /// Any NaN matches any NaN: `repr` does not show payloads.
    pub(crate) fn agrees_with(self, shown: &str) -> bool {
        match shown.parse::<f64>() {
            Ok(parsed) if parsed.is_nan() => self.value().is_nan(),
            Ok(parsed) => parsed.to_bits() == self.0,
            Err(_) => false,
        }
    }
}

impl fmt::Debug for Constant {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(formatter, "{:?} (0x{:016x})", self.value(), self.0)
    }
}

impl fmt::Display for Constant {
    /// `0x3ff8000000000000 (1.5)`: the bits and, for people, the value.
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(formatter, "0x{:016x} ({:?})", self.0, self.value())
    }
}

#[cfg(test)]
mod tests {
    use super::Constant;

    #[test]
    fn parses_bits() {
        assert_eq!(
            Constant::parse_bits("0x3ff8000000000000").map(Constant::value),
            Some(1.5)
        );
        assert_eq!(
            Constant::parse_bits("0x3FF8000000000000").map(Constant::value),
            Some(1.5)
        );
        assert_eq!(
            Constant::parse_bits("0x8000000000000000").map(Constant::bits),
            Some(1 << 63)
        );
    }

    #[test]
    fn refuses_bad_bits() {
        for text in [
            "",
            "0x",
            "3ff8000000000000",
            "0x3ff8",
            "0x3ff80000000000000",
            "0X3ff8000000000000",
            "0x3ff800000000000g",
            "0x+ff8000000000000",
            " 0x3ff8000000000000",
            "0x3ff8_00000000000",
        ] {
            assert_eq!(Constant::parse_bits(text), None, "{text}");
        }
    }

    #[test]
    fn agrees_with_python_repr() {
        let bits = |text| Constant::parse_bits(text).unwrap();
        assert!(bits("0x3ff8000000000000").agrees_with("1.5"));
        assert!(bits("0x3ee4f8b588e368f1").agrees_with("1e-05"));
        assert!(bits("0x7e37e43c8800759c").agrees_with("1e+300"));
        assert!(bits("0x8000000000000000").agrees_with("-0.0"));
        assert!(!bits("0x8000000000000000").agrees_with("0.0"));
        assert!(bits("0x7ff0000000000000").agrees_with("inf"));
        assert!(bits("0xfff0000000000000").agrees_with("-inf"));
        assert!(bits("0x7ff8000000000000").agrees_with("nan"));
        assert!(
            bits("0x7ff8000000000001").agrees_with("nan"),
            "any NaN matches any NaN"
        );
        assert!(!bits("0x3ff8000000000000").agrees_with("1.25"));
        assert!(!bits("0x3ff8000000000000").agrees_with("one and a half"));
        assert!(!bits("0x3ff8000000000000").agrees_with("nan"));
    }
}
