//! The AVX lane types: one 256-bit register of four `f64` or eight `f32`.
//!
//! Every operation is one packed instruction (`vaddpd`, `vcmppd`,
//! `vblendvpd`, …), IEEE in each lane, so each lane computes the bits of the
//! scalar operation; no FMA is used. The methods are `#[inline(always)]`
//! wrappers of `core::arch` intrinsics: they run only inside the kernels'
//! AVX2 copies (`#[target_feature(enable = "avx2,fma")]`, called when
//! [`super::avx2_available`]), where they inline into packed code. Using
//! these types anywhere else, on a CPU without AVX, is undefined behaviour:
//! they are for generated code.

use super::Lane;
use core::arch::x86_64::*;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// Four `f64` lanes in one AVX register (for generated code; see the module).
#[derive(Clone, Copy, Debug)]
#[repr(transparent)]
pub struct F64x4(__m256d);

/// Eight `f32` lanes in one AVX register (for generated code; see the module).
#[derive(Clone, Copy, Debug)]
#[repr(transparent)]
pub struct F32x8(__m256);

macro_rules! avx_lanes {
    ($name:ident, $t:ty, $n:literal, $reg:ty, $add:ident, $sub:ident, $mul:ident, $div:ident,
     $xor:ident, $and:ident, $or:ident, $blend:ident, $cmp:ident, $movemask:ident,
     $set1:ident, $loadu:ident, $storeu:ident, $sqrt:ident, $cast:ident, $ones:expr) => {
        impl Lane<$t, $n> for $name {
            type Mask = $reg;

            #[inline(always)]
            fn load(values: &[$t; $n]) -> Self {
                // SAFETY: reads exactly the $n values of the array (unaligned
                // load); AVX is enabled where this runs (module doc).
                $name(unsafe { $loadu(values.as_ptr()) })
            }
            #[inline(always)]
            fn store(self, out: &mut [$t; $n]) {
                // SAFETY: writes exactly the $n values of the array.
                unsafe { $storeu(out.as_mut_ptr(), self.0) }
            }
            #[inline(always)]
            fn splat(value: $t) -> Self {
                $name(unsafe { $set1(value) })
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                $name(unsafe { $sqrt(self.0) })
            }
            #[inline(always)]
            fn less(a: Self, b: Self) -> $reg {
                unsafe { $cmp::<_CMP_LT_OQ>(a.0, b.0) }
            }
            #[inline(always)]
            fn less_eq(a: Self, b: Self) -> $reg {
                unsafe { $cmp::<_CMP_LE_OQ>(a.0, b.0) }
            }
            #[inline(always)]
            fn equal(a: Self, b: Self) -> $reg {
                unsafe { $cmp::<_CMP_EQ_OQ>(a.0, b.0) }
            }
            #[inline(always)]
            fn not_equal(a: Self, b: Self) -> $reg {
                unsafe { $cmp::<_CMP_NEQ_UQ>(a.0, b.0) }
            }
            #[inline(always)]
            fn and(a: $reg, b: $reg) -> $reg {
                unsafe { $and(a, b) }
            }
            #[inline(always)]
            fn or(a: $reg, b: $reg) -> $reg {
                unsafe { $or(a, b) }
            }
            #[inline(always)]
            fn not(a: $reg) -> $reg {
                unsafe { $xor(a, $cast(_mm256_set1_epi32($ones))) }
            }
            #[inline(always)]
            fn any(mask: $reg) -> bool {
                unsafe { $movemask(mask) != 0 }
            }
            #[inline(always)]
            fn select(mask: $reg, yes: Self, no: Self) -> Self {
                $name(unsafe { $blend(no.0, yes.0, mask) })
            }
        }

        impl Add for $name {
            type Output = Self;
            #[inline(always)]
            fn add(self, other: Self) -> Self {
                $name(unsafe { $add(self.0, other.0) })
            }
        }
        impl Sub for $name {
            type Output = Self;
            #[inline(always)]
            fn sub(self, other: Self) -> Self {
                $name(unsafe { $sub(self.0, other.0) })
            }
        }
        impl Mul for $name {
            type Output = Self;
            #[inline(always)]
            fn mul(self, other: Self) -> Self {
                $name(unsafe { $mul(self.0, other.0) })
            }
        }
        impl Div for $name {
            type Output = Self;
            #[inline(always)]
            fn div(self, other: Self) -> Self {
                $name(unsafe { $div(self.0, other.0) })
            }
        }
        impl Neg for $name {
            type Output = Self;
            /// Flips the sign bit, as scalar negation does (NaN included).
            #[inline(always)]
            fn neg(self) -> Self {
                $name(unsafe { $xor(self.0, $set1(-0.0)) })
            }
        }
    };
}

avx_lanes!(
    F64x4, f64, 4, __m256d, _mm256_add_pd, _mm256_sub_pd, _mm256_mul_pd, _mm256_div_pd,
    _mm256_xor_pd, _mm256_and_pd, _mm256_or_pd, _mm256_blendv_pd, _mm256_cmp_pd,
    _mm256_movemask_pd, _mm256_set1_pd, _mm256_loadu_pd, _mm256_storeu_pd, _mm256_sqrt_pd,
    _mm256_castsi256_pd, -1
);
avx_lanes!(
    F32x8, f32, 8, __m256, _mm256_add_ps, _mm256_sub_ps, _mm256_mul_ps, _mm256_div_ps,
    _mm256_xor_ps, _mm256_and_ps, _mm256_or_ps, _mm256_blendv_ps, _mm256_cmp_ps,
    _mm256_movemask_ps, _mm256_set1_ps, _mm256_loadu_ps, _mm256_storeu_ps, _mm256_sqrt_ps,
    _mm256_castsi256_ps, -1
);
