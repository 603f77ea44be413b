//! The hand-written aircraft reference: the 1976 standard atmosphere against
//! published values, the implicit α̇ solution, and the closed-form stability
//! derivatives and linear models against central finite differences of the
//! nonlinear model written in stability axes.

use flightgen::aircraft::shipped;
use flightgen::aircraft::Aircraft;
use flightgen::frames::{body_state_from_stability, stability_axis_inertia, stability_from_body};
use flightgen::layout::AIRCRAFT_PARAM_LEN;
use flightgen_tests::reference::aircraft::{
    alpha_dot_rad_s, forces_and_moments, stability_axis_state_derivative, state_derivative,
};
use flightgen_tests::reference::atmosphere::{
    geopotential_altitude_m, standard_atmosphere, EARTH_RADIUS_M,
};
use flightgen_tests::reference::stability_derivatives::{stability_derivatives, TrimPoint};
use nalgebra::{Matrix3, Matrix4, Matrix4x2, Vector3};

// ---------------------------------------------------------------- atmosphere

/// Geometric altitude (m) of a geopotential altitude (m).
fn geometric_of_geopotential(h: f64) -> f64 {
    EARTH_RADIUS_M * h / (EARTH_RADIUS_M - h)
}

/// Asserts `computed` is within half a unit in the last digit of `published`
/// (given as text so the digits shown are explicit).
fn assert_within_rounding(what: &str, computed: f64, published: &str) {
    let value: f64 = published.parse().unwrap();
    let mantissa = published.split(['e', 'E']).next().unwrap();
    let exponent: i32 = published
        .split(['e', 'E'])
        .nth(1)
        .map_or(0, |e| e.parse().unwrap());
    let decimals = mantissa
        .split_once('.')
        .map_or(0, |(_, frac)| frac.len() as i32);
    let half_unit = 0.5 * 10f64.powi(exponent - decimals);
    assert!(
        (computed - value).abs() <= half_unit * (1.0 + 1e-9),
        "{what}: computed {computed}, published {published} (±{half_unit:e})"
    );
}

#[test]
fn atmosphere_matches_the_published_1976_table() {
    // U.S. Standard Atmosphere, 1976 (NOAA/NASA/USAF, NOAA-S/T 76-1562),
    // Table I, SI units, geometric altitude Z: T (K), p (Pa), ρ (kg/m³), as
    // tabulated (five significant figures for p and ρ, three decimals for T).
    for (z, t, p, rho) in [
        (0.0, "288.150", "1.01325e5", "1.2250"),
        (5000.0, "255.676", "5.4048e4", "7.3643e-1"),
        (11000.0, "216.774", "2.2700e4", "3.6480e-1"),
        (20000.0, "216.650", "5.5293e3", "8.8910e-2"),
        (25000.0, "221.552", "2.5492e3", "4.0084e-2"),
    ] {
        let air = standard_atmosphere(z);
        assert_within_rounding(&format!("T({z} m)"), air.temperature_k, t);
        assert_within_rounding(&format!("p({z} m)"), air.pressure_pa, p);
        assert_within_rounding(&format!("rho({z} m)"), air.density_kg_m3, rho);
    }
    // 40,000 ft (12,192 m) and 15,000 m lie in the isothermal layer.
    for z in [12192.0, 15000.0] {
        assert_within_rounding(
            &format!("T({z} m)"),
            standard_atmosphere(z).temperature_k,
            "216.650",
        );
    }
    // Speed of sound, same table: 340.29 m/s at sea level, 295.07 m/s in the
    // isothermal layer.
    assert_within_rounding(
        "a(0)",
        standard_atmosphere(0.0).speed_of_sound_m_s,
        "340.29",
    );
    assert_within_rounding(
        "a(15 km)",
        standard_atmosphere(15000.0).speed_of_sound_m_s,
        "295.07",
    );
}

