//! The lane types of the batched kernels: `N` independent points at once.
//!
//! Every generated kernel `k` has a batched twin `k_batch::<T, N>`, emitted
//! from the same graph (ARCHITECTURE.md, "Batched kernels"). Its arguments
//! are structure-of-arrays, `&[[T; N]; NNZ]`: nonzero `i` of point `j` is
//! `x[i][j]`. Inside, the body is generic over a [`Lane`]: `N` values of `T`
//! whose operations apply lane by lane. Three lane types implement it:
//!
//! - [`Lanes`] (`portable.rs`): an `[T; N]`, any `T` and `N`, loops that the
//!   compiler may or may not turn into packed instructions;
//! - [`F64x4`] and [`F32x8`] (`avx2.rs`, x86-64): one AVX register, every
//!   arithmetic operation, comparison and select one packed instruction.
//!
//! Lanes never interact: `+ − × ÷` and `sqrt` are IEEE operations, exact in
//! each lane whichever instruction computes them, so every lane computes the
//! scalar kernel's bits; a condition is a mask and `if_else_zero` a blend;
//! flightgen's own functions ([`Elementary`]: `sin_cos`, `exp`, `pow`,
//! `atan2`, `asin`) are written once over lanes and run in the registers;
//! the other math functions (`tan`, `ln`, …) and table lookups are the
//! scalar ones called once per lane ([`Lane::map`], [`Lane::lookup`]). Rust
//! never contracts `a * b + c` into a fused multiply-add and the AVX types
//! use no FMA instruction, so every copy computes the same bits.
//!
//! `k_batch` picks its copy once per call: [`F64x4`] for `f64 × 4` and
//! [`F32x8`] for `f32 × 8` when [`avx2_available`], [`Lanes`] compiled with
//! AVX2 enabled for the other shapes, and `k_batch_portable` (public, so
//! the portable copy can be run and tested on any CPU) otherwise.

#[cfg(target_arch = "x86_64")]
mod avx2;
pub mod elementary;
mod elementary_tables;
mod portable;

#[cfg(target_arch = "x86_64")]
pub use avx2::{F32x8, F64x4};
pub use portable::{Lanes, Mask};

use crate::Real;
use core::ops::{Add, Div, Mul, Neg, Sub};

/// flightgen's own elementary functions ([`elementary`]), on a value or on
/// lanes: what the kernels call unless generated with `--exact`. Every
/// implementation computes, per value, the bits the `f64` one computes
/// (`f32`: in `f64`, rounded once).
pub trait Elementary: Sized {
    /// Sine and cosine.
    fn poly_sin_cos(self) -> (Self, Self);
    /// `atan2(self, x)`: the angle of the point (x, self).
    fn poly_atan2(self, x: Self) -> Self;
    /// `asin self`.
    fn poly_asin(self) -> Self;
    /// `e^self`.
    fn poly_exp(self) -> Self;
    /// `self^y`, as `e^(y·ln self)` where `self` is positive, normal and
    /// finite, `y` finite and `|y·ln self| < 8` (the rounding of `y·ln self`
    /// is scaled by it: within about 8 ulp of `powf` there), `powf`'s own
    /// value everywhere else.
    fn poly_pow(self, y: Self) -> Self;
}

impl Elementary for f64 {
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

impl Elementary for f32 {
    #[inline(always)]
    fn poly_sin_cos(self) -> (Self, Self) {
        let (sin, cos) = elementary::sin_cos(f64::from(self));
        (sin as f32, cos as f32)
    }
    #[inline(always)]
    fn poly_atan2(self, x: Self) -> Self {
        elementary::atan2(f64::from(self), f64::from(x)) as f32
    }
    #[inline(always)]
    fn poly_asin(self) -> Self {
        elementary::asin(f64::from(self)) as f32
    }
    #[inline(always)]
    fn poly_exp(self) -> Self {
        elementary::exp(f64::from(self)) as f32
    }
    /// In `f64`, rounded once: `f32`'s own `ln` and product would lose
    /// `|y · ln x|` ulp of `f32`.
    #[inline(always)]
    fn poly_pow(self, y: Self) -> Self {
        elementary::pow(f64::from(self), f64::from(y)) as f32
    }
}

/// `N` values of `T`, one per independent point: the value type of a
/// batched kernel's body. Every operation applies lane by lane and computes,
/// in each lane, exactly what the scalar operation computes.
pub trait Lane<T: Real, const N: usize>:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Elementary
{
    /// `N` truths, one per lane.
    type Mask: Copy;

