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
//!    tests/data/nesc/: check case 1 (a dragless sphere dropped from 30,000 ft
//!    over the rotating WGS-84 Earth) integrated here by classical RK4 on the
//!    generated ẋ must lie, at every whole second, inside the range the
//!    published simulators span, widened by the margins of `CASE_1_MARGINS`.

use flightgen::generated::{
    earth_rotating_sphere_fused, earth_rotating_sphere_outputs, earth_rotating_sphere_xdot,
    earth_sphere_fused, earth_sphere_outputs, earth_sphere_state_from_geodetic, earth_sphere_xdot,
    earth_wgs84_fused, earth_wgs84_outputs, earth_wgs84_state_from_geodetic, earth_wgs84_xdot,
};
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

/// A state anywhere on the globe up to 30 km (every atmosphere layer), any
/// velocity up to 300 m/s, any attitude with |θ| < 89° (the reference's asin
/// Euler angles lose digits beyond), a quaternion of norm within 1e-3 of 1
/// (so the norm-keeping term is exercised), rates up to 2 rad/s.
fn random_state<F: FnMut() -> f64>(s: &mut Sampler<F>, planet: &Planet) -> [f64; 13] {
    let r = reference::ecef_from_geodetic(
        planet,
        s.range(-1.56, 1.56),
        s.range(-3.14, 3.14),
        s.range(-500.0, 30_000.0),
    );
    loop {
        let mut q = [
            s.range(-1.0, 1.0),
            s.range(-1.0, 1.0),
            s.range(-1.0, 1.0),
            s.range(-1.0, 1.0),
        ];
        let n = q.iter().map(|c| c * c).sum::<f64>().sqrt();
        let scale = s.range(0.999, 1.001) / n;
        q.iter_mut().for_each(|c| *c *= scale);
        let x = [
            r[0],
            r[1],
            r[2],
            s.range(-300.0, 300.0),
            s.range(-300.0, 300.0),
            s.range(-300.0, 300.0),
            q[0],
            q[1],
            q[2],
            q[3],
            s.range(-2.0, 2.0),
            s.range(-2.0, 2.0),
            s.range(-2.0, 2.0),
        ];
        if reference::outputs(planet, &x, &[0.0; 3])[7].abs() < 89f64.to_radians() {
            return x;
        }
    }
}

/// (m, Ix, Iy, Iz, Ixy, Iyz, Ixz) of a physically possible body.
fn random_parameters<F: FnMut() -> f64>(s: &mut Sampler<F>) -> [f64; 7] {
    let [m, _, ix, iy, iz, ixy, iyz, ixz] = s.full_tensor_params();
    [m, ix, iy, iz, ixy, iyz, ixz]
}

fn random_input<F: FnMut() -> f64>(s: &mut Sampler<F>, p: &[f64; 7]) -> [f64; 6] {
    s.input(p[0], 9.8, p[1].max(p[2]).max(p[3]))
}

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
                s.range(-1.57, 1.57),
                s.range(-3.14, 3.14),
                s.range(-500.0, 1e6),
                s.range(-300.0, 300.0),
                s.range(-300.0, 300.0),
                s.range(-300.0, 300.0),
                s.range(-3.14, 3.14),
                s.range(-1.57, 1.57),
                s.range(-3.14, 3.14),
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

/// Typical sizes of the state variables (module documentation, item 2).
const STATE_SCALES: [f64; 13] = [
    1e6, 1e6, 1e6, 100.0, 100.0, 100.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0,
];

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
            let input_scales = {
                let force = p[0] * 10.0;
                let moment = p[1].max(p[2]).max(p[3]);
                [force, force, force, moment, moment, moment]
            };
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

// --- the NESC check: case 1 ---------------------------------------------------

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

/// The NESC columns computed from a state and its outputs, in the files' units.
fn nesc_columns(x: &[f64; 13], y: &[f64; 24]) -> Vec<(&'static str, f64)> {
    let deg = f64::to_degrees;
    vec![
        ("gePosition_ft_X", x[0] / FEET),
        ("gePosition_ft_Y", x[1] / FEET),
        ("gePosition_ft_Z", x[2] / FEET),
        ("feVelocity_ft_s_X", y[3] / FEET),
        ("feVelocity_ft_s_Y", y[4] / FEET),
        ("feVelocity_ft_s_Z", y[5] / FEET),
        ("altitudeMsl_ft", y[2] / FEET),
        ("longitude_deg", deg(y[1])),
        ("latitude_deg", deg(y[0])),
        ("localGravity_ft_s2", y[22] / FEET),
        ("eulerAngle_deg_Yaw", deg(y[8])),
        ("eulerAngle_deg_Pitch", deg(y[7])),
        ("eulerAngle_deg_Roll", deg(y[6])),
        ("bodyAngularRateWrtEi_deg_s_Roll", deg(x[10])),
        ("bodyAngularRateWrtEi_deg_s_Pitch", deg(x[11])),
        ("bodyAngularRateWrtEi_deg_s_Yaw", deg(x[12])),
        ("altitudeRateWrtMsl_ft_min", -y[5] / FEET * 60.0),
    ]
}

