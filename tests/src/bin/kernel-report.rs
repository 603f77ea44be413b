//! The summary `scripts/regen` ends with: each generated kernel, its
//! instruction counts before and after codegen's passes, and its worst
//! disagreement with the hand-written reference over seeded random points.
//!
//! ẋ outputs are compared with the reference (tolerance 1e-12), Jacobian
//! outputs with central differences of the reference (1e-6), both under the
//! norm |a − b| ≤ tol·max(1, |b|), with Jacobian columns scaled by the typical
//! magnitude of their variable. Exits 1 if any kernel is outside a tolerance.
//! The tests (`cargo test -p flightgen-tests`) are the gate; this is the
//! one-screen view of the same checks.

use std::collections::BTreeMap;
use std::process::ExitCode;

use flightgen::aircraft::Aircraft;
use flightgen::generated as k;
use flightgen_codegen::{generate_kernels, Options};
use flightgen_tests::compare::scale_columns;
use flightgen_tests::dense_from_ccs as dense;
use flightgen_tests::finite_difference::jacobian;
use flightgen_tests::reference::{aircraft as aircraft_ref, rigid_body as rigid_ref};
use flightgen_tests::sample::{aircraft_point, perturbed_aircraft, Sampler};
use flightgen_tests::{repo_root, table_samples};
use nalgebra::SMatrix;

const POINTS: usize = 200;
const STATE_TOLERANCE: f64 = 1e-12;
const JACOBIAN_TOLERANCE: f64 = 1e-6;
/// Typical magnitudes of the states: 100 m/s, 1 rad/s, 1 rad, 1000 m.
const STATE_SCALE: [f64; 12] = [
    100.0, 100.0, 100.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1000.0, 1000.0, 1000.0,
];

/// Worst `|a − b| / max(1, |b|)` over the entries, after scaling both by
/// `scales` per column (`&[]` for none).
fn worst(actual: &[f64], expected: &[f64], scales: &[f64]) -> f64 {
    let (a, b) = if scales.is_empty() {
        (actual.to_vec(), expected.to_vec())
    } else {
        (
            scale_columns(actual, scales),
            scale_columns(expected, scales),
        )
    };
    a.iter()
        .zip(&b)
        .map(|(a, b)| (a - b).abs() / b.abs().max(1.0))
        .map(|e| if e.is_nan() { f64::INFINITY } else { e })
        .fold(0.0, f64::max)
}

/// Worst errors of one kernel: of its ẋ against the reference, and of its
/// Jacobians against finite differences, where it has them.
#[derive(Default)]
struct Errors {
    state: Option<f64>,
    jacobian: Option<f64>,
}

