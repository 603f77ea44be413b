//! Every vehicle kind over a round Earth (derive/flightgen_derive/earth_vehicle.py;
//! docs/conventions.md, "Round-Earth vehicles"): the coefficient aircraft's
//! and the Stevens & Lewis F-16's `<prefix>_force_moment`, its Jacobians and
//! `<prefix>_wgs84_trim`, and `earth_*_air_acceleration`, against the
//! hand-written references (`flightgen_tests::round_earth_reference`, the
//! aircraft and F-16 references, `earth_reference::air_acceleration`) and
//! central differences of them; and at the flat-Earth limit, against the
//! flat-Earth kernels.

use flightgen::aircraft::{shipped, Aircraft};
use flightgen::generated::{
    aircraft_air_data, aircraft_force_moment, aircraft_force_moment_jacobian as afj,
    aircraft_wgs84_trim as atrim, earth_rotating_sphere_air_acceleration,
    earth_sphere_air_acceleration, earth_wgs84_air_acceleration, earth_wgs84_outputs,
    earth_wgs84_xdot, f16_force_moment, f16_force_moment_jacobian as ffj, f16_wgs84_trim as ftrim,
    f16_xdot, nesc_f16_wgs84_trim,
};
use flightgen_tests::compare::{assert_close, scale_columns};
use flightgen_tests::dense_from_ccs as dense;
use flightgen_tests::earth_reference::{
    self, air_acceleration, sample, Planet, ROTATING_SPHERE, SPHERE, WGS84,
};
use flightgen_tests::f16_reference::{self, kernel_parameters, near_a_kink, random_point, Tables};
use flightgen_tests::finite_difference;
use flightgen_tests::nesc_f16_reference::wgs84_trim::level_flight_residual;
use flightgen_tests::reference::aircraft::round_earth_forces_and_moments;
use flightgen_tests::reference::atmosphere::standard_atmosphere;
use flightgen_tests::round_earth_reference::{aircraft_residual, f16_residual};
use flightgen_tests::sample::{aircraft_point, perturbed_aircraft, Sampler};

/// Kernel and reference are two evaluation orders of the same arithmetic:
/// 1e-12 under |a − b| ≤ tol·max(1, |b|), forces and moments relative to the
/// largest of them (they are 1e5–1e7 N and N·m).
const VALUE_TOLERANCE: f64 = 1e-12;
/// Central differences (step ε^(1/3) of the typical magnitude) of the
/// references: truncation and rounding ~1e-9, far below this.
const FINITE_DIFFERENCE_TOLERANCE: f64 = 1e-6;
const POINTS: usize = 1000;

fn b747() -> [f64; 44] {
    Aircraft::from_toml_str(shipped::B747, "b747")
        .expect("the shipped 747")
        .params()
}

/// `v` divided by the largest of its first `forces` entries (at least 1).
fn relative(v: &[f64], forces: usize) -> Vec<f64> {
    let scale = v[..forces].iter().fold(1.0_f64, |m, e| m.max(e.abs()));
    v.iter()
        .enumerate()
        .map(|(i, e)| if i < forces { e / scale } else { *e })
        .collect()
}

/// Air data of a body-axis velocity and rates at altitude `h` in US 1976 air.
fn air_at(velocity_rates: &[f64], h: f64) -> [f64; 9] {
    let a = standard_atmosphere(h);
    let v = velocity_rates;
    [
        v[0],
        v[1],
        v[2],
        v[3],
        v[4],
        v[5],
        h,
        a.density_kg_m3,
        a.speed_of_sound_m_s,
    ]
}

/// A 747 point: air data below 11 km (away from the tropopause, so central
/// differences see one smooth layer), a free air acceleration of a few g,
/// inertial rates, controls over their travel, perturbed parameters.
fn aircraft_sample(rng: &mut fastrand::Rng) -> ([f64; 9], [f64; 6], [f64; 4], [f64; 44]) {
    let (x, u) = aircraft_point(rng);
    let p = perturbed_aircraft(rng, &b747());
    let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
    let air = air_at(&x, range(0.0, 10_500.0));
    let s = [
        range(-30.0, 30.0),
        range(-30.0, 30.0),
        range(-30.0, 30.0),
        range(-1.0, 1.0),
        range(-1.0, 1.0),
        range(-1.0, 1.0),
    ];
    (air, s, u, p)
}

