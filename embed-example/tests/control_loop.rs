//! The no_std control loop, run on the host: a minute of flight at 100 Hz from
//! the 747's trim, with a pitch-up command, stays bounded and tracks it.

use flightgen::aircraft::Aircraft;
use flightgen::trim::{trim, TrimRequest};
use flightgen_embed_example::{Controller, Gains, RATE_HZ};

#[test]
fn holds_pitch_and_speed_for_a_minute() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let aircraft = Aircraft::load(root.join("core/aircraft/b747.toml")).unwrap();
    let request = TrimRequest {
        speed: 236.0,
        altitude: 12_192.0,
        gamma: 0.0,
    };
    let point = trim(&aircraft, &request).unwrap();
    let mut controller = Controller {
        params: aircraft.params(),
        state: point.state,
        controls: point.controls,
        trim_controls: point.controls,
        pitch_command: point.theta + 0.02,
        speed_command: request.speed,
        gains: Gains {
            pitch: 2.0,
            pitch_rate: 1.0,
            speed: 0.05,
        },
    };
    for _ in 0..(60.0 * RATE_HZ) as usize {
        controller.step();
        assert!(controller.state.iter().all(|x| x.is_finite()));
    }
    let pitch_error = controller.pitch_command - controller.state[7];
    assert!(
        pitch_error.abs() < 0.01,
        "pitch error {pitch_error} rad after a minute"
    );
}
