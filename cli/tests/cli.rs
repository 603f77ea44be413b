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
    // Level flight: θ = α. The steady trim's rate-of-climb constraint
    // gives θ as atan2 of sines and cosines of α, exact but for their
    // rounding: a few ulps of α (4 ε |α| bounds sin, cos and atan2 together).
    let theta = value["theta_rad"].as_f64().unwrap();
    assert!(
        (theta - alpha).abs() <= 4.0 * f64::EPSILON * alpha.abs(),
        "level flight: θ = α, {theta} against {alpha}"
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
            if mode["oscillatory"] == true {
                let wn = mode["wn"].as_f64().unwrap();
                assert!((wn - re.hypot(im)).abs() <= 1e-12 * wn.max(1.0));
                assert!(mode["time_constant"].is_null());
            } else {
                // A real root: its time constant, not ωn = |λ| and ζ = ±1.
                assert_eq!(im, 0.0, "{mode}");
                assert!(mode["wn"].is_null() && mode["zeta"].is_null(), "{mode}");
                let tau = mode["time_constant"].as_f64().unwrap();
                assert!((tau * re.abs() - 1.0).abs() <= 1e-12, "{mode}");
            }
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

#[test]
fn trim_header_shows_the_condition_actually_trimmed() {
    let condition_line = |output: &Output| -> String {
        let text = String::from_utf8_lossy(&output.stdout);
        text.lines()
            .find(|l| l.trim_start().starts_with("condition"))
            .unwrap_or_else(|| panic!("no condition line in\n{text}"))
            .to_owned()
    };
    let condition = condition_line(&flightgen(&["trim", B747]));
    // Condition 9 of the file is M 0.8 at 12,192 m (40,000 ft).
    assert!(
        condition.contains("h 12192.0 m")
            && condition.contains("M 0.8000")
            && condition.contains("the file's flight condition"),
        "{condition}"
    );
    let condition = condition_line(&flightgen(&[
        "trim",
        B747,
        "--speed",
        "220",
        "--altitude",
        "11000",
    ]));
    assert!(
        condition.contains("V 220.000 m/s")
            && condition.contains("h 11000.0 m")
            && condition.contains("speed, altitude from the command line")
            && !condition.contains("M 0.8000"),
        "{condition}"
    );
    // The Mach number printed is the trimmed one, V / a(h): at 11,000 m
    // geometric (10,981 m geopotential, T = 216.774 K in the 1976 standard
    // atmosphere) a = √(1.4 · 287.05287 J/(kg·K) · T) = 295.1536 m/s.
    let value = stdout_json(&flightgen(&[
        "trim",
        B747,
        "--speed",
        "220",
        "--altitude",
        "11000",
        "--json",
    ]));
    let mach = value["mach"].as_f64().unwrap();
    assert!((mach - 220.0 / 295.1536).abs() < 1e-6, "M {mach}");
    assert!(condition.contains(&format!("M {mach:.4}")), "{condition}");
    assert_eq!(
        value["from_command_line"],
        serde_json::json!(["speed", "altitude"])
    );
}

#[test]
fn modes_and_linearize_name_the_aircraft_condition_and_trim_point() {
    let condition = ["--speed", "220", "--altitude", "11000", "--gamma", "-1"];
    let with = |command: &str, json: bool| {
        let mut args = vec![command, B747];
        args.extend(condition);
        if json {
            args.push("--json");
        }
        flightgen(&args)
    };
    let trim = stdout_json(&with("trim", true));
    for command in ["modes", "linearize"] {
        let value = stdout_json(&with(command, true));
        assert!(
            value["aircraft"].as_str().unwrap().contains("747"),
            "{command}"
        );
        assert_eq!(value["file"], B747);
        assert_eq!(value["condition"]["speed_m_s"], 220.0);
        assert_eq!(value["condition"]["altitude_m"], 11000.0);
        assert_eq!(value["condition"]["gamma_rad"], trim["gamma_rad"]);
        assert_eq!(value["condition"]["mach"], trim["mach"]);
        for key in ["alpha_rad", "theta_rad", "elevator_rad", "throttle"] {
            assert_eq!(value["trim"][key], trim[key], "{command} {key}");
        }
        let output = with(command, false);
        let text = String::from_utf8_lossy(&output.stdout);
        let alpha = trim["alpha_rad"].as_f64().unwrap().to_degrees();
        for needle in [
            "Boeing 747".to_owned(),
            "V 220.000 m/s, h 11000.0 m".to_owned(),
            "γ -1.000°".to_owned(),
            format!("α {alpha:.4}°"),
        ] {
            assert!(
                text.contains(&needle),
                "{command}: {needle:?} not in\n{text}"
            );
        }
    }
    let linear = stdout_json(&with("linearize", true));
    assert_eq!(linear["layout"]["order"], "row-major");
    assert_eq!(linear["state_units"].as_array().unwrap().len(), 12);
    assert_eq!(linear["input_units"].as_array().unwrap().len(), 4);
}

#[test]
fn modes_of_a_table_name_its_condition_and_the_modes_it_cannot_give() {
    let english = "core/aircraft/b747-etkin-m08-40kft-english.toml";
    let value = stdout_json(&flightgen(&["modes", english, "--json"]));
    assert!(value["trim"].is_null());
    // u0 = 774 ft/s [Etkin], in m/s.
    assert!((value["condition"]["speed_m_s"].as_f64().unwrap() - 774.0 * 0.3048).abs() < 1e-9);
    let missing: Vec<&str> = value["missing"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["name"].as_str().unwrap())
        .collect();
    assert_eq!(missing, ["roll", "spiral", "dutch_roll"]);
    assert!(value["missing"][0]["reason"]
        .as_str()
        .unwrap()
        .contains("[lateral]"));
    let text = String::from_utf8_lossy(&flightgen(&["modes", english]).stdout).into_owned();
    assert!(
        text.contains("not computed: roll, spiral, dutch_roll") && text.contains("u0 235.915 m/s"),
        "{text}"
    );
    // A table with a lateral part gives all five and misses none.
    let si = stdout_json(&flightgen(&[
        "modes",
        "core/aircraft/b747-etkin-m08-40kft.toml",
        "--json",
    ]));
    assert_eq!(si["missing"], serde_json::json!([]));
}

#[test]
fn real_roots_print_a_time_constant_not_unit_damping() {
    let output = flightgen(&["modes", B747]);
    let text = String::from_utf8_lossy(&output.stdout);
    let value = stdout_json(&flightgen(&["modes", B747, "--json"]));
    for name in ["roll", "spiral"] {
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with(name))
            .unwrap();
        assert!(!line.contains("1.0000") && !line.contains('±'), "{line}");
        let mode = value["modes"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| m["name"] == name)
            .unwrap();
        let tau = mode["time_constant"].as_f64().unwrap();
        assert!(line.contains(&format!(" {tau:.2} ")), "τ {tau} in {line}");
    }
}