fn aircraft_kernel(air: &[f64; 9], s: &[f64; 6], u: &[f64; 4], p: &[f64; 44]) -> [f64; 6] {
    let mut y = [0.0; 6];
    aircraft_force_moment::aircraft_force_moment(air, s, u, p, &mut y);
    y
}

#[test]
fn aircraft_force_moment_equals_the_reference() {
    let mut rng = fastrand::Rng::with_seed(0xB747_0E47);
    for _ in 0..POINTS {
        let (air, s, u, p) = aircraft_sample(&mut rng);
        let expected = round_earth_forces_and_moments(&air, &s, &u, &p);
        assert_close(
            &format!("aircraft_force_moment at x = {air:?}, s = {s:?}, u = {u:?}"),
            &relative(&aircraft_kernel(&air, &s, &u, &p), 6),
            &relative(&expected, 6),
            VALUE_TOLERANCE,
            |i| format!("[{}]", aircraft_force_moment::Y_ROW_LABELS[i]),
        );
    }
}

/// Typical sizes of the air data (m/s, rad/s, m, kg/m³, m/s) and of s
/// (m/s², rad/s), for central differences and scaled columns.
const AIR_SCALES: [f64; 9] = [100.0, 100.0, 100.0, 1.0, 1.0, 1.0, 1000.0, 0.1, 100.0];
const MOTION_SCALES: [f64; 6] = [10.0, 10.0, 10.0, 1.0, 1.0, 1.0];

/// A kernel Jacobian against central differences, both scaled by the
/// variables' typical sizes and divided by the largest force or moment.
fn assert_jacobian(what: &str, kernel: &[f64], differences: &[f64], scales: &[f64], fm: &[f64]) {
    let scale = fm.iter().fold(1.0_f64, |m, e| m.max(e.abs()));
    let norm = |m: &[f64]| -> Vec<f64> {
        scale_columns(m, scales)
            .iter()
            .enumerate()
            .map(|(i, v)| if i % fm.len() < 6 { v / scale } else { *v })
            .collect()
    };
    assert_close(
        what,
        &norm(kernel),
        &norm(differences),
        FINITE_DIFFERENCE_TOLERANCE,
        |i| format!("[row {}, column {}]", i % fm.len(), i / fm.len()),
    );
}

#[test]
fn aircraft_force_moment_jacobians_equal_central_differences() {
    let mut rng = fastrand::Rng::with_seed(0xB747_D1FF);
    for _ in 0..POINTS {
        let (air, s, u, p) = aircraft_sample(&mut rng);
        let (mut dx, mut ds, mut du) = (
            [0.0; afj::DY_DX_NNZ],
            [0.0; afj::DY_DS_NNZ],
            [0.0; afj::DY_DU_NNZ],
        );
        afj::aircraft_force_moment_jacobian(&air, &s, &u, &p, &mut dx, &mut ds, &mut du);
        let dx: nalgebra::SMatrix<f64, 6, 9> = dense(&afj::DY_DX_COLIND, &afj::DY_DX_ROW, &dx);
        let ds: nalgebra::SMatrix<f64, 6, 6> = dense(&afj::DY_DS_COLIND, &afj::DY_DS_ROW, &ds);
        let du: nalgebra::SMatrix<f64, 6, 4> = dense(&afj::DY_DU_COLIND, &afj::DY_DU_ROW, &du);
        let fm = round_earth_forces_and_moments(&air, &s, &u, &p);
        let at = format!("x = {air:?}, s = {s:?}, u = {u:?}");
        let fd_x = finite_difference::jacobian(
            |x| round_earth_forces_and_moments(x, &s, &u, &p),
            &air,
            &AIR_SCALES,
        );
        assert_jacobian(
            &format!("∂y/∂x at {at}"),
            dx.as_slice(),
            &fd_x,
            &AIR_SCALES,
            &fm,
        );
        let fd_s = finite_difference::jacobian(
            |s| round_earth_forces_and_moments(&air, s, &u, &p),
            &s,
            &MOTION_SCALES,
        );
        assert_jacobian(
            &format!("∂y/∂s at {at}"),
            ds.as_slice(),
            &fd_s,
            &MOTION_SCALES,
            &fm,
        );
        let fd_u = finite_difference::jacobian(
            |u| round_earth_forces_and_moments(&air, &s, u, &p),
            &u,
            &[1.0; 4],
        );
        assert_jacobian(
            &format!("∂y/∂u at {at}"),
            du.as_slice(),
            &fd_u,
            &[1.0; 4],
            &fm,
        );
    }
}

