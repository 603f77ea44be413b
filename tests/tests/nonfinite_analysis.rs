//! Non-finite numbers: the generated kernels never panic and NaN in gives
//! NaN out (structurally: exactly the outputs that depend on the NaN input
//! become NaN, every other output keeps its bits); the analysis functions
//! (trim, linearization, modes) turn NaN or infinite inputs into errors, and
//! their numeric helpers return NaN rather than hanging or dropping the NaN.

#![allow(clippy::needless_range_loop)] // r and c index a pattern and two arrays at once

use flightgen::aircraft::{shipped, Aircraft};
use flightgen::generated::{aircraft_fused, rigid_body_fused};
use flightgen::linearize::{linearize, try_linearize, Axes, LinearizeError};
use flightgen::modes::{
    describe_mode, eigenvalues, lateral_modes, longitudinal_modes, mode_shape, ModeKind, ModesError,
};
use flightgen::trim::{trim, trim_with_limits, TrimError, TrimLimits, TrimPoint, TrimRequest};
use nalgebra::{Complex, Matrix4};
use std::sync::mpsc;
use std::time::Duration;

fn b747() -> Aircraft {
    Aircraft::from_toml_str(shipped::B747, "b747.toml").unwrap()
}

fn b747_trim() -> (Aircraft, TrimPoint) {
    let aircraft = b747();
    let request = TrimRequest {
        speed: aircraft.flight_condition.true_airspeed(),
        altitude: aircraft.flight_condition.altitude,
        gamma: 0.0,
    };
    let point = trim(&aircraft, &request).unwrap();
    (aircraft, point)
}

/// Runs `f` on another thread and fails the test if it takes longer than
/// 10 s (a hang, such as an eigen-solver that never converges on NaN).
fn within_10_s<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> T {
    let (send, receive) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = send.send(f());
    });
    receive
        .recv_timeout(Duration::from_secs(10))
        .expect("did not return within 10 s (or panicked)")
}

/// Whether CCS pattern (colind, row) has a structural nonzero at (r, c).
fn has_entry(colind: &[usize], row: &[usize], r: usize, c: usize) -> bool {
    row[colind[c]..colind[c + 1]].contains(&r)
}

// ------------------------------------------------------------------ kernels

/// The aircraft's fused kernel at the 747 trim: all outputs concatenated.
fn aircraft_outputs(x: &[f64; 12], u: &[f64; 4], p: &[f64; 44]) -> Vec<f64> {
    let mut xdot = [0.0; 12];
    let mut dx = [0.0; aircraft_fused::DXDOT_DX_NNZ];
    let mut du = [0.0; aircraft_fused::DXDOT_DU_NNZ];
    aircraft_fused::aircraft_fused(x, u, p, &mut xdot, &mut dx, &mut du);
    xdot.iter().chain(&dx).chain(&du).copied().collect()
}

/// Each output is NaN or keeps its bits: a NaN never turns into a different
/// finite number.
fn nan_or_unchanged(perturbed: &[f64], base: &[f64], what: &str) {
    for (k, (p, b)) in perturbed.iter().zip(base).enumerate() {
        assert!(
            p.is_nan() || p.to_bits() == b.to_bits(),
            "{what}: output {k} is {p}, was {b}"
        );
    }
}

#[test]
fn aircraft_kernel_nan_in_state_or_control_gives_nan_in_exactly_the_dependent_outputs() {
    use aircraft_fused::{DXDOT_DU_COLIND, DXDOT_DU_ROW, DXDOT_DX_COLIND, DXDOT_DX_ROW};
    let (aircraft, point) = b747_trim();
    let p = aircraft.params();
    let base = aircraft_outputs(&point.state, &point.controls, &p);
    assert!(base.iter().all(|v| v.is_finite()));
    for c in 0..12 {
        let mut x = point.state;
        x[c] = f64::NAN;
        let out = aircraft_outputs(&x, &point.controls, &p);
        nan_or_unchanged(&out, &base, &format!("x[{c}] = NaN"));
        // ẋ_r depends on x_c exactly where ∂ẋ/∂x has a structural entry.
        for r in 0..12 {
            let depends = has_entry(&DXDOT_DX_COLIND, &DXDOT_DX_ROW, r, c);
            assert_eq!(
                out[r].is_nan(),
                depends,
                "x[{c}] = NaN, xdot[{r}] = {}",
                out[r]
            );
        }
    }
    for c in 0..4 {
        let mut u = point.controls;
        u[c] = f64::NAN;
        let out = aircraft_outputs(&point.state, &u, &p);
        nan_or_unchanged(&out, &base, &format!("u[{c}] = NaN"));
        for r in 0..12 {
            let depends = has_entry(&DXDOT_DU_COLIND, &DXDOT_DU_ROW, r, c);
            assert_eq!(
                out[r].is_nan(),
                depends,
                "u[{c}] = NaN, xdot[{r}] = {}",
                out[r]
            );
        }
    }
}

