//! The real `flightgen` binary's `simulate` and `sweep`: output shape, exit
//! codes, bad input, and atomic writes.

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

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

fn stdout_json(output: &Output) -> serde_json::Value {
    assert!(output.status.success(), "stderr: {}", stderr(output));
    serde_json::from_slice(&output.stdout).expect("stdout is JSON")
}

/// A fresh directory for one test's files, removed when it is dropped.
fn scratch(test: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("flightgen-cli-{test}-"))
        .tempdir()
        .unwrap()
}

const BRICK: &str = "core/scenarios/nesc-case2-tumbling-brick.toml";
const DOUBLET: &str = "core/scenarios/b747-elevator-doublet.toml";
const B747: &str = "core/aircraft/b747.toml";
const STATES: &str = "t,u,v,w,p,q,r,phi,theta,psi,x_n,y_e,z_d";

/// The header and numeric rows of a simulation CSV, its last column (the
/// row's status) checked to be `ok` on every row and left out.
fn parse_csv(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let (header, rows, statuses) = parse_csv_with_status(text);
    assert!(statuses.iter().all(|s| s == "ok"), "{statuses:?}");
    (header, rows)
}

/// The header and numeric rows of a simulation CSV, and each row's status.
fn parse_csv_with_status(text: &str) -> (Vec<String>, Vec<Vec<f64>>, Vec<String>) {
    let mut lines = text.lines();
    let mut header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    assert_eq!(
        header.pop().as_deref(),
        Some("status"),
        "the last column is the status"
    );
    let (mut rows, mut statuses) = (Vec::new(), Vec::new());
    for line in lines {
        let (values, status) = line.rsplit_once(',').unwrap();
        rows.push(
            values
                .split(',')
                .map(|v| v.parse::<f64>().unwrap())
                .collect(),
        );
        statuses.push(status.to_owned());
    }
    (header, rows, statuses)
}

#[test]
fn simulate_rigid_body_csv_has_the_state_columns_and_every_sample() {
    let temp = scratch("brick-csv");
    let dir = temp.path();
    let csv = dir.join("brick.csv");
    let output = flightgen(&["simulate", BRICK, "--csv", csv.to_str().unwrap()]);
    assert!(output.status.success(), "{}", stderr(&output));
    let (header, rows) = parse_csv(&std::fs::read_to_string(&csv).unwrap());
    assert_eq!(header.join(","), STATES, "a rigid body has no air data");
    assert_eq!(rows.len(), 301, "0 to 30 s every 0.1 s");
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), 13);
        assert!(row.iter().all(|v| v.is_finite()));
        assert!((row[0] - 0.1 * k as f64).abs() < 1e-12);
        let psi = row[9];
        assert!(psi > -std::f64::consts::PI && psi <= std::f64::consts::PI);
    }
    // p at t = 1 s, deg/s: the NESC reference value 4.2588 (to its digits).
    assert!((rows[10][4].to_degrees() - 4.2588).abs() <= 0.5e-4);
}

