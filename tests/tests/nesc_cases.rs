//! NESC atmospheric check cases 1–13.4, 15 and 16 (NASA/TM-2015-218675) through the
//! library: each `core/scenarios/nesc/atmos-NN.toml`, run by
//! `simulate_earth`, lies at every second inside the range the published
//! simulators span (tests/data/nesc/), widened by the per-quantity margins of
//! `flightgen::nesc::MARGINS` and the references' own start spread, for every
//! quantity a simulator publishes. Cases 11 and 12 start from the NESC
//! F-16's round-Earth trim computed in the run, itself checked against the
//! simulators' t = 0 pitch angle. Also the flat-Earth case-2 scenario flown
//! over WGS-84 by the override.

use flightgen::nesc::{check_run, ColumnCheck, Table, AIR_DATA_RELATIVE, COLUMNS};
use flightgen::simulate::earth_output;
use flightgen::simulate::{
    simulate_earth, trim_wings_level, Aerodynamics, Earth, EarthSimulation, InitialState, Options,
    Scenario, Vehicle, WingsLevelTrim,
};
use flightgen_tests::nesc_scenarios::{
    case_reference_tables, case_scenario_path, reference_tables as references, scenario_path,
};
use flightgen_tests::repo_root;

/// Every checked column inside, each at all `seconds` whole seconds.
fn assert_inside(what: &str, results: &[ColumnCheck], references: &[Table], seconds: usize) {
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
            if published { seconds } else { 0 },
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
        31,
    );
}