/// Margins by which the simulators' range is widened, per quantity, in the
/// files' units. They cover what the simulators themselves differ in below
/// their spread (the rotation rate 7.292115e-5 against 7.2921130e-5 rad/s,
/// GM, J2 to 1e-9 relative), and the files' own rounding; each is
/// far below what a wrong term would move the quantity in 30 s (the drop is
/// 14,401 ft and 960 ft/s; the Coriolis drift 2.1 ft/s east; the Earth turns
/// the local frame by 0.125°).
const CASE_1_MARGINS: &[(&str, f64)] = &[
    ("gePosition_ft_", 0.01),
    ("feVelocity_ft_s_", 1e-4),
    ("altitudeMsl_ft", 0.01),
    ("longitude_deg", 1e-9),
    ("latitude_deg", 1e-9),
    ("localGravity_ft_s2", 1e-7),
    ("eulerAngle_deg_", 1e-6),
    ("bodyAngularRateWrtEi_deg_s_", 1e-9),
    ("altitudeRateWrtMsl_ft_min", 0.01),
];

fn margin(name: &str) -> f64 {
    CASE_1_MARGINS
        .iter()
        .find(|(prefix, _)| name.starts_with(prefix))
        .map(|(_, m)| *m)
        .unwrap_or_else(|| panic!("no margin stated for {name}"))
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

#[test]
fn nesc_case_1_dragless_sphere_stays_inside_the_simulators_range() {
    let simulators = read_case("Atmos_01_DroppedSphere");
    assert_eq!(simulators.len(), 6, "case 1 has six simulators");
    // tests/data/nesc/cases.toml, case 1: 30,000 ft over (0°, 0°), at rest
    // with respect to the Earth, level, no inertial rotation; no force but
    // gravitation (the cannonball's mass and inertia; any would do).
    let g = [
        0.0,
        0.0,
        30_000.0 * FEET,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
    ];
    let p = [
        14.593_902_937,
        4.880_944_7,
        4.880_944_7,
        4.880_944_7,
        0.0,
        0.0,
        0.0,
    ];
    let mut x = [0.0; 13];
    earth_wgs84_state_from_geodetic(&g, &mut x);
    let xdot = |x: &[f64; 13]| {
        let mut d = [0.0; 13];
        earth_wgs84_xdot(x, &[0.0; 6], &p, &mut d);
        d
    };
    // 0.01 s: RK4's error is O(h⁴) of a motion whose every derivative is of
    // order g; at this step it is below 1e-9 ft over the 30 s.
    let step = 0.01;
    let mut checked = 0;
    let mut worst: Vec<(String, f64)> = Vec::new();
    for second in 0..=30 {
        if second > 0 {
            for _ in 0..100 {
                x = rk4(xdot, &x, step);
            }
        }
        let mut y = [0.0; 24];
        earth_wgs84_outputs(&x, &[0.0; 3], &mut y);
        for (name, value) in nesc_columns(&x, &y) {
            let published: Vec<f64> = simulators
                .iter()
                .filter_map(|sim| sim.columns.iter().find(|(n, _)| n == name))
                .map(|(_, values)| values[second])
                .collect();
            if published.is_empty() {
                continue;
            }
            let low = published.iter().cloned().fold(f64::INFINITY, f64::min) - margin(name);
            let high = published.iter().cloned().fold(f64::NEG_INFINITY, f64::max) + margin(name);
            let excursion = (low - value).max(value - high).max(0.0);
            worst.push((
                format!("{name} at {second} s: {value} not in [{low}, {high}]"),
                excursion,
            ));
            checked += 1;
        }
    }
    let outside: Vec<&String> = worst
        .iter()
        .filter(|(_, e)| *e > 0.0)
        .map(|(m, _)| m)
        .collect();
    assert!(
        outside.is_empty(),
        "outside the simulators' range:\n{}",
        outside
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
    assert_eq!(checked, 31 * 17, "every quantity at every second");
}
