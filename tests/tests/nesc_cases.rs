//! NESC atmospheric check cases 1–10 (NASA/TM-2015-218675) through the
//! library: each `core/scenarios/nesc/atmos-NN.toml`, run by
//! `simulate_earth`, lies at every second inside the range the published
//! simulators span (tests/data/nesc/), widened by the per-quantity margins of
//! `flightgen::nesc::MARGINS`, for every quantity a simulator publishes. Also
//! the flat-Earth case-2 scenario flown over WGS-84 by the override.

use flightgen::nesc::{check_run, ColumnCheck, Table, COLUMNS};
use flightgen::simulate::{simulate_earth, Earth, Options, Scenario};
use flightgen_tests::nesc_scenarios::{reference_directory, scenario_path};
use flightgen_tests::repo_root;

fn references(n: u32) -> Vec<Table> {
    let directory = repo_root()
        .join("tests/data/nesc")
        .join(reference_directory(n));
    Table::read_directory(&directory).expect("the reference files")
}

/// Every checked column inside, each at all 31 seconds.
fn assert_inside(what: &str, results: &[ColumnCheck], references: &[Table]) {
    let outside: Vec<String> = results
        .iter()
        .filter(|c| !c.passes())
        .map(|c| format!("{}: {:?}", c.name, c.worst))
        .collect();
    assert!(
        outside.is_empty(),
        "{what}: outside the simulators' range:\n{}",
        outside.join("\n")
    );
    for name in &COLUMNS[1..] {
        let published = references.iter().any(|t| t.column(name).is_some());
        let checked = results
            .iter()
            .find(|c| c.name == *name)
            .map_or(0, |c| c.checked);
        assert_eq!(
            checked,
            if published { 31 } else { 0 },
            "{what}: {name} at every second"
        );
    }
}

fn case(n: u32) {
    let scenario = Scenario::load(repo_root().join(scenario_path(n))).expect("the scenario");
    let run = simulate_earth(&scenario, &Options::default()).expect("the run");
    assert_eq!(run.samples.len(), 301, "samples every 0.1 s");
    let references = references(n);
    assert_inside(
        &scenario_path(n),
        &check_run(&run, &references),
        &references,
    );
}

#[test]
fn case_01_dropped_sphere() {
    case(1);
}
#[test]
fn case_02_tumbling_brick_without_damping() {
    case(2);
}
#[test]
fn case_03_tumbling_brick_with_damping() {
    case(3);
}
#[test]
fn case_04_sphere_over_a_non_rotating_round_earth() {
    case(4);
}
#[test]
fn case_05_sphere_over_a_rotating_round_earth() {
    case(5);
}
#[test]
fn case_06_sphere_over_the_wgs84_ellipsoid() {
    case(6);
}
#[test]
fn case_07_sphere_in_a_steady_wind() {
    case(7);
}
#[test]
fn case_08_sphere_in_a_wind_shear() {
    case(8);
}
#[test]
fn case_09_eastward_cannonball() {
    case(9);
}
#[test]
fn case_10_northward_cannonball() {
    case(10);
}

/// The flat-Earth case-2 scenario, its brick started over latitude 0,
/// longitude 0, flown over WGS-84: case 2's reference range.
#[test]
fn flat_case_2_scenario_over_wgs84() {
    let path = repo_root().join("core/scenarios/nesc-case2-tumbling-brick.toml");
    let scenario = Scenario::load(path).expect("the scenario");
    let options = Options {
        earth: Some(Earth::Wgs84),
        ..Options::default()
    };
    let run = simulate_earth(&scenario, &options).expect("the run");
    let references = references(2);
    assert_inside(
        "case 2 over wgs84",
        &check_run(&run, &references),
        &references,
    );
}

/// The check has teeth: case 6 flown over the sphere instead of WGS-84 lands
/// outside the range (gravity, altitude, position).
#[test]
fn the_wrong_earth_fails_the_check() {
    let scenario = Scenario::load(repo_root().join(scenario_path(6))).expect("the scenario");
    let options = Options {
        earth: Some(Earth::Sphere),
        ..Options::default()
    };
    let run = simulate_earth(&scenario, &options).expect("the run");
    let failing: Vec<String> = check_run(&run, &references(6))
        .into_iter()
        .filter(|c| !c.passes())
        .map(|c| c.name)
        .collect();
    for name in ["localGravity_ft_s2", "altitudeMsl_ft", "gePosition_ft_X"] {
        assert!(
            failing.iter().any(|f| f == name),
            "{name} passes over the sphere: {failing:?}"
        );
    }
}
