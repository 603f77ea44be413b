//! The real `flightgen` binary on the Stevens & Lewis F-16 and on the general
//! trim's options (--turn-rate, --pitch-rate, --set).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn flightgen(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flightgen"))
        .args(args)
        .current_dir(repo_root())
        .output()
        .expect("flightgen runs")
}

fn stdout_json(output: &Output) -> serde_json::Value {
    assert!(
        output.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("stdout is JSON")
}

fn number(value: &serde_json::Value, key: &str) -> f64 {
    value[key]
        .as_f64()
        .unwrap_or_else(|| panic!("no number `{key}` in {value:#}"))
}

const F16: &str = "core/aircraft/f16.toml";
const B747: &str = "core/aircraft/b747.toml";

#[test]
fn the_f16_trims_at_502_ft_s_with_every_key() {
    let value = stdout_json(&flightgen(&[
        "trim",
        F16,
        "--speed",
        "153.01",
        "--altitude",
        "0",
        "--json",
    ]));
    assert!(number(&value, "residual") <= 1e-10);
    for key in [
        "speed_m_s",
        "altitude_m",
        "mach",
        "gamma_rad",
        "alpha_rad",
        "theta_rad",
        "beta_rad",
        "phi_rad",
        "p_rad_s",
        "q_rad_s",
        "r_rad_s",
        "elevator_rad",
        "aileron_rad",
        "rudder_rad",
        "throttle",
        "power_percent",
        "iterations",
    ] {
        assert!(value[key].is_number(), "`{key}` missing from {value:#}");
    }
    // Between the book's 500 and 540 ft/s trims (Table 3.6-2: α 2.14°, 1.63°).
    let alpha = number(&value, "alpha_rad").to_degrees();
    assert!(alpha < 2.14 && alpha > 1.63, "α {alpha}°");
    // Engine in equilibrium: power = TGEAR(throttle) = 64.94 δ_th below 0.77.
    let throttle = number(&value, "throttle");
    assert!((number(&value, "power_percent") - 64.94 * throttle).abs() <= 1e-9);
    assert_eq!(number(&value, "phi_rad"), 0.0);
}

#[test]
fn the_f16_turns_and_set_overrides_a_parameter() {
    let turn = stdout_json(&flightgen(&[
        "trim",
        F16,
        "--turn-rate",
        "17.188733853924695",
        "--json",
    ]));
    assert!((number(&turn, "turn_rate_rad_s") - 0.3).abs() < 1e-12);
    assert!(number(&turn, "phi_rad").to_degrees() > 75.0);
    assert!(number(&turn, "residual") <= 1e-10);
    let forward = stdout_json(&flightgen(&["trim", F16, "--set", "xcg=0.30", "--json"]));
    let nominal = stdout_json(&flightgen(&["trim", F16, "--json"]));
    assert_eq!(forward["set"], serde_json::json!(["xcg=0.30"]));
    // A forward centre of mass needs more nose-up elevator (negative, book signs).
    assert!(number(&forward, "elevator_rad") < number(&nominal, "elevator_rad"));
}

#[test]
fn bad_set_and_rate_requests_exit_2_with_the_names() {
    for (args, expected) in [
        (
            vec!["trim", F16, "--set", "xcgg=0.3"],
            "xcg_ref, xcg, engine_momentum",
        ),
        (vec!["trim", F16, "--set", "xcg=abc"], "not a finite number"),
        (vec!["trim", F16, "--set", "xcg"], "NAME=VALUE"),
        (vec!["trim", B747, "--set", "c_m_q=oops"], "c_m_alpha"),
        (
            vec!["trim", F16, "--turn-rate", "5", "--pitch-rate", "2"],
            "give one of the two",
        ),
        (
            vec![
                "modes",
                "core/aircraft/b747-etkin-m08-40kft.toml",
                "--turn-rate",
                "2",
            ],
            "--turn-rate",
        ),
    ] {
        let output = flightgen(&args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
    }
}

#[test]
fn the_f16_modes_are_labelled_with_the_engine_lag() {
    let output = flightgen(&["modes", F16, "--speed", "153.01", "--altitude", "0"]);
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    for mode in [
        "short_period",
        "phugoid",
        "roll",
        "spiral",
        "dutch_roll",
        "engine",
    ] {
        assert!(text.contains(mode), "{mode} missing:\n{text}");
    }
    let value = stdout_json(&flightgen(&["modes", F16, "--json"]));
    let engine = value["modes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "engine")
        .unwrap();
    // Below military power with the command 0 % away, RTAU = 1/s: λ = −1.
    assert!((number(engine, "re") + 1.0).abs() <= 1e-12, "{engine:#}");
}

#[test]
fn the_f16_linearizes_with_13_named_states() {
    let value = stdout_json(&flightgen(&["linearize", F16, "--json"]));
    let states: Vec<&str> = value["states"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_str().unwrap())
        .collect();
    assert_eq!(states.len(), 13);
    assert_eq!(states[12], "power");
    assert_eq!(
        value["inputs"],
        serde_json::json!(["throttle", "elevator", "aileron", "rudder"])
    );
    assert_eq!(value["A"].as_array().unwrap().len(), 13);
    // Stability axes rotate the velocity and rate states only: the engine's
    // power row and column are the body-axis model's, and the (u, w) block
    // turns through the trim α (u_s = u cos α + w sin α).
    let stability = stdout_json(&flightgen(&[
        "linearize",
        F16,
        "--axes",
        "stability",
        "--json",
    ]));
    assert_eq!(stability["axes"], "stability");
    let entry = |v: &serde_json::Value, i: usize, j: usize| v["A"][i][j].as_f64().unwrap();
    for j in 0..13 {
        assert_eq!(
            entry(&stability, 12, j) == 0.0,
            entry(&value, 12, j) == 0.0,
            "power row {j}"
        );
    }
    assert_eq!(entry(&stability, 12, 12), entry(&value, 12, 12));
    let alpha = value["trim"]["alpha_rad"].as_f64().unwrap();
    let (u_power, w_power) = (entry(&value, 0, 12), entry(&value, 2, 12));
    let rotated = u_power * alpha.cos() + w_power * alpha.sin();
    assert!((entry(&stability, 0, 12) - rotated).abs() <= 1e-12 * u_power.abs().max(w_power.abs()));
    let turning = flightgen(&["linearize", F16, "--axes", "stability", "--turn-rate", "5"]);
    assert_eq!(
        turning.status.code(),
        Some(2),
        "a banked trim has no stability axes here"
    );
}

#[test]
fn a_747_turn_and_pull_up_trim_through_the_command_line() {
    let turn = stdout_json(&flightgen(&["trim", B747, "--turn-rate", "2", "--json"]));
    assert!(number(&turn, "phi_rad") > 0.3 && number(&turn, "residual") <= 1e-10);
    let pull = stdout_json(&flightgen(&["trim", B747, "--pitch-rate", "1", "--json"]));
    assert!((number(&pull, "q_rad_s") - 1f64.to_radians()).abs() < 1e-15);
    assert_eq!(number(&pull, "phi_rad"), 0.0);
    let output = flightgen(&["modes", B747, "--turn-rate", "1"]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}

const F16_TURN: &str = "core/scenarios/f16-coordinated-turn.toml";

#[test]
fn the_turn_csv_writes_zero_without_a_sign() {
    let output = flightgen(&["simulate", F16_TURN, "--csv", "-"]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let text = String::from_utf8(output.stdout).unwrap();
    assert_eq!(
        text.lines().count(),
        1 + 1801,
        "header and 0…180 s every 0.1 s"
    );
    // The turn starts at sea level, so z_d = −h = −0 there.
    let fields: Vec<&str> = text.split([',', '\n']).collect();
    assert!(fields.contains(&"0"));
    assert!(!fields.contains(&"-0"), "a zero is written 0");
}

#[test]
fn a_reader_that_closes_the_pipe_early_is_no_failure() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_flightgen"))
        .args(["simulate", F16_TURN, "--csv", "-"])
        .current_dir(repo_root())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("flightgen runs");
    // Closed before the run ends: its write meets a closed pipe (`| head`).
    drop(child.stdout.take());
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    assert!(stderr.is_empty(), "nothing to report: {stderr}");
}

/// Table 3.6-2's 130 ft/s trim (3rd ed., p. 193) lies at α = 45.6°, past the
/// tables' 45°: refused by default, naming the α needed; with `--limits
/// warn` computed, equal to the book to half its last printed digit, and
/// flagged in the JSON's warnings.
#[test]
fn limits_warn_gives_the_books_trim_beyond_the_tables() {
    let speed = format!("{}", 130.0 * 0.3048);
    let refused = flightgen(&["trim", F16, "--speed", &speed]);
    assert_eq!(refused.status.code(), Some(1));
    let message = String::from_utf8_lossy(&refused.stderr).into_owned();
    assert!(
        message.contains("α = 45.59°") && message.contains("45.00°"),
        "{message}"
    );
    let value = stdout_json(&flightgen(&[
        "trim", F16, "--speed", &speed, "--limits", "warn", "--json",
    ]));
    for (key, book, half) in [
        ("alpha_rad", 45.6_f64.to_radians(), 0.05_f64.to_radians()),
        ("elevator_rad", 20.1_f64.to_radians(), 0.05_f64.to_radians()),
        ("throttle", 0.816, 0.0005),
    ] {
        let got = number(&value, key);
        assert!(
            (got - book).abs() <= half,
            "{key}: {got} against the book's {book}"
        );
    }
    let warnings = value["warnings"].as_array().unwrap();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    let warning = warnings[0].as_str().unwrap();
    assert!(
        warning.contains("α = 45.59° is beyond") && warning.contains("--limits warn"),
        "{warning}"
    );
    // Inside the limits the option changes nothing.
    let inside = stdout_json(&flightgen(&["trim", F16, "--limits", "warn", "--json"]));
    assert_eq!(inside, stdout_json(&flightgen(&["trim", F16, "--json"])));
}
