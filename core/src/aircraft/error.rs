//! The one error type of every model file (coefficient aircraft files and
//! derivative tables): which file, which field, which line, what is wrong and how
//! to fix it.

use std::fmt;

/// Which rule a model file broke. Lets callers and tests match on the kind of
/// problem without parsing the message.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum AircraftFileErrorKind {
    /// The file could not be read from disk.
    Unreadable,
    /// The text is not valid TOML.
    Syntax,
    /// A required field is absent.
    MissingField,
    /// A field that the format does not have (often a misspelling).
    UnknownField,
    /// A field has the wrong TOML type (e.g. a string where a number belongs).
    WrongType,
    /// A field has a value outside its fixed set (e.g. `units = "metric"`).
    InvalidValue,
    /// The file is of the other kind (`kind = "derivatives"` given to the
    /// coefficient loader, or the reverse).
    WrongFileKind,
    /// A number is NaN or infinite.
    NotFinite,
    /// A quantity that must be strictly positive is zero or negative.
    NotPositive,
    /// A quantity that must not be negative is negative.
    Negative,
    /// The moments of inertia break a triangle inequality (Ix + Iy ≥ Iz and the
    /// two rotations of it), so no real mass distribution has them.
    InertiaTriangle,
    /// The product of inertia is too large: Ix·Iz must exceed Ixz².
    InertiaProduct,
    /// A lower limit is not below its upper limit.
    LimitsInverted,
    /// A throttle limit lies outside 0…1.
    ThrottleOutOfRange,
    /// An angle is larger than any sensible angle in radians: probably degrees.
    AngleLooksLikeDegrees,
    /// Exactly one of two alternative fields must be given (e.g. `speed` or
    /// `mach`), and the file gives both or neither.
    ExactlyOneOf,
    /// The flight condition lies outside the aircraft's own limits.
    OutsideLimits,
    /// A combination of values makes the linear equations singular
    /// (e.g. m − Zẇ ≤ 0).
    Singular,
}

/// Why a model file was rejected, with enough context to fix it.
///
/// `Display` renders `file:line: field `path`: problem. Fix: ...`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AircraftFileError {
    /// The file's label: its path when loaded from disk, else the label passed
    /// to `from_toml_str`.
    pub file: String,
    /// Dotted path of the field at fault, e.g. `mass.ixz`; `None` when the
    /// problem is not in one field (unreadable file, TOML syntax).
    pub field: Option<String>,
    /// 1-based line number, where the TOML text gives one.
    pub line: Option<usize>,
    /// Which rule was broken.
    pub kind: AircraftFileErrorKind,
    /// What is wrong, as a sentence.
    pub problem: String,
    /// How to fix it, as a sentence.
    pub fix: String,
}

impl fmt::Display for AircraftFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
        }
        write!(f, ": ")?;
        if let Some(field) = &self.field {
            write!(f, "field `{field}`: ")?;
        }
        write!(f, "{}. Fix: {}", self.problem, self.fix)
    }
}

impl std::error::Error for AircraftFileError {}