#[test]
fn help_says_where_the_default_condition_comes_from() {
    for command in ["trim", "linearize", "modes"] {
        let output = flightgen(&[command, "--help"]);
        let text = String::from_utf8_lossy(&output.stdout);
        for option in ["--speed", "--altitude", "--gamma"] {
            let line = text
                .lines()
                .find(|l| l.trim_start().starts_with(option))
                .unwrap();
            assert!(
                line.contains("Default: the file's flight condition"),
                "{command}: {line}"
            );
        }
    }
}

#[test]
fn tables_for_people_hide_round_off() {
    let output = flightgen(&["linearize", B747]);
    let text = String::from_utf8_lossy(&output.stdout);
    // At level trim the x_n row's θ entry is V·sin(θ − α) = a few 1e-15 in
    // the arithmetic, and many entries are −0: both print as 0.
    assert!(
        !text.contains("-0.0000e0") && !text.contains("e-15"),
        "{text}"
    );
    // JSON keeps every digit: its A is the library's, entry for entry, to
    // the ulp by which serde_json's default (fast) float parser may round.
    let json = stdout_json(&flightgen(&["linearize", B747, "--json"]));
    let vehicle = flightgen::vehicle::CoefficientVehicle::new(
        flightgen::aircraft::Aircraft::load(repo_root().join(B747)).unwrap(),
    );
    let condition = vehicle.file.flight_condition;
    let request = flightgen::trim::steady::SteadyRequest::straight(
        condition.true_airspeed(),
        condition.altitude,
        condition.gamma,
    );
    let trim = flightgen::trim::steady::trim_steady(&vehicle, &request).unwrap();
    let model =
        flightgen::linearize::linearize_vehicle(&vehicle, &trim, flightgen::linearize::Axes::Body)
            .unwrap();
    for i in 0..12 {
        for j in 0..12 {
            let (printed, exact) = (json["A"][i][j].as_f64().unwrap(), model.a[(i, j)]);
            assert!(
                (printed - exact).abs() <= f64::EPSILON * exact.abs(),
                "A[{i}][{j}]: {printed} against {exact}"
            );
        }
    }
}

