//! The F-16's coordinated turn (`core/scenarios/f16-coordinated-turn.toml`):
//! the run starts from the general trim computed in it, on the book's
//! heading, and follows the circle of radius V/ψ̇ while it stays undisturbed.

use std::path::Path;

use flightgen::aircraft::{shipped, F16Aircraft};
use flightgen::layout::state_index as s;
use flightgen::simulate::{simulate, Options, Scenario};
use flightgen_tests::f16_reference::{reference_xdot, Tables};

const SPEED: f64 = 502.0 * 0.3048;
const TURN_RATE: f64 = 0.3;
const HEADING: f64 = 0.2340769;

fn scenario() -> Scenario {
    Scenario::load(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../core/scenarios/f16-coordinated-turn.toml"),
    )
    .unwrap()
}

#[test]
fn the_turn_starts_trimmed_heading_north_and_follows_its_circle() {
    let run = simulate(&scenario(), &Options::default()).unwrap();
    assert_eq!(run.samples.len(), 1801);
    let trim = run.start.clone().expect("a trim start");
    assert!(trim.residual <= 1e-10, "trim residual {:e}", trim.residual);
    assert_eq!(
        (trim.request.speed, trim.request.turn_rate),
        (SPEED, TURN_RATE)
    );
    let first = &run.samples[0];
    assert_eq!(
        (
            first.state[s::PSI],
            first.state[s::X_N],
            first.state[s::Y_E]
        ),
        (HEADING, 0.0, 0.0)
    );

    // The flight path at t = 0 by the reference equations: the book's heading
    // 0.2340769 rad is the one that points the track due north, to its 7
    // printed digits (5e-8 rad) plus the trim's agreement with the book's.
    let mut x = [0.0; 13];
    x[..12].copy_from_slice(&first.state);
    x[12] = first.extra_states[0];
    assert_eq!(run.extra_state_names, ["power"]);
    let controls: [f64; 4] = trim.controls.clone().try_into().unwrap();
    let xdot = reference_xdot(&Tables::load(), &x, &controls, 0.35);
    let track = xdot[s::Y_E].atan2(xdot[s::X_N]);
    assert!(track.abs() <= 1e-6, "initial track {track} rad");
    assert!((xdot[s::X_N].hypot(xdot[s::Y_E]) - SPEED).abs() <= 1e-9);

    // The circle: centre a radius R = V/ψ̇ to the right of the initial track.
    let radius = SPEED / TURN_RATE;
    let centre = (-radius * track.sin(), radius * track.cos());
    for sample in run.samples.iter().take_while(|sample| sample.t <= 5.0) {
        let distance = (sample.state[s::X_N] - centre.0).hypot(sample.state[s::Y_E] - centre.1);
        assert!(
            (distance - radius).abs() <= 1e-6,
            "t = {}: {distance} m from the centre, R = {radius} m",
            sample.t
        );
        let heading = flightgen::simulate::wrap_angle(HEADING + TURN_RATE * sample.t);
        assert!(
            (sample.state[s::PSI] - heading).abs() <= 1e-9,
            "t = {}: ψ {}",
            sample.t,
            sample.state[s::PSI]
        );
        assert!(
            sample.state[s::Z_D].abs() <= 1e-6,
            "t = {}: level, z_d {}",
            sample.t,
            sample.state[s::Z_D]
        );
    }
    // The scenario's `set = { xcg = 0.35 }` is the file's own value.
    assert_eq!(
        F16Aircraft::from_toml_str(shipped::F16, "f16")
            .unwrap()
            .moments
            .xcg,
        0.35
    );
}

/// An elevator step beyond the F-16's travel is clamped at 25° and reported.
#[test]
fn the_f16_elevator_is_held_within_its_travel() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../core/scenarios");
    let text = std::fs::read_to_string(path.join("f16-coordinated-turn.toml")).unwrap().replace(
        "[integrator]",
        "[[input]]\nchannel = \"elevator\"\nshape = \"step\"\nstart = 1.0\namplitude = 0.6\n\n[integrator]",
    ).replace("duration = 180.0", "duration = 2.0");
    let scenario = Scenario::from_toml_str(&text, "step.toml", &path).unwrap();
    let run = simulate(&scenario, &Options::default());
    let run = match run {
        Ok(run) => run,
        Err(error) => panic!("{error}"),
    };
    // Held at 25°, and (A.4's 60°/s) moved there at its rate limit.
    let [saturation, ramp] = run.saturations.as_slice() else {
        panic!("{:?}", run.saturations)
    };
    assert_eq!(
        (saturation.kind, ramp.kind, ramp.control),
        (
            flightgen::simulate::LimitKind::Position,
            flightgen::simulate::LimitKind::Rate,
            "elevator"
        )
    );
    assert_eq!(saturation.control, "elevator");
    assert_eq!(saturation.limit, 25f64.to_radians());
    assert!(
        (saturation.first_time - 1.0).abs() < 1e-9 && (saturation.duration - 1.0).abs() < 1e-9,
        "{saturation:?}"
    );
}

