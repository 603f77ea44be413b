//! Reading model files: the `kind` line that tells the formats apart, the
//! coefficient-file loader, and [`ModelFile`], which loads every kind.
//!
//! Every model file starts with `kind = "coefficients"`, `kind = "f16"`,
//! `kind = "nesc-f16"` or `kind = "derivatives"`. The kind is read first,
//! from the raw TOML, so a file of the wrong kind gets one clear error instead of a list of "unknown field"
//! complaints about the other format's sections.

use super::error::{AircraftFileError, Reason};
use super::f16_file::F16Aircraft;
use super::model::{
    Aerodynamics, Aircraft, FlightCondition, Geometry, Limits, MassProperties, Thrust,
};
use super::nesc_f16_file::NescF16Aircraft;
use super::toml_file::TomlFile;
use super::validate;
use crate::derivatives::DerivativeTable;
use serde::Deserialize;
use std::path::Path;

/// What a model file holds, from its top-level `kind` field.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum FileKind {
    /// `kind = "coefficients"`: a nonlinear aircraft ([`Aircraft`]).
    Coefficients,
    /// `kind = "derivatives"`: a linear model as dimensional stability
    /// derivatives ([`DerivativeTable`]).
    Derivatives,
    /// `kind = "f16"`: the Stevens & Lewis F-16 ([`F16Aircraft`]).
    F16,
    /// `kind = "nesc-f16"`: the NESC F-16 DAVE-ML model ([`NescF16Aircraft`]).
    #[serde(rename = "nesc-f16")]
    NescF16,
}

impl FileKind {
    /// The value of `kind` in the file.
    pub fn as_str(self) -> &'static str {
        match self {
            FileKind::Coefficients => "coefficients",
            FileKind::Derivatives => "derivatives",
            FileKind::F16 => "f16",
            FileKind::NescF16 => "nesc-f16",
        }
    }
}

/// Either kind of model file, as loaded.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelFile {
    /// A coefficient-form aircraft.
    Coefficients(Aircraft),
    /// A dimensional derivative table.
    Derivatives(DerivativeTable),
    /// The Stevens & Lewis F-16.
    F16(F16Aircraft),
    /// The NESC F-16.
    NescF16(NescF16Aircraft),
}

impl ModelFile {
    /// Parses and validates a model file of either kind; `file_label` names it
    /// in errors.
    pub fn from_toml_str(text: &str, file_label: &str) -> Result<Self, AircraftFileError> {
        let file = TomlFile::parse(text, file_label)?;
        match file_kind(&file)? {
            FileKind::Coefficients => Aircraft::from_file(&file).map(ModelFile::Coefficients),
            FileKind::Derivatives => DerivativeTable::from_file(&file).map(ModelFile::Derivatives),
            FileKind::F16 => F16Aircraft::from_file(&file).map(ModelFile::F16),
            FileKind::NescF16 => NescF16Aircraft::from_file(&file).map(ModelFile::NescF16),
        }
    }

    /// Reads, parses and validates a model file of either kind.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, AircraftFileError> {
        let (text, label) = read(path.as_ref())?;
        Self::from_toml_str(&text, &label)
    }
}

/// The raw coefficient file; `kind` is checked before this is deserialized.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CoefficientFile {
    #[allow(dead_code)] // Read (and checked) by `file_kind`; here for deny_unknown_fields.
    kind: FileKind,
    name: String,
    g: f64,
    mass: MassProperties,
    geometry: Geometry,
    thrust: Thrust,
    aero: Aerodynamics,
    limits: Limits,
    flight_condition: FlightCondition,
}

impl Aircraft {
    /// Parses and validates a coefficient-form aircraft file
    /// (`kind = "coefficients"`); `file_label` names the file in errors.
    pub fn from_toml_str(text: &str, file_label: &str) -> Result<Self, AircraftFileError> {
        Self::from_file(&TomlFile::parse(text, file_label)?)
    }

