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

use super::elementary::{
    self, outside, outside2, Wide, CELL_HALF, CELL_SHIFT, EXP_BIAS, EXP_SHIFT, MAGIC, MANTISSA, ONE,
};
use super::{Elementary, Lane};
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
    F64x4,
    f64,
    4,
    __m256d,
    _mm256_add_pd,
    _mm256_sub_pd,
    _mm256_mul_pd,
    _mm256_div_pd,
    _mm256_xor_pd,
    _mm256_and_pd,
    _mm256_or_pd,
    _mm256_blendv_pd,
    _mm256_cmp_pd,
    _mm256_movemask_pd,
    _mm256_set1_pd,
    _mm256_loadu_pd,
    _mm256_storeu_pd,
    _mm256_sqrt_pd,
    _mm256_castsi256_pd,
    -1
);
avx_lanes!(
    F32x8,
    f32,
    8,
    __m256,
    _mm256_add_ps,
    _mm256_sub_ps,
    _mm256_mul_ps,
    _mm256_div_ps,
    _mm256_xor_ps,
    _mm256_and_ps,
    _mm256_or_ps,
    _mm256_blendv_ps,
    _mm256_cmp_ps,
    _mm256_movemask_ps,
    _mm256_set1_ps,
    _mm256_loadu_ps,
    _mm256_storeu_ps,
    _mm256_sqrt_ps,
    _mm256_castsi256_ps,
    -1
);

impl Wide for F64x4 {
    type Truth = __m256d;
    #[inline(always)]
    fn c(value: f64) -> Self {
        F64x4(unsafe { _mm256_set1_pd(value) })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F64x4(unsafe { _mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0) })
    }
    #[inline(always)]
    fn lt(a: Self, b: Self) -> __m256d {
        <Self as Lane<f64, 4>>::less(a, b)
    }
    #[inline(always)]
    fn le(a: Self, b: Self) -> __m256d {
        <Self as Lane<f64, 4>>::less_eq(a, b)
    }
    #[inline(always)]
    fn both(a: __m256d, b: __m256d) -> __m256d {
        <Self as Lane<f64, 4>>::and(a, b)
    }
    #[inline(always)]
    fn not(a: __m256d) -> __m256d {
        <Self as Lane<f64, 4>>::not(a)
    }
    #[inline(always)]
    fn any(a: __m256d) -> bool {
        <Self as Lane<f64, 4>>::any(a)
    }
    #[inline(always)]
    fn sel(truth: __m256d, yes: Self, no: Self) -> Self {
        <Self as Lane<f64, 4>>::select(truth, yes, no)
    }
    #[inline(always)]
    fn bit(q: Self, bit: u32) -> __m256d {
        unsafe {
            let bits = _mm256_castpd_si256(_mm256_add_pd(q.0, _mm256_set1_pd(MAGIC)));
            let one = _mm256_set1_epi64x(1i64 << bit);
            _mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_and_si256(bits, one), one))
        }
    }
    #[inline(always)]
    fn log_parts(x: Self) -> (Self, Self, Self, __m256i) {
        unsafe {
            let bits = _mm256_castpd_si256(x.0);
            // The biased exponent as a double: 2^52 + e_biased, less 2^52.
            let two52 = _mm256_set1_epi64x(0x4330_0000_0000_0000);
            let biased = _mm256_or_si256(_mm256_srli_epi64::<52>(bits), two52);
            let e = _mm256_sub_pd(
                _mm256_castsi256_pd(biased),
                _mm256_set1_pd(4_503_599_627_370_496.0 + 1023.0),
            );
            let one = _mm256_set1_epi64x(ONE as i64);
            let m = _mm256_or_si256(
                _mm256_and_si256(bits, _mm256_set1_epi64x(MANTISSA as i64)),
                one,
            );
            let cell = _mm256_andnot_si256(
                _mm256_set1_epi64x((2 * CELL_HALF - 1) as i64),
                _mm256_add_epi64(m, _mm256_set1_epi64x(CELL_HALF as i64)),
            );
            let j = _mm256_srli_epi64::<{ CELL_SHIFT as i32 }>(_mm256_sub_epi64(cell, one));
            (
                F64x4(_mm256_castsi256_pd(m)),
                F64x4(_mm256_castsi256_pd(cell)),
                F64x4(e),
                j,
            )
        }
    }
    type Index = __m256i;
    #[inline(always)]
    fn index(q: Self) -> __m256i {
        unsafe {
            let bits = _mm256_castpd_si256(_mm256_add_pd(q.0, _mm256_set1_pd(MAGIC)));
            _mm256_sub_epi64(bits, _mm256_set1_epi64x(MAGIC.to_bits() as i64))
        }
    }
    #[inline(always)]
    fn gather<const L: usize>(table: &[f64; L], i: __m256i) -> Self {
        const { assert!(L.is_power_of_two()) };
        // SAFETY: every index is masked into 0..L, inside `table`.
        unsafe {
            let i = _mm256_and_si256(i, _mm256_set1_epi64x(L as i64 - 1));
            F64x4(_mm256_i64gather_pd::<8>(table.as_ptr(), i))
        }
    }
    #[inline(always)]
    fn exp_scale(i: __m256i) -> Self {
        unsafe {
            let biased = _mm256_add_epi64(i, _mm256_set1_epi64x(EXP_BIAS as i64));
            F64x4(_mm256_castsi256_pd(_mm256_slli_epi64::<52>(
                _mm256_srli_epi64::<{ EXP_SHIFT as i32 }>(biased),
            )))
        }
    }
    #[inline(always)]
    fn each(self, f: fn(f64) -> f64) -> Self {
        <Self as Lane<f64, 4>>::map(self, |x| outside(x, f))
    }
    #[inline(always)]
    fn each2(self, other: Self, f: fn(f64, f64) -> f64) -> Self {
        <Self as Lane<f64, 4>>::zip(self, other, |x, y| outside2(x, y, f))
    }
}

