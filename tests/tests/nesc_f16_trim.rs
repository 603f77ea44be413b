//! The NESC F-16 (`core/aircraft/nesc-f16.toml`) trimmed by the library's
//! general trim at the conditions of NESC check cases 11 and 12, against the
//! F-16 README's Table 11 and the published simulators' initial states, and
//! its modes at the case-11 trim.
//!
//! Sources (nasa/simupy-flight @ 70754e6): F16_package/README/README.html
//! Table 11; Atmospheric_checkcases/Atmos_11_…, Atmos_12_… (the t = 0 rows of
//! tests/data/nesc/Atmos_1{1,2}_*/Atmos_1{1,2}_sim_0{2,4,5}.csv).

use flightgen::aircraft::{shipped, NescF16Aircraft};
use flightgen::linearize::{LATERAL_STATES, LONGITUDINAL_STATES};
use flightgen::modes::{lateral_modes, longitudinal_modes, ModePair};
use flightgen::trim::steady::{trim_steady, SteadyRequest, SteadyTrim};
use flightgen::trim::RESIDUAL_TOLERANCE;
use flightgen::vehicle::{ControlRole, NescF16Vehicle, Vehicle};
use nalgebra::{Matrix4, SMatrix};

const FOOT: f64 = 0.3048;
/// F16_control.dml with SAS and autopilot off: elevator = −25° × stick (+ aft).
const STICK_ELEVATOR_DEG: f64 = -25.0;
/// WGS-84 semi-major axis (m) and rotation rate (rad/s).
const EARTH_RADIUS: f64 = 6_378_137.0;
const EARTH_RATE: f64 = 7.292115e-5;
/// Both cases start at KFFA, 36.019167° N, flying north-east (V_N = V_E).
const LATITUDE_DEG: f64 = 36.019167;

type Trim = SteadyTrim<12, 4>;

fn vehicle() -> NescF16Vehicle {
    NescF16Vehicle::new(NescF16Aircraft::from_toml_str(shipped::NESC_F16, "nesc-f16.toml").unwrap())
}

fn level(vehicle: &NescF16Vehicle, speed: f64, altitude: f64) -> Trim {
    trim_steady(vehicle, &SteadyRequest::straight(speed, altitude, 0.0)).unwrap()
}

fn control(trim: &Trim, role: ControlRole) -> f64 {
    trim.controls[NescF16Vehicle::control(role)]
}

/// What the README's round, rotating Earth adds to the lift this flat Earth
/// needs, relative to the weight: the centripetal V²/R of flight along the
/// curved surface and the vertical Coriolis (Eötvös) term 2Ω V_E cos(latitude)
/// of flight with an eastward component V_E. To first order θ (= α in level
/// flight), the tail and the throttle follow the lift needed, so a flat trim
/// agrees with a round-Earth one to this share of each value.
fn round_earth_lift_share(speed: f64, east_speed: f64, g: f64) -> f64 {
    (speed * speed / EARTH_RADIUS + 2.0 * EARTH_RATE * east_speed * LATITUDE_DEG.to_radians().cos())
        / g
}

/// Check case 11: 10 013 ft MSL, 565.6854 ft/s true airspeed (V_N = V_E =
/// 400 ft/s), level, CG 25 % MAC: the file's default condition.
fn case_11(vehicle: &NescF16Vehicle) -> Trim {
    let condition = vehicle.file.flight_condition;
    let (speed, altitude) = (565.6854 * FOOT, 10_013.0 * FOOT);
    // The file's default condition is case 11, in m to the last digit it prints.
    assert!((condition.altitude / altitude - 1.0).abs() < 1e-15);
    assert!((condition.speed.unwrap() / speed - 1.0).abs() < 1e-15);
    assert_eq!(vehicle.file.mass.cg_pct_mac, 25.0);
    level(vehicle, speed, altitude)
}