/// An F-16 point strictly inside every table cell (no kink for a central
/// difference to straddle): the air data of a random body state of the book's
/// envelope, a free air acceleration (unread), inertial rates 0.1 rad/s off
/// the air-relative ones (so the engine's gyroscopic term tells them apart),
/// the power.
fn f16_sample(rng: &mut fastrand::Rng) -> ([f64; 9], [f64; 7], [f64; 4], f64) {
    loop {
        let (x, u, xcg) = random_point(rng);
        if near_a_kink(&x, &u) {
            continue;
        }
        let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
        let air = air_at(&x, -x[11]);
        let s = [
            range(-30.0, 30.0),
            range(-30.0, 30.0),
            range(-30.0, 30.0),
            x[3] + range(-0.1, 0.1),
            x[4] + range(-0.1, 0.1),
            x[5] + range(-0.1, 0.1),
            x[12],
        ];
        return (air, s, u, xcg);
    }
}

fn f16_kernel(air: &[f64; 9], s: &[f64; 7], u: &[f64; 4], xcg: f64) -> [f64; 7] {
    let mut y = [0.0; 7];
    f16_force_moment::f16_force_moment(air, s, u, &kernel_parameters(xcg), &mut y);
    y
}

#[test]
fn f16_force_moment_equals_the_reference() {
    let tables = Tables::load();
    let mut rng = fastrand::Rng::with_seed(0x0F16_0E47);
    for _ in 0..POINTS {
        let (air, s, u, xcg) = f16_sample(&mut rng);
        let expected = f16_reference::round_earth_force_moment(&tables, &air, &s, &u, xcg);
        assert_close(
            &format!("f16_force_moment at x = {air:?}, s = {s:?}, u = {u:?}, xcg = {xcg}"),
            &relative(&f16_kernel(&air, &s, &u, xcg), 6),
            &relative(&expected, 6),
            VALUE_TOLERANCE,
            |i| format!("[{}]", f16_force_moment::Y_ROW_LABELS[i]),
        );
    }
}

#[test]
fn f16_force_moment_jacobians_equal_central_differences() {
    let tables = Tables::load();
    let reference = |air: &[f64; 9], s: &[f64; 7], u: &[f64; 4], xcg: f64| {
        f16_reference::round_earth_force_moment(&tables, air, s, u, xcg)
    };
    let mut rng = fastrand::Rng::with_seed(0x0F16_D1FF);
    let motion_scales = [10.0, 10.0, 10.0, 1.0, 1.0, 1.0, 10.0];
    for _ in 0..POINTS {
        let (air, s, u, xcg) = f16_sample(&mut rng);
        let p = kernel_parameters(xcg);
        let (mut dx, mut ds, mut du) = (
            [0.0; ffj::DY_DX_NNZ],
            [0.0; ffj::DY_DS_NNZ],
            [0.0; ffj::DY_DU_NNZ],
        );
        ffj::f16_force_moment_jacobian(&air, &s, &u, &p, &mut dx, &mut ds, &mut du);
        let dx: nalgebra::SMatrix<f64, 7, 9> = dense(&ffj::DY_DX_COLIND, &ffj::DY_DX_ROW, &dx);
        let ds: nalgebra::SMatrix<f64, 7, 7> = dense(&ffj::DY_DS_COLIND, &ffj::DY_DS_ROW, &ds);
        let du: nalgebra::SMatrix<f64, 7, 4> = dense(&ffj::DY_DU_COLIND, &ffj::DY_DU_ROW, &du);
        let fm = reference(&air, &s, &u, xcg);
        let at = format!("x = {air:?}, s = {s:?}, u = {u:?}, xcg = {xcg}");
        let fd_x = finite_difference::jacobian(|x| reference(x, &s, &u, xcg), &air, &AIR_SCALES);
        assert_jacobian(
            &format!("∂y/∂x at {at}"),
            dx.as_slice(),
            &fd_x,
            &AIR_SCALES,
            &fm,
        );
        let fd_s = finite_difference::jacobian(|s| reference(&air, s, &u, xcg), &s, &motion_scales);
        assert_jacobian(
            &format!("∂y/∂s at {at}"),
            ds.as_slice(),
            &fd_s,
            &motion_scales,
            &fm,
        );
        let fd_u = finite_difference::jacobian(|u| reference(&air, &s, u, xcg), &u, &[1.0; 4]);
        assert_jacobian(
            &format!("∂y/∂u at {at}"),
            du.as_slice(),
            &fd_u,
            &[1.0; 4],
            &fm,
        );
    }
}

