//! The generated round-Earth kernels (`earth_{sphere,rotating_sphere,wgs84}_*`)
//!
//! 1. against the hand-written reference `flightgen_tests::earth_reference`
//!    at 1,000 random states per planet: `|kernel − reference| ≤ 1e-12 ·
//!    max(1, |reference|)`. Both evaluate the same physics in double
//!    precision by different formulas (closed-form against iterated geodesy,
//!    Schur elimination against the adjugate inverse, …); they differ by
//!    roundings of the largest terms, ~1e-15 relative, so 1e-12 leaves a wide
//!    margin for rounding and none for a wrong term;
//! 2. their Jacobians against central differences of the reference,
//!    `≤ 1e-6 · max(1, |difference|)` with each variable measured in units of
//!    its typical size (position 1e6 m, velocity 100 m/s, quaternion 1, rate
//!    1 rad/s; force m · 10 m/s², moment the largest inertia · 1 rad/s²), so
//!    that gravity-gradient entries of 1e-6 /s² are checked as entries of 1;
//! 3. in a physics check against the NASA NESC reference data checked in under
//!    tests/data/nesc/: check cases 1–10 (dropped and launched spheres,
//!    tumbling bricks, over the non-rotating and rotating sphere and the
//!    WGS-84 ellipsoid, in still air, a steady wind and a shear), each
//!    integrated here by classical RK4 at 0.01 s on the generated ẋ, with the
//!    vehicle's drag or damping computed from the generated output kernel,
//!    must lie at every whole second inside the range the published
//!    simulators span, widened by the margins of `flightgen::nesc::MARGINS`, for every
//!    published quantity: ECEF position, NED velocity, geodetic altitude,
//!    latitude, longitude, gravitation, Euler angles, inertial body rates,
//!    altitude rate and the air data.

use std::f64::consts::{FRAC_PI_2, PI};

use flightgen::generated::{
    earth_rotating_sphere_fused, earth_rotating_sphere_outputs, earth_rotating_sphere_xdot,
    earth_sphere_fused, earth_sphere_outputs, earth_sphere_state_from_geodetic, earth_sphere_xdot,
    earth_wgs84_fused, earth_wgs84_outputs, earth_wgs84_state_from_geodetic, earth_wgs84_xdot,
};
use flightgen::nesc::{self, AirEffect};
use flightgen::simulate::EarthSample;
use flightgen_tests::compare::{assert_close, scale_columns};
use flightgen_tests::earth_reference::{self as reference, Planet};
use flightgen_tests::finite_difference;
use flightgen_tests::sample::Sampler;

const CASES: usize = 1000;
const TOLERANCE: f64 = 1e-12;
const DIFFERENCE_TOLERANCE: f64 = 1e-6;
const FEET: f64 = 0.3048; // m per international foot
/// Geodetic altitude against the reference, in ulp of |r| (see
/// `outputs_match_reference`); derive/tests/test_earth.py measures the
/// closed form within 2.5 ulp of the exact value, the iteration adds its own.
const ALTITUDE_ULPS: f64 = 8.0;

type Xdot = fn(&[f64; 13], &[f64; 6], &[f64; 7], &mut [f64; 13]);
/// A fused kernel's (ẋ, ∂ẋ/∂x, ∂ẋ/∂u), the Jacobians dense column-major.
type Fused = fn(&[f64; 13], &[f64; 6], &[f64; 7]) -> ([f64; 13], Vec<f64>, Vec<f64>);

macro_rules! fused {
    ($kernel:ident) => {{
        fn dense(x: &[f64; 13], u: &[f64; 6], p: &[f64; 7]) -> ([f64; 13], Vec<f64>, Vec<f64>) {
            use $kernel as k;
            let (mut xdot, mut dx, mut du) =
                ([0.0; 13], [0.0; k::DXDOT_DX_NNZ], [0.0; k::DXDOT_DU_NNZ]);
            k::$kernel(x, u, p, &mut xdot, &mut dx, &mut du);
            (
                xdot,
                scatter::<13>(&k::DXDOT_DX_COLIND, &k::DXDOT_DX_ROW, &dx),
                scatter::<6>(&k::DXDOT_DU_COLIND, &k::DXDOT_DU_ROW, &du),
            )
        }
        dense as Fused
    }};
}

