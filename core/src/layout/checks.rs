//! The checks that hold every generated kernel's arrays to the lists of
//! [`crate::layout`], at compile time: by name for the arrays the library
//! reads, and by rule for every kernel of [`crate::generated::KERNELS`].
//! Compiled when every kernel is (the `all-kernels` feature, which `std`
//! turns on), since the rules name kernels of every family.

use super::*;
use crate::generated::{
    aircraft_dxdot_du, aircraft_dxdot_dx, aircraft_trim_steady, aircraft_xdot, f16_dxdot_du,
    f16_dxdot_dx, f16_trim_steady, f16_xdot, nesc_f16_dxdot_du, nesc_f16_dxdot_dx,
    nesc_f16_force_moment, nesc_f16_trim_steady, nesc_f16_xdot, rigid_body_dxdot_du,
    rigid_body_dxdot_dx, rigid_body_full_tensor_xdot, rigid_body_xdot,
};

pub(super) const fn same(a: &[&str], b: &[&str]) -> bool {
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

// The same checks for every kernel, driven by the registry of generated
// kernels (`generated::KERNELS`), so that a new kernel cannot be left out of
// them: every argument of every kernel that is one of the arrays several
// kernels share is held to that array's one list, and a kernel whose arrays
// disagree does not build (the message names the kernel, the argument and
// the rule). The rules, for each argument `a` of each kernel `k`:
//
// - an output named `d<f>_d<x>` (`x` an input of `k`) is a Jacobian: its
//   column labels are `x`'s row labels, and its row labels are those of `k`'s
//   own `f`, or else of the array `SHARED` says `f` is for `k` (or, for a
//   gradient with one column, `x`'s own);
// - any other argument: the `SHARED` entry whose `kernels` is the longest
//   prefix of `k`'s name and whose `argument` is `a`'s name says which array
//   `a` is; its row labels must be that array's and, where the array has
//   units, its row units too (`Array::Own`: an array of its own);
// - an argument no entry names must not have the row labels of another
//   kernel's (non-Jacobian) argument: arrays that look shared need a rule.

use crate::generated::{ArgumentInfo, KernelInfo};

/// Which array the argument `argument` of every kernel whose name starts
/// with `kernels` is: the longest such prefix wins.
#[derive(Clone, Copy)]
pub(crate) struct Shared {
    kernels: &'static str,
    argument: &'static str,
    array: Array,
}

/// The rule that `argument` of the kernels starting `kernels` is `array`.
pub(crate) const fn shared(kernels: &'static str, argument: &'static str, array: Array) -> Shared {
    Shared {
        kernels,
        argument,
        array,
    }
}

/// The arrays the rules of several kinds name.
pub(crate) mod arrays {
    use super::Array::{self, Listed, Of};
    use super::{FORCE_MOMENT_NAMES, FORCE_MOMENT_UNITS, STATE_NAMES, STATE_UNITS};
    /// The 12 body-axis states.
    pub(crate) const STATE: Array = Listed(&STATE_NAMES, &STATE_UNITS);
    /// Their derivatives (units not checked).
    pub(crate) const STATE_DERIVATIVE: Array = Listed(&STATE_NAMES, &[]);
    /// Body-axis force and moment.
    pub(crate) const FORCE_MOMENT: Array = Listed(&FORCE_MOMENT_NAMES, &FORCE_MOMENT_UNITS);
    /// The round Earth's 13 states.
    pub(crate) const EARTH_STATE: Array = Of("earth_sphere_xdot", "x");
    /// The round Earth's mass and inertia.
    pub(crate) const EARTH_PARAMETERS: Array = Of("earth_sphere_xdot", "p");
    /// The air data a force-and-moment kernel reads.
    pub(crate) const AIR_DATA_INPUT: Array = Of("brick_force_moment", "x");
    /// The steady-flight trim's condition.
    pub(crate) const STEADY_CONDITION: Array = Of("aircraft_trim_steady", "c");
    /// The steady-flight trim's residual.
    pub(crate) const STEADY_RESIDUAL: Array = Of("aircraft_trim_steady", "r");
    /// The wings-level trim over WGS-84: its condition.
    pub(crate) const WGS84_CONDITION: Array = Of("nesc_f16_wgs84_trim", "c");
    /// Its residual, for a vehicle without states of its own.
    pub(crate) const WGS84_RESIDUAL: Array = Of("nesc_f16_wgs84_trim", "r");
}

/// The array of a [`Shared`] entry.
#[derive(Clone, Copy)]
pub(crate) enum Array {
    /// One of the lists above: row labels, and row units (empty: not
    /// checked, as for derivatives).
    Listed(&'static [&'static str], &'static [&'static str]),
    /// The same array as the argument (second) of the kernel (first): row
    /// labels and units.
    Of(&'static str, &'static str),
    /// An array of that kernel's own.
    Own,
}