#[test]
fn case_11_trim_matches_the_readme_table_11() {
    let vehicle = vehicle();
    let trim = case_11(&vehicle);
    assert!(trim.residual <= RESIDUAL_TOLERANCE, "{trim:?}");
    assert_eq!((trim.beta, trim.phi()), (0.0, 0.0));
    let theta = trim.theta().to_degrees();
    let tail = control(&trim, ControlRole::Elevator).to_degrees();
    let stick = 100.0 * tail / STICK_ELEVATOR_DEG;
    let throttle = 100.0 * control(&trim, ControlRole::Throttle);
    assert_eq!(control(&trim, ControlRole::Aileron), 0.0);
    assert_eq!(control(&trim, ControlRole::Rudder), 0.0);

    // Stick: half a unit of the README's last printed digit (12.96 %).
    assert!((stick - 12.96).abs() <= 0.005, "stick {stick} %");
    // θ, tail, throttle: the README trimmed on an oblate rotating Earth, not
    // on this flat one, so they agree to the share of the lift that Earth
    // changes (1.9e-3), not to half a printed unit.
    let share = round_earth_lift_share(565.6854 * FOOT, 400.0 * FOOT, vehicle.gravity());
    assert!((share - 1.9e-3).abs() < 0.05e-3, "share {share}");
    for (name, value, printed) in [
        ("θ (deg)", theta, 2.6538),
        ("tail (deg)", tail, -3.2410),
        ("throttle = PLA (%)", throttle, 13.9019),
    ] {
        let off = (value - printed).abs() / printed.abs();
        assert!(
            off <= share,
            "{name}: {value} against {printed}: {off:.2e} of it"
        );
    }

    // The interim Newton solve of the same flat-Earth equations in derive/
    // (three unknowns, β and the lateral controls held at zero; removed with
    // this trim, docs/daveml.md) printed these: the general trim's six
    // unknowns reach the same root, to every digit it printed.
    for (name, value, printed, half_unit) in [
        ("stick (%)", stick, 12.9647, 5e-5),
        ("θ (deg)", theta, 2.65422, 5e-6),
        ("tail (deg)", tail, -3.24118, 5e-6),
        ("throttle (%)", throttle, 13.90124, 5e-6),
    ] {
        assert!(
            (value - printed).abs() <= half_unit,
            "{name}: {value}, the interim solve printed {printed}"
        );
    }
}

#[test]
fn case_12_trims_supersonic_inside_the_limits() {
    let vehicle = vehicle();
    // 30 013 ft, V_N = V_E = 1414.21356237 ft/s: 2000 ft/s true airspeed.
    let east = 1414.21356237 * FOOT;
    let speed = east * std::f64::consts::SQRT_2;
    let trim = level(&vehicle, speed, 30_013.0 * FOOT);
    assert!(trim.residual <= RESIDUAL_TOLERANCE, "{trim:?}");
    // The same US 1976 atmosphere: every published simulator's Mach at
    // t = 0 (2.010451, 2.010467, 2.010469) rounds to 2.0105.
    let mach = vehicle.mach(&trim.state, &trim.controls);
    assert!((mach - 2.0105).abs() <= 5e-5, "Mach {mach}");
    // trim_steady refuses a control outside its travel; the throttle is
    // below its stop, so the trim does not ride a limit.
    let throttle = control(&trim, ControlRole::Throttle);
    assert!(throttle < 1.0, "throttle {throttle}");
    let theta = trim.theta().to_degrees();
    println!(
        "case 12: θ {theta:.4}°, elevator {:.4}°, throttle {:.5}, α {:.4}°",
        control(&trim, ControlRole::Elevator).to_degrees(),
        throttle,
        trim.alpha.to_degrees()
    );
    // The round, rotating Earth needs less lift than this flat one (both
    // terms are positive flying east, 1.1e-2 of the weight here) and lift
    // grows with α, so each published round-Earth start lies below the
    // flat trim: sim_02 −0.7366°, sim_04 and sim_05 −0.7416°.
    assert!(round_earth_lift_share(speed, east, vehicle.gravity()) > 0.0);
    for published in [-0.736595403, -0.741575148285, -0.7415762204654732] {
        assert!(published < theta, "θ {theta}° against {published}°");
    }
}