fn fused_kernels() -> [Fused; 3] {
    [
        fused!(earth_sphere_fused),
        fused!(earth_rotating_sphere_fused),
        fused!(earth_wgs84_fused),
    ]
}
type Outputs = fn(&[f64; 13], &[f64; 3], &mut [f64; 24]);
type Initial = fn(&[f64; 12], &mut [f64; 13]);

struct Model {
    name: &'static str,
    planet: Planet,
    xdot: Xdot,
    outputs: Outputs,
    initial: Initial,
}

const MODELS: [Model; 3] = [
    Model {
        name: "sphere",
        planet: reference::SPHERE,
        xdot: earth_sphere_xdot,
        outputs: earth_sphere_outputs,
        initial: earth_sphere_state_from_geodetic,
    },
    Model {
        name: "rotating_sphere",
        planet: reference::ROTATING_SPHERE,
        xdot: earth_rotating_sphere_xdot,
        outputs: earth_rotating_sphere_outputs,
        // The initial state does not depend on the rotation.
        initial: earth_sphere_state_from_geodetic,
    },
    Model {
        name: "wgs84",
        planet: reference::WGS84,
        xdot: earth_wgs84_xdot,
        outputs: earth_wgs84_outputs,
        initial: earth_wgs84_state_from_geodetic,
    },
];

fn sampler(seed: u64) -> Sampler<impl FnMut() -> f64> {
    let mut rng = fastrand::Rng::with_seed(seed);
    Sampler::new(move || rng.f64())
}

use flightgen_tests::earth_reference::sample::{
    input as random_input, input_scales, parameters as random_parameters, state as random_state,
    STATE_SCALES,
};

fn label(names: &'static [&'static str]) -> impl Fn(usize) -> String {
    move |i| format!("[{}]", names[i])
}

#[test]
fn state_derivative_matches_reference() {
    for (index, model) in MODELS.iter().enumerate() {
        let mut s = sampler(0xea47_0000 + index as u64);
        for _ in 0..CASES {
            let x = random_state(&mut s, &model.planet);
            let p = random_parameters(&mut s);
            let u = random_input(&mut s, &p);
            let mut xdot = [0.0; 13];
            (model.xdot)(&x, &u, &p, &mut xdot);
            let expected = reference::state_derivative(&model.planet, &x, &u, &p);
            assert_close(
                &format!("earth_{}_xdot at {x:?}", model.name),
                &xdot,
                &expected,
                TOLERANCE,
                label(&earth_wgs84_xdot::XDOT_ROW_LABELS),
            );
        }
    }
}

/// Angles are compared modulo 2π (ψ, φ and λ may come out as +π or −π).
fn unwrap_angles(actual: &mut [f64; 24], expected: &[f64; 24]) {
    for i in [1, 6, 8] {
        actual[i] = expected[i]
            + (actual[i] - expected[i] + std::f64::consts::PI)
                .rem_euclid(2.0 * std::f64::consts::PI)
            - std::f64::consts::PI;
    }
}

#[test]
fn outputs_match_reference() {
    for (index, model) in MODELS.iter().enumerate() {
        let mut s = sampler(0xea47_0100 + index as u64);
        for _ in 0..CASES {
            let x = random_state(&mut s, &model.planet);
            let wind = [
                s.range(-40.0, 40.0),
                s.range(-40.0, 40.0),
                s.range(-10.0, 10.0),
            ];
            let mut y = [0.0; 24];
            (model.outputs)(&x, &wind, &mut y);
            let expected = reference::outputs(&model.planet, &x, &wind);
            unwrap_angles(&mut y, &expected);
            // h is a difference of Earth-radius-sized terms: its rounding is a
            // few ulp of |r| (9.3e-10 m), whatever h itself is.
            let radius = x[0].hypot(x[1]).hypot(x[2]);
            assert!(
                (y[2] - expected[2]).abs() <= ALTITUDE_ULPS * ulp(radius),
                "earth_{}_outputs at {x:?}: h {} against {}",
                model.name,
                y[2],
                expected[2]
            );
            y[2] = expected[2];
            assert_close(
                &format!("earth_{}_outputs at {x:?}", model.name),
                &y,
                &expected,
                TOLERANCE,
                label(&earth_wgs84_outputs::Y_ROW_LABELS),
            );
        }
    }
}

