//! The real `flightgen` binary: output shape, exit codes, and bad input for
//! each subcommand.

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

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

const B747: &str = "core/aircraft/b747.toml";

#[test]
fn trim_json_reports_a_converged_condition_9_trim() {
    let value = stdout_json(&flightgen(&["trim", B747, "--json"]));
    assert!(value["residual"].as_f64().unwrap() <= 1e-10);
    let alpha = value["alpha_rad"].as_f64().unwrap();
    assert!(alpha > 0.0 && alpha < 0.2, "alpha {alpha}");
    assert_eq!(
        value["theta_rad"], value["alpha_rad"],
        "level flight: θ = α"
    );
    let throttle = value["throttle"].as_f64().unwrap();
    assert!((0.0..=1.0).contains(&throttle));
}

#[test]
fn trim_table_takes_overrides_and_names_the_quantities() {
    let output = flightgen(&[
        "trim",
        B747,
        "--speed",
        "220",
        "--altitude",
        "11000",
        "--gamma",
        "1.5",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = String::from_utf8_lossy(&output.stdout);
    for needle in [
        "220.000 m/s",
        "11000.0 m",
        "1.500°",
        "angle of attack",
        "throttle",
        "iterations",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
}

#[test]
fn trim_failures_exit_1_and_bad_files_exit_2() {
    let slow = flightgen(&["trim", B747, "--speed", "60"]);
    assert_eq!(slow.status.code(), Some(1));
    assert!(stderr(&slow).contains("stall"), "{}", stderr(&slow));
    for bad_request in [
        ["--speed", "nan"],
        ["--speed", "-5"],
        ["--altitude", "90000"],
        ["--gamma", "95"],
    ] {
        let mut args = vec!["trim", B747];
        args.extend(bad_request);
        let output = flightgen(&args);
        assert_eq!(
            output.status.code(),
            Some(2),
            "{bad_request:?}: {}",
            stderr(&output)
        );
    }
    let missing = flightgen(&["trim", "no/such/aircraft.toml"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(
        stderr(&missing).contains("no/such/aircraft.toml"),
        "{}",
        stderr(&missing)
    );
    let table = flightgen(&["trim", "core/aircraft/b747-etkin-m08-40kft.toml"]);
    assert_eq!(table.status.code(), Some(2));
    assert!(
        stderr(&table).contains("derivative table"),
        "{}",
        stderr(&table)
    );
}

#[test]
fn linearize_json_has_named_states_inputs_and_matrices() {
    for axes in ["body", "stability"] {
        let value = stdout_json(&flightgen(&["linearize", B747, "--axes", axes, "--json"]));
        assert_eq!(value["axes"], axes);
        assert_eq!(value["states"].as_array().unwrap().len(), 12);
        assert_eq!(value["inputs"], serde_json::json!(["de", "da", "dr", "dt"]));
        let a = value["A"].as_array().unwrap();
        assert_eq!(a.len(), 12);
        assert!(a.iter().all(|row| row.as_array().unwrap().len() == 12));
        let b = value["B"].as_array().unwrap();
        assert!(b.iter().all(|row| row.as_array().unwrap().len() == 4));
        // θ̇ = q at level trim: the (theta, q) entry is 1 in both axes.
        assert!((a[7][4].as_f64().unwrap() - 1.0).abs() < 1e-12);
    }
}

#[test]
fn linearize_rejects_unknown_axes_with_usage_error() {
    let output = flightgen(&["linearize", B747, "--axes", "wind"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("wind"));
}

#[test]
fn modes_json_lists_the_five_modes_for_both_file_kinds() {
    for file in [B747, "core/aircraft/b747-etkin-m08-40kft.toml"] {
        let value = stdout_json(&flightgen(&["modes", file, "--json"]));
        let names: Vec<&str> = value["modes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| m["name"].as_str().unwrap())
            .collect();
        assert_eq!(
            names,
            ["short_period", "phugoid", "roll", "spiral", "dutch_roll"],
            "{file}"
        );
        for mode in value["modes"].as_array().unwrap() {
            let (re, im) = (mode["re"].as_f64().unwrap(), mode["im"].as_f64().unwrap());
            assert!(im >= 0.0);
            let wn = mode["wn"].as_f64().unwrap();
            assert!((wn - re.hypot(im)).abs() <= 1e-12 * wn.max(1.0));
            assert!(mode["shape"]["magnitude"].as_array().unwrap().len() == 4);
        }
    }
}

#[test]
fn modes_table_prints_one_row_per_mode() {
    let output = flightgen(&["modes", B747]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = String::from_utf8_lossy(&output.stdout);
    for mode in ["short_period", "phugoid", "roll", "spiral", "dutch_roll"] {
        assert_eq!(
            text.lines()
                .filter(|l| l.trim_start().starts_with(mode))
                .count(),
            1,
            "{mode}\n{text}"
        );
    }
}

#[test]
fn modes_of_a_derivative_table_refuse_a_flight_condition() {
    let output = flightgen(&[
        "modes",
        "core/aircraft/b747-etkin-m08-40kft.toml",
        "--speed",
        "200",
    ]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("--speed"), "{}", stderr(&output));
}

#[test]
fn an_invalid_aircraft_file_is_named_in_the_error() {
    let dir = std::env::temp_dir().join(format!("flightgen-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(repo_root().join(B747)).unwrap();
    let bad = dir.join("negative-mass.toml");
    let mass_line = text
        .lines()
        .find(|l| l.trim_start().starts_with("mass ="))
        .expect("a mass line");
    std::fs::write(&bad, text.replace(mass_line, "mass = -1.0")).unwrap();
    for command in ["trim", "linearize", "modes"] {
        let output = flightgen(&[command, bad.to_str().unwrap()]);
        assert_eq!(output.status.code(), Some(2), "{command}");
        let message = stderr(&output);
        assert!(
            message.contains("negative-mass.toml") && message.contains("mass"),
            "{message}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn negative_numbers_are_values_for_every_numeric_option() {
    // Written the ordinary way, `--gamma -2` is the number −2, not an option.
    let descent = stdout_json(&flightgen(&["trim", B747, "--gamma", "-2", "--json"]));
    assert!((descent["gamma_rad"].as_f64().unwrap() + 2f64.to_radians()).abs() < 1e-15);
    // Below sea level is inside the atmosphere model.
    let low = stdout_json(&flightgen(&[
        "trim",
        B747,
        "--altitude",
        "-300",
        "--speed",
        "150",
        "--json",
    ]));
    assert_eq!(low["altitude_m"], -300.0);
    for command in ["linearize", "modes"] {
        let output = flightgen(&[command, B747, "--gamma", "-1.5", "--json"]);
        assert!(output.status.success(), "{command}: {}", stderr(&output));
    }
    // A negative speed reaches the library's check (exit 2, says why), not
    // clap's "unexpected argument".
    let backwards = flightgen(&["trim", B747, "--speed", "-5"]);
    assert_eq!(backwards.status.code(), Some(2));
    assert!(
        stderr(&backwards).contains("not positive") && !stderr(&backwards).contains("unexpected"),
        "{}",
        stderr(&backwards)
    );
    // Sweep ranges and its γ: a range may start below zero.
    let sweep = stdout_json(&flightgen(&[
        "sweep",
        B747,
        "--speed",
        "150:160:2",
        "--altitude",
        "-300:0:2",
        "--gamma",
        "-1",
        "--json",
    ]));
    assert!((sweep["gamma_rad"].as_f64().unwrap() + 1f64.to_radians()).abs() < 1e-15);
    let altitudes: Vec<f64> = sweep["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["altitude"].as_f64().unwrap())
        .collect();
    assert!(altitudes.contains(&-300.0), "{altitudes:?}");
}