/// The arrays the library reads from here, and those only kernels share.
const SHARED: &[Shared] = {
    use arrays::{
        AIR_DATA_INPUT, EARTH_STATE, FORCE_MOMENT, STATE, STATE_DERIVATIVE, STEADY_CONDITION,
        STEADY_RESIDUAL,
    };
    use Array::{Listed, Of, Own};
    const F16_STATE: Array = Listed(&F16_STATE_NAMES, &F16_STATE_UNITS);
    &[
        shared("rigid_body_", "x", STATE),
        shared("rigid_body_", "xdot", STATE_DERIVATIVE),
        shared("rigid_body_", "u", FORCE_MOMENT),
        shared(
            "rigid_body_",
            "p",
            Listed(&RIGID_BODY_PARAM_NAMES, &RIGID_BODY_PARAM_UNITS),
        ),
        shared(
            "rigid_body_full_tensor_",
            "p",
            Listed(&FULL_INERTIA_PARAM_NAMES, &FULL_INERTIA_PARAM_UNITS),
        ),
        shared("aircraft_", "x", STATE),
        shared("aircraft_", "xdot", STATE_DERIVATIVE),
        shared("aircraft_", "x_trim", STATE),
        shared("aircraft_", "u", Listed(&CONTROL_NAMES, &CONTROL_UNITS)),
        shared(
            "aircraft_",
            "p",
            Listed(&AIRCRAFT_PARAM_NAMES, &AIRCRAFT_PARAM_UNITS),
        ),
        shared(
            "aircraft_air_data",
            "y",
            Listed(&AIR_DATA_NAMES, &AIR_DATA_UNITS),
        ),
        // The kernels for solvers (derive/flightgen_derive/solver.py, docs/mpc.md).
        shared("aircraft_", "dx", STATE),
        shared("aircraft_", "du", Listed(&CONTROL_NAMES, &CONTROL_UNITS)),
        shared("aircraft_", "lam", STATE_DERIVATIVE),
        shared("aircraft_", "jvp", STATE_DERIVATIVE),
        shared("aircraft_", "vjp_x", STATE_DERIVATIVE),
        shared("aircraft_", "vjp_u", Listed(&CONTROL_NAMES, &[])),
        shared("aircraft_", "x_next", STATE),
        shared("aircraft_rk4_step", "h", Of("aircraft_rk4_step", "h")),
        shared("aircraft_trim_steady", "c", STEADY_CONDITION),
        shared("aircraft_trim_steady", "r", STEADY_RESIDUAL),
        shared("f16_", "x", F16_STATE),
        shared("f16_", "xdot", Listed(&F16_STATE_NAMES, &[])),
        shared("f16_", "x_trim", F16_STATE),
        shared("f16_", "u", Listed(&F16_CONTROL_NAMES, &F16_CONTROL_UNITS)),
        shared("f16_", "p", Listed(&F16_PARAM_NAMES, &F16_PARAM_UNITS)),
        shared("f16_trim_steady", "c", STEADY_CONDITION),
        shared("nesc_f16_", "x", STATE),
        shared("nesc_f16_", "xdot", STATE_DERIVATIVE),
        shared("nesc_f16_", "x_trim", STATE),
        shared(
            "nesc_f16_",
            "u",
            Listed(&NESC_F16_CONTROL_NAMES, &NESC_F16_CONTROL_UNITS),
        ),
        shared(
            "nesc_f16_",
            "p",
            Listed(&NESC_F16_PARAM_NAMES, &NESC_F16_PARAM_UNITS),
        ),
        shared("nesc_f16_trim_steady", "c", STEADY_CONDITION),
        shared("nesc_f16_trim_steady", "r", STEADY_RESIDUAL),
        shared("nesc_f16_force_moment", "x", AIR_DATA_INPUT),
        shared(
            "nesc_f16_force_moment",
            "p",
            Of("nesc_f16_force_moment", "p"),
        ),
        shared("nesc_f16_force_moment", "y", FORCE_MOMENT),
        shared("nesc_f16_wgs84_trim", "z", Own),
        shared("nesc_f16_wgs84_trim", "x_trim", EARTH_STATE),
        shared("nesc_f16_wgs84_trim", "p", Of("nesc_f16_wgs84_trim", "p")),
        shared("nesc_f16_wgs84_trim", "c", Of("nesc_f16_wgs84_trim", "c")),
        shared("nesc_f16_wgs84_trim", "r", Of("nesc_f16_wgs84_trim", "r")),
        shared(
            "nesc_f16_earth_parameters",
            "p",
            Of("nesc_f16_wgs84_trim", "p"),
        ),
        // Every vehicle's round-Earth kernels (derive/flightgen_derive/earth_vehicle.py).
        shared("aircraft_force_moment", "x", AIR_DATA_INPUT),
        shared(
            "aircraft_force_moment",
            "s",
            Of("aircraft_force_moment", "s"),
        ),
        shared("aircraft_force_moment", "y", FORCE_MOMENT),
        shared("aircraft_wgs84_trim", "z", Own),
        shared("aircraft_wgs84_trim", "c", Of("nesc_f16_wgs84_trim", "c")),
        shared("aircraft_wgs84_trim", "r", Of("nesc_f16_wgs84_trim", "r")),
        shared("aircraft_wgs84_trim", "x_trim", EARTH_STATE),
        shared("f16_force_moment", "x", AIR_DATA_INPUT),
        shared("f16_force_moment", "s", Of("f16_force_moment", "s")),
        shared("f16_force_moment", "y", Of("f16_force_moment", "y")),
        shared("f16_wgs84_trim", "z", Own),
        shared("f16_wgs84_trim", "c", Of("nesc_f16_wgs84_trim", "c")),
        shared("f16_wgs84_trim", "r", Of("f16_wgs84_trim", "r")),
        shared("f16_wgs84_trim", "x_trim", Of("f16_wgs84_trim", "x_trim")),
        shared(
            "aircraft_earth_parameters",
            "p_earth",
            Of("earth_sphere_xdot", "p"),
        ),
        shared(
            "f16_earth_parameters",
            "p_earth",
            Of("earth_sphere_xdot", "p"),
        ),
        shared(
            "nesc_f16_earth_parameters",
            "p_earth",
            Of("earth_sphere_xdot", "p"),
        ),
        shared("nesc_f16_aero", "x", Of("nesc_f16_aero", "x")),
        shared("nesc_f16_aero", "y", Of("nesc_f16_aero", "y")),
        shared("nesc_f16_inertia", "x", Of("nesc_f16_inertia", "x")),
        shared("nesc_f16_inertia", "y", Of("nesc_f16_inertia", "y")),
        shared("nesc_f16_prop", "x", Of("nesc_f16_prop", "x")),
        shared("nesc_f16_prop", "y", Of("nesc_f16_prop", "y")),
        shared("earth_", "x", EARTH_STATE),
        shared("earth_", "xdot", Of("earth_sphere_xdot", "xdot")),
        shared("earth_", "u", FORCE_MOMENT),
        shared("earth_", "p", Of("earth_sphere_xdot", "p")),
        shared("earth_", "w", Of("earth_sphere_outputs", "w")),
        shared("earth_", "y", Of("earth_sphere_outputs", "y")),
        shared("earth_", "g", Of("earth_sphere_state_from_geodetic", "g")),
        shared("earth_", "a", Of("earth_sphere_air_acceleration", "a")),
        shared("earth_", "s", Of("earth_sphere_sensed", "s")),
        shared("brick_aero", "x", Of("brick_aero", "x")),
        shared("brick_aero", "y", Of("brick_aero", "y")),
        shared("brick_force_moment", "x", AIR_DATA_INPUT),
        shared("brick_force_moment", "p", Of("brick_force_moment", "p")),
        shared("brick_force_moment", "y", FORCE_MOMENT),
        shared("brick_inertia", "y", Of("brick_inertia", "y")),
        shared("cannonball_force_moment", "x", AIR_DATA_INPUT),
        shared(
            "cannonball_force_moment",
            "p",
            Of("cannonball_force_moment", "p"),
        ),
        shared("cannonball_force_moment", "y", FORCE_MOMENT),
        shared("cannonball_inertia", "y", Of("brick_inertia", "y")),
        shared("table_cl", "x", Of("table_cl", "x")),
        shared("table_dlda", "x", Of("table_cl", "x")),
        shared("table_example", "x", Of("table_example", "x")),
        shared("table_example", "y", Of("table_example", "y")),
    ]
};