#[test]
fn initial_state_matches_reference() {
    for (index, model) in MODELS.iter().enumerate() {
        let mut s = sampler(0xea47_0200 + index as u64);
        for _ in 0..CASES {
            let g = [
                s.range(-FRAC_PI_2, FRAC_PI_2),
                s.range(-PI, PI),
                s.range(-500.0, 1e6),
                s.range(-300.0, 300.0),
                s.range(-300.0, 300.0),
                s.range(-300.0, 300.0),
                s.range(-PI, PI),
                s.range(-FRAC_PI_2, FRAC_PI_2),
                s.range(-PI, PI),
                s.range(-2.0, 2.0),
                s.range(-2.0, 2.0),
                s.range(-2.0, 2.0),
            ];
            let mut x = [0.0; 13];
            (model.initial)(&g, &mut x);
            let (position, velocity, c_be) = reference::state_from_geodetic(&model.planet, &g);
            let what = format!("earth_{}_state_from_geodetic at {g:?}", model.name);
            assert_close(&what, &x[0..3], &position, TOLERANCE, |i| format!("[r{i}]"));
            assert_close(&what, &x[3..6], &velocity, TOLERANCE, |i| format!("[v{i}]"));
            assert_close(&what, &x[10..13], &g[9..12], 0.0, |i| format!("[ω{i}]"));
            let norm = x[6..10].iter().map(|c| c * c).sum::<f64>().sqrt();
            assert_close(&what, &[norm], &[1.0], TOLERANCE, |_| "|q|".into());
            let rotated =
                reference::transpose(&reference::ecef_from_body(&[x[6], x[7], x[8], x[9]]));
            assert_close(
                &what,
                rotated.as_flattened(),
                c_be.as_flattened(),
                TOLERANCE,
                |i| format!("[C_BE {}, {}]", i / 3, i % 3),
            );
        }
    }
}

#[test]
fn fused_kernels_give_the_xdot_kernels_values_bit_for_bit() {
    for (model, fused) in MODELS.iter().zip(fused_kernels()) {
        let mut s = sampler(0xea47_0300);
        for _ in 0..100 {
            let x = random_state(&mut s, &model.planet);
            let p = random_parameters(&mut s);
            let u = random_input(&mut s, &p);
            let mut a = [0.0; 13];
            (model.xdot)(&x, &u, &p, &mut a);
            let (b, _, _) = fused(&x, &u, &p);
            assert_eq!(
                a.map(f64::to_bits),
                b.map(f64::to_bits),
                "earth_{}",
                model.name
            );
        }
    }
}

#[test]
fn jacobians_match_central_differences_of_the_reference() {
    use earth_wgs84_fused as k;
    for (model, fused) in MODELS.iter().zip(fused_kernels()) {
        let mut s = sampler(0xea47_0400);
        for _ in 0..CASES {
            let x = random_state(&mut s, &model.planet);
            let p = random_parameters(&mut s);
            let u = random_input(&mut s, &p);
            let (_, dense_dx, dense_du) = fused(&x, &u, &p);
            let f_x = |x: &[f64; 13]| reference::state_derivative(&model.planet, x, &u, &p);
            let f_u = |u: &[f64; 6]| reference::state_derivative(&model.planet, &x, u, &p);
            let input_scales = input_scales(&p);
            let what = format!("earth_{} at {x:?}", model.name);
            let diff_x = finite_difference::jacobian(f_x, &x, &STATE_SCALES);
            assert_close(
                &format!("{what}: dxdot_dx"),
                &scale_columns(&dense_dx, &STATE_SCALES),
                &scale_columns(&diff_x, &STATE_SCALES),
                DIFFERENCE_TOLERANCE,
                |i| {
                    format!(
                        "[{}, {}]",
                        k::XDOT_ROW_LABELS[i % 13],
                        k::X_ROW_LABELS[i / 13]
                    )
                },
            );
            let diff_u = finite_difference::jacobian(f_u, &u, &input_scales);
            assert_close(
                &format!("{what}: dxdot_du"),
                &scale_columns(&dense_du, &input_scales),
                &scale_columns(&diff_u, &input_scales),
                DIFFERENCE_TOLERANCE,
                |i| {
                    format!(
                        "[{}, {}]",
                        k::XDOT_ROW_LABELS[i % 13],
                        k::U_ROW_LABELS[i / 13]
                    )
                },
            );
        }
    }
}

