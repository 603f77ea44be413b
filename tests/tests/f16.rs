//! The generated Stevens & Lewis F-16 kernels against the hand-written
//! reference of subroutine F (`flightgen_tests::f16_reference`, book units and
//! state), central finite differences of that reference, and the book's own
//! check values: Table 3.5-2 (one evaluation of F) and Table 3.6-2 (16 level
//! trims). Book: Stevens, Lewis & Johnson, *Aircraft Control and Simulation*,
//! 3rd ed. (2015), Appendix A and pp. 185, 193.

use flightgen::aircraft::{shipped, F16Aircraft};
use flightgen::generated::{f16_dxdot_du, f16_dxdot_dx, f16_fused, f16_xdot};
use flightgen::layout::{f16_control_index, f16_param_index, F16_POWER};
use flightgen::trim::steady::{trim_steady, SteadyRequest};
use flightgen::vehicle::F16Vehicle;
use flightgen_tests::compare::{assert_close, scale_columns, vector_label};
use flightgen_tests::dense_from_ccs as dense;
use flightgen_tests::f16_reference::{
    self as reference, body_state, near_a_kink, random_point, reference_xdot,
    units::METRES_PER_FOOT as FT, Tables,
};
use flightgen_tests::finite_difference;
use nalgebra::SMatrix;

const STATE_NAMES: [&str; 13] = [
    "u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "x_n", "y_e", "z_d", "power",
];
/// The book's state, for its check values.
const BOOK_STATE_NAMES: [&str; 13] = [
    "VT", "alpha", "beta", "phi", "theta", "psi", "P", "Q", "R", "N", "E", "h", "POW",
];

/// ẋ tolerance: kernel and reference are two evaluation orders (and two
/// unit systems) of the same formulas; 1e-12 under |a − b| ≤ tol·max(1, |b|).
const STATE_DERIVATIVE_TOLERANCE: f64 = 1e-12;
/// Jacobian against central differences of the reference (step ε^(1/3) of
/// each variable's typical magnitude); truncation and rounding leave ~1e-9.
const FINITE_DIFFERENCE_TOLERANCE: f64 = 1e-6;

/// The book's ẋ (V̇T, α̇, β̇, …) from the kernel's body-axis ẋ, by the book's
/// own formulas for V̇T, α̇ and β̇.
fn book_derivative(x: &[f64; 13], xdot: &[f64; 13]) -> [f64; 13] {
    let [u, v, w] = [x[0], x[1], x[2]];
    let [ud, vd, wd] = [xdot[0], xdot[1], xdot[2]];
    let speed = (u * u + v * v + w * w).sqrt();
    let uw = u * u + w * w;
    let speed_dot = (u * ud + v * vd + w * wd) / speed;
    let beta_cos = uw.sqrt() / speed;
    [
        speed_dot / FT,
        (u * wd - w * ud) / uw,
        (speed * vd - v * speed_dot) * beta_cos / uw,
        xdot[6],
        xdot[7],
        xdot[8],
        xdot[3],
        xdot[4],
        xdot[5],
        xdot[9] / FT,
        xdot[10] / FT,
        -xdot[11] / FT,
        xdot[12],
    ]
}

fn generated_xdot(x: &[f64; 13], u: &[f64; 4], xcg: f64) -> [f64; 13] {
    let mut xdot = [f64::NAN; 13];
    f16_xdot(x, u, &reference::kernel_parameters(xcg), &mut xdot);
    xdot
}

#[test]
fn air_data_equals_the_reference_adc_and_engine() {
    use flightgen::generated::f16_air_data::{f16_air_data, Y_NNZ, Y_ROW_LABELS};
    let tables = Tables::load();
    let mut rng = fastrand::Rng::with_seed(0xADC);
    for case in 0..2000 {
        let (x, u, xcg) = random_point(&mut rng);
        let mut y = [f64::NAN; Y_NNZ];
        f16_air_data(&x, &u, &reference::kernel_parameters(xcg), &mut y);
        let b = reference::book_state(&x);
        let (mach, qbar_psf) = reference::adc(b[0], b[11]);
        let thrust_lbf = reference::thrust(&tables, b[12], b[11], mach);
        let psf = reference::units::NEWTONS_PER_POUND_FORCE / (FT * FT);
        let expected = [
            b[0] * FT,
            b[1],
            b[2],
            b[11] * FT,
            mach,
            qbar_psf * psf,
            thrust_lbf * reference::units::NEWTONS_PER_POUND_FORCE,
            reference::tgear(u[0]),
        ];
        assert_close(
            &format!("case {case} air data at x = {x:?}"),
            &y,
            &expected,
            STATE_DERIVATIVE_TOLERANCE,
            vector_label(&Y_ROW_LABELS),
        );
    }
}

