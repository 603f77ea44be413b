//! Trim, exact linearization in body and stability axes, and the modes of the
//! coefficient-form 747, against the hand-written closed-form stability
//! derivatives and against the derivative-table 747 of the other source.

use flightgen::aircraft::Aircraft;
use flightgen::derivatives::{DerivativeTable, StateSpace};
use flightgen::generated::{aircraft_air_data, aircraft_xdot};
use flightgen::linearize::{
    linearize, stability_transform, stability_transform_inverse, Axes, Linearization,
};
use flightgen::modes::{lateral_modes, longitudinal_modes, Mode};
use flightgen::trim::{trim, TrimError, TrimPoint, TrimRequest, RESIDUAL_TOLERANCE};
use flightgen_tests::reference::stability_derivatives::{
    stability_derivatives, TrimPoint as RefPoint,
};
use flightgen_tests::repo_root;
use nalgebra::{Matrix4, SMatrix, Vector3};

fn b747() -> Aircraft {
    Aircraft::load(repo_root().join("core/aircraft/b747.toml")).expect("b747.toml loads")
}

fn default_request(aircraft: &Aircraft) -> TrimRequest {
    let condition = aircraft.flight_condition;
    TrimRequest {
        speed: condition.true_airspeed(),
        altitude: condition.altitude,
        gamma: condition.gamma,
    }
}

fn reference_point(t: &TrimPoint) -> RefPoint {
    RefPoint {
        speed: t.request.speed,
        alpha: t.alpha,
        theta: t.theta,
        elevator: t.elevator,
        throttle: t.throttle,
        altitude: t.request.altitude,
    }
}

/// Air-data output `label` of the generated kernel at the trim point.
fn air_data(aircraft: &Aircraft, t: &TrimPoint, label: &str) -> f64 {
    use flightgen::generated::aircraft_air_data::Y_ROW_LABELS;
    let mut y = [0.0; 22];
    aircraft_air_data(&t.state, &t.controls, &aircraft.params(), &mut y);
    let index = Y_ROW_LABELS.iter().position(|l| *l == label).expect(label);
    y[index]
}

/// Conditions to hold the linearization to: the default (condition 9, level),
/// a slower, lower one, and a climb and a descent.
fn conditions(aircraft: &Aircraft) -> Vec<TrimRequest> {
    let level = default_request(aircraft);
    vec![
        level,
        TrimRequest {
            speed: 160.0,
            altitude: 6_096.0,
            gamma: 0.0,
        },
        TrimRequest {
            gamma: 2.0_f64.to_radians(),
            ..level
        },
        TrimRequest {
            speed: 200.0,
            altitude: 9_000.0,
            gamma: -3.0_f64.to_radians(),
        },
    ]
}

#[test]
fn trim_at_condition_9_converges_and_reproduces_the_published_lift_coefficient() {
    let aircraft = b747();
    let t = trim(&aircraft, &default_request(&aircraft)).expect("condition 9 trims");
    assert!(t.residual <= RESIDUAL_TOLERANCE, "residual {}", t.residual);
    assert!(t.iterations <= 6, "{} Newton iterations", t.iterations);
    assert_eq!(t.theta, t.alpha + t.request.gamma);
    // Caughey Table 5.3, condition 9: CL = 0.66 at 40,000 ft, M 0.8, 636,636 lbf.
    let lift = air_data(&aircraft, &t, "CL");
    assert!(
        (lift - 0.66).abs() <= 0.01 * 0.66,
        "trim CL {lift} is not within 1% of 0.66"
    );
    // The residual is measured independently of the solver: the full ẋ.
    let mut xdot = [0.0; 12];
    aircraft_xdot(&t.state, &t.controls, &aircraft.params(), &mut xdot);
    for (i, value) in xdot.iter().enumerate().take(9) {
        assert!(value.abs() <= RESIDUAL_TOLERANCE, "ẋ[{i}] = {value}");
    }
}

#[test]
fn climbing_trim_flies_the_requested_flight_path() {
    let aircraft = b747();
    for request in conditions(&aircraft) {
        let t = trim(&aircraft, &request).expect("trims");
        let mut xdot = [0.0; 12];
        aircraft_xdot(&t.state, &t.controls, &aircraft.params(), &mut xdot);
        // ż_d = −V sin γ and ẋ_N = V cos γ: the velocity is along the path.
        let (sin_gamma, cos_gamma) = request.gamma.sin_cos();
        assert!((xdot[11] + request.speed * sin_gamma).abs() <= 1e-9 * request.speed);
        assert!((xdot[9] - request.speed * cos_gamma).abs() <= 1e-9 * request.speed);
        assert!(t.residual <= RESIDUAL_TOLERANCE);
    }
}