/// A column-major 13×N matrix from CCS nonzeros.
fn scatter<const N: usize>(colind: &[usize], row: &[usize], nonzeros: &[f64]) -> Vec<f64> {
    let mut dense = vec![0.0; 13 * N];
    for column in 0..N {
        for k in colind[column]..colind[column + 1] {
            dense[column * 13 + row[k]] = nonzeros[k];
        }
    }
    dense
}

// --- the NESC check cases -----------------------------------------------------

/// One simulator's whole-second rows: column name → 31 values.
struct Reference {
    columns: Vec<(String, Vec<f64>)>,
}

fn read_case(directory: &str) -> Vec<Reference> {
    let dir = flightgen_tests::repo_root()
        .join("tests/data/nesc")
        .join(directory);
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.expect("directory entry").path())
        .filter(|path| path.extension().is_some_and(|e| e == "csv"))
        .collect();
    files.sort();
    files
        .iter()
        .map(|path| {
            let text = std::fs::read_to_string(path).expect("reference file");
            let mut lines = text.lines();
            let names: Vec<&str> = lines.next().expect("header").split(',').collect();
            let rows: Vec<Vec<f64>> = lines
                .map(|line| {
                    line.split(',')
                        .map(|v| v.parse().expect("number"))
                        .collect()
                })
                .collect();
            assert_eq!(
                rows.len(),
                31,
                "{}: one row per second, 0 to 30 s",
                path.display()
            );
            Reference {
                columns: names
                    .iter()
                    .enumerate()
                    .map(|(i, name)| (name.to_string(), rows.iter().map(|r| r[i]).collect()))
                    .collect(),
            }
        })
        .collect()
}

/// The NESC columns (after `time`) computed from a state and its outputs,
/// in the files' units.
fn nesc_columns(x: &[f64; 13], y: &[f64; 24]) -> Vec<(&'static str, f64)> {
    let sample = EarthSample {
        t: 0.0,
        state: *x,
        outputs: *y,
    };
    nesc::COLUMNS[1..]
        .iter()
        .copied()
        .zip(nesc::row(&sample)[1..].iter().copied())
        .collect()
}

/// The spacing of doubles at `value` (> 0).
fn ulp(value: f64) -> f64 {
    f64::from_bits(value.to_bits() + 1) - value
}

/// Classical fourth-order Runge–Kutta, fixed step.
fn rk4(f: impl Fn(&[f64; 13]) -> [f64; 13], x: &[f64; 13], h: f64) -> [f64; 13] {
    let step = |x: &[f64; 13], k: &[f64; 13], c: f64| -> [f64; 13] {
        core::array::from_fn(|i| x[i] + c * k[i])
    };
    let k1 = f(x);
    let k2 = f(&step(x, &k1, h / 2.0));
    let k3 = f(&step(x, &k2, h / 2.0));
    let k4 = f(&step(x, &k3, h));
    core::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}

/// The vehicles of tests/data/nesc/cases.toml, SI.
#[derive(Clone, Copy)]
enum Vehicle {
    /// No force but gravitation, no moment.
    Inert {
        mass_slug: f64,
        inertia_slug_ft2: [f64; 3],
    },
    /// The brick with its damping derivatives (per radian of p b/2V, q c/2V, r b/2V).
    DampedBrick,
    /// The cannonball: constant drag coefficient.
    Cannonball,
}

const SLUG: f64 = 14.593_902_937_206_364; // kg
const SLUG_FT2: f64 = SLUG * FEET * FEET; // kg·m²
const BRICK_MASS_SLUG: f64 = 0.155_404_754;
const BRICK_INERTIA_SLUG_FT2: [f64; 3] = [0.001_894_22, 0.006_211_019, 0.007_194_665];
const CANNONBALL_MASS_SLUG: f64 = 1.0;
const CANNONBALL_INERTIA_SLUG_FT2: [f64; 3] = [3.6, 3.6, 3.6];

