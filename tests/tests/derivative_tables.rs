//! Derivative tables (`kind = "derivatives"`): the Etkin & Reid 747 example at
//! M 0.8, 40,000 ft, in SI and in English units, against the published system
//! matrix and dimensionless coefficients; dimensional ↔ dimensionless
//! round trips.

use flightgen::aircraft::english_units::METRES_PER_FOOT;
use flightgen::aircraft::shipped;
use flightgen::derivatives::{DerivativeTable, StateSpace};
use flightgen::vehicle::{AnyVehicle, Holds, Kind, Model};
use nalgebra::Matrix4;

fn si_table() -> DerivativeTable {
    DerivativeTable::from_toml_str(shipped::B747_ETKIN_M08_40KFT, "b747-etkin-m08-40kft.toml")
        .unwrap()
}

fn english_table() -> DerivativeTable {
    DerivativeTable::from_toml_str(
        shipped::B747_ETKIN_M08_40KFT_ENGLISH,
        "b747-etkin-m08-40kft-english.toml",
    )
    .unwrap()
}

/// The SI longitudinal A re-expressed for the English state (Δu ft/s, Δw ft/s,
/// Δq, Δθ): x_SI = D x_English with D = diag(ft, ft, 1, 1), so
/// A_English = D⁻¹ A_SI D.
fn to_english_state(a_si: &Matrix4<f64>) -> Matrix4<f64> {
    let d = Matrix4::from_diagonal(&nalgebra::Vector4::new(
        METRES_PER_FOOT,
        METRES_PER_FOOT,
        1.0,
        1.0,
    ));
    d.try_inverse().unwrap() * a_si * d
}

/// Largest relative entry error of `actual` against `expected`; an entry that
/// is zero in `expected` must be exactly zero in `actual` (structural zeros and
/// θ0 = 0 terms come out as exact zeros, so anything else is a bug).
fn max_relative_error(actual: &Matrix4<f64>, expected: &Matrix4<f64>) -> f64 {
    let mut worst: f64 = 0.0;
    for i in 0..4 {
        for j in 0..4 {
            let (a, e) = (actual[(i, j)], expected[(i, j)]);
            if e == 0.0 {
                assert_eq!(a, 0.0, "entry ({i},{j}) must be exactly zero, got {a:e}");
            } else {
                worst = worst.max(((a - e) / e).abs());
            }
        }
    }
    worst
}

/// Etkin & Reid's published system matrix for the English-unit example
/// (`/shared/data/b747.md` section C), x = (Δu ft/s, Δw ft/s, Δq rad/s, Δθ rad).
#[rustfmt::skip]
fn published_english_a() -> Matrix4<f64> {
    Matrix4::new(
        -0.006868,   0.01395,   0.0,    -32.2,
        -0.09055,   -0.3151,  773.98,    0.0,
         0.0001187, -0.001026, -0.4285,  0.0,
         0.0,        0.0,       1.0,     0.0,
    )
}

#[test]
fn english_table_reproduces_the_published_system_matrix() {
    let model = english_table().longitudinal_model();
    let a = to_english_state(&model.a);
    let published = published_english_a();
    let worst = max_relative_error(&a, &published);
    println!("English longitudinal A:\n{a:.6e}\nworst relative error vs Etkin: {worst:.3e}");
    assert!(
        worst < 1e-3,
        "worst relative error {worst:.3e} exceeds 0.1%"
    );
}

#[test]
fn si_and_english_tables_give_the_same_longitudinal_matrix() {
    let si = si_table().longitudinal_model().a;
    let english = english_table().longitudinal_model().a;
    let worst = max_relative_error(&si, &english);
    println!("SI longitudinal A:\n{si:.6e}\nworst relative difference SI vs English: {worst:.3e}");
    // The two published tables round differently; section B says "within about 0.1%".
    assert!(
        worst < 5e-3,
        "worst relative difference {worst:.3e} exceeds 0.5%"
    );
    // And the SI table against the published matrix, for the record.
    let worst_vs_published = max_relative_error(&to_english_state(&si), &published_english_a());
    println!(
        "worst relative error of the SI table vs the published matrix: {worst_vs_published:.3e}"
    );
    assert!(worst_vs_published < 5e-3);
}

