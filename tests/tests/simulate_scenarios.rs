//! Bad scenario files, each with its own error: the field, the line, the
//! kind of problem. And the simulation's stop on a non-finite state.

use std::path::{Path, PathBuf};

use flightgen::aircraft::AircraftFileErrorKind as Kind;
use flightgen::simulate::{simulate, Options, Scenario, SimulationError, StopReason};

fn scenarios() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../core/scenarios")
}

const BODY: &str = r#"kind = "scenario"
name = "test body"
duration = 1.0
output_interval = 0.1

[vehicle]
rigid_body = { mass = 1.0, g = 9.80665, ix = 1.0, iy = 2.0, iz = 2.5, ixz = 0.0 }

[initial]
state = { u = 0.0, v = 0.0, w = 0.0, p = 0.0, q = 0.0, r = 0.0, phi = 0.0, theta = 0.0, psi = 0.0, x_n = 0.0, y_e = 0.0, z_d = 0.0 }

[[input]]
channel = "M"
shape = "doublet"
start = 0.2
width = 0.1
amplitude = 1.0

[integrator]
method = "rk4"
step = 0.01
"#;

fn load(text: &str) -> Result<Scenario, flightgen::aircraft::AircraftFileError> {
    Scenario::from_toml_str(text, "test.toml", &scenarios())
}

#[test]
fn the_base_scenario_is_valid_and_runs() {
    let scenario = load(BODY).unwrap();
    let run = simulate(&scenario, &Options::default()).unwrap();
    assert_eq!(run.samples.len(), 11);
    // The pitch doublet of ±1 N·m for 0.1 s each on Iy = 2 kg·m² gives
    // q = 0.05 rad/s at its middle and 0 after it: with p = r = 0 nothing
    // else acts on q, and RK4 integrates a constant q̇ exactly (to rounding).
    let at = |t: f64| {
        run.samples
            .iter()
            .find(|s| (s.t - t).abs() < 1e-12)
            .unwrap()
            .state[4]
    };
    assert!((at(0.3) - 0.05).abs() < 1e-12, "q(0.3) = {}", at(0.3));
    assert!(at(0.5).abs() < 1e-12, "q(0.5) = {}", at(0.5));
}

/// (what to replace, with what, expected field, kind, expected line).
const CASES: &[(&str, &str, &str, Kind, Option<usize>)] = &[
    (
        "duration = 1.0",
        "duration = -1.0",
        "duration",
        Kind::NotPositive,
        Some(3),
    ),
    (
        "output_interval = 0.1",
        "output_interval = 0.3",
        "output_interval",
        Kind::InvalidValue,
        Some(4),
    ),
    (
        "output_interval = 0.1",
        "output_intervall = 0.1",
        "output_intervall",
        Kind::UnknownField,
        Some(4),
    ),
    (
        "mass = 1.0",
        "mass = 0.0",
        "vehicle.rigid_body.mass",
        Kind::NotPositive,
        Some(7),
    ),
    (
        "iz = 2.5",
        "iz = 3.5",
        "vehicle.rigid_body.iz",
        Kind::InertiaTriangle,
        Some(7),
    ),
    (
        "theta = 0.0",
        "theta = 1.5699",
        "initial.state.theta",
        Kind::InvalidValue,
        Some(10),
    ),
    (
        "p = 0.0, ",
        "",
        "initial.state.p",
        Kind::MissingField,
        Some(10),
    ),
    (
        "channel = \"M\"",
        "channel = \"de\"",
        "input[0].channel",
        Kind::InvalidValue,
        Some(13),
    ),
    (
        "shape = \"doublet\"",
        "shape = \"ramp\"",
        "input.shape",
        Kind::InvalidValue,
        Some(14),
    ),
    (
        "width = 0.1\n",
        "",
        "input[0].width",
        Kind::MissingField,
        Some(12),
    ),
    (
        "width = 0.1",
        "width = 0.0",
        "input[0].width",
        Kind::NotPositive,
        Some(16),
    ),
    (
        "start = 0.2",
        "start = 1.5",
        "input[0].start",
        Kind::InvalidValue,
        Some(15),
    ),
    (
        "step = 0.01",
        "step = 0.5",
        "integrator.step",
        Kind::InvalidValue,
        Some(21),
    ),
    (
        "step = 0.01",
        "rtol = 1e-9",
        "integrator.step",
        Kind::MissingField,
        Some(19),
    ),
    (
        "kind = \"scenario\"",
        "kind = \"coefficients\"",
        "kind",
        Kind::WrongFileKind,
        Some(1),
    ),
];

#[test]
fn each_bad_scenario_names_its_field_line_and_kind() {
    for &(from, to, field, kind, line) in CASES {
        assert!(BODY.contains(from), "{from}");
        let text = BODY.replacen(from, to, 1);
        let error = load(&text).expect_err(to);
        assert_eq!(error.field.as_deref(), Some(field), "{to}: {error}");
        assert_eq!(error.kind, kind, "{to}: {error}");
        assert_eq!(error.line, line, "{to}: {error}");
        assert!(!error.fix.is_empty());
    }
}

#[test]
fn vehicle_and_initial_need_exactly_one_choice() {
    let both = BODY.replace(
        "[vehicle]\n",
        "[vehicle]\naircraft = \"../aircraft/b747.toml\"\n",
    );
    assert_eq!(load(&both).unwrap_err().kind, Kind::ExactlyOneOf);
    let trim_body = BODY.replace("[initial]\n", "[initial]\ntrim = {}\n");
    assert_eq!(load(&trim_body).unwrap_err().kind, Kind::ExactlyOneOf);
    let rigid_trim = BODY
        .replace("state = {", "nostate = {")
        .replace("[initial]\n", "[initial]\ntrim = {}\n");
    let error = load(&rigid_trim).unwrap_err();
    assert!(
        error.field.as_deref() == Some("initial.nostate")
            || error.field.as_deref() == Some("initial.trim"),
        "{error}"
    );
}

#[test]
fn a_missing_aircraft_file_is_named_relative_to_the_scenario() {
    let text = BODY.replace(
        "rigid_body = { mass = 1.0, g = 9.80665, ix = 1.0, iy = 2.0, iz = 2.5, ixz = 0.0 }",
        "aircraft = \"no-such-aircraft.toml\"",
    );
    let error = load(&text).unwrap_err();
    assert_eq!(error.kind, Kind::Unreadable);
    assert!(
        error.file.ends_with("scenarios/no-such-aircraft.toml"),
        "{}",
        error.file
    );
}

#[test]
fn a_non_finite_state_stops_the_run_with_time_and_reason() {
    // A force of 1e308 N on 1 g: X/m overflows to infinity in the first step.
    let text = format!(
        "{}\n[[input]]\nchannel = \"X\"\nshape = \"constant\"\namplitude = 1e308\n",
        BODY.replace("mass = 1.0", "mass = 1e-3")
    );
    let error = simulate(&load(&text).unwrap(), &Options::default()).unwrap_err();
    match error {
        SimulationError::Stopped { t, reason, .. } => {
            assert_eq!(reason, StopReason::NonFinite);
            assert!(t > 0.0 && t <= 0.1, "t = {t}");
        }
        other => panic!("{other}"),
    }
    assert!(
        error_text(&text).contains("non-finite (u"),
        "{}",
        error_text(&text)
    );
}

fn error_text(text: &str) -> String {
    simulate(&load(text).unwrap(), &Options::default())
        .unwrap_err()
        .to_string()
}