/// (case, request, the error expected, a phrase the message must carry)
type ImpossibleTrim = (
    &'static str,
    TrimRequest,
    fn(&TrimError) -> bool,
    &'static str,
);

#[test]
fn impossible_trims_say_why() {
    let aircraft = b747();
    let level = default_request(&aircraft);
    let cases: Vec<ImpossibleTrim> = vec![
        (
            "too slow: beyond stall",
            TrimRequest {
                speed: 90.0,
                ..level
            },
            |e| matches!(e, TrimError::AlphaOutOfRange { alpha, range } if alpha > &range.1),
            "stall",
        ),
        (
            "too steep a climb",
            TrimRequest {
                gamma: 12.0_f64.to_radians(),
                ..level
            },
            |e| matches!(e, TrimError::ThrottleOutOfRange { throttle, .. } if *throttle > 1.0),
            "not enough thrust",
        ),
        (
            "too steep a descent",
            TrimRequest {
                gamma: -10.0_f64.to_radians(),
                ..level
            },
            |e| matches!(e, TrimError::ThrottleOutOfRange { throttle, .. } if *throttle < 0.0),
            "too steep a descent",
        ),
        (
            "NaN speed",
            TrimRequest {
                speed: f64::NAN,
                ..level
            },
            |e| matches!(e, TrimError::NonFinite { field: "speed", .. }),
            "must be a finite number",
        ),
        (
            "negative speed",
            TrimRequest {
                speed: -10.0,
                ..level
            },
            |e| matches!(e, TrimError::SpeedNotPositive(_)),
            "not positive",
        ),
        (
            "above the atmosphere model",
            TrimRequest {
                altitude: 40_000.0,
                ..level
            },
            |e| matches!(e, TrimError::AltitudeOutOfRange(_)),
            "standard atmosphere",
        ),
        (
            "vertical flight path",
            TrimRequest {
                gamma: 90.0_f64.to_radians(),
                ..level
            },
            |e| matches!(e, TrimError::GammaOutOfRange(_)),
            "-90°",
        ),
    ];
    for (name, request, expected, phrase) in cases {
        match trim(&aircraft, &request) {
            Ok(t) => panic!("{name}: trimmed at {t:?}"),
            Err(error) => {
                assert!(expected(&error), "{name}: wrong error {error:?}");
                let message = error.to_string();
                assert!(message.contains(phrase), "{name}: {message}");
            }
        }
    }
}

/// Entrywise: |a − b| ≤ tol·|b|, except that where the reference entry is
/// (near) zero the difference is measured against the largest entry of its
/// row, since an exact zero has no relative error.
fn assert_matrices_close<const R: usize, const C: usize>(
    what: &str,
    actual: &SMatrix<f64, R, C>,
    expected: &SMatrix<f64, R, C>,
    tolerance: f64,
) {
    for i in 0..R {
        let row_scale = (0..C).map(|j| expected[(i, j)].abs()).fold(0.0, f64::max);
        for j in 0..C {
            let (a, b) = (actual[(i, j)], expected[(i, j)]);
            let scale = b.abs().max(row_scale * 1e-3);
            assert!(
                (a - b).abs() <= tolerance * scale,
                "{what}[{i},{j}]: {a:e} vs reference {b:e}"
            );
        }
    }
}

#[test]
fn stability_axis_linearization_equals_the_closed_form_derivatives() {
    // The bar: automatic differentiation and the textbook relations
    // agree to 1e-9 relative at trim.
    let aircraft = b747();
    let params = aircraft.params();
    for request in conditions(&aircraft) {
        let t = trim(&aircraft, &request).expect("trims");
        let exact = linearize(&aircraft, &t, Axes::Stability);
        let table = stability_derivatives(&params, &reference_point(&t));
        let (long, lat) = (table.longitudinal_model(), table.lateral_model().unwrap());
        assert_matrices_close("A_long", &exact.longitudinal().a, &long.a, 1e-9);
        assert_matrices_close(
            "B_long",
            &exact.longitudinal().b.unwrap(),
            &long.b.unwrap(),
            1e-9,
        );
        assert_matrices_close("A_lat", &exact.lateral().a, &lat.a, 1e-9);
        assert_matrices_close("B_lat", &exact.lateral().b.unwrap(), &lat.b.unwrap(), 1e-9);
    }
}