#[test]
fn state_derivative_equals_the_reference_across_and_beyond_the_tables() {
    let tables = Tables::load();
    let mut rng = fastrand::Rng::with_seed(0xF16);
    for case in 0..4000 {
        let (x, u, xcg) = random_point(&mut rng);
        assert_close(
            &format!("case {case} ẋ at x = {x:?}, u = {u:?}, xcg = {xcg}"),
            &generated_xdot(&x, &u, xcg),
            &reference_xdot(&tables, &x, &u, xcg),
            STATE_DERIVATIVE_TOLERANCE,
            vector_label(&STATE_NAMES),
        );
    }
}

#[test]
fn jacobians_equal_finite_differences_of_the_reference_and_the_fused_kernel_agrees() {
    use flightgen::generated::f16_dxdot_du as du;
    use flightgen::generated::f16_dxdot_dx as dx;
    let tables = Tables::load();
    let mut rng = fastrand::Rng::with_seed(0xF16D);
    // Typical magnitudes: 100 m/s, 1 rad/s, 1 rad, 1000 m, 50 %; per-unit controls.
    let state_scale = [
        100.0, 100.0, 100.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1000.0, 1000.0, 1000.0, 50.0,
    ];
    let control_scale = [1.0; 4];
    let mut checked = 0;
    while checked < 500 {
        let (x, u, xcg) = random_point(&mut rng);
        if near_a_kink(&x, &u) {
            continue;
        }
        checked += 1;
        let p = reference::kernel_parameters(xcg);
        let mut a_nz = [0.0; dx::DXDOT_DX_NNZ];
        let mut b_nz = [0.0; du::DXDOT_DU_NNZ];
        f16_dxdot_dx(&x, &u, &p, &mut a_nz);
        f16_dxdot_du(&x, &u, &p, &mut b_nz);
        let a: SMatrix<f64, 13, 13> = dense(&dx::DXDOT_DX_COLIND, &dx::DXDOT_DX_ROW, &a_nz);
        let b: SMatrix<f64, 13, 4> = dense(&du::DXDOT_DU_COLIND, &du::DXDOT_DU_ROW, &b_nz);
        let fd_a =
            finite_difference::jacobian(|x| reference_xdot(&tables, x, &u, xcg), &x, &state_scale);
        let fd_b = finite_difference::jacobian(
            |u| reference_xdot(&tables, &x, u, xcg),
            &u,
            &control_scale,
        );
        let label = |i: usize| format!("[{}, col {}]", STATE_NAMES[i % 13], i / 13);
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

        // One fused pass gives exactly what the three separate kernels give.
        let (mut xdot, mut fused_a, mut fused_b) =
            ([0.0; 13], [0.0; dx::DXDOT_DX_NNZ], [0.0; du::DXDOT_DU_NNZ]);
        f16_fused(&x, &u, &p, &mut xdot, &mut fused_a, &mut fused_b);
        assert_eq!(xdot, generated_xdot(&x, &u, xcg));
        assert_eq!(fused_a, a_nz);
        assert_eq!(fused_b, b_nz);
    }
}

// --- Table 3.5-2 ------------------------------------------------------------

/// Table 3.5-2 (3rd ed., p. 185): xcg = 0.4, the book's state and controls
/// (throttle, el, ail, rdr in degrees), and the book's ẋ.
const CHECK_XCG: f64 = 0.4;
const CHECK_STATE: [f64; 13] = [
    500.0, 0.5, -0.2, -1.0, 1.0, -1.0, 0.7, -0.8, 0.9, 1000.0, 900.0, 10000.0, 90.0,
];
const CHECK_CONTROLS: [f64; 4] = [0.9, 20.0, -15.0, -20.0];
const CHECK_XDOT: [f64; 13] = [
    -75.23724, -0.8813491, -0.4759990, 2.505734, 0.3250820, 2.145926, 12.62679, 0.9649671,
    0.5809759, 342.4439, -266.7707, 248.1241, -58.68999,
];
/// Relative. The book computed its table with inertia constants rounded to
/// four digits (c1…c9); with the exact inertia this model uses, Ṗ differs by
/// 2.0e-4 (the data's own analysis, and what we get), Ṙ by 1.0e-4, Q̇ by
/// 6.5e-5, every other derivative by less than 3e-7.
const CHECK_TOLERANCE: f64 = 3e-4;

