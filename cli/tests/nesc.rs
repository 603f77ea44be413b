//! The real `flightgen` binary on the NESC check cases: `simulate --format
//! nesc` writes the cases' columns, which `check-case` passes against the
//! simulators' files; a doctored file fails; bad input exits 2.

use std::process::{Command, Output};

use flightgen_tests::repo_root;

fn flightgen(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_flightgen"))
        .args(args)
        .current_dir(repo_root())
        .output()
        .expect("flightgen runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// A fresh directory for one test's files, removed when it is dropped.
fn scratch(test: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("flightgen-nesc-{test}-"))
        .tempdir()
        .unwrap()
}

const CASE_6: &str = "core/scenarios/nesc/atmos-06.toml";
const CASE_6_DATA: &str = "tests/data/nesc/Atmos_06_DroppedSphereEllipsoidalNoWind";

/// simulate --format nesc, then check-case on the file it wrote.
fn simulate_and_check(
    test: &str,
    simulate: &[&str],
    scenario: &str,
    data: &str,
) -> (String, Output) {
    let temp = scratch(test);
    let out = temp.path().join("out.csv");
    let out_text = out.to_str().unwrap();
    let mut args = vec!["simulate"];
    args.extend(simulate);
    args.extend(["--format", "nesc", "--csv", out_text]);
    let run = flightgen(&args);
    assert!(run.status.success(), "simulate: {}", text(&run.stderr));
    let written = std::fs::read_to_string(&out).unwrap();
    let check = flightgen(&["check-case", scenario, data, "--candidate", out_text]);
    (written, check)
}

/// Case 11, the trimmed NESC F-16: `check-case` trims, flies 180 s and
/// passes every column the simulators publish.
#[test]
fn case_11_f16_trim_passes_check_case() {
    let check = flightgen(&[
        "check-case",
        "core/scenarios/nesc/atmos-11.toml",
        "tests/data/nesc/Atmos_11_TrimCheckSubsonicF16",
    ]);
    assert!(
        check.status.success(),
        "{}{}",
        text(&check.stdout),
        text(&check.stderr)
    );
    let report = text(&check.stdout);
    assert_eq!(
        report.lines().filter(|l| l.ends_with(" pass")).count(),
        24,
        "{report}"
    );
}

/// Cases 13.1–13.4, 15 and 16, the NESC F-16 with its control law in the
/// loop: `check-case` trims, flies with the law and passes every column.
#[test]
fn closed_loop_cases_pass_check_case() {
    let keys = flightgen_tests::nesc_scenarios::closed_loop_cases();
    assert_eq!(keys, ["13p1", "13p2", "13p3", "13p4", "15", "16"]);
    for key in keys {
        let scenario = flightgen_tests::nesc_scenarios::case_scenario_path(&key);
        let data = format!(
            "tests/data/nesc/{}",
            flightgen_tests::nesc_scenarios::reference_directory(&key)
        );
        let check = flightgen(&["check-case", &scenario, &data]);
        let report = text(&check.stdout);
        assert!(
            check.status.success(),
            "{scenario}: {report}{}",
            text(&check.stderr)
        );
        assert_eq!(
            report.lines().filter(|l| l.ends_with(" pass")).count(),
            24,
            "{report}"
        );
    }
}

#[test]
fn case_6_written_in_nesc_format_passes_check_case() {
    let (written, check) = simulate_and_check("case6", &[CASE_6], CASE_6, CASE_6_DATA);
    let header: Vec<&str> = written.lines().next().unwrap().split(',').collect();
    assert_eq!(header, flightgen::nesc::COLUMNS);
    assert_eq!(
        written.lines().count(),
        302,
        "a header and a row every 0.1 s for 30 s"
    );
    assert!(
        check.status.success(),
        "{}{}",
        text(&check.stdout),
        text(&check.stderr)
    );
    let report = text(&check.stdout);
    assert_eq!(
        report.lines().filter(|l| l.ends_with(" pass")).count(),
        24,
        "{report}"
    );
    assert!(!report.contains("FAIL"));
}

#[test]
fn the_flat_case_2_scenario_over_wgs84_passes_case_2() {
    let scenario = "core/scenarios/nesc-case2-tumbling-brick.toml";
    let data = "tests/data/nesc/Atmos_02_TumblingBrickNoDamping";
    let (_, check) = simulate_and_check(
        "case2",
        &[scenario, "--earth", "wgs84"],
        "core/scenarios/nesc/atmos-02.toml",
        data,
    );
    assert!(
        check.status.success(),
        "{}{}",
        text(&check.stdout),
        text(&check.stderr)
    );
}

#[test]
fn a_doctored_candidate_fails_with_exit_1_naming_the_column() {
    let temp = scratch("doctored");
    let dir = temp.path();
    let (written, _) = simulate_and_check("doctored-run", &[CASE_6], CASE_6, CASE_6_DATA);
    let column = written
        .lines()
        .next()
        .unwrap()
        .split(',')
        .position(|c| c == "altitudeMsl_ft")
        .unwrap();
    let doctored: String = written
        .lines()
        .enumerate()
        .map(|(i, line)| {
            let mut fields: Vec<String> = line.split(',').map(str::to_owned).collect();
            if i > 0 {
                // One foot high: 100 times the altitude margin.
                fields[column] = (fields[column].parse::<f64>().unwrap() + 1.0).to_string();
            }
            fields.join(",") + "\n"
        })
        .collect();
    let path = dir.join("doctored.csv");
    std::fs::write(&path, doctored).unwrap();
    let check = flightgen(&[
        "check-case",
        CASE_6,
        CASE_6_DATA,
        "--candidate",
        path.to_str().unwrap(),
    ]);
    assert_eq!(check.status.code(), Some(1), "{}", text(&check.stderr));
    let report = text(&check.stdout);
    let line = report
        .lines()
        .find(|l| l.trim_start().starts_with("altitudeMsl_ft"))
        .unwrap();
    assert!(line.ends_with("FAIL"), "{line}");
    assert_eq!(report.matches("FAIL").count(), 1, "{report}");
}

#[test]
fn bad_input_exits_2() {
    let missing = flightgen(&["check-case", CASE_6, "tests/data/nesc/no-such-case"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(
        text(&missing.stderr).contains("no-such-case"),
        "{}",
        text(&missing.stderr)
    );
    let flat = flightgen(&[
        "simulate",
        "core/scenarios/b747-elevator-doublet.toml",
        "--format",
        "nesc",
        "--csv",
        "-",
    ]);
    assert_eq!(flat.status.code(), Some(2));
    assert!(
        text(&flat.stderr).contains("--format nesc"),
        "{}",
        text(&flat.stderr)
    );
}

#[test]
fn si_csv_and_json_of_a_round_earth_run_name_the_kernels_labels() {
    use flightgen::generated::{earth_wgs84_outputs, earth_wgs84_xdot};
    let csv = flightgen(&["simulate", CASE_6, "--csv", "-"]);
    assert!(csv.status.success(), "{}", text(&csv.stderr));
    let csv = text(&csv.stdout);
    let expected: Vec<&str> = std::iter::once("t")
        .chain(earth_wgs84_xdot::X_ROW_LABELS)
        .chain(earth_wgs84_outputs::Y_ROW_LABELS)
        .collect();
    assert_eq!(csv.lines().next().unwrap(), expected.join(","));
    assert_eq!(csv.lines().count(), 302);
    let json = flightgen(&["simulate", CASE_6, "--json"]);
    let value: serde_json::Value = serde_json::from_slice(&json.stdout).expect("JSON");
    assert_eq!(value["earth"], "wgs84");
    let h = value["final"]["outputs"]["h"].as_f64().unwrap();
    // Case 6 falls from 9,144 m to about 4,964 m in 30 s (sim_01: 16,284.7 ft).
    assert!((4_900.0..5_000.0).contains(&h), "h = {h}");
}

#[test]
fn check_case_json_gives_each_columns_verdict_and_worst_excess() {
    let output = flightgen(&[
        "check-case",
        "core/scenarios/nesc/atmos-06.toml",
        "tests/data/nesc/Atmos_06_DroppedSphereEllipsoidalNoWind",
        "--json",
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let value: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let columns = value["columns"].as_array().unwrap();
    assert_eq!(value["checked"].as_u64().unwrap() as usize, columns.len());
    assert_eq!(value["passes"], true);
    for column in columns {
        // A published column passes exactly when its worst excess is within the margin.
        let excess = column["worst_excess"].as_f64().unwrap();
        assert_eq!(column["passes"], excess <= 0.0, "{column}");
        let [low, high] = [0, 1].map(|i| column["range"][i].as_f64().unwrap());
        assert!(low <= high, "{column}");
    }
}

#[test]
fn check_case_refuses_another_cases_references_and_flat_scenarios() {
    let other = flightgen(&[
        "check-case",
        "core/scenarios/nesc/atmos-02.toml",
        "tests/data/nesc/Atmos_06_DroppedSphereEllipsoidalNoWind",
    ]);
    assert_eq!(other.status.code(), Some(2));
    let message = String::from_utf8_lossy(&other.stderr);
    assert!(
        message.contains("case 02") && message.contains("case 06"),
        "{message}"
    );
    let flat = flightgen(&[
        "check-case",
        "core/scenarios/b747-elevator-doublet.toml",
        "tests/data/nesc/Atmos_06_DroppedSphereEllipsoidalNoWind",
    ]);
    assert_eq!(flat.status.code(), Some(2));
    let message = String::from_utf8_lossy(&flat.stderr);
    assert!(
        message.contains("flat Earth") && !message.contains("flightgen::"),
        "{message}"
    );
}

/// `linearize` and `modes` on a scenario with a law: the closed loop of
/// case 13.1 at the case-11 trim, its JSON the library's matrices (A + B K
/// of the JSON's A, B and K is its `closed`), every closed-loop root stable
/// or neutral; bad input exits 2 naming what to change.
#[test]
fn linearize_and_modes_of_a_scenario_give_its_closed_loop() {
    const CASE_13: &str = "core/scenarios/nesc/atmos-13p1.toml";
    let json = |args: &[&str]| -> serde_json::Value {
        let out = flightgen(args);
        assert!(out.status.success(), "{args:?}: {}", text(&out.stderr));
        serde_json::from_slice(&out.stdout).expect("JSON")
    };
    let linear = json(&["linearize", CASE_13, "--json"]);
    let matrix = |value: &serde_json::Value| -> Vec<Vec<f64>> {
        serde_json::from_value(value.clone()).expect("a matrix")
    };
    let (a, b, k) = (
        matrix(&linear["A"]),
        matrix(&linear["B"]),
        matrix(&linear["K"]),
    );
    let closed = matrix(&linear["closed"]["matrix"]);
    assert_eq!(linear["states"].as_array().map(Vec::len), Some(13));
    assert_eq!(linear["law"], "nesc_f16_autopilot_control");
    for i in 0..13 {
        for j in 0..13 {
            let bk: f64 = (0..4).map(|c| b[i][c] * k[c][j]).sum();
            let expected = a[i][j] + bk;
            assert!(
                (closed[i][j] - expected).abs() <= 1e-9 * expected.abs().max(1.0),
                "[{i}][{j}]"
            );
        }
    }
    let modes = json(&["modes", CASE_13, "--json"]);
    for loop_ in ["closed_loop", "open_loop"] {
        let roots = modes[loop_].as_array().expect("roots");
        assert!(!roots.is_empty(), "{loop_}");
        let largest = roots
            .iter()
            .map(|r| r["re"].as_f64().unwrap())
            .fold(f64::NEG_INFINITY, f64::max);
        assert!(largest < 1e-4, "{loop_}: largest real part {largest}");
    }
    let text_modes = flightgen(&["modes", CASE_13]);
    assert!(
        text(&text_modes.stdout).contains("closed loop, the law in it"),
        "{}",
        text(&text_modes.stdout)
    );
    for (args, names) in [
        (vec!["modes", CASE_13, "--speed", "200"], "--speed"),
        (vec!["linearize", CASE_13, "--axes", "stability"], "--axes"),
        (
            vec!["modes", "core/scenarios/f16-wgs84-level.toml"],
            "[controller]",
        ),
        (
            vec!["modes", "core/scenarios/b747-elevator-doublet.toml"],
            "controller",
        ),
    ] {
        let out = flightgen(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(
            text(&out.stderr).contains(names),
            "{args:?}: {}",
            text(&out.stderr)
        );
    }
}
