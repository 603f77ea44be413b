//! Where things are in a TOML text: line numbers of fields, and the translation
//! of `toml`/serde errors (missing, unknown, mistyped fields) into
//! [`AircraftFileError`]s that name the field path.

use super::error::{AircraftFileError, AircraftFileErrorKind};
use toml::de::{DeTable, DeValue};

/// The TOML text of one file together with its label, for building errors that
/// point into it.
pub(crate) struct SourceFile<'a> {
    /// The whole TOML text.
    pub text: &'a str,
    /// The file's label (path or caller-given name).
    pub label: &'a str,
}

impl<'a> SourceFile<'a> {
    /// 1-based line of byte offset `offset`.
    fn line_of_offset(&self, offset: usize) -> usize {
        let offset = offset.min(self.text.len());
        self.text.as_bytes()[..offset]
            .iter()
            .filter(|b| **b == b'\n')
            .count()
            + 1
    }

    /// Line of the value at dotted `path` (e.g. `mass.ixz`). When the field
    /// itself is absent, the line of the deepest table on the path that exists,
    /// so a missing field points at its section header.
    pub fn line_of(&self, path: &str) -> Option<usize> {
        let document = DeTable::parse(self.text).ok()?;
        let mut table: &DeTable<'_> = document.get_ref();
        let mut best: Option<usize> = None;
        for key in path.split('.') {
            let Some(value) = table.get(key) else { break };
            best = Some(value.span().start);
            match value.get_ref() {
                DeValue::Table(inner) => table = inner,
                _ => break,
            }
        }
        best.map(|offset| self.line_of_offset(offset))
    }

    /// An error about the field at `path`, located by [`Self::line_of`].
    pub fn field_error(
        &self,
        path: &str,
        kind: AircraftFileErrorKind,
        problem: impl Into<String>,
        fix: impl Into<String>,
    ) -> AircraftFileError {
        AircraftFileError {
            file: self.label.to_owned(),
            field: Some(path.to_owned()),
            line: self.line_of(path),
            kind,
            problem: problem.into(),
            fix: fix.into(),
        }
    }

    /// Translates a `toml` parse or deserialization error.
    pub fn toml_error(&self, error: &toml::de::Error) -> AircraftFileError {
        let message = error.message();
        let line = error.span().map(|span| self.line_of_offset(span.start));
        let keys = error_keys(error);
        let within = |name: &str| {
            if keys.is_empty() {
                name.to_owned()
            } else {
                format!("{keys}.{name}")
            }
        };
        let section = if keys.is_empty() {
            "the top level".to_owned()
        } else {
            format!("[{keys}]")
        };
        let error =
            |field: Option<String>, line, kind, problem: String, fix: String| AircraftFileError {
                file: self.label.to_owned(),
                field,
                line,
                kind,
                problem,
                fix,
            };

        if let Some(name) = backticked_after(message, "missing field ") {
            // A missing top-level field has no span worth reporting (toml gives
            // offset 0); a missing table field points at the table header.
            let line = if keys.is_empty() { None } else { line };
            return error(
                Some(within(&name)),
                line,
                AircraftFileErrorKind::MissingField,
                format!("required field `{name}` is missing from {section}"),
                format!(
                    "add `{name}` to {section}; docs/aircraft-files.md lists every section and field, with units"
                ),
            );
        }
        if let Some(name) = backticked_after(message, "unknown field ") {
            let expected = message
                .split_once(", expected ")
                .map(|(_, rest)| rest)
                .unwrap_or("nothing");
            return error(
                Some(within(&name)),
                line,
                AircraftFileErrorKind::UnknownField,
                format!("unknown field `{name}` in {section}"),
                format!("check the spelling or remove it; {section} accepts {expected}"),
            );
        }
        if let Some(name) = backticked_after(message, "unknown variant ") {
            let expected = message
                .split_once(", expected ")
                .map(|(_, rest)| rest)
                .unwrap_or("nothing");
            return error(
                (!keys.is_empty()).then(|| keys.clone()),
                line,
                AircraftFileErrorKind::InvalidValue,
                format!("`{name}` is not an allowed value"),
                format!("use {expected}"),
            );
        }
        if message.starts_with("invalid type") || message.starts_with("invalid value") {
            return error(
                (!keys.is_empty()).then(|| keys.clone()),
                line,
                AircraftFileErrorKind::WrongType,
                message.to_owned(),
                wrong_type_fix(message, keys.rsplit('.').next().unwrap_or("")),
            );
        }
        error(
            (!keys.is_empty()).then(|| keys.clone()),
            line,
            AircraftFileErrorKind::Syntax,
            format!("not valid TOML: {message}"),
            "correct the TOML syntax at that line (key = value, [section] headers, quoted strings)"
                .to_owned(),
        )
    }
}

/// The dotted key path `toml` records for a deserialization error.
///
/// `toml` keeps the path private and prints it (as "in `a.b`") only when it
/// does not show the source excerpt instead, so render it without the source.
fn error_keys(error: &toml::de::Error) -> String {
    let mut without_source = error.clone();
    without_source.set_input(None);
    without_source
        .to_string()
        .lines()
        .find_map(|line| {
            line.strip_prefix("in `")
                .and_then(|rest| rest.strip_suffix('`'))
        })
        .unwrap_or("")
        .to_owned()
}

/// The first backticked word after `prefix` in `message`, e.g. `ixz` from
/// "missing field `ixz`".
fn backticked_after(message: &str, prefix: &str) -> Option<String> {
    let rest = message.strip_prefix(prefix)?.strip_prefix('`')?;
    rest.split_once('`').map(|(name, _)| name.to_owned())
}

/// The fix for serde's "invalid type: X, expected Y", by what was expected.
fn wrong_type_fix(message: &str, key: &str) -> String {
    let expected = message.rsplit("expected ").next().unwrap_or("");
    if expected.starts_with("struct ") {
        format!("`{key}` is a section: write it as a `[{key}]` header followed by its fields, one `name = value` per line")
    } else if expected.contains("string") {
        format!("write text in quotes (e.g. `{key} = \"text\"`)")
    } else if expected.starts_with('f') || expected.starts_with('u') || expected.starts_with('i') {
        "write a single number without quotes (e.g. `ix = 2.4676e7`)".to_owned()
    } else {
        "write numbers without quotes (e.g. `ix = 2.4676e7`) and text in quotes".to_owned()
    }
}