#[test]
fn aircraft_kernel_nan_or_infinite_parameters_never_panic_nor_give_wrong_finite_numbers() {
    let (aircraft, point) = b747_trim();
    let p = aircraft.params();
    let base = aircraft_outputs(&point.state, &point.controls, &p);
    for i in 0..44 {
        let mut bad = p;
        bad[i] = f64::NAN;
        let out = aircraft_outputs(&point.state, &point.controls, &bad);
        nan_or_unchanged(&out, &base, &format!("p[{i}] = NaN"));
        // Every parameter enters ẋ somewhere (none is unused).
        assert!(
            out[..12].iter().any(|v| v.is_nan()),
            "p[{i}] = NaN reaches no xdot"
        );
        bad[i] = f64::INFINITY;
        let _ = aircraft_outputs(&point.state, &point.controls, &bad); // no panic
    }
    let all_nan = aircraft_outputs(&[f64::NAN; 12], &[f64::NAN; 4], &[f64::NAN; 44]);
    nan_or_unchanged(&all_nan, &base, "everything NaN");
    assert!(all_nan[..12].iter().all(|v| v.is_nan()));
}

#[test]
fn rigid_body_kernel_nan_in_gives_nan_out_in_f64_and_f32() {
    use rigid_body_fused::{DXDOT_DU_NNZ, DXDOT_DX_COLIND, DXDOT_DX_NNZ, DXDOT_DX_ROW};
    let x: [f64; 12] = [
        200.0, 3.0, 10.0, 0.1, 0.05, -0.02, 0.1, 0.05, 1.0, 0.0, 0.0, -1000.0,
    ];
    let u = [1.0e4, -2.0e3, -3.0e5, 1.0e5, 2.0e5, -5.0e4];
    let p = [3.0e5, 9.81, 2.4e7, 4.5e7, 6.7e7, 1.3e6];
    for c in 0..12 {
        let mut bad = x;
        bad[c] = f64::NAN;
        let (mut xdot, mut dx, mut du) = ([0.0; 12], [0.0; DXDOT_DX_NNZ], [0.0; DXDOT_DU_NNZ]);
        rigid_body_fused::rigid_body_fused(&bad, &u, &p, &mut xdot, &mut dx, &mut du);
        for r in 0..12 {
            let depends = has_entry(&DXDOT_DX_COLIND, &DXDOT_DX_ROW, r, c);
            assert_eq!(xdot[r].is_nan(), depends, "x[{c}] = NaN, xdot[{r}]");
        }
        // The same in f32.
        let bad32 = bad.map(|v| v as f32);
        let (mut xdot32, mut dx32, mut du32) =
            ([0.0f32; 12], [0.0f32; DXDOT_DX_NNZ], [0.0f32; DXDOT_DU_NNZ]);
        rigid_body_fused::rigid_body_fused(
            &bad32,
            &u.map(|v| v as f32),
            &p.map(|v| v as f32),
            &mut xdot32,
            &mut dx32,
            &mut du32,
        );
        for r in 0..12 {
            assert_eq!(
                xdot32[r].is_nan(),
                xdot[r].is_nan(),
                "f32: x[{c}] = NaN, xdot[{r}]"
            );
        }
    }
}

// ------------------------------------------------------------------ trim

#[test]
fn trim_rejects_a_non_finite_parameter_naming_it() {
    let (aircraft, point) = b747_trim();
    let limits = TrimLimits {
        alpha: (aircraft.limits.alpha_min, aircraft.limits.alpha_max),
        elevator: (aircraft.limits.elevator_min, aircraft.limits.elevator_max),
        throttle: (aircraft.limits.throttle_min, aircraft.limits.throttle_max),
    };
    for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut bad = aircraft.clone();
        bad.mass.mass = value;
        let error = trim_with_limits(&bad, &limits, &point.request).unwrap_err();
        assert!(
            matches!(error, TrimError::NonFiniteParameter { index: 0, value: v } if v.to_bits() == value.to_bits()),
            "{error:?}"
        );
        assert_eq!(
            error.to_string(),
            format!(
                "aircraft parameter 0 (`mass`) is {value}; every parameter must be a finite number"
            )
        );
    }
    let mut nan_limit = limits;
    nan_limit.throttle.1 = f64::NAN;
    let error = trim_with_limits(&aircraft, &nan_limit, &point.request).unwrap_err();
    assert!(
        matches!(error, TrimError::NonFiniteLimit { field: "throttle_max", value } if value.is_nan())
    );
    assert_eq!(
        error.to_string(),
        "trim limit throttle_max is NaN; give a number"
    );
    // An infinite bound is no bound: the trim still succeeds.
    let mut open = limits;
    open.alpha = (f64::NEG_INFINITY, f64::INFINITY);
    assert!(trim_with_limits(&aircraft, &open, &point.request).is_ok());
}