    /// The lanes of `values`.
    fn load(values: &[T; N]) -> Self;
    /// Writes the lanes into `out`.
    fn store(self, out: &mut [T; N]);
    /// The lanes as an array.
    #[inline(always)]
    fn to_array(self) -> [T; N] {
        let mut lanes = [T::zero(); N];
        self.store(&mut lanes);
        lanes
    }
    /// The same value in every lane.
    fn splat(value: T) -> Self;
    /// The correctly rounded square root of each lane.
    fn sqrt(self) -> Self;

    /// `a < b` per lane (false where either is NaN).
    fn less(a: Self, b: Self) -> Self::Mask;
    /// `a <= b` per lane (false where either is NaN).
    fn less_eq(a: Self, b: Self) -> Self::Mask;
    /// `a == b` per lane (false where either is NaN).
    fn equal(a: Self, b: Self) -> Self::Mask;
    /// `a != b` per lane (true where either is NaN).
    fn not_equal(a: Self, b: Self) -> Self::Mask;
    /// Both truths, per lane.
    fn and(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// Either truth, per lane.
    fn or(a: Self::Mask, b: Self::Mask) -> Self::Mask;
    /// The opposite truth, per lane.
    fn not(a: Self::Mask) -> Self::Mask;
    /// Whether some lane is true: a branch of the kernel is computed (for
    /// every lane, then selected) only when some lane takes it.
    fn any(mask: Self::Mask) -> bool;
    /// `yes` in the lanes where `mask` is true, `no` in the others.
    fn select(mask: Self::Mask, yes: Self, no: Self) -> Self;

    /// `f` applied to each lane: the scalar function, once per lane.
    #[inline(always)]
    fn map(self, f: impl Fn(T) -> T) -> Self {
        let mut lanes = [T::zero(); N];
        self.store(&mut lanes);
        for lane in &mut lanes {
            *lane = f(*lane);
        }
        Self::load(&lanes)
    }

    /// `f` applied to each pair of lanes.
    #[inline(always)]
    fn zip(self, other: Self, f: impl Fn(T, T) -> T) -> Self {
        let (mut a, mut b) = ([T::zero(); N], [T::zero(); N]);
        self.store(&mut a);
        other.store(&mut b);
        for (a, b) in a.iter_mut().zip(b) {
            *a = f(*a, b);
        }
        Self::load(&a)
    }

    /// Sine and cosine of each lane, as the scalar kernel computes them.
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let mut sin = [T::zero(); N];
        self.store(&mut sin);
        let mut cos = sin;
        for (sin, cos) in sin.iter_mut().zip(&mut cos) {
            (*sin, *cos) = sin.sin_cos();
        }
        (Self::load(&sin), Self::load(&cos))
    }

    /// A table lookup of `D` arguments, lane by lane: `lookup` is the scalar
    /// kernel's, so each lane fetches its own cell.
    #[inline(always)]
    fn lookup<const D: usize>(
        args: [Self; D],
        lookup: impl Fn([T; D]) -> (T, [T; D]),
    ) -> (Self, [Self; D]) {
        let mut lanes = [[T::zero(); N]; D];
        for (arg, lanes) in args.iter().zip(&mut lanes) {
            arg.store(lanes);
        }
        let (mut value, mut slopes) = ([T::zero(); N], [[T::zero(); N]; D]);
        for k in 0..N {
            let (v, s) = lookup(core::array::from_fn(|i| lanes[i][k]));
            value[k] = v;
            for (slope, s) in slopes.iter_mut().zip(s) {
                slope[k] = s;
            }
        }
        (
            Self::load(&value),
            core::array::from_fn(|i| Self::load(&slopes[i])),
        )
    }
}

/// Whether `[T; N]` is `[U; M]`: how `k_batch::<T, N>` knows it may run the
/// copy written for one register shape (`lanes_are::<T, f64, N, 4>()`).
/// Decided at compile time once `T` and `N` are known.
#[inline(always)]
pub fn lanes_are<T: 'static, U: 'static, const N: usize, const M: usize>() -> bool {
    core::any::TypeId::of::<[T; N]>() == core::any::TypeId::of::<[U; M]>()
}

/// Whether the CPU has AVX2 and FMA, so the batched kernels run their AVX2
/// copies. Detected at run time with `std` (the standard library caches the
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