#[derive(Default)]
struct Report(BTreeMap<&'static str, Errors>);

impl Report {
    fn state(&mut self, kernel: &'static str, error: f64) {
        let slot = &mut self.0.entry(kernel).or_default().state;
        *slot = Some(slot.map_or(error, |e: f64| e.max(error)));
    }
    fn jacobian(&mut self, kernel: &'static str, error: f64) {
        let slot = &mut self.0.entry(kernel).or_default().jacobian;
        *slot = Some(slot.map_or(error, |e: f64| e.max(error)));
    }
}

fn measure_rigid_body(report: &mut Report) {
    let mut rng = fastrand::Rng::with_seed(0x5EED);
    let mut sample = Sampler::new(move || rng.f64());
    for _ in 0..POINTS {
        let x = sample.state();
        let p = sample.symmetric_params();
        let largest_inertia = p[2].max(p[3]).max(p[4]);
        let u = sample.input(p[0], p[1], largest_inertia);
        let weight = p[0] * p[1];
        let input_scale = [
            weight,
            weight,
            weight,
            largest_inertia,
            largest_inertia,
            largest_inertia,
        ];
        let expected = rigid_ref::state_derivative(&x, &u, &p);
        let fd_x = jacobian(|x| rigid_ref::state_derivative(x, &u, &p), &x, &STATE_SCALE);
        let fd_u = jacobian(|u| rigid_ref::state_derivative(&x, u, &p), &u, &input_scale);

        let mut xdot = [0.0; 12];
        k::rigid_body_xdot(&x, &u, &p, &mut xdot);
        report.state("rigid_body_xdot", worst(&xdot, &expected, &[]));

        use k::{rigid_body_dxdot_du as du, rigid_body_dxdot_dx as dx, rigid_body_fused as fused};
        let mut a = [0.0; dx::DXDOT_DX_NNZ];
        let mut b = [0.0; du::DXDOT_DU_NNZ];
        k::rigid_body_dxdot_dx(&x, &u, &p, &mut a);
        k::rigid_body_dxdot_du(&x, &u, &p, &mut b);
        let a: SMatrix<f64, 12, 12> = dense(&dx::DXDOT_DX_COLIND, &dx::DXDOT_DX_ROW, &a);
        let b: SMatrix<f64, 12, 6> = dense(&du::DXDOT_DU_COLIND, &du::DXDOT_DU_ROW, &b);
        report.jacobian(
            "rigid_body_dxdot_dx",
            worst(a.as_slice(), &fd_x, &STATE_SCALE),
        );
        report.jacobian(
            "rigid_body_dxdot_du",
            worst(b.as_slice(), &fd_u, &input_scale),
        );

        let (mut fx, mut fa, mut fb) = (
            [0.0; 12],
            [0.0; fused::DXDOT_DX_NNZ],
            [0.0; fused::DXDOT_DU_NNZ],
        );
        k::rigid_body_fused(&x, &u, &p, &mut fx, &mut fa, &mut fb);
        let fa: SMatrix<f64, 12, 12> = dense(&fused::DXDOT_DX_COLIND, &fused::DXDOT_DX_ROW, &fa);
        let fb: SMatrix<f64, 12, 6> = dense(&fused::DXDOT_DU_COLIND, &fused::DXDOT_DU_ROW, &fb);
        report.state("rigid_body_fused", worst(&fx, &expected, &[]));
        report.jacobian(
            "rigid_body_fused",
            worst(fa.as_slice(), &fd_x, &STATE_SCALE),
        );
        report.jacobian(
            "rigid_body_fused",
            worst(fb.as_slice(), &fd_u, &input_scale),
        );

        use k::rigid_body_full_tensor_fused as full;
        // A vehicle without symmetry, with forces and moments sized for it.
        let p8 = sample.full_tensor_params();
        let u = sample.input(p8[0], p8[1], p8[2].max(p8[3]).max(p8[4]));
        let expected = rigid_ref::state_derivative_full_tensor(&x, &u, &p8);
        let fd_x = jacobian(
            |x| rigid_ref::state_derivative_full_tensor(x, &u, &p8),
            &x,
            &STATE_SCALE,
        );
        let mut xdot = [0.0; 12];
        k::rigid_body_full_tensor_xdot(&x, &u, &p8, &mut xdot);
        report.state("rigid_body_full_tensor_xdot", worst(&xdot, &expected, &[]));
        let (mut fx, mut fa, mut fb) = (
            [0.0; 12],
            [0.0; full::DXDOT_DX_NNZ],
            [0.0; full::DXDOT_DU_NNZ],
        );
        k::rigid_body_full_tensor_fused(&x, &u, &p8, &mut fx, &mut fa, &mut fb);
        let fa: SMatrix<f64, 12, 12> = dense(&full::DXDOT_DX_COLIND, &full::DXDOT_DX_ROW, &fa);
        report.state("rigid_body_full_tensor_fused", worst(&fx, &expected, &[]));
        report.jacobian(
            "rigid_body_full_tensor_fused",
            worst(fa.as_slice(), &fd_x, &STATE_SCALE),
        );
    }
}

fn measure_aircraft(report: &mut Report) {
    let base = Aircraft::load(repo_root().join("core/aircraft/b747.toml"))
        .expect("core/aircraft/b747.toml loads")
        .params();
    let mut rng = fastrand::Rng::with_seed(0xA1C);
    for case in 0..POINTS {
        let p = if case % 2 == 0 {
            base
        } else {
            perturbed_aircraft(&mut rng, &base)
        };
        let (x, u) = aircraft_point(&mut rng);
        let expected = aircraft_ref::state_derivative(&x, &u, &p);
        let fd_x = jacobian(
            |x| aircraft_ref::state_derivative(x, &u, &p),
            &x,
            &STATE_SCALE,
        );
        let fd_u = jacobian(|u| aircraft_ref::state_derivative(&x, u, &p), &u, &[1.0; 4]);

        let mut xdot = [0.0; 12];
        k::aircraft_xdot(&x, &u, &p, &mut xdot);
        report.state("aircraft_xdot", worst(&xdot, &expected, &[]));

        use k::{aircraft_dxdot_du as du, aircraft_dxdot_dx as dx, aircraft_fused as fused};
        let mut a = [0.0; dx::DXDOT_DX_NNZ];
        let mut b = [0.0; du::DXDOT_DU_NNZ];
        k::aircraft_dxdot_dx(&x, &u, &p, &mut a);
        k::aircraft_dxdot_du(&x, &u, &p, &mut b);
        let a: SMatrix<f64, 12, 12> = dense(&dx::DXDOT_DX_COLIND, &dx::DXDOT_DX_ROW, &a);
        let b: SMatrix<f64, 12, 4> = dense(&du::DXDOT_DU_COLIND, &du::DXDOT_DU_ROW, &b);
        report.jacobian(
            "aircraft_dxdot_dx",
            worst(a.as_slice(), &fd_x, &STATE_SCALE),
        );
        report.jacobian("aircraft_dxdot_du", worst(b.as_slice(), &fd_u, &[]));

        let (mut fx, mut fa, mut fb) = (
            [0.0; 12],
            [0.0; fused::DXDOT_DX_NNZ],
            [0.0; fused::DXDOT_DU_NNZ],
        );
        k::aircraft_fused(&x, &u, &p, &mut fx, &mut fa, &mut fb);
        let fa: SMatrix<f64, 12, 12> = dense(&fused::DXDOT_DX_COLIND, &fused::DXDOT_DX_ROW, &fa);
        let fb: SMatrix<f64, 12, 4> = dense(&fused::DXDOT_DU_COLIND, &fused::DXDOT_DU_ROW, &fb);
        report.state("aircraft_fused", worst(&fx, &expected, &[]));
        report.jacobian("aircraft_fused", worst(fa.as_slice(), &fd_x, &STATE_SCALE));
        report.jacobian("aircraft_fused", worst(fb.as_slice(), &fd_u, &[]));

        let mut y = [0.0; 22];
        k::aircraft_air_data(&x, &u, &p, &mut y);
        let air = aircraft_ref::air_data(&x);
        let expected_air = [
            air.speed_m_s,
            air.alpha_rad,
            air.beta_rad,
            -x[11],
            air.mach,
            air.dynamic_pressure_pa,
            air.density_kg_m3,
            air.speed_of_sound_m_s,
        ];
        report.state("aircraft_air_data", worst(&y[..8], &expected_air, &[]));
    }
}

/// The round-Earth kernels, as tests/tests/earth_kernels.rs checks them:
/// outputs with angles modulo 2π and the geodetic altitude, a difference of
/// Earth-radius-sized terms, within 8 ulp of |r| (counted as agreement);
/// the initial state by its position, velocity, rates and rotation matrix.
fn measure_earth(report: &mut Report) {
    use flightgen_tests::earth_reference::{self as earth_ref, sample as earth_sample};
    macro_rules! planet {
        ($planet:expr, $xdot:ident, $fused:ident, $outputs:ident, $initial:ident, $seed:expr) => {{
            let planet = $planet;
            let mut rng = fastrand::Rng::with_seed($seed);
            let mut sample = Sampler::new(move || rng.f64());
            for _ in 0..POINTS {
                let x = earth_sample::state(&mut sample, &planet);
                let p = earth_sample::parameters(&mut sample);
                let u = earth_sample::input(&mut sample, &p);
                let expected = earth_ref::state_derivative(&planet, &x, &u, &p);
                let mut xdot = [0.0; 13];
                k::$xdot(&x, &u, &p, &mut xdot);
                report.state(stringify!($xdot), worst(&xdot, &expected, &[]));

                use k::$fused as fused;
                let (mut fx, mut fa, mut fb) = (
                    [0.0; 13],
                    [0.0; fused::DXDOT_DX_NNZ],
                    [0.0; fused::DXDOT_DU_NNZ],
                );
                k::$fused(&x, &u, &p, &mut fx, &mut fa, &mut fb);
                let fa: SMatrix<f64, 13, 13> =
                    dense(&fused::DXDOT_DX_COLIND, &fused::DXDOT_DX_ROW, &fa);
                let fb: SMatrix<f64, 13, 6> =
                    dense(&fused::DXDOT_DU_COLIND, &fused::DXDOT_DU_ROW, &fb);
                let scales_u = earth_sample::input_scales(&p);
                let fd_x = jacobian(
                    |x| earth_ref::state_derivative(&planet, x, &u, &p),
                    &x,
                    &earth_sample::STATE_SCALES,
                );
                let fd_u = jacobian(
                    |u| earth_ref::state_derivative(&planet, &x, u, &p),
                    &u,
                    &scales_u,
                );
                report.state(stringify!($fused), worst(&fx, &expected, &[]));
                report.jacobian(
                    stringify!($fused),
                    worst(fa.as_slice(), &fd_x, &earth_sample::STATE_SCALES),
                );
                report.jacobian(stringify!($fused), worst(fb.as_slice(), &fd_u, &scales_u));

                let wind = [
                    sample.range(-40.0, 40.0),
                    sample.range(-40.0, 40.0),
                    sample.range(-10.0, 10.0),
                ];
                let mut y = [0.0; 24];
                k::$outputs(&x, &wind, &mut y);
                let expected_y = earth_ref::outputs(&planet, &x, &wind);
                for i in [1, 6, 8] {
                    let turn = 2.0 * std::f64::consts::PI;
                    y[i] = expected_y[i] + (y[i] - expected_y[i] + turn / 2.0).rem_euclid(turn)
                        - turn / 2.0;
                }
                let radius = x[0].hypot(x[1]).hypot(x[2]);
                let ulp = f64::from_bits(radius.to_bits() + 1) - radius;
                if (y[2] - expected_y[2]).abs() <= 8.0 * ulp {
                    y[2] = expected_y[2];
                }
                report.state(stringify!($outputs), worst(&y, &expected_y, &[]));

                let g: [f64; 12] = core::array::from_fn(|i| match i {
                    0 => sample.range(-1.57, 1.57),
                    2 => sample.range(-500.0, 1e6),
                    3..=5 => sample.range(-300.0, 300.0),
                    7 => sample.range(-1.57, 1.57),
                    9.. => sample.range(-2.0, 2.0),
                    _ => sample.range(-std::f64::consts::PI, std::f64::consts::PI),
                });
                let mut x0 = [0.0; 13];
                k::$initial(&g, &mut x0);
                let (position, velocity, c_be) = earth_ref::state_from_geodetic(&planet, &g);
                let rotated =
                    earth_ref::transpose(&earth_ref::ecef_from_body(&[x0[6], x0[7], x0[8], x0[9]]));
                let actual: Vec<f64> = x0[0..6]
                    .iter()
                    .chain(&x0[10..13])
                    .chain(rotated.as_flattened())
                    .copied()
                    .collect();
                let wanted: Vec<f64> = position
                    .iter()
                    .chain(&velocity)
                    .chain(&g[9..12])
                    .chain(c_be.as_flattened())
                    .copied()
                    .collect();
                report.state(stringify!($initial), worst(&actual, &wanted, &[]));
            }
        }};
    }
    planet!(
        earth_ref::SPHERE,
        earth_sphere_xdot,
        earth_sphere_fused,
        earth_sphere_outputs,
        earth_sphere_state_from_geodetic,
        0xEA01
    );
    planet!(
        earth_ref::ROTATING_SPHERE,
        earth_rotating_sphere_xdot,
        earth_rotating_sphere_fused,
        earth_rotating_sphere_outputs,
        earth_sphere_state_from_geodetic,
        0xEA02
    );
    planet!(
        earth_ref::WGS84,
        earth_wgs84_xdot,
        earth_wgs84_fused,
        earth_wgs84_outputs,
        earth_wgs84_state_from_geodetic,
        0xEA03
    );
}

/// The F-16 kernels: against the hand-written subroutine F and its central
/// differences.
fn measure_f16(report: &mut Report) {
    use flightgen_tests::f16_reference::{self as f16, Tables};
    use k::{f16_dxdot_du as du, f16_dxdot_dx as dx, f16_fused as fused};
    /// 100 m/s, 1 rad/s, 1 rad, 1000 m, 50 % power.
    const SCALE: [f64; 13] = [
        100.0, 100.0, 100.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1000.0, 1000.0, 1000.0, 50.0,
    ];
    let tables = Tables::load();
    let mut rng = fastrand::Rng::with_seed(0xF16);
    for _ in 0..POINTS {
        let (x, u, xcg) = f16::random_point(&mut rng);
        let p = f16::kernel_parameters(xcg);
        let expected = f16::reference_xdot(&tables, &x, &u, xcg);
        let mut xdot = [0.0; 13];
        k::f16_xdot(&x, &u, &p, &mut xdot);
        report.state("f16_xdot", worst(&xdot, &expected, &[]));
        let (mut fx, mut fa, mut fb) = (
            [0.0; 13],
            [0.0; fused::DXDOT_DX_NNZ],
            [0.0; fused::DXDOT_DU_NNZ],
        );
        k::f16_fused(&x, &u, &p, &mut fx, &mut fa, &mut fb);
        report.state("f16_fused", worst(&fx, &expected, &[]));
        let mut y = [0.0; k::f16_air_data::Y_NNZ];
        k::f16_air_data(&x, &u, &p, &mut y);
        let book = f16::book_state(&x);
        let (mach, qbar_psf) = f16::adc(book[0], book[11]);
        let (ft, lbf) = (
            f16::units::METRES_PER_FOOT,
            f16::units::NEWTONS_PER_POUND_FORCE,
        );
        let expected_air = [
            book[0] * ft,
            book[1],
            book[2],
            book[11] * ft,
            mach,
            qbar_psf * lbf / (ft * ft),
            f16::thrust(&tables, book[12], book[11], mach) * lbf,
            f16::tgear(u[0]),
        ];
        report.state("f16_air_data", worst(&y, &expected_air, &[]));
        // Central differences only off the tables' breakpoints and the engine's
        // thresholds, where the one-sided slopes differ.
        if f16::near_a_kink(&x, &u) {
            continue;
        }
        let fd_x = jacobian(|x| f16::reference_xdot(&tables, x, &u, xcg), &x, &SCALE);
        let fd_u = jacobian(|u| f16::reference_xdot(&tables, &x, u, xcg), &u, &[1.0; 4]);
        let mut a = [0.0; dx::DXDOT_DX_NNZ];
        let mut b = [0.0; du::DXDOT_DU_NNZ];
        k::f16_dxdot_dx(&x, &u, &p, &mut a);
        k::f16_dxdot_du(&x, &u, &p, &mut b);
        let a: SMatrix<f64, 13, 13> = dense(&dx::DXDOT_DX_COLIND, &dx::DXDOT_DX_ROW, &a);
        let b: SMatrix<f64, 13, 4> = dense(&du::DXDOT_DU_COLIND, &du::DXDOT_DU_ROW, &b);
        report.jacobian("f16_dxdot_dx", worst(a.as_slice(), &fd_x, &SCALE));
        report.jacobian("f16_dxdot_du", worst(b.as_slice(), &fd_u, &[]));
        let fa: SMatrix<f64, 13, 13> = dense(&fused::DXDOT_DX_COLIND, &fused::DXDOT_DX_ROW, &fa);
        let fb: SMatrix<f64, 13, 4> = dense(&fused::DXDOT_DU_COLIND, &fused::DXDOT_DU_ROW, &fb);
        report.jacobian("f16_fused", worst(fa.as_slice(), &fd_x, &SCALE));
        report.jacobian("f16_fused", worst(fb.as_slice(), &fd_u, &[]));
    }
}

/// The steady-flight trim kernels, as tests/tests/steady_trim.rs checks
/// them: r and x_trim against the hand-written S&L §3.6 construction and the
/// vehicles' references; ∂r/∂z against central differences of those.
fn measure_steady_trim(report: &mut Report) {
    use flightgen_tests::f16_reference::{self as f16, Tables};
    use flightgen_tests::steady_flight::body_state;
    let tables = Tables::load();
    let b747 = Aircraft::load(repo_root().join("core/aircraft/b747.toml"))
        .expect("b747.toml loads")
        .params();
    let mut rng = fastrand::Rng::with_seed(0x57EAD);
    for _ in 0..POINTS {
        let turning = rng.bool();
        let rate = -0.3 + 0.6 * rng.f64();
        let c = [
            60.0 + 190.0 * rng.f64(),
            10_000.0 * rng.f64(),
            -0.2 + 0.4 * rng.f64(),
            if turning { rate } else { 0.0 },
            if turning { 0.0 } else { rate / 2.0 },
        ];
        {
            use k::aircraft_trim_steady as t;
            let z: [f64; 6] = core::array::from_fn(|i| match i {
                0 => -0.1 + 0.4 * rng.f64(),
                1 => -0.15 + 0.3 * rng.f64(),
                5 => rng.f64(),
                _ => -0.3 + 0.6 * rng.f64(),
            });
            let residual = |z: &[f64; 6]| {
                let x = body_state(z[0], z[1], &c, b747[1]);
                let xdot = aircraft_ref::state_derivative(&x, &[z[2], z[3], z[4], z[5]], &b747);
                core::array::from_fn::<f64, 6, _>(|i| xdot[i])
            };
            let (mut r, mut dr, mut x) =
                ([0.0; t::R_NNZ], [0.0; t::DR_DZ_NNZ], [0.0; t::X_TRIM_NNZ]);
            t::aircraft_trim_steady(&z, &c, &b747, &mut r, &mut dr, &mut x);
            let dr: SMatrix<f64, 6, 6> = dense(&t::DR_DZ_COLIND, &t::DR_DZ_ROW, &dr);
            report.state("aircraft_trim_steady", worst(&r, &residual(&z), &[]));
            report.state(
                "aircraft_trim_steady",
                worst(&x, &body_state(z[0], z[1], &c, b747[1]), &[]),
            );
            report.jacobian(
                "aircraft_trim_steady",
                worst(dr.as_slice(), &jacobian(residual, &z, &[1.0; 6]), &[]),
            );
        }
        {
            use k::f16_trim_steady as t;
            let xcg = 0.25 + 0.2 * rng.f64();
            let p = f16::kernel_parameters(xcg);
            let z = [
                -0.1 + 0.6 * rng.f64(),
                -0.15 + 0.3 * rng.f64(),
                rng.f64(),
                -0.4 + 0.8 * rng.f64(),
                -0.35 + 0.7 * rng.f64(),
                -0.5 + rng.f64(),
                100.0 * rng.f64(),
            ];
            let state = |z: &[f64; 7]| {
                let body = body_state(z[0], z[1], &c, p[1]);
                core::array::from_fn::<f64, 13, _>(|i| if i < 12 { body[i] } else { z[6] })
            };
            let residual = |z: &[f64; 7]| {
                let xdot = f16::reference_xdot(&tables, &state(z), &[z[2], z[3], z[4], z[5]], xcg);
                core::array::from_fn::<f64, 7, _>(|i| xdot[if i < 6 { i } else { 12 }])
            };
            let (mut r, mut dr, mut x) =
                ([0.0; t::R_NNZ], [0.0; t::DR_DZ_NNZ], [0.0; t::X_TRIM_NNZ]);
            t::f16_trim_steady(&z, &c, &p, &mut r, &mut dr, &mut x);
            report.state("f16_trim_steady", worst(&r, &residual(&z), &[]));
            report.state("f16_trim_steady", worst(&x, &state(&z), &[]));
            if f16::near_a_kink(&state(&z), &[z[2], z[3], z[4], z[5]]) {
                continue;
            }
            let dr: SMatrix<f64, 7, 7> = dense(&t::DR_DZ_COLIND, &t::DR_DZ_ROW, &dr);
            let scale = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 100.0];
            report.jacobian(
                "f16_trim_steady",
                worst(dr.as_slice(), &jacobian(residual, &z, &scale), &[]),
            );
        }
    }
}

