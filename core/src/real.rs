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
}
