//! A generated flightgen kernel embedded in a fixed-rate control loop, without
//! `std`: no allocator, no operating system, math from `libm`.
//!
//! The three lines a user needs:
//!
//! ```toml
//! flightgen = { version = "0.1", default-features = false, features = ["libm"] }
//! ```
//! ```rust,ignore
//! use flightgen::generated::aircraft_xdot;
//! aircraft_xdot(&state, &controls, &params, &mut xdot);
//! ```
//!
//! [`Controller::step`] is one tick of a 100 Hz loop: it integrates the
//! aircraft one step (classical Runge–Kutta, four kernel calls) and runs a
//! pitch-attitude and airspeed hold on the result. Everything lives in the
//! caller's `Controller` value; nothing is allocated and nothing can panic.
//! The host-side test (`tests/control_loop.rs`) runs the loop for a minute of
//! flight.
#![no_std]
#![deny(missing_docs)]

use flightgen::generated::aircraft_xdot;

/// The loop rate (Hz) and its step (s).
pub const RATE_HZ: f64 = 100.0;
/// One tick.
pub const DT: f64 = 1.0 / RATE_HZ;

/// Gains of the pitch-attitude and airspeed hold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gains {
    /// Elevator per radian of pitch error (rad/rad).
    pub pitch: f64,
    /// Elevator per rad/s of pitch rate (rad·s/rad).
    pub pitch_rate: f64,
    /// Throttle per m/s of speed error (1/(m/s)).
    pub speed: f64,
}

/// The state of the simulated aircraft and its controller.
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    /// Aircraft kernel parameters (`docs/conventions.md`, 44 values).
    pub params: [f64; 44],
    /// Aircraft state (12 values).
    pub state: [f64; 12],
    /// Controls (δe, δa, δr, δT) applied during the next tick.
    pub controls: [f64; 4],
    /// The trim controls the hold works around.
    pub trim_controls: [f64; 4],
    /// Commanded pitch angle (rad).
    pub pitch_command: f64,
    /// Commanded airspeed (m/s).
    pub speed_command: f64,
    /// Gains.
    pub gains: Gains,
}

impl Controller {
    /// One tick: integrate the aircraft over [`DT`] with the current controls,
    /// then compute the controls for the next tick.
    pub fn step(&mut self) {
        rk4(&mut self.state, &self.controls, &self.params, DT);
        let speed = sqrt(
            self.state[0] * self.state[0]
                + self.state[1] * self.state[1]
                + self.state[2] * self.state[2],
        );
        let pitch_error = self.pitch_command - self.state[7];
        let elevator = self.trim_controls[0] - self.gains.pitch * pitch_error
            + self.gains.pitch_rate * self.state[4];
        let throttle = self.trim_controls[3] + self.gains.speed * (self.speed_command - speed);
        self.controls[0] = clamp(elevator, -0.4, 0.4);
        self.controls[3] = clamp(throttle, 0.0, 1.0);
    }
}

/// One classical Runge–Kutta step of the aircraft kernel, in place.
pub fn rk4(state: &mut [f64; 12], controls: &[f64; 4], params: &[f64; 44], dt: f64) {
    let mut k1 = [0.0; 12];
    let mut k2 = [0.0; 12];
    let mut k3 = [0.0; 12];
    let mut k4 = [0.0; 12];
    let mut stage = [0.0; 12];
    aircraft_xdot(state, controls, params, &mut k1);
    axpy(&mut stage, state, &k1, 0.5 * dt);
    aircraft_xdot(&stage, controls, params, &mut k2);
    axpy(&mut stage, state, &k2, 0.5 * dt);
    aircraft_xdot(&stage, controls, params, &mut k3);
    axpy(&mut stage, state, &k3, dt);
    aircraft_xdot(&stage, controls, params, &mut k4);
    for i in 0..12 {
        state[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

/// `out = x + h k`.
fn axpy(out: &mut [f64; 12], x: &[f64; 12], k: &[f64; 12], h: f64) {
    for ((out, x), k) in out.iter_mut().zip(x).zip(k) {
        *out = x + h * k;
    }
}

fn clamp(value: f64, low: f64, high: f64) -> f64 {
    // Not f64::clamp: it panics on bad bounds, and NaN must pass through.
    if value < low {
        low
    } else if value > high {
        high
    } else {
        value
    }
}

/// The square root through flightgen's `Real` (libm without std).
fn sqrt<T: flightgen::Real>(value: T) -> T {
    value.sqrt()
}
