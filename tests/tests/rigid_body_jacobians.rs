//! The exact Jacobians of the generated rigid-body kernels.
//!
//! 1. The fused kernels return bit for bit what the separate kernels return:
//!    they evaluate the same expressions.
//! 2. The Jacobians agree with central differences of the hand-written
//!    reference (not of the kernels): `|kernel − difference| ≤ 1e-6 ·
//!    max(1, |difference|)`, with the step `ε^(1/3) · max(c_j, |x_j|)` of
//!    `finite_difference::step`. That step leaves a truncation error of
//!    O(h² f''') and a rounding error of O(ε |f| / h), both below 1e-7 in
//!    this norm for the magnitudes sampled here. Entries outside the kernel's
//!    sparsity pattern must difference to exactly zero: a variable that does
//!    not enter an equation cannot change it at all.
//! 3. At steady longitudinal equilibria the Jacobians equal the hand-written
//!    small-perturbation matrices A and B of section 4.2:
//!    `|kernel − hand| ≤ 1e-12 · max(1, |hand|)`, rounding only.
//!
//! Units: the states are compared in SI units (c_j = 1). The inputs are
//! measured in units of the vehicle's weight m g (forces) and of its largest
//! moment of inertia times 1 rad/s² (moments): in newtons, ∂u̇/∂X = 1/m is
//! 3e-6 for a transport, and the `max(1, ·)` floor of the norm would check
//! nothing. `∂ẋ/∂u` is compared after multiplying column j by c_j.

use flightgen::generated::{
    rigid_body_dxdot_du::{self as dxdot_du_kernel, rigid_body_dxdot_du},
    rigid_body_dxdot_dx::{self as dxdot_dx_kernel, rigid_body_dxdot_dx},
    rigid_body_full_tensor_fused::{self as full_tensor_fused, rigid_body_full_tensor_fused},
    rigid_body_full_tensor_xdot::rigid_body_full_tensor_xdot,
    rigid_body_fused::{self as fused, rigid_body_fused},
    rigid_body_xdot::rigid_body_xdot,
};
use flightgen::layout::{FORCE_MOMENT_NAMES, STATE_NAMES};
use flightgen::rigid_body::{
    RigidBodyParams, FULL_TENSOR_FUSED_DXDOT_DU, FULL_TENSOR_FUSED_DXDOT_DX, FUSED_DXDOT_DU,
    FUSED_DXDOT_DX,
};
use flightgen::sparse::{scatter_ccs, Sparsity};
use flightgen_tests::compare::{assert_close, matrix_label, scale_columns};
use flightgen_tests::finite_difference;
use flightgen_tests::reference::rigid_body::{self as reference, LongitudinalEquilibrium};
use flightgen_tests::sample::Sampler;
use nalgebra::SMatrix;

/// Random cases per test.
const CASES: usize = 1000;
/// Kernel against central differences; see the module documentation.
const DIFFERENCE_TOLERANCE: f64 = 1e-6;
/// Kernel against the hand-written small-perturbation matrices.
const SMALL_PERTURBATION_TOLERANCE: f64 = 1e-12;

const DXDOT_DX_PATTERN: Sparsity = Sparsity::new(
    dxdot_dx_kernel::DXDOT_DX_NROW,
    dxdot_dx_kernel::DXDOT_DX_NCOL,
    &dxdot_dx_kernel::DXDOT_DX_COLIND,
    &dxdot_dx_kernel::DXDOT_DX_ROW,
);
const DXDOT_DU_PATTERN: Sparsity = Sparsity::new(
    dxdot_du_kernel::DXDOT_DU_NROW,
    dxdot_du_kernel::DXDOT_DU_NCOL,
    &dxdot_du_kernel::DXDOT_DU_COLIND,
    &dxdot_du_kernel::DXDOT_DU_ROW,
);

fn sampler(seed: u64) -> Sampler<impl FnMut() -> f64> {
    let mut rng = fastrand::Rng::with_seed(seed);
    Sampler::new(move || rng.f64())
}

/// States are compared in SI units.
const STATE_SCALES: [f64; 12] = [1.0; 12];

/// The input units of the module documentation: `m g` for the forces, the
/// largest moment of inertia (times 1 rad/s²) for the moments.
fn input_scales(p: &[f64]) -> [f64; 6] {
    let weight = p[0] * p[1];
    let inertia = p[2].max(p[3]).max(p[4]);
    [weight, weight, weight, inertia, inertia, inertia]
}

