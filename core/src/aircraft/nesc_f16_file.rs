//! The NESC F-16 file (`kind = "nesc-f16"`, `core/aircraft/nesc-f16.toml`):
//! the parameters of the DAVE-ML model compiled into the generated
//! `nesc_f16_*` kernels (centre of mass, mass, g), its control travel and a
//! default flight condition. `docs/aircraft-files.md` documents the file.

use serde::Deserialize;

use super::error::{AircraftFileError, Reason};
use super::load::expect_kind;
use super::model::{FlightCondition, Limits};
use super::toml_file::TomlFile;
use super::validate;
use crate::layout::{index_of, NESC_F16_PARAM_LEN, NESC_F16_PARAM_NAMES};

/// The DAVE-ML model the `nesc_f16_*` kernels were generated from, as the
/// file's `model` field must name it (relative to the repository).
pub const NESC_F16_MODEL: &str = "derive/daveml/nesc-f16";

/// The NESC F-16 as its file gives it (SI; the centre of mass in % MAC).
#[derive(Clone, Debug, PartialEq)]
pub struct NescF16Aircraft {
    /// Human-readable name.
    pub name: String,
    /// Gravitational acceleration g, m/s².
    pub g: f64,
    /// `[mass]`: mass and centre of mass.
    pub mass: NescF16Mass,
    /// α range of the tables and control travel.
    pub limits: Limits,
    /// Default flight condition.
    pub flight_condition: FlightCondition,
}

/// `[mass]` of a NESC F-16 file. The inertia tensor is the model's own
/// (`inertia.dml`), compiled into the kernels.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NescF16Mass {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of mass, % MAC aft of the leading edge of the mean aerodynamic
    /// chord (the model's moments are about 35 % MAC).
    pub cg_pct_mac: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    #[allow(dead_code)] // Read (and checked) by `file_kind`; here for deny_unknown_fields.
    kind: serde::de::IgnoredAny,
    name: String,
    model: String,
    g: f64,
    mass: NescF16Mass,
    limits: Limits,
    flight_condition: FlightCondition,
}

const CG: usize = index_of(&NESC_F16_PARAM_NAMES, "cg");
const MASS: usize = index_of(&NESC_F16_PARAM_NAMES, "mass");
const G: usize = index_of(&NESC_F16_PARAM_NAMES, "g");

impl NescF16Aircraft {
    /// Parses and validates a NESC F-16 file (`kind = "nesc-f16"`);
    /// `file_label` names the file in errors.
    pub fn from_toml_str(text: &str, file_label: &str) -> Result<Self, AircraftFileError> {
        Self::from_file(&TomlFile::parse(text, file_label)?)
    }

    /// Reads, parses and validates a NESC F-16 file.
    pub fn load(path: impl AsRef<std::path::Path>) -> Result<Self, AircraftFileError> {
        let (text, label) = super::load::read(path.as_ref())?;
        Self::from_toml_str(&text, &label)
    }

    pub(crate) fn from_file(file: &TomlFile<'_>) -> Result<Self, AircraftFileError> {
        expect_kind(file, "nesc-f16")?;
        let raw: RawFile = file.deserialize()?;
        // The model is compiled into the kernels: a file cannot point them elsewhere.
        if raw.model.trim_end_matches('/') != NESC_F16_MODEL {
            return Err(file.field_error(
                "model",
                Reason::InvalidValue,
                format!(
                    "`{}` is not the model the nesc_f16_* kernels were generated from ({NESC_F16_MODEL})",
                    raw.model
                ),
                format!(
                    "write `model = \"{NESC_F16_MODEL}\"`; another DAVE-ML model needs kernels of its own (docs/daveml.md)"
                ),
            ));
        }
        let aircraft = NescF16Aircraft {
            name: raw.name,
            g: raw.g,
            mass: raw.mass,
            limits: raw.limits,
            flight_condition: raw.flight_condition,
        };
        validate::nesc_f16(&aircraft, file)?;
        Ok(aircraft)
    }

    /// The parameter array of the `nesc_f16_*` kernels, in the order of
    /// [`NESC_F16_PARAM_NAMES`](crate::layout::NESC_F16_PARAM_NAMES).
    pub fn params(&self) -> [f64; NESC_F16_PARAM_LEN] {
        let mut params = [0.0; NESC_F16_PARAM_LEN];
        params[CG] = self.mass.cg_pct_mac;
        params[MASS] = self.mass.mass;
        params[G] = self.g;
        params
    }

    /// What the reader took where the file is silent: nothing, since
    /// every field is required.
    pub fn notes(&self) -> &[String] {
        &[]
    }

    /// Sets the parameter called `name` (as in
    /// [`NESC_F16_PARAM_NAMES`](crate::layout::NESC_F16_PARAM_NAMES): `cg`,
    /// `mass`, `g`) to `value`; `None` when there is no such parameter.
    pub fn set_param(&mut self, name: &str, value: f64) -> Option<()> {
        let field = match NESC_F16_PARAM_NAMES.iter().position(|n| *n == name)? {
            CG => &mut self.mass.cg_pct_mac,
            MASS => &mut self.mass.mass,
            G => &mut self.g,
            _ => return None,
        };
        *field = value;
        Some(())
    }

    /// The file path of each parameter-array entry, in array order.
    pub fn param_file_paths() -> [&'static str; NESC_F16_PARAM_LEN] {
        let mut paths = [""; NESC_F16_PARAM_LEN];
        paths[CG] = "mass.cg_pct_mac";
        paths[MASS] = "mass.mass";
        paths[G] = "g";
        paths
    }
}
