//! The one error type of every input file (coefficient aircraft files,
//! derivative tables, scenarios): which file, which field, which line, what is
//! wrong and how to fix it.

use std::error::Error;
use std::fmt;
use std::sync::Arc;

/// Why a file was rejected. Lets callers and tests match on the problem
/// without parsing the message.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Reason {
    /// The file could not be read from disk; the I/O error is the
    /// [`source`](Error::source).
    Unreadable,
    /// The text is not valid TOML; the `toml` crate's error is the
    /// [`source`](Error::source).
    Syntax,
    /// A required field is absent.
    MissingField,
    /// A field that the format does not have (often a misspelling).
    UnknownField,
    /// A field has the wrong TOML type (e.g. a string where a number belongs).
    WrongType,
    /// A field has a value outside its fixed set (e.g. `units = "metric"`).
    InvalidValue,
    /// The file's `kind` is not the one expected (`kind = "derivatives"`
    /// given to the coefficient loader, or the reverse).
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

/// Why a file was rejected, with enough context to fix it.
///
/// `Display` renders `file:line: field `path`: problem. Fix: ...`. An error
/// caused by another one (an I/O or TOML syntax error) returns it from
/// [`Error::source`].
#[derive(Clone, Debug)]
pub struct FileError {
    /// The file's label: its path when loaded from disk, else the label passed
    /// to `from_toml_str`.
    pub file: String,
    /// Dotted path of the field at fault, e.g. `mass.ixz` or `input[2].width`;
    /// `None` when the problem is not in one field (unreadable file, TOML
    /// syntax).
    pub field: Option<String>,
    /// 1-based line number, where the TOML text gives one. (`u32` keeps the
    /// error small enough to return by value everywhere.)
    pub line: Option<u32>,
    /// Which rule was broken.
    pub reason: Reason,
    /// What is wrong, as a sentence.
    pub problem: String,
    /// How to fix it, as a sentence.
    pub fix: String,
    extra: Option<Arc<Extra>>,
}

/// What caused an error.
type Cause = Box<dyn Error + Send + Sync>;

/// What few errors have, behind one thin pointer so that every error stays
/// small: the error that caused it, and the file's other broken rules.
#[derive(Debug)]
struct Extra {
    cause: Option<Cause>,
    further: Vec<FileError>,
}

impl FileError {
    /// An error about `field` of `file` (no line known, no underlying cause).
    pub fn new(
        file: impl Into<String>,
        field: Option<String>,
        reason: Reason,
        problem: impl Into<String>,
        fix: impl Into<String>,
    ) -> Self {
        Self {
            file: file.into(),
            field,
            line: None,
            reason,
            problem: problem.into(),
            fix: fix.into(),
            extra: None,
        }
    }

    /// The file's other broken rules, found with this one: a file with
    /// several mistakes reports them all at once (the physical rules of
    /// model files; a field that does not parse stops the reading there).
    pub fn further(&self) -> &[FileError] {
        self.extra
            .as_deref()
            .map_or(&[], |extra| extra.further.as_slice())
    }

    fn cause(&self) -> Option<&Cause> {
        self.extra.as_deref().and_then(|extra| extra.cause.as_ref())
    }

    /// The first of `errors` with the rest as its [`Self::further`];
    /// `None` for none.
    pub(crate) fn all(mut errors: Vec<Self>) -> Option<Self> {
        if errors.is_empty() {
            return None;
        }
        let mut first = errors.remove(0);
        if !errors.is_empty() {
            // A broken rule has no cause: the first keeps its own, if any.
            let cause = first
                .extra
                .take()
                .and_then(|extra| Arc::try_unwrap(extra).ok())
                .and_then(|extra| extra.cause);
            first.extra = Some(Arc::new(Extra {
                cause,
                further: errors,
            }));
        }
        Some(first)
    }

    /// The same error, pointing at `line`.
    pub(crate) fn at_line(self, line: Option<u32>) -> Self {
        Self { line, ..self }
    }

    /// The same error, caused by `cause`.
    pub(crate) fn caused_by(self, cause: impl Error + Send + Sync + 'static) -> Self {
        let further = self.further().to_vec();
        Self {
            extra: Some(Arc::new(Extra {
                cause: Some(Box::new(cause)),
                further,
            })),
            ..self
        }
    }
}

/// Equal when they say the same thing; causes compare by their message (an
/// `io::Error` has no equality of its own).
impl PartialEq for FileError {
    fn eq(&self, other: &Self) -> bool {
        let cause = |e: &Self| e.cause().map(ToString::to_string);
        (
            &self.file,
            &self.field,
            self.line,
            self.reason,
            &self.problem,
            &self.fix,
        ) == (
            &other.file,
            &other.field,
            other.line,
            other.reason,
            &other.problem,
            &other.fix,
        ) && cause(self) == cause(other)
            && self.further() == other.further()
    }
}

impl Eq for FileError {}

impl fmt::Display for FileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
        }
        write!(f, ": ")?;
        if let Some(field) = &self.field {
            write!(f, "field `{field}`: ")?;
        }
        write!(f, "{}. Fix: {}", self.problem, self.fix)?;
        for other in self.further() {
            write!(f, "\n  also: {other}")?;
        }
        Ok(())
    }
}

impl Error for FileError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        self.cause().map(|cause| &**cause as &(dyn Error + 'static))
    }
}
