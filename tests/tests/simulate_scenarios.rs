//! Bad scenario files, each with its own error: the field, the line, the
//! reason. And the simulation's stop on a non-finite state.

use std::path::{Path, PathBuf};

use flightgen::aircraft::Reason;
use flightgen::simulate::{simulate, Options, Scenario, SimulationError, StopReason};
use flightgen_tests::bad_scenario_files::{BASES, BODY};

fn scenarios() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../core/scenarios")
}

fn load(text: &str) -> Result<Scenario, flightgen::aircraft::FileError> {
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

#[test]
fn each_bad_scenario_names_its_field_line_and_reason() {
    for &(base, cases) in BASES {
        load(base).expect("the base file loads");
        for &(from, to, field, reason, line) in cases {
            assert!(base.contains(from), "{from}");
            let text = base.replacen(from, to, 1);
            let error = load(&text).expect_err(to);
            assert_eq!(error.field.as_deref(), Some(field), "{to}: {error}");
            assert_eq!(error.reason, reason, "{to}: {error}");
            assert_eq!(error.line, line, "{to}: {error}");
            assert!(!error.fix.is_empty());
        }
    }
}

#[test]
fn vehicle_and_initial_need_exactly_one_choice() {
    let both = BODY.replace(
        "[vehicle]\n",
        "[vehicle]\naircraft = \"../aircraft/b747.toml\"\n",
    );
    assert_eq!(load(&both).unwrap_err().reason, Reason::ExactlyOneOf);
    let trim_body = BODY.replace("[initial]\n", "[initial]\ntrim = {}\n");
    assert_eq!(load(&trim_body).unwrap_err().reason, Reason::ExactlyOneOf);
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
    assert_eq!(error.reason, Reason::Unreadable);
    // The scenario's field is at fault; the message gives the rule and the
    // path it led to, and the aircraft file's own error is the source.
    assert_eq!(error.field.as_deref(), Some("vehicle.aircraft"));
    assert!(
        error
            .problem
            .contains("relative to this scenario file's folder")
            && error.problem.contains("scenarios/no-such-aircraft.toml"),
        "{}",
        error.problem
    );
    let source = std::error::Error::source(&error).expect("the unreadable file's error");
    assert!(
        source
            .to_string()
            .ends_with("Fix: check the path and the file's permissions"),
        "{source}"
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
