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
//!    integrated here by classical RK4 at 0.01 s on the generated ẋ, from the
//!    start, vehicle and wind of the case's scenario file (written from
//!    tests/data/nesc/cases.toml), the vehicle's drag or damping
//!    (`flightgen::simulate::Aerodynamics`) computed from the generated
//!    output kernel,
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
use flightgen::generated::{earth_rotating_sphere_sensed, earth_sphere_sensed, earth_wgs84_sensed};
use flightgen::nesc::{self, AirEffect};
use flightgen::simulate::{
    Aerodynamics, Earth, EarthSample, InitialState, Scenario, Vehicle, Wind,
};
use flightgen_tests::compare::{assert_close, matrix_label, scale_columns};
use flightgen_tests::earth_reference::{self as reference, Planet};
use flightgen_tests::finite_difference;
use flightgen_tests::nesc_scenarios::{reference_directory, scenario_path};
use flightgen_tests::sample::Sampler;

const CASES: usize = 1000;
const TOLERANCE: f64 = 1e-12;
const DIFFERENCE_TOLERANCE: f64 = 1e-6;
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
    state_steps, STATE_SCALES,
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

/// `earth_*_sensed` against the reference's `sensed` (angles modulo 2π).
#[test]
fn sensed_quantities_match_reference() {
    let kernels: [Sensed; 3] = [
        earth_sphere_sensed,
        earth_rotating_sphere_sensed,
        earth_wgs84_sensed,
    ];
    for (index, (model, sensed)) in MODELS.iter().zip(kernels).enumerate() {
        let mut s = sampler(0xea47_0300 + index as u64);
        for _ in 0..CASES {
            let x = random_state(&mut s, &model.planet);
            let wind = [
                s.range(-40.0, 40.0),
                s.range(-40.0, 40.0),
                s.range(-10.0, 10.0),
            ];
            let mut actual = [0.0; earth_wgs84_sensed::S_NNZ];
            sensed(&x, &wind, &mut actual);
            let expected = reference::sensed(&model.planet, &x, &wind);
            let course = earth_wgs84_sensed::S_ROW_LABELS
                .iter()
                .position(|&l| l == "course");
            if let Some(i) = course {
                actual[i] = expected[i] + (actual[i] - expected[i] + PI).rem_euclid(2.0 * PI) - PI;
            }
            assert_close(
                &format!("earth_{}_sensed at {x:?}", model.name),
                &actual,
                &expected,
                TOLERANCE,
                label(&earth_wgs84_sensed::S_ROW_LABELS),
            );
        }
    }
}

type Sensed = fn(&[f64; 13], &[f64; 3], &mut [f64; earth_wgs84_sensed::S_NNZ]);

/// What `earth_*_output_jacobians` differentiates, stacked: the 24 outputs,
/// the 8 sensed values and the 3 components of a₀.
const STACKED: usize = 24 + earth_wgs84_sensed::S_NNZ + 3;

/// An output-Jacobians kernel's ∂/∂x and ∂/∂w of the stacked values, dense
/// column-major.
type OutputJacobians = fn(&[f64; 13], &[f64; 3]) -> (Vec<f64>, Vec<f64>);

macro_rules! output_jacobians {
    ($kernel:ident) => {{
        fn dense(x: &[f64; 13], w: &[f64; 3]) -> (Vec<f64>, Vec<f64>) {
            use flightgen::generated::$kernel as k;
            let (mut yx, mut yw) = ([0.0; k::DY_DX_NNZ], [0.0; k::DY_DW_NNZ]);
            let (mut sx, mut sw) = ([0.0; k::DS_DX_NNZ], [0.0; k::DS_DW_NNZ]);
            let (mut ax, mut aw) = ([0.0; k::DA_DX_NNZ], [0.0; k::DA_DW_NNZ]);
            k::$kernel(x, w, &mut yx, &mut yw, &mut sx, &mut sw, &mut ax, &mut aw);
            let stack = |columns: usize, parts: [(&[usize], &[usize], &[f64], usize); 3]| {
                let mut dense = vec![0.0; STACKED * columns];
                let mut first = 0;
                for (colind, row, values, rows) in parts {
                    for column in 0..columns {
                        for n in colind[column]..colind[column + 1] {
                            dense[column * STACKED + first + row[n]] = values[n];
                        }
                    }
                    first += rows;
                }
                dense
            };
            (
                stack(
                    13,
                    [
                        (&k::DY_DX_COLIND, &k::DY_DX_ROW, &yx, k::DY_DX_NROW),
                        (&k::DS_DX_COLIND, &k::DS_DX_ROW, &sx, k::DS_DX_NROW),
                        (&k::DA_DX_COLIND, &k::DA_DX_ROW, &ax, k::DA_DX_NROW),
                    ],
                ),
                stack(
                    3,
                    [
                        (&k::DY_DW_COLIND, &k::DY_DW_ROW, &yw, k::DY_DW_NROW),
                        (&k::DS_DW_COLIND, &k::DS_DW_ROW, &sw, k::DS_DW_NROW),
                        (&k::DA_DW_COLIND, &k::DA_DW_ROW, &aw, k::DA_DW_NROW),
                    ],
                ),
            )
        }
        dense as OutputJacobians
    }};
}

