//! flightgen's own elementary functions: `sin_cos`, `atan2` and `asin` as
//! fdlibm's (musl's) polynomials, `exp` and `pow` table-driven, written once
//! over [`Wide`] (`f64` lanes) so that the scalar kernels (`f64`) and the
//! batched ones (`F64x4`, four lanes per instruction) compute the same bits.
//!
//! Why: the standard library's functions are one call per value and cannot
//! be vectorized; the batched kernels would spend most of their time in
//! them. Every step here is an IEEE operation (`+ − × ÷ √`, comparisons,
//! blends, exact bit moves), so a lane computes what the scalar code
//! computes. Arguments outside each function's fast range (`sin_cos`
//! beyond |x| ≤ 1e5, `exp` beyond |x| ≤ 708, `asin` beyond |x| < 0.5, `pow`
//! of a non-positive, subnormal or non-finite base, a non-finite exponent
//! or `|y ln x| ≥ 8`, `atan2` with a zero or non-finite argument, NaN anywhere)
//! go to the standard library (`num_traits::Float`, `libm` without `std`),
//! lane by lane in the batched code, so those lanes too agree with the
//! scalar kernel. `f32` kernels evaluate these in `f64` and round once.
//!
//! Accuracy against the standard library is measured by
//! `tests/tests/elementary.rs` (the bound of the `polynomial_elementary`
//! rewrite, `flightgen-codegen --list-passes`); `flightgen-codegen --exact`
//! emits the standard library's functions instead.
//!
//! Constants: fdlibm 5.3 (Sun Microsystems, 1993), as in musl's
//! `__sin.c`, `__cos.c`, `__rem_pio2.c`, `atan.c`, `atan2.c`, `asin.c`, and
//! its split of ln 2 (`log.c`); the tables of `exp` and `ln` are
//! `elementary_tables.rs`, computed by derive/flightgen_derive/elementary_tables.py.

// The constants are fdlibm's, digit for digit as published, so they can be
// checked against the source (some are π/2, π/4, π: the nearest doubles).
#![allow(clippy::excessive_precision, clippy::approx_constant)]

use super::elementary_tables::{
    EXP2_HI, EXP2_LO, EXP_CELLS, LN2_HI, LN2_LO, LN_EPS, LN_HI, LN_INV, LN_LO, LN_SCALE,
};
use core::ops::{Add, Div, Mul, Neg, Sub};
use num_traits::Float;

/// `f64` lanes with the operations the elementary functions need; each
/// operation exact per lane (IEEE), so every implementation agrees.
pub trait Wide:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// A truth per lane.
    type Truth: Copy;
    /// The constant in every lane.
    fn c(value: f64) -> Self;
    /// `|x|`.
    fn abs(self) -> Self;
    /// `a < b` (false with NaN).
    fn lt(a: Self, b: Self) -> Self::Truth;
    /// `a <= b` (false with NaN).
    fn le(a: Self, b: Self) -> Self::Truth;
    /// Both.
    fn both(a: Self::Truth, b: Self::Truth) -> Self::Truth;
    /// The opposite.
    fn not(a: Self::Truth) -> Self::Truth;
    /// Whether some lane is true.
    fn any(a: Self::Truth) -> bool;
    /// `yes` where true, `no` elsewhere.
    fn sel(truth: Self::Truth, yes: Self, no: Self) -> Self;
    /// Bit `bit` of the integer `q` (integral, |q| < 2^51, two's complement).
    fn bit(q: Self, bit: u32) -> Self::Truth;
    /// For positive normal finite `x = 2^e·m`, m ∈ [1, 2): `m`, the nearest
    /// cell `F = 1 + j/LN_SCALE` to it (ties up), `e` and `j`.
    fn log_parts(x: Self) -> (Self, Self, Self, Self::Index);
    /// An integer per lane, for table lookups.
    type Index: Copy;
    /// Integral `q` (|q| < 2^51) as an integer.
    fn index(q: Self) -> Self::Index;
    /// `table[i mod L]` per lane; `L` is a power of two, so no lookup can
    /// leave the table.
    fn gather<const L: usize>(table: &[f64; L], i: Self::Index) -> Self;
    /// `2^⌊i/EXP_CELLS⌋` for `i` ≥ −1023·EXP_CELLS and below
    /// 1024·EXP_CELLS (`exp`'s scale).
    fn exp_scale(i: Self::Index) -> Self;
    /// `f` of each lane (the standard library's function, for the lanes
    /// outside the fast range).
    fn each(self, f: fn(f64) -> f64) -> Self;
    /// `f` of each pair of lanes.
    fn each2(self, other: Self, f: fn(f64, f64) -> f64) -> Self;
}

