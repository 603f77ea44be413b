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

/// `nesc_f16_force_moment_jacobian` against central differences of the
/// reference's force and moment, both divided by the largest of them (forces
/// are 1e5 N) and scaled by the air data's typical sizes.
#[test]
fn force_moment_jacobians_equal_central_differences() {
    use flightgen::generated::nesc_f16_force_moment_jacobian as j;
    let reference = NescF16Reference::load();
    let mut rng = fastrand::Rng::with_seed(0x4E5C_F0D1);
    let air_scale = [100.0, 100.0, 100.0, 1.0, 1.0, 1.0, 1000.0, 0.1, 100.0];
    for _ in 0..POINTS {
        let (x, u, p) = point(&mut rng);
        let a = air(&x);
        let (mut dx_nz, mut du_nz) = ([0.0; j::DY_DX_NNZ], [0.0; j::DY_DU_NNZ]);
        j::nesc_f16_force_moment_jacobian(&a, &u, &[p[0]], &mut dx_nz, &mut du_nz);
        let dx: SMatrix<f64, 6, 9> = dense(&j::DY_DX_COLIND, &j::DY_DX_ROW, &dx_nz);
        let du: SMatrix<f64, 6, 4> = dense(&j::DY_DU_COLIND, &j::DY_DU_ROW, &du_nz);
        let scale = reference
            .force_moment(&a, &u, p[0])
            .iter()
            .fold(1.0_f64, |m, v| m.max(v.abs()));
        let fd_x =
            finite_difference::jacobian(|a| reference.force_moment(a, &u, p[0]), &a, &air_scale);
        let fd_u =
            finite_difference::jacobian(|u| reference.force_moment(&a, u, p[0]), &u, &[1.0; 4]);
        let relative = |m: Vec<f64>| m.iter().map(|v| v / scale).collect::<Vec<_>>();
        let label = |i: usize| format!("[{}, col {}]", i % 6, i / 6);
        assert_close(
            &format!("∂y/∂x at {a:?}, u = {u:?}"),
            &relative(scale_columns(dx.as_slice(), &air_scale)),
            &relative(scale_columns(&fd_x, &air_scale)),
            FINITE_DIFFERENCE_TOLERANCE,
            label,
        );
        assert_close(
            &format!("∂y/∂u at {a:?}, u = {u:?}"),
            &relative(du.as_slice().to_vec()),
            &relative(fd_u),
            FINITE_DIFFERENCE_TOLERANCE,
            label,
        );
    }
}

mod wgs84_trim {
    //! `nesc_f16_wgs84_trim` against `nesc_f16_reference::wgs84_trim` and
    //! central differences of it.

    use super::{assert_close, dense, finite_difference, mass_kg, NescF16Reference, POINTS};
    use flightgen::generated::nesc_f16_wgs84_trim as k;
    use flightgen_tests::earth_reference::{ecef_from_body, state_from_geodetic, WGS84};
    use flightgen_tests::nesc_f16_reference::wgs84_trim as reference;
    use flightgen_tests::reference::atmosphere::standard_atmosphere;
    use nalgebra::SMatrix;

    /// Kernel and reference are two forms of the same arithmetic: the
    /// residual's terms are of order g, so it is compared relative to
    /// max(10 m/s², |r|) (one part in 1e11: the reference's iterated
    /// geodetic latitude and its different v_D rate formula).
    const RESIDUAL_TOLERANCE: f64 = 1e-11;
    /// The state (position, velocity, C_BE, rates): the same formulas in
    /// another order, to 1e-12 relative (absolute below 1).
    const STATE_TOLERANCE: f64 = 1e-12;
    /// As for the flat-Earth kernels: central differences of a function
    /// linear in each table cell.
    const FINITE_DIFFERENCE_TOLERANCE: f64 = 1e-6;

    /// Whether `value` lies at least a tenth of a cell from every multiple
    /// of `spacing` (the tables' breakpoints).
    fn inside(value: f64, spacing: f64) -> bool {
        let fraction = (value / spacing).rem_euclid(1.0);
        (0.1..=0.9).contains(&fraction)
    }

