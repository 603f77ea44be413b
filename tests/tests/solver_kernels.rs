//! The kernels for solvers (derive/flightgen_derive/solver.py, docs/mpc.md)
//! against the hand-written aircraft reference
//! (`flightgen_tests::reference::aircraft`) and central differences.
//!
//! - `aircraft_xdot_jvp` and `aircraft_xdot_vjp` against J·d and Jᵀλ, J the
//!   central differences of the reference's ẋ ([`REFERENCE_TOLERANCE`]),
//!   and against the generated `aircraft_fused` Jacobians
//!   ([`EXACT_TOLERANCE`]);
//! - `aircraft_rk4_step` against an RK4 step of the reference's ẋ, its
//!   Jacobians and reverse product against central differences of that
//!   step, the reverse product also against the generated step Jacobians;
//! - `aircraft_lagrangian_hessian`: symmetric, equal to central differences
//!   of the reverse product `aircraft_xdot_vjp` (checked against the
//!   reference above), and zero off its pattern.
//!
//! The norm, for a product or a step: `|a − b| ≤ tol·max(1, S_i)`, `S_i`
//! the sum of the magnitudes of the terms of entry i (for J·d,
//! `Σ_j |J_ij d_j|`), so that an entry that is a small difference of large
//! terms is held to the precision of its terms. Directions are drawn in
//! units of each variable's typical magnitude ([`STATE_SCALE`]).

use flightgen::aircraft::Aircraft;
use flightgen::generated::{
    aircraft_fused as fused, aircraft_lagrangian_hessian as hessian, aircraft_rk4_step,
    aircraft_rk4_step_jacobians as step_jacobians, aircraft_rk4_step_vjp, aircraft_xdot_jvp,
    aircraft_xdot_vjp,
};
use flightgen::layout::AIRCRAFT_PARAM_LEN;
use flightgen_tests::dense_from_ccs as dense;
use flightgen_tests::finite_difference::jacobian;
use flightgen_tests::reference::aircraft as reference;
use flightgen_tests::repo_root;
use flightgen_tests::sample::{aircraft_point, perturbed_aircraft};
use nalgebra::{SMatrix, SVector};

/// Against central differences of the reference (step ε^(1/3) of each
/// variable's typical magnitude: truncation and rounding leave about 1e-9),
/// the tolerance of every finite-difference test of tests/.
const REFERENCE_TOLERANCE: f64 = 1e-6;
/// Against the same arithmetic from the generated Jacobians or from the
/// reference's ẋ: two evaluation orders of the same formulas.
const EXACT_TOLERANCE: f64 = 1e-12;
/// Typical magnitudes of the states (100 m/s, 1 rad/s, 1 rad, 1000 m) and
/// of the controls (1 rad, full throttle).
const STATE_SCALE: [f64; 12] = [
    100.0, 100.0, 100.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1000.0, 1000.0, 1000.0,
];
const CONTROL_SCALE: [f64; 4] = [1.0; 4];
const POINTS: usize = 300;

type Jx = SMatrix<f64, 12, 12>;
type Ju = SMatrix<f64, 12, 4>;

struct Point {
    x: [f64; 12],
    u: [f64; 4],
    p: [f64; AIRCRAFT_PARAM_LEN],
}

fn points(seed: u64) -> impl Iterator<Item = Point> {
    let base = Aircraft::load(repo_root().join("core/aircraft/b747.toml"))
        .expect("b747.toml loads")
        .params();
    let mut rng = fastrand::Rng::with_seed(seed);
    (0..POINTS).map(move |case| {
        let (x, u) = aircraft_point(&mut rng);
        let p = if case % 2 == 0 {
            base
        } else {
            perturbed_aircraft(&mut rng, &base)
        };
        Point { x, u, p }
    })
}

/// Uniform in ±`scale`, entry by entry.
fn direction<const N: usize>(rng: &mut fastrand::Rng, scale: &[f64; N]) -> [f64; N] {
    core::array::from_fn(|i| scale[i] * (2.0 * rng.f64() - 1.0))
}

/// `|a − b| ≤ tol·max(1, size_i)` for every entry (module docs).
fn assert_within(what: &str, actual: &[f64], expected: &[f64], size: &[f64], tolerance: f64) {
    for (i, ((a, b), s)) in actual.iter().zip(expected).zip(size).enumerate() {
        let allowed = tolerance * s.max(1.0);
        assert!(
            (a - b).abs() <= allowed,
            "{what}[{i}]: {a:e}, expected {b:e}; |a − b| = {:e} > {tolerance:e}·max(1, {s:e})",
            (a - b).abs()
        );
    }
}