/// The reference's stacked values; each angle's difference taken modulo 2π
/// by [`unwrapped`].
fn stacked(planet: &Planet, x: &[f64; 13], w: &[f64; 3]) -> [f64; STACKED] {
    let (y, s, a) = (
        reference::outputs(planet, x, w),
        reference::sensed(planet, x, w),
        reference::air_acceleration(planet, x, w),
    );
    core::array::from_fn(|i| match i {
        0..=23 => y[i],
        _ if i < 24 + s.len() => s[i - 24],
        _ => a[i - 24 - s.len()],
    })
}

/// Whether row `i` of the stacked values is an angle (rad), which may wrap.
fn is_angle(i: usize) -> bool {
    let units = earth_wgs84_outputs::Y_ROW_UNITS
        .iter()
        .chain(&earth_wgs84_sensed::S_ROW_UNITS);
    units.clone().nth(i) == Some(&"rad")
}

/// A central difference of angle rows brought back from a wrap of 2π.
fn unwrapped(differences: Vec<f64>, widths: &[f64]) -> Vec<f64> {
    (differences.iter().enumerate())
        .map(|(n, &d)| {
            let (row, width) = (n % STACKED, widths[n / STACKED]);
            if is_angle(row) {
                ((d * width + PI).rem_euclid(2.0 * PI) - PI) / width
            } else {
                d
            }
        })
        .collect()
}

/// The widths of central differences of steps `steps` at `at`, as rounded.
fn widths<const N: usize>(at: &[f64; N], steps: &[f64; N]) -> Vec<f64> {
    (0..N)
        .map(|j| (at[j] + steps[j]) - (at[j] - steps[j]))
        .collect()
}