#[test]
fn documented_commands_write_their_outputs_under_target() {
    // Copied into a shell from a fresh clone, the examples must leave the
    // work tree clean: every output path is under target/ (git-ignored).
    for doc in ["README.md", "docs/cli.md"] {
        let text = std::fs::read_to_string(repo_root().join(doc)).unwrap();
        let mut outputs = 0;
        // Commands to run are in ```sh blocks (```text blocks are transcripts
        // of failing runs, which write nothing).
        let mut in_sh = false;
        let commands = text.lines().filter(|line| {
            if line.starts_with("```") {
                in_sh = *line == "```sh";
                return false;
            }
            in_sh && line.contains("flightgen")
        });
        for line in commands {
            let words: Vec<&str> = line.split_whitespace().collect();
            for pair in words.windows(2) {
                if matches!(pair[0], "--csv" | "--plot") && !pair[1].contains("PATH") {
                    outputs += 1;
                    assert!(
                        pair[1] == "-" || pair[1].starts_with("target/"),
                        "{doc}: `{} {}` writes into the work tree:\n{line}",
                        pair[0],
                        pair[1]
                    );
                }
            }
        }
        assert!(outputs >= 4, "{doc}: the examples were found ({outputs})");
    }
}

#[test]
fn a_failed_trim_says_which_physical_limit_and_the_numbers() {
    // (request, what the message must say): never only the solver's state.
    let cases: [(&[&str], &[&str]); 3] = [
        (
            &["--speed", "200", "--altitude", "30000"],
            &[
                "lift coefficient",
                "q̄ = 368 Pa",
                "at most CL",
                "fly faster or lower",
            ],
        ),
        (
            &["--speed", "150", "--altitude", "12000"],
            &["kN of thrust", "full throttle", "too slow"],
        ),
        (
            &["--speed", "60"],
            &["α_max = 20.00°", "CL =", "beyond stall"],
        ),
    ];
    for (request, phrases) in cases {
        let mut args = vec!["trim", B747];
        args.extend(request);
        let output = flightgen(&args);
        assert_eq!(output.status.code(), Some(1), "{request:?}");
        let message = stderr(&output);
        assert!(!message.contains("Newton"), "{request:?}: {message}");
        for phrase in phrases {
            assert!(
                message.contains(phrase),
                "{request:?}: {phrase:?} in {message}"
            );
        }
    }
    // The same reason in a sweep row.
    let sweep = flightgen(&[
        "sweep",
        B747,
        "--speed",
        "150:230:2",
        "--altitude",
        "12000:12000:1",
        "--csv",
        "-",
    ]);
    let text = String::from_utf8_lossy(&sweep.stdout);
    let row = text
        .lines()
        .find(|l| l.starts_with("150,"))
        .expect("the 150 m/s row");
    assert!(row.contains("no_trim") && row.contains("too slow"), "{row}");
}