fn relative_errors(actual: &[f64; 13]) -> [f64; 13] {
    std::array::from_fn(|i| ((actual[i] - CHECK_XDOT[i]) / CHECK_XDOT[i]).abs())
}

fn assert_table_3_5_2(what: &str, actual: &[f64; 13]) -> f64 {
    let errors = relative_errors(actual);
    for (i, error) in errors.iter().enumerate() {
        assert!(
            *error <= CHECK_TOLERANCE,
            "{what}: {} is {}, the book gives {} (relative error {error:e} > {CHECK_TOLERANCE:e})",
            BOOK_STATE_NAMES[i],
            actual[i],
            CHECK_XDOT[i]
        );
    }
    errors.iter().copied().fold(0.0, f64::max)
}

#[test]
fn table_3_5_2_all_thirteen_derivatives() {
    let x = body_state(&CHECK_STATE);
    let u = [
        CHECK_CONTROLS[0],
        CHECK_CONTROLS[1].to_radians(),
        CHECK_CONTROLS[2].to_radians(),
        CHECK_CONTROLS[3].to_radians(),
    ];
    let generated = book_derivative(&x, &generated_xdot(&x, &u, CHECK_XCG));
    let worst = assert_table_3_5_2("generated f16_xdot", &generated);
    let tables = Tables::load();
    let direct = reference::subroutine_f(&tables, &CHECK_STATE, &CHECK_CONTROLS, CHECK_XCG).xdot;
    assert_table_3_5_2("reference subroutine F", &direct);
    // The figure the docs state: the exact-inertia model's distance from the book.
    assert!(
        (1.9e-4..=2.1e-4).contains(&worst),
        "worst relative error {worst:e}: docs/conventions.md states 2.0e-4 (in Ṗ)"
    );
    assert_eq!(relative_errors(&generated)[6], worst, "the worst is Ṗ");
}

// --- Table 3.6-2 ------------------------------------------------------------

/// Table 3.6-2 (3rd ed., p. 193): steady wings-level flight at sea level,
/// xcg = 0.35: VT (ft/s), then throttle, α (deg) and elevator (deg) as
/// printed. Each must match to half a unit of its last printed digit.
const TRIMS: [(f64, &str, &str, &str); 16] = [
    (130.0, "0.816", "45.6", "20.1"),
    (140.0, "0.736", "40.3", "-1.36"),
    (150.0, "0.619", "34.6", "0.173"),
    (170.0, "0.464", "27.2", "0.621"),
    (200.0, "0.287", "19.7", "0.723"),
    (260.0, "0.148", "11.6", "-0.09"),
    (300.0, "0.122", "8.49", "-0.591"),
    (350.0, "0.107", "5.87", "-0.539"),
    (400.0, "0.108", "4.16", "-0.591"),
    (440.0, "0.113", "3.19", "-0.671"),
    (500.0, "0.137", "2.14", "-0.756"),
    (540.0, "0.16", "1.63", "-0.798"),
    (600.0, "0.2", "1.04", "-0.846"),
    (640.0, "0.23", "0.742", "-0.871"),
    (700.0, "0.282", "0.382", "-0.9"),
    (800.0, "0.378", "-0.045", "-0.943"),
];
const TRIM_XCG: f64 = 0.35;
/// Residual of the Newton solve, in the kernel's units (m/s², rad/s², %/s).
const TRIM_RESIDUAL: f64 = 1e-10;

/// Half a unit in the last printed digit of `printed`.
fn half_last_digit(printed: &str) -> f64 {
    let decimals = printed.split('.').nth(1).map_or(0, str::len);
    0.5 * 10f64.powi(-(decimals as i32))
}

/// The shipped F-16 file as the library's vehicle, at xcg = 0.35 (the file's
/// default, checked here), with α_max widened from the tables' 45° to 50°:
/// the book's 130 ft/s trim lies at α = 45.6°, where its tables extrapolate
/// linearly from their last cell, as the kernels do.
fn book_trim_vehicle() -> F16Vehicle {
    let mut vehicle = F16Vehicle::new(
        F16Aircraft::from_toml_str(shipped::F16, "f16.toml").expect("the shipped F-16 file loads"),
    );
    assert_eq!(vehicle.param_array()[f16_param_index::XCG], TRIM_XCG);
    vehicle.file.limits.alpha_max = 50f64.to_radians();
    vehicle
}