/// Entries below 1e-12 of their row's largest are rounding noise, printed as
/// 0 so that the snapshot does not churn on the last bit.
fn format_rows<const C: usize>(rows: &SMatrix<f64, 4, C>) -> String {
    let mut text = String::new();
    for i in 0..4 {
        let scale = rows.row(i).amax();
        let row: Vec<String> = (0..C)
            .map(|j| {
                let value = rows[(i, j)];
                let shown = if value.abs() <= 1e-12 * scale {
                    0.0
                } else {
                    value
                };
                format!("{shown:>15.8e}")
            })
            .collect();
        text += &format!("  {}\n", row.join(" "));
    }
    text
}

fn format_state_space(title: &str, model: &StateSpace) -> String {
    let mut text = format!("{title}\nA =\n{}", format_rows(&model.a));
    if let Some(b) = model.b {
        text += &format!("B =\n{}", format_rows(&b));
    }
    text
}

#[test]
fn snapshot_of_the_condition_9_linear_model_both_ways() {
    let aircraft = b747();
    let params = aircraft.params();
    let t = trim(&aircraft, &default_request(&aircraft)).unwrap();
    let exact = linearize(&aircraft, &t, Axes::Stability);
    let table = stability_derivatives(&params, &reference_point(&t));
    let text = [
        format!(
            "trim: alpha = {:.8e} rad, elevator = {:.8e} rad, throttle = {:.8e}\n",
            t.alpha, t.elevator, t.throttle
        ),
        format_state_space(
            "longitudinal (u, w, q, theta), automatic differentiation",
            &exact.longitudinal(),
        ),
        format_state_space(
            "longitudinal, closed-form derivatives",
            &table.longitudinal_model(),
        ),
        format_state_space(
            "lateral (v, p, r, phi), automatic differentiation",
            &exact.lateral(),
        ),
        format_state_space(
            "lateral, closed-form derivatives",
            &table.lateral_model().unwrap(),
        ),
    ]
    .join("\n");
    insta::assert_snapshot!("b747_condition_9_linear_model", text);
}

#[test]
fn longitudinal_and_lateral_blocks_decouple_at_a_symmetric_trim() {
    let aircraft = b747();
    for request in conditions(&aircraft) {
        let t = trim(&aircraft, &request).unwrap();
        for axes in [Axes::Body, Axes::Stability] {
            let model: Linearization = linearize(&aircraft, &t, axes);
            let largest = model.a.amax().max(model.b.amax());
            assert!(
                model.coupling() <= 1e-14 * largest,
                "{axes:?}: coupling {:e} of {largest:e}",
                model.coupling()
            );
        }
    }
}

#[test]
fn stability_transform_is_inverted_exactly_and_aligns_x_with_the_velocity() {
    let aircraft = b747();
    for request in conditions(&aircraft) {
        let t = trim(&aircraft, &request).unwrap();
        let h = stability_transform(t.alpha, request.gamma);
        let h_inv = stability_transform_inverse(t.alpha, request.gamma);
        let identity = SMatrix::<f64, 12, 12>::identity();
        assert!((h * h_inv - identity).amax() <= 1e-15);
        let velocity =
            h.fixed_view::<3, 3>(0, 0) * Vector3::new(t.state[0], t.state[1], t.state[2]);
        assert!((velocity - Vector3::new(request.speed, 0.0, 0.0)).amax() <= 1e-12 * request.speed);
        // A similarity transform keeps the eigenvalues. The 4×4 blocks are
        // compared: the 12×12 has a triple zero root (ψ, x_N, y_E) whose
        // neighbours are ill-conditioned.
        let body = linearize(&aircraft, &t, Axes::Body);
        let stability = linearize(&aircraft, &t, Axes::Stability);
        for (b, s) in [
            (body.longitudinal().a, stability.longitudinal().a),
            (body.lateral().a, stability.lateral().a),
        ] {
            let mut body_roots = b.complex_eigenvalues().as_slice().to_vec();
            let mut stability_roots = s.complex_eigenvalues().as_slice().to_vec();
            let key = |z: &nalgebra::Complex<f64>| (z.re, z.im);
            body_roots.sort_by(|x, y| key(x).partial_cmp(&key(y)).unwrap());
            stability_roots.sort_by(|x, y| key(x).partial_cmp(&key(y)).unwrap());
            for (x, y) in body_roots.iter().zip(&stability_roots) {
                assert!((x - y).norm() <= 1e-9 * y.norm().max(1e-3), "{x} vs {y}");
            }
        }
    }
}

