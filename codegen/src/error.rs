//! The one error type of the crate.
//!
//! Every error names the file it is about and, where it applies, the place in
//! the file: an instruction (index and op) or a field path such as
//! `inputs[1].colind`. The `Display` form is what the binary prints and what
//! the tests assert on:
//!
//! ```text
//! ir/foo.json: instruction 17 (mul): reads slot 5 before it is written
//! ir/foo.json: outputs[0].row: entry 3 is 12, not below nrow = 12
//! ```

use std::fmt::{self, Display};

/// What went wrong, in the coarse sense the binary needs for its exit code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The IR (or an option) is invalid: fix the input.
    InvalidInput,
    /// Reading or writing a file failed.
    Io,
    /// codegen produced something it cannot parse back: a bug in codegen.
    Internal,
}

/// Where in a file an error is.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Location {
    /// An entry of `instructions`, with its op name when it has a readable one.
    Instruction {
        /// Position in `instructions`, from 0.
        index: usize,
        /// The `op` field, if it is a string.
        op: Option<String>,
    },
    /// A field, as a path from the top of the document (`inputs[0].row`).
    Field(String),
}

impl Display for Location {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::Instruction {
                index,
                op: Some(op),
            } => {
                write!(formatter, "instruction {index} ({op})")
            }
            Location::Instruction { index, op: None } => write!(formatter, "instruction {index}"),
            Location::Field(path) => formatter.write_str(path),
        }
    }
}

/// An error of parsing, validating, generating or writing kernels.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CodegenError {
    kind: ErrorKind,
    file: String,
    location: Option<Location>,
    message: String,
}

impl CodegenError {
    /// An error in the input (`file`, as the user should see it).
    pub(crate) fn invalid(
        file: &str,
        location: Option<Location>,
        message: impl Into<String>,
    ) -> Self {
        CodegenError {
            kind: ErrorKind::InvalidInput,
            file: file.to_owned(),
            location,
            message: message.into(),
        }
    }

    /// A failed file operation on `file`.
    pub(crate) fn io(file: &str, action: &str, error: &std::io::Error) -> Self {
        CodegenError {
            kind: ErrorKind::Io,
            file: file.to_owned(),
            location: None,
            message: format!("cannot {action}: {error}"),
        }
    }

    /// A bug in codegen, found while generating from `file`.
    pub(crate) fn internal(file: &str, message: impl Into<String>) -> Self {
        CodegenError {
            kind: ErrorKind::Internal,
            file: file.to_owned(),
            location: None,
            message: format!(
                "internal error (a bug in flightgen-codegen): {}",
                message.into()
            ),
        }
    }

    /// The coarse kind of error.
    pub fn kind(&self) -> ErrorKind {
        self.kind
    }

    /// The file the error is about, as displayed (`ir/foo.json`).
    pub fn file(&self) -> &str {
        &self.file
    }

    /// The instruction or field the error is about, if any.
    pub fn location(&self) -> Option<&Location> {
        self.location.as_ref()
    }

    /// The problem itself, without file and location.
    pub fn message(&self) -> &str {
        &self.message
    }
}

impl Display for CodegenError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        if !self.file.is_empty() {
            write!(formatter, "{}: ", self.file)?;
        }
        if let Some(location) = &self.location {
            write!(formatter, "{location}: ")?;
        }
        formatter.write_str(&self.message)
    }
}

impl std::error::Error for CodegenError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_names_file_instruction_and_op() {
        let error = CodegenError::invalid(
            "ir/foo.json",
            Some(Location::Instruction {
                index: 17,
                op: Some("mul".into()),
            }),
            "reads slot 5 before it is written",
        );
        assert_eq!(
            error.to_string(),
            "ir/foo.json: instruction 17 (mul): reads slot 5 before it is written"
        );
        assert_eq!(error.kind(), ErrorKind::InvalidInput);
    }

    #[test]
    fn display_names_field() {
        let error = CodegenError::invalid(
            "ir/foo.json",
            Some(Location::Field("inputs[0].row".into())),
            "bad",
        );
        assert_eq!(error.to_string(), "ir/foo.json: inputs[0].row: bad");
    }

    #[test]
    fn display_without_location() {
        let error = CodegenError::invalid("ir/foo.json", None, "bad");
        assert_eq!(error.to_string(), "ir/foo.json: bad");
    }
}
