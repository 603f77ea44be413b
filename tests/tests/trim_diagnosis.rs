//! A condition without a trim is explained in flight terms, and the
//! explanation is right: each claim ("too slow", "too high", "a lift
//! coefficient of 15") is checked against trims of the neighbouring
//! conditions or against published data, not against the diagnosis itself.

use flightgen::aircraft::{shipped, Aircraft};
use flightgen::trim::{trim, ThrustShortfall, TrimError, TrimRequest};

fn b747() -> Aircraft {
    Aircraft::from_toml_str(shipped::B747, "b747.toml").expect("the shipped 747 loads")
}

fn level(speed: f64, altitude: f64) -> TrimRequest {
    TrimRequest {
        speed,
        altitude,
        gamma: 0.0,
    }
}

/// The speeds (m/s, every 2 m/s in `range`) at which the 747 trims at `altitude`.
fn trimmed_speeds(aircraft: &Aircraft, altitude: f64, range: (u32, u32)) -> Vec<f64> {
    (range.0..=range.1)
        .step_by(2)
        .map(f64::from)
        .filter(|&v| trim(aircraft, &level(v, altitude)).is_ok())
        .collect()
}

fn throttle_error(
    aircraft: &Aircraft,
    request: &TrimRequest,
) -> (f64, f64, (f64, f64), ThrustShortfall) {
    match trim(aircraft, request) {
        Err(TrimError::ThrottleOutOfRange {
            throttle,
            thrust,
            thrust_range,
            shortfall,
            ..
        }) => (throttle, thrust, thrust_range, shortfall),
        other => panic!("{request:?}: expected a throttle limit, got {other:?}"),
    }
}

#[test]
fn thin_air_needs_more_lift_than_the_model_gives() {
    let aircraft = b747();
    let request = level(200.0, 30_000.0);
    let error = trim(&aircraft, &request).expect_err("no trim at 200 m/s, 30 km");
    let TrimError::LiftOutOfReach {
        lift_coefficient,
        available,
        dynamic_pressure,
        ..
    } = error
    else {
        panic!("expected a lift limit, got {error:?}");
    };
    // U.S. Standard Atmosphere 1976, 30,000 m geometric: ρ = 1.8410e-2 kg/m³
    // (table value, 5 digits), so q̄ = ½ρV² to 1e-4.
    let qbar = 0.5 * 1.8410e-2 * 200.0_f64.powi(2);
    assert!(
        (dynamic_pressure - qbar).abs() <= 1e-4 * qbar,
        "q̄ {dynamic_pressure}"
    );
    let weight = aircraft.mass.mass * aircraft.g;
    let needed = weight / (dynamic_pressure * aircraft.geometry.s_ref);
    assert!((lift_coefficient - needed).abs() <= 1e-12 * needed);
    assert!(
        lift_coefficient > available.1,
        "{lift_coefficient} vs {available:?}"
    );
    let message = error.to_string();
    assert!(
        message.contains("lift coefficient") && message.contains("fly faster or lower"),
        "{message}"
    );
}

/// At `altitude`, the speed `from` (m/s) has no trim for want of thrust,
/// the diagnosis says `expected`, and it is right: speeds in `trims` include
/// one that trims, speeds in `none` (the other way) include none. Returns
/// the message.
fn assert_way_out(
    altitude: f64,
    from: f64,
    expected: ThrustShortfall,
    trims: (u32, u32),
    none: (u32, u32),
) -> String {
    let aircraft = b747();
    let request = level(from, altitude);
    let (throttle, thrust, thrust_range, shortfall) = throttle_error(&aircraft, &request);
    assert_eq!(shortfall, expected, "{request:?}");
    // Thrust is linear in throttle: needed = δT × full thrust, to round-off.
    assert!((thrust - throttle * thrust_range.1).abs() <= 1e-12 * thrust);
    assert!(thrust > thrust_range.1);
    assert!(!trimmed_speeds(&aircraft, altitude, trims).is_empty());
    assert!(trimmed_speeds(&aircraft, altitude, none).is_empty());
    trim(&aircraft, &request).unwrap_err().to_string()
}

#[test]
fn slow_and_high_is_too_slow_not_too_fast() {
    // The sweep row the issue quotes: 150 m/s at 12 km.
    let message = assert_way_out(
        12_000.0,
        150.0,
        ThrustShortfall::TooSlow,
        (152, 300),
        (80, 148),
    );
    assert!(
        message.contains("too slow") && message.contains("kN"),
        "{message}"
    );
}

#[test]
fn fast_is_too_fast_when_slower_trims() {
    let message = assert_way_out(
        12_192.0,
        400.0,
        ThrustShortfall::TooFast,
        (200, 398),
        (402, 500),
    );
    assert!(message.contains("too fast"), "{message}");
}

#[test]
fn too_high_when_no_speed_trims_at_that_altitude() {
    let aircraft = b747();
    let request = level(300.0, 18_000.0);
    let (_, _, _, shortfall) = throttle_error(&aircraft, &request);
    assert_eq!(shortfall, ThrustShortfall::TooHigh);
    assert!(trimmed_speeds(&aircraft, 18_000.0, (100, 500)).is_empty());
}

#[test]
fn a_steep_climb_is_the_climb_when_level_flight_trims() {
    let aircraft = b747();
    let climb = TrimRequest {
        gamma: 12.0_f64.to_radians(),
        ..level(236.0, 12_192.0)
    };
    let (_, _, _, shortfall) = throttle_error(&aircraft, &climb);
    assert_eq!(shortfall, ThrustShortfall::ClimbTooSteep);
    assert!(trim(&aircraft, &level(236.0, 12_192.0)).is_ok());
}

#[test]
fn beyond_stall_gives_the_lift_needed_and_the_lift_at_alpha_max() {
    let aircraft = b747();
    let error = trim(&aircraft, &level(60.0, 12_192.0)).expect_err("beyond stall");
    let TrimError::AlphaOutOfRange {
        alpha,
        range,
        lift_coefficient,
        lift_at_limit,
    } = error
    else {
        panic!("expected an α limit, got {error:?}");
    };
    assert!(alpha > range.1);
    // CL is linear in α with slope c_lift_alpha (same elevator and Mach).
    let slope = (lift_coefficient - lift_at_limit) / (alpha - range.1);
    assert!((slope - aircraft.aero.c_lift_alpha).abs() <= 1e-9 * slope.abs());
}