/// M·d and, for the norm, |M|·|d|.
fn times<const R: usize, const C: usize>(
    m: &SMatrix<f64, R, C>,
    d: &[f64; C],
) -> (Vec<f64>, Vec<f64>) {
    let d = SVector::<f64, C>::from_column_slice(d);
    (
        (m * d).as_slice().to_vec(),
        (m.abs() * d.abs()).as_slice().to_vec(),
    )
}

/// Mᵀλ and |M|ᵀ|λ|.
fn transpose_times<const R: usize, const C: usize>(
    m: &SMatrix<f64, R, C>,
    lam: &[f64; R],
) -> (Vec<f64>, Vec<f64>) {
    let lam = SVector::<f64, R>::from_column_slice(lam);
    let (product, size) = (m.transpose() * lam, m.abs().transpose() * lam.abs());
    (product.as_slice().to_vec(), size.as_slice().to_vec())
}

/// The reference's Jacobians of `f(x, u)` by central differences.
fn reference_jacobians<const M: usize>(
    f: impl Fn(&[f64; 12], &[f64; 4]) -> [f64; M],
    point: &Point,
) -> (SMatrix<f64, M, 12>, SMatrix<f64, M, 4>) {
    let a = jacobian(|x| f(x, &point.u), &point.x, &STATE_SCALE);
    let b = jacobian(|u| f(&point.x, u), &point.u, &CONTROL_SCALE);
    (
        SMatrix::from_column_slice(&a),
        SMatrix::from_column_slice(&b),
    )
}

fn reference_xdot(point: &Point) -> impl Fn(&[f64; 12], &[f64; 4]) -> [f64; 12] + '_ {
    |x, u| reference::state_derivative(x, u, &point.p)
}

/// One classical RK4 step of the reference's ẋ, u held.
fn reference_rk4(point: &Point, h: f64) -> impl Fn(&[f64; 12], &[f64; 4]) -> [f64; 12] + '_ {
    move |x, u| {
        let f = |x: &[f64; 12]| reference::state_derivative(x, u, &point.p);
        let at = |k: &[f64; 12], c: f64| -> [f64; 12] { core::array::from_fn(|i| x[i] + c * k[i]) };
        let k1 = f(x);
        let k2 = f(&at(&k1, h / 2.0));
        let k3 = f(&at(&k2, h / 2.0));
        let k4 = f(&at(&k3, h));
        core::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
    }
}

fn generated_jacobians(point: &Point) -> (Jx, Ju) {
    let (mut xdot, mut a, mut b) = (
        [0.0; 12],
        [0.0; fused::DXDOT_DX_NNZ],
        [0.0; fused::DXDOT_DU_NNZ],
    );
    fused::aircraft_fused(&point.x, &point.u, &point.p, &mut xdot, &mut a, &mut b);
    (
        dense(&fused::DXDOT_DX_COLIND, &fused::DXDOT_DX_ROW, &a),
        dense(&fused::DXDOT_DU_COLIND, &fused::DXDOT_DU_ROW, &b),
    )
}

fn sum(a: (Vec<f64>, Vec<f64>), b: (Vec<f64>, Vec<f64>)) -> (Vec<f64>, Vec<f64>) {
    let add = |p: Vec<f64>, q: Vec<f64>| p.iter().zip(&q).map(|(p, q)| p + q).collect();
    (add(a.0, b.0), add(a.1, b.1))
}

#[test]
fn forward_product_is_the_reference_jacobian_times_the_direction() {
    let mut rng = fastrand::Rng::with_seed(0x27_01);
    for (case, point) in points(0x27).enumerate() {
        let (dx, du) = (
            direction(&mut rng, &STATE_SCALE),
            direction(&mut rng, &CONTROL_SCALE),
        );
        let mut jvp = [0.0; 12];
        aircraft_xdot_jvp::aircraft_xdot_jvp(&point.x, &point.u, &point.p, &dx, &du, &mut jvp);
        let (a, b) = reference_jacobians(reference_xdot(&point), &point);
        let (expected, size) = sum(times(&a, &dx), times(&b, &du));
        assert_within(
            &format!("case {case} jvp vs reference"),
            &jvp,
            &expected,
            &size,
            REFERENCE_TOLERANCE,
        );
        let (a, b) = generated_jacobians(&point);
        let (expected, size) = sum(times(&a, &dx), times(&b, &du));
        assert_within(
            &format!("case {case} jvp vs aircraft_fused"),
            &jvp,
            &expected,
            &size,
            EXACT_TOLERANCE,
        );
    }
}

