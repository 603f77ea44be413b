//! The names, units and lengths of every kernel array, in one place.
//!
//! Each constant here is taken from a generated kernel module, whose labels
//! and units come from the IR that `derive/` writes (the orders of
//! `docs/conventions.md`). Nothing is typed in twice: the rest of the library,
//! the command line and the tests read their lists from here, and the
//! compile-time checks at the bottom of this file hold every other generated
//! kernel to the same lists, so a kernel whose arrays disagree does not build.
//!
//! Two vehicles share the state: the rigid body, driven by a body-axis force
//! and moment, and the coefficient-form aircraft, driven by its controls.

use crate::generated::{
    aircraft_air_data, aircraft_dxdot_du, aircraft_dxdot_dx, aircraft_fused, aircraft_trim,
    aircraft_xdot, rigid_body_dxdot_du, rigid_body_dxdot_dx, rigid_body_full_tensor_fused,
    rigid_body_full_tensor_xdot, rigid_body_fused, rigid_body_xdot,
};
use crate::generated::{
    aircraft_trim_steady, f16_dxdot_du, f16_dxdot_dx, f16_fused, f16_trim_steady, f16_xdot,
};
use crate::generated::{
    nesc_f16_dxdot_du, nesc_f16_dxdot_dx, nesc_f16_force_moment, nesc_f16_fused,
    nesc_f16_trim_steady, nesc_f16_xdot,
};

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

const fn str_eq(a: &str, b: &str) -> bool {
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

const fn same(a: &[&str], b: &[&str]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if !str_eq(a[i], b[i]) {
            return false;
        }
        i += 1;
    }
    true
}

/// Holds every generated kernel's labels and units to the lists above, so
/// that the lists have one source and the kernels cannot drift apart.
macro_rules! assert_same {
    ($($a:expr => $b:expr;)*) => {
        $(const _: () = assert!(same(&$a, &$b), concat!(stringify!($a), " differs from ", stringify!($b)));)*
    };
}