#[test]
fn trim_rejects_every_non_finite_request_field() {
    let aircraft = b747();
    let good = TrimRequest {
        speed: 236.0,
        altitude: 12_192.0,
        gamma: 0.0,
    };
    for (field, edit) in [
        (
            "speed",
            (|r: &mut TrimRequest, v| r.speed = v) as fn(&mut TrimRequest, f64),
        ),
        ("altitude", |r, v| r.altitude = v),
        ("gamma", |r, v| r.gamma = v),
    ] {
        for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut request = good;
            edit(&mut request, value);
            let error = trim(&aircraft, &request).unwrap_err();
            assert!(
                matches!(error, TrimError::NonFinite { field: f, .. } if f == field),
                "{field} = {value}: {error}"
            );
            assert_eq!(
                error.to_string(),
                format!("{field} is {value}; it must be a finite number")
            );
        }
    }
}

// ------------------------------------------------------------------ linearization

#[test]
fn try_linearize_rejects_non_finite_inputs_and_models() {
    let (aircraft, point) = b747_trim();
    let p = &aircraft;
    assert!(try_linearize(p, &point, Axes::Stability).is_ok());

    let mut bad = point;
    bad.state[4] = f64::NAN;
    let error = try_linearize(p, &bad, Axes::Body).unwrap_err();
    assert!(matches!(
        error,
        LinearizeError::NonFiniteInput {
            what: "state",
            index: 4,
            ..
        }
    ));
    assert_eq!(
        error.to_string(),
        "cannot linearize: state 4 is NaN; every input must be a finite number"
    );
    // linearize itself follows the kernels: no panic, NaN entries.
    let model = linearize(p, &bad, Axes::Body);
    assert!(model.a.iter().any(|v| v.is_nan()));

    let mut bad = point;
    bad.controls[3] = f64::INFINITY;
    assert!(matches!(
        try_linearize(p, &bad, Axes::Body),
        Err(LinearizeError::NonFiniteInput {
            what: "control",
            index: 3,
            ..
        })
    ));
    // The last parameter, c_n_dr (AIRCRAFT_PARAM_NAMES[43]).
    let mut bad_aircraft = aircraft.clone();
    bad_aircraft.aero.c_n_dr = f64::NAN;
    assert!(matches!(
        try_linearize(&bad_aircraft, &point, Axes::Body),
        Err(LinearizeError::NonFiniteInput {
            what: "parameter",
            index: 43,
            ..
        })
    ));
    let mut bad = point;
    bad.alpha = f64::NAN;
    assert!(matches!(
        try_linearize(p, &bad, Axes::Stability),
        Err(LinearizeError::NonFiniteInput { what: "alpha", .. })
    ));

    // Finite inputs whose model overflows: u = 1e200 m/s squares to infinity
    // in the dynamic pressure.
    let mut absurd = point;
    absurd.state[0] = 1e200;
    assert_eq!(
        try_linearize(p, &absurd, Axes::Body).unwrap_err(),
        LinearizeError::NonFiniteModel
    );
}

// ------------------------------------------------------------------ modes

#[test]
fn modes_of_non_finite_matrices_are_errors() {
    let (aircraft, point) = b747_trim();
    let model = linearize(&aircraft, &point, Axes::Stability);
    let (long, lat) = (model.longitudinal().a, model.lateral().a);
    for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for (i, j) in [(0, 0), (1, 2), (3, 3)] {
            let mut a = long;
            a[(i, j)] = value;
            assert_eq!(
                within_10_s(move || longitudinal_modes(&a)),
                Err(ModesError::NotFinite)
            );
            let mut a = lat;
            a[(i, j)] = value;
            assert_eq!(
                within_10_s(move || lateral_modes(&a)),
                Err(ModesError::NotFinite)
            );
        }
    }
    assert_eq!(
        ModesError::NotFinite.to_string(),
        "the system matrix has a NaN or infinite entry"
    );
}

#[test]
fn eigenvalues_and_mode_shapes_of_nan_are_nan_not_a_hang() {
    let mut a = Matrix4::<f64>::identity();
    a[(1, 2)] = f64::NAN; // the Schur decomposition alone would report 1, 1, 1, 1
    let roots = within_10_s(move || eigenvalues(&a));
    assert!(
        roots.iter().all(|r| r.re.is_nan() && r.im.is_nan()),
        "{roots:?}"
    );

    // The SVD behind the mode shape never converges on NaN input.
    let shape = within_10_s(|| mode_shape(&Matrix4::identity(), Complex::new(f64::NAN, 0.0)));
    assert!(shape.magnitude.iter().all(|m| m.is_nan()));
    let shape = within_10_s(move || mode_shape(&a, Complex::new(1.0, 0.0)));
    assert!(shape.phase_deg.iter().all(|m| m.is_nan()));
    let mode = within_10_s(move || describe_mode(ModeKind::Phugoid, &a, Complex::new(-0.01, 0.1)));
    assert!(mode.shape.vector.iter().all(|c| c.re.is_nan()));
    // Finite input is untouched by the guard.
    let finite = eigenvalues(&Matrix4::from_diagonal(&nalgebra::Vector4::new(
        -1.0, -2.0, -3.0, -4.0,
    )));
    let mut re: Vec<f64> = finite.iter().map(|r| r.re).collect();
    re.sort_by(f64::total_cmp);
    assert_eq!(re, [-4.0, -3.0, -2.0, -1.0]);
}