#[test]
fn atmosphere_reproduces_the_defining_layer_base_values() {
    // U.S. Standard Atmosphere, 1976, Table 4: the defining base temperatures
    // and pressures of the layers, at geopotential altitude H. The standard
    // derives R from R* = 8314.32 J/(kmol·K) and M0 = 28.9644 kg/kmol
    // (287.0531 J/(kg·K)); conventions.md fixes R = 287.05287, 7e-7 lower,
    // which moves p by about 1e-6 per layer crossed (2.6e-6 at 32 km). The
    // pressures are therefore checked to 5e-6 relative, not to the last digit.
    // (With R = 287.0531 the same layer equations give 22632.06, 5474.889 and
    // 868.0187 to the digit, so the difference is the gas constant alone.)
    for (h_geopotential, t, p) in [
        (11000.0, "216.65", 22632.06),
        (20000.0, "216.65", 5474.889),
        (32000.0, "228.65", 868.0187),
    ] {
        let z = geometric_of_geopotential(h_geopotential);
        assert!((geopotential_altitude_m(z) - h_geopotential).abs() < 1e-8);
        let air = standard_atmosphere(z);
        assert_within_rounding(&format!("T(H = {h_geopotential})"), air.temperature_k, t);
        let relative = (air.pressure_pa - p) / p;
        assert!(
            relative.abs() < 5e-6,
            "p(H = {h_geopotential}) = {}, standard {p}",
            air.pressure_pa
        );
    }
    // Continuity across layer boundaries (the layers are built on each other).
    for h in [11000.0, 20000.0] {
        let z = geometric_of_geopotential(h);
        let below = standard_atmosphere(z - 1e-6);
        let above = standard_atmosphere(z + 1e-6);
        assert!(((below.pressure_pa - above.pressure_pa) / below.pressure_pa).abs() < 1e-9);
        assert!((below.temperature_k - above.temperature_k).abs() < 1e-6);
    }
}

// ---------------------------------------------------------------- nonlinear model

fn b747() -> Aircraft {
    Aircraft::from_toml_str(shipped::B747, "b747.toml").unwrap()
}

/// A variant of the 747 in which every coefficient is non-zero and the thrust
/// line is offset, so that no term of the model hides behind a zero.
fn b747_all_terms() -> [f64; AIRCRAFT_PARAM_LEN] {
    let mut p = b747().params();
    p[11] = 1.5; // thrust_z_offset, m
    p[21] = 0.1; // c_lift_min_drag
    p[30] = -0.05; // c_y_p
    p[31] = 0.3; // c_y_r
    p[32] = 0.02; // c_y_da
    p
}

/// Deterministic pseudo-random numbers in [lo, hi).
fn uniform(rng: &mut fastrand::Rng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * rng.f64()
}