type AirAcceleration = fn(&[f64; 13], &[f64; 3], &mut [f64; 3]);

/// The free air acceleration is of order g; compared relative to
/// max(10 m/s², |a|) (the reference's iterated geodetic latitude and its
/// own transport-rate formula agree with the kernel's to ~1e-13 of that).
#[test]
fn air_acceleration_equals_the_reference_on_every_planet() {
    let planets: [(&str, Planet, AirAcceleration); 3] = [
        (
            "sphere",
            SPHERE,
            earth_sphere_air_acceleration::earth_sphere_air_acceleration,
        ),
        (
            "rotating_sphere",
            ROTATING_SPHERE,
            earth_rotating_sphere_air_acceleration::earth_rotating_sphere_air_acceleration,
        ),
        (
            "wgs84",
            WGS84,
            earth_wgs84_air_acceleration::earth_wgs84_air_acceleration,
        ),
    ];
    let mut rng = fastrand::Rng::with_seed(0xA1C0);
    let mut s = Sampler::new(move || rng.f64());
    for (name, planet, kernel) in planets {
        for _ in 0..POINTS {
            let x = sample::state(&mut s, &planet);
            let wind = [
                s.range(-40.0, 40.0),
                s.range(-40.0, 40.0),
                s.range(-10.0, 10.0),
            ];
            let mut a = [0.0; 3];
            kernel(&x, &wind, &mut a);
            let expected = air_acceleration(&planet, &x, &wind);
            let scale = expected.iter().fold(10.0_f64, |m, v| m.max(v.abs()));
            assert_close(
                &format!("{name} air acceleration at x = {x:?}, wind = {wind:?}"),
                &a.map(|v| v / scale),
                &expected.map(|v| v / scale),
                VALUE_TOLERANCE,
                |i| format!("[{i}]"),
            );
        }
    }
}

/// The design's premise: along the full state derivative under any force F,
/// the air-relative velocity changes at F/m + a₀. Central differences of the
/// output kernel's (u_a, v_a, w_a) along ẋ (step 1e-5 s: the truncation,
/// ~h² ω² |v_a| with rates to 2 rad/s, and the rounding, ~ε |v_a|/h, are both
/// below 1e-8 of the rate) against the kernels, to 1e-6 of max(10 m/s², |rate|).
#[test]
fn the_force_adds_f_over_m_to_the_free_air_acceleration() {
    let mut rng = fastrand::Rng::with_seed(0xF0F1);
    let mut s = Sampler::new(move || rng.f64());
    for _ in 0..200 {
        let x = sample::state(&mut s, &WGS84);
        let p = sample::parameters(&mut s);
        let force = sample::input(&mut s, &p);
        let wind = [s.range(-40.0, 40.0), s.range(-40.0, 40.0), 0.0];
        let mut xdot = [0.0; 13];
        earth_wgs84_xdot::earth_wgs84_xdot(&x, &force, &p, &mut xdot);
        let h = 1e-5;
        let air_velocity_at = |step: f64| {
            let moved: [f64; 13] = core::array::from_fn(|i| x[i] + step * xdot[i]);
            let mut y = [0.0; 24];
            earth_wgs84_outputs::earth_wgs84_outputs(&moved, &wind, &mut y);
            [y[12], y[13], y[14]]
        };
        let (plus, minus) = (air_velocity_at(h), air_velocity_at(-h));
        let rate: [f64; 3] = core::array::from_fn(|i| (plus[i] - minus[i]) / (2.0 * h));
        let mut a = [0.0; 3];
        earth_wgs84_air_acceleration::earth_wgs84_air_acceleration(&x, &wind, &mut a);
        let predicted: [f64; 3] = core::array::from_fn(|i| force[i] / p[0] + a[i]);
        let scale = rate.iter().fold(10.0_f64, |m, v| m.max(v.abs()));
        assert_close(
            &format!("d/dt (u_a, v_a, w_a) at x = {x:?}, F = {force:?}"),
            &predicted.map(|v| v / scale),
            &rate.map(|v| v / scale),
            FINITE_DIFFERENCE_TOLERANCE,
            |i| format!("[{i}]"),
        );
    }
}