/// `(i + EXP_BIAS) >> EXP_SHIFT` is `⌊i/EXP_CELLS⌋ + 1023`, the biased
/// exponent of `2^⌊i/EXP_CELLS⌋`, for every `i` ≥ −1023·EXP_CELLS.
pub(super) const EXP_BIAS: u64 = 1023 * EXP_CELLS as u64;
/// log2(EXP_CELLS).
pub(super) const EXP_SHIFT: u32 = EXP_CELLS.trailing_zeros();
const _: () = assert!(
    EXP_CELLS == 256,
    "exp_fast's polynomial degree is chosen for 256 cells"
);

/// The mantissa bits of an `f64`.
pub(super) const MANTISSA: u64 = (1 << 52) - 1;
/// The bits of 1.0.
pub(super) const ONE: u64 = 0x3FF0_0000_0000_0000;
/// `ln`'s cell index is the mantissa's top bits: 52 − log2(LN_SCALE).
pub(super) const CELL_SHIFT: u32 = 52 - LN_SCALE.trailing_zeros();
/// Half a cell of `ln`, in mantissa units: adding it rounds to the nearest.
pub(super) const CELL_HALF: u64 = 1 << (CELL_SHIFT - 1);

/// 1.5·2^52: `(x + MAGIC) − MAGIC` rounds |x| < 2^51 to the nearest
/// integer, ties to even; its low mantissa bits then hold that integer.
pub(super) const MAGIC: f64 = 6_755_399_441_055_744.0;

#[inline(always)]
fn round<W: Wide>(x: W) -> W {
    (x + W::c(MAGIC)) - W::c(MAGIC)
}

/// `x` where `ok`, else a harmless stand-in, so the polynomial never sees
/// the lanes the standard library handles.
#[inline(always)]
fn safe<W: Wide>(ok: W::Truth, x: W, stand_in: f64) -> W {
    W::sel(ok, x, W::c(stand_in))
}

/// Sine and cosine; fast for |x| ≤ 1e5.
#[inline(always)]
pub fn sin_cos<W: Wide>(x: W) -> (W, W) {
    const FRAC_2_PI: f64 = 6.36619772367581382433e-01;
    const PIO2_1: f64 = 1.57079632673412561417e+00;
    const PIO2_2: f64 = 6.07710050630396597660e-11;
    const PIO2_2T: f64 = 2.02226624879595063154e-21;
    // Where every lane has q = 0 the reduction below is the identity
    // (t = r = y0 = x, y1 = +0, no sign flips), so skipping it gives the
    // same bits at half the latency: most kernel angles (pitch, bank, α)
    // are there.
    if !W::any(W::not(W::lt(x.abs(), W::c(0.78)))) {
        let zero = W::c(0.0);
        return (kernel_sin(x, zero), kernel_cos(x, zero));
    }
    let ok = W::le(x.abs(), W::c(1e5));
    let x0 = safe(ok, x, 0.0);
    // x = q·π/2 + (y0 + y1): __rem_pio2's two-step Cody–Waite reduction
    // (33 + 33 + 53 bits of π/2; |q| < 2^17 keeps q·PIO2_1, q·PIO2_2 exact).
    let q = round(x0 * W::c(FRAC_2_PI));
    let t = x0 - q * W::c(PIO2_1);
    let w = q * W::c(PIO2_2);
    let r = t - w;
    let w = q * W::c(PIO2_2T) - ((t - r) - w);
    let y0 = r - w;
    let y1 = (r - y0) - w;
    let (s, c) = (kernel_sin(y0, y1), kernel_cos(y0, y1));
    let odd = W::bit(q, 0);
    let sin = W::sel(odd, c, s);
    let cos = W::sel(odd, s, c);
    let sin = W::sel(W::bit(q, 1), -sin, sin);
    let cos = W::sel(W::bit(q + W::c(1.0), 1), -cos, cos);
    if W::any(W::not(ok)) {
        let bad = W::not(ok);
        let sin = W::sel(bad, x.each(Float::sin), sin);
        let cos = W::sel(bad, x.each(Float::cos), cos);
        return (sin, cos);
    }
    (sin, cos)
}