/// |computed − published| must be within half a unit in the last digit shown.
fn assert_matches_digits(name: &str, computed: f64, published: &str) {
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
    if value == 0.0 {
        assert_eq!(computed, 0.0, "{name}: published 0, computed {computed:e}");
        return;
    }
    assert!(
        (computed - value).abs() <= half_unit,
        "{name}: computed {computed:.6e}, published {published} (±{half_unit:e})"
    );
}

#[test]
fn si_lateral_table_converts_to_the_published_dimensionless_coefficients() {
    let table = si_table();
    let lateral = table.lateral.unwrap();
    let c = lateral.derivatives.to_dimensionless(&table.condition);
    for (name, computed, published) in [
        ("Cyβ", c.c_y_beta, "-0.8772"),
        ("Clβ", c.c_l_beta, "-0.2797"),
        ("Cnβ", c.c_n_beta, "0.1947"),
        ("Clp", c.c_l_p, "-0.3297"),
        ("Cnp", c.c_n_p, "-0.04075"),
        ("Clr", c.c_l_r, "0.3041"),
        ("Cnr", c.c_n_r, "-0.2737"),
        ("Cyp", c.c_y_p, "0"),
        ("Cyr", c.c_y_r, "0"),
    ] {
        println!("{name} = {computed:.6}  (published {published})");
        assert_matches_digits(name, computed, published);
    }
}

#[test]
fn si_control_derivatives_convert_back_to_the_published_coefficients() {
    let table = si_table();
    let lon = table
        .longitudinal
        .controls
        .unwrap()
        .to_dimensionless(&table.condition);
    let lat = table
        .lateral
        .unwrap()
        .controls
        .unwrap()
        .to_dimensionless(&table.condition);
    for (name, computed, published) in [
        ("Cxδe", lon.c_x_de, "-3.818e-6"),
        ("Czδe", lon.c_z_de, "-0.3648"),
        ("Cmδe", lon.c_m_de, "-1.444"),
        ("Cyδa", lat.c_y_da, "0"),
        ("Cyδr", lat.c_y_dr, "0.1146"),
        ("Clδa", lat.c_l_da, "-1.368e-2"),
        ("Clδr", lat.c_l_dr, "6.976e-3"),
        ("Cnδa", lat.c_n_da, "-1.973e-4"),
        ("Cnδr", lat.c_n_dr, "-0.1257"),
    ] {
        assert_matches_digits(name, computed, published);
    }
}