/// At the flat-Earth limit the round-Earth force is the flat one: at the air
/// data of a flat-Earth state, with the flat Earth's free air acceleration
/// (gravity and the ω × V terms, (−g sθ − q w + r v, g cθ sφ − r u + p w,
/// g cθ cφ − p v + q u)), the 747's force and moment are `aircraft_air_data`'s.
#[test]
fn at_the_flat_earth_limit_the_747_force_is_the_flat_kernels() {
    let mut rng = fastrand::Rng::with_seed(0xF1A7);
    for _ in 0..POINTS {
        let (x, u) = aircraft_point(&mut rng);
        let p = perturbed_aircraft(&mut rng, &b747());
        let mut y = [0.0; 22];
        aircraft_air_data::aircraft_air_data(&x, &u, &p, &mut y);
        let air = [x[0], x[1], x[2], x[3], x[4], x[5], -x[11], y[6], y[7]];
        let s = flat_free_acceleration(&x, p[1]);
        assert_close(
            &format!("force and moment at the flat state {x:?}, u = {u:?}"),
            &relative(&aircraft_kernel(&air, &s, &u, &p), 6),
            &relative(&y[16..22], 6),
            VALUE_TOLERANCE,
            |i| format!("[{}]", aircraft_force_moment::Y_ROW_LABELS[i]),
        );
    }
}

/// The flat Earth's s: free air acceleration and the (inertial) body rates.
fn flat_free_acceleration(x: &[f64], g: f64) -> [f64; 6] {
    let [u, v, w, p, q, r, phi, theta] = [x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7]];
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = phi.sin_cos();
    [
        -g * st - q * w + r * v,
        g * ct * sp - r * u + p * w,
        g * ct * cp - p * v + q * u,
        p,
        q,
        r,
    ]
}

/// The same for the F-16: its flat-Earth force and moment are the ones its
/// state derivative implies, F = m (v̇ + ω × v − g_B), M = I ω̇ + ω × (I ω),
/// and its power rate is `f16_xdot`'s. Compared relative to the largest
/// force or moment; the recovered F and M carry the cancellation of m v̇
/// against m ω × v (up to 10× the largest), hence ~1e-14 of that here.
#[test]
fn at_the_flat_earth_limit_the_f16_force_is_the_flat_kernels() {
    let mut rng = fastrand::Rng::with_seed(0xF1A8);
    for _ in 0..POINTS {
        let (x, u, xcg) = random_point(&mut rng);
        let p = kernel_parameters(xcg);
        let mut xdot = [0.0; 13];
        f16_xdot::f16_xdot(&x, &u, &p, &mut xdot);
        let air = air_at(&x, -x[11]);
        let flat = flat_free_acceleration(&x, p[1]);
        let s = [flat[0], flat[1], flat[2], x[3], x[4], x[5], x[12]];
        let implied = implied_force_moment(&x, &xdot, &p);
        let mut expected = implied.to_vec();
        expected.push(xdot[12]);
        assert_close(
            &format!("force, moment and power rate at the flat state {x:?}, u = {u:?}"),
            &relative(&f16_kernel(&air, &s, &u, xcg), 6),
            &relative(&expected, 6),
            VALUE_TOLERANCE,
            |i| format!("[{}]", f16_force_moment::Y_ROW_LABELS[i]),
        );
    }
}

/// F = m (v̇ + ω × v − g_B) and M = I ω̇ + ω × (I ω) of a flat-Earth state
/// derivative, p = (m, g, Ix, Iy, Iz, Ixz, …).
fn implied_force_moment(x: &[f64; 13], xdot: &[f64; 13], p: &[f64; 12]) -> [f64; 6] {
    let (m, g, ix, iy, iz, ixz) = (p[0], p[1], p[2], p[3], p[4], p[5]);
    let s = flat_free_acceleration(x, g);
    let [pr, qr, rr] = [x[3], x[4], x[5]];
    let [pd, qd, rd] = [xdot[3], xdot[4], xdot[5]];
    let h = [ix * pr - ixz * rr, iy * qr, iz * rr - ixz * pr];
    [
        m * (xdot[0] - s[0]),
        m * (xdot[1] - s[1]),
        m * (xdot[2] - s[2]),
        ix * pd - ixz * rd + qr * h[2] - rr * h[1],
        iy * qd + rr * h[0] - pr * h[2],
        iz * rd - ixz * pd + pr * h[1] - qr * h[0],
    ]
}

