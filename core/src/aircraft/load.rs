//! Reading model files: the `kind` line that tells the two formats apart, the
//! coefficient-file loader, and [`ModelFile`], which loads either kind.
//!
//! Every model file starts with `kind = "coefficients"` or
//! `kind = "derivatives"`. The kind is read first, from the raw TOML, so a file
//! of the wrong kind gets one clear error instead of a list of "unknown field"
//! complaints about the other format's sections.

use super::error::{AircraftFileError, AircraftFileErrorKind as Kind};
use super::model::{
    Aerodynamics, Aircraft, FlightCondition, Geometry, Limits, MassProperties, Thrust,
};
use super::toml_location::SourceFile;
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
}

impl FileKind {
    /// The value of `kind` in the file.
    pub fn as_str(self) -> &'static str {
        match self {
            FileKind::Coefficients => "coefficients",
            FileKind::Derivatives => "derivatives",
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
}

impl ModelFile {
    /// Parses and validates a model file of either kind; `file_label` names it
    /// in errors.
    pub fn from_toml_str(text: &str, file_label: &str) -> Result<Self, AircraftFileError> {
        let source = SourceFile {
            text,
            label: file_label,
        };
        match file_kind(&source)? {
            FileKind::Coefficients => {
                Aircraft::from_toml_str(text, file_label).map(ModelFile::Coefficients)
            }
            FileKind::Derivatives => {
                DerivativeTable::from_toml_str(text, file_label).map(ModelFile::Derivatives)
            }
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
        let source = SourceFile {
            text,
            label: file_label,
        };
        expect_kind(&source, FileKind::Coefficients)?;
        let file: CoefficientFile = toml::from_str(text).map_err(|e| source.toml_error(&e))?;
        let aircraft = Aircraft {
            name: file.name,
            g: file.g,
            mass: file.mass,
            geometry: file.geometry,
            thrust: file.thrust,
            aero: file.aero,
            limits: file.limits,
            flight_condition: file.flight_condition,
        };
        validate::aircraft(&aircraft, &source)?;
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
        Err(error) => Err(AircraftFileError {
            file: label,
            field: None,
            line: None,
            kind: Kind::Unreadable,
            problem: format!("cannot read the file: {error}"),
            fix: "check the path and the file's permissions".to_owned(),
        }),
    }
}

/// The file's `kind`, read from the raw TOML.
pub(crate) fn file_kind(source: &SourceFile<'_>) -> Result<FileKind, AircraftFileError> {
    let document = toml::de::DeTable::parse(source.text).map_err(|e| source.toml_error(&e))?;
    let Some(kind) = document.get_ref().get("kind") else {
        return Err(AircraftFileError {
            file: source.label.to_owned(),
            field: Some("kind".to_owned()),
            line: None,
            kind: Kind::MissingField,
            problem: "the file does not say what it holds: required top-level field `kind` is missing".to_owned(),
            fix: "add `kind = \"coefficients\"` (an aircraft) or `kind = \"derivatives\"` (a derivative table) as the first line".to_owned(),
        });
    };
    match kind.get_ref().as_str() {
        Some("coefficients") => Ok(FileKind::Coefficients),
        Some("derivatives") => Ok(FileKind::Derivatives),
        Some(other) => Err(source.field_error(
            "kind",
            Kind::InvalidValue,
            format!("`{other}` is not a kind of model file"),
            "write `kind = \"coefficients\"` or `kind = \"derivatives\"`",
        )),
        None => Err(source.field_error(
            "kind",
            Kind::WrongType,
            format!(
                "`kind` must be a string, but is a {}",
                kind.get_ref().type_str()
            ),
            "write `kind = \"coefficients\"` or `kind = \"derivatives\"` (with quotes)",
        )),
    }
}

/// Fails unless the file is of kind `wanted`.
pub(crate) fn expect_kind(
    source: &SourceFile<'_>,
    wanted: FileKind,
) -> Result<(), AircraftFileError> {
    let found = file_kind(source)?;
    if found == wanted {
        return Ok(());
    }
    let loader = match found {
        FileKind::Coefficients => "Aircraft::load",
        FileKind::Derivatives => "DerivativeTable::load",
    };
    Err(source.field_error(
        "kind",
        Kind::WrongFileKind,
        format!(
            "this is a `{}` file, but a `{}` file was expected",
            found.as_str(),
            wanted.as_str()
        ),
        format!("load it with {loader}, or with ModelFile::load, which accepts both kinds"),
    ))
}
