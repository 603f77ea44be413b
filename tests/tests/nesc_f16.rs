//! The NESC F-16 6-DOF kernels (derive/flightgen_derive/nesc_f16.py) against
//! the hand-written reference (tests/src/nesc_f16_reference.rs) at 1 000
//! random states, and their Jacobians against central differences of it.

use flightgen::generated::{
    nesc_f16_dxdot_du as du, nesc_f16_dxdot_dx as dx, nesc_f16_force_moment, nesc_f16_fused,
    nesc_f16_xdot,
};
use flightgen_tests::compare::{assert_close, scale_columns};
use flightgen_tests::dense_from_ccs as dense;
use flightgen_tests::finite_difference;
use flightgen_tests::nesc_f16_reference::{mass_kg, NescF16Reference};
use flightgen_tests::reference::atmosphere::standard_atmosphere;
use nalgebra::SMatrix;

/// Kernel and reference are two evaluation orders of the same arithmetic.
const VALUE_TOLERANCE: f64 = 1e-12;
/// Central differences (step ε^(1/3) of the typical magnitude) of a function
/// linear in each table cell: truncation from the trigonometry and the
/// atmosphere only, far below this.
const FINITE_DIFFERENCE_TOLERANCE: f64 = 1e-6;
const POINTS: usize = 1000;

/// A state, controls and parameters strictly inside every table cell (a
/// tenth of a cell or more from each breakpoint of F16_aero.dml and
/// F16_prop.dml), β ≠ 0, Mach < 1, away from the tropopause (11 km
/// geopotential), so central differences see one smooth piece.
fn point(rng: &mut fastrand::Rng) -> ([f64; 12], [f64; 4], [f64; 3]) {
    let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
    let mut inside = |spacing: f64, first: i32, last: i32| {
        let cell = first + ((last - first + 1) as f64 * range(0.0, 1.0)).floor() as i32;
        spacing * (f64::from(cell.min(last)) + range(0.1, 0.9))
    };
    let altitude = loop {
        let h = inside(10_000.0, 0, 4) * 0.3048;
        let geopotential = 6_356_766.0 * h / (6_356_766.0 + h);
        if (geopotential - 11_000.0).abs() > 300.0 {
            break h;
        }
    };
    let speed = inside(0.2, 0, 4) * standard_atmosphere(altitude).speed_of_sound_m_s;
    let alpha = inside(5.0, -2, 10).to_radians();
    let beta = inside(5.0, -6, 5).to_radians();
    let elevator = inside(12.0, -2, 1).to_radians();
    let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
    let x = [
        speed * alpha.cos() * beta.cos(),
        speed * beta.sin(),
        speed * alpha.sin() * beta.cos(),
        range(-1.0, 1.0),
        range(-1.0, 1.0),
        range(-1.0, 1.0),
        range(-1.5, 1.5),
        range(-1.2, 1.2),
        range(-3.0, 3.0),
        range(-1e4, 1e4),
        range(-1e4, 1e4),
        -altitude,
    ];
    let u = [
        range(0.0, 1.0),
        elevator,
        range(-20.0, 20.0).to_radians(),
        range(-28.0, 28.0).to_radians(),
    ];
    let p = [
        range(20.0, 40.0),
        mass_kg() * range(0.9, 1.1),
        range(9.7, 9.9),
    ];
    (x, u, p)
}

fn air(x: &[f64; 12]) -> [f64; 9] {
    let a = standard_atmosphere(-x[11]);
    [
        x[0],
        x[1],
        x[2],
        x[3],
        x[4],
        x[5],
        -x[11],
        a.density_kg_m3,
        a.speed_of_sound_m_s,
    ]
}

#[test]
fn state_derivative_and_force_moment_equal_the_reference() {
    let reference = NescF16Reference::load();
    let mut rng = fastrand::Rng::with_seed(0x04E5_CF16);
    for _ in 0..POINTS {
        let (x, u, p) = point(&mut rng);
        let mut xdot = [0.0; 12];
        nesc_f16_xdot(&x, &u, &p, &mut xdot);
        let what = format!("ẋ at x = {x:?}, u = {u:?}, p = {p:?}");
        assert_close(
            &what,
            &xdot,
            &reference.xdot(&x, &u, &p),
            VALUE_TOLERANCE,
            |i| format!("[{}]", nesc_f16_xdot::XDOT_ROW_LABELS[i]),
        );
        let mut fm = [0.0; 6];
        let a = air(&x);
        nesc_f16_force_moment(&a, &u, &[p[0]], &mut fm);
        let expected = reference.force_moment(&a, &u, p[0]);
        // Forces are 1e5 N: compare relative to the largest.
        let scale = expected.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
        let relative = |v: [f64; 6]| v.map(|e| e / scale);
        assert_close(
            &format!("force and moment at {a:?}, u = {u:?}"),
            &relative(fm),
            &relative(expected),
            VALUE_TOLERANCE,
            |i| format!("[{i}]"),
        );
    }
}

#[test]
fn jacobians_equal_central_differences_and_the_fused_kernel_agrees() {
    let reference = NescF16Reference::load();
    let mut rng = fastrand::Rng::with_seed(0x4E5C_D1FF);
    // Typical magnitudes: 100 m/s, 1 rad/s, 1 rad, 1000 m; controls per unit.
    let state_scale = [
        100.0, 100.0, 100.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1000.0, 1000.0, 1000.0,
    ];
    let control_scale = [1.0; 4];
    for _ in 0..POINTS {
        let (x, u, p) = point(&mut rng);
        let mut a_nz = [0.0; dx::DXDOT_DX_NNZ];
        let mut b_nz = [0.0; du::DXDOT_DU_NNZ];
        flightgen::generated::nesc_f16_dxdot_dx(&x, &u, &p, &mut a_nz);
        flightgen::generated::nesc_f16_dxdot_du(&x, &u, &p, &mut b_nz);
        let a: SMatrix<f64, 12, 12> = dense(&dx::DXDOT_DX_COLIND, &dx::DXDOT_DX_ROW, &a_nz);
        let b: SMatrix<f64, 12, 4> = dense(&du::DXDOT_DU_COLIND, &du::DXDOT_DU_ROW, &b_nz);
        let fd_a = finite_difference::jacobian(|x| reference.xdot(x, &u, &p), &x, &state_scale);
        let fd_b = finite_difference::jacobian(|u| reference.xdot(&x, u, &p), &u, &control_scale);
        let label = |i: usize| {
            format!(
                "[{}, col {}]",
                nesc_f16_xdot::XDOT_ROW_LABELS[i % 12],
                i / 12
            )
        };
        assert_close(
            &format!("∂ẋ/∂x at x = {x:?}, u = {u:?}"),
            &scale_columns(a.as_slice(), &state_scale),
            &scale_columns(&fd_a, &state_scale),
            FINITE_DIFFERENCE_TOLERANCE,
            label,
        );
        assert_close(
            &format!("∂ẋ/∂u at x = {x:?}, u = {u:?}"),
            b.as_slice(),
            &fd_b,
            FINITE_DIFFERENCE_TOLERANCE,
            label,
        );
        let (mut xdot, mut fused_a, mut fused_b) =
            ([0.0; 12], [0.0; dx::DXDOT_DX_NNZ], [0.0; du::DXDOT_DU_NNZ]);
        nesc_f16_fused(&x, &u, &p, &mut xdot, &mut fused_a, &mut fused_b);
        let mut separate = [0.0; 12];
        nesc_f16_xdot(&x, &u, &p, &mut separate);
        assert_eq!((xdot, fused_a, fused_b), (separate, a_nz, b_nz));
    }
}
