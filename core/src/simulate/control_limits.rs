//! Control travel applied to a control vector: the one clamping rule that
//! `simulate` and `montecarlo` share.

use crate::aircraft::Aircraft;
use crate::layout::CONTROL_LEN;
use crate::vehicle::{CoefficientVehicle, Vehicle};

/// Clamps each control of `controls` into its (lowest, highest) `travel`;
/// returns which controls were outside it (saturated). A NaN control stays
/// NaN and does not count as saturated, and a NaN bound clamps nothing, so
/// the rule never panics (unlike `f64::clamp`).
pub fn clamp_to_travel<const U: usize>(
    controls: &mut [f64; U],
    travel: &[(f64, f64); U],
) -> [bool; U] {
    core::array::from_fn(|i| {
        let (low, high) = travel[i];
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

/// The position travel of a coefficient aircraft's controls, in the order of
/// [`CONTROL_NAMES`](crate::layout::CONTROL_NAMES): rad for the surfaces,
/// – for the throttle.
pub fn control_ranges(aircraft: &Aircraft) -> [(f64, f64); CONTROL_LEN] {
    CoefficientVehicle::new(aircraft.clone()).control_limits()
}

/// Clamps a coefficient aircraft's controls into the travel of its file
/// ([`clamp_to_travel`] over [`control_ranges`]).
pub fn clamp_controls(
    aircraft: &Aircraft,
    controls: &mut [f64; CONTROL_LEN],
) -> [bool; CONTROL_LEN] {
    clamp_to_travel(controls, &control_ranges(aircraft))
}

/// The rate limits of a coefficient aircraft's controls where its file gives
/// them (rad/s; none for the throttle), in the order of
/// [`CONTROL_NAMES`](crate::layout::CONTROL_NAMES).
pub fn control_rates(aircraft: &Aircraft) -> [Option<f64>; CONTROL_LEN] {
    CoefficientVehicle::new(aircraft.clone()).control_rate_limits()
}