/// The table kernels: against CasADi's own evaluation (their reference;
/// `tests/data/tables/`, the same samples as `tests/tests/tables.rs`).
fn measure_tables(report: &mut Report) {
    macro_rules! against_samples {
        ($($kernel:ident),+) => {$(
            let (_, worst) = table_samples::compare(stringify!($kernel), k::$kernel::$kernel);
            report.state(stringify!($kernel), worst.map_or(f64::INFINITY, |w| w.4));
        )+};
    }
    against_samples!(
        table_cz0,
        table_dlda,
        table_cl,
        table_temperature,
        table_thrust,
        table_example,
        table_example_jacobian,
        table_example_gradient
    );
}

/// The NESC F-16 aerodynamics imported from DAVE-ML: against the hand-written
/// build-up and central differences, at points kept half a degree off every
/// breakpoint (a difference across a kink is not a derivative).
fn measure_daveml(report: &mut Report) {
    use flightgen_tests::nesc_f16_aero_reference::AeroReference;
    use k::{nesc_f16_aero as aero, nesc_f16_aero_jacobian as aero_jacobian};
    let reference = AeroReference::load();
    let mut rng = fastrand::Rng::with_seed(0xDA7E);
    let deg = std::f64::consts::PI / 180.0;
    // Uniform in [low, high) deg, at least 0.5° from every multiple of `step`.
    let off_grid = |rng: &mut fastrand::Rng, low: f64, high: f64, step: f64| loop {
        let v = low + (high - low) * rng.f64();
        if ((v / step).round() * step - v).abs() > 0.5 {
            return v * deg;
        }
    };
    let value = |x: &[f64; 9]| {
        let mut y = [0.0; 9];
        aero::nesc_f16_aero(x, &mut y);
        y
    };
    let scale = [100.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0];
    for _ in 0..POINTS {
        let mut uniform = |low: f64, high: f64| low + (high - low) * rng.f64();
        let (v, p, q, r) = (
            uniform(50.0, 300.0),
            uniform(-1.0, 1.0),
            uniform(-1.0, 1.0),
            uniform(-1.0, 1.0),
        );
        let (ail, rdr) = (uniform(-20.0, 20.0) * deg, uniform(-30.0, 30.0) * deg);
        let x = [
            v,
            off_grid(&mut rng, -9.0, 44.0, 5.0),
            off_grid(&mut rng, -29.0, 29.0, 5.0),
            p,
            q,
            r,
            off_grid(&mut rng, -23.0, 23.0, 12.0),
            ail,
            rdr,
        ];
        report.state(
            "nesc_f16_aero",
            worst(&value(&x), &reference.evaluate(&x), &[]),
        );
        let mut nonzeros = [0.0; aero_jacobian::DY_DX_NNZ];
        aero_jacobian::nesc_f16_aero_jacobian(&x, &mut nonzeros);
        let exact: SMatrix<f64, 9, 9> = dense(
            &aero_jacobian::DY_DX_COLIND,
            &aero_jacobian::DY_DX_ROW,
            &nonzeros,
        );
        let fd = jacobian(value, &x, &scale);
        report.jacobian(
            "nesc_f16_aero_jacobian",
            worst(exact.as_slice(), &fd, &scale),
        );
    }
}

