//! Table kernels against CasADi's own evaluation of the same functions
//! (`flightgen_tests::table_samples`: points inside every grid, beyond every
//! edge, exactly on every breakpoint and one ulp either side of it), finite
//! differences, NaN and extreme arguments; and the snapshot of a table
//! kernel's source.

use std::fs;

use flightgen::generated as g;
use flightgen_tests::{repo_root, table_samples};

/// `|a − b| ≤ TOLERANCE · max(1, |b|)`. The lookups do CasADi's arithmetic
/// in CasADi's order (codegen/src/emit/table.rs), but for slopes multiplied
/// by 1/h where CasADi divides by h, so values agree to the bit and slopes to
/// an ulp; the example model's own arithmetic around them goes through
/// codegen's default rewrites (ARCHITECTURE.md), which may move the last bit.
const TOLERANCE: f64 = 1e-14;

/// Runs `kernel` at every sample point and asserts agreement with CasADi;
/// returns the number of points and the worst error.
fn compare<const N: usize, const M: usize>(
    name: &str,
    kernel: impl Fn(&[f64; N], &mut [f64; M]),
) -> (usize, f64) {
    let (points, worst) = table_samples::compare(name, kernel);
    let (x, k, actual, expected, error) = worst.expect("samples");
    assert!(
        error <= TOLERANCE,
        "{name} at {x:?}: output {k} is {actual:e}, CasADi gives {expected:e} (error {error:e})"
    );
    (points, error)
}

#[test]
fn table_lookups_and_slopes_equal_casadi_at_every_kind_of_point() {
    let results = [
        compare("table_cz0", g::table_cz0::table_cz0),
        compare("table_dlda", g::table_dlda::table_dlda),
        compare("table_cl", g::table_cl::table_cl),
        compare("table_temperature", g::table_temperature::table_temperature),
        compare("table_thrust", g::table_thrust::table_thrust),
    ];
    let points: usize = results.iter().map(|(n, _)| n).sum();
    assert!(points >= 10_000, "only {points} points");
    let worst = results.iter().map(|(_, e)| *e).fold(0.0, f64::max);
    eprintln!("{points} points, worst error {worst:e}");
}

#[test]
fn example_model_and_its_derivatives_equal_casadi() {
    let worst = [
        compare("table_example", g::table_example::table_example),
        compare(
            "table_example_jacobian",
            g::table_example_jacobian::table_example_jacobian,
        ),
        compare(
            "table_example_gradient",
            g::table_example_gradient::table_example_gradient,
        ),
    ]
    .iter()
    .map(|(_, e)| *e)
    .fold(0.0, f64::max);
    eprintln!("example kernels: worst error {worst:e}");
}

/// Every breakpoint of each axis is in the samples with its two neighbours
/// one ulp away, and CasADi's slope there is one-sided: the test above then
/// checks the side. Here: the side is the right-hand segment, and it matters.
#[test]
fn the_slope_at_a_breakpoint_is_the_right_hand_segment() {
    let slope = |alpha: f64| {
        let mut y = [0.0; 2];
        g::table_cz0::table_cz0(&[alpha], &mut y);
        y[1]
    };
    let value = |alpha: f64| {
        let mut y = [0.0; 2];
        g::table_cz0::table_cz0(&[alpha], &mut y);
        y[0]
    };
    for breakpoint in [-5.0, 0.0, 5.0, 20.0, 40.0] {
        let right = (value(breakpoint + 5.0) - value(breakpoint)) / 5.0;
        let left = (value(breakpoint) - value(breakpoint - 5.0)) / 5.0;
        assert!((left - right).abs() > 1e-4, "{breakpoint}: no kink to test");
        assert!((slope(breakpoint) - right).abs() <= 1e-15, "{breakpoint}");
        let below = next_down(breakpoint);
        assert!(below < breakpoint);
        assert!((slope(below) - left).abs() <= 1e-15, "{breakpoint}");
    }
}

/// The largest float below `x` (finite `x`).
fn next_down(x: f64) -> f64 {
    if x == 0.0 {
        -f64::from_bits(1)
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() - 1)
    } else {
        f64::from_bits(x.to_bits() + 1)
    }
}

