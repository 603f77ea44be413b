//! flightgen's own elementary functions (`flightgen::batch::elementary`)
//! against the standard library's, and their vector forms against the
//! scalar ones.
//!
//! The kernels call `atan2` and `asin` from there (the `polynomial_elementary`
//! rewrite of codegen; `--exact` calls the standard library's instead), so
//! these bounds are that rewrite's: each result within 2 ε relative of the
//! standard library's (measured worst at these points: 1.0 ε for every function
//! but `pow`), `pow(x, y)` within (4 + 8·|y ln x|) ε, the error of forming
//! `y ln x` (measured worst 210 ε at |y ln x| ≈ 44). Where a function hands
//! its argument to the standard library (outside its fast range, NaN, ±∞,
//! ±0), the bits must be the standard library's. And a vector lane must be
//! the scalar function's bits: `F64x4` (when this CPU has AVX2) and the
//! portable `Lanes<f64, 4>`.

use flightgen::batch::elementary::{self as e};
use flightgen::batch::{Elementary, Lane};
use flightgen::Lanes;

const POINTS: usize = 200_000;

/// |a − b| in units of ε·|b| (0 for the same value, or NaN and NaN).
fn eps(a: f64, b: f64) -> f64 {
    if a == b || (a.is_nan() && b.is_nan()) {
        0.0
    } else {
        (a - b).abs() / (b.abs() * f64::EPSILON)
    }
}

fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

/// `±m·10^k`, k uniform in `[low, high)`.
fn spread(rng: &mut fastrand::Rng, low: f64, high: f64) -> f64 {
    let sign = if rng.bool() { -1.0 } else { 1.0 };
    sign * (1.0 + 9.0 * rng.f64()) * 10f64.powf(low + (high - low) * rng.f64())
}

/// Values each function must hand to the standard library unchanged.
const SPECIAL: [f64; 12] = [
    0.0,
    -0.0,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NAN,
    1e300,
    -1e300,
    5e-324,
    f64::MIN_POSITIVE,
    0.5,
    -1.0,
    1.0,
];

#[test]
fn sin_and_cos_within_two_eps() {
    let mut rng = fastrand::Rng::with_seed(1);
    let mut worst: f64 = 0.0;
    for _ in 0..POINTS {
        let x = spread(&mut rng, -6.0, 5.0);
        let (s, c) = e::sin_cos(x);
        worst = worst.max(eps(s, x.sin())).max(eps(c, x.cos()));
    }
    assert!(worst <= 2.0, "sin_cos: worst {worst} ε");
    for x in SPECIAL.into_iter().chain([1e5 + 1.0, -3e7]) {
        let (s, c) = e::sin_cos(x);
        if x.is_nan() || x.abs() > 1e5 {
            assert!(same(s, x.sin()) && same(c, x.cos()), "sin_cos({x:e})");
        }
    }
    // Odd: the sign of zero is kept.
    assert!(same(e::sin_cos(-0.0).0, -0.0));
}

#[test]
fn exp_within_two_eps() {
    let mut rng = fastrand::Rng::with_seed(2);
    let mut worst: f64 = 0.0;
    for _ in 0..POINTS {
        let x = (rng.f64() * 2.0 - 1.0) * 720.0;
        worst = worst.max(eps(e::exp(x), x.exp()));
    }
    assert!(worst <= 2.0, "exp: worst {worst} ε");
    for x in SPECIAL.into_iter().chain([709.0, -709.0, 745.0]) {
        if x.is_nan() || x.abs() > 708.0 {
            assert!(same(e::exp(x), x.exp()), "exp({x:e})");
        }
    }
}

#[test]
fn pow_within_the_error_of_y_ln_x() {
    let mut rng = fastrand::Rng::with_seed(3);
    let mut worst: f64 = 0.0;
    for _ in 0..POINTS {
        let (x, y) = (
            spread(&mut rng, -3.0, 3.0).abs(),
            (rng.f64() * 2.0 - 1.0) * 40.0,
        );
        let (got, want) = (e::pow(x, y), x.powf(y));
        let t = (y * x.ln()).abs();
        let error = eps(got, want);
        assert!(
            error <= 4.0 + 8.0 * t,
            "pow({x:e}, {y:e}): {got:e} vs {want:e}, {error} ε"
        );
        worst = worst.max(error);
    }
    assert!(
        worst > 0.0,
        "pow never differed: the test is not reaching the polynomial"
    );
    for x in SPECIAL {
        for y in SPECIAL {
            if !((f64::MIN_POSITIVE..f64::INFINITY).contains(&x) && y.is_finite()) {
                assert!(same(e::pow(x, y), x.powf(y)), "pow({x:e}, {y:e})");
            }
        }
    }
}

/// Just above and just below 1 (where `ln` takes its first and its last
/// cell), `ln x` is tiny and a large `y` scales its error: the table's
/// exact cells keep `pow` within the same bound there.
#[test]
fn pow_keeps_its_bound_next_to_one() {
    let mut rng = fastrand::Rng::with_seed(7);
    for _ in 0..POINTS {
        let x = 1.0 + (rng.f64() * 2.0 - 1.0) * 10f64.powf(-12.0 + 10.0 * rng.f64());
        let y = (rng.f64() * 2.0 - 1.0) * 10f64.powf(12.0 * rng.f64());
        let (got, want) = (e::pow(x, y), x.powf(y));
        let t = (y * x.ln()).abs();
        assert!(
            eps(got, want) <= 4.0 + 8.0 * t,
            "pow({x:e}, {y:e}): {got:e} vs {want:e}"
        );
    }
}

