//! The 747's and the S&L F-16's wings-level trims over WGS-84
//! (`aircraft_wgs84_trim`, `f16_wgs84_trim`) solved by the library's Newton
//! (`flightgen::simulate::solve_wings_level`), against the physics: level
//! flight along the curved, rotating Earth is the flat Earth's steady
//! pull-up at the Earth-relative pitch rate q_e of following the surface
//! (the centripetal V q_e and its damping q̂), under the apparent gravity
//! the aircraft feels there (gravitation, centrifugal and Coriolis, the
//! latter's vertical part the Eötvös relief 2 Ω V_E cos φ), on a flat Earth
//! tilted to it. The flat trim of that request (the library's general trim)
//! is then the round-Earth one, to the effects it leaves out.

use flightgen::aircraft::{shipped, Aircraft, F16Aircraft};
use flightgen::generated::{
    aircraft_wgs84_trim as atrim, earth_wgs84_outputs, f16_wgs84_trim as ftrim,
};
use flightgen::simulate::{
    solve_wings_level, WingsLevelEvaluation, WingsLevelNewton, WingsLevelSolution,
};
use flightgen::sparse::{scatter_ccs, Sparsity};
use flightgen::trim::steady::{trim_steady, SteadyRequest};
use flightgen::trim::RESIDUAL_TOLERANCE;
use flightgen::vehicle::{CoefficientVehicle, ControlRole, F16Vehicle, Vehicle};
use flightgen_tests::earth_reference::{gravitation, WGS84};
use nalgebra::{SMatrix, SVector};

/// The condition: KFFA (36.02° N, 75.67° W), flying north-east (V_N = V_E),
/// level, heading along the track (β = 0).
fn condition(speed: f64, h: f64) -> [f64; 7] {
    let leg = speed / std::f64::consts::SQRT_2;
    let (lat, lon) = (
        36.019_166_7_f64.to_radians(),
        (-75.674_444_4_f64).to_radians(),
    );
    [lat, lon, h, leg, leg, 0.0, std::f64::consts::FRAC_PI_4]
}

/// Dense ∂r/∂z of a trim kernel's nonzeros.
fn dense<const N: usize>(
    colind: &'static [usize],
    row: &'static [usize],
    nz: &[f64],
) -> SMatrix<f64, N, N> {
    let mut m = SMatrix::zeros();
    scatter_ccs(&Sparsity::new(N, N, colind, row), nz, &mut m);
    m
}

/// The apparent gravity at the trim state x, m/s²: gravitation − Ω × (Ω ×
/// r) − 2 Ω × v, as (magnitude in the vertical plane of the track, its
/// component along the track ψ). J2 alone does not make the ellipsoid an
/// equipotential, so the apparent gravity leans from the normal by ~1e-5:
/// the flat Earth of the comparison is tilted to it.
fn apparent_gravity(x: &[f64], y: &[f64; 24], psi: f64) -> (f64, f64) {
    let (r, v) = ([x[0], x[1], x[2]], [x[3], x[4], x[5]]);
    let omega = WGS84.rotation_rate_rad_s;
    let g = gravitation(&WGS84, r);
    // Ω = (0, 0, ω): Ω × (Ω × r) = −ω² (x, y, 0); Ω × v = ω (−v_y, v_x, 0).
    let a = [
        g[0] + omega * omega * r[0] + 2.0 * omega * v[1],
        g[1] + omega * omega * r[1] - 2.0 * omega * v[0],
        g[2],
    ];
    let (lat, lon) = (y[0], y[1]);
    let (sl, cl, so, co) = (lat.sin(), lat.cos(), lon.sin(), lon.cos());
    // The NED axes in ECEF (docs/conventions.md, C_NE's rows).
    let north = [-sl * co, -sl * so, cl];
    let east = [-so, co, 0.0];
    let down = [-cl * co, -cl * so, -sl];
    let dot = |u: [f64; 3]| a[0] * u[0] + a[1] * u[1] + a[2] * u[2];
    let (g_down, g_track) = (dot(down), dot(north) * psi.cos() + dot(east) * psi.sin());
    (g_down.hypot(g_track), g_track)
}

/// The flat Earth's request and gravity equal to the round trim at x: the
/// pull-up at q_e, the flight-path angle to the apparent horizontal
/// (sin γ = −g_track/g), and the tilt γ to add to the flat θ.
fn flat_equivalent(x: &[f64], c: &[f64; 7]) -> (SteadyRequest, f64) {
    let y = outputs(x);
    let (g, g_track) = apparent_gravity(x, &y, c[6]);
    let speed = c[3].hypot(c[4]);
    let gamma = (-g_track / g).asin();
    let request = SteadyRequest {
        gamma,
        pitch_rate: y[10],
        ..SteadyRequest::straight(speed, c[2], 0.0)
    };
    (request, g)
}

fn outputs(x: &[f64]) -> [f64; 24] {
    let mut y = [0.0; 24];
    let x13: [f64; 13] = core::array::from_fn(|i| x[i]);
    earth_wgs84_outputs::earth_wgs84_outputs(&x13, &[0.0; 3], &mut y);
    y
}