/// __kernel_sin(x, y, 1): sin(x + y) for |x| ≤ π/4, y the tail of x.
#[inline(always)]
fn kernel_sin<W: Wide>(x: W, y: W) -> W {
    const S1: f64 = -1.66666666666666324348e-01;
    const S2: f64 = 8.33333333332248946124e-03;
    const S3: f64 = -1.98412698298579493134e-04;
    const S4: f64 = 2.75573137070700676789e-06;
    const S5: f64 = -2.50507602534068634195e-08;
    const S6: f64 = 1.58969099521155010221e-10;
    let z = x * x;
    let w = z * z;
    let r = W::c(S2) + z * (W::c(S3) + z * W::c(S4)) + z * w * (W::c(S5) + z * W::c(S6));
    let v = z * x;
    x - ((z * (W::c(0.5) * y - v * r) - y) - v * W::c(S1))
}

/// __kernel_cos(x, y): cos(x + y) for |x| ≤ π/4.
#[inline(always)]
fn kernel_cos<W: Wide>(x: W, y: W) -> W {
    const C1: f64 = 4.16666666666666019037e-02;
    const C2: f64 = -1.38888888888741095749e-03;
    const C3: f64 = 2.48015872894767294178e-05;
    const C4: f64 = -2.75573143513906633035e-07;
    const C5: f64 = 2.08757232129817482790e-09;
    const C6: f64 = -1.13596475577881948265e-11;
    let z = x * x;
    let w = z * z;
    let r = z * (W::c(C1) + z * (W::c(C2) + z * W::c(C3)))
        + w * w * (W::c(C4) + z * (W::c(C5) + z * W::c(C6)));
    let hz = W::c(0.5) * z;
    let w = W::c(1.0) - hz;
    w + (((W::c(1.0) - w) - hz) + (z * r - x * y))
}

/// `e^x` for |x| ≤ 708, where the fast range applies (no check).
///
/// With N = EXP_CELLS = 256: `x = k·ln2/N + r`, |r| ≤ ln2/2N, and `e^x =
/// 2^⌊k/N⌋ · 2^((k mod N)/N) · e^r`: the table's `hi + lo` times a degree-4 Taylor
/// polynomial of `e^r − 1` (truncation below 4e-17), no division. One
/// rounding of consequence, the last sum (`hi + lo` is exact to 2^-106), so
/// about half an ulp; `tests/tests/elementary.rs` measures it. The scale is
/// applied to the table's value first, off the polynomial's critical path
/// (exact: a power of two, and at |x| ≤ 708 nothing overflows; only `lo`'s
/// share can become subnormal near −708, a few 1e-17 of the result).
#[inline(always)]
fn exp_fast<W: Wide>(x: W) -> W {
    const CELLS: f64 = EXP_CELLS as f64;
    const INV_LN2: f64 = 1.44269504088896338700e+00;
    let k = round(x * W::c(INV_LN2 * CELLS));
    // k·LN2_HI/N is exact (|k| < 2^21 and LN2_HI has 32 bits), and so is
    // the difference (Sterbenz).
    let hi = x - k * W::c(LN2_HI / CELLS);
    let r = hi - k * W::c(LN2_LO / CELLS);
    let i = W::index(k);
    let scale = W::exp_scale(i);
    let (t_hi, t_lo) = (
        scale * W::gather(&EXP2_HI, i),
        scale * W::gather(&EXP2_LO, i),
    );
    let r2 = r * r;
    let p = r + r2 * ((W::c(0.5) + r * W::c(1.0 / 6.0)) + r2 * W::c(1.0 / 24.0));
    t_hi + (t_lo + t_hi * p)
}

