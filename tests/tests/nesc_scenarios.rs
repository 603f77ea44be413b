//! `core/scenarios/nesc/atmos-NN.toml` are what `flightgen_tests::nesc_scenarios`
//! writes from `tests/data/nesc/cases.toml` (their one source), and load.
//! `NESC_SCENARIOS=write` rewrites them.

use flightgen::simulate::Scenario;
use flightgen_tests::nesc_scenarios::{case_scenario_path, cases, every_case, scenario};
use flightgen_tests::repo_root;

#[test]
fn scenario_files_are_written_from_cases_toml() {
    let cases = cases();
    let write = std::env::var_os("NESC_SCENARIOS").is_some_and(|v| v == "write");
    let mut stale = Vec::new();
    for key in every_case() {
        let path = repo_root().join(case_scenario_path(&key));
        let expected = scenario(&cases, &key);
        if write {
            std::fs::create_dir_all(path.parent().expect("a directory")).expect("mkdir");
            std::fs::write(&path, &expected).expect("write the scenario");
        }
        if std::fs::read_to_string(&path).ok().as_deref() != Some(expected.as_str()) {
            stale.push(case_scenario_path(&key));
        }
        Scenario::load(&path).unwrap_or_else(|e| panic!("{e}"));
    }
    assert!(
        stale.is_empty(),
        "not what cases.toml gives: {stale:?}; run NESC_SCENARIOS=write cargo test -p flightgen-tests --test nesc_scenarios"
    );
}