mod wgs84_trim {
    //! `aircraft_wgs84_trim` and `f16_wgs84_trim` against
    //! `round_earth_reference` and central differences of it; their states
    //! against the NESC F-16's (one construction for every vehicle); and
    //! their residuals against the runner's chain of kernels.

    use super::*;

    /// As for `nesc_f16_wgs84_trim` (tests/tests/nesc_f16.rs): the residual's
    /// terms are of order g, compared relative to max(10 m/s², |r|).
    const RESIDUAL_TOLERANCE: f64 = 1e-12;

    /// A condition anywhere on the globe below 10.5 km (the US 1976 and the
    /// book's ADC each smooth there, away from 11 km and 35 000 ft), the
    /// course ψ + β off the heading so that β ≠ 0, climbing or descending a
    /// little; θ = α + γ.
    fn condition(rng: &mut fastrand::Rng, speed: f64, alpha: f64) -> ([f64; 7], f64) {
        let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
        let (psi, beta, gamma) = (range(-3.1, 3.1), range(-0.2, 0.2), range(-0.05, 0.05));
        let course = psi + beta;
        let c = [
            range(-1.4, 1.4),
            range(-3.1, 3.1),
            range(0.0, 10_500.0),
            speed * gamma.cos() * course.cos(),
            speed * gamma.cos() * course.sin(),
            -speed * gamma.sin(),
            psi,
        ];
        (c, alpha + gamma)
    }

    fn aircraft_point(rng: &mut fastrand::Rng) -> ([f64; 3], [f64; 7], [f64; 44]) {
        let p = perturbed_aircraft(rng, &b747());
        let (speed, alpha) = (100.0 + 180.0 * rng.f64(), -0.05 + 0.25 * rng.f64());
        let (c, theta) = condition(rng, speed, alpha);
        ([theta, rng.f64(), -0.3 + 0.6 * rng.f64()], c, p)
    }

    fn aircraft_kernel(
        z: &[f64; 3],
        c: &[f64; 7],
        p: &[f64; 44],
    ) -> ([f64; 3], [f64; 9], [f64; 13]) {
        let (mut r, mut dr, mut x) = ([0.0; 3], [0.0; atrim::DR_DZ_NNZ], [0.0; 13]);
        atrim::aircraft_wgs84_trim(z, c, p, &mut r, &mut dr, &mut x);
        (r, dr, x)
    }

    fn relative_to_g(v: &[f64]) -> Vec<f64> {
        let scale = v.iter().fold(10.0_f64, |m, e| m.max(e.abs()));
        v.iter().map(|e| e / scale).collect()
    }

    /// The NESC F-16's trim state at the same θ and condition: the level
    /// state is one construction for every vehicle.
    fn nesc_state(theta: f64, c: &[f64; 7]) -> [f64; 13] {
        let (mut r, mut dr, mut x) = ([0.0; 3], [0.0; nesc_f16_wgs84_trim::DR_DZ_NNZ], [0.0; 13]);
        nesc_f16_wgs84_trim::nesc_f16_wgs84_trim(
            &[theta, 0.5, 0.0],
            c,
            &[25.0, 9000.0],
            &mut r,
            &mut dr,
            &mut x,
        );
        x
    }

    #[test]
    fn aircraft_residual_and_state_equal_the_reference() {
        let mut rng = fastrand::Rng::with_seed(0x7815_B747);
        for _ in 0..POINTS {
            let (z, c, p) = aircraft_point(&mut rng);
            let (r, _, x) = aircraft_kernel(&z, &c, &p);
            let expected = aircraft_residual(&z, &c, &p);
            assert_close(
                &format!("residual at z = {z:?}, c = {c:?}"),
                &relative_to_g(&r),
                &relative_to_g(&expected),
                RESIDUAL_TOLERANCE,
                |i| format!("[{}]", atrim::R_ROW_LABELS[i]),
            );
            assert_eq!(x, nesc_state(z[0], &c), "x_trim at z = {z:?}, c = {c:?}");
        }
    }