#[test]
fn implicit_alpha_dot_solution_satisfies_the_implicit_equations() {
    let params = b747_all_terms();
    let [mass, g, ix, iy, iz, ixz, ..] = params;
    let mut rng = fastrand::Rng::with_seed(7);
    for _ in 0..200 {
        let x = [
            uniform(&mut rng, 150.0, 260.0),
            uniform(&mut rng, -15.0, 15.0),
            uniform(&mut rng, -20.0, 40.0),
            uniform(&mut rng, -0.5, 0.5),
            uniform(&mut rng, -0.3, 0.3),
            uniform(&mut rng, -0.3, 0.3),
            uniform(&mut rng, -1.0, 1.0),
            uniform(&mut rng, -0.5, 0.5),
            uniform(&mut rng, -3.0, 3.0),
            0.0,
            0.0,
            -uniform(&mut rng, 0.0, 14000.0),
        ];
        let u = [
            uniform(&mut rng, -0.3, 0.3),
            uniform(&mut rng, -0.3, 0.3),
            uniform(&mut rng, -0.3, 0.3),
            uniform(&mut rng, 0.0, 1.0),
        ];
        let xdot = state_derivative(&x, &u, &params);
        // The α̇ implied by the returned u̇, ẇ, fed back into the forces, must
        // reproduce exactly those u̇, ẇ (and q̇): the implicit equations hold.
        let alpha_dot = alpha_dot_rad_s(&x, xdot[0], xdot[2]);
        let [fx, fy, fz, l, m, n] = forces_and_moments(&x, &u, &params, alpha_dot);
        let (vu, vv, vw, p, q, r) = (x[0], x[1], x[2], x[3], x[4], x[5]);
        let (phi, theta) = (x[6], x[7]);
        let residuals = [
            (xdot[0], fx / mass - g * theta.sin() - q * vw + r * vv),
            (
                xdot[1],
                fy / mass + g * theta.cos() * phi.sin() - r * vu + p * vw,
            ),
            (
                xdot[2],
                fz / mass + g * theta.cos() * phi.cos() - p * vv + q * vu,
            ),
            // Moment equations in the source text's form, with the returned rates.
            (
                l,
                ix * xdot[3] + (iz - iy) * q * r - ixz * (xdot[5] + p * q),
            ),
            (m, iy * xdot[4] + (ix - iz) * r * p + ixz * (p * p - r * r)),
            (
                n,
                iz * xdot[5] + (iy - ix) * p * q - ixz * (xdot[3] - q * r),
            ),
        ];
        for (index, (lhs, rhs)) in residuals.iter().enumerate() {
            let scale = lhs.abs().max(rhs.abs()).max(1.0);
            assert!(
                (lhs - rhs).abs() <= 1e-11 * scale,
                "equation {index}: {lhs:e} vs {rhs:e} at x = {x:?}"
            );
        }
    }
}

#[test]
fn alpha_dot_terms_matter_so_the_implicit_test_is_not_vacuous() {
    // With CLα̇ = 0 the solution must differ from the full one at a state with
    // large ẇ; otherwise the test above would pass for an explicit model too.
    let params = b747_all_terms();
    let mut without = params;
    without[17] = 0.0;
    let x = [
        230.0, 0.0, 30.0, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -12192.0,
    ];
    let u = [0.0, 0.0, 0.0, 0.5];
    let with_alpha_dot = state_derivative(&x, &u, &params);
    let without_alpha_dot = state_derivative(&x, &u, &without);
    assert!((with_alpha_dot[2] - without_alpha_dot[2]).abs() > 1e-3);
}

// ---------------------------------------------------------------- trim (test-local)

/// Steady straight flight at `speed`, `altitude`, flight-path angle `gamma`:
/// Newton on (α, δe, δT) with θ = α + γ, driving u̇, ẇ, q̇ to zero.
fn trim(params: &[f64; AIRCRAFT_PARAM_LEN], speed: f64, altitude: f64, gamma: f64) -> TrimPoint {
    let point = |z: &Vector3<f64>| TrimPoint {
        speed,
        alpha: z[0],
        theta: z[0] + gamma,
        elevator: z[1],
        throttle: z[2],
        altitude,
    };
    let residual = |z: &Vector3<f64>| {
        let p = point(z);
        let xdot = state_derivative(&p.state(), &p.controls(), params);
        Vector3::new(xdot[0], xdot[2], xdot[4])
    };
    let mut z = Vector3::new(0.08, 0.0, 0.5);
    for _ in 0..30 {
        let r = residual(&z);
        if r.norm() < 1e-13 {
            break;
        }
        let mut jacobian = Matrix3::zeros();
        for j in 0..3 {
            let h = 1e-7;
            let (mut plus, mut minus) = (z, z);
            plus[j] += h;
            minus[j] -= h;
            jacobian.set_column(j, &((residual(&plus) - residual(&minus)) / (2.0 * h)));
        }
        z -= jacobian.lu().solve(&r).unwrap();
    }
    let r = residual(&z);
    assert!(r.norm() < 1e-11, "trim did not converge: residual {r:?}");
    point(&z)
}

// ---------------------------------------------------------------- finite differences

/// The stability-axis state of a trim point: u_s = V0, w_s = 0, θ_s = θ − α0.
fn stability_state(point: &TrimPoint) -> [f64; 12] {
    let mut x = [0.0; 12];
    x[0] = point.speed;
    x[7] = point.theta - point.alpha;
    x[11] = -point.altitude;
    x
}