#[test]
fn body_axis_linearization_matches_finite_differences_of_the_kernel() {
    let aircraft = b747();
    let params = aircraft.params();
    let t = trim(&aircraft, &default_request(&aircraft)).unwrap();
    let exact = linearize(&aircraft, &t, Axes::Body);
    let f = |x: &[f64; 12], u: &[f64; 4]| {
        let mut xdot = [0.0; 12];
        aircraft_xdot(x, u, &params, &mut xdot);
        xdot
    };
    // Central differences with a step of 1e-6 of each variable's scale: the
    // truncation and rounding errors are both near 1e-9 relative, well inside
    // the 1e-6 tolerance.
    let scales = [
        236.0, 236.0, 236.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1000.0,
    ];
    for j in 0..12 {
        let h = 1e-6 * scales[j];
        let (mut plus, mut minus) = (t.state, t.state);
        plus[j] += h;
        minus[j] -= h;
        let (fp, fm) = (f(&plus, &t.controls), f(&minus, &t.controls));
        for i in 0..12 {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            let a = exact.a[(i, j)];
            let scale = a.abs().max(exact.a.row(i).amax() * 1e-3).max(1e-12);
            assert!(
                (fd - a).abs() <= 1e-6 * scale,
                "A[{i},{j}]: {a:e} vs fd {fd:e}"
            );
        }
    }
}

fn modes_of(longitudinal: &Matrix4<f64>, lateral: &Matrix4<f64>) -> Vec<Mode> {
    let long = longitudinal_modes(longitudinal).expect("longitudinal modes");
    let lat = lateral_modes(lateral).expect("lateral modes");
    long.short_period
        .modes()
        .iter()
        .chain(long.phugoid.modes())
        .chain([&lat.roll_subsidence, &lat.spiral])
        .chain(lat.dutch_roll.modes())
        .copied()
        .collect()
}

#[test]
fn coefficient_form_and_derivative_table_747_have_the_same_modes() {
    // Two sources for one aircraft: Caughey's condition-9 coefficients (trimmed
    // and linearized here) and Etkin's dimensional derivatives at M 0.8,
    // 40,000 ft. They differ by a few per cent: Etkin's C_D is 0.043 against
    // Caughey's 0.0415, his density is 0.3045 against the 1976 atmosphere's
    // 0.3016 kg/m³, and only the coefficient file has Mach derivatives.
    let aircraft = b747();
    let t = trim(&aircraft, &default_request(&aircraft)).unwrap();
    let exact = linearize(&aircraft, &t, Axes::Stability);
    let table = DerivativeTable::load(repo_root().join("core/aircraft/b747-etkin-m08-40kft.toml"))
        .expect("Etkin table loads");
    let ours = modes_of(&exact.longitudinal().a, &exact.lateral().a);
    let etkin = modes_of(
        &table.longitudinal_model().a,
        &table.lateral_model().unwrap().a,
    );
    assert_eq!(ours.len(), 5);
    for (a, b) in ours.iter().zip(&etkin) {
        assert_eq!(a.kind, b.kind);
        let frequency_error = (a.natural_frequency / b.natural_frequency - 1.0).abs();
        assert!(
            frequency_error <= 0.05,
            "{:?}: ωn {} vs {}",
            a.kind,
            a.natural_frequency,
            b.natural_frequency
        );
        // The phugoid's damping goes nearly as C_D/C_L, which is where the
        // sources differ most (about 5% in C_D/C_L, more with the Mach terms).
        let damping_tolerance = if a.kind == flightgen::modes::ModeKind::Phugoid {
            0.15
        } else {
            0.05
        };
        let damping_error = (a.damping_ratio / b.damping_ratio - 1.0).abs();
        assert!(
            damping_error <= damping_tolerance,
            "{:?}: ζ {} vs {}",
            a.kind,
            a.damping_ratio,
            b.damping_ratio
        );
    }
}