/// `e^x`; fast for |x| ≤ 708.
#[inline(always)]
pub fn exp<W: Wide>(x: W) -> W {
    let ok = W::le(x.abs(), W::c(708.0));
    let y = exp_fast(safe(ok, x, 0.0));
    if W::any(W::not(ok)) {
        return W::sel(ok, y, x.each(Float::exp));
    }
    y
}

/// `ln x` for positive normal finite `x` (no check).
///
/// `x = 2^e·m`, m ∈ [1, 2), F = 1 + j/128 the nearest cell to m (from the
/// bits) and f = m − F (exact): `ln x = e·ln2 − ln c + log1p(eps + f·c)`,
/// c ≈ 1/F and `eps = F·c − 1` from the table, log1p as its degree-7 Taylor
/// polynomial (|u| < 0.004, truncation below 2e-17 relative), no division.
/// Near 1 the relative accuracy is kept: above 1 the cell is F = 1, c = 1,
/// u = m − 1 exactly; below, F = 2 and the table's −ln ½ is the exponent's
/// own split of ln 2, so `e·LN2_HI + LN2_HI` is exactly 0.
#[inline(always)]
fn ln_fast<W: Wide>(x: W) -> W {
    let (m, cell, e, j) = W::log_parts(x);
    let f = m - cell;
    let c = W::gather(&LN_INV, j);
    let u = W::gather(&LN_EPS, j) + f * c;
    let u2 = u * u;
    // Estrin's scheme: the three pairs and u⁴ in parallel, a short chain.
    let u4 = u2 * u2;
    let tail = ((W::c(-0.5) + u * W::c(1.0 / 3.0)) + u2 * (W::c(-0.25) + u * W::c(0.2)))
        + u4 * (W::c(-1.0 / 6.0) + u * W::c(1.0 / 7.0));
    let hi = e * W::c(LN2_HI) + W::gather(&LN_HI, j);
    let lo = e * W::c(LN2_LO) + W::gather(&LN_LO, j) + u2 * tail;
    hi + (u + lo)
}

/// `x^y` as `e^(y·ln x)`; fast for a positive normal finite `x`, finite `y`
/// and |y·ln x| < 8: beyond, the rounding of `y·ln x` (scaled by it in the
/// result) would cost more than 8 ulp, and `powf` is called.
#[inline(always)]
pub fn pow<W: Wide>(x: W, y: W) -> W {
    let normal = W::both(
        W::le(W::c(f64::MIN_POSITIVE), x),
        W::lt(x, W::c(f64::INFINITY)),
    );
    let finite = W::lt(y.abs(), W::c(f64::INFINITY));
    let ok = W::both(normal, finite);
    let t = safe(ok, y, 0.0) * ln_fast(safe(ok, x, 1.0));
    let ok = W::both(ok, W::lt(t.abs(), W::c(8.0)));
    let result = exp_fast(safe(ok, t, 0.0));
    if W::any(W::not(ok)) {
        return W::sel(ok, result, x.each2(y, Float::powf));
    }
    result
}

/// `atan2(y, x)`; fast where both are finite and non-zero.
#[inline(always)]
pub fn atan2<W: Wide>(y: W, x: W) -> W {
    const PI: f64 = 3.1415926535897931160e+00;
    const PI_LO: f64 = 1.2246467991473531772e-16;
    let inf = W::c(f64::INFINITY);
    let (ax, ay) = (x.abs(), y.abs());
    let ok = W::both(
        W::both(W::lt(ax, inf), W::lt(ay, inf)),
        W::both(W::lt(W::c(0.0), ax), W::lt(W::c(0.0), ay)),
    );
    let (x0, y0) = (safe(ok, x, 1.0), safe(ok, y, 1.0));
    let a = atan_nonnegative(y0.abs() / x0.abs());
    // The quadrant of (x, y), as musl's atan2.
    let negative_x = W::lt(x0, W::c(0.0));
    let negative_y = W::lt(y0, W::c(0.0));
    let left = W::sel(
        negative_y,
        (a - W::c(PI_LO)) - W::c(PI),
        W::c(PI) - (a - W::c(PI_LO)),
    );
    let right = W::sel(negative_y, -a, a);
    let result = W::sel(negative_x, left, right);
    if W::any(W::not(ok)) {
        return W::sel(ok, result, y.each2(x, Float::atan2));
    }
    result
}