#[test]
fn reverse_product_is_the_transposed_reference_jacobian_times_the_multiplier() {
    let mut rng = fastrand::Rng::with_seed(0x27_02);
    for (case, point) in points(0x28).enumerate() {
        let lam = direction(&mut rng, &[1.0; 12]);
        let (mut vjp_x, mut vjp_u) = ([0.0; 12], [0.0; 4]);
        aircraft_xdot_vjp::aircraft_xdot_vjp(
            &point.x, &point.u, &point.p, &lam, &mut vjp_x, &mut vjp_u,
        );
        let (a, b) = reference_jacobians(reference_xdot(&point), &point);
        check_reverse(
            &format!("case {case} vs reference"),
            (&vjp_x, &vjp_u),
            (&a, &b),
            &lam,
            REFERENCE_TOLERANCE,
        );
        let (a, b) = generated_jacobians(&point);
        check_reverse(
            &format!("case {case} vs aircraft_fused"),
            (&vjp_x, &vjp_u),
            (&a, &b),
            &lam,
            EXACT_TOLERANCE,
        );
    }
}

/// (vjp_x, vjp_u) against (Aᵀλ, Bᵀλ), each column of A, B scaled by its
/// variable's typical magnitude on both sides.
fn check_reverse(
    what: &str,
    vjp: (&[f64; 12], &[f64; 4]),
    jacobians: (&Jx, &Ju),
    lam: &[f64; 12],
    tolerance: f64,
) {
    let (sx, su) = (
        SMatrix::<f64, 12, 12>::from_diagonal(&STATE_SCALE.into()),
        SMatrix::<f64, 4, 4>::from_diagonal(&CONTROL_SCALE.into()),
    );
    let (expected, size) = transpose_times(&(jacobians.0 * sx), lam);
    let scaled: Vec<f64> = vjp.0.iter().zip(STATE_SCALE).map(|(v, s)| v * s).collect();
    assert_within(
        &format!("{what}: vjp_x·scale"),
        &scaled,
        &expected,
        &size,
        tolerance,
    );
    let (expected, size) = transpose_times(&(jacobians.1 * su), lam);
    let scaled: Vec<f64> = vjp
        .1
        .iter()
        .zip(CONTROL_SCALE)
        .map(|(v, s)| v * s)
        .collect();
    assert_within(
        &format!("{what}: vjp_u·scale"),
        &scaled,
        &expected,
        &size,
        tolerance,
    );
}

/// A step from 0.01 s to 0.1 s, the range an MPC uses.
fn step_length(rng: &mut fastrand::Rng) -> f64 {
    0.01 + 0.09 * rng.f64()
}

#[test]
fn rk4_step_is_an_rk4_step_of_the_reference() {
    let mut rng = fastrand::Rng::with_seed(0x27_03);
    for (case, point) in points(0x29).enumerate() {
        let h = step_length(&mut rng);
        let mut x_next = [0.0; 12];
        aircraft_rk4_step::aircraft_rk4_step(&point.x, &point.u, &point.p, &[h], &mut x_next);
        let expected = reference_rk4(&point, h)(&point.x, &point.u);
        // The terms: x and h times the stages' sizes, bounded by |x| + h·|ẋ|·2.
        let xdot = reference::state_derivative(&point.x, &point.u, &point.p);
        let size: Vec<f64> = (0..12)
            .map(|i| point.x[i].abs() + 2.0 * h * xdot[i].abs())
            .collect();
        assert_within(
            &format!("case {case} x_next (h = {h} s)"),
            &x_next,
            &expected,
            &size,
            EXACT_TOLERANCE,
        );
    }
}