#[test]
fn atan2_within_two_eps() {
    let mut rng = fastrand::Rng::with_seed(4);
    let mut worst: f64 = 0.0;
    for _ in 0..POINTS {
        let (y, x) = (spread(&mut rng, -4.0, 4.0), spread(&mut rng, -4.0, 4.0));
        worst = worst.max(eps(y.poly_atan2(x), y.atan2(x)));
    }
    assert!(worst <= 2.0, "atan2: worst {worst} ε");
    for y in SPECIAL {
        for x in SPECIAL {
            if !(x.abs() > 0.0 && y.abs() > 0.0 && x.is_finite() && y.is_finite()) {
                assert!(same(y.poly_atan2(x), y.atan2(x)), "atan2({y:e}, {x:e})");
            }
        }
    }
}

#[test]
fn asin_within_two_eps() {
    let mut rng = fastrand::Rng::with_seed(5);
    let mut worst: f64 = 0.0;
    for _ in 0..POINTS {
        let x = if rng.bool() {
            rng.f64() * 2.0 - 1.0
        } else {
            spread(&mut rng, -12.0, -0.3)
        };
        worst = worst.max(eps(x.poly_asin(), x.asin()));
    }
    assert!(worst <= 2.0, "asin: worst {worst} ε");
    for x in SPECIAL.into_iter().chain([0.75, -0.999, 2.0]) {
        if x.is_nan() || x.abs() >= 0.5 {
            assert!(same(x.poly_asin(), x.asin()), "asin({x:e})");
        }
    }
    assert!(same((-0.0f64).poly_asin(), -0.0));
}

/// `f32` evaluates in `f64` and rounds once.
#[test]
fn f32_is_the_f64_function_rounded() {
    let mut rng = fastrand::Rng::with_seed(6);
    for _ in 0..POINTS / 10 {
        let (y, x) = (
            spread(&mut rng, -3.0, 3.0) as f32,
            spread(&mut rng, -3.0, 3.0) as f32,
        );
        let want = f64::from(y).poly_atan2(f64::from(x)) as f32;
        assert_eq!(y.poly_atan2(x).to_bits(), want.to_bits());
        let a = (rng.f32() * 2.0 - 1.0) * 0.6;
        assert_eq!(
            a.poly_asin().to_bits(),
            (f64::from(a).poly_asin() as f32).to_bits()
        );
    }
}

/// A lane's argument: the fast range mostly, one time in eight a value
/// the standard library handles.
fn draw(rng: &mut fastrand::Rng) -> f64 {
    if rng.u8(0..8) == 0 {
        SPECIAL[rng.usize(0..SPECIAL.len())]
    } else {
        spread(rng, -4.0, 3.0)
    }
}

/// Each lane of `lanes` is `scalar` of that lane's arguments, bit for bit.
fn check(name: &str, a: [f64; 4], b: [f64; 4], lanes: [f64; 4], scalar: impl Fn(f64, f64) -> f64) {
    for k in 0..4 {
        let want = scalar(a[k], b[k]);
        assert!(
            same(lanes[k], want),
            "{name} lane {k} of {a:?}, {b:?}: {} vs {want}",
            lanes[k]
        );
    }
}

/// The kernels' functions on four lanes at once, mixing fast-range and
/// standard-library arguments.
fn kernel_functions_agree<L: Lane<f64, 4>>() {
    let mut rng = fastrand::Rng::with_seed(7);
    for _ in 0..POINTS / 4 {
        let a: [f64; 4] = core::array::from_fn(|_| draw(&mut rng));
        let b: [f64; 4] = core::array::from_fn(|_| draw(&mut rng));
        let (va, vb) = (L::load(&a), L::load(&b));
        check("atan2", a, b, va.poly_atan2(vb).to_array(), |a, b| {
            a.poly_atan2(b)
        });
        check("asin", a, b, va.poly_asin().to_array(), |a, _| {
            a.poly_asin()
        });
    }
}

/// The other functions, on a type that implements [`e::Wide`].
fn wide_functions_agree<L: Lane<f64, 4> + e::Wide>() {
    let mut rng = fastrand::Rng::with_seed(8);
    for _ in 0..POINTS / 4 {
        let a: [f64; 4] = core::array::from_fn(|_| draw(&mut rng));
        let b: [f64; 4] = core::array::from_fn(|_| draw(&mut rng));
        let (va, vb) = (L::load(&a), L::load(&b));
        let (s, c) = e::sin_cos(va);
        check("sin", a, b, s.to_array(), |a, _| e::sin_cos(a).0);
        check("cos", a, b, c.to_array(), |a, _| e::sin_cos(a).1);
        check("exp", a, b, e::exp(va).to_array(), |a, _| e::exp(a));
        check("pow", a, b, e::pow(va, vb).to_array(), e::pow);
    }
}

#[test]
fn portable_lanes_are_the_scalar_functions() {
    kernel_functions_agree::<Lanes<f64, 4>>();
}

#[test]
fn avx_lanes_are_the_scalar_functions() {
    #[cfg(target_arch = "x86_64")]
    if flightgen::avx2_available() {
        kernel_functions_agree::<flightgen::batch::F64x4>();
        wide_functions_agree::<flightgen::batch::F64x4>();
    }
}