#[test]
fn table_3_6_2_all_sixteen_level_trims() {
    let vehicle = book_trim_vehicle();
    for &(speed_fts, throttle, alpha, elevator) in TRIMS.iter().rev() {
        let request = SteadyRequest::straight(speed_fts * FT, 0.0, 0.0);
        let point = trim_steady(&vehicle, &request)
            .unwrap_or_else(|error| panic!("{speed_fts} ft/s: no trim: {error}"));
        assert!(
            point.residual <= TRIM_RESIDUAL,
            "{speed_fts} ft/s: residual {:e}",
            point.residual
        );
        let residual = point.residual;
        let u = point.controls;
        let got = [
            u[f16_control_index::THROTTLE],
            point.alpha.to_degrees(),
            u[f16_control_index::ELEVATOR].to_degrees(),
        ];
        for (name, value, printed) in [
            ("throttle", got[0], throttle),
            ("alpha (deg)", got[1], alpha),
            ("elevator (deg)", got[2], elevator),
        ] {
            let book: f64 = printed.parse().unwrap();
            assert!(
                (value - book).abs() <= half_last_digit(printed),
                "{speed_fts} ft/s: {name} is {value}, the book prints {printed} (residual {residual:e})"
            );
        }
        // POẆ = rate·(command − power) with a rate of at least 0.1 1/s, so a
        // residual of 1e-10 %/s leaves the power within 1e-9 % of the command.
        let commanded = reference::tgear(got[0]);
        let power = point.state[F16_POWER];
        assert!(
            (power - commanded).abs() <= 1e-9,
            "{speed_fts} ft/s: power {power} is not the commanded {commanded}"
        );
        // Wings level and symmetric: no sideslip, bank, rates or lateral controls.
        for (name, value) in [
            ("beta", point.beta),
            ("phi", point.phi()),
            ("aileron", u[f16_control_index::AILERON]),
            ("rudder", u[f16_control_index::RUDDER]),
        ] {
            assert!(value.abs() <= 1e-9, "{speed_fts} ft/s: {name} = {value:e}");
        }
        println!(
            "{speed_fts:>5} ft/s: throttle {:.5}, alpha {:.4} deg, elevator {:.4} deg",
            got[0], got[1], got[2]
        );
    }
}

/// At β = 0 the rolling and yawing moments have the slopes of the tables'
/// first |β| segment (odd extension); sign(β)·T(|β|) under AD would give 0.
/// The reference's central difference across β = 0 sees the true slope,
/// since the tables are linear on −5° ≤ β ≤ 5°.
#[test]
fn rolling_and_yawing_moment_slopes_at_zero_sideslip_are_the_tables() {
    use flightgen::generated::f16_dxdot_dx as dx;
    let tables = Tables::load();
    let p = reference::kernel_parameters(TRIM_XCG);
    for alpha_deg in [-7.0, 2.0, 12.0, 22.0, 33.0, 42.0] {
        let alpha = f64::to_radians(alpha_deg);
        let speed = 150.0;
        let mut x = [0.0; 13];
        x[0] = speed * alpha.cos();
        x[2] = speed * alpha.sin();
        x[7] = alpha;
        x[11] = -1000.0;
        x[12] = 30.0;
        let u = [0.4, 0.0, 0.0, 0.0];
        let mut a_nz = [0.0; dx::DXDOT_DX_NNZ];
        f16_dxdot_dx(&x, &u, &p, &mut a_nz);
        let a: SMatrix<f64, 13, 13> = dense(&dx::DXDOT_DX_COLIND, &dx::DXDOT_DX_ROW, &a_nz);
        let fd = finite_difference::jacobian(
            |x| reference_xdot(&tables, x, &u, TRIM_XCG),
            &x,
            &[100.0; 13],
        );
        for (row, name) in [(3, "∂ṗ/∂v"), (5, "∂ṙ/∂v")] {
            let slope = a[(row, 1)];
            let expected = fd[13 + row];
            assert!(
                slope.abs() > 1e-4,
                "α = {alpha_deg}°: {name} = {slope:e} vanishes"
            );
            assert!(
                (slope - expected).abs() <= FINITE_DIFFERENCE_TOLERANCE * expected.abs().max(1.0),
                "α = {alpha_deg}°: {name} = {slope:e}, the reference's central difference {expected:e}"
            );
        }
    }
}