impl F32x8 {
    /// The eight lanes as two `F64x4`, exactly.
    #[inline(always)]
    fn widen(self) -> (F64x4, F64x4) {
        unsafe {
            (
                F64x4(_mm256_cvtps_pd(_mm256_castps256_ps128(self.0))),
                F64x4(_mm256_cvtps_pd(_mm256_extractf128_ps::<1>(self.0))),
            )
        }
    }

    /// Two `F64x4` rounded to eight `f32` lanes, as `as f32` rounds.
    #[inline(always)]
    fn narrow(low: F64x4, high: F64x4) -> Self {
        unsafe {
            F32x8(_mm256_set_m128(
                _mm256_cvtpd_ps(high.0),
                _mm256_cvtpd_ps(low.0),
            ))
        }
    }
}

impl Elementary for F64x4 {
    #[inline(always)]
    fn poly_sin_cos(self) -> (Self, Self) {
        elementary::sin_cos(self)
    }
    #[inline(always)]
    fn poly_atan2(self, x: Self) -> Self {
        elementary::atan2(self, x)
    }
    #[inline(always)]
    fn poly_asin(self) -> Self {
        elementary::asin(self)
    }
    #[inline(always)]
    fn poly_exp(self) -> Self {
        elementary::exp(self)
    }
    #[inline(always)]
    fn poly_pow(self, y: Self) -> Self {
        elementary::pow(self, y)
    }
}

impl Elementary for F32x8 {
    #[inline(always)]
    fn poly_sin_cos(self) -> (Self, Self) {
        let (low, high) = self.widen();
        let ((s0, c0), (s1, c1)) = (elementary::sin_cos(low), elementary::sin_cos(high));
        (Self::narrow(s0, s1), Self::narrow(c0, c1))
    }
    #[inline(always)]
    fn poly_atan2(self, x: Self) -> Self {
        let ((y0, y1), (x0, x1)) = (self.widen(), x.widen());
        Self::narrow(elementary::atan2(y0, x0), elementary::atan2(y1, x1))
    }
    #[inline(always)]
    fn poly_asin(self) -> Self {
        let (low, high) = self.widen();
        Self::narrow(elementary::asin(low), elementary::asin(high))
    }
    #[inline(always)]
    fn poly_exp(self) -> Self {
        let (low, high) = self.widen();
        Self::narrow(elementary::exp(low), elementary::exp(high))
    }
    #[inline(always)]
    fn poly_pow(self, y: Self) -> Self {
        let ((x0, x1), (y0, y1)) = (self.widen(), y.widen());
        Self::narrow(elementary::pow(x0, y0), elementary::pow(x1, y1))
    }
}