#[test]
fn rk4_step_jacobians_and_reverse_product_match_the_reference_step() {
    let mut rng = fastrand::Rng::with_seed(0x27_04);
    for (case, point) in points(0x2A).take(POINTS / 3).enumerate() {
        let h = step_length(&mut rng);
        let (mut x_next, mut a, mut b) = (
            [0.0; 12],
            [0.0; step_jacobians::DX_NEXT_DX_NNZ],
            [0.0; step_jacobians::DX_NEXT_DU_NNZ],
        );
        step_jacobians::aircraft_rk4_step_jacobians(
            &point.x,
            &point.u,
            &point.p,
            &[h],
            &mut x_next,
            &mut a,
            &mut b,
        );
        let a: Jx = dense(
            &step_jacobians::DX_NEXT_DX_COLIND,
            &step_jacobians::DX_NEXT_DX_ROW,
            &a,
        );
        let b: Ju = dense(
            &step_jacobians::DX_NEXT_DU_COLIND,
            &step_jacobians::DX_NEXT_DU_ROW,
            &b,
        );
        let (ra, rb) = reference_jacobians(reference_rk4(&point, h), &point);
        let scale_x = Jx::from_diagonal(&STATE_SCALE.into());
        let size_x: Vec<f64> = (ra * scale_x).abs().as_slice().to_vec();
        assert_within(
            &format!("case {case} dx_next_dx·scale"),
            (a * scale_x).as_slice(),
            (ra * scale_x).as_slice(),
            &size_x,
            REFERENCE_TOLERANCE,
        );
        assert_within(
            &format!("case {case} dx_next_du"),
            b.as_slice(),
            rb.as_slice(),
            rb.abs().as_slice(),
            REFERENCE_TOLERANCE,
        );

        let lam = direction(&mut rng, &[1.0; 12]);
        let (mut vjp_x, mut vjp_u) = ([0.0; 12], [0.0; 4]);
        aircraft_rk4_step_vjp::aircraft_rk4_step_vjp(
            &point.x,
            &point.u,
            &point.p,
            &[h],
            &lam,
            &mut vjp_x,
            &mut vjp_u,
        );
        check_reverse(
            &format!("case {case} step vs reference"),
            (&vjp_x, &vjp_u),
            (&ra, &rb),
            &lam,
            REFERENCE_TOLERANCE,
        );
        check_reverse(
            &format!("case {case} step vs its Jacobians"),
            (&vjp_x, &vjp_u),
            (&a, &b),
            &lam,
            EXACT_TOLERANCE,
        );
    }
}

/// z = (x, u) and its typical magnitudes.
fn z_scale() -> [f64; 16] {
    core::array::from_fn(|i| {
        if i < 12 {
            STATE_SCALE[i]
        } else {
            CONTROL_SCALE[i - 12]
        }
    })
}

/// ∇(λᵀẋ) over z by the reverse-product kernel.
fn gradient(z: &[f64; 16], point: &Point, lam: &[f64; 12]) -> [f64; 16] {
    let (x, u): ([f64; 12], [f64; 4]) = (
        core::array::from_fn(|i| z[i]),
        core::array::from_fn(|i| z[12 + i]),
    );
    let (mut gx, mut gu) = ([0.0; 12], [0.0; 4]);
    aircraft_xdot_vjp::aircraft_xdot_vjp(&x, &u, &point.p, lam, &mut gx, &mut gu);
    core::array::from_fn(|i| if i < 12 { gx[i] } else { gu[i - 12] })
}

#[test]
fn lagrangian_hessian_is_the_symmetric_jacobian_of_the_gradient_on_its_pattern() {
    let mut rng = fastrand::Rng::with_seed(0x27_05);
    let scale = z_scale();
    for (case, point) in points(0x2B).take(POINTS / 3).enumerate() {
        let lam = direction(&mut rng, &[1.0; 12]);
        let mut nonzeros = [0.0; hessian::HESSIAN_NNZ];
        hessian::aircraft_lagrangian_hessian(&point.x, &point.u, &point.p, &lam, &mut nonzeros);
        let h: SMatrix<f64, 16, 16> =
            dense(&hessian::HESSIAN_COLIND, &hessian::HESSIAN_ROW, &nonzeros);
        let z: [f64; 16] =
            core::array::from_fn(|i| if i < 12 { point.x[i] } else { point.u[i - 12] });
        let differences: SMatrix<f64, 16, 16> =
            SMatrix::from_column_slice(&jacobian(|z| gradient(z, &point, &lam), &z, &scale));
        // Rows and columns in units of each variable's typical magnitude.
        let d = SMatrix::<f64, 16, 16>::from_diagonal(&scale.into());
        let (h, differences) = (d * h * d, d * differences * d);
        let size: Vec<f64> = differences.abs().as_slice().to_vec();
        assert_within(
            &format!("case {case} hessian (scaled)"),
            h.as_slice(),
            differences.as_slice(),
            &size,
            REFERENCE_TOLERANCE,
        );
        assert_within(
            &format!("case {case} hessian symmetry"),
            h.as_slice(),
            h.transpose().as_slice(),
            h.abs().as_slice(),
            EXACT_TOLERANCE,
        );
    }
}