impl Vehicle {
    fn parameters(self) -> [f64; 7] {
        let (m, i) = match self {
            Vehicle::Inert {
                mass_slug,
                inertia_slug_ft2,
            } => (mass_slug, inertia_slug_ft2),
            Vehicle::DampedBrick => (BRICK_MASS_SLUG, BRICK_INERTIA_SLUG_FT2),
            Vehicle::Cannonball => (CANNONBALL_MASS_SLUG, CANNONBALL_INERTIA_SLUG_FT2),
        };
        [
            m * SLUG,
            i[0] * SLUG_FT2,
            i[1] * SLUG_FT2,
            i[2] * SLUG_FT2,
            0.0,
            0.0,
            0.0,
        ]
    }

    /// Body-axis force and moment from the outputs y. Written as ρ V (…)
    /// rather than q̄ (…)/V, so that they are finite (zero) at rest.
    fn force_moment(self, y: &[f64; 24]) -> [f64; 6] {
        let (density, airspeed) = (y[18], y[15]);
        match self {
            Vehicle::Inert { .. } => [0.0; 6],
            Vehicle::DampedBrick => {
                // brick_aero.dml: S = 0.22222 ft², b = 0.33333 ft, c = 0.66667 ft,
                // Clp = Cmq = Cnr = −1; damping on the Earth-relative rates
                // (docs/conventions.md "Round Earths").
                let (s, b, c) = (0.22222 * FEET * FEET, 0.33333 * FEET, 0.66667 * FEET);
                let k = 0.25 * density * airspeed * s;
                [
                    0.0,
                    0.0,
                    0.0,
                    -k * b * b * y[9],
                    -k * c * c * y[10],
                    -k * b * b * y[11],
                ]
            }
            Vehicle::Cannonball => {
                // cannonball_aero.dml: S = 0.1963495 ft², CD = 0.1.
                let k = -0.5 * density * airspeed * 0.196_349_5 * FEET * FEET * 0.1;
                [k * y[12], k * y[13], k * y[14], 0.0, 0.0, 0.0]
            }
        }
    }
}

#[derive(Clone, Copy)]
enum Wind {
    Still,
    /// NED, ft/s.
    Steady([f64; 3]),
    /// East wind linear in geodetic altitude through (30,000 ft, 70 ft/s)
    /// and (0 ft, −20 ft/s).
    Shear,
}

impl Wind {
    fn at(self, altitude_m: f64) -> [f64; 3] {
        match self {
            Wind::Still => [0.0; 3],
            Wind::Steady(w) => w.map(|c| c * FEET),
            Wind::Shear => {
                let h_ft = altitude_m / FEET;
                [0.0, (-20.0 + 90.0 * h_ft / 30_000.0) * FEET, 0.0]
            }
        }
    }
}

struct Case {
    directory: &'static str,
    model: usize,
    vehicle: Vehicle,
    wind: Wind,
    /// Latitude, longitude (deg), altitude (ft), v_NED (ft/s), Euler ψ θ φ
    /// (deg), inertial body rates (deg/s), as in cases.toml.
    altitude_ft: f64,
    velocity_ned_ft_s: [f64; 3],
    euler_psi_theta_phi_deg: [f64; 3],
    inertial_rate_deg_s: [f64; 3],
}

/// Outputs at a state, with the wind at its altitude (h does not depend on
/// the wind, so a first pass without wind gives it).
fn outputs_with_wind(model: &Model, wind: Wind, x: &[f64; 13]) -> [f64; 24] {
    let mut y = [0.0; 24];
    (model.outputs)(x, &[0.0; 3], &mut y);
    let w = wind.at(y[2]);
    (model.outputs)(x, &w, &mut y);
    y
}