/// The composed DAVE-ML vehicles (`<model>_force_moment`) against the NESC
/// facts' reference (`daveml_vehicle_reference`), their Jacobians against
/// central differences; as tests/tests/nesc_daveml.rs does.
fn measure_daveml_vehicles(report: &mut Report) {
    use flightgen_tests::daveml_vehicle_reference as reference;
    use k::{brick_force_moment_jacobian as bj, cannonball_force_moment_jacobian as cj};
    let (brick, (ball, _)) = (reference::brick(), reference::cannonball());
    let scale = [100.0, 100.0, 100.0, 1.0, 1.0, 1.0, 1000.0, 1.0, 300.0];
    let mut rng = fastrand::Rng::with_seed(0xDA7E_0B1C);
    for _ in 0..POINTS {
        let mut uniform = |low: f64, high: f64| low + (high - low) * rng.f64();
        let x = [
            uniform(30.0, 300.0),
            uniform(-30.0, 30.0),
            uniform(-60.0, 60.0),
            uniform(-2.0, 2.0),
            uniform(-2.0, 2.0),
            uniform(-2.0, 2.0),
            uniform(0.0, 15_000.0),
            uniform(0.2, 1.3),
            uniform(290.0, 340.0),
        ];
        let p = [uniform(0.0, 0.5), -1.0, -0.5, -2.0, 0.1524];
        let damping = [p[1], p[2], p[3]];
        let value = |x: &[f64; 9]| {
            let mut y = [0.0; 6];
            k::brick_force_moment(x, &[], &p, &mut y);
            y
        };
        let expected = reference::force_moment(&brick, p[0], damping, &x);
        report.state("brick_force_moment", worst(&value(&x), &expected, &[]));
        let mut nz = [0.0; bj::DY_DX_NNZ];
        bj::brick_force_moment_jacobian(&x, &[], &p, &mut nz);
        let exact: SMatrix<f64, 6, 9> = dense(&bj::DY_DX_COLIND, &bj::DY_DX_ROW, &nz);
        let fd = jacobian(value, &x, &scale);
        report.jacobian(
            "brick_force_moment_jacobian",
            worst(exact.as_slice(), &fd, &scale),
        );
        let value = |x: &[f64; 9]| {
            let mut y = [0.0; 6];
            k::cannonball_force_moment(x, &[], &[p[0]], &mut y);
            y
        };
        let expected = reference::force_moment(&ball, p[0], [0.0; 3], &x);
        report.state("cannonball_force_moment", worst(&value(&x), &expected, &[]));
        let mut nz = [0.0; cj::DY_DX_NNZ];
        cj::cannonball_force_moment_jacobian(&x, &[], &[p[0]], &mut nz);
        let exact: SMatrix<f64, 6, 9> = dense(&cj::DY_DX_COLIND, &cj::DY_DX_ROW, &nz);
        let fd = jacobian(value, &x, &scale);
        report.jacobian(
            "cannonball_force_moment_jacobian",
            worst(exact.as_slice(), &fd, &scale),
        );
    }
}

