//! The NESC F-16 file (`kind = "nesc-f16"`, `core/aircraft/nesc-f16.toml`):
//! the parameters of the DAVE-ML model compiled into the generated
//! `nesc_f16_*` kernels (centre of mass, mass, g), its control travel and a
//! default flight condition. `docs/aircraft-files.md` documents the file.

use serde::Deserialize;

use super::error::{FileError, Reason};
use super::load::expect_kind;
use super::model::{FlightCondition, Limits};
use super::toml_file::TomlFile;
use super::validate;
use crate::layout::{NESC_F16_PARAM_LEN, NESC_F16_PARAM_NAMES};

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

impl NescF16Aircraft {
    super::load::file_loaders!("a NESC F-16 file (`kind = \"nesc-f16\"`)");

    pub(crate) fn from_file(file: &TomlFile<'_>) -> Result<Self, FileError> {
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

    /// What the reader took where the file is silent: nothing, since
    /// every field is required.
    pub fn notes(&self) -> &[String] {
        &[]
    }
}

super::params::kernel_parameters!(NescF16Aircraft, NESC_F16_PARAM_NAMES, NESC_F16_PARAM_LEN, {
    cg => mass.cg_pct_mac,
    mass => mass.mass,
    g => g,
});