    /// (z, c, p) anywhere on the globe up to 40 000 ft, away from the
    /// tropopause, the course ψ + β off the heading so that β ≠ 0, and the
    /// state's α, β, Mach and altitude, the elevator and the throttle a
    /// tenth of a cell or more from the breakpoints of F16_aero.dml and
    /// F16_prop.dml (α, β every 5°, elevator every 12°, Mach every 0.2,
    /// altitude every 10 000 ft, PLA's idle–military–maximum joint at 50 %),
    /// so central differences see one smooth piece.
    fn point(rng: &mut fastrand::Rng) -> ([f64; 3], [f64; 7], [f64; 2]) {
        let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
        loop {
            let h = range(0.0, 40_000.0) * 0.3048;
            let geopotential = 6_356_766.0 * h / (6_356_766.0 + h);
            let air = standard_atmosphere(h);
            let speed = range(0.05, 0.95) * air.speed_of_sound_m_s;
            let (psi, beta, gamma) = (
                range(-3.1, 3.1),
                range(-25.0, 25.0).to_radians(),
                range(-0.05, 0.05),
            );
            let theta = range(-5.0, 30.0).to_radians() + gamma;
            let course = psi + beta;
            let v = [
                speed * gamma.cos() * course.cos(),
                speed * gamma.cos() * course.sin(),
                -speed * gamma.sin(),
            ];
            let c = [range(-1.4, 1.4), range(-3.1, 3.1), h, v[0], v[1], v[2], psi];
            let throttle = range(0.0, 1.0);
            let elevator = range(-24.0, 12.0).to_radians();
            let z = [theta, throttle, elevator];
            let p = [range(20.0, 40.0), mass_kg() * range(0.9, 1.1)];
            // The air data of the state the kernel builds.
            let x = reference::state(&z, &c);
            let y = flightgen_tests::earth_reference::outputs(&WGS84, &x, &[0.0; 3]);
            let (ua, va, wa) = (y[12], y[13], y[14]);
            let alpha = wa.atan2(ua).to_degrees();
            let beta = (va / y[15]).asin().to_degrees();
            let smooth = inside(alpha, 5.0)
                && inside(beta, 5.0)
                && inside(elevator.to_degrees(), 12.0)
                && inside(y[20], 0.2)
                && inside(h / 0.3048, 10_000.0)
                && (throttle - 0.5).abs() > 0.02
                && (geopotential - 11_000.0).abs() > 300.0
                && beta.abs() > 0.1;
            if smooth {
                return (z, c, p);
            }
        }
    }

    fn kernel(
        z: &[f64; 3],
        c: &[f64; 7],
        p: &[f64; 2],
    ) -> ([f64; 3], [f64; k::DR_DZ_NNZ], [f64; 13]) {
        let (mut r, mut dr, mut x) = ([0.0; 3], [0.0; k::DR_DZ_NNZ], [0.0; 13]);
        k::nesc_f16_wgs84_trim(z, c, p, &mut r, &mut dr, &mut x);
        (r, dr, x)
    }

    #[test]
    fn residual_and_state_equal_the_reference() {
        let f16 = NescF16Reference::load();
        let mut rng = fastrand::Rng::with_seed(0x7815_F16E);
        for _ in 0..POINTS {
            let (z, c, p) = point(&mut rng);
            let (r, _, x) = kernel(&z, &c, &p);
            let expected = reference::residual(&f16, &z, &c, &p);
            let scale = expected.iter().fold(10.0_f64, |m, v| m.max(v.abs()));
            assert_close(
                &format!("residual at z = {z:?}, c = {c:?}, p = {p:?}"),
                &r.map(|v| v / scale),
                &expected.map(|v| v / scale),
                RESIDUAL_TOLERANCE,
                |i| format!("[{}]", k::R_ROW_LABELS[i]),
            );
            let g = [
                c[0], c[1], c[2], c[3], c[4], c[5], 0.0, z[0], c[6], 0.0, 0.0, 0.0,
            ];
            let (position, velocity, c_be) = state_from_geodetic(&WGS84, &g);
            let c_eb = ecef_from_body(&[x[6], x[7], x[8], x[9]]);
            let mut own = x[0..6].to_vec();
            let mut want = position.to_vec();
            want.extend_from_slice(&velocity);
            for i in 0..3 {
                for j in 0..3 {
                    own.push(c_eb[j][i]);
                    want.push(c_be[i][j]);
                }
            }
            own.extend_from_slice(&x[10..13]);
            want.extend(reference::rates(&c, z[0]));
            assert_close(
                &format!("x_trim at z = {z:?}, c = {c:?}"),
                &own,
                &want,
                STATE_TOLERANCE,
                |i| format!("[{i}]"),
            );
        }
    }

    #[test]
    fn jacobian_equals_central_differences() {
        let f16 = NescF16Reference::load();
        let mut rng = fastrand::Rng::with_seed(0x7815_D1FF);
        for _ in 0..POINTS {
            let (z, c, p) = point(&mut rng);
            let (_, nonzeros, _) = kernel(&z, &c, &p);
            let jacobian: SMatrix<f64, 3, 3> = dense(&k::DR_DZ_COLIND, &k::DR_DZ_ROW, &nonzeros);
            let fd = finite_difference::jacobian(
                |z| reference::residual(&f16, z, &c, &p),
                &z,
                &[1.0; 3],
            );
            assert_close(
                &format!("∂r/∂z at z = {z:?}, c = {c:?}, p = {p:?}"),
                jacobian.as_slice(),
                &fd,
                FINITE_DIFFERENCE_TOLERANCE,
                |i| format!("[{}, {}]", k::R_ROW_LABELS[i % 3], k::Z_ROW_LABELS[i / 3]),
            );
        }
    }
}