/// Forces and moments in stability axes, [X_s, Y, Z_s, L_s, M, N_s], at
/// stability-axis state `x_s`, with α̇ given.
fn stability_forces(
    params: &[f64; AIRCRAFT_PARAM_LEN],
    point: &TrimPoint,
    x_s: &[f64; 12],
    controls: &[f64; 4],
    alpha_dot: f64,
) -> [f64; 6] {
    let body = body_state_from_stability(x_s, point.alpha);
    let [x, y, z, l, m, n] = forces_and_moments(&body, controls, params, alpha_dot);
    let (x_s_force, z_s_force) = stability_from_body(x, z, point.alpha);
    let (l_s, n_s) = stability_from_body(l, n, point.alpha);
    [x_s_force, y, z_s_force, l_s, m, n_s]
}

/// Central difference of the stability-axis forces with respect to state
/// component `state_index`, control `control_index`, or α̇.
enum Perturb {
    State(usize),
    Control(usize),
    AlphaDot,
}

fn force_derivative(
    params: &[f64; AIRCRAFT_PARAM_LEN],
    point: &TrimPoint,
    what: Perturb,
    step: f64,
) -> [f64; 6] {
    let x0 = stability_state(point);
    let u0 = point.controls();
    let eval = |sign: f64| {
        let (mut x, mut u, mut alpha_dot) = (x0, u0, 0.0);
        match what {
            Perturb::State(i) => x[i] += sign * step,
            Perturb::Control(i) => u[i] += sign * step,
            Perturb::AlphaDot => alpha_dot += sign * step,
        }
        stability_forces(params, point, &x, &u, alpha_dot)
    };
    let (plus, minus) = (eval(1.0), eval(-1.0));
    core::array::from_fn(|k| (plus[k] - minus[k]) / (2.0 * step))
}

/// |fd − closed| ≤ 1e-6 · max(|closed|, floor); the floor (a small fraction of
/// the derivative family's natural size) applies to derivatives that are zero
/// in closed form.
fn assert_derivative(name: &str, closed: f64, fd: f64, floor: f64) -> f64 {
    let scale = closed.abs().max(floor);
    let relative = (fd - closed).abs() / scale;
    assert!(
        relative <= 1e-6,
        "{name}: closed form {closed:.9e}, finite difference {fd:.9e}, relative {relative:.2e}"
    );
    relative
}