/// `linearize` and `modes` take a scenario with a `[controller]`
/// (tests/nesc.rs); without one, the hint names `simulate` as `trim`'s does.
#[test]
fn the_wrong_file_for_the_subcommand_gets_the_right_hint_both_ways() {
    let scenario = "core/scenarios/b747-elevator-doublet.toml";
    for subcommand in ["trim", "linearize", "modes"] {
        let output = flightgen(&[subcommand, scenario]);
        assert_eq!(output.status.code(), Some(2), "{subcommand}");
        let message = stderr(&output);
        assert!(
            message.contains("this is a scenario file") && message.contains("flightgen simulate"),
            "{subcommand}: {message}"
        );
        assert!(!message.contains("write `kind"), "{subcommand}: {message}");
    }
    let sweep = flightgen(&[
        "sweep",
        scenario,
        "--speed",
        "200:220:2",
        "--altitude",
        "12000:12000:1",
    ]);
    assert!(
        stderr(&sweep).contains("flightgen simulate"),
        "{}",
        stderr(&sweep)
    );

    let aircraft = flightgen(&["simulate", B747]);
    assert_eq!(aircraft.status.code(), Some(2));
    let message = stderr(&aircraft);
    for phrase in [
        "this is a coefficient-form aircraft",
        "`flightgen trim`, `linearize`, `modes` and `sweep` take it",
    ] {
        assert!(message.contains(phrase), "{phrase:?} in {message}");
    }
    let table = flightgen(&["simulate", "core/aircraft/b747-etkin-m08-40kft.toml"]);
    assert!(
        stderr(&table).contains("`flightgen linearize` and `modes` take it"),
        "{}",
        stderr(&table)
    );
}

/// The shipped 747 with `[limits] outside = "warn"` written into a scratch
/// copy, and the directory that holds it (removed when dropped).
fn b747_that_warns(test: &str) -> (tempfile::TempDir, PathBuf) {
    let text = std::fs::read_to_string(repo_root().join(B747)).unwrap();
    let warn = text.replace("[limits]\n", "[limits]\noutside = \"warn\"\n");
    assert_ne!(warn, text);
    let dir = tempfile::Builder::new()
        .prefix(&format!("flightgen-cli-{test}-"))
        .tempdir()
        .unwrap();
    let path = dir.path().join("b747-warn.toml");
    std::fs::write(&path, warn).unwrap();
    (dir, path)
}

#[test]
fn the_files_envelope_is_enforced_or_warned_about_as_the_file_says() {
    // b747.toml declares speed_min = 60, speed_max = 300 m/s and leaves
    // `outside` at its default, "error".
    let condition = ["--speed", "301"];
    let sweep = ["--speed", "290:301:2", "--altitude", "12000:12000:1"];
    for (subcommand, request) in [
        ("trim", &condition[..]),
        ("linearize", &condition[..]),
        ("modes", &condition[..]),
        ("sweep", &sweep[..]),
    ] {
        let mut args = vec![subcommand, B747];
        args.extend(request);
        let refused = flightgen(&args);
        assert_eq!(refused.status.code(), Some(2), "{subcommand}");
        assert!(refused.stdout.is_empty(), "{subcommand}");
        let message = stderr(&refused);
        for phrase in [
            "V = 301 m/s is above speed_max = 300 m/s",
            "outside = \"warn\"",
        ] {
            assert!(
                message.contains(phrase),
                "{subcommand}: {phrase:?} in {message}"
            );
        }

        let (_scratch, warns) = b747_that_warns(subcommand);
        let mut args = vec![subcommand, warns.to_str().unwrap()];
        args.extend(request);
        args.push("--json");
        let output = flightgen(&args);
        let value = stdout_json(&output);
        let warnings = value["warnings"].as_array().expect("a warnings list");
        assert_eq!(warnings.len(), 1, "{subcommand}: {value}");
        let warning = warnings[0].as_str().unwrap();
        assert!(
            warning.contains("above speed_max = 300 m/s"),
            "{subcommand}: {warning}"
        );
        assert!(
            stderr(&output).contains(&format!("warning: {warning}")),
            "{subcommand}"
        );
    }
    // Inside the envelope: no warnings.
    let inside = stdout_json(&flightgen(&["trim", B747, "--speed", "300", "--json"]));
    assert_eq!(inside["warnings"], serde_json::json!([]));
}