/// What an [`Array`] is in a registry.
enum Resolved {
    Labels(&'static [&'static str], &'static [&'static str]),
    Own,
    /// [`Array::Of`] names an argument the registry does not have.
    Missing,
}

const fn resolve(kernels: &[KernelInfo], array: &Array) -> Resolved {
    match *array {
        Array::Listed(names, units) => Resolved::Labels(names, units),
        Array::Own => Resolved::Own,
        Array::Of(kernel, argument) => {
            let mut k = 0;
            while k < kernels.len() {
                if str_eq(kernels[k].name, kernel) {
                    let mut a = 0;
                    while a < kernels[k].inputs.len() + kernels[k].outputs.len() {
                        let found = argument_at(&kernels[k], a);
                        if str_eq(found.name, argument) {
                            return Resolved::Labels(found.row_labels, found.row_units);
                        }
                        a += 1;
                    }
                }
                k += 1;
            }
            Resolved::Missing
        }
    }
}

const fn starts_with(text: &str, prefix: &str) -> bool {
    let (text, prefix) = (text.as_bytes(), prefix.as_bytes());
    if prefix.len() > text.len() {
        return false;
    }
    let mut i = 0;
    while i < prefix.len() {
        if text[i] != prefix[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// Whether `name` is `d<f>_d<x>`.
const fn is_jacobian_name(name: &str, f: &str, x: &str) -> bool {
    let (name, f, x) = (name.as_bytes(), f.as_bytes(), x.as_bytes());
    if f.is_empty() || name.len() != f.len() + x.len() + 3 || name[0] != b'd' {
        return false;
    }
    let mut i = 0;
    while i < f.len() {
        if name[1 + i] != f[i] {
            return false;
        }
        i += 1;
    }
    if name[1 + f.len()] != b'_' || name[2 + f.len()] != b'd' {
        return false;
    }
    let mut i = 0;
    while i < x.len() {
        if name[3 + f.len() + i] != x[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// The entry of `rules` for argument `argument` of kernel `kernel`.
const fn rule<'a>(rules: &'a [Shared], kernel: &str, argument: &str) -> Option<&'a Shared> {
    let mut found: Option<&Shared> = None;
    let mut i = 0;
    while i < rules.len() {
        let candidate = &rules[i];
        if starts_with(kernel, candidate.kernels) && str_eq(candidate.argument, argument) {
            found = match found {
                Some(best) if best.kernels.len() >= candidate.kernels.len() => Some(best),
                _ => Some(candidate),
            };
        }
        i += 1;
    }
    found
}

/// A kernel, one of its arguments, and the rule it breaks.
type Violation = (&'static str, &'static str, &'static str);

/// The input `x` when `argument` of `kernel` is a Jacobian `d<f>_d<x>`
/// (any `f`): the position of `x` among the inputs.
const fn jacobian_input(kernel: &KernelInfo, argument: &ArgumentInfo) -> Option<usize> {
    let name = argument.name.as_bytes();
    let mut x = 0;
    while x < kernel.inputs.len() {
        let input = kernel.inputs[x].name.as_bytes();
        // `d` + at least one byte of `f` + `_d` + x.
        if name.len() > input.len() + 3 && name[0] == b'd' {
            let start = name.len() - input.len() - 2;
            let mut matches = name[start] == b'_' && name[start + 1] == b'd';
            let mut i = 0;
            while matches && i < input.len() {
                matches = name[start + 2 + i] == input[i];
                i += 1;
            }
            if matches {
                return Some(x);
            }
        }
        x += 1;
    }
    None
}

/// The first argument of `kernels` that breaks a rule of `rules`.
const fn layout_violation(kernels: &[KernelInfo], rules: &[Shared]) -> Option<Violation> {
    let mut k = 0;
    while k < kernels.len() {
        let kernel = &kernels[k];
        let mut a = 0;
        while a < kernel.inputs.len() + kernel.outputs.len() {
            let argument = argument_at(kernel, a);
            if let Some(problem) = argument_violation(kernels, rules, k, a) {
                return Some((kernel.name, argument.name, problem));
            }
            a += 1;
        }
        k += 1;
    }
    None
}

/// Argument `a` of `kernel`, inputs first.
const fn argument_at(kernel: &KernelInfo, a: usize) -> &ArgumentInfo {
    if a < kernel.inputs.len() {
        &kernel.inputs[a]
    } else {
        &kernel.outputs[a - kernel.inputs.len()]
    }
}

const fn argument_violation(
    kernels: &[KernelInfo],
    rules: &[Shared],
    k: usize,
    a: usize,
) -> Option<&'static str> {
    let kernel = &kernels[k];
    let argument = argument_at(kernel, a);
    if a >= kernel.inputs.len() {
        if let Some(x) = jacobian_input(kernel, argument) {
            return jacobian_violation(kernels, rules, kernel, argument, &kernel.inputs[x]);
        }
    }
    if let Some(array) = rule(rules, kernel.name, argument.name) {
        match resolve(kernels, &array.array) {
            Resolved::Labels(names, units) => {
                if !same(argument.row_labels, names) {
                    return Some("its row labels are not the shared array's");
                }
                if !units.is_empty() && !same(argument.row_units, units) {
                    return Some("its row units are not the shared array's");
                }
                return None;
            }
            Resolved::Missing => return Some("its rule in SHARED names an argument no kernel has"),
            // Declared its own: labels it happens to share with another
            // kernel's (the wings-level trims' θ, throttle, elevator) are
            // not a shared array.
            Resolved::Own => return None,
        }
    }
    if argument.row_labels.is_empty() {
        return None;
    }
    lookalike_violation(kernels, k, argument)
}

/// What is wrong with `argument`, the Jacobian of `kernel` by `input`: its
/// columns must be labelled as the input, its rows as the function, the
/// kernel's own or the shared array the rules say it is.
const fn jacobian_violation(
    kernels: &[KernelInfo],
    rules: &[Shared],
    kernel: &KernelInfo,
    argument: &ArgumentInfo,
    input: &ArgumentInfo,
) -> Option<&'static str> {
    if !argument.col_labels.is_empty() && !same(argument.col_labels, input.row_labels) {
        return Some("its columns are not labelled as the input it is the Jacobian by");
    }
    // The rows: the kernel's own f, else the array the rules say f is.
    let mut f = 0;
    while f < kernel.inputs.len() + kernel.outputs.len() {
        let candidate = argument_at(kernel, f);
        if is_jacobian_name(argument.name, candidate.name, input.name) {
            return if same(argument.row_labels, candidate.row_labels) {
                None
            } else {
                Some("its rows are not labelled as the kernel's function it is the Jacobian of")
            };
        }
        f += 1;
    }
    let mut r = 0;
    while r < rules.len() {
        let candidate = &rules[r];
        if is_jacobian_name(argument.name, candidate.argument, input.name) {
            if let Some(array) = rule(rules, kernel.name, candidate.argument) {
                return match resolve(kernels, &array.array) {
                    Resolved::Labels(names, _) if same(argument.row_labels, names) => None,
                    Resolved::Missing => Some("its rule in SHARED names an argument no kernel has"),
                    _ => {
                        Some("its rows are not labelled as the shared array it is the Jacobian of")
                    }
                };
            }
        }
        r += 1;
    }
    if argument.ncol == 1 && same(argument.row_labels, input.row_labels) {
        None
    } else {
        Some("a Jacobian whose function is neither the kernel's nor a shared array")
    }
}

/// With no rule, no other kernel's argument (but Jacobians) may have the
/// labels of `argument`, of kernel `k`.
const fn lookalike_violation(
    kernels: &[KernelInfo],
    k: usize,
    argument: &ArgumentInfo,
) -> Option<&'static str> {
    let mut other = 0;
    while other < kernels.len() {
        if other != k {
            let mut b = 0;
            while b < kernels[other].inputs.len() + kernels[other].outputs.len() {
                let candidate = argument_at(&kernels[other], b);
                let jacobian = b >= kernels[other].inputs.len()
                    && jacobian_input(&kernels[other], candidate).is_some();
                if !jacobian && same(candidate.row_labels, argument.row_labels) {
                    return Some("it has another kernel's argument's labels but no rule in SHARED");
                }
                b += 1;
            }
        }
        other += 1;
    }
    None
}

/// `kernel: argument: problem`, for the build error.
const fn violation_text(violation: Option<Violation>) -> ([u8; 256], usize) {
    let mut text = [0u8; 256];
    let mut n = 0;
    if let Some((kernel, argument, problem)) = violation {
        let parts = [
            "layout (core/src/layout/checks.rs): kernel ",
            kernel,
            ", argument ",
            argument,
            ": ",
            problem,
        ];
        let mut p = 0;
        while p < parts.len() {
            let bytes = parts[p].as_bytes();
            let mut i = 0;
            while i < bytes.len() && n < text.len() {
                text[n] = bytes[i];
                n += 1;
                i += 1;
            }
            p += 1;
        }
    }
    (text, n)
}

/// Two tables of rules as one.
const fn concat<const N: usize>(a: &[Shared], b: &[Shared]) -> [Shared; N] {
    let mut out = [a[0]; N];
    let mut i = 0;
    while i < N {
        out[i] = if i < a.len() { a[i] } else { b[i - a.len()] };
        i += 1;
    }
    out
}

/// The rules here and the generated ones of the kinds of DAVE-ML files alone
/// (`crate::layout_rules::LAYOUT_RULES`).
const ALL_RULES: [Shared; SHARED.len() + crate::layout_rules::LAYOUT_RULES.len()] =
    concat(SHARED, crate::layout_rules::LAYOUT_RULES);

const LAYOUT_VIOLATION: Option<Violation> = layout_violation(crate::generated::KERNELS, &ALL_RULES);
const LAYOUT_VIOLATION_TEXT: ([u8; 256], usize) = violation_text(LAYOUT_VIOLATION);
const _: () = if LAYOUT_VIOLATION.is_some() {
    match core::str::from_utf8(LAYOUT_VIOLATION_TEXT.0.split_at(LAYOUT_VIOLATION_TEXT.1).0) {
        Ok(text) => panic!("{}", text),
        Err(_) => {
            panic!("layout: a kernel's argument breaks a rule (its name is not UTF-8 at 256 bytes)")
        }
    }
};

#[cfg(test)]
mod layout_rules {
    use super::*;

    const fn argument(
        name: &'static str,
        ncol: usize,
        row_labels: &'static [&'static str],
        col_labels: &'static [&'static str],
    ) -> ArgumentInfo {
        ArgumentInfo {
            name,
            nrow: row_labels.len(),
            ncol,
            colind: &[],
            row: &[],
            row_labels,
            row_units: &[],
            col_labels,
        }
    }

    const RULES: &[Shared] = &[Shared {
        kernels: "vehicle_",
        argument: "x",
        array: Array::Listed(&["a", "b"], &[]),
    }];

    fn violation(kernels: &[KernelInfo]) -> Option<&'static str> {
        layout_violation(kernels, RULES).map(|(_, _, problem)| problem)
    }

    const GOOD: KernelInfo = KernelInfo {
        name: "vehicle_xdot",
        inputs: &[argument("x", 1, &["a", "b"], &[])],
        outputs: &[
            argument("xdot", 1, &["a", "b"], &[]),
            argument("dxdot_dx", 2, &["a", "b"], &["a", "b"]),
        ],
    };
    const SWAPPED: KernelInfo = KernelInfo {
        inputs: &[argument("x", 1, &["b", "a"], &[])],
        ..GOOD
    };
    const COLUMNS: KernelInfo = KernelInfo {
        outputs: &[argument("dxdot_dx", 2, &["a", "b"], &["b", "a"])],
        ..GOOD
    };
    const ROWS: KernelInfo = KernelInfo {
        outputs: &[
            argument("xdot", 1, &["a", "b"], &[]),
            argument("dxdot_dx", 2, &["b", "a"], &["a", "b"]),
        ],
        ..GOOD
    };
    const ONE: KernelInfo = KernelInfo {
        name: "one",
        inputs: &[argument("y", 1, &["c"], &[])],
        outputs: &[],
    };
    const TWO: KernelInfo = KernelInfo { name: "two", ..ONE };

    #[test]
    fn the_registry_obeys_the_rules_and_a_broken_one_does_not() {
        assert_eq!(
            layout_violation(crate::generated::KERNELS, &ALL_RULES),
            None
        );
        assert_eq!(violation(&[GOOD]), None);
        assert_eq!(
            violation(&[SWAPPED]),
            Some("its row labels are not the shared array's")
        );
        assert_eq!(
            violation(&[COLUMNS]),
            Some("its columns are not labelled as the input it is the Jacobian by")
        );
        assert_eq!(
            violation(&[ROWS]),
            Some("its rows are not labelled as the kernel's function it is the Jacobian of")
        );
        assert_eq!(violation(&[ONE]), None);
        assert_eq!(
            violation(&[ONE, TWO]),
            Some("it has another kernel's argument's labels but no rule in SHARED")
        );
        // Declared each its own, the same labels are no shared array.
        let own = |kernels| Shared {
            kernels,
            argument: "y",
            array: Array::Own,
        };
        assert_eq!(
            layout_violation(&[ONE, TWO], &[own("one"), own("two")]),
            None
        );
        assert_eq!(
            layout_violation(&[ONE, TWO], &[own("one")]).map(|(k, _, _)| k),
            Some("two")
        );
    }
}