/// `atan t` for finite t ≥ 0, as musl's `atan` computes it (the first
/// step of [`atan2`]).
#[inline(always)]
fn atan_nonnegative<W: Wide>(t: W) -> W {
    const ATAN_HI: [f64; 4] = [
        4.63647609000806093515e-01,
        7.85398163397448278999e-01,
        9.82793723247329054082e-01,
        1.57079632679489655800e+00,
    ];
    const ATAN_LO: [f64; 4] = [
        2.26987774529616870924e-17,
        3.06161699786838301793e-17,
        1.39033110312309984516e-17,
        6.12323399573676603587e-17,
    ];
    const AT: [f64; 11] = [
        3.33333333333329318027e-01,
        -1.99999999998764832476e-01,
        1.42857142725034663711e-01,
        -1.11111104054623557880e-01,
        9.09088713343650656196e-02,
        -7.69187620504482999495e-02,
        6.66107313738753120669e-02,
        -5.83357013379057348645e-02,
        4.97687799461593236017e-02,
        -3.65315727442169155270e-02,
        1.62858201153657823623e-02,
    ];
    // atan(t), t ≥ 0: musl's reduction to |t'| ≤ 7/16 around 0, ½, 1, 3/2, ∞.
    let (r0, r1, r2, r3) = (
        W::lt(t, W::c(0.4375)),
        W::lt(t, W::c(0.6875)),
        W::lt(t, W::c(1.1875)),
        W::lt(t, W::c(2.4375)),
    );
    let pick = |a: f64, b: f64, c: f64, d: f64, e: W| {
        W::sel(
            r0,
            W::c(a),
            W::sel(r1, W::c(b), W::sel(r2, W::c(c), W::sel(r3, W::c(d), e))),
        )
    };
    let one = W::c(1.0);
    let num = W::sel(
        r0,
        t,
        W::sel(
            r1,
            W::c(2.0) * t - one,
            W::sel(r2, t - one, W::sel(r3, t - W::c(1.5), W::c(-1.0))),
        ),
    );
    let den = W::sel(
        r0,
        one,
        W::sel(
            r1,
            W::c(2.0) + t,
            W::sel(r2, t + one, W::sel(r3, one + W::c(1.5) * t, t)),
        ),
    );
    let u = num / den;
    let z = u * u;
    let w = z * z;
    let s1 = z
        * (W::c(AT[0])
            + w * (W::c(AT[2])
                + w * (W::c(AT[4]) + w * (W::c(AT[6]) + w * (W::c(AT[8]) + w * W::c(AT[10]))))));
    let s2 = w
        * (W::c(AT[1])
            + w * (W::c(AT[3]) + w * (W::c(AT[5]) + w * (W::c(AT[7]) + w * W::c(AT[9])))));
    let near_zero = u - u * (s1 + s2);
    let hi = pick(0.0, ATAN_HI[0], ATAN_HI[1], ATAN_HI[2], W::c(ATAN_HI[3]));
    let lo = pick(0.0, ATAN_LO[0], ATAN_LO[1], ATAN_LO[2], W::c(ATAN_LO[3]));
    let reduced = hi - ((u * (s1 + s2) - lo) - u);
    W::sel(r0, near_zero, reduced)
}