/// `flightgen new` in a scratch folder: the crate's files, or for bad
/// input exit 2, the reason, and nothing written.
#[test]
fn new_writes_the_template_crate_or_nothing() {
    let scratch = tempfile::tempdir().expect("a scratch folder");
    let path = |name: &str| scratch.path().join(name).display().to_string();
    let made = stdout_json(&flightgen(&[
        "new",
        &path("my-uav"),
        "--vehicle",
        "uav",
        "--json",
    ]));
    assert_eq!(
        (made["crate"].as_str(), made["kind"].as_str()),
        (Some("my_uav"), Some("uav"))
    );
    for file in made["files"].as_array().expect("a file list") {
        let file = scratch
            .path()
            .join("my-uav")
            .join(file.as_str().expect("a path"));
        assert!(file.is_file(), "{} is missing", file.display());
    }
    let cargo = std::fs::read_to_string(scratch.path().join("my-uav/Cargo.toml")).unwrap();
    assert!(
        cargo.contains("name = \"my_uav\"") && !cargo.contains("__"),
        "{cargo}"
    );

    let cases: [(&[&str], &str); 4] = [
        (
            &["new", &path("my-uav"), "--vehicle", "uav"],
            "already exists",
        ),
        (
            &["new", &path("other"), "--vehicle", "Uav"],
            "--vehicle Uav",
        ),
        (&["new", &path("9lives"), "--vehicle", "uav"], "crate name"),
        (
            &[
                "new",
                &path("other"),
                "--vehicle",
                "uav",
                "--flightgen-path",
                &path("nowhere"),
            ],
            "not a flightgen checkout",
        ),
    ];
    for (args, says) in cases {
        let output = flightgen(args);
        assert_eq!(output.status.code(), Some(2), "{args:?}");
        assert!(
            stderr(&output).contains(says),
            "{args:?}: {}",
            stderr(&output)
        );
    }
    let left: Vec<_> = std::fs::read_dir(scratch.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        left,
        vec![std::ffi::OsString::from("my-uav")],
        "a refused `new` leaves nothing"
    );
}

/// An error caused by another prints the cause's own message on a
/// "caused by:" line (its `source()`), not folded into one string.
#[test]
fn an_error_prints_its_source_chain() {
    let missing = "core/aircraft/no-such-aircraft.toml";
    let output = flightgen(&["trim", missing]);
    assert_eq!(output.status.code(), Some(2), "{}", stderr(&output));
    let io = std::fs::read_to_string(repo_root().join(missing)).unwrap_err();
    let text = stderr(&output);
    assert!(
        text.starts_with(&format!("error: {missing}: cannot read the file")),
        "{text}"
    );
    assert!(
        text.ends_with(&format!("permissions\n  caused by: {io}\n")),
        "{text}"
    );

    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("source-chain");
    std::fs::create_dir_all(&dir).unwrap();
    let scenario = dir.join("slow-747.toml");
    let text =
        std::fs::read_to_string(repo_root().join("core/scenarios/b747-elevator-doublet.toml"))
            .unwrap()
            .replace(
                "aircraft = \"../aircraft/b747.toml\"",
                "aircraft = \"b747\"",
            )
            .replace("trim = {}", "trim = { speed = 20.0 }");
    std::fs::write(&scenario, text).unwrap();
    let output = flightgen(&["simulate", scenario.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(1), "{}", stderr(&output));
    let text = stderr(&output);
    let cause = text
        .strip_prefix("error: the initial trim failed\n  caused by: ")
        .unwrap_or_else(|| panic!("{text}"));
    assert!(
        cause.contains("α") && !cause.contains("caused by"),
        "{text}"
    );
}
