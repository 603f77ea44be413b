//! Model files over WGS-84 (`[vehicle] aircraft = …`, `environment.earth =
//! "wgs84"`, `[initial.wings_level_trim]`): the 747 and the Stevens & Lewis
//! F-16 trimmed in the run by their `<prefix>_wgs84_trim` kernels and flown
//! for 60 s on the round-Earth kernels with their controls held
//! (core/scenarios/b747-wgs84-level.toml, f16-wgs84-level.toml).
//!
//! What holds them: the trim zeroes dV/dt, dv_D/dt and q̇ (to 1e-10); the
//! lateral axis is not trimmed, and what moves it is the horizontal Coriolis
//! acceleration of flight over the rotating Earth, a_c = 2 Ω |sin φ| V,
//! perpendicular to the path. Whatever of it the aircraft's response turns
//! into the vertical or along the path, altitude and speed cannot change
//! faster than it supplies (short of a mode amplifying it): |Δh| ≤ ½ a_c t²
//! and |ΔV| ≤ a_c t over the run, from the physics, not from a run's output.

use flightgen::simulate::{earth_output as y, simulate_earth, EarthSimulation, Options, Scenario};
use flightgen_tests::repo_root;

const EARTH_RATE: f64 = 7.292_115e-5;

fn run(name: &str) -> (Scenario, EarthSimulation) {
    let scenario = Scenario::load(repo_root().join("core/scenarios").join(name)).expect(name);
    let run = simulate_earth(&scenario, &Options::default()).expect("the run");
    (scenario, run)
}

/// The start is the trim asked for, and the run holds altitude and speed
/// within the Coriolis bounds above.
fn holds_altitude_and_speed(run: &EarthSimulation) {
    let trim = run.vehicle_trim.as_ref().expect("a model file's trim");
    assert!(trim.residual <= 1e-10, "{trim:?}");
    let first = &run.samples[0].outputs;
    let (h0, v0, lat) = (first[y::H], first[y::AIRSPEED], first[y::LAT]);
    let coriolis = 2.0 * EARTH_RATE * lat.sin().abs() * v0;
    for sample in &run.samples {
        let t = sample.t;
        let (h, v) = (sample.outputs[y::H], sample.outputs[y::AIRSPEED]);
        assert!(
            (h - h0).abs() <= 0.5 * coriolis * t * t,
            "{}: at t = {t} s, h = {h} m, from {h0} m (bound ½ a_c t², a_c = {coriolis} m/s²)",
            trim.vehicle
        );
        assert!(
            (v - v0).abs() <= coriolis * t,
            "{}: at t = {t} s, V = {v} m/s, from {v0} m/s (bound a_c t)",
            trim.vehicle
        );
    }
    assert_eq!(run.samples.last().unwrap().t, 60.0);
}

/// The run starts where the scenario asks: its altitude, and its airspeed
/// the Earth-relative speed (still air), to the geodetic conversion's and
/// the trim's rounding.
fn starts_at(run: &EarthSimulation, h: f64, v_n: f64, v_e: f64) {
    let first = &run.samples[0].outputs;
    assert!((first[y::H] - h).abs() < 1e-6, "h {}", first[y::H]);
    let speed = v_n.hypot(v_e);
    assert!(
        (first[y::AIRSPEED] - speed).abs() < 1e-9 * speed,
        "V {}",
        first[y::AIRSPEED]
    );
}

#[test]
fn the_747_trimmed_over_wgs84_holds_altitude_and_speed_for_60_s() {
    let (_, run) = run("b747-wgs84-level.toml");
    starts_at(
        &run,
        12_192.0,
        166.877_200_360_025_22,
        166.877_200_360_025_22,
    );
    holds_altitude_and_speed(&run);
    let trim = run.vehicle_trim.as_ref().unwrap();
    // Aileron and rudder held at zero, throttle and elevator inside travel.
    let control = |name: &str| trim.controls.iter().find(|(n, _)| *n == name).unwrap().1;
    assert_eq!((control("da"), control("dr")), (0.0, 0.0));
    assert!((0.0..=1.0).contains(&control("dt")), "{trim:?}");
    assert!(trim.own_states.is_empty());
}