fn random_case<F: FnMut() -> f64>(sample: &mut Sampler<F>) -> ([f64; 12], [f64; 6], [f64; 6]) {
    let p = sample.symmetric_params();
    let x = sample.state();
    let u = sample.input(p[0], p[1], p[2].max(p[3]).max(p[4]));
    (x, u, p)
}

/// The separate Jacobian kernels, scattered to dense.
fn separate_jacobians(
    x: &[f64; 12],
    u: &[f64; 6],
    p: &[f64; 6],
) -> (SMatrix<f64, 12, 12>, SMatrix<f64, 12, 6>) {
    let mut dx = [0.0; dxdot_dx_kernel::DXDOT_DX_NNZ];
    let mut du = [0.0; dxdot_du_kernel::DXDOT_DU_NNZ];
    rigid_body_dxdot_dx(x, u, p, &mut dx);
    rigid_body_dxdot_du(x, u, p, &mut du);
    let (mut dense_dx, mut dense_du) = (SMatrix::zeros(), SMatrix::zeros());
    scatter_ccs(&DXDOT_DX_PATTERN, &dx, &mut dense_dx);
    scatter_ccs(&DXDOT_DU_PATTERN, &du, &mut dense_du);
    (dense_dx, dense_du)
}

/// Checks `kernel` against the central differences `difference` (both
/// column-major, columns in units of `col_scales`), and that every entry
/// outside `pattern` differences to exactly zero. Returns which pattern
/// entries were non-zero here.
fn check_against_differences(
    what: &str,
    kernel: &[f64],
    difference: &[f64],
    pattern: &Sparsity,
    col_names: &[&str],
    col_scales: &[f64],
) -> Vec<bool> {
    assert_close(
        what,
        &scale_columns(kernel, col_scales),
        &scale_columns(difference, col_scales),
        DIFFERENCE_TOLERANCE,
        matrix_label(&STATE_NAMES, col_names),
    );
    let mut nonzero = vec![false; kernel.len()];
    for (i, &value) in difference.iter().enumerate() {
        let (row, col) = (i % 12, i / 12);
        if pattern.contains(row, col) {
            nonzero[i] = kernel[i] != 0.0;
        } else {
            assert_eq!(
                value, 0.0,
                "{what}: ∂{}/∂{} differences to {value:e} but is outside the sparsity pattern",
                STATE_NAMES[row], col_names[col]
            );
        }
    }
    nonzero
}

/// Every structural non-zero must be numerically non-zero at some sampled
/// point, or the pattern carries dead entries.
fn assert_pattern_is_tight(
    what: &str,
    ever_nonzero: &[bool],
    pattern: &Sparsity,
    col_names: &[&str],
) {
    for (row, col) in pattern.positions() {
        assert!(
            ever_nonzero[col * 12 + row],
            "{what}: ∂{}/∂{} is in the pattern but zero at every sampled point",
            STATE_NAMES[row],
            col_names[col]
        );
    }
}

#[test]
fn fused_kernel_returns_exactly_what_the_separate_kernels_return() {
    let mut sample = sampler(0x1ac0_0001);
    assert_eq!(FUSED_DXDOT_DX, DXDOT_DX_PATTERN);
    assert_eq!(FUSED_DXDOT_DU, DXDOT_DU_PATTERN);
    for case in 0..CASES {
        let (x, u, p) = random_case(&mut sample);
        let mut xdot = [0.0; 12];
        let mut dx = [0.0; dxdot_dx_kernel::DXDOT_DX_NNZ];
        let mut du = [0.0; dxdot_du_kernel::DXDOT_DU_NNZ];
        rigid_body_xdot(&x, &u, &p, &mut xdot);
        rigid_body_dxdot_dx(&x, &u, &p, &mut dx);
        rigid_body_dxdot_du(&x, &u, &p, &mut du);

        let mut fused_xdot = [0.0; 12];
        let mut fused_dx = [0.0; fused::DXDOT_DX_NNZ];
        let mut fused_du = [0.0; fused::DXDOT_DU_NNZ];
        rigid_body_fused(&x, &u, &p, &mut fused_xdot, &mut fused_dx, &mut fused_du);
        // Compare bit patterns, so that −0 and NaN payloads count too.
        let bits = |values: &[f64]| values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&fused_xdot), bits(&xdot), "case {case}: xdot");
        assert_eq!(bits(&fused_dx), bits(&dx), "case {case}: dxdot_dx");
        assert_eq!(bits(&fused_du), bits(&du), "case {case}: dxdot_du");

        let p8 = sample.full_tensor_params();
        rigid_body_full_tensor_xdot(&x, &u, &p8, &mut xdot);
        let mut dx = [0.0; full_tensor_fused::DXDOT_DX_NNZ];
        let mut du = [0.0; full_tensor_fused::DXDOT_DU_NNZ];
        rigid_body_full_tensor_fused(&x, &u, &p8, &mut fused_xdot, &mut dx, &mut du);
        assert_eq!(
            bits(&fused_xdot),
            bits(&xdot),
            "case {case}: full-tensor xdot"
        );
    }
}