fn check_closed_form_against_finite_differences(
    params: &[f64; AIRCRAFT_PARAM_LEN],
    point: &TrimPoint,
) {
    let table = stability_derivatives(params, point);
    let lon = table.longitudinal.derivatives;
    let lon_k = table.longitudinal.controls.unwrap();
    let lat = table.lateral.unwrap().derivatives;
    let lat_k = table.lateral.unwrap().controls.unwrap();
    let v0 = point.speed;
    let qs = table.condition.dynamic_pressure() * table.condition.s_ref;
    let (c_bar, b) = (table.condition.c_bar, table.condition.b_span);

    // Steps: 1e-4 of the natural size of each variable.
    let d_u = force_derivative(params, point, Perturb::State(0), 1e-3);
    let d_v = force_derivative(params, point, Perturb::State(1), 1e-3);
    let d_w = force_derivative(params, point, Perturb::State(2), 1e-3);
    let d_p = force_derivative(params, point, Perturb::State(3), 1e-5);
    let d_q = force_derivative(params, point, Perturb::State(4), 1e-5);
    let d_r = force_derivative(params, point, Perturb::State(5), 1e-5);
    // ∂α̇/∂ẇ_s = 1/u0 at w_s = 0.
    let d_w_dot = force_derivative(params, point, Perturb::AlphaDot, 1e-5).map(|f| f / v0);
    let d_de = force_derivative(params, point, Perturb::Control(0), 1e-5);
    let d_da = force_derivative(params, point, Perturb::Control(1), 1e-5);
    let d_dr = force_derivative(params, point, Perturb::Control(2), 1e-5);
    let d_dt = force_derivative(params, point, Perturb::Control(3), 1e-4);

    // Natural sizes: q̄S per (m/s)/V0, and so on; the floor is 1e-3 of them.
    let f_vel = 1e-3 * qs / v0;
    let f_rate = 1e-3 * qs * c_bar / v0;
    let f_acc = 1e-3 * qs * c_bar / (v0 * v0);
    let f_ctl = 1e-3 * qs;
    const X: usize = 0;
    const Y: usize = 1;
    const Z: usize = 2;
    const L: usize = 3;
    const M: usize = 4;
    const N: usize = 5;
    let mut worst: f64 = 0.0;
    for (name, closed, fd, floor) in [
        ("X_u", lon.x_u, d_u[X], f_vel),
        ("X_w", lon.x_w, d_w[X], f_vel),
        ("X_q", lon.x_q, d_q[X], f_rate),
        ("X_w_dot", lon.x_w_dot, d_w_dot[X], f_acc),
        ("Z_u", lon.z_u, d_u[Z], f_vel),
        ("Z_w", lon.z_w, d_w[Z], f_vel),
        ("Z_q", lon.z_q, d_q[Z], f_rate),
        ("Z_w_dot", lon.z_w_dot, d_w_dot[Z], f_acc),
        ("M_u", lon.m_u, d_u[M], f_vel * c_bar),
        ("M_w", lon.m_w, d_w[M], f_vel * c_bar),
        ("M_q", lon.m_q, d_q[M], f_rate * c_bar),
        ("M_w_dot", lon.m_w_dot, d_w_dot[M], f_acc * c_bar),
        ("Y_v", lat.y_v, d_v[Y], f_vel),
        ("Y_p", lat.y_p, d_p[Y], f_rate),
        ("Y_r", lat.y_r, d_r[Y], f_rate),
        ("L_v", lat.l_v, d_v[L], f_vel * b),
        ("L_p", lat.l_p, d_p[L], f_rate * b),
        ("L_r", lat.l_r, d_r[L], f_rate * b),
        ("N_v", lat.n_v, d_v[N], f_vel * b),
        ("N_p", lat.n_p, d_p[N], f_rate * b),
        ("N_r", lat.n_r, d_r[N], f_rate * b),
        ("X_de", lon_k.x_de, d_de[X], f_ctl),
        ("Z_de", lon_k.z_de, d_de[Z], f_ctl),
        ("M_de", lon_k.m_de, d_de[M], f_ctl * c_bar),
        ("X_dt", lon_k.x_dt, d_dt[X], f_ctl),
        ("Z_dt", lon_k.z_dt, d_dt[Z], f_ctl),
        ("M_dt", lon_k.m_dt, d_dt[M], f_ctl * c_bar),
        ("Y_da", lat_k.y_da, d_da[Y], f_ctl),
        ("Y_dr", lat_k.y_dr, d_dr[Y], f_ctl),
        ("L_da", lat_k.l_da, d_da[L], f_ctl * b),
        ("L_dr", lat_k.l_dr, d_dr[L], f_ctl * b),
        ("N_da", lat_k.n_da, d_da[N], f_ctl * b),
        ("N_dr", lat_k.n_dr, d_dr[N], f_ctl * b),
    ] {
        worst = worst.max(assert_derivative(name, closed, fd, floor));
    }
    // Lateral forces do not depend on longitudinal perturbations and vice
    // versa (symmetry): Y, L, N are flat in u, w, q; X, Z, M flat in v, p, r.
    for (name, derivatives, indices) in [
        ("u", d_u, [Y, L, N]),
        ("w", d_w, [Y, L, N]),
        ("q", d_q, [Y, L, N]),
        ("v", d_v, [X, Z, M]),
        ("p", d_p, [X, Z, M]),
        ("r", d_r, [X, Z, M]),
    ] {
        for k in indices {
            assert!(
                derivatives[k].abs() < 1e-6 * qs,
                "cross-coupling ∂F{k}/∂{name} = {}",
                derivatives[k]
            );
        }
    }
    println!("closed-form derivatives vs finite differences: worst relative error {worst:.2e}");
}

