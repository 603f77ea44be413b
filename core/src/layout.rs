//! The names, units and lengths of every kernel array, in one place.
//!
//! Each constant here is taken from a generated kernel module, whose labels
//! and units come from the IR that `derive/` writes (the orders of
//! `docs/conventions.md`). Nothing is typed in twice: the rest of the library,
//! the command line and the tests read their lists from here, and the
//! compile-time checks of `layout/checks.rs` hold every other generated kernel
//! to the same lists, so a kernel whose arrays disagree does not build.
//!
//! The lists of a kernel family exist when its cargo feature is on (README.md,
//! "Without std, and only the kernels you use"); the checks, when every
//! family is.
//!
//! Two vehicles share the state: the rigid body, driven by a body-axis force
//! and moment, and the coefficient-form aircraft, driven by its controls.

#[cfg(feature = "f16")]
use crate::generated::f16_fused;
#[cfg(feature = "daveml")]
use crate::generated::nesc_f16_fused;
#[cfg(feature = "aircraft")]
use crate::generated::{aircraft_air_data, aircraft_fused};
#[cfg(feature = "rigid-body")]
use crate::generated::{rigid_body_full_tensor_fused, rigid_body_fused};

// Every kernel's arrays held to the lists here (compiled with every kernel).
#[cfg(feature = "all-kernels")]
mod checks;
#[cfg(feature = "all-kernels")]
pub(crate) use checks::{arrays, shared, Array, Shared};

