//! The float type the generated kernels are generic over.
//!
//! Kernels are written once, as `fn k<T: Real>(...)`, and monomorphised for
//! `f64` or `f32`. For `f64` every method forwards to the inherent method of
//! the same name, so the generic path costs nothing.

/// A float type a generated kernel can run on: [`num_traits::Float`] plus an
/// exact way to bring in the kernel's `f64` constants.
///
/// With the `std` feature the transcendental functions are the standard
/// library's; without it (`no_std`) they come from `libm` through num-traits.
/// [`crate::batch::Elementary`] adds flightgen's own `sin_cos`, `exp`, `pow`,
/// `atan2` and `asin`, which the kernels call (the same bits in the scalar
/// and the batched kernels).
pub trait Real: num_traits::Float + core::fmt::Debug + 'static + crate::batch::Elementary {
    /// Converts a constant of the generated code: exact for `f64`, rounded to
    /// nearest for `f32`.
    fn literal(value: f64) -> Self;

    /// `self` to the power `y`: `exp(y · ln self)` where `self` is positive
    /// and finite and `|y · ln self| < 8`, `powf`
    /// everywhere else, so zero, negative, infinite and NaN bases, non-finite
    /// exponents and results near overflow keep `powf`'s own values. What
    /// the kernels call for `pow` unless generated with `--exact`: `ln` and
    /// `exp` together cost about half of `powf`. Within a few ulp of `powf`
    /// (the rounding errors of `ln` and of the product are scaled by
    /// `|y · ln self|`, hence the limit: at most about 8 ulp more than
    /// `powf`); not bit for bit.
    #[inline(always)]
    fn exp_log_pow(self, y: Self) -> Self {
        if self > Self::zero() && self < Self::infinity() {
            let exponent = y * self.ln();
            if exponent.abs() < Self::literal(8.0) {
                return exponent.exp();
            }
        }
        self.powf(y)
    }
}

impl Real for f64 {
    #[inline(always)]
    fn literal(value: f64) -> Self {
        value
    }
}

impl Real for f32 {
    #[inline(always)]
    fn literal(value: f64) -> Self {
        value as f32
    }
    /// In `f64`, rounded once: `f32`'s own `ln` and product would lose
    /// `|y · ln x|` ulp of `f32`.
    #[inline(always)]
    fn exp_log_pow(self, y: Self) -> Self {
        f64::from(self).exp_log_pow(f64::from(y)) as f32
    }
}

#[cfg(test)]
mod tests {
    use super::Real;

    #[test]
    fn exp_log_pow_keeps_powf_at_every_special_case() {
        let specials = [
            0.0,
            -0.0,
            -2.0,
            1.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            f64::MIN_POSITIVE / 8.0,
            1e300,
        ];
        let exponents = [
            0.0,
            -0.0,
            1.0,
            3.0,
            -3.0,
            0.5,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            200.0,
        ];
        for x in specials {
            for y in exponents {
                let (fast, std) = (x.exp_log_pow(y), x.powf(y));
                assert!(
                    fast.to_bits() == std.to_bits() || (fast.is_nan() && std.is_nan()),
                    "{x:e}^{y:e}: {fast:e} against powf's {std:e}"
                );
            }
        }
    }

    #[test]
    fn exp_log_pow_is_within_a_few_ulp_of_powf() {
        // Bases and exponents of the kernels' laws (density ratios, the
        // atmosphere's temperature ratios and exponents) and beyond.
        let mut worst: f64 = 0.0;
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..100_000 {
            let x = (20.0 * next() - 10.0).exp();
            let y = 80.0 * next() - 40.0;
            let std = x.powf(y);
            let error = (x.exp_log_pow(y) - std).abs() / (std.abs() * f64::EPSILON);
            worst = worst.max(error);
        }
        // 8 ulp of the exponent's rounding, one of exp's and powf's own.
        assert!(worst <= 10.0, "worst {worst} ulp");
        let f32_error = (0.3f32.exp_log_pow(0.7) - 0.3f32.powf(0.7)).abs();
        assert!(f32_error <= f32::EPSILON * 0.5, "f32: {f32_error:e}");
    }
}