/// Where a kernel this report does not measure is checked against its
/// reference, by the kernel's own source (the IR's first `source`): an
/// imported DAVE-ML file's by its check data; a DAVE-ML aircraft's, whose
/// composition is checked on the fixture by tests/tests/daveml_aircraft.rs
/// (its files by their check data); a vehicle's round-Earth kernels by
/// tests/tests/round_earth_vehicles.rs; the NESC F-16's by tests/tests/nesc_f16.rs
/// and its steady trim by tests/tests/steady_trim.rs; what a control law
/// senses, and the Jacobians of that and of the outputs, by
/// tests/tests/earth_kernels.rs; the bank-angle hold written in CasADi by
/// tests/tests/simulate_round_earth.rs; an imported JSBSim aircraft's by
/// JSBSim's own trims, tests/tests/jsbsim_aircraft.rs. `None`: no reference.
fn checked_by(kernel: &str) -> Option<&'static str> {
    if kernel.starts_with("earth_") && kernel.ends_with("_output_jacobians") {
        return Some("earth_kernels");
    }
    let ir = std::fs::read_to_string(repo_root().join(format!("ir/{kernel}.json"))).ok()?;
    let source = ir.split("\"source\": \"").nth(1)?.split('"').next()?;
    match source {
        s if s.starts_with("derive/daveml/") => Some("check data"),
        s if s.starts_with("derive/jsbsim/") => Some("jsbsim_aircraft"),
        "derive/flightgen_derive/daveml_aircraft.py" => Some("daveml_aircraft"),
        "derive/flightgen_derive/nesc_f16.py" => Some("nesc_f16"),
        "derive/flightgen_derive/trim.py" => Some("steady_trim"),
        "derive/flightgen_derive/solver.py" => Some("solver_kernels"),
        "derive/flightgen_derive/sensed.py" => Some("earth_kernels"),
        "derive/laws/bank_hold.py" => Some("simulate_round_earth"),
        "derive/flightgen_derive/earth_vehicle.py"
        | "derive/flightgen_derive/aircraft.py"
        | "derive/flightgen_derive/f16.py" => Some("round_earth_veh."),
        _ => None,
    }
}