#[test]
fn si_longitudinal_table_converts_to_etkins_dimensionless_coefficients() {
    // Etkin's dimensionless values are the primary data; the dimensional table
    // was computed from them and rounded to four significant digits. So the
    // coefficient recovered from a rounded derivative is uncertain by half a
    // unit in the derivative's fourth digit, divided by the conversion scale
    // (large for Czu, a small difference of two large terms), plus half a unit
    // in the last digit of the published coefficient. The source's two tables
    // are not quite consistent beyond that: Zq = −4.524e5 gives Czq = −5.9226,
    // not −5.921 (0.03%), so a further 0.05% of the value is allowed. (Section
    // B claims digit-exact agreement only for the lateral table, tested above.)
    let table = si_table();
    let c = &table.condition;
    let d = &table.longitudinal.derivatives;
    let k = d.to_dimensionless(c);
    let force = 0.5 * c.rho * c.u0 * c.s_ref;
    let moment = force * c.c_bar;
    let force_rate = 0.25 * c.rho * c.u0 * c.s_ref * c.c_bar;
    let moment_rate = force_rate * c.c_bar;
    let force_accel = 0.25 * c.rho * c.s_ref * c.c_bar;
    let moment_accel = force_accel * c.c_bar;
    let half_unit_fourth_digit = |x: f64| 0.5 * 10f64.powi(x.abs().log10().floor() as i32 - 3);
    for (name, computed, dimensional, scale, published, published_half_unit) in [
        ("Cxu", k.c_x_u, d.x_u, force, -0.1080_f64, 0.5e-4),
        ("Cxα", k.c_x_alpha, d.x_w, force, 0.2193, 0.5e-4),
        ("Czu", k.c_z_u, d.z_u, force, -0.1060, 0.5e-4),
        ("Czα", k.c_z_alpha, d.z_w, force, -4.920, 0.5e-3),
        ("Czq", k.c_z_q, d.z_q, force_rate, -5.921, 0.5e-3),
        (
            "Czα̇",
            k.c_z_alpha_dot,
            d.z_w_dot,
            force_accel,
            5.896,
            0.5e-3,
        ),
        ("Cmu", k.c_m_u, d.m_u, moment, 0.1043, 0.5e-4),
        ("Cmα", k.c_m_alpha, d.m_w, moment, -1.023, 0.5e-3),
        ("Cmq", k.c_m_q, d.m_q, moment_rate, -23.92, 0.5e-2),
        (
            "Cmα̇",
            k.c_m_alpha_dot,
            d.m_w_dot,
            moment_accel,
            -6.314,
            0.5e-3,
        ),
    ] {
        let tolerance = half_unit_fourth_digit(dimensional) / scale
            + published_half_unit
            + 5e-4 * published.abs();
        println!("{name} = {computed:.6}  (Etkin {published}, tolerance {tolerance:.1e})");
        assert!(
            (computed - published).abs() <= tolerance,
            "{name}: {computed} vs {published}"
        );
    }
}

fn assert_close(name: &str, a: f64, b: f64) {
    let scale = a.abs().max(b.abs());
    assert!(
        (a - b).abs() <= 1e-12 * scale,
        "{name}: {a:e} vs {b:e} (relative {:e})",
        (a - b).abs() / scale
    );
}

#[test]
fn dimensional_to_dimensionless_and_back_is_exact() {
    let mut table = si_table();
    // A climbing condition, so that the weight terms of Xu and Zu are exercised.
    for theta0 in [0.0, 0.1] {
        table.condition.theta0 = theta0;
        let c = &table.condition;
        let lon = &table.longitudinal.derivatives;
        let back = lon.to_dimensionless(c).to_dimensional(c);
        for (name, a, b) in [
            ("x_u", lon.x_u, back.x_u),
            ("x_w", lon.x_w, back.x_w),
            ("x_q", lon.x_q, back.x_q),
            ("x_w_dot", lon.x_w_dot, back.x_w_dot),
            ("z_u", lon.z_u, back.z_u),
            ("z_w", lon.z_w, back.z_w),
            ("z_q", lon.z_q, back.z_q),
            ("z_w_dot", lon.z_w_dot, back.z_w_dot),
            ("m_u", lon.m_u, back.m_u),
            ("m_w", lon.m_w, back.m_w),
            ("m_q", lon.m_q, back.m_q),
            ("m_w_dot", lon.m_w_dot, back.m_w_dot),
        ] {
            assert_close(name, a, b);
        }
        let lat = table.lateral.unwrap().derivatives;
        let back = lat.to_dimensionless(c).to_dimensional(c);
        for (name, a, b) in [
            ("y_v", lat.y_v, back.y_v),
            ("y_p", lat.y_p, back.y_p),
            ("y_r", lat.y_r, back.y_r),
            ("l_v", lat.l_v, back.l_v),
            ("l_p", lat.l_p, back.l_p),
            ("l_r", lat.l_r, back.l_r),
            ("n_v", lat.n_v, back.n_v),
            ("n_p", lat.n_p, back.n_p),
            ("n_r", lat.n_r, back.n_r),
        ] {
            assert_close(name, a, b);
        }
        let lon_k = table.longitudinal.controls.unwrap();
        let back = lon_k.to_dimensionless(c).to_dimensional(c);
        for (name, a, b) in [
            ("x_de", lon_k.x_de, back.x_de),
            ("z_de", lon_k.z_de, back.z_de),
            ("m_de", lon_k.m_de, back.m_de),
            ("x_dt", lon_k.x_dt, back.x_dt),
        ] {
            assert_close(name, a, b);
        }
        let lat_k = table.lateral.unwrap().controls.unwrap();
        let back = lat_k.to_dimensionless(c).to_dimensional(c);
        for (name, a, b) in [
            ("y_dr", lat_k.y_dr, back.y_dr),
            ("l_da", lat_k.l_da, back.l_da),
            ("l_dr", lat_k.l_dr, back.l_dr),
            ("n_da", lat_k.n_da, back.n_da),
            ("n_dr", lat_k.n_dr, back.n_dr),
        ] {
            assert_close(name, a, b);
        }
    }
}