#[test]
fn the_f16_trimmed_over_wgs84_holds_altitude_speed_and_power_for_60_s() {
    let (_, run) = run("f16-wgs84-level.toml");
    starts_at(&run, 304.8, 108.194_125_746_641_16, 108.194_125_746_641_16);
    holds_altitude_and_speed(&run);
    let trim = run.vehicle_trim.as_ref().unwrap();
    assert_eq!(trim.own_states, ["power"]);
    // The engine sits where its lag holds it (ṗower = 0 at the trim's
    // throttle) and the throttle does not move: the power stays put, to
    // the rounding of 6000 RK4 steps.
    let p0 = trim.own_samples[0][0];
    assert!(p0 > 0.0 && p0 < 100.0, "power {p0} %");
    for power in &trim.own_samples {
        assert!(
            (power[0] - p0).abs() <= 1e-9 * p0,
            "power {} from {p0}",
            power[0]
        );
    }
    assert_eq!(trim.own_samples.len(), run.samples.len());
}

/// Over another round Earth the WGS-84 trim is refused, by name of the field.
#[test]
fn a_wings_level_trim_over_a_sphere_is_refused() {
    let scenario =
        Scenario::load(repo_root().join("core/scenarios/b747-wgs84-level.toml")).unwrap();
    let options = Options {
        earth: Some(flightgen::simulate::Earth::Sphere),
        ..Options::default()
    };
    let error = simulate_earth(&scenario, &options).unwrap_err().to_string();
    assert!(
        error.contains("environment.earth") && error.contains("WGS-84"),
        "{error}"
    );
}

/// A control law of one's own in the loop: the pitch-attitude hold of
/// derive/daveml/pitch-hold/ flies the 747 (core/scenarios/b747-pitch-hold.toml).
/// Before the command's step at 5 s it holds the trim (θ within 1e-6 rad of
/// its start: its pitch-rate feedback is relative to NED, zero in the trim);
/// 10 s after the +2° step θ has risen by at least 1.5° and never passes the
/// command by more than 0.1°. A proportional hold at fixed throttle, it
/// then sags as the climb bleeds the speed (1.4° at 60 s). With the elevator
/// held at its trim instead, θ stays within 0.01° of its start: the law flew.
#[test]
fn a_pitch_attitude_hold_of_ones_own_flies_the_747() {
    let (scenario, run) = run("b747-pitch-hold.toml");
    let controller = scenario.controller.as_ref().expect("a [controller]");
    assert_eq!(controller.law.name, "pitch_hold_law");
    let theta = |s: &flightgen::simulate::EarthSample| s.outputs[y::THETA];
    let start = theta(&run.samples[0]);
    let rise = |s: &flightgen::simulate::EarthSample| (theta(s) - start).to_degrees();
    for s in run.samples.iter().filter(|s| s.t <= 5.0) {
        assert!(
            rise(s).to_radians().abs() < 1e-6,
            "t = {}: θ moved {}° before the step",
            s.t,
            rise(s)
        );
    }
    let at_15 = run.samples.iter().find(|s| s.t == 15.0).expect("t = 15 s");
    assert!(rise(at_15) >= 1.5, "θ rose {}° by 15 s", rise(at_15));
    let highest = run
        .samples
        .iter()
        .map(rise)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(highest <= 2.1, "θ rose {highest}°, past its 2° command");
    let mut held = scenario.clone();
    held.controller = None;
    let open = simulate_earth(&held, &Options::default()).expect("the run");
    let drift = open
        .samples
        .iter()
        .map(|s| (theta(s) - start).to_degrees().abs())
        .fold(0.0, f64::max);
    assert!(drift < 0.01, "θ drifts {drift}° with the elevator held");
}

/// A sampled law holds its output from one sample to the next, whatever
/// else ends the integrator's segments: the pitch hold sampled every 0.3 s
/// (a period no output time falls on but every third second) flies the same
/// with samples every 0.1 s as every 1 s, to rounding.
#[test]
fn a_sampled_law_holds_its_output_between_samples_across_output_times() {
    let (mut scenario, _) = run("b747-pitch-hold.toml");
    scenario
        .controller
        .as_mut()
        .expect("a controller")
        .sample_period = 0.3;
    let coarse = simulate_earth(&scenario, &Options::default()).expect("the run");
    scenario.output_interval = 0.1;
    let fine = simulate_earth(&scenario, &Options::default()).expect("the run");
    assert_eq!(fine.samples.len(), 10 * (coarse.samples.len() - 1) + 1);
    for sample in &coarse.samples {
        let twin = fine
            .samples
            .iter()
            .find(|s| (s.t - sample.t).abs() < 1e-9)
            .expect("the same time");
        for (a, b) in sample.outputs.iter().zip(&twin.outputs) {
            assert!(
                (a - b).abs() <= 1e-9 * b.abs().max(1.0),
                "t = {}: {a} vs {b}",
                sample.t
            );
        }
    }
}