#[test]
fn symmetric_jacobians_match_central_differences_of_the_reference() {
    let mut sample = sampler(0x1ac0_0002);
    let mut ever_nonzero_dx = vec![false; 144];
    let mut ever_nonzero_du = vec![false; 72];
    for case in 0..CASES {
        let (x, u, p) = random_case(&mut sample);
        let (dx, du) = separate_jacobians(&x, &u, &p);
        let difference_dx = finite_difference::jacobian(
            |x| reference::state_derivative(x, &u, &p),
            &x,
            &STATE_SCALES,
        );
        let difference_du = finite_difference::jacobian(
            |u| reference::state_derivative(&x, u, &p),
            &u,
            &input_scales(&p),
        );
        let nonzero_dx = check_against_differences(
            &format!("case {case}: dxdot_dx"),
            dx.as_slice(),
            &difference_dx,
            &DXDOT_DX_PATTERN,
            &STATE_NAMES,
            &STATE_SCALES,
        );
        let nonzero_du = check_against_differences(
            &format!("case {case}: dxdot_du"),
            du.as_slice(),
            &difference_du,
            &DXDOT_DU_PATTERN,
            &FORCE_MOMENT_NAMES,
            &input_scales(&p),
        );
        for (ever, now) in ever_nonzero_dx.iter_mut().zip(nonzero_dx) {
            *ever |= now;
        }
        for (ever, now) in ever_nonzero_du.iter_mut().zip(nonzero_du) {
            *ever |= now;
        }
    }
    assert_pattern_is_tight(
        "dxdot_dx",
        &ever_nonzero_dx,
        &DXDOT_DX_PATTERN,
        &STATE_NAMES,
    );
    assert_pattern_is_tight(
        "dxdot_du",
        &ever_nonzero_du,
        &DXDOT_DU_PATTERN,
        &FORCE_MOMENT_NAMES,
    );
}

#[test]
fn full_tensor_jacobians_match_central_differences_of_the_reference() {
    let mut sample = sampler(0x1ac0_0003);
    for case in 0..CASES {
        let p = sample.full_tensor_params();
        let x = sample.state();
        let u = sample.input(p[0], p[1], p[2].max(p[3]).max(p[4]));
        let mut xdot = [0.0; 12];
        let mut dx = [0.0; full_tensor_fused::DXDOT_DX_NNZ];
        let mut du = [0.0; full_tensor_fused::DXDOT_DU_NNZ];
        rigid_body_full_tensor_fused(&x, &u, &p, &mut xdot, &mut dx, &mut du);
        let (mut dense_dx, mut dense_du) = (
            SMatrix::<f64, 12, 12>::zeros(),
            SMatrix::<f64, 12, 6>::zeros(),
        );
        scatter_ccs(&FULL_TENSOR_FUSED_DXDOT_DX, &dx, &mut dense_dx);
        scatter_ccs(&FULL_TENSOR_FUSED_DXDOT_DU, &du, &mut dense_du);
        let difference_dx = finite_difference::jacobian(
            |x| reference::state_derivative_full_tensor(x, &u, &p),
            &x,
            &STATE_SCALES,
        );
        let difference_du = finite_difference::jacobian(
            |u| reference::state_derivative_full_tensor(&x, u, &p),
            &u,
            &input_scales(&p),
        );
        check_against_differences(
            &format!("case {case}: full-tensor dxdot_dx"),
            dense_dx.as_slice(),
            &difference_dx,
            &FULL_TENSOR_FUSED_DXDOT_DX,
            &STATE_NAMES,
            &STATE_SCALES,
        );
        check_against_differences(
            &format!("case {case}: full-tensor dxdot_du"),
            dense_du.as_slice(),
            &difference_du,
            &FULL_TENSOR_FUSED_DXDOT_DU,
            &FORCE_MOMENT_NAMES,
            &input_scales(&p),
        );
    }
}