/// Jacobian of the stability-axis model at the trim point, longitudinal and
/// lateral 4×4 blocks and their control columns.
fn finite_difference_models(
    params: &[f64; AIRCRAFT_PARAM_LEN],
    point: &TrimPoint,
) -> (Matrix4<f64>, Matrix4x2<f64>, Matrix4<f64>, Matrix4x2<f64>) {
    let x0 = stability_state(point);
    let u0 = point.controls();
    let f =
        |x: &[f64; 12], u: &[f64; 4]| stability_axis_state_derivative(x, u, params, point.alpha);
    let longitudinal = [0, 2, 4, 7];
    let lateral = [1, 3, 5, 6];
    let state_steps = [
        1e-3, 1e-3, 1e-3, 1e-5, 1e-5, 1e-5, 1e-6, 1e-6, 1e-6, 1.0, 1.0, 1.0,
    ];
    let d_state = |j: usize| {
        let (mut plus, mut minus) = (x0, x0);
        plus[j] += state_steps[j];
        minus[j] -= state_steps[j];
        let (fp, fm) = (f(&plus, &u0), f(&minus, &u0));
        core::array::from_fn::<f64, 12, _>(|i| (fp[i] - fm[i]) / (2.0 * state_steps[j]))
    };
    let d_control = |j: usize| {
        let step = 1e-5;
        let (mut plus, mut minus) = (u0, u0);
        plus[j] += step;
        minus[j] -= step;
        let (fp, fm) = (f(&x0, &plus), f(&x0, &minus));
        core::array::from_fn::<f64, 12, _>(|i| (fp[i] - fm[i]) / (2.0 * step))
    };
    let block = |rows: [usize; 4]| {
        let mut a = Matrix4::zeros();
        for (col, &j) in rows.iter().enumerate() {
            let column = d_state(j);
            for (row, &i) in rows.iter().enumerate() {
                a[(row, col)] = column[i];
            }
        }
        a
    };
    let control_block = |rows: [usize; 4], controls: [usize; 2]| {
        let mut b = Matrix4x2::zeros();
        for (col, &j) in controls.iter().enumerate() {
            let column = d_control(j);
            for (row, &i) in rows.iter().enumerate() {
                b[(row, col)] = column[i];
            }
        }
        b
    };
    (
        block(longitudinal),
        control_block(longitudinal, [0, 3]),
        block(lateral),
        control_block(lateral, [1, 2]),
    )
}

/// Entry-wise agreement; entries that are zero in closed form must be
/// negligible next to the largest entry of their row.
fn assert_matrix_matches<const C: usize>(
    name: &str,
    closed: &nalgebra::SMatrix<f64, 4, C>,
    fd: &nalgebra::SMatrix<f64, 4, C>,
) -> f64 {
    let mut worst: f64 = 0.0;
    for i in 0..4 {
        let row_scale = (0..C)
            .map(|j| closed[(i, j)].abs())
            .fold(0.0, f64::max)
            .max(1e-300);
        for j in 0..C {
            let (c, d) = (closed[(i, j)], fd[(i, j)]);
            let relative = if c == 0.0 {
                d.abs() / row_scale
            } else {
                ((d - c) / c).abs()
            };
            assert!(
                relative <= 1e-6,
                "{name}[{i},{j}]: closed form {c:.9e}, finite difference {d:.9e} (relative {relative:.2e})\nclosed:\n{closed:.6e}\nfd:\n{fd:.6e}"
            );
            worst = worst.max(relative);
        }
    }
    worst
}

