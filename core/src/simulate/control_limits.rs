//! The control position limits of an aircraft file, applied to a control
//! vector: the one rule every integrator that enforces them uses.

use crate::aircraft::Limits;
use crate::layout::{control_index, CONTROL_LEN};

/// The (lowest, highest) position of each control, in the order of
/// [`CONTROL_NAMES`](crate::layout::CONTROL_NAMES): rad for the surfaces,
/// – for the throttle.
pub fn control_ranges(limits: &Limits) -> [(f64, f64); CONTROL_LEN] {
    let mut ranges = [(f64::NEG_INFINITY, f64::INFINITY); CONTROL_LEN];
    ranges[control_index::ELEVATOR] = (limits.elevator_min, limits.elevator_max);
    ranges[control_index::AILERON] = (limits.aileron_min, limits.aileron_max);
    ranges[control_index::RUDDER] = (limits.rudder_min, limits.rudder_max);
    ranges[control_index::THROTTLE] = (limits.throttle_min, limits.throttle_max);
    ranges
}

/// Clamps each control of `controls` into its position range of `limits`;
/// returns which controls were outside it (saturated). A NaN control stays
/// NaN and does not count as saturated.
pub fn clamp_controls(limits: &Limits, controls: &mut [f64; CONTROL_LEN]) -> [bool; CONTROL_LEN] {
    let ranges = control_ranges(limits);
    core::array::from_fn(|i| {
        let (low, high) = ranges[i];
        let value = controls[i];
        if value < low {
            controls[i] = low;
            true
        } else if value > high {
            controls[i] = high;
            true
        } else {
            false
        }
    })
}