#[test]
fn simulate_aircraft_csv_adds_air_data_and_linear_columns() {
    let output = flightgen(&["simulate", DOUBLET, "--linear", "--csv", "-"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let (header, rows) = parse_csv(&String::from_utf8_lossy(&output.stdout));
    let linear: Vec<String> = STATES
        .split(',')
        .skip(1)
        .map(|s| format!("lin_{s}"))
        .collect();
    let expected = format!("{STATES},V,alpha,beta,h,{}", linear.join(","));
    assert_eq!(header.join(","), expected);
    assert_eq!(rows.len(), 601);
    for row in &rows {
        assert_eq!(row.len(), header.len());
        assert!(row.iter().all(|v| v.is_finite()));
        // V and h are the states' own: V = |(u, v, w)|, h = −z_d.
        assert!((row[13] - (row[1].powi(2) + row[2].powi(2) + row[3].powi(2)).sqrt()).abs() < 1e-9);
        assert_eq!(row[16], -row[12]);
    }
    assert_eq!(rows[0][1..13], rows[0][17..29], "same start");
}

#[test]
fn simulate_json_summarises_the_run_and_takes_the_integrator_override() {
    for (method, expected) in [(None, "dopri5"), (Some("rk4"), "rk4")] {
        let mut args = vec!["simulate", DOUBLET, "--json"];
        if let Some(method) = method {
            args.extend(["--integrator", method]);
        }
        let value = stdout_json(&flightgen(&args));
        assert_eq!(value["integrator"]["method"], expected);
        assert_eq!(value["samples"], 601);
        assert_eq!(value["vehicle"], "coefficients");
        assert!(value["steps"].as_u64().unwrap() >= 600);
        assert_eq!(value["final"]["t"], 60.0);
        assert!(value["final"]["state"]["theta"]
            .as_f64()
            .unwrap()
            .is_finite());
        assert!(value["trim"]["throttle"].as_f64().unwrap() > 0.0);
    }
}

#[test]
fn simulate_and_sweep_plots_are_pngs() {
    let temp = scratch("plots");
    let dir = temp.path();
    let simulate_png = dir.join("doublet.png");
    let sweep_png = dir.join("sweep.png");
    let output = flightgen(&[
        "simulate",
        DOUBLET,
        "--linear",
        "--plot",
        simulate_png.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    let output = flightgen(&[
        "sweep",
        B747,
        "--speed",
        "200:260:3",
        "--altitude",
        "10000:12000:2",
        "--plot",
        sweep_png.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    for png in [simulate_png, sweep_png] {
        let bytes = std::fs::read(&png).unwrap();
        assert!(bytes.starts_with(b"\x89PNG\r\n\x1a\n"), "{}", png.display());
        assert!(bytes.len() > 10_000, "a real picture, not an empty canvas");
    }
    let output = flightgen(&[
        "simulate",
        DOUBLET,
        "--plot",
        dir.join("plot.jpg").to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains(".png"), "{}", stderr(&output));
}

#[test]
fn simulate_bad_input_exits_2_and_names_the_problem() {
    let temp = scratch("bad-scenario");
    let dir = temp.path();
    let missing = flightgen(&["simulate", "no/such/scenario.toml"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(
        stderr(&missing).contains("no/such/scenario.toml"),
        "{}",
        stderr(&missing)
    );

    let text = std::fs::read_to_string(repo_root().join(DOUBLET)).unwrap();
    let misspelt = dir.join("misspelt.toml");
    std::fs::write(
        &misspelt,
        text.replace("output_interval", "output_intreval"),
    )
    .unwrap();
    let output = flightgen(&["simulate", misspelt.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(2));
    let message = stderr(&output);
    assert!(
        message.contains("misspelt.toml:") && message.contains("output_intreval"),
        "{message}"
    );

    let aircraft_as_scenario = flightgen(&["simulate", B747]);
    assert_eq!(aircraft_as_scenario.status.code(), Some(2));
    assert!(
        stderr(&aircraft_as_scenario).contains("scenario"),
        "{}",
        stderr(&aircraft_as_scenario)
    );

    let linear_rigid_body = flightgen(&["simulate", BRICK, "--linear"]);
    assert_eq!(linear_rigid_body.status.code(), Some(2));
    assert!(
        stderr(&linear_rigid_body).contains("trim"),
        "{}",
        stderr(&linear_rigid_body)
    );

    let bad_integrator = flightgen(&["simulate", BRICK, "--integrator", "euler"]);
    assert_eq!(bad_integrator.status.code(), Some(2));
}

/// A rigid body pitching up at 1 rad/s from level, which a pitching moment
/// of 1e300 N·m from t = 1.5 s spins up until its state overflows: the run
/// stops, non-finite, a few RK4 steps later.
const DIVERGING_BODY: &str = r#"
kind = "scenario"
name = "diverging brick"
duration = 3.0
output_interval = 0.1

[vehicle]
rigid_body = { mass = 1.0, g = 0.0, ix = 1.0, iy = 1.0, iz = 1.0, ixz = 0.0 }

[initial]
state = { u = 0.0, v = 0.0, w = 0.0, p = 0.0, q = 1.0, r = 0.0, phi = 0.0, theta = 0.0, psi = 0.0, x_n = 0.0, y_e = 0.0, z_d = 0.0 }

[[input]]
channel = "M"
shape = "step"
start = 1.5
amplitude = 1e300

[integrator]
method = "rk4"
step = 0.01
"#;

#[test]
fn a_run_that_stops_still_writes_what_it_flew() {
    let temp = scratch("diverging");
    let dir = temp.path();
    let scenario = dir.join("diverging.toml");
    std::fs::write(&scenario, DIVERGING_BODY).unwrap();
    let (csv, png) = (dir.join("out.csv"), dir.join("out.png"));
    std::fs::write(&csv, "previous results\n").unwrap();
    std::fs::write(&png, "previous plot\n").unwrap();
    let output = flightgen(&[
        "simulate",
        scenario.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(1), "a failed run, not bad input");
    let message = stderr(&output);
    assert!(message.contains("non-finite"), "{message}");
    let stop: f64 = message
        .split("stopped at t = ")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|t| t.parse().ok())
        .unwrap_or_else(|| panic!("no stop time in {message}"));
    assert!((1.5..1.6).contains(&stop), "stopped at t = {stop}");
    // Every sample up to the stop is written, the last marked `stopped`.
    let (_, rows, statuses) = parse_csv_with_status(&std::fs::read_to_string(&csv).unwrap());
    let last = rows.last().unwrap()[0];
    assert!(
        last <= stop && last > 1.4,
        "the last sample before the stop: t = {last}"
    );
    assert_eq!(statuses.last().map(String::as_str), Some("stopped"));
    assert!(statuses[..statuses.len() - 1].iter().all(|s| s == "ok"));
    assert!(
        std::fs::read(&png).unwrap().starts_with(b"\x89PNG"),
        "the plot is written"
    );
    assert!(String::from_utf8_lossy(&output.stdout).contains("STOPPED"));
    // No temporary file is left behind.
    let leftovers: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(leftovers.len(), 3, "{leftovers:?}");
}

/// `flightgen sweep` of the 747 over `speed` × `altitude`, the CSV into
/// `dir`: the run and the CSV's path.
fn sweep_to_csv(dir: &Path, speed: &str, altitude: &str) -> (Output, PathBuf) {
    let csv = dir.join("sweep.csv");
    let output = flightgen(&[
        "sweep",
        B747,
        "--speed",
        speed,
        "--altitude",
        altitude,
        "--csv",
        csv.to_str().unwrap(),
    ]);
    (output, csv)
}

#[test]
fn sweep_csv_has_a_row_per_point_and_mode_and_a_reason_for_each_failure() {
    let temp = scratch("sweep-csv");
    let dir = temp.path();
    // 60 m/s is below the 747's stall at every altitude: those points fail
    // and the sweep carries on.
    let (output, csv) = sweep_to_csv(dir, "60:240:2", "8000:12000:2");
    assert!(output.status.success(), "{}", stderr(&output));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().unwrap(),
        "speed,altitude,mode,re,im,wn,zeta,period,time_constant,time_to_half,time_to_double,status,reason"
    );
    let rows: Vec<&str> = lines.collect();
    let failed: Vec<&&str> = rows.iter().filter(|r| r.contains(",no_trim,")).collect();
    assert_eq!(failed.len(), 2, "one row for each 60 m/s point:\n{text}");
    assert!(
        failed
            .iter()
            .all(|r| r.starts_with("60,") && r.contains("stall")),
        "{text}"
    );
    let ok = rows.iter().filter(|r| r.contains(",ok,")).count();
    assert_eq!(
        ok,
        2 * 5,
        "five modes at each of the two 240 m/s points:\n{text}"
    );
    assert_eq!(rows.len(), ok + failed.len());
}

#[test]
fn sweep_json_lists_every_row() {
    let value = stdout_json(&flightgen(&[
        "sweep",
        B747,
        "--speed",
        "230:240:2",
        "--altitude",
        "12192:12192:1",
        "--json",
    ]));
    assert_eq!(value["points"], 2);
    let rows = value["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 10);
    for row in rows {
        assert_eq!(row["status"], "ok");
        let (re, im) = (row["re"].as_f64().unwrap(), row["im"].as_f64().unwrap());
        assert!(im >= 0.0);
        if row["oscillatory"] == true {
            let wn = row["wn"].as_f64().unwrap();
            assert!((wn - re.hypot(im)).abs() <= 1e-12 * wn.max(1.0));
        } else {
            let tau = row["time_constant"].as_f64().unwrap();
            assert!(row["wn"].is_null() && (tau * re.abs() - 1.0).abs() <= 1e-12);
        }
    }
}

#[test]
fn sweep_bad_ranges_and_files_exit_2() {
    for (range, needle) in [
        ("150:250", "FIRST:LAST:COUNT"),
        ("a:250:3", "FIRST"),
        ("150:250:0", "COUNT"),
        ("150:250:2.5", "COUNT"),
        ("250:150:3", "LAST is below FIRST"),
    ] {
        let output = flightgen(&[
            "sweep",
            B747,
            "--speed",
            range,
            "--altitude",
            "10000:12000:2",
        ]);
        assert_eq!(output.status.code(), Some(2), "{range}");
        assert!(
            stderr(&output).contains(needle),
            "{range}: {}",
            stderr(&output)
        );
    }
    let missing = flightgen(&[
        "sweep",
        "no/such.toml",
        "--speed",
        "200:250:2",
        "--altitude",
        "10000:12000:2",
    ]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(stderr(&missing).contains("no/such.toml"));
    let table = flightgen(&[
        "sweep",
        "core/aircraft/b747-etkin-m08-40kft.toml",
        "--speed",
        "200:250:2",
        "--altitude",
        "10000:12000:2",
    ]);
    assert_eq!(table.status.code(), Some(2));
    assert!(stderr(&table).contains("derivative table"));
}

#[test]
fn sweep_where_nothing_trims_fails_and_keeps_the_old_csv() {
    let temp = scratch("sweep-none");
    let dir = temp.path();
    let csv = dir.join("sweep.csv");
    std::fs::write(&csv, "previous\n").unwrap();
    let output = flightgen(&[
        "sweep",
        B747,
        "--speed",
        "60:70:2",
        "--altitude",
        "10000:12000:2",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(1));
    assert!(stderr(&output).contains("no point"), "{}", stderr(&output));
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), "previous\n");
}

#[test]
fn every_new_subcommand_has_help() {
    for (command, options) in [
        (
            "simulate",
            &["--csv", "--plot", "--json", "--linear", "--integrator"][..],
        ),
        (
            "sweep",
            &[
                "--speed",
                "--altitude",
                "--gamma",
                "--csv",
                "--plot",
                "--json",
            ][..],
        ),
    ] {
        let output = flightgen(&[command, "--help"]);
        assert!(output.status.success());
        let text = String::from_utf8_lossy(&output.stdout);
        for option in options {
            assert!(text.contains(option), "{command} --help lacks {option}");
        }
    }
}

#[test]
fn sweep_and_trim_refuse_the_same_invalid_request_with_exit_2() {
    let trim = flightgen(&["trim", B747, "--speed", "200", "--altitude", "40000"]);
    assert_eq!(trim.status.code(), Some(2));
    let temp = scratch("sweep-invalid");
    let dir = temp.path();
    let (sweep, csv) = sweep_to_csv(dir, "200:220:2", "30000:40000:2");
    assert_eq!(sweep.status.code(), Some(2), "{}", stderr(&sweep));
    // The same reason as trim's, and the grid point it came from.
    let reason = stderr(&trim)
        .trim_start_matches("error: ")
        .trim()
        .to_owned();
    assert!(
        stderr(&sweep).contains(&reason) && stderr(&sweep).contains("h = 40000 m"),
        "{}",
        stderr(&sweep)
    );
    assert!(!csv.exists(), "nothing written");
}

#[test]
fn sweep_rows_without_a_trim_have_empty_fields_and_the_summary_counts_right() {
    let grid = [
        "sweep",
        B747,
        "--speed",
        "60:240:2",
        "--altitude",
        "12000:12000:1",
    ];
    let output = flightgen(&grid);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(!text.to_lowercase().contains("nan"), "{text}");
    assert!(
        text.lines().next().unwrap().contains("2 points, 1 trimmed"),
        "{text}"
    );
    let failed = text.lines().find(|l| l.contains("no_trim")).unwrap();
    let fields: Vec<&str> = failed.split_whitespace().collect();
    assert_eq!(&fields[..3], ["60.00", "12000.0", "no_trim:"], "{failed}");

    let mut json_args = grid.to_vec();
    json_args.push("--json");
    let value = stdout_json(&flightgen(&json_args));
    let failed = &value["rows"][0];
    assert_eq!(failed["status"], "no_trim");
    for key in ["re", "im", "wn", "zeta", "time_constant"] {
        assert!(
            failed.get(key).is_none_or(|v| v.is_null()),
            "{key}: {failed}"
        );
    }

    let one = flightgen(&[
        "sweep",
        B747,
        "--speed",
        "230:230:1",
        "--altitude",
        "12000:12000:1",
    ]);
    let text = String::from_utf8_lossy(&one.stdout);
    assert!(
        text.lines().next().unwrap().contains("1 point, 1 trimmed"),
        "{text}"
    );
}

#[test]
fn sweep_csv_to_a_file_keeps_the_rows_out_of_stdout() {
    let temp = scratch("sweep-quiet");
    let dir = temp.path();
    let (output, csv) = sweep_to_csv(dir, "200:240:3", "10000:12000:2");
    assert!(output.status.success(), "{}", stderr(&output));
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(text.contains("6 points, 6 trimmed"), "{text}");
    assert!(!text.contains("short_period"), "no rows on stdout:\n{text}");
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap().lines().count(),
        1 + 6 * 5
    );
    // `--csv -` prints the CSV itself, and only it.
    let stdout = flightgen(&[
        "sweep",
        B747,
        "--speed",
        "200:240:3",
        "--altitude",
        "10000:12000:2",
        "--csv",
        "-",
    ]);
    let text = String::from_utf8_lossy(&stdout.stdout);
    assert!(text.starts_with("speed,altitude,mode,"), "{text}");
    assert_eq!(text.lines().count(), 1 + 6 * 5);
}

#[test]
fn an_unwritable_output_names_the_destination_not_the_temporary_file() {
    let temp = scratch("unwritable");
    let dir = temp.path();
    let missing = dir.join("no-such-dir");
    for (option, file) in [("--csv", "out.csv"), ("--plot", "out.png")] {
        let target = missing.join(file);
        let output = flightgen(&["simulate", DOUBLET, option, target.to_str().unwrap()]);
        assert_eq!(output.status.code(), Some(2), "{option}");
        let message = stderr(&output);
        assert!(
            message.contains(&format!("cannot write {}", target.display()))
                && message.contains(&format!(
                    "the directory {} does not exist",
                    missing.display()
                ))
                && !message.contains(".tmp")
                && !message.contains(".flightgen-plot-"),
            "{message}"
        );
    }
    let output = flightgen(&["simulate", DOUBLET, "--csv", dir.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains("is a directory"),
        "{}",
        stderr(&output)
    );
    let leftovers = std::fs::read_dir(dir).unwrap().count();
    assert_eq!(leftovers, 0, "no temporary file left behind");
}

#[test]
fn simulate_summary_gives_units() {
    let output = flightgen(&["simulate", DOUBLET]);
    assert!(output.status.success(), "{}", stderr(&output));
    let text = String::from_utf8_lossy(&output.stdout);
    let unit_of = |name: &str| -> String {
        let line = text
            .lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("no {name} in\n{text}"));
        line.split_whitespace().nth(2).unwrap_or("").to_owned()
    };
    for (name, unit) in [
        ("u", "m/s"),
        ("q", "rad/s"),
        ("theta", "rad"),
        ("z_d", "m"),
        ("V", "m/s"),
        ("alpha", "rad"),
        ("h", "m"),
    ] {
        assert_eq!(unit_of(name), unit, "{name}\n{text}");
    }
    assert!(text.contains("°)"), "angles also in degrees:\n{text}");
    // The run starts from a trim, and says which.
    assert!(
        text.contains("start                trim at V 236.056 m/s, h 12192.0 m"),
        "{text}"
    );
    // The brick falls straight down: its north and east positions are the
    // round-off of zero against the 4 km it fell, and print as 0.
    let brick = flightgen(&["simulate", BRICK]);
    let text = String::from_utf8_lossy(&brick.stdout);
    for name in ["x_n", "y_e"] {
        let line = text
            .lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap();
        assert_eq!(line.split_whitespace().nth(1), Some("0"), "{line}");
    }
}

/// Width and height of a PNG, from its IHDR chunk.
fn png_size(path: &Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap();
    assert!(
        bytes.starts_with(b"\x89PNG\r\n\x1a\n"),
        "{}",
        path.display()
    );
    let word = |at: usize| u32::from_be_bytes(bytes[at..at + 4].try_into().unwrap());
    (word(16), word(20))
}

#[test]
fn the_doublet_plot_shows_the_input_that_drives_it() {
    let temp = scratch("input-panel");
    let dir = temp.path();
    // The same run without its doublet: no input, so its controls as flown
    // take the inputs' row (two panels: angles and throttle).
    let text = std::fs::read_to_string(repo_root().join(DOUBLET)).unwrap();
    let without = text.split("[[input]]").next().unwrap().to_owned()
        + &text[text.find("[integrator]").unwrap()..];
    let aircraft = repo_root().join("core/aircraft/b747.toml");
    let without = without.replace("../aircraft/b747.toml", aircraft.to_str().unwrap());
    let quiet = dir.join("quiet.toml");
    std::fs::write(&quiet, without).unwrap();
    let (with_png, without_png) = (dir.join("doublet.png"), dir.join("quiet.png"));
    for (scenario, png) in [
        (DOUBLET, &with_png),
        (quiet.to_str().unwrap(), &without_png),
    ] {
        let output = flightgen(&["simulate", scenario, "--plot", png.to_str().unwrap()]);
        assert!(output.status.success(), "{}", stderr(&output));
    }
    let (with, without) = (png_size(&with_png), png_size(&without_png));
    assert_eq!(with, without, "a row of controls in either plot");
    // Without any controls row the plot would be one row shorter: the
    // rigid body's plot (rates, attitude, velocity, altitude) has two rows.
    let brick_png = dir.join("brick.png");
    let output = flightgen(&["simulate", BRICK, "--plot", brick_png.to_str().unwrap()]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(png_size(&brick_png).1 < without.1);
}

#[test]
fn a_moved_scenario_names_the_field_and_the_rule_and_may_name_a_shipped_aircraft() {
    let temp = scratch("moved-scenario");
    let dir = temp.path();
    let original =
        std::fs::read_to_string(repo_root().join("core/scenarios/b747-elevator-doublet.toml"))
            .unwrap();
    let moved = dir.join("doublet.toml");
    std::fs::write(&moved, &original).unwrap();
    let output = flightgen(&["simulate", moved.to_str().unwrap(), "--json"]);
    assert_eq!(output.status.code(), Some(2));
    let message = stderr(&output);
    for phrase in [
        "field `vehicle.aircraft`",
        "relative to this scenario file's folder",
        "no such file",
        "`b747`",
    ] {
        assert!(message.contains(phrase), "{phrase:?} in {message}");
    }

    let shipped = dir.join("shipped.toml");
    let by_name = original.replace("\"../aircraft/b747.toml\"", "\"b747\"");
    assert_ne!(by_name, original, "the scenario names its aircraft by path");
    std::fs::write(&shipped, by_name).unwrap();
    let from_name = stdout_json(&flightgen(&[
        "simulate",
        shipped.to_str().unwrap(),
        "--json",
    ]));
    let from_path = stdout_json(&flightgen(&[
        "simulate",
        "core/scenarios/b747-elevator-doublet.toml",
        "--json",
    ]));
    // The shipped aircraft is the file: the same run, sample for sample.
    assert!(from_name["final"]["state"].is_object(), "{from_name}");
    assert_eq!(from_name["final"], from_path["final"]);
}

/// `--plot` of a round-Earth run: the ground track across the top, then
/// altitude, airspeed, Euler angles, rates and α, β in two columns of
/// 640 × 360 px under the 44 px title.
#[test]
fn a_round_earth_run_draws_its_ground_track_and_time_histories() {
    let temp = scratch("round-earth-plot");
    let dir = temp.path();
    let png = dir.join("brick.png");
    let output = flightgen(&[
        "simulate",
        "core/scenarios/nesc/atmos-02.toml",
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(String::from_utf8_lossy(&output.stdout).contains("plot"));
    let bytes = std::fs::read(&png).unwrap();
    assert!(bytes.starts_with(b"\x89PNG"), "a PNG");
    let dimension = |at: usize| u32::from_be_bytes(bytes[at..at + 4].try_into().unwrap());
    assert_eq!((dimension(16), dimension(20)), (2 * 640, 4 * 360 + 44));
}