/// `earth_*_output_jacobians` against central differences of the
/// reference's outputs, sensed values and free air acceleration, with
/// respect to the state and the wind (typical wind 10 m/s), each entry
/// times its column's typical size and over its row's value.
#[test]
fn output_jacobians_match_central_differences_of_the_reference() {
    const WIND_SCALES: [f64; 3] = [10.0; 3];
    let kernels = [
        output_jacobians!(earth_sphere_output_jacobians),
        output_jacobians!(earth_rotating_sphere_output_jacobians),
        output_jacobians!(earth_wgs84_output_jacobians),
    ];
    let names: Vec<String> = (earth_wgs84_outputs::Y_ROW_LABELS.iter())
        .chain(&earth_wgs84_sensed::S_ROW_LABELS)
        .map(|l| l.to_string())
        .chain(["a_u", "a_v", "a_w"].map(String::from))
        .collect();
    let rows: Vec<&str> = names.iter().map(String::as_str).collect();
    for (index, (model, kernel)) in MODELS.iter().zip(kernels).enumerate() {
        let mut s = sampler(0xea47_0500 + index as u64);
        for _ in 0..CASES / 10 {
            let x = random_state(&mut s, &model.planet);
            let w = [
                s.range(-40.0, 40.0),
                s.range(-40.0, 40.0),
                s.range(-10.0, 10.0),
            ];
            let (by_x, by_w) = kernel(&x, &w);
            let of_x = |x: &[f64; 13]| stacked(&model.planet, x, &w);
            let of_w = |w: &[f64; 3]| stacked(&model.planet, &x, w);
            let steps = state_steps(&x);
            let diff_x = unwrapped(
                finite_difference::jacobian_with_steps(of_x, &x, &steps),
                &widths(&x, &steps),
            );
            let wind_steps =
                core::array::from_fn(|j| finite_difference::step(w[j], WIND_SCALES[j]));
            let diff_w = unwrapped(
                finite_difference::jacobian_with_steps(of_w, &w, &wind_steps),
                &widths(&w, &wind_steps),
            );
            let what = format!(
                "earth_{}_output_jacobians at x = {x:?}, w = {w:?}",
                model.name
            );
            // Each row relative to its value's size: the rounding of a
            // 5·10⁴ Pa dynamic pressure is 10⁻¹¹ Pa, whose differences are
            // 10⁻⁶ Pa per unit, far above an absolute 10⁻⁶ for a zero entry.
            let sizes = stacked(&model.planet, &x, &w).map(|v| v.abs().max(1.0));
            let relative = |m: Vec<f64>| -> Vec<f64> {
                m.iter()
                    .enumerate()
                    .map(|(n, v)| v / sizes[n % STACKED])
                    .collect()
            };
            for (by, exact, differences, scales, columns) in [
                (
                    "state",
                    by_x,
                    diff_x,
                    &STATE_SCALES[..],
                    &earth_wgs84_outputs::X_ROW_LABELS[..],
                ),
                (
                    "wind",
                    by_w,
                    diff_w,
                    &WIND_SCALES[..],
                    &earth_wgs84_outputs::W_ROW_LABELS[..],
                ),
            ] {
                assert_close(
                    &format!("{what}: by the {by}"),
                    &relative(scale_columns(&exact, scales)),
                    &relative(scale_columns(&differences, scales)),
                    DIFFERENCE_TOLERANCE,
                    matrix_label(&rows, columns),
                );
            }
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

/// A case's start, vehicle and wind, read from its scenario file
/// (`core/scenarios/nesc/atmos-NN.toml`, written from tests/data/nesc/cases.toml).
struct Case {
    directory: String,
    model: usize,
    parameters: [f64; 7],
    aerodynamics: Aerodynamics,
    wind: Wind,
    /// The `earth_*_state_from_geodetic` input.
    start: [f64; 12],
}

fn case(n: u32) -> Case {
    let path = flightgen_tests::repo_root().join(scenario_path(n));
    let scenario = Scenario::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let Vehicle::Body(body) = &scenario.vehicle else {
        panic!("{}: a round-Earth body", path.display())
    };
    let InitialState::Geodetic(start) = scenario.initial else {
        panic!("{}: a geodetic start", path.display())
    };
    let model = match scenario.environment.earth {
        Earth::Sphere => 0,
        Earth::RotatingSphere => 1,
        Earth::Wgs84 => 2,
        Earth::Flat => panic!("{}: a round Earth", path.display()),
    };
    Case {
        directory: reference_directory(&n.to_string()),
        model,
        parameters: body.mass_properties,
        aerodynamics: body.aerodynamics.clone(),
        wind: scenario.environment.wind,
        start,
    }
}

/// Outputs at a state, with the wind at its altitude (h does not depend on
/// the wind, so a first pass without wind gives it).
fn outputs_with_wind(model: &Model, wind: &Wind, x: &[f64; 13]) -> [f64; 24] {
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
    let simulators = read_case(&case.directory);
    let mut x = [0.0; 13];
    (model.initial)(&case.start, &mut x);
    let parameters = case.parameters;
    let force_moment = |x: &[f64; 13]| {
        case.aerodynamics
            .force_moment(&outputs_with_wind(model, &case.wind, x))
    };
    let xdot = |x: &[f64; 13]| {
        let mut d = [0.0; 13];
        (model.xdot)(x, &force_moment(x), &parameters, &mut d);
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
                let u = force_moment(&x);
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
        let y = outputs_with_wind(model, &case.wind, &x);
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

#[test]
fn nesc_case_1_dragless_sphere() {
    assert_inside(&case(1), 24);
}

#[test]
fn nesc_case_2_tumbling_brick_without_damping() {
    assert_inside(&case(2), 24);
}

#[test]
fn nesc_case_3_tumbling_brick_with_damping() {
    assert_inside(&case(3), 24);
}

#[test]
fn nesc_case_4_sphere_over_a_non_rotating_round_earth() {
    assert_inside(&case(4), 24);
}

#[test]
fn nesc_case_5_sphere_over_a_rotating_round_earth() {
    assert_inside(&case(5), 24);
}

#[test]
fn nesc_case_6_sphere_over_the_wgs84_ellipsoid() {
    assert_inside(&case(6), 24);
}

#[test]
fn nesc_case_7_sphere_in_a_steady_wind() {
    assert_inside(&case(7), 24);
}

#[test]
fn nesc_case_8_sphere_in_a_wind_shear() {
    assert_inside(&case(8), 24);
}

#[test]
fn nesc_case_9_eastward_cannonball() {
    assert_inside(&case(9), 24);
}

#[test]
fn nesc_case_10_northward_cannonball() {
    assert_inside(&case(10), 24);
}