    fn from_file(file: &TomlFile<'_>) -> Result<Self, AircraftFileError> {
        expect_kind(file, FileKind::Coefficients)?;
        let raw: CoefficientFile = file.deserialize()?;
        let aircraft = Aircraft {
            name: raw.name,
            g: raw.g,
            mass: raw.mass,
            geometry: raw.geometry,
            thrust: raw.thrust,
            aero: raw.aero,
            limits: raw.limits,
            flight_condition: raw.flight_condition,
        };
        validate::aircraft(&aircraft, file)?;
        Ok(aircraft)
    }

    /// Reads, parses and validates a coefficient-form aircraft file.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, AircraftFileError> {
        let (text, label) = read(path.as_ref())?;
        Self::from_toml_str(&text, &label)
    }
}

/// Reads a file to a string; the label is its path as given.
pub(crate) fn read(path: &Path) -> Result<(String, String), AircraftFileError> {
    let label = path.display().to_string();
    match std::fs::read_to_string(path) {
        Ok(text) => Ok((text, label)),
        Err(error) => Err(AircraftFileError::new(
            label,
            None,
            Reason::Unreadable,
            format!("cannot read the file ({})", io_problem(error.kind())),
            "check the path and the file's permissions",
        )
        .caused_by(error)),
    }
}

/// What an I/O error kind means for a file someone named, in a few words
/// (the error itself is the source).
fn io_problem(cause: std::io::ErrorKind) -> String {
    match cause {
        std::io::ErrorKind::NotFound => "no such file".to_owned(),
        std::io::ErrorKind::PermissionDenied => "permission denied".to_owned(),
        other => other.to_string(),
    }
}

/// The file's `kind`, read from the TOML tree before anything else.
pub(crate) fn file_kind(file: &TomlFile<'_>) -> Result<FileKind, AircraftFileError> {
    let Some(kind) = file.top_level("kind") else {
        return Err(file.field_error(
            "kind",
            Reason::MissingField,
            "the file does not say what it holds: required top-level field `kind` is missing",
            "add `kind = \"coefficients\"` (an aircraft), `kind = \"f16\"` (the Stevens & Lewis F-16), `kind = \"nesc-f16\"` (the NESC F-16) or `kind = \"derivatives\"` (a derivative table) as the first line",
        ));
    };
    match kind.as_str() {
        Some("coefficients") => Ok(FileKind::Coefficients),
        Some("derivatives") => Ok(FileKind::Derivatives),
        Some("f16") => Ok(FileKind::F16),
        Some("nesc-f16") => Ok(FileKind::NescF16),
        Some("scenario") => Err(file.field_error(
            "kind",
            Reason::WrongFileKind,
            "this is a scenario file (`kind = \"scenario\"`: a simulation to run), not an aircraft or derivative-table file",
            "run it with `flightgen simulate` (in Rust, `simulate::Scenario::load`); this command takes the aircraft file the scenario names in `vehicle.aircraft`",
        )),
        Some(other) => Err(file.field_error(
            "kind",
            Reason::InvalidValue,
            format!("`{other}` is not a kind of model file"),
            "write `kind = \"coefficients\"`, `kind = \"f16\"`, `kind = \"nesc-f16\"` or `kind = \"derivatives\"`",
        )),
        None => Err(file.field_error(
            "kind",
            Reason::WrongType,
            format!("`kind` must be a string, but is a {}", kind.type_str()),
            "write `kind = \"coefficients\"`, `kind = \"f16\"`, `kind = \"nesc-f16\"` or `kind = \"derivatives\"` (with quotes)",
        )),
    }
}

/// Fails unless the file is of kind `wanted`.
pub(crate) fn expect_kind(file: &TomlFile<'_>, wanted: FileKind) -> Result<(), AircraftFileError> {
    let found = file_kind(file)?;
    if found == wanted {
        return Ok(());
    }
    let loader = match found {
        FileKind::Coefficients => "Aircraft::load",
        FileKind::Derivatives => "DerivativeTable::load",
        FileKind::F16 => "F16Aircraft::load",
        FileKind::NescF16 => "NescF16Aircraft::load",
    };
    Err(file.field_error(
        "kind",
        Reason::WrongFileKind,
        format!(
            "this is a `{}` file, but a `{}` file was expected",
            found.as_str(),
            wanted.as_str()
        ),
        format!("load it with {loader}, or with ModelFile::load, which accepts every kind"),
    ))
}