assert_same! {
    rigid_body_xdot::X_ROW_LABELS => STATE_NAMES;
    rigid_body_xdot::X_ROW_UNITS => STATE_UNITS;
    rigid_body_xdot::XDOT_ROW_LABELS => STATE_NAMES;
    rigid_body_xdot::U_ROW_LABELS => FORCE_MOMENT_NAMES;
    rigid_body_xdot::U_ROW_UNITS => FORCE_MOMENT_UNITS;
    rigid_body_xdot::P_ROW_LABELS => RIGID_BODY_PARAM_NAMES;
    rigid_body_xdot::P_ROW_UNITS => RIGID_BODY_PARAM_UNITS;
    rigid_body_dxdot_dx::X_ROW_LABELS => STATE_NAMES;
    rigid_body_dxdot_dx::DXDOT_DX_ROW_LABELS => STATE_NAMES;
    rigid_body_dxdot_dx::DXDOT_DX_COL_LABELS => STATE_NAMES;
    rigid_body_dxdot_dx::U_ROW_LABELS => FORCE_MOMENT_NAMES;
    rigid_body_dxdot_dx::P_ROW_LABELS => RIGID_BODY_PARAM_NAMES;
    rigid_body_dxdot_du::X_ROW_LABELS => STATE_NAMES;
    rigid_body_dxdot_du::DXDOT_DU_ROW_LABELS => STATE_NAMES;
    rigid_body_dxdot_du::DXDOT_DU_COL_LABELS => FORCE_MOMENT_NAMES;
    rigid_body_dxdot_du::P_ROW_LABELS => RIGID_BODY_PARAM_NAMES;
    rigid_body_fused::XDOT_ROW_LABELS => STATE_NAMES;
    rigid_body_fused::DXDOT_DX_ROW_LABELS => STATE_NAMES;
    rigid_body_fused::DXDOT_DX_COL_LABELS => STATE_NAMES;
    rigid_body_fused::DXDOT_DU_ROW_LABELS => STATE_NAMES;
    rigid_body_fused::DXDOT_DU_COL_LABELS => FORCE_MOMENT_NAMES;
    rigid_body_full_tensor_xdot::X_ROW_LABELS => STATE_NAMES;
    rigid_body_full_tensor_xdot::XDOT_ROW_LABELS => STATE_NAMES;
    rigid_body_full_tensor_xdot::U_ROW_LABELS => FORCE_MOMENT_NAMES;
    rigid_body_full_tensor_xdot::P_ROW_LABELS => FULL_INERTIA_PARAM_NAMES;
    rigid_body_full_tensor_xdot::P_ROW_UNITS => FULL_INERTIA_PARAM_UNITS;
    rigid_body_full_tensor_fused::X_ROW_LABELS => STATE_NAMES;
    rigid_body_full_tensor_fused::XDOT_ROW_LABELS => STATE_NAMES;
    rigid_body_full_tensor_fused::U_ROW_LABELS => FORCE_MOMENT_NAMES;
    rigid_body_full_tensor_fused::DXDOT_DX_COL_LABELS => STATE_NAMES;
    rigid_body_full_tensor_fused::DXDOT_DU_COL_LABELS => FORCE_MOMENT_NAMES;
    aircraft_xdot::X_ROW_LABELS => STATE_NAMES;
    aircraft_xdot::X_ROW_UNITS => STATE_UNITS;
    aircraft_xdot::XDOT_ROW_LABELS => STATE_NAMES;
    aircraft_xdot::U_ROW_LABELS => CONTROL_NAMES;
    aircraft_xdot::U_ROW_UNITS => CONTROL_UNITS;
    aircraft_xdot::P_ROW_LABELS => AIRCRAFT_PARAM_NAMES;
    aircraft_xdot::P_ROW_UNITS => AIRCRAFT_PARAM_UNITS;
    aircraft_fused::X_ROW_LABELS => STATE_NAMES;
    aircraft_fused::X_ROW_UNITS => STATE_UNITS;
    aircraft_fused::XDOT_ROW_LABELS => STATE_NAMES;
    aircraft_fused::DXDOT_DX_ROW_LABELS => STATE_NAMES;
    aircraft_fused::DXDOT_DX_COL_LABELS => STATE_NAMES;
    aircraft_fused::DXDOT_DU_ROW_LABELS => STATE_NAMES;
    aircraft_fused::DXDOT_DU_COL_LABELS => CONTROL_NAMES;
    aircraft_dxdot_dx::X_ROW_LABELS => STATE_NAMES;
    aircraft_dxdot_dx::U_ROW_LABELS => CONTROL_NAMES;
    aircraft_dxdot_dx::P_ROW_LABELS => AIRCRAFT_PARAM_NAMES;
    aircraft_dxdot_dx::DXDOT_DX_ROW_LABELS => STATE_NAMES;
    aircraft_dxdot_dx::DXDOT_DX_COL_LABELS => STATE_NAMES;
    aircraft_dxdot_du::X_ROW_LABELS => STATE_NAMES;
    aircraft_dxdot_du::U_ROW_LABELS => CONTROL_NAMES;
    aircraft_dxdot_du::P_ROW_LABELS => AIRCRAFT_PARAM_NAMES;
    aircraft_dxdot_du::DXDOT_DU_ROW_LABELS => STATE_NAMES;
    aircraft_dxdot_du::DXDOT_DU_COL_LABELS => CONTROL_NAMES;
    aircraft_air_data::X_ROW_LABELS => STATE_NAMES;
    aircraft_air_data::U_ROW_LABELS => CONTROL_NAMES;
    aircraft_air_data::P_ROW_LABELS => AIRCRAFT_PARAM_NAMES;
    aircraft_trim::P_ROW_LABELS => AIRCRAFT_PARAM_NAMES;
    aircraft_trim::P_ROW_UNITS => AIRCRAFT_PARAM_UNITS;
    aircraft_trim_steady::P_ROW_LABELS => AIRCRAFT_PARAM_NAMES;
    aircraft_trim_steady::X_TRIM_ROW_LABELS => STATE_NAMES;
    f16_xdot::X_ROW_LABELS => F16_STATE_NAMES;
    f16_xdot::U_ROW_LABELS => F16_CONTROL_NAMES;
    f16_xdot::P_ROW_LABELS => F16_PARAM_NAMES;
    f16_dxdot_dx::X_ROW_LABELS => F16_STATE_NAMES;
    f16_dxdot_du::U_ROW_LABELS => F16_CONTROL_NAMES;
    f16_trim_steady::P_ROW_LABELS => F16_PARAM_NAMES;
    f16_trim_steady::X_TRIM_ROW_LABELS => F16_STATE_NAMES;
    nesc_f16_fused::X_ROW_LABELS => STATE_NAMES;
    nesc_f16_fused::X_ROW_UNITS => STATE_UNITS;
    nesc_f16_fused::XDOT_ROW_LABELS => STATE_NAMES;
    nesc_f16_xdot::X_ROW_LABELS => STATE_NAMES;
    nesc_f16_xdot::U_ROW_LABELS => NESC_F16_CONTROL_NAMES;
    nesc_f16_xdot::P_ROW_LABELS => NESC_F16_PARAM_NAMES;
    nesc_f16_dxdot_dx::U_ROW_LABELS => NESC_F16_CONTROL_NAMES;
    nesc_f16_dxdot_dx::P_ROW_LABELS => NESC_F16_PARAM_NAMES;
    nesc_f16_dxdot_du::U_ROW_LABELS => NESC_F16_CONTROL_NAMES;
    nesc_f16_dxdot_du::DXDOT_DU_COL_LABELS => NESC_F16_CONTROL_NAMES;
    nesc_f16_force_moment::U_ROW_LABELS => NESC_F16_CONTROL_NAMES;
    nesc_f16_trim_steady::P_ROW_LABELS => NESC_F16_PARAM_NAMES;
    nesc_f16_trim_steady::P_ROW_UNITS => NESC_F16_PARAM_UNITS;
    nesc_f16_trim_steady::X_TRIM_ROW_LABELS => STATE_NAMES;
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
        assert!(!same(&["u"], &["v"]) && !same(&["u"], &["u", "v"]));
    }
}
