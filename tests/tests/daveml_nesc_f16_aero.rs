//! The generated NESC F-16 aerodynamics (`nesc_f16_aero`, imported from
//! `derive/daveml/nesc-f16/aero.dml`) against the hand-written build-up of
//! `flightgen_tests::nesc_f16_aero_reference` at random points inside and
//! beyond every table edge, on breakpoints and at zero sideslip; and its
//! Jacobian kernel against central finite differences away from the kinks.

use flightgen::generated as g;
use flightgen_tests::finite_difference;
use flightgen_tests::nesc_f16_aero_reference::AeroReference;

const POINTS: usize = 2_000;
/// `|kernel − reference| ≤ TOLERANCE · max(1, |reference|)`: the same
/// arithmetic in another order (unit conversions, interpolation weights).
const TOLERANCE: f64 = 1e-12;
/// Finite differences of piecewise-linear tables away from their kinks are
/// exact up to rounding, O(ε / h) ≈ 4e-11 of the values' scale.
const FD_TOLERANCE: f64 = 1e-7;
const DEG: f64 = std::f64::consts::PI / 180.0;

fn kernel(x: &[f64; 9]) -> [f64; 9] {
    let mut y = [f64::NAN; 9];
    g::nesc_f16_aero::nesc_f16_aero(x, &mut y);
    y
}

/// V m/s, α, β rad, p, q, r rad/s, δe, δa, δr rad: beyond every edge.
fn random_point(rng: &mut fastrand::Rng, breakpoints: &[Vec<f64>; 3]) -> [f64; 9] {
    let mut uniform = |low: f64, high: f64| low + (high - low) * rng.f64();
    let mut x = [
        uniform(-5.0, 400.0),
        uniform(-20.0, 60.0) * DEG,
        uniform(-40.0, 40.0) * DEG,
        uniform(-3.0, 3.0),
        uniform(-3.0, 3.0),
        uniform(-3.0, 3.0),
        uniform(-30.0, 30.0) * DEG,
        uniform(-25.0, 25.0) * DEG,
        uniform(-35.0, 35.0) * DEG,
    ];
    // One point in four puts α, β or δe exactly on a breakpoint (or β on 0).
    match rng.usize(0..8) {
        0 => x[1] = breakpoints[0][rng.usize(0..breakpoints[0].len())] * DEG,
        1 => x[2] = breakpoints[1][rng.usize(0..breakpoints[1].len())] * DEG,
        2 => x[6] = breakpoints[2][rng.usize(0..breakpoints[2].len())] * DEG,
        3 => x[2] = 0.0,
        _ => {}
    }
    x
}

#[test]
fn kernel_equals_the_hand_written_build_up_everywhere() {
    let reference = AeroReference::load();
    let breakpoints = reference.breakpoints_deg();
    let mut rng = fastrand::Rng::with_seed(0x0DA7E);
    let mut worst = 0.0_f64;
    for _ in 0..POINTS {
        let x = random_point(&mut rng, &breakpoints);
        let (actual, expected) = (kernel(&x), reference.evaluate(&x));
        for k in 0..9 {
            let error = (actual[k] - expected[k]).abs() / expected[k].abs().max(1.0);
            assert!(
                error <= TOLERANCE,
                "at {x:?}: output {k} is {:e}, the reference {:e}",
                actual[k],
                expected[k]
            );
            worst = worst.max(error);
        }
    }
    eprintln!("{POINTS} points, worst relative error {worst:e}");
}

/// The Jacobian kernel's nonzeros as a dense 9 × 9 matrix (row: output, column: input).
fn jacobian(nonzeros: &[f64]) -> nalgebra::SMatrix<f64, 9, 9> {
    flightgen_tests::dense_from_ccs(
        &g::nesc_f16_aero_jacobian::DY_DX_COLIND,
        &g::nesc_f16_aero_jacobian::DY_DX_ROW,
        nonzeros,
    )
}

/// True when every table argument is at least `margin` (deg) from each kink
/// (the breakpoints, the clamped edges, β = 0) and V is above 30 m/s, where
/// the 1/V of the damping terms is smooth on the scale of the step.
fn off_the_kinks(x: &[f64; 9], breakpoints: &[Vec<f64>; 3], margin: f64) -> bool {
    let clear = |value: f64, points: &[f64]| points.iter().all(|p| (value - p).abs() > margin);
    let (alpha, beta, el) = (x[1] / DEG, x[2] / DEG, x[6] / DEG);
    clear(alpha, &breakpoints[0])
        && clear(beta, &breakpoints[1])
        && clear(beta.abs(), &[0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0])
        && clear(el, &breakpoints[2])
        && x[0] > 30.0
}

#[test]
fn jacobian_kernel_equals_finite_differences_off_the_kinks() {
    let reference = AeroReference::load();
    let breakpoints = reference.breakpoints_deg();
    let mut rng = fastrand::Rng::with_seed(0x0DA7F);
    let typical = [100.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0];
    let (mut checked, mut worst) = (0, 0.0_f64);
    while checked < 500 {
        let x = random_point(&mut rng, &breakpoints);
        if !off_the_kinks(&x, &breakpoints, 0.01) {
            continue;
        }
        let mut nonzeros = [f64::NAN; g::nesc_f16_aero_jacobian::DY_DX_NNZ];
        g::nesc_f16_aero_jacobian::nesc_f16_aero_jacobian(&x, &mut nonzeros);
        let exact = jacobian(&nonzeros);
        let differences = finite_difference::jacobian(kernel, &x, &typical);
        for j in 0..9 {
            for i in 0..9 {
                let (a, b) = (exact[(i, j)], differences[j * 9 + i]);
                let error = (a - b).abs() / b.abs().max(1.0);
                assert!(
                    error <= FD_TOLERANCE,
                    "at {x:?}: d y{i} / d x{j} is {a:e}, differences give {b:e}"
                );
                worst = worst.max(error);
            }
        }
        checked += 1;
    }
    eprintln!("{checked} points, worst relative error {worst:e}");
}

/// The file writes Cl0 and Cn0 as `β < 0 ? −T(|β|) : T(|β|)`. AD of fabs
/// would give d|β|/dβ = sign(0) = 0 exactly at β = 0 and drop the table's
/// slope there, where every wings-level trim is (derive/README.md, "the AD
/// trap"); the reader's `abs` takes the right-hand derivative, so the slope
/// is the table's on both sides and at 0 (docs/daveml.md, "The supported
/// subset").
#[test]
fn at_zero_sideslip_the_files_form_keeps_the_tables_slope() {
    let x0 = [150.0, 5.0 * DEG, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let slope = |beta: f64| {
        let mut x = x0;
        x[2] = beta;
        let mut nonzeros = [f64::NAN; g::nesc_f16_aero_jacobian::DY_DX_NNZ];
        g::nesc_f16_aero_jacobian::nesc_f16_aero_jacobian(&x, &mut nonzeros);
        jacobian(&nonzeros)[(6, 2)] // ∂Cl/∂β
    };
    // Cl0(α = 5°, |β| = 5°) = −0.012 (0 at β = 0): slope −0.012 per 5°.
    let table_slope = -0.012 / (5.0 * DEG);
    for beta in [-1e-9, 0.0, 1e-9] {
        assert!(
            (slope(beta) - table_slope).abs() < 1e-9,
            "β = {beta}: {}",
            slope(beta)
        );
    }
}