#[test]
fn english_file_is_converted_to_si_on_load() {
    let english = english_table();
    let si = si_table();
    // The two sources describe the same airplane: every SI quantity within 0.5%.
    for (name, a, b) in [
        ("u0", english.condition.u0, si.condition.u0),
        ("rho", english.condition.rho, si.condition.rho),
        ("mass", english.condition.mass, si.condition.mass),
        ("iy", english.longitudinal.iy, si.longitudinal.iy),
        ("s_ref", english.condition.s_ref, si.condition.s_ref),
        (
            "z_w_dot",
            english.longitudinal.derivatives.z_w_dot,
            si.longitudinal.derivatives.z_w_dot,
        ),
        (
            "m_q",
            english.longitudinal.derivatives.m_q,
            si.longitudinal.derivatives.m_q,
        ),
        (
            "m_w_dot",
            english.longitudinal.derivatives.m_w_dot,
            si.longitudinal.derivatives.m_w_dot,
        ),
    ] {
        let relative = ((a - b) / b).abs();
        println!("{name}: English→SI {a:.6e}, SI file {b:.6e}, relative {relative:.2e}");
        assert!(relative < 5e-3, "{name}: {a} vs {b}");
    }
    assert!(english.lateral.is_none());
    assert!(english.lateral_model().is_none());
}

#[test]
fn one_loader_tells_the_kinds_apart() {
    match Model::from_toml_str(shipped::B747_ETKIN_M08_40KFT, "etkin").unwrap() {
        Model::Linear(table) => assert_eq!(*table, si_table()),
        _ => panic!("a derivative table loaded as another kind"),
    }
    match Model::from_toml_str(shipped::B747, "b747").unwrap() {
        Model::Vehicle(AnyVehicle::Coefficients(v)) => assert!(v.file.name.contains("747")),
        _ => panic!("an aircraft loaded as another kind"),
    }
    match Model::from_toml_str(shipped::F16, "f16").unwrap() {
        Model::Vehicle(vehicle) => assert_eq!(vehicle.kind().name, "f16"),
        _ => panic!("the F-16 loaded as another kind"),
    }
    assert_eq!(Kind::named("derivatives").unwrap().holds, Holds::Linear);
    assert_eq!(Kind::named("f16").unwrap().holds, Holds::Vehicle);
    assert!(Kind::named("no-such-kind").is_none());
}

#[test]
fn si_table_has_controls_in_both_models() {
    let table = si_table();
    let StateSpace { b, .. } = table.longitudinal_model();
    let b = b.unwrap();
    let m = table.condition.mass;
    // XδT = 0.3 m g enters u̇ as 0.3 g.
    assert!((b[(0, 1)] - 0.3 * 9.81).abs() < 1e-12);
    // Zδe/(m − Zẇ).
    let expected = -0.3648 * table.condition.dynamic_pressure() * table.condition.s_ref
        / (m - table.longitudinal.derivatives.z_w_dot);
    assert!(((b[(1, 0)] - expected) / expected).abs() < 1e-12);
    let lateral = table.lateral_model().unwrap();
    assert!(lateral.b.is_some());
    // Rows of the kinematic states have no control input.
    assert_eq!(b.row(3).iter().copied().collect::<Vec<_>>(), vec![0.0, 0.0]);
}