#[test]
fn jacobian_equals_central_differences_of_the_values() {
    let mut rng = fastrand::Rng::with_seed(10);
    let mut checked = 0;
    while checked < 300 {
        let x: [f64; 6] = [
            -0.4 + 1.4 * rng.f64(),
            -0.7 + 1.4 * rng.f64(),
            -0.4 + 0.8 * rng.f64(),
            -2_000.0 + 42_000.0 * rng.f64(),
            -0.2 + 1.4 * rng.f64(),
            -10.0 + 120.0 * rng.f64(),
        ];
        let mut jacobian = [0.0; g::table_example_jacobian::DY_DX_NNZ];
        g::table_example_jacobian::table_example_jacobian(&x, &mut jacobian);
        let steps = [1e-7, 1e-7, 1e-7, 1e-3, 1e-7, 1e-5];
        let mut differences = [[0.0; 6]; 6];
        let mut kinked = false;
        for (j, &h) in steps.iter().enumerate() {
            let (mut plus, mut minus) = (x, x);
            plus[j] += h;
            minus[j] -= h;
            let (mut y_plus, mut y_minus, mut y) = ([0.0; 6], [0.0; 6], [0.0; 6]);
            g::table_example::table_example(&plus, &mut y_plus);
            g::table_example::table_example(&minus, &mut y_minus);
            g::table_example::table_example(&x, &mut y);
            for i in 0..6 {
                differences[i][j] = (y_plus[i] - y_minus[i]) / (2.0 * h);
                // A breakpoint between x − h and x + h: the one-sided
                // differences disagree; such points are for the test above.
                let forward = (y_plus[i] - y[i]) / h;
                let backward = (y[i] - y_minus[i]) / h;
                kinked |= (forward - backward).abs() > 1e-6 * forward.abs().max(1.0);
            }
        }
        if kinked {
            continue;
        }
        let (colind, row) = (
            g::table_example_jacobian::DY_DX_COLIND,
            g::table_example_jacobian::DY_DX_ROW,
        );
        for j in 0..6 {
            for k in colind[j]..colind[j + 1] {
                let (exact, fd) = (jacobian[k], differences[row[k]][j]);
                assert!(
                    (exact - fd).abs() <= 1e-6 * exact.abs().max(1.0),
                    "d y{} / d x{j} at {x:?}: {exact} vs {fd}",
                    row[k]
                );
            }
        }
        checked += 1;
    }
}

/// Runs `kernel` at `x` and returns its outputs.
fn run<const N: usize, const M: usize>(
    kernel: fn(&[f64; N], &mut [f64; M]),
    x: [f64; N],
) -> [f64; M] {
    let mut y = [0.0; M];
    kernel(&x, &mut y);
    y
}

#[test]
fn nan_in_gives_nan_out() {
    for axis in 0..2 {
        let mut x = [10.0, 5.0];
        x[axis] = f64::NAN;
        assert!(
            run(g::table_dlda::table_dlda, x).iter().all(|v| v.is_nan()),
            "{x:?}"
        );
    }
    assert!(run(g::table_cz0::table_cz0, [f64::NAN])
        .iter()
        .all(|v| v.is_nan()));
    assert!(run(g::table_temperature::table_temperature, [f64::NAN])
        .iter()
        .all(|v| v.is_nan()));
    for axis in 0..3 {
        let mut x = [20_000.0, 0.5, 60.0];
        x[axis] = f64::NAN;
        assert!(
            run(g::table_thrust::table_thrust, x)
                .iter()
                .all(|v| v.is_nan()),
            "{x:?}"
        );
    }
}

#[test]
fn extreme_arguments_neither_panic_nor_leave_the_edge_rule() {
    for x in [
        1e300,
        -1e300,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::MAX,
        f64::MIN_POSITIVE,
    ] {
        let _ = run(g::table_dlda::table_dlda, [x, -x]);
        let _ = run(g::table_temperature::table_temperature, [x]);
        // Clamped: the value at the edge, slope 0 outside.
        let far = run(g::table_thrust::table_thrust, [x, 0.5, 60.0]);
        let edge = run(
            g::table_thrust::table_thrust,
            [if x > 0.0 { 50_000.0 } else { 0.0 }, 0.5, 60.0],
        );
        if x.abs() > 50_000.0 {
            assert_eq!(far[0], edge[0], "{x}");
            assert_eq!(far[1], 0.0, "{x}");
        }
    }
    // f32 too: the same code, generic.
    let mut y = [0.0f32; 3];
    g::table_dlda::table_dlda(&[f32::INFINITY, f32::NAN], &mut y);
    g::table_dlda::table_dlda(&[12.5f32, -3.0], &mut y);
    let mut y64 = [0.0; 3];
    g::table_dlda::table_dlda(&[12.5, -3.0], &mut y64);
    assert!((f64::from(y[0]) - y64[0]).abs() <= 1e-6);
}

/// The code of a table kernel, by its structure rather than by a copy of
/// it (the checked-in `core/src/generated/table_dlda.rs` is the reviewed
/// copy, and `freshness.rs` holds it to codegen): the index is found in
/// O(1), without a loop; the kernel finds each axis's cell once and makes
/// one fetch of the cell's 2ⁿ corners for the value and both slopes.
#[test]
fn a_table_kernel_indexes_in_constant_time_and_fetches_its_cell_once() {
    let path = repo_root().join("ir/table_dlda.json");
    let json = fs::read_to_string(&path).unwrap();
    let options = flightgen_codegen::Options::default();
    let source = flightgen_codegen::generate_kernel(&json, "table_dlda.json", &options)
        .unwrap()
        .source;
    let (tables, kernel) = source
        .split_once("pub fn table_dlda<")
        .expect("the kernel function");
    let tables = &tables[tables.find("pub mod tables").expect("the tables module")..];
    for looping in ["for ", "while ", "loop {"] {
        assert!(
            !tables.contains(looping),
            "the lookup loops ({looping:?}):\n{tables}"
        );
    }
    let count = |text: &str, what: &str| text.matches(what).count();
    let axes = g::table_dlda::X_NNZ;
    for axis in 0..axes {
        assert_eq!(
            count(kernel, &format!("tables::dlda::cell{axis}(")),
            1,
            "{kernel}"
        );
    }
    assert_eq!(count(kernel, "tables::dlda::lookup_at("), 1, "{kernel}");
    assert_eq!(count(tables, "VALUES[base + "), 1 << axes, "{tables}");
}