fn trim_747(vehicle: &CoefficientVehicle, c: &[f64; 7]) -> WingsLevelSolution<3, 13> {
    let p: [f64; 44] = *vehicle.param_array();
    let l = vehicle.limits();
    let newton = WingsLevelNewton {
        start: [0.05, 0.5, -0.05],
        max_step: [0.1, 0.2, 0.1],
        travel: [
            (l.throttle_min, l.throttle_max),
            (l.elevator_min, l.elevator_max),
        ],
        names: atrim::Z_ROW_LABELS,
    };
    solve_wings_level(&newton, |z: &SVector<f64, 3>| {
        let (mut r, mut dr, mut x) = ([0.0; 3], [0.0; atrim::DR_DZ_NNZ], [0.0; 13]);
        atrim::aircraft_wgs84_trim(&(*z).into(), c, &p, &mut r, &mut dr, &mut x);
        WingsLevelEvaluation {
            r: r.into(),
            jacobian: dense(&atrim::DR_DZ_COLIND, &atrim::DR_DZ_ROW, &dr),
            state: x,
        }
    })
    .expect("the 747 trims over WGS-84")
}

/// Relative agreement of the round-Earth trim with the flat one at the
/// apparent gravity, pitch rate and flight-path angle. What is left out:
/// the inertial roll and yaw rates of the Earth's rotation and of the
/// transport rate (≤ 1e-4 rad/s), whose gyroscopic products
/// (Iz − Ix) p r ≈ 1e-8 Iy rad/s² load the pitch balance the elevator
/// holds (~1e-6 of its deflection), and the flat Earth's lateral
/// equations, which the longitudinal trim does not read. 1e-5 bounds them.
const FLAT_AGREEMENT: f64 = 1e-5;

fn assert_agree(what: &str, round: f64, flat: f64) {
    let off = (round - flat).abs() / flat.abs();
    assert!(
        off <= FLAT_AGREEMENT,
        "{what}: round {round}, flat {flat}: {off:.2e} of it"
    );
}

#[test]
fn the_747_trims_over_wgs84_as_the_flat_pull_up_under_apparent_gravity() {
    let aircraft = Aircraft::from_toml_str(shipped::B747, "b747").unwrap();
    let vehicle = CoefficientVehicle::new(aircraft);
    let (speed, h) = (236.0, 12_192.0);
    let c = condition(speed, h);
    let round = trim_747(&vehicle, &c);
    assert!(round.residual <= 1e-10, "{round:?}");
    assert!(round.iterations <= 10, "{} Newton steps", round.iterations);
    let (request, g) = flat_equivalent(&round.state, &c);
    // Flying along the surface pitches the nose down at about V/(R + h).
    let q_e = request.pitch_rate;
    assert!(
        (q_e * (6.371e6 + h) / speed + 1.0).abs() < 5e-3,
        "q_e {q_e}"
    );
    let mut flat_vehicle = vehicle.clone();
    flat_vehicle.set_param("g", g).unwrap();
    let flat = trim_steady(&flat_vehicle, &request).expect("the flat pull-up trims");
    assert!(flat.residual <= RESIDUAL_TOLERANCE);
    let control = |role| flat.controls[CoefficientVehicle::control(role)];
    assert_agree("θ", round.z[0], flat.theta() - request.gamma);
    assert_agree("throttle", round.z[1], control(ControlRole::Throttle));
    assert_agree("elevator", round.z[2], control(ControlRole::Elevator));
}

fn trim_f16(vehicle: &F16Vehicle, c: &[f64; 7]) -> WingsLevelSolution<4, 14> {
    let p: [f64; 12] = *vehicle.param_array();
    let l = vehicle.limits();
    let newton = WingsLevelNewton {
        start: [0.05, 0.2, -0.03, 20.0],
        max_step: [0.1, 0.2, 0.1, 20.0],
        travel: [
            (l.throttle_min, l.throttle_max),
            (l.elevator_min, l.elevator_max),
        ],
        names: ftrim::Z_ROW_LABELS,
    };
    solve_wings_level(&newton, |z: &SVector<f64, 4>| {
        let (mut r, mut dr, mut x) = ([0.0; 4], [0.0; ftrim::DR_DZ_NNZ], [0.0; 14]);
        ftrim::f16_wgs84_trim(&(*z).into(), c, &p, &mut r, &mut dr, &mut x);
        WingsLevelEvaluation {
            r: r.into(),
            jacobian: dense(&ftrim::DR_DZ_COLIND, &ftrim::DR_DZ_ROW, &dr),
            state: x,
        }
    })
    .expect("the F-16 trims over WGS-84")
}

/// The book's Table 3.6-2 condition, 502 ft/s at sea level; the power
/// settles where the engine holds it (the fourth unknown), and the flat
/// trim's own power is the same to the same share.
#[test]
fn the_f16_trims_over_wgs84_as_the_flat_pull_up_under_apparent_gravity() {
    let aircraft = F16Aircraft::from_toml_str(shipped::F16, "f16").unwrap();
    let vehicle = F16Vehicle::new(aircraft);
    let (speed, h) = (502.0 * 0.3048, 0.0);
    let c = condition(speed, h);
    let round = trim_f16(&vehicle, &c);
    assert!(round.residual <= 1e-10, "{round:?}");
    assert_eq!(round.state[13], round.z[3], "the power rides along");
    let (request, g) = flat_equivalent(&round.state, &c);
    let mut flat_vehicle = vehicle.clone();
    flat_vehicle.set_param("g", g).unwrap();
    let flat = trim_steady(&flat_vehicle, &request).expect("the flat pull-up trims");
    assert!(flat.residual <= RESIDUAL_TOLERANCE);
    let control = |role| flat.controls[F16Vehicle::control(role)];
    assert_agree("θ", round.z[0], flat.theta() - request.gamma);
    assert_agree("throttle", round.z[1], control(ControlRole::Throttle));
    assert_agree("elevator", round.z[2], control(ControlRole::Elevator));
    assert_agree("power", round.z[3], flat.state[12]);
}