/// `asin x`; fast for |x| < ½.
#[inline(always)]
pub fn asin<W: Wide>(x: W) -> W {
    const PS: [f64; 6] = [
        1.66666666666666657415e-01,
        -3.25565818622400915405e-01,
        2.01212532134862925881e-01,
        -4.00555345006794114027e-02,
        7.91534994289814532176e-04,
        3.47933107596021167570e-05,
    ];
    const QS: [f64; 4] = [
        -2.40339491173441421878e+00,
        2.02094576023350569471e+00,
        -6.88283971605453293030e-01,
        7.70381505559019352791e-02,
    ];
    let ok = W::lt(x.abs(), W::c(0.5));
    let x0 = safe(ok, x, 0.0);
    let z = x0 * x0;
    let p = z
        * (W::c(PS[0])
            + z * (W::c(PS[1])
                + z * (W::c(PS[2]) + z * (W::c(PS[3]) + z * (W::c(PS[4]) + z * W::c(PS[5]))))));
    let q = W::c(1.0) + z * (W::c(QS[0]) + z * (W::c(QS[1]) + z * (W::c(QS[2]) + z * W::c(QS[3]))));
    let result = x0 + x0 * (p / q);
    if W::any(W::not(ok)) {
        return W::sel(ok, result, x.each(Float::asin));
    }
    result
}

impl Wide for f64 {
    type Truth = bool;
    #[inline(always)]
    fn c(value: f64) -> Self {
        value
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::from_bits(self.to_bits() & !(1 << 63))
    }
    #[inline(always)]
    fn lt(a: Self, b: Self) -> bool {
        a < b
    }
    #[inline(always)]
    fn le(a: Self, b: Self) -> bool {
        a <= b
    }
    #[inline(always)]
    fn both(a: bool, b: bool) -> bool {
        a & b
    }
    #[inline(always)]
    fn not(a: bool) -> bool {
        !a
    }
    #[inline(always)]
    fn any(a: bool) -> bool {
        a
    }
    #[inline(always)]
    fn sel(truth: bool, yes: Self, no: Self) -> Self {
        if truth {
            yes
        } else {
            no
        }
    }
    #[inline(always)]
    fn bit(q: Self, bit: u32) -> bool {
        ((q + MAGIC).to_bits() >> bit) & 1 == 1
    }
    #[inline(always)]
    fn log_parts(x: Self) -> (Self, Self, Self, u64) {
        let bits = x.to_bits();
        let e = (bits >> 52) as i64 - 1023;
        let m = (bits & MANTISSA) | ONE;
        let cell = (m + CELL_HALF) & !(2 * CELL_HALF - 1);
        let j = (cell - ONE) >> CELL_SHIFT;
        (f64::from_bits(m), f64::from_bits(cell), e as f64, j)
    }
    type Index = u64;
    #[inline(always)]
    fn index(q: Self) -> u64 {
        (q + MAGIC).to_bits().wrapping_sub(MAGIC.to_bits())
    }
    #[inline(always)]
    fn gather<const L: usize>(table: &[f64; L], i: u64) -> Self {
        const { assert!(L.is_power_of_two()) };
        table[i as usize & (L - 1)]
    }
    #[inline(always)]
    fn exp_scale(i: u64) -> Self {
        f64::from_bits((i.wrapping_add(EXP_BIAS) >> EXP_SHIFT) << 52)
    }
    #[inline(always)]
    fn each(self, f: fn(f64) -> f64) -> Self {
        outside(self, f)
    }
    #[inline(always)]
    fn each2(self, other: Self, f: fn(f64, f64) -> f64) -> Self {
        outside2(self, other, f)
    }
}

/// `f(x)` for an argument outside a function's fast range, behind a call
/// the optimizer cannot hoist: the standard library's functions are LLVM
/// intrinsics it may evaluate speculatively, which turned the rare branch
/// to them into a call on every evaluation.
#[cold]
#[inline(never)]
pub(super) fn outside(x: f64, f: fn(f64) -> f64) -> f64 {
    f(x)
}

/// `f(x, y)` as [`outside`].
#[cold]
#[inline(never)]
pub(super) fn outside2(x: f64, y: f64, f: fn(f64, f64) -> f64) -> f64 {
    f(x, y)
}
