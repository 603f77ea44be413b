//! The Stevens & Lewis F-16 file (`kind = "f16"`, `core/aircraft/f16.toml`):
//! the constants of the table model whose tables are compiled into the
//! generated `f16_*` kernels. `docs/aircraft-files.md` documents the file.

use serde::Deserialize;

use super::error::FileError;
use super::load::expect_kind;
use super::model::{FlightCondition, Geometry, Limits, MassProperties};
use super::toml_file::TomlFile;
use super::validate;
use crate::layout::{F16_PARAM_LEN, F16_PARAM_NAMES};

/// The F-16 of Stevens & Lewis, Appendix A, as its file gives it (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct F16Aircraft {
    /// Human-readable name.
    pub name: String,
    /// Gravitational acceleration g, m/s².
    pub g: f64,
    /// Mass and body-axis inertia.
    pub mass: MassProperties,
    /// Reference geometry of the tables' coefficients.
    pub geometry: Geometry,
    /// `[moments]`: the tables' moment reference and the centre of mass.
    pub moments: MomentReference,
    /// `[engine]`: the engine's angular momentum.
    pub engine: Engine,
    /// α range of the tables, control travel and rates.
    pub limits: Limits,
    /// Default flight condition.
    pub flight_condition: FlightCondition,
}

/// `[moments]`: longitudinal positions as fractions of c̄, aft positive.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MomentReference {
    /// Moment reference of the tables' Cm and Cn, fraction of c̄ (–).
    pub xcg_ref: f64,
    /// Centre of mass, fraction of c̄ (–).
    pub xcg: f64,
}

/// `[engine]`.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Engine {
    /// Angular momentum of the rotating engine along +x body, kg·m²/s.
    pub angular_momentum: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    #[allow(dead_code)] // Read (and checked) by `file_kind`; here for deny_unknown_fields.
    kind: serde::de::IgnoredAny,
    name: String,
    g: f64,
    mass: MassProperties,
    geometry: Geometry,
    moments: MomentReference,
    engine: Engine,
    limits: Limits,
    flight_condition: FlightCondition,
}

impl F16Aircraft {
    super::load::file_loaders!("an F-16 file (`kind = \"f16\"`)");

    pub(crate) fn from_file(file: &TomlFile<'_>) -> Result<Self, FileError> {
        expect_kind(file, "f16")?;
        let raw: RawFile = file.deserialize()?;
        let aircraft = F16Aircraft {
            name: raw.name,
            g: raw.g,
            mass: raw.mass,
            geometry: raw.geometry,
            moments: raw.moments,
            engine: raw.engine,
            limits: raw.limits,
            flight_condition: raw.flight_condition,
        };
        validate::f16(&aircraft, file)?;
        Ok(aircraft)
    }

    /// What the reader took where the file is silent: nothing, since
    /// every field is required.
    pub fn notes(&self) -> &[String] {
        &[]
    }
}

super::params::kernel_parameters!(F16Aircraft, F16_PARAM_NAMES, F16_PARAM_LEN, {
    mass => mass.mass,
    g => g,
    ix => mass.ix,
    iy => mass.iy,
    iz => mass.iz,
    ixz => mass.ixz,
    s_ref => geometry.s_ref,
    b_span => geometry.b_span,
    c_bar => geometry.c_bar,
    xcg_ref => moments.xcg_ref,
    xcg => moments.xcg,
    engine_momentum => engine.angular_momentum,
});