/// Cases 11 and 12: 180 s of the trimmed F-16, samples every second.
fn f16_case(n: u32) -> EarthSimulation {
    let scenario = Scenario::load(repo_root().join(scenario_path(n))).expect("the scenario");
    let run = simulate_earth(&scenario, &Options::default()).expect("the run");
    assert_eq!(run.samples.len(), 181, "samples every second for 180 s");
    let references = references(n);
    assert_inside(
        &scenario_path(n),
        &check_run(&run, &references),
        &references,
        181,
    );
    run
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
        31,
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

#[test]
fn case_11_subsonic_f16_trim() {
    f16_case(11);
}
#[test]
fn case_12_supersonic_f16_trim() {
    f16_case(12);
}

/// The published θ at t = 0 of the simulators that trim as the run does
/// (wings level, attitude steady relative to NED: sim_04 and sim_05), deg.
fn published_trim_theta(n: u32) -> Vec<f64> {
    references(n)
        .iter()
        .filter(|t| t.file.ends_with("sim_04.csv") || t.file.ends_with("sim_05.csv"))
        .map(|t| t.row_at(0.0).expect("a t = 0 row")[t.column("eulerAngle_deg_Pitch").unwrap()])
        .collect()
}

/// The trim the scenario's run starts from, and its inputs.
fn scenario_trim(
    n: u32,
) -> (
    WingsLevelTrim,
    f64,
    f64,
    flightgen::simulate::WingsLevelRequest,
) {
    let scenario = Scenario::load(repo_root().join(scenario_path(n))).expect("the scenario");
    let InitialState::WingsLevelTrim(request) = scenario.initial else {
        panic!("{}: not a wings-level trim start", scenario_path(n));
    };
    let Vehicle::Body(body) = &scenario.vehicle else {
        panic!("not a round-Earth body");
    };
    let Aerodynamics::NescF16 { cg_pct_mac, .. } = body.aerodynamics else {
        panic!("not the NESC F-16");
    };
    let mass = body.mass_properties[0];
    let trim = trim_wings_level(&request, cg_pct_mac, mass).expect("the trim");
    (trim, cg_pct_mac, mass, request)
}

/// The trim's θ lies within the span of sim_04's and sim_05's t = 0 pitch
/// angles (2.0e-4° apart in case 11, 1.1e-6° in case 12), widened by what
/// the simulators' air data may differ by (AIR_DATA_RELATIVE) does to it: a
/// relative density change ε scales the lift as a relative weight change −ε
/// does (the NESC thrust tables do not read the density), so the tolerance
/// is half the θ difference of trims at mass (1 ± ε) m, derived here from the
/// model rather than chosen. The residual is below the solver's stated
/// tolerance, and the run starts from the trim (θ at t = 0 is the trim's).
fn trim_matches_the_simulators(n: u32) {
    let (trim, cg, mass, request) = scenario_trim(n);
    assert!(
        trim.residual <= WingsLevelTrim::RESIDUAL_TOLERANCE,
        "residual {:e}",
        trim.residual
    );
    let theta = |m: f64| {
        trim_wings_level(&request, cg, m)
            .expect("the trim")
            .theta
            .to_degrees()
    };
    let tolerance = 0.5
        * (theta(mass * (1.0 + AIR_DATA_RELATIVE)) - theta(mass * (1.0 - AIR_DATA_RELATIVE))).abs();
    let published = published_trim_theta(n);
    assert_eq!(published.len(), 2, "sim_04 and sim_05");
    let low = published.iter().copied().fold(f64::INFINITY, f64::min);
    let high = published.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let own = trim.theta.to_degrees();
    let outside = (low - own).max(own - high).max(0.0);
    assert!(
        outside <= tolerance,
        "case {n}: θ = {own}° is {outside:e}° outside [{low}, {high}]° (tolerance {tolerance:e}°)"
    );
    let scenario = Scenario::load(repo_root().join(scenario_path(n))).expect("the scenario");
    let run = simulate_earth(&scenario, &Options::default()).expect("the run");
    let start = run.samples[0].outputs[flightgen::simulate::earth_output::THETA];
    assert!(
        (start - trim.theta).abs() < 1e-12,
        "{start} vs {}",
        trim.theta
    );
    let Aerodynamics::NescF16 { controls, .. } = run.aerodynamics else {
        panic!("not the NESC F-16");
    };
    assert_eq!(controls, trim.controls, "the run holds the trim's controls");
}

#[test]
fn case_11_trim_matches_the_simulators() {
    trim_matches_the_simulators(11);
}
#[test]
fn case_12_trim_matches_the_simulators() {
    trim_matches_the_simulators(12);
}

/// The F-16 check has teeth: the simupy scripts' 637.26 slug (F16_model.py)
/// instead of F16_inertia.dml's 637.1595 slug trims 6.4e-4° higher, outside
/// the simulators' pitch range plus margin.
#[test]
fn the_scripts_mass_fails_the_case_11_check() {
    let mut scenario = Scenario::load(repo_root().join(scenario_path(11))).expect("the scenario");
    let Vehicle::Body(body) = &mut scenario.vehicle else {
        panic!("not a round-Earth body");
    };
    body.mass_properties[0] = 637.26 * flightgen::nesc::units::KILOGRAMS_PER_SLUG;
    let run = simulate_earth(&scenario, &Options::default()).expect("the run");
    let failing: Vec<String> = check_run(&run, &references(11))
        .into_iter()
        .filter(|c| !c.passes())
        .map(|c| c.name)
        .collect();
    assert!(
        failing.iter().any(|f| f == "eulerAngle_deg_Pitch"),
        "pitch passes with the scripts' mass: {failing:?}"
    );
}

/// The F-16's trim is over WGS-84 only: a command-line Earth override is
/// refused, naming the field (bad input, not a failed run).
#[test]
fn the_f16_case_refuses_another_earth() {
    let scenario = Scenario::load(repo_root().join(scenario_path(11))).expect("the scenario");
    for earth in [Earth::Sphere, Earth::RotatingSphere] {
        let options = Options {
            earth: Some(earth),
            ..Options::default()
        };
        match simulate_earth(&scenario, &options) {
            Err(flightgen::simulate::SimulationError::Scenario(error)) => {
                assert_eq!(error.field.as_deref(), Some("environment.earth"), "{error}");
            }
            other => panic!("{earth:?}: {:?}", other.map(|run| run.samples.len())),
        }
    }
}

/// A closed-loop case (13.1–13.4, 15, 16): the NESC F-16 as an aircraft file
/// with its control law in the loop, every published column inside the
/// simulators' range widened by the margins and their spread in flight
/// (`flightgen::nesc::Flight::ClosedLoop`), at every second.
fn closed_loop_case(key: &str, seconds: usize) -> EarthSimulation {
    let path = case_scenario_path(key);
    let scenario = Scenario::load(repo_root().join(&path)).expect("the scenario");
    assert!(scenario.controller.is_some(), "{path}: no [controller]");
    let run = simulate_earth(&scenario, &Options::default()).expect("the run");
    assert_eq!(run.samples.len(), seconds, "{path}: samples every second");
    let references = case_reference_tables(key);
    assert_inside(&path, &check_run(&run, &references), &references, seconds);
    run
}

#[test]
fn case_13p1_f16_altitude_change() {
    closed_loop_case("13p1", 21);
}
#[test]
fn case_13p2_f16_airspeed_change() {
    closed_loop_case("13p2", 21);
}
#[test]
fn case_13p3_f16_heading_change() {
    closed_loop_case("13p3", 31);
}
#[test]
fn case_13p4_f16_lateral_side_step() {
    closed_loop_case("13p4", 61);
}

/// Case 15 circles the North Pole: it passes within 0.05° of 90° N (the
/// circle is 0.05° of latitude in radius) and its longitude sweeps through
/// every sign, with no singularity in the run.
#[test]
fn case_15_f16_circles_the_north_pole() {
    let run = closed_loop_case("15", 181);
    let lat = |s: &flightgen::simulate::EarthSample| s.outputs[earth_output::LAT].to_degrees();
    let nearest = run
        .samples
        .iter()
        .map(|s| 90.0 - lat(s))
        .fold(f64::INFINITY, f64::min);
    assert!(nearest <= 0.05 + 1e-3, "nearest the pole: {nearest}°");
    let lons: Vec<f64> = run
        .samples
        .iter()
        .map(|s| s.outputs[earth_output::LON].to_degrees())
        .collect();
    assert!(
        lons.iter().any(|&l| l > 90.0) && lons.iter().any(|&l| l < -90.0),
        "{lons:?}"
    );
}

/// Case 16 circles the intersection of the equator and the date line: the
/// longitude crosses ±180° (reported within (−180°, 180°], as the
/// references write it) and the latitude changes sign.
#[test]
fn case_16_f16_circles_across_the_date_line() {
    let run = closed_loop_case("16", 181);
    let lons: Vec<f64> = run
        .samples
        .iter()
        .map(|s| s.outputs[earth_output::LON].to_degrees())
        .collect();
    assert!(lons.iter().all(|l| (-180.0..=180.0).contains(l)));
    let crossings = lons
        .windows(2)
        .filter(|w| (w[0] - w[1]).abs() > 180.0)
        .count();
    assert!(crossings >= 1, "no crossing of ±180°: {lons:?}");
    let lats: Vec<f64> = run
        .samples
        .iter()
        .map(|s| s.outputs[earth_output::LAT])
        .collect();
    assert!(lats.iter().any(|&l| l > 0.0) && lats.iter().any(|&l| l < 0.0));
}

/// The closed-loop check has teeth: case 13.1 flown without its altitude
/// command (the step removed) lands outside the range (altitude, pitch).
#[test]
fn case_13p1_without_its_altitude_command_fails() {
    let mut scenario =
        Scenario::load(repo_root().join(case_scenario_path("13p1"))).expect("the scenario");
    let controller = scenario.controller.as_mut().expect("a controller");
    let command = controller
        .law
        .input("altitudeMslCommand")
        .expect("the input");
    assert!(
        !controller.inputs[command].steps.is_empty(),
        "13.1 steps its altitude command"
    );
    controller.inputs[command].steps.clear();
    let run = simulate_earth(&scenario, &Options::default()).expect("the run");
    let failing: Vec<String> = check_run(&run, &case_reference_tables("13p1"))
        .into_iter()
        .filter(|c| !c.passes())
        .map(|c| c.name)
        .collect();
    for name in ["altitudeMsl_ft", "eulerAngle_deg_Pitch"] {
        assert!(
            failing.iter().any(|f| f == name),
            "{name} passes without the command: {failing:?}"
        );
    }
}

/// Case 15's Earth matters: over a sphere it fails its check. Its start is
/// the wings-level trim over WGS-84, so the sphere is refused naming the
/// field, unless the file says `trimmed_over = "wgs84"`: then the run
/// starts from the trim's geodetic condition on the sphere. The autopilot
/// holds the altitude, but the sphere's pole lies 21 km above WGS-84's (its
/// radius is the equatorial one) and its gravity there is 0.3 % weaker, so
/// the Earth-fixed position and the local gravity leave the simulators'
/// range.
#[test]
fn case_15_over_a_sphere_fails() {
    let mut scenario =
        Scenario::load(repo_root().join(case_scenario_path("15"))).expect("the scenario");
    let options = Options {
        earth: Some(Earth::Sphere),
        ..Options::default()
    };
    match simulate_earth(&scenario, &options) {
        Err(flightgen::simulate::SimulationError::Scenario(error)) => {
            assert_eq!(error.field.as_deref(), Some("environment.earth"), "{error}");
            assert!(error.to_string().contains("trimmed_over"), "{error}");
        }
        other => panic!("{:?}", other.map(|run| run.samples.len())),
    }
    let InitialState::WingsLevelTrim(request) = &mut scenario.initial else {
        panic!("case 15 starts from its trim");
    };
    request.over_another_earth = true;
    let run = simulate_earth(&scenario, &options).expect("the run over the sphere");
    assert_eq!(run.earth, Earth::Sphere);
    let failing: Vec<String> = check_run(&run, &case_reference_tables("15"))
        .into_iter()
        .filter(|c| !c.passes())
        .map(|c| c.name)
        .collect();
    for name in ["gePosition_ft_Z", "localGravity_ft_s2"] {
        assert!(
            failing.iter().any(|f| f == name),
            "{name} passes over a sphere: {failing:?}"
        );
    }
}

/// Case 13's LQR (13.1's wiring) at the case-11 trim: the closed loop's
/// A + B K is the derivative of the run's rates (central differences), and
/// the law makes the loop fast and stable where the open loop is slow.
/// With the law, every root of the airframe (|λ| ≥ 1e-3 1/s) halves its
/// amplitude in under 2 s; two roots stay within 1e-4 1/s of zero: the
/// position along and across the track, which no input of the law senses.
/// The controls held, the open loop has roots that take over a minute to
/// halve (the phugoid, the spiral, the altitude-and-density mode).
#[test]
fn case_13_closes_a_stable_loop_at_the_case_11_trim() {
    use flightgen_tests::closed_loop_check::assert_matches_differences;
    let path = case_scenario_path("13p1");
    let scenario = Scenario::load(repo_root().join(&path)).expect("the scenario");
    let closed_loop = assert_matches_differences(&scenario);
    let (closed, open) = (
        closed_loop.closed_eigenvalues(),
        closed_loop.open_eigenvalues(),
    );
    let airframe = |roots: &[nalgebra::Complex<f64>]| -> Vec<nalgebra::Complex<f64>> {
        roots.iter().copied().filter(|λ| λ.norm() >= 1e-3).collect()
    };
    let half_time = |λ: &nalgebra::Complex<f64>| std::f64::consts::LN_2 / -λ.re;
    let slow: Vec<_> = airframe(&closed)
        .into_iter()
        .filter(|λ| half_time(λ) >= 2.0)
        .collect();
    assert!(
        slow.is_empty(),
        "{path}: closed-loop roots slower than 2 s to half: {slow:?}\nall: {closed:?}"
    );
    let neutral: Vec<_> = closed.iter().filter(|λ| λ.norm() < 1e-3).collect();
    assert_eq!(neutral.len(), 2, "{path}: the neutral roots {neutral:?}");
    assert!(neutral.iter().all(|λ| λ.norm() < 1e-4), "{neutral:?}");
    let slowest_open = airframe(&open).iter().map(half_time).fold(0.0, f64::max);
    assert!(
        slowest_open > 60.0,
        "{path}: open loop's slowest airframe root halves in {slowest_open} s: {open:?}"
    );
}

/// Case 13.4's law, its lateral deviation integrated from t = 0 rather
/// than from 20 s: the loop gains the deviation as a state, and its A + B K
/// (the deviation's rate by the velocity and the course line, the law's
/// gain on the deviation) is still the derivative of the run's rates.
#[test]
fn a_course_line_adds_the_deviation_to_the_closed_loop() {
    use flightgen::control::InputBase;
    use flightgen_tests::closed_loop_check::assert_matches_differences;
    let path = case_scenario_path("13p4");
    let mut scenario = Scenario::load(repo_root().join(&path)).expect("the scenario");
    let law = scenario.controller.as_mut().expect("a law");
    let tracked = law
        .inputs
        .iter_mut()
        .find_map(|input| match &mut input.base {
            InputBase::CrossTrack { since, .. } => Some(since),
            _ => None,
        });
    *tracked.expect("a lateral deviation") = 0.0;
    let closed_loop = assert_matches_differences(&scenario);
    assert_eq!(
        closed_loop.states.last(),
        Some(&flightgen::simulate::CROSS_TRACK)
    );
    let last = closed_loop.states.len() - 1;
    let closed = &closed_loop.a + &closed_loop.b * &closed_loop.k;
    assert!(
        closed.row(last).iter().any(|&v| v != 0.0),
        "{path}: the deviation's rate"
    );
    assert!(
        closed.column(last).iter().any(|&v| v != 0.0),
        "{path}: the law's gain on it"
    );
}
