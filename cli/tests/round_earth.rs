//! `flightgen simulate` flies model files over WGS-84 through the binary
//! (core/scenarios/b747-wgs84-level.toml, f16-wgs84-level.toml): exit 0, the
//! trim it started from in the JSON summary, and the own states as CSV
//! columns after the Earth's 13. The physics of the runs is checked in
//! tests/tests/simulate_round_earth.rs.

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

#[test]
fn the_747_flies_over_wgs84_from_its_trim() {
    let output = flightgen(&["simulate", "core/scenarios/b747-wgs84-level.toml", "--json"]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let summary: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(summary["earth"], "wgs84");
    let trim = &summary["trim"];
    assert!(trim["residual"].as_f64().unwrap() <= 1e-10, "{trim}");
    assert_eq!(trim["controls"]["da"], 0.0);
    assert!(trim["theta_rad"].as_f64().unwrap() > 0.0, "{trim}");
    // 60 s later, still at its altitude to within a few metres.
    let h = summary["final"]["outputs"]["h"].as_f64().unwrap();
    assert!((h - 12_192.0).abs() < 36.0, "h {h}");
}

#[test]
fn the_f16_csv_has_its_engine_power_after_the_earths_states() {
    let output = flightgen(&[
        "simulate",
        "core/scenarios/f16-wgs84-level.toml",
        "--csv",
        "-",
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let text = String::from_utf8(output.stdout).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    assert_eq!(header[13..16], ["r", "power", "lat"]);
    assert_eq!(text.lines().count(), 1 + 61, "header and 61 samples");
}

/// The controls hold the trim's over a round Earth: a doublet's inputs are
/// refused, bad input (exit 2), naming the field.
#[test]
fn a_doublet_over_wgs84_is_refused_naming_its_inputs() {
    let output = flightgen(&[
        "simulate",
        "core/scenarios/b747-elevator-doublet.toml",
        "--earth",
        "wgs84",
    ]);
    assert_eq!(output.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("field `input`") && stderr.contains("Fix:"),
        "{stderr}"
    );
}
