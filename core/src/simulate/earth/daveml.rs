//! `vehicle.daveml`: an imported DAVE-ML model flown over a round Earth, by
//! its generated `<model>_force_moment` kernel (derive/flightgen_derive/
//! daveml_vehicle.py; docs/daveml.md "Flying a model"). The kernels are found
//! by the model's name in the generated registry `daveml_models.rs`, so a
//! newly imported model needs no hand-written Rust.

use std::fmt;

use super::daveml_models::MODELS;
use super::model::{earth_output as y, EarthOutputs};

/// A composed model's force-and-moment kernel on slices: `x` = (u_a, v_a,
/// w_a m/s, p, q, r rad/s, h m, ρ kg/m³, a m/s), `u`, `p` → `y` = (X, Y,
/// Z N, L, M, N N·m); false if `u` or `p` has the wrong length.
pub type ForceMomentKernel = fn(&[f64; 9], &[f64], &[f64], &mut [f64; 6]) -> bool;

/// One composed model: its kernels, labels and units (an entry of the
/// generated registry).
pub struct DavemlModel {
    /// The model's name (`derive/daveml/<name>/model.toml`'s `name`).
    pub name: &'static str,
    /// Its manifest, from the repository's root.
    pub manifest: &'static str,
    /// The force-and-moment kernel's name, `<name>_force_moment`.
    pub kernel: &'static str,
    /// The kernel's controls `u`: the aero file's inputs that are not air data.
    pub controls: &'static [&'static str],
    /// Their SI units.
    pub control_units: &'static [&'static str],
    /// The kernel's parameters `p`: constants of the aero file, by varID.
    pub parameters: &'static [&'static str],
    /// Their SI units.
    pub parameter_units: &'static [&'static str],
    /// Their values in the file, SI.
    pub parameter_defaults: &'static [f64],
    /// The kernel `kernel`.
    pub force_moment: ForceMomentKernel,
    /// The inertia file's mass properties as the round-Earth kernels' `p`:
    /// m kg, Ix, Iy, Iz, Ixy, Iyz, Ixz kg·m².
    pub mass_properties: fn() -> [f64; 7],
}

impl fmt::Debug for DavemlModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "DavemlModel({})", self.name)
    }
}

impl PartialEq for DavemlModel {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

/// Every composed model, in name order.
pub fn daveml_models() -> &'static [DavemlModel] {
    MODELS
}

/// The composed model named `name`; an unknown name's error lists the known ones.
pub fn daveml_model(name: &str) -> Result<&'static DavemlModel, String> {
    MODELS.iter().find(|m| m.name == name).ok_or_else(|| {
        let known: Vec<String> = MODELS.iter().map(|m| format!("`{}`", m.name)).collect();
        format!(
            "no imported DAVE-ML model named `{name}` composes a vehicle; the known ones are {}",
            if known.is_empty() {
                "none".to_owned()
            } else {
                known.join(", ")
            }
        )
    })
}

/// A composed model with its constant controls and parameters (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct DavemlAerodynamics {
    /// The model.
    pub model: &'static DavemlModel,
    /// `u`, in the order of [`DavemlModel::controls`].
    pub controls: Vec<f64>,
    /// `p`, in the order of [`DavemlModel::parameters`].
    pub parameters: Vec<f64>,
}

impl DavemlAerodynamics {
    /// Body-axis force (N) and moment about the centre of mass (N·m) at the
    /// outputs `y`: the air-relative velocity, the body's rates relative to
    /// the Earth (the air-relative ones, as for every round-Earth vehicle:
    /// vehicle.rs), altitude, density and speed of sound.
    pub fn force_moment(&self, y: &EarthOutputs) -> [f64; 6] {
        let x = [
            y[y::U_A],
            y[y::U_A + 1],
            y[y::U_A + 2],
            y[y::P_E],
            y[y::P_E + 1],
            y[y::P_E + 2],
            y[y::H],
            y[y::DENSITY],
            y[y::SPEED_OF_SOUND],
        ];
        let mut out = [f64::NAN; 6];
        // The lengths were checked when the vehicle was read; a wrong one
        // gives NaN, which stops the run, rather than a panic.
        (self.model.force_moment)(&x, &self.controls, &self.parameters, &mut out);
        out
    }
}
