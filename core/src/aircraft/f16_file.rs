//! The Stevens & Lewis F-16 file (`kind = "f16"`, `core/aircraft/f16.toml`):
//! the constants of the table model whose tables are compiled into the
//! generated `f16_*` kernels. `docs/aircraft-files.md` documents the file.

use serde::Deserialize;

use super::error::AircraftFileError;
use super::load::expect_kind;
use super::model::{FlightCondition, Geometry, Limits, MassProperties};
use super::toml_file::TomlFile;
use super::validate;
use crate::layout::{f16_param_index as p, F16_PARAM_LEN, F16_PARAM_NAMES};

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
    /// Parses and validates an F-16 file (`kind = "f16"`); `file_label` names
    /// the file in errors.
    pub fn from_toml_str(text: &str, file_label: &str) -> Result<Self, AircraftFileError> {
        Self::from_file(&TomlFile::parse(text, file_label)?)
    }

    /// Reads, parses and validates an F-16 file.
    pub fn load(path: impl AsRef<std::path::Path>) -> Result<Self, AircraftFileError> {
        let (text, label) = super::load::read(path.as_ref())?;
        Self::from_toml_str(&text, &label)
    }

    pub(crate) fn from_file(file: &TomlFile<'_>) -> Result<Self, AircraftFileError> {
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

    /// The parameter array of the `f16_*` kernels, SI, in the order of
    /// [`F16_PARAM_NAMES`](crate::layout::F16_PARAM_NAMES).
    pub fn params(&self) -> [f64; F16_PARAM_LEN] {
        let mut params = [0.0; F16_PARAM_LEN];
        params[p::MASS] = self.mass.mass;
        params[p::G] = self.g;
        params[p::IX] = self.mass.ix;
        params[p::IY] = self.mass.iy;
        params[p::IZ] = self.mass.iz;
        params[p::IXZ] = self.mass.ixz;
        params[p::S_REF] = self.geometry.s_ref;
        params[p::B_SPAN] = self.geometry.b_span;
        params[p::C_BAR] = self.geometry.c_bar;
        params[p::XCG_REF] = self.moments.xcg_ref;
        params[p::XCG] = self.moments.xcg;
        params[p::ENGINE_MOMENTUM] = self.engine.angular_momentum;
        params
    }

    /// What the reader took where the file is silent: nothing, since
    /// every field is required.
    pub fn notes(&self) -> &[String] {
        &[]
    }

    /// Sets the parameter called `name` (as in
    /// [`F16_PARAM_NAMES`](crate::layout::F16_PARAM_NAMES), e.g. `xcg`) to
    /// `value`; `None` when there is no such parameter.
    pub fn set_param(&mut self, name: &str, value: f64) -> Option<()> {
        let index = F16_PARAM_NAMES.iter().position(|n| *n == name)?;
        let field = match index {
            p::MASS => &mut self.mass.mass,
            p::G => &mut self.g,
            p::IX => &mut self.mass.ix,
            p::IY => &mut self.mass.iy,
            p::IZ => &mut self.mass.iz,
            p::IXZ => &mut self.mass.ixz,
            p::S_REF => &mut self.geometry.s_ref,
            p::B_SPAN => &mut self.geometry.b_span,
            p::C_BAR => &mut self.geometry.c_bar,
            p::XCG_REF => &mut self.moments.xcg_ref,
            p::XCG => &mut self.moments.xcg,
            p::ENGINE_MOMENTUM => &mut self.engine.angular_momentum,
            _ => return None,
        };
        *field = value;
        Some(())
    }

    /// The file path of each parameter-array entry (e.g. `mass.ixz`,
    /// `moments.xcg`), in array order.
    pub fn param_file_paths() -> [&'static str; F16_PARAM_LEN] {
        let mut paths = [""; F16_PARAM_LEN];
        paths[p::MASS] = "mass.mass";
        paths[p::G] = "g";
        paths[p::IX] = "mass.ix";
        paths[p::IY] = "mass.iy";
        paths[p::IZ] = "mass.iz";
        paths[p::IXZ] = "mass.ixz";
        paths[p::S_REF] = "geometry.s_ref";
        paths[p::B_SPAN] = "geometry.b_span";
        paths[p::C_BAR] = "geometry.c_bar";
        paths[p::XCG_REF] = "moments.xcg_ref";
        paths[p::XCG] = "moments.xcg";
        paths[p::ENGINE_MOMENTUM] = "engine.angular_momentum";
        paths
    }
}