fn check_linear_models_against_finite_differences(
    params: &[f64; AIRCRAFT_PARAM_LEN],
    point: &TrimPoint,
) {
    let table = stability_derivatives(params, point);
    let lon = table.longitudinal_model();
    let lat = table.lateral_model().unwrap();
    let (a_lon, b_lon, a_lat, b_lat) = finite_difference_models(params, point);
    let worst = [
        assert_matrix_matches("A_lon", &lon.a, &a_lon),
        assert_matrix_matches("B_lon", &lon.b.unwrap(), &b_lon),
        assert_matrix_matches("A_lat", &lat.a, &a_lat),
        assert_matrix_matches("B_lat", &lat.b.unwrap(), &b_lat),
    ];
    println!(
        "A_lon (closed form):\n{:.6e}\nA_lat (closed form):\n{:.6e}",
        lon.a, lat.a
    );
    println!(
        "linear models vs finite differences: worst relative error {:.2e}",
        worst.iter().copied().fold(0.0, f64::max)
    );
}

#[test]
fn closed_form_derivatives_match_finite_differences_at_the_747_cruise_trim() {
    let aircraft = b747();
    let params = aircraft.params();
    let condition = aircraft.flight_condition;
    let point = trim(
        &params,
        condition.true_airspeed(),
        condition.altitude,
        condition.gamma,
    );
    println!("747 trim at M 0.8, 40,000 ft: {point:?}");
    // Caughey's condition 9 is at α = 4.6°; with this file's (standard)
    // atmosphere and mass the trim α is close to it.
    assert!(
        (point.alpha.to_degrees() - 4.6).abs() < 0.3,
        "trim α = {}°",
        point.alpha.to_degrees()
    );
    check_closed_form_against_finite_differences(&params, &point);
}

#[test]
fn closed_form_derivatives_match_finite_differences_in_a_climb_with_every_term() {
    let params = b747_all_terms();
    let point = trim(&params, 200.0, 8000.0, 3f64.to_radians());
    check_closed_form_against_finite_differences(&params, &point);
}

#[test]
fn closed_form_linear_models_match_the_jacobian_of_the_nonlinear_model() {
    let aircraft = b747();
    let params = aircraft.params();
    let condition = aircraft.flight_condition;
    let point = trim(
        &params,
        condition.true_airspeed(),
        condition.altitude,
        condition.gamma,
    );
    check_linear_models_against_finite_differences(&params, &point);
}

#[test]
fn closed_form_linear_models_match_the_jacobian_in_a_climb_with_every_term() {
    let params = b747_all_terms();
    let point = trim(&params, 200.0, 8000.0, 3f64.to_radians());
    check_linear_models_against_finite_differences(&params, &point);
}

#[test]
fn stability_axis_inertia_matches_etkins_747_values() {
    // Heffley & Jewell body axes rotated by α0 = 4.6° reproduce Etkin's
    // stability-axis inertia (Ix 0.247e8, Iz 0.673e8, Izx −0.212e7 kg·m²) to
    // the digits Etkin shows.
    let m = b747().mass;
    let s = stability_axis_inertia(m.ix, m.iz, m.ixz, 4.6f64.to_radians());
    assert_within_rounding("Ix_s", s.ix, "0.247e8");
    assert_within_rounding("Iz_s", s.iz, "0.673e8");
    assert_within_rounding("Ixz_s", s.ixz, "-0.212e7");
    // The rotation preserves the trace and the determinant of the x–z block.
    assert!(((s.ix + s.iz) - (m.ix + m.iz)).abs() < 1e-6);
    let det = |a: f64, b: f64, c: f64| a * b - c * c;
    assert!(
        (det(s.ix, s.iz, s.ixz) - det(m.ix, m.iz, m.ixz)).abs() / det(m.ix, m.iz, m.ixz) < 1e-12
    );
}