/// Two vehicles (one with a large Ixz) at level flight and in a climb, on
/// two headings.
fn equilibria() -> Vec<(&'static str, LongitudinalEquilibrium, [f64; 6])> {
    let transport = [2.9e5, 9.80665, 2.47e7, 4.49e7, 6.74e7, 1.32e6];
    let trainer = [1050.0, 9.81, 1300.0, 1800.0, 2900.0, -240.0];
    let level = |speed: f64, alpha: f64, psi0: f64| LongitudinalEquilibrium {
        u0: speed * alpha.cos(),
        w0: speed * alpha.sin(),
        theta0: alpha,
        psi0,
    };
    let climb = |speed: f64, alpha: f64, flight_path: f64, psi0: f64| LongitudinalEquilibrium {
        theta0: alpha + flight_path,
        ..level(speed, alpha, psi0)
    };
    vec![
        (
            "transport, level, north",
            level(230.0, 0.04, 0.0),
            transport,
        ),
        (
            "transport, climbing 6°, heading 250°",
            climb(160.0, 0.09, 6f64.to_radians(), 250f64.to_radians()),
            transport,
        ),
        (
            "trainer, level, heading 40°",
            level(55.0, 0.07, 40f64.to_radians()),
            trainer,
        ),
        (
            "trainer, climbing 12°, heading −135°",
            climb(35.0, 0.15, 12f64.to_radians(), -135f64.to_radians()),
            trainer,
        ),
    ]
}

#[test]
fn jacobians_at_steady_flight_equal_the_hand_written_small_perturbation_matrices() {
    for (name, equilibrium, p) in equilibria() {
        RigidBodyParams::from_array(p).expect("plausible vehicle");
        let (x, u) = (equilibrium.state(), equilibrium.input(&p));
        let hand = reference::small_perturbation(&equilibrium, &p);
        let (dx, du) = separate_jacobians(&x, &u, &p);
        assert_close(
            &format!("{name}: dxdot_dx vs A"),
            dx.as_slice(),
            hand.a.as_slice(),
            SMALL_PERTURBATION_TOLERANCE,
            matrix_label(&STATE_NAMES, &STATE_NAMES),
        );
        assert_close(
            &format!("{name}: dxdot_du vs B"),
            &scale_columns(du.as_slice(), &input_scales(&p)),
            &scale_columns(hand.b.as_slice(), &input_scales(&p)),
            SMALL_PERTURBATION_TOLERANCE,
            matrix_label(&STATE_NAMES, &FORCE_MOMENT_NAMES),
        );

        // And it is an equilibrium: the kernel's ẋ vanishes except for the
        // position rates. Rounding only: the terms are of the size of g.
        let mut xdot = [0.0; 12];
        rigid_body_xdot(&x, &u, &p, &mut xdot);
        for (i, rate) in xdot[..9].iter().enumerate() {
            assert!(rate.abs() <= 1e-12, "{name}: {} = {rate:e}", STATE_NAMES[i]);
        }
    }
}

/// The hand-written A and B, checked on their own against differences of the
/// reference, so that a disagreement in the test above can be told apart: a
/// wrong hand derivation fails here too.
#[test]
fn hand_written_small_perturbation_matrices_match_differences_of_the_reference() {
    for (name, equilibrium, p) in equilibria() {
        let (x, u) = (equilibrium.state(), equilibrium.input(&p));
        let hand = reference::small_perturbation(&equilibrium, &p);
        let difference_a = finite_difference::jacobian(
            |x| reference::state_derivative(x, &u, &p),
            &x,
            &STATE_SCALES,
        );
        let difference_b = finite_difference::jacobian(
            |u| reference::state_derivative(&x, u, &p),
            &u,
            &input_scales(&p),
        );
        assert_close(
            &format!("{name}: A vs differences"),
            hand.a.as_slice(),
            &difference_a,
            DIFFERENCE_TOLERANCE,
            matrix_label(&STATE_NAMES, &STATE_NAMES),
        );
        assert_close(
            &format!("{name}: B vs differences"),
            &scale_columns(hand.b.as_slice(), &input_scales(&p)),
            &scale_columns(&difference_b, &input_scales(&p)),
            DIFFERENCE_TOLERANCE,
            matrix_label(&STATE_NAMES, &FORCE_MOMENT_NAMES),
        );
    }
}