/// The turn's scenario cut to 3 s with a 5° elevator step at t = 1 s, the
/// F-16 named by its shipped name.
fn stepped_turn() -> Scenario {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../core/scenarios/f16-coordinated-turn.toml"),
    )
    .unwrap()
    .replace("duration = 180.0", "duration = 3.0")
    .replace("output_interval = 0.1", "output_interval = 0.01")
    .replace("\"../aircraft/f16.toml\"", "\"f16\"")
        + "\n[[input]]\nchannel = \"elevator\"\nshape = \"step\"\nstart = 1.0\namplitude = 0.08726646259971647\n";
    Scenario::from_toml_str(&text, "stepped turn", Path::new(".")).unwrap()
}

#[test]
fn an_elevator_step_moves_at_the_files_rate_limit_and_is_reported() {
    use flightgen::layout::F16_CONTROL_NAMES;
    use flightgen::simulate::LimitKind;
    let aircraft = F16Aircraft::from_toml_str(shipped::F16, "f16").unwrap();
    let rate = aircraft
        .limits
        .elevator_rate_max
        .expect("A.4 gives the elevator's rate");
    let step = 5f64.to_radians();
    let elevator = F16_CONTROL_NAMES
        .iter()
        .position(|&n| n == "elevator")
        .unwrap();
    let run = simulate(&stepped_turn(), &Options::default()).unwrap();
    let trim = run.start.as_ref().unwrap().controls[elevator];

    // The position as flown: the trim until 1 s, then a ramp at the rate
    // limit until it reaches the command (after step/rate s), then held.
    for sample in &run.samples {
        let expected = trim + step.min(rate * (sample.t - 1.0).max(0.0));
        let flown = sample.controls.as_ref().unwrap()[elevator];
        assert!(
            (flown - expected).abs() <= 1e-12,
            "t = {} s: elevator {flown} rad, expected {expected} rad",
            sample.t
        );
    }
    let record = run
        .saturations
        .iter()
        .find(|s| s.kind == LimitKind::Rate)
        .expect("the step is reported as rate-limited");
    assert_eq!((record.control, record.limit), ("elevator", rate));
    assert!((record.first_time - 1.0).abs() <= 1e-12);
    assert!(
        (record.duration - step / rate).abs() <= 1e-12,
        "{} s",
        record.duration
    );
    assert!((record.worst_command - (trim + step)).abs() <= 1e-15);
    assert_eq!(run.saturations.len(), 1, "{:?}", run.saturations);
}

#[test]
fn without_a_rate_limit_the_same_step_is_flown_at_once() {
    // The same run with the rate limit taken out of the file jumps to the
    // command, so the states differ from the rate-limited run by the ramp.
    let limited = simulate(&stepped_turn(), &Options::default()).unwrap();
    let mut scenario = stepped_turn();
    let flightgen::simulate::Vehicle::Model { vehicle, .. } = &mut scenario.vehicle else {
        panic!("an F-16 scenario");
    };
    let flightgen::vehicle::AnyVehicle::F16(f16) = vehicle.as_mut() else {
        panic!("an F-16 scenario");
    };
    f16.file.limits.elevator_rate_max = None;
    let free = simulate(&scenario, &Options::default()).unwrap();
    assert!(free.saturations.is_empty(), "{:?}", free.saturations);
    let at = |run: &flightgen::simulate::Simulation, t: f64| {
        run.samples
            .iter()
            .find(|s| (s.t - t).abs() < 1e-9)
            .unwrap()
            .state[s::Q]
    };
    // Before the step, the same run bit for bit; during the ramp, not.
    assert_eq!(at(&limited, 0.99), at(&free, 0.99));
    assert!((at(&limited, 1.05) - at(&free, 1.05)).abs() > 1e-6);
}