fn cell(error: Option<f64>, tolerance: f64, all_ok: &mut bool) -> String {
    match error {
        None => "–".to_string(),
        Some(e) => {
            *all_ok &= e <= tolerance;
            format!("{e:.1e}{}", if e <= tolerance { "" } else { " FAIL" })
        }
    }
}

fn main() -> ExitCode {
    let generated = match generate_kernels(&repo_root().join("ir"), &Options::default()) {
        Ok(kernels) => kernels,
        Err(error) => {
            eprintln!("error: {error}");
            return ExitCode::from(2);
        }
    };
    let mut report = Report::default();
    measure_rigid_body(&mut report);
    measure_aircraft(&mut report);
    measure_earth(&mut report);
    measure_f16(&mut report);
    measure_steady_trim(&mut report);
    measure_tables(&mut report);
    measure_daveml(&mut report);
    measure_daveml_vehicles(&mut report);
    println!(
        "{:<30} {:>8} {:>8} {:>7}  {:>16} {:>16}",
        "kernel", "IR ops", "emitted", "sin_cos", "ẋ vs reference", "∂ vs fin. diff."
    );
    let mut all_ok = true;
    for kernel in &generated {
        let s = &kernel.stats;
        let (state, jac) = match report.0.get(kernel.module_name.as_str()) {
            Some(errors) => (
                cell(errors.state, STATE_TOLERANCE, &mut all_ok),
                cell(errors.jacobian, JACOBIAN_TOLERANCE, &mut all_ok),
            ),
            None => match checked_by(&kernel.module_name) {
                Some(test) => (test.to_string(), "–".to_string()),
                None => {
                    all_ok = false;
                    ("no reference".to_string(), "FAIL".to_string())
                }
            },
        };
        println!(
            "{:<30} {:>8} {:>8} {:>7}  {:>16} {:>16}",
            kernel.module_name, s.ir_instructions, s.operations, s.sin_cos_pairs, state, jac
        );
    }
    println!(
        "worst errors over {POINTS} seeded random points per kernel; tolerances {STATE_TOLERANCE:.0e} (ẋ) and {JACOBIAN_TOLERANCE:.0e} (Jacobians)"
    );
    println!("table_*: every output against CasADi's own evaluation at the samples of tests/data/tables/");
    println!("check data: an imported DAVE-ML kernel, tested against its file's check data (tests/tests/daveml_check_*.rs)");
    println!("daveml_aircraft, round_earth_veh., nesc_f16, steady_trim, solver_kernels, earth_kernels, simulate_round_earth, jsbsim_aircraft: checked against their references by tests/tests/<that>.rs (daveml_aircraft.rs: the composition, on its fixture)");
    if all_ok {
        ExitCode::SUCCESS
    } else {
        eprintln!("error: a kernel disagrees with its reference (FAIL above)");
        ExitCode::from(1)
    }
}