#[test]
fn stability_axis_state_round_trips_through_body_axes() {
    // Bank and pitch together: the Euler angles of the stability frame are not
    // a simple shift of the body's.
    let alpha0 = 0.1;
    let x_s = [
        230.0, 3.0, -2.0, 0.05, -0.02, 0.03, 0.4, 0.2, 1.0, 0.0, 0.0, -5000.0,
    ];
    let body = body_state_from_stability(&x_s, alpha0);
    // Wings level, θ = θ_s + α0 exactly.
    let level = body_state_from_stability(
        &[230.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.2, 0.0, 0.0, 0.0, 0.0],
        alpha0,
    );
    assert!((level[7] - 0.3).abs() < 1e-15);
    // Speed and angular-rate magnitudes are preserved.
    let speed = |x: &[f64; 12]| (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
    assert!((speed(&body) - speed(&x_s)).abs() < 1e-12);
    let (u_s, w_s) = stability_from_body(body[0], body[2], alpha0);
    assert!((u_s - x_s[0]).abs() < 1e-12 && (w_s - x_s[2]).abs() < 1e-12);
}

#[test]
fn trim_point_state_is_an_equilibrium_of_the_reference() {
    let aircraft = b747();
    let params = aircraft.params();
    let c = aircraft.flight_condition;
    let point = trim(&params, c.true_airspeed(), c.altitude, c.gamma);
    let xdot = state_derivative(&point.state(), &point.controls(), &params);
    for (i, value) in xdot.iter().enumerate().take(9) {
        assert!(value.abs() < 1e-10, "ẋ[{i}] = {value:e}");
    }
}

#[test]
fn closed_form_747_derivatives_agree_with_etkins_table_where_the_data_agree() {
    // b747.toml (Caughey's condition 9 + Etkin's lateral coefficients) and
    // Etkin's dimensional table describe the same flight condition. Where the
    // underlying data are the same, the closed-form derivatives at the trim
    // point agree with Etkin's to about 1% (the standard atmosphere's
    // ρ = 0.3027 kg/m³ against Etkin's 0.3045 accounts for most of it). The
    // speed derivatives (Xu, Zu, Mu) differ more, because Caughey's Mach
    // derivatives are not Etkin's, and Zẇ has the opposite sign, because
    // Caughey reversed it.
    let aircraft = b747();
    let params = aircraft.params();
    let c = aircraft.flight_condition;
    let point = trim(&params, c.true_airspeed(), c.altitude, c.gamma);
    let ours = stability_derivatives(&params, &point);
    let etkin = flightgen::derivatives::DerivativeTable::from_toml_str(
        shipped::B747_ETKIN_M08_40KFT,
        "etkin",
    )
    .unwrap();
    let (o, e) = (
        ours.longitudinal.derivatives,
        etkin.longitudinal.derivatives,
    );
    let (ol, el) = (ours.lateral.unwrap(), etkin.lateral.unwrap());
    let (od, ed) = (ol.derivatives, el.derivatives);
    for (name, a, b) in [
        ("Zw", o.z_w, e.z_w),
        ("Zq", o.z_q, e.z_q),
        ("Mw", o.m_w, e.m_w),
        ("Mq", o.m_q, e.m_q),
        ("Mẇ", o.m_w_dot, e.m_w_dot),
        ("|Zẇ|", o.z_w_dot.abs(), e.z_w_dot.abs()),
        ("Yv", od.y_v, ed.y_v),
        ("Lv", od.l_v, ed.l_v),
        ("Lp", od.l_p, ed.l_p),
        ("Lr", od.l_r, ed.l_r),
        ("Nv", od.n_v, ed.n_v),
        ("Np", od.n_p, ed.n_p),
        ("Nr", od.n_r, ed.n_r),
        ("Ix_s", ol.inertia.ix, el.inertia.ix),
        ("Iz_s", ol.inertia.iz, el.inertia.iz),
        ("Ixz_s", ol.inertia.ixz, el.inertia.ixz),
    ] {
        let relative = ((a - b) / b).abs();
        println!("{name}: closed form {a:.4e}, Etkin {b:.4e}, relative {relative:.2e}");
        // Ixz_s moves fast with α0 (the trim α here is 4.53°, Etkin's 4.6°).
        let tolerance = if name == "Ixz_s" { 0.03 } else { 0.01 };
        assert!(relative < tolerance, "{name}: {a} vs {b}");
    }
    assert!(
        o.z_w_dot < 0.0 && e.z_w_dot > 0.0,
        "Caughey's Zẇ sign correction"
    );
}
