//! The lane types of the batched kernels: `N` independent points at once.
//!
//! Every generated kernel `k` has a batched twin `k_batch::<T, N>`, emitted
//! from the same graph (ARCHITECTURE.md, "Batched kernels"). Its arguments
//! are structure-of-arrays, `&[[T; N]; NNZ]`: nonzero `i` of point `j` is
//! `x[i][j]`. Inside, each value is a [`Lanes`]: an `[T; N]` whose operations
//! apply lane by lane, written as loops over fixed-size arrays that LLVM
//! turns into packed instructions. Lanes never interact: every operation is
//! the scalar kernel's operation in each lane (so each lane computes the
//! scalar kernel's bits), a condition is a [`Mask`] and `if_else_zero` a
//! per-lane select, and the math functions (`sin`, `pow`, table lookups) are
//! the scalar ones called once per lane.
//!
//! The kernels pick their instruction set once per call: the body is
//! compiled twice, as is (SSE2 on x86-64, whatever the target has
//! elsewhere) and with AVX2 and FMA enabled, and [`avx2_available`] chooses.
//! Rust never contracts `a * b + c` into a fused multiply-add, so both
//! copies compute the same bits.

use crate::Real;
use core::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// `N` values of `T`, one per independent point; operations apply lane by lane.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(transparent)]
pub struct Lanes<T, const N: usize>(pub [T; N]);

/// `N` truths, one per lane: a condition of a batched kernel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(transparent)]
pub struct Mask<const N: usize>(pub [bool; N]);

impl<T: Real, const N: usize> Lanes<T, N> {
    /// The same value in every lane.
    #[inline(always)]
    pub fn splat(value: T) -> Self {
        Lanes([value; N])
    }

    /// `f` applied to each lane.
    #[inline(always)]
    pub fn map(self, f: impl Fn(T) -> T) -> Self {
        let mut out = self.0;
        for lane in &mut out {
            *lane = f(*lane);
        }
        Lanes(out)
    }

    /// `f` applied to each pair of lanes.
    #[inline(always)]
    pub fn zip(self, other: Self, f: impl Fn(T, T) -> T) -> Self {
        let mut out = self.0;
        for (lane, &b) in out.iter_mut().zip(&other.0) {
            *lane = f(*lane, b);
        }
        Lanes(out)
    }

    /// The truth of `f` for each pair of lanes.
    #[inline(always)]
    pub fn test(self, other: Self, f: impl Fn(T, T) -> bool) -> Mask<N> {
        let mut out = [false; N];
        for (k, truth) in out.iter_mut().enumerate() {
            *truth = f(self.0[k], other.0[k]);
        }
        Mask(out)
    }

    /// Sine and cosine of each lane, as the scalar kernel computes them.
    #[inline(always)]
    pub fn sin_cos(self) -> (Self, Self) {
        let (mut sin, mut cos) = (self.0, self.0);
        for k in 0..N {
            (sin[k], cos[k]) = self.0[k].sin_cos();
        }
        (Lanes(sin), Lanes(cos))
    }

    /// A table lookup of `D` arguments, lane by lane: `lookup` is the
    /// scalar kernel's, so each lane fetches its own cell.
    #[inline(always)]
    pub fn lookup<const D: usize>(
        args: [Self; D],
        lookup: impl Fn([T; D]) -> (T, [T; D]),
    ) -> (Self, [Self; D]) {
        let zero = Self::splat(T::zero());
        let (mut value, mut slopes) = (zero, [zero; D]);
        for k in 0..N {
            let (v, s) = lookup(core::array::from_fn(|i| args[i].0[k]));
            value.0[k] = v;
            for (slope, s) in slopes.iter_mut().zip(s) {
                slope.0[k] = s;
            }
        }
        (value, slopes)
    }
}

impl<const N: usize> Mask<N> {
    /// Whether some lane is true: a branch of the kernel is computed (for
    /// every lane, then selected) only when some lane takes it.
    #[inline(always)]
    pub fn any(self) -> bool {
        self.0.iter().any(|&truth| truth)
    }

    /// `yes` in the lanes that are true, `no` in the others.
    #[inline(always)]
    pub fn select<T: Real>(self, yes: Lanes<T, N>, no: Lanes<T, N>) -> Lanes<T, N> {
        let mut out = no.0;
        for (k, lane) in out.iter_mut().enumerate() {
            if self.0[k] {
                *lane = yes.0[k];
            }
        }
        Lanes(out)
    }
}

macro_rules! lane_operator {
    ($trait:ident, $method:ident, $op:tt) => {
        impl<T: Real, const N: usize> $trait for Lanes<T, N> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, other: Self) -> Self {
                self.zip(other, |a, b| a $op b)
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
        self.map(|a| -a)
    }
}

impl<const N: usize> BitAnd for Mask<N> {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, other: Self) -> Self {
        let mut out = self.0;
        for (a, b) in out.iter_mut().zip(other.0) {
            *a &= b;
        }
        Mask(out)
    }
}

impl<const N: usize> BitOr for Mask<N> {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, other: Self) -> Self {
        let mut out = self.0;
        for (a, b) in out.iter_mut().zip(other.0) {
            *a |= b;
        }
        Mask(out)
    }
}

impl<const N: usize> Not for Mask<N> {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        let mut out = self.0;
        for a in &mut out {
            *a = !*a;
        }
        Mask(out)
    }
}

/// Whether the CPU has AVX2 and FMA, so the batched kernels run their AVX2
/// copy. Detected at run time with `std` (the standard library caches the
/// answer); without `std`, or off x86-64, false: the portable copy runs.
#[inline]
pub fn avx2_available() -> bool {
    #[cfg(all(feature = "std", target_arch = "x86_64"))]
    {
        std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")
    }
    #[cfg(not(all(feature = "std", target_arch = "x86_64")))]
    {
        false
    }
}