    #[test]
    fn aircraft_jacobian_equals_central_differences() {
        let mut rng = fastrand::Rng::with_seed(0x7815_B7D1);
        for _ in 0..POINTS {
            let (z, c, p) = aircraft_point(&mut rng);
            let (_, nonzeros, _) = aircraft_kernel(&z, &c, &p);
            let jacobian: nalgebra::SMatrix<f64, 3, 3> =
                dense(&atrim::DR_DZ_COLIND, &atrim::DR_DZ_ROW, &nonzeros);
            let fd = finite_difference::jacobian(|z| aircraft_residual(z, &c, &p), &z, &[1.0; 3]);
            assert_close(
                &format!("∂r/∂z at z = {z:?}, c = {c:?}"),
                &relative_to_g(jacobian.as_slice()),
                &relative_to_g(&fd),
                FINITE_DIFFERENCE_TOLERANCE,
                |i| {
                    format!(
                        "[{}, {}]",
                        atrim::R_ROW_LABELS[i % 3],
                        atrim::Z_ROW_LABELS[i / 3]
                    )
                },
            );
        }
    }

    /// (z, c, xcg) of the F-16 whose state lies a tenth of a table cell or
    /// more from every breakpoint and threshold ([`near_a_kink`] of the
    /// body-axis state with the same air data).
    fn f16_point(rng: &mut fastrand::Rng) -> ([f64; 4], [f64; 7], f64) {
        loop {
            let (speed, alpha) = (80.0 + 200.0 * rng.f64(), -0.1 + 0.5 * rng.f64());
            let (c, theta) = condition(rng, speed, alpha);
            let power = if rng.bool() {
                2.0 + 46.0 * rng.f64()
            } else {
                52.0 + 46.0 * rng.f64()
            };
            let z = [
                theta,
                rng.f64(),
                (-24.0 + 48.0 * rng.f64()).to_radians(),
                power,
            ];
            let xcg = 0.25 + 0.2 * rng.f64();
            let x = flightgen_tests::nesc_f16_reference::wgs84_trim::state(&[z[0], z[1], z[2]], &c);
            let y = earth_reference::outputs(&WGS84, &x, &[0.0; 3]);
            let body = [
                y[12], y[13], y[14], y[9], y[10], y[11], 0.0, 0.0, 0.0, 0.0, 0.0, -y[2], power,
            ];
            if !near_a_kink(&body, &[z[1], z[2], 0.0, 0.0]) {
                return (z, c, xcg);
            }
        }
    }

    fn f16_kernel(z: &[f64; 4], c: &[f64; 7], xcg: f64) -> ([f64; 4], [f64; 10], [f64; 14]) {
        let (mut r, mut dr, mut x) = ([0.0; 4], [0.0; ftrim::DR_DZ_NNZ], [0.0; 14]);
        ftrim::f16_wgs84_trim(z, c, &kernel_parameters(xcg), &mut r, &mut dr, &mut x);
        (r, dr, x)
    }

    #[test]
    fn f16_residual_and_state_equal_the_reference() {
        let tables = Tables::load();
        let mut rng = fastrand::Rng::with_seed(0x7815_0F16);
        for _ in 0..POINTS {
            let (z, c, xcg) = f16_point(&mut rng);
            let (r, _, x) = f16_kernel(&z, &c, xcg);
            let expected = f16_residual(&tables, &z, &c, xcg);
            assert_close(
                &format!("residual at z = {z:?}, c = {c:?}, xcg = {xcg}"),
                &relative_to_g(&r),
                &relative_to_g(&expected),
                RESIDUAL_TOLERANCE,
                |i| format!("[{}]", ftrim::R_ROW_LABELS[i]),
            );
            assert_eq!(
                x[..13],
                nesc_state(z[0], &c),
                "x_trim at z = {z:?}, c = {c:?}"
            );
            assert_eq!(x[13], z[3], "the power rides along as the 14th state");
        }
    }