fn block(a: &SMatrix<f64, 12, 12>, states: &[usize; 4]) -> Matrix4<f64> {
    Matrix4::from_fn(|i, j| a[(states[i], states[j])])
}

#[test]
fn case_11_modes_are_labelled_and_the_short_period_is_a_stable_pair() {
    let vehicle = vehicle();
    let trim = case_11(&vehicle);
    let (_, a, _) = vehicle.jacobians(&trim.state, &trim.controls);
    let longitudinal = longitudinal_modes(&block(&a, &LONGITUDINAL_STATES)).unwrap();
    let ModePair::Oscillatory(short) = longitudinal.short_period else {
        panic!("the short period split: {longitudinal:?}");
    };
    let ModePair::Oscillatory(phugoid) = longitudinal.phugoid else {
        panic!("the phugoid split: {longitudinal:?}");
    };
    // CG 25 % MAC is ahead of the neutral point: both pairs are damped.
    assert!(
        short.eigenvalue.re < 0.0 && short.damping_ratio > 0.0,
        "{short:?}"
    );
    assert!(phugoid.eigenvalue.re < 0.0, "{phugoid:?}");
    assert!(
        short.natural_frequency > 10.0 * phugoid.natural_frequency,
        "short period {short:?}, phugoid {phugoid:?}"
    );
    let lateral = lateral_modes(&block(&a, &LATERAL_STATES)).unwrap();
    let ModePair::Oscillatory(dutch_roll) = lateral.dutch_roll else {
        panic!("the Dutch roll split: {lateral:?}");
    };
    // Weathercock stability (Cn0's slope in β, which a zero AD derivative of
    // |β| at β = 0 would drop) makes the Dutch roll a damped oscillation.
    assert!(dutch_roll.eigenvalue.re < 0.0, "{dutch_roll:?}");
    assert!(lateral.roll_subsidence.eigenvalue.re < -1.0, "{lateral:?}");
}

/// At the wings-level trim (β = 0, where the file's Cl0 and Cn0 have their
/// kink in |β|) every column of ∂ẋ/∂x is the state derivative's slope:
/// central differences of step 1e-6 of the state's scale, to 1e-5 of the
/// column's largest entry (the differences' truncation error across the
/// tables' linear cells is zero; their rounding is ~1e-10 of it).
#[test]
fn at_the_wings_level_trim_the_jacobian_is_the_slope_on_both_sides_of_zero_sideslip() {
    let vehicle = vehicle();
    let trim = case_11(&vehicle);
    assert_eq!(trim.state[1], 0.0, "β = 0: v = 0 exactly");
    let (_, a, _) = vehicle.jacobians(&trim.state, &trim.controls);
    for column in 0..12 {
        let step = 1e-6 * trim.state[column].abs().max(1.0);
        let shifted = |delta: f64| {
            let mut x = trim.state;
            x[column] += delta;
            vehicle.xdot(&x, &trim.controls)
        };
        let (plus, minus) = (shifted(step), shifted(-step));
        let scale = (0..12)
            .map(|row| a[(row, column)].abs())
            .fold(1e-9, f64::max);
        for row in 0..12 {
            let difference = (plus[row] - minus[row]) / (2.0 * step);
            assert!(
                (a[(row, column)] - difference).abs() <= 1e-5 * scale,
                "∂ẋ[{row}]/∂x[{column}]: kernel {}, central differences {difference}",
                a[(row, column)]
            );
        }
    }
}

#[test]
fn a_forward_centre_of_mass_needs_more_up_elevator() {
    // The model's moments are transferred from 35 % MAC to the centre of
    // mass: moving it forward adds nose-down moment, which the tail trims
    // with more trailing-edge-up elevator.
    let mut forward = vehicle();
    forward.set_param("cg", 20.0).unwrap();
    let aft = vehicle();
    let (speed, altitude) = (565.6854 * FOOT, 10_013.0 * FOOT);
    let elevator = |v: &NescF16Vehicle| control(&level(v, speed, altitude), ControlRole::Elevator);
    assert!(elevator(&forward) < elevator(&aft));
}
