//! The portable lane type: an `[T; N]` for any float type and lane count,
//! every operation a loop over the lanes.

use super::{Elementary, Lane};
use crate::Real;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// `N` values of `T`, one per independent point; operations apply lane by lane.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct Lanes<T, const N: usize>(pub [T; N]);

/// `N` truths, one per lane: a condition of a batched kernel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(transparent)]
pub struct Mask<const N: usize>(pub [bool; N]);

impl<T: Real, const N: usize> Lanes<T, N> {
    /// `f` applied to each lane.
    #[inline(always)]
    fn each(self, f: impl Fn(T) -> T) -> Self {
        Lanes(self.0.map(f))
    }

    /// `f` applied to each pair of lanes.
    #[inline(always)]
    fn pairs(self, other: Self, f: impl Fn(T, T) -> T) -> Self {
        Lanes(core::array::from_fn(|k| f(self.0[k], other.0[k])))
    }

    /// The truth of `f` for each pair of lanes.
    #[inline(always)]
    fn test(self, other: Self, f: impl Fn(T, T) -> bool) -> Mask<N> {
        Mask(core::array::from_fn(|k| f(self.0[k], other.0[k])))
    }
}

impl<T: Real, const N: usize> Lane<T, N> for Lanes<T, N> {
    type Mask = Mask<N>;

    #[inline(always)]
    fn load(values: &[T; N]) -> Self {
        Lanes(*values)
    }
    #[inline(always)]
    fn store(self, out: &mut [T; N]) {
        *out = self.0;
    }
    #[inline(always)]
    fn splat(value: T) -> Self {
        Lanes([value; N])
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        self.each(T::sqrt)
    }
    #[inline(always)]
    fn less(a: Self, b: Self) -> Mask<N> {
        a.test(b, |a, b| a < b)
    }
    #[inline(always)]
    fn less_eq(a: Self, b: Self) -> Mask<N> {
        a.test(b, |a, b| a <= b)
    }
    #[inline(always)]
    fn equal(a: Self, b: Self) -> Mask<N> {
        a.test(b, |a, b| a == b)
    }
    #[inline(always)]
    fn not_equal(a: Self, b: Self) -> Mask<N> {
        a.test(b, |a, b| a != b)
    }
    #[inline(always)]
    fn and(a: Mask<N>, b: Mask<N>) -> Mask<N> {
        Mask(core::array::from_fn(|k| a.0[k] & b.0[k]))
    }
    #[inline(always)]
    fn or(a: Mask<N>, b: Mask<N>) -> Mask<N> {
        Mask(core::array::from_fn(|k| a.0[k] | b.0[k]))
    }
    #[inline(always)]
    fn not(a: Mask<N>) -> Mask<N> {
        Mask(a.0.map(|truth| !truth))
    }
    #[inline(always)]
    fn any(mask: Mask<N>) -> bool {
        mask.0.iter().any(|&truth| truth)
    }
    #[inline(always)]
    fn select(mask: Mask<N>, yes: Self, no: Self) -> Self {
        Lanes(core::array::from_fn(|k| {
            if mask.0[k] {
                yes.0[k]
            } else {
                no.0[k]
            }
        }))
    }
    #[inline(always)]
    fn map(self, f: impl Fn(T) -> T) -> Self {
        self.each(f)
    }
    #[inline(always)]
    fn zip(self, other: Self, f: impl Fn(T, T) -> T) -> Self {
        self.pairs(other, f)
    }
}

macro_rules! lane_operator {
    ($trait:ident, $method:ident, $op:tt) => {
        impl<T: Real, const N: usize> $trait for Lanes<T, N> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, other: Self) -> Self {
                self.pairs(other, |a, b| a $op b)
            }
        }
    };
}
lane_operator!(Add, add, +);
lane_operator!(Sub, sub, -);
lane_operator!(Mul, mul, *);
lane_operator!(Div, div, /);

impl<T: Real, const N: usize> Neg for Lanes<T, N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        self.each(|a| -a)
    }
}

/// The scalar functions, lane by lane.
impl<T: Real, const N: usize> Elementary for Lanes<T, N> {
    #[inline(always)]
    fn poly_sin_cos(self) -> (Self, Self) {
        let pairs = self.0.map(T::poly_sin_cos);
        (Lanes(pairs.map(|p| p.0)), Lanes(pairs.map(|p| p.1)))
    }
    #[inline(always)]
    fn poly_atan2(self, x: Self) -> Self {
        self.pairs(x, T::poly_atan2)
    }
    #[inline(always)]
    fn poly_asin(self) -> Self {
        self.each(T::poly_asin)
    }
    #[inline(always)]
    fn poly_exp(self) -> Self {
        self.each(T::poly_exp)
    }
    #[inline(always)]
    fn poly_pow(self, y: Self) -> Self {
        self.pairs(y, T::poly_pow)
    }
}