/// Integrates a case by RK4 at 0.01 s and returns every excursion outside the
/// simulators' widened range, and the number of values checked.
fn run_case(case: &Case) -> (Vec<String>, usize) {
    let model = &MODELS[case.model];
    let simulators = read_case(case.directory);
    let [psi, theta, phi] = case.euler_psi_theta_phi_deg.map(f64::to_radians);
    let [p, q, r] = case.inertial_rate_deg_s.map(f64::to_radians);
    let v = case.velocity_ned_ft_s.map(|c| c * FEET);
    let g = [
        0.0,
        0.0,
        case.altitude_ft * FEET,
        v[0],
        v[1],
        v[2],
        phi,
        theta,
        psi,
        p,
        q,
        r,
    ];
    let mut x = [0.0; 13];
    (model.initial)(&g, &mut x);
    let parameters = case.vehicle.parameters();
    let xdot = |x: &[f64; 13]| {
        let u = case
            .vehicle
            .force_moment(&outputs_with_wind(model, case.wind, x));
        let mut d = [0.0; 13];
        (model.xdot)(x, &u, &parameters, &mut d);
        d
    };
    // 0.01 s: RK4's error is O(h⁴) of motions whose derivatives are of order
    // g and of the tumbling rates (≤ 0.6 rad/s); far below the margins.
    let (step, steps_per_second) = (0.01, 100);
    let mut outside = Vec::new();
    let mut checked = 0;
    let mut air = AirEffect::default();
    for second in 0..=30 {
        if second > 0 {
            for _ in 0..steps_per_second {
                let u = case
                    .vehicle
                    .force_moment(&outputs_with_wind(model, case.wind, &x));
                let force = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt() / parameters[0];
                let angular = (0..3)
                    .map(|i| (u[3 + i] / parameters[1 + i]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                air.speed += force * step;
                air.distance += air.speed * step;
                air.rate += angular * step;
                air.angle += air.rate * step;
                x = rk4(xdot, &x, step);
            }
        }
        let y = outputs_with_wind(model, case.wind, &x);
        for (name, value) in nesc_columns(&x, &y) {
            let mut published: Vec<f64> = simulators
                .iter()
                .filter_map(|sim| sim.columns.iter().find(|(n, _)| n == name))
                .map(|(_, values)| values[second])
                .collect();
            if published.is_empty() {
                continue;
            }
            if nesc::ANGLE_COLUMNS.contains(&name) {
                for angle in &mut published {
                    *angle = value + (*angle - value + 180.0).rem_euclid(360.0) - 180.0;
                }
            }
            let widen = nesc::margin(name, &published, &air)
                .unwrap_or_else(|| panic!("no margin stated for {name}"));
            let low = published.iter().cloned().fold(f64::INFINITY, f64::min) - widen;
            let high = published.iter().cloned().fold(f64::NEG_INFINITY, f64::max) + widen;
            if !(low..=high).contains(&value) {
                let excess = (low - value).max(value - high);
                outside.push(format!(
                    "{}: {name} at {second} s is {value}, outside [{low}, {high}] by {excess:e}",
                    case.directory
                ));
            }
            checked += 1;
        }
    }
    (outside, checked)
}

fn assert_inside(case: &Case, columns: usize) {
    let (outside, checked) = run_case(case);
    assert!(
        outside.is_empty(),
        "outside the simulators' range:\n{}",
        outside.join("\n")
    );
    assert_eq!(
        checked,
        31 * columns,
        "{}: every quantity at every second",
        case.directory
    );
}

const AT_REST: [f64; 3] = [0.0; 3];
const LEVEL_NORTH: [f64; 3] = [0.0; 3];
const DROP_ALTITUDE_FT: f64 = 30_000.0;
const TUMBLE_DEG_S: [f64; 3] = [10.0, 20.0, 30.0];

#[test]
fn nesc_case_1_dragless_sphere() {
    // The cannonball's mass and inertia; any would do.
    let vehicle = Vehicle::Inert {
        mass_slug: 1.0,
        inertia_slug_ft2: [3.6; 3],
    };
    let case = Case {
        directory: "Atmos_01_DroppedSphere",
        model: 2,
        vehicle,
        wind: Wind::Still,
        altitude_ft: DROP_ALTITUDE_FT,
        velocity_ned_ft_s: AT_REST,
        euler_psi_theta_phi_deg: LEVEL_NORTH,
        inertial_rate_deg_s: [0.0; 3],
    };
    assert_inside(&case, 24);
}

const BRICK: Vehicle = Vehicle::Inert {
    mass_slug: BRICK_MASS_SLUG,
    inertia_slug_ft2: BRICK_INERTIA_SLUG_FT2,
};

#[test]
fn nesc_case_2_tumbling_brick_without_damping() {
    assert_inside(
        &Case {
            directory: "Atmos_02_TumblingBrickNoDamping",
            model: 2,
            vehicle: BRICK,
            wind: Wind::Still,
            altitude_ft: DROP_ALTITUDE_FT,
            velocity_ned_ft_s: AT_REST,
            euler_psi_theta_phi_deg: LEVEL_NORTH,
            inertial_rate_deg_s: TUMBLE_DEG_S,
        },
        24,
    );
}

#[test]
fn nesc_case_3_tumbling_brick_with_damping() {
    assert_inside(
        &Case {
            directory: "Atmos_03_TumblingBrickDamping",
            model: 2,
            vehicle: Vehicle::DampedBrick,
            wind: Wind::Still,
            altitude_ft: DROP_ALTITUDE_FT,
            velocity_ned_ft_s: AT_REST,
            euler_psi_theta_phi_deg: LEVEL_NORTH,
            inertial_rate_deg_s: TUMBLE_DEG_S,
        },
        24,
    );
}

/// Cases 4 to 8: the cannonball dropped from 30,000 ft.
fn dropped_cannonball(directory: &'static str, model: usize, rates: [f64; 3], wind: Wind) -> Case {
    Case {
        directory,
        model,
        vehicle: Vehicle::Cannonball,
        wind,
        altitude_ft: DROP_ALTITUDE_FT,
        velocity_ned_ft_s: AT_REST,
        euler_psi_theta_phi_deg: LEVEL_NORTH,
        inertial_rate_deg_s: rates,
    }
}

#[test]
fn nesc_case_4_sphere_over_a_non_rotating_round_earth() {
    let case = dropped_cannonball(
        "Atmos_04_DroppedSphereRoundNonRotation",
        0,
        TUMBLE_DEG_S,
        Wind::Still,
    );
    assert_inside(&case, 24);
}

#[test]
fn nesc_case_5_sphere_over_a_rotating_round_earth() {
    let case = dropped_cannonball(
        "Atmos_05_DroppedSphereRoundRotation",
        1,
        TUMBLE_DEG_S,
        Wind::Still,
    );
    assert_inside(&case, 24);
}

#[test]
fn nesc_case_6_sphere_over_the_wgs84_ellipsoid() {
    let case = dropped_cannonball(
        "Atmos_06_DroppedSphereEllipsoidalNoWind",
        2,
        [0.0; 3],
        Wind::Still,
    );
    assert_inside(&case, 24);
}

#[test]
fn nesc_case_7_sphere_in_a_steady_wind() {
    let wind = Wind::Steady([0.0, 20.0, 0.0]);
    let case = dropped_cannonball("Atmos_07_DroppedSphereSteadyWind", 2, [0.0; 3], wind);
    assert_inside(&case, 24);
}

#[test]
fn nesc_case_8_sphere_in_a_wind_shear() {
    let case = dropped_cannonball(
        "Atmos_08_DroppedSphere2DWindShear",
        2,
        [0.0; 3],
        Wind::Shear,
    );
    assert_inside(&case, 24);
}

/// Cases 9 and 10: the cannonball fired from sea level at 1,000 ft/s up and
/// 1,000 ft/s east or north, not rotating with respect to the Earth.
fn launched_cannonball(directory: &'static str, velocity: [f64; 3], psi_deg: f64) -> Case {
    // ω_BE = 0 means ω_BI = C_BE Ω: level, heading ψ at the equator, the
    // Earth's rate (north) is (cos ψ, −sin ψ, 0) ω_E in body axes.
    let earth_rate_deg_s = reference::WGS84.rotation_rate_rad_s.to_degrees();
    let psi = psi_deg.to_radians();
    Case {
        directory,
        model: 2,
        vehicle: Vehicle::Cannonball,
        wind: Wind::Still,
        altitude_ft: 0.0,
        velocity_ned_ft_s: velocity,
        euler_psi_theta_phi_deg: [psi_deg, 0.0, 0.0],
        inertial_rate_deg_s: [
            earth_rate_deg_s * psi.cos(),
            -earth_rate_deg_s * psi.sin(),
            0.0,
        ],
    }
}

#[test]
fn nesc_case_9_eastward_cannonball() {
    let case = launched_cannonball("Atmos_09_EastwardCannonball", [0.0, 1000.0, -1000.0], 90.0);
    assert_inside(&case, 24);
}

#[test]
fn nesc_case_10_northward_cannonball() {
    let case = launched_cannonball("Atmos_10_NorthwardCannonball", [1000.0, 0.0, -1000.0], 0.0);
    assert_inside(&case, 24);
}
