//! Numbers in tables meant for people: round-off hidden (no `-0.0000`, no
//! `1.0000000000000002`). JSON and CSV keep every digit: [`number`] is the
//! CSV's form.

/// `value` with `decimals` decimals; a value that rounds to zero prints
/// without a sign.
pub fn fixed(value: f64, decimals: usize) -> String {
    let text = format!("{value:.decimals$}");
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_owned(),
        _ => text,
    }
}

/// Significant digits shown by [`significant`].
const DIGITS: i32 = 6;

/// `value` to six significant digits, trailing zeros dropped: plain digits
/// from 0.001 to 10⁶, exponent form outside; exact zero (either sign) is `0`.
pub fn significant(value: f64) -> String {
    if value == 0.0 {
        return "0".to_owned();
    }
    if !value.is_finite() {
        return value.to_string();
    }
    let magnitude = value.abs();
    if (1e-3..1e6).contains(&magnitude) {
        let decimals = (DIGITS - 1 - magnitude.log10().floor() as i32).max(0) as usize;
        let text = fixed(value, decimals);
        if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            text
        }
    } else {
        let text = format!("{value:.*e}", (DIGITS - 1) as usize);
        let (mantissa, exponent) = text.split_once('e').expect("exponent form");
        let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
        format!("{mantissa}e{exponent}")
    }
}

/// Entries of a matrix or vector smaller than this fraction of its largest
/// entry (of the same unit) are the rounding of a zero (for example
/// V·sin(θ − α) at level trim, a few 1e-15 against entries of order 100),
/// and print as `0`.
const ROUND_OFF: f64 = 1e-12;

/// One entry of a matrix whose largest magnitude is `scale`, in the
/// `-3.2359e-3` form, or `0`.
pub fn matrix_entry(value: f64, scale: f64) -> String {
    if value.abs() <= ROUND_OFF * scale {
        "0".to_owned()
    } else {
        format!("{value:.4e}")
    }
}

/// [`significant`], or `0` for the round-off of a zero among values whose
/// largest magnitude is `scale`.
pub fn significant_among(value: f64, scale: f64) -> String {
    if value.abs() <= ROUND_OFF * scale {
        "0".to_owned()
    } else {
        significant(value)
    }
}

/// `count` and the noun, singular or plural: "1 point", "2 points".
pub fn count<N>(count: N, singular: &str, plural: &str) -> String
where
    N: std::fmt::Display + PartialEq + From<u8>,
{
    let noun = if count == N::from(1) {
        singular
    } else {
        plural
    };
    format!("{count} {noun}")
}

/// A number for the CSV: shortest round-trip text, in exponent form only
/// when plain digits would be long. Zero is `0` whatever its sign: a −0
/// (z_d = −h at sea level) carries no information a reader should see.
pub fn number(value: f64) -> String {
    let magnitude = value.abs();
    if value == 0.0 {
        "0".to_owned()
    } else if (1e-5..1e15).contains(&magnitude) {
        format!("{value}")
    } else {
        format!("{value:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_off_is_hidden() {
        assert_eq!(fixed(-0.00001, 4), "0.0000");
        assert_eq!(fixed(-0.5, 1), "-0.5");
        assert_eq!(significant(1.0000000000000002), "1");
        assert_eq!(significant(0.1 + 0.2), "0.3");
        assert_eq!(significant(-0.0), "0");
        assert_eq!(significant(235.32081), "235.321");
        assert_eq!(significant(5.673048e-7), "5.67305e-7");
        assert_eq!(significant(-12192.03), "-12192");
        assert_eq!(matrix_entry(-3.5527e-15, 236.0), "0");
        assert_eq!(matrix_entry(-0.0, 236.0), "0");
        assert_eq!(matrix_entry(5.8489e-7, 236.0), "5.8489e-7");
        assert_eq!(significant_among(-9.695e-11, 4731.0), "0");
        assert_eq!(significant_among(5.67e-7, 0.08), "5.67e-7");
        assert_eq!(count(1_usize, "point", "points"), "1 point");
        assert_eq!(count(0_u64, "point", "points"), "0 points");
    }
}