    #[test]
    fn f16_jacobian_equals_central_differences() {
        let tables = Tables::load();
        let mut rng = fastrand::Rng::with_seed(0x7815_0FD1);
        for _ in 0..POINTS {
            let (z, c, xcg) = f16_point(&mut rng);
            let (_, nonzeros, _) = f16_kernel(&z, &c, xcg);
            let jacobian: nalgebra::SMatrix<f64, 4, 4> =
                dense(&ftrim::DR_DZ_COLIND, &ftrim::DR_DZ_ROW, &nonzeros);
            let fd = finite_difference::jacobian(
                |z| f16_residual(&tables, z, &c, xcg),
                &z,
                &[1.0, 1.0, 1.0, 10.0],
            );
            assert_close(
                &format!("∂r/∂z at z = {z:?}, c = {c:?}, xcg = {xcg}"),
                &scale_columns(jacobian.as_slice(), &[1.0, 1.0, 1.0, 10.0]),
                &scale_columns(&fd, &[1.0, 1.0, 1.0, 10.0]),
                FINITE_DIFFERENCE_TOLERANCE,
                |i| {
                    format!(
                        "[{}, {}]",
                        ftrim::R_ROW_LABELS[i % 4],
                        ftrim::Z_ROW_LABELS[i / 4]
                    )
                },
            );
        }
    }

    /// The trim residual is the runner's equations: at the trim state, the
    /// chain a round-Earth run evaluates (outputs → free air acceleration →
    /// force and moment → `earth_wgs84_xdot`) gives the same (dV/dt, dv_D/dt,
    /// q̇), to 1e-12 of max(10 m/s², |r|).
    #[test]
    fn the_747_trim_residual_is_the_runners_state_derivative() {
        let mut rng = fastrand::Rng::with_seed(0x7815_C4A1);
        for _ in 0..200 {
            let (z, c, p) = aircraft_point(&mut rng);
            let (r, _, x) = aircraft_kernel(&z, &c, &p);
            let mut y = [0.0; 24];
            earth_wgs84_outputs::earth_wgs84_outputs(&x, &[0.0; 3], &mut y);
            let mut a = [0.0; 3];
            earth_wgs84_air_acceleration::earth_wgs84_air_acceleration(&x, &[0.0; 3], &mut a);
            let air = earth_reference::air_of(&y);
            let s = [a[0], a[1], a[2], x[10], x[11], x[12]];
            let fm = super::aircraft_kernel(&air, &s, &[z[2], 0.0, 0.0, z[1]], &p);
            let mut xdot = [0.0; 13];
            earth_wgs84_xdot::earth_wgs84_xdot(
                &x,
                &fm,
                &[p[0], p[2], p[3], p[4], 0.0, 0.0, p[5]],
                &mut xdot,
            );
            assert_close(
                &format!("runner's residual at z = {z:?}, c = {c:?}"),
                &relative_to_g(&level_flight_residual(&x, &xdot, &y)),
                &relative_to_g(&r),
                RESIDUAL_TOLERANCE,
                |i| format!("[{}]", atrim::R_ROW_LABELS[i]),
            );
        }
    }
}

/// `<prefix>_earth_parameters`: the Earth's (m, Ix, Iy, Iz, Ixy, Iyz, Ixz)
/// from each kind's parameters: the 747's and the F-16's own entries (the
/// conventions' order m, g, Ix, Iy, Iz, Ixz), the NESC F-16's mass given
/// and F16_inertia.dml's inertia. Exact: they are copies.
#[test]
fn earth_parameters_are_each_kinds_mass_and_inertia() {
    use flightgen::generated::{
        aircraft_earth_parameters, f16_earth_parameters, nesc_f16_earth_parameters,
    };
    let mut rng = fastrand::Rng::with_seed(0xEA27);
    for _ in 0..100 {
        let p = perturbed_aircraft(&mut rng, &b747());
        let mut out = [0.0; 7];
        aircraft_earth_parameters::aircraft_earth_parameters(&p, &mut out);
        assert_eq!(out, [p[0], p[2], p[3], p[4], 0.0, 0.0, p[5]]);
        let p = kernel_parameters(0.25 + 0.2 * rng.f64());
        f16_earth_parameters::f16_earth_parameters(&p, &mut out);
        assert_eq!(out, [p[0], p[2], p[3], p[4], 0.0, 0.0, p[5]]);
    }
    let mass = flightgen_tests::nesc_f16_reference::mass_kg();
    let mut out = [0.0; 7];
    nesc_f16_earth_parameters::nesc_f16_earth_parameters(&[25.0, mass], &mut out);
    let [ix, iy, iz, ixz] = flightgen_tests::nesc_f16_reference::inertia_kg_m2();
    assert_close(
        "NESC F-16 mass properties",
        &out,
        &[mass, ix, iy, iz, 0.0, 0.0, ixz],
        VALUE_TOLERANCE,
        |i| format!("[{}]", nesc_f16_earth_parameters::P_EARTH_ROW_LABELS[i]),
    );
}