/// The items after the feature name, each behind that cargo feature: the
/// arrays of one kernel family exist when its kernels do.
macro_rules! behind {
    ($feature:literal: $($item:item)*) => {
        $(#[cfg(feature = $feature)] $item)*
    };
}

behind! { "rigid-body":
/// Length of the state array, shared by every vehicle.
pub const STATE_LEN: usize = rigid_body_fused::X_NROW;
/// State names, in array order.
pub const STATE_NAMES: [&str; STATE_LEN] = rigid_body_fused::X_ROW_LABELS;
/// State units, in array order.
pub const STATE_UNITS: [&str; STATE_LEN] = rigid_body_fused::X_ROW_UNITS;

/// Length of the rigid body's input: body-axis force and moment.
pub const FORCE_MOMENT_LEN: usize = rigid_body_fused::U_NROW;
/// Force and moment names (X, Y, Z, L, M, N), in array order.
pub const FORCE_MOMENT_NAMES: [&str; FORCE_MOMENT_LEN] = rigid_body_fused::U_ROW_LABELS;
/// Force and moment units, in array order.
pub const FORCE_MOMENT_UNITS: [&str; FORCE_MOMENT_LEN] = rigid_body_fused::U_ROW_UNITS;

/// Length of the parameter array of the symmetric rigid-body kernels.
pub const RIGID_BODY_PARAM_LEN: usize = rigid_body_fused::P_NROW;
/// Parameter names of the symmetric rigid-body kernels, in array order.
pub const RIGID_BODY_PARAM_NAMES: [&str; RIGID_BODY_PARAM_LEN] = rigid_body_fused::P_ROW_LABELS;
/// Parameter units of the symmetric rigid-body kernels, in array order.
pub const RIGID_BODY_PARAM_UNITS: [&str; RIGID_BODY_PARAM_LEN] = rigid_body_fused::P_ROW_UNITS;

/// Length of the parameter array of the full-tensor rigid-body kernels.
pub const FULL_INERTIA_PARAM_LEN: usize = rigid_body_full_tensor_fused::P_NROW;
/// Parameter names of the full-tensor rigid-body kernels, in array order.
pub const FULL_INERTIA_PARAM_NAMES: [&str; FULL_INERTIA_PARAM_LEN] =
    rigid_body_full_tensor_fused::P_ROW_LABELS;
/// Parameter units of the full-tensor rigid-body kernels, in array order.
pub const FULL_INERTIA_PARAM_UNITS: [&str; FULL_INERTIA_PARAM_LEN] =
    rigid_body_full_tensor_fused::P_ROW_UNITS;
}

behind! { "aircraft":
/// Length of the aircraft's control array.
pub const CONTROL_LEN: usize = aircraft_fused::U_NROW;
/// Control names (δe, δa, δr, δT as `de`, `da`, `dr`, `dt`), in array order.
pub const CONTROL_NAMES: [&str; CONTROL_LEN] = aircraft_fused::U_ROW_LABELS;
/// Control units, in array order.
pub const CONTROL_UNITS: [&str; CONTROL_LEN] = aircraft_fused::U_ROW_UNITS;

/// Length of the aircraft kernels' parameter array
/// ([`Aircraft::params`](crate::aircraft::Aircraft::params)).
pub const AIRCRAFT_PARAM_LEN: usize = aircraft_fused::P_NROW;
/// Aircraft parameter names, in array order.
pub const AIRCRAFT_PARAM_NAMES: [&str; AIRCRAFT_PARAM_LEN] = aircraft_fused::P_ROW_LABELS;
/// Aircraft parameter units, in array order.
pub const AIRCRAFT_PARAM_UNITS: [&str; AIRCRAFT_PARAM_LEN] = aircraft_fused::P_ROW_UNITS;

/// Length of the output of `aircraft_air_data`.
pub const AIR_DATA_LEN: usize = aircraft_air_data::Y_NROW;
/// Names of the outputs of `aircraft_air_data`, in array order.
pub const AIR_DATA_NAMES: [&str; AIR_DATA_LEN] = aircraft_air_data::Y_ROW_LABELS;
/// Units of the outputs of `aircraft_air_data`, in array order.
pub const AIR_DATA_UNITS: [&str; AIR_DATA_LEN] = aircraft_air_data::Y_ROW_UNITS;
}

behind! { "f16":
/// Length of the F-16's state: the 12 shared states, then the engine power.
pub const F16_STATE_LEN: usize = f16_fused::X_NROW;
/// F-16 state names, in array order.
pub const F16_STATE_NAMES: [&str; F16_STATE_LEN] = f16_fused::X_ROW_LABELS;
/// F-16 state units, in array order.
pub const F16_STATE_UNITS: [&str; F16_STATE_LEN] = f16_fused::X_ROW_UNITS;
/// Length of the F-16's control array.
pub const F16_CONTROL_LEN: usize = f16_fused::U_NROW;
/// F-16 control names (throttle, elevator, aileron, rudder), in array order.
pub const F16_CONTROL_NAMES: [&str; F16_CONTROL_LEN] = f16_fused::U_ROW_LABELS;
/// F-16 control units, in array order.
pub const F16_CONTROL_UNITS: [&str; F16_CONTROL_LEN] = f16_fused::U_ROW_UNITS;
/// Length of the F-16 kernels' parameter array.
pub const F16_PARAM_LEN: usize = f16_fused::P_NROW;
/// F-16 parameter names, in array order.
pub const F16_PARAM_NAMES: [&str; F16_PARAM_LEN] = f16_fused::P_ROW_LABELS;
/// F-16 parameter units, in array order.
pub const F16_PARAM_UNITS: [&str; F16_PARAM_LEN] = f16_fused::P_ROW_UNITS;
}

behind! { "daveml":
/// Length of the NESC F-16's control array.
pub const NESC_F16_CONTROL_LEN: usize = nesc_f16_fused::U_NROW;
/// NESC F-16 control names (throttle, elevator, aileron, rudder), in array order.
pub const NESC_F16_CONTROL_NAMES: [&str; NESC_F16_CONTROL_LEN] = nesc_f16_fused::U_ROW_LABELS;
/// NESC F-16 control units, in array order.
pub const NESC_F16_CONTROL_UNITS: [&str; NESC_F16_CONTROL_LEN] = nesc_f16_fused::U_ROW_UNITS;
/// Length of the NESC F-16 kernels' parameter array.
pub const NESC_F16_PARAM_LEN: usize = nesc_f16_fused::P_NROW;
/// NESC F-16 parameter names (cg, mass, g), in array order.
pub const NESC_F16_PARAM_NAMES: [&str; NESC_F16_PARAM_LEN] = nesc_f16_fused::P_ROW_LABELS;
/// NESC F-16 parameter units, in array order.
pub const NESC_F16_PARAM_UNITS: [&str; NESC_F16_PARAM_LEN] = nesc_f16_fused::P_ROW_UNITS;
}

/// Position of `name` in `names`; a name that is not there fails the build
/// (every use is in a constant).
pub const fn index_of(names: &[&str], name: &str) -> usize {
    let mut i = 0;
    while i < names.len() {
        if str_eq(names[i], name) {
            return i;
        }
        i += 1;
    }
    panic!("no such name in the list")
}

behind! { "rigid-body":
/// Indices into the state array, by name.
pub mod state_index {
    use super::{index_of, STATE_NAMES};

    /// u, m/s.
    pub const U: usize = index_of(&STATE_NAMES, "u");
    /// v, m/s.
    pub const V: usize = index_of(&STATE_NAMES, "v");
    /// w, m/s.
    pub const W: usize = index_of(&STATE_NAMES, "w");
    /// p, rad/s.
    pub const P: usize = index_of(&STATE_NAMES, "p");
    /// q, rad/s.
    pub const Q: usize = index_of(&STATE_NAMES, "q");
    /// r, rad/s.
    pub const R: usize = index_of(&STATE_NAMES, "r");
    /// φ, rad.
    pub const PHI: usize = index_of(&STATE_NAMES, "phi");
    /// θ, rad.
    pub const THETA: usize = index_of(&STATE_NAMES, "theta");
    /// ψ, rad.
    pub const PSI: usize = index_of(&STATE_NAMES, "psi");
    /// x_N, m.
    pub const X_N: usize = index_of(&STATE_NAMES, "x_n");
    /// y_E, m.
    pub const Y_E: usize = index_of(&STATE_NAMES, "y_e");
    /// z_D, m.
    pub const Z_D: usize = index_of(&STATE_NAMES, "z_d");
}

/// Indices into the rigid body's force-and-moment array, by name.
pub mod force_moment_index {
    use super::{index_of, FORCE_MOMENT_NAMES};

    /// X, N.
    pub const X: usize = index_of(&FORCE_MOMENT_NAMES, "X");
    /// Y, N.
    pub const Y: usize = index_of(&FORCE_MOMENT_NAMES, "Y");
    /// Z, N.
    pub const Z: usize = index_of(&FORCE_MOMENT_NAMES, "Z");
    /// L, N·m.
    pub const L: usize = index_of(&FORCE_MOMENT_NAMES, "L");
    /// M, N·m.
    pub const M: usize = index_of(&FORCE_MOMENT_NAMES, "M");
    /// N, N·m.
    pub const N: usize = index_of(&FORCE_MOMENT_NAMES, "N");
}
}

behind! { "aircraft":
/// Indices into the aircraft's control array, by name.
pub mod control_index {
    use super::{index_of, CONTROL_NAMES};

    /// Elevator δe, rad.
    pub const ELEVATOR: usize = index_of(&CONTROL_NAMES, "de");
    /// Aileron δa, rad.
    pub const AILERON: usize = index_of(&CONTROL_NAMES, "da");
    /// Rudder δr, rad.
    pub const RUDDER: usize = index_of(&CONTROL_NAMES, "dr");
    /// Throttle δT, 0…1.
    pub const THROTTLE: usize = index_of(&CONTROL_NAMES, "dt");
}
}

behind! { "f16":
/// Indices into the F-16's control array, by name.
pub mod f16_control_index {
    use super::{index_of, F16_CONTROL_NAMES};

    /// Throttle, 0…1.
    pub const THROTTLE: usize = index_of(&F16_CONTROL_NAMES, "throttle");
    /// Elevator, rad (Stevens & Lewis sign).
    pub const ELEVATOR: usize = index_of(&F16_CONTROL_NAMES, "elevator");
    /// Aileron, rad (Stevens & Lewis sign).
    pub const AILERON: usize = index_of(&F16_CONTROL_NAMES, "aileron");
    /// Rudder, rad (Stevens & Lewis sign).
    pub const RUDDER: usize = index_of(&F16_CONTROL_NAMES, "rudder");
}

/// Index of the F-16's engine power state (%), after the 12 shared states.
pub const F16_POWER: usize = index_of(&F16_STATE_NAMES, "power");

/// Indices into the F-16's parameter array, by name.
pub mod f16_param_index {
    use super::{index_of, F16_PARAM_NAMES};

    /// Mass, kg.
    pub const MASS: usize = index_of(&F16_PARAM_NAMES, "mass");
    /// g, m/s².
    pub const G: usize = index_of(&F16_PARAM_NAMES, "g");
    /// Ix, kg·m².
    pub const IX: usize = index_of(&F16_PARAM_NAMES, "ix");
    /// Iy, kg·m².
    pub const IY: usize = index_of(&F16_PARAM_NAMES, "iy");
    /// Iz, kg·m².
    pub const IZ: usize = index_of(&F16_PARAM_NAMES, "iz");
    /// Ixz, kg·m².
    pub const IXZ: usize = index_of(&F16_PARAM_NAMES, "ixz");
    /// S, m².
    pub const S_REF: usize = index_of(&F16_PARAM_NAMES, "s_ref");
    /// b, m.
    pub const B_SPAN: usize = index_of(&F16_PARAM_NAMES, "b_span");
    /// c̄, m.
    pub const C_BAR: usize = index_of(&F16_PARAM_NAMES, "c_bar");
    /// Tables' moment reference, fraction of c̄.
    pub const XCG_REF: usize = index_of(&F16_PARAM_NAMES, "xcg_ref");
    /// Centre of mass, fraction of c̄.
    pub const XCG: usize = index_of(&F16_PARAM_NAMES, "xcg");
    /// Engine angular momentum, kg·m²/s.
    pub const ENGINE_MOMENTUM: usize = index_of(&F16_PARAM_NAMES, "engine_momentum");
}
}

pub(crate) const fn str_eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_name_the_entries_they_index() {
        assert_eq!(STATE_NAMES[state_index::THETA], "theta");
        assert_eq!(STATE_NAMES[state_index::Z_D], "z_d");
        assert_eq!(FORCE_MOMENT_NAMES[force_moment_index::M], "M");
        assert_eq!(CONTROL_NAMES[control_index::THROTTLE], "dt");
        assert!(!checks::same(&["u"], &["v"]) && !checks::same(&["u"], &["u", "v"]));
    }
}
