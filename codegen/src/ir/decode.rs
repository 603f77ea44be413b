//! JSON text → [`Ir`], one field at a time.
//!
//! The document is first parsed into a [`serde_json::Value`] (which reports
//! syntax errors with line and column and bounds nesting depth), then each
//! field is deserialized on its own with serde. Doing it field by field is
//! what lets every error name its field path or instruction; a derived
//! `Deserialize` for the whole document would only say "at line 812 column 40".
//!
//! Nothing here allocates in proportion to a number read from the file (such
//! as `nrow` or `n_slots`): only in proportion to the file's own size.

use serde::de::DeserializeOwned;
use serde_json::{Map, Value};

use super::{Argument, Constant, Instruction, Ir, Sparsity, FORMAT, FORMAT_VERSION};
use crate::error::{CodegenError, Location};
use crate::ir::table::{Table, TablePart};
use crate::ir::{is_feature_name, is_rust_identifier};
use crate::op::{IrOp, OpNameError};

/// Parses and checks the IR text of `file` (the name used in errors).
pub(crate) fn decode(json: &str, file: &str) -> Result<Ir, CodegenError> {
    let document: Value = serde_json::from_str(json)
        .map_err(|error| CodegenError::invalid(file, None, format!("invalid JSON: {error}")))?;
    let Value::Object(top) = &document else {
        return Err(CodegenError::invalid(
            file,
            None,
            format!(
                "expected a JSON object at the top level, found {}",
                describe(&document)
            ),
        ));
    };
    let top = Fields::new(file, top, Place::Field(String::new()));

    let format: String = top.required("format")?;
    if format != FORMAT {
        return Err(top.error_at("format", format!("expected \"{FORMAT}\", found {format:?}")));
    }
    let version: u64 = top.required("format_version")?;
    if version != FORMAT_VERSION {
        return Err(top.error_at(
            "format_version",
            format!("unsupported version {version}: this flightgen-codegen reads version {FORMAT_VERSION}"),
        ));
    }

    let name: String = top.required("name")?;
    if !is_rust_identifier(&name) {
        return Err(top.error_at("name", format!("{name:?} is not a Rust identifier")));
    }
    let doc: String = top.required("doc")?;
    let casadi_version: Option<String> = top.optional("casadi_version")?;
    let source: Option<String> = top.optional("source")?;
    let cargo_feature: Option<String> = top.optional("cargo_feature")?;
    if let Some(feature) = cargo_feature.as_deref().filter(|f| !is_feature_name(f)) {
        return Err(top.error_at(
            "cargo_feature",
            format!("{feature:?} is not a cargo feature name (lowercase letters, digits and '-')"),
        ));
    }

    let inputs = decode_arguments(&top, "inputs")?;
    let outputs = decode_arguments(&top, "outputs")?;
    check_argument_names(file, &inputs, &outputs)?;

    let n_slots: u64 = top.required("n_slots")?;
    // Absent means no tables (derive always writes the field).
    let tables = match top.map.get("tables") {
        None => Vec::new(),
        Some(_) => crate::ir::table::decode_tables(file, top.array("tables")?)?,
    };
    let instructions = top
        .array("instructions")?
        .iter()
        .enumerate()
        .map(|(index, instruction)| decode_instruction(file, index, instruction, &tables))
        .collect::<Result<_, _>>()?;

    Ok(Ir {
        name,
        doc,
        casadi_version,
        source,
        cargo_feature,
        inputs,
        outputs,
        n_slots,
        tables,
        instructions,
    })
}

/// Decodes `inputs` or `outputs`.
fn decode_arguments(top: &Fields<'_>, key: &str) -> Result<Vec<Argument>, CodegenError> {
    top.array(key)?
        .iter()
        .enumerate()
        .map(|(index, argument)| {
            let path = format!("{key}[{index}]");
            let Value::Object(fields) = argument else {
                return Err(CodegenError::invalid(
                    top.file,
                    Some(Location::Field(path)),
                    format!("expected a JSON object, found {}", describe(argument)),
                ));
            };
            decode_argument(&Fields::new(top.file, fields, Place::Field(path)))
        })
        .collect()
}

fn decode_argument(fields: &Fields<'_>) -> Result<Argument, CodegenError> {
    let name: String = fields.required("name")?;
    if !is_rust_identifier(&name) {
        return Err(fields.error_at("name", format!("{name:?} is not a Rust identifier")));
    }
    let doc: String = fields.optional("doc")?.unwrap_or_default();
    let sparsity = Sparsity {
        nrow: fields.required("nrow")?,
        ncol: fields.required("ncol")?,
        colind: fields.required("colind")?,
        row: fields.required("row")?,
    };
    if let Err(error) = sparsity.validate() {
        return Err(match error.field {
            Some(field) => fields.error_at(field, error.message),
            None => fields.error(error.message),
        });
    }
    let labels = |key: &str, expected: u64, dimension: &str| -> Result<Vec<String>, CodegenError> {
        let labels: Vec<String> = fields.optional(key)?.unwrap_or_default();
        if !labels.is_empty() && labels.len() as u64 != expected {
            return Err(fields.error_at(
                key,
                format!(
                    "has {} entries, expected 0 or {dimension} = {expected}",
                    labels.len()
                ),
            ));
        }
        Ok(labels)
    };
    let row_labels = labels("row_labels", sparsity.nrow, "nrow")?;
    let row_units = labels("row_units", sparsity.nrow, "nrow")?;
    let col_labels = labels("col_labels", sparsity.ncol, "ncol")?;
    Ok(Argument {
        name,
        doc,
        sparsity,
        row_labels,
        row_units,
        col_labels,
    })
}

/// The suffixes of the constants the kernel module exports per argument.
pub(crate) const CONSTANT_SUFFIXES: &[&str] = &[
    "NROW",
    "NCOL",
    "NNZ",
    "COLIND",
    "ROW",
    "ROW_LABELS",
    "ROW_UNITS",
    "COL_LABELS",
];

/// Argument names become parameters and, upper-cased, constant prefixes, so
/// they must be distinct after upper-casing and must not spell a constant
/// (a parameter named like a constant in scope would be a constant pattern).
fn check_argument_names(
    file: &str,
    inputs: &[Argument],
    outputs: &[Argument],
) -> Result<(), CodegenError> {
    let arguments: Vec<(String, &Argument)> = (inputs
        .iter()
        .enumerate()
        .map(|(i, a)| (format!("inputs[{i}]"), a)))
    .chain(
        outputs
            .iter()
            .enumerate()
            .map(|(i, a)| (format!("outputs[{i}]"), a)),
    )
    .collect();
    for (position, (path, argument)) in arguments.iter().enumerate() {
        let location = || Some(Location::Field(format!("{path}.name")));
        for (earlier_path, earlier) in &arguments[..position] {
            if earlier.name.eq_ignore_ascii_case(&argument.name) {
                let problem = if earlier.name == argument.name {
                    format!("{:?} is already the name of {earlier_path}", argument.name)
                } else {
                    format!(
                        "{:?} and {:?} ({earlier_path}) give the same constant names ({}_NROW, ...)",
                        argument.name,
                        earlier.name,
                        argument.name.to_ascii_uppercase()
                    )
                };
                return Err(CodegenError::invalid(file, location(), problem));
            }
        }
        for (_, other) in &arguments {
            let prefix = other.name.to_ascii_uppercase();
            if CONSTANT_SUFFIXES
                .iter()
                .any(|suffix| argument.name == format!("{prefix}_{suffix}"))
            {
                return Err(CodegenError::invalid(
                    file,
                    location(),
                    format!("{:?} is the name of a generated constant", argument.name),
                ));
            }
        }
    }
    Ok(())
}

fn decode_instruction(
    file: &str,
    index: usize,
    instruction: &Value,
    tables: &[Table],
) -> Result<Instruction, CodegenError> {
    let Value::Object(fields) = instruction else {
        return Err(CodegenError::invalid(
            file,
            Some(Location::Instruction { index, op: None }),
            format!("expected a JSON object, found {}", describe(instruction)),
        ));
    };
    let unnamed = Fields::new(file, fields, Place::Instruction { index, op: None });
    let op_name: String = unnamed.required("op")?;
    let op = instruction_op(&unnamed, index, &op_name)?;
    let fields = Fields::new(
        file,
        fields,
        Place::Instruction {
            index,
            op: Some(op_name),
        },
    );
    match op {
        None => decode_table_instruction(&fields, tables),
        Some(op) => decode_op_instruction(&fields, op),
    }
}

/// The op called `op_name`; `None` for a table lookup (`table`,
/// `table_slope`), decoded on its own.
fn instruction_op(
    unnamed: &Fields<'_>,
    index: usize,
    op_name: &str,
) -> Result<Option<IrOp>, CodegenError> {
    if op_name == "table" || op_name == "table_slope" {
        return Ok(None);
    }
    IrOp::from_name(op_name)
        .map(Some)
        .map_err(|error| match error {
            OpNameError::Unknown => unnamed.error(format!("unknown op {op_name:?}")),
            OpNameError::Unsupported => CodegenError::invalid(
                unnamed.file,
                Some(Location::Instruction {
                    index,
                    op: Some(op_name.to_owned()),
                }),
                "op is known to CasADi but not supported by the flightgen IR",
            ),
        })
}

/// An instruction of any op but a table lookup: its `in` slots, as many
/// as the op takes, and its other fields.
fn decode_op_instruction(fields: &Fields<'_>, op: IrOp) -> Result<Instruction, CodegenError> {
    let operands: Vec<u64> = if op.arity() == 0 {
        fields.optional("in")?.unwrap_or_default()
    } else {
        fields.required("in")?
    };
    if operands.len() != op.arity() {
        return Err(fields.error(format!(
            "expects {} in \"in\", found {}",
            match op.arity() {
                0 => "no slots".to_owned(),
                1 => "1 slot".to_owned(),
                n => format!("{n} slots"),
            },
            operands.len()
        )));
    }
    Ok(match op {
        IrOp::Input => Instruction::Input {
            arg: fields.required("arg")?,
            nz: fields.required("nz")?,
            out: fields.required("out")?,
        },
        IrOp::Output => Instruction::Output {
            slot: operands[0],
            res: fields.required("res")?,
            nz: fields.required("nz")?,
        },
        IrOp::Const => decode_const(fields)?,
        IrOp::Assign => Instruction::Assign {
            slot: operands[0],
            out: fields.required("out")?,
        },
        IrOp::Unary(op) => Instruction::Unary {
            op,
            operand: operands[0],
            out: fields.required("out")?,
        },
        IrOp::Binary(op) => Instruction::Binary {
            op,
            lhs: operands[0],
            rhs: operands[1],
            out: fields.required("out")?,
        },
    })
}

/// A constant: its bit pattern, which the shown value must agree with.
fn decode_const(fields: &Fields<'_>) -> Result<Instruction, CodegenError> {
    let bits: String = fields.required("bits")?;
    let shown: String = fields.required("value")?;
    let Some(value) = Constant::parse_bits(&bits) else {
        return Err(fields.error(format!(
            "bits {bits:?} is not \"0x\" followed by 16 hex digits"
        )));
    };
    if !value.agrees_with(&shown) {
        return Err(fields.error(format!("value {shown:?} disagrees with bits {value}")));
    }
    Ok(Instruction::Const {
        value,
        out: fields.required("out")?,
    })
}

/// A `table` or `table_slope` instruction: the table must be declared in
/// `tables`, `in` must list one slot per axis, `axis` must be one of them.
fn decode_table_instruction(
    fields: &Fields<'_>,
    tables: &[Table],
) -> Result<Instruction, CodegenError> {
    let name: String = fields.required("table")?;
    let Some(table) = tables.iter().position(|table| table.name == name) else {
        return Err(fields.error(format!(
            "looks up table {name:?}, which \"tables\" does not declare"
        )));
    };
    let dims = tables[table].axes.len();
    let args: Vec<u64> = fields.required("in")?;
    if args.len() != dims {
        return Err(fields.error(format!(
            "table {name:?} has {dims} axes, but \"in\" lists {} slots",
            args.len()
        )));
    }
    let is_slope = matches!(fields.map.get("op"), Some(Value::String(op)) if op == "table_slope");
    let part = if is_slope {
        let axis: u64 = fields.required("axis")?;
        match u8::try_from(axis) {
            Ok(axis) if usize::from(axis) < dims => TablePart::Slope(axis),
            _ => {
                return Err(fields.error(format!(
                    "axis {axis} is out of range: table {name:?} has {dims} axes"
                )))
            }
        }
    } else {
        TablePart::Value
    };
    Ok(Instruction::Table {
        table,
        part,
        args,
        out: fields.required("out")?,
    })
}

/// Where a JSON object sits, for error messages.
enum Place {
    /// A field path (`""` for the top level, `inputs[0]`).
    Field(String),
    /// An instruction.
    Instruction { index: usize, op: Option<String> },
}

/// A JSON object being decoded, and where it is.
struct Fields<'a> {
    file: &'a str,
    map: &'a Map<String, Value>,
    place: Place,
}

impl<'a> Fields<'a> {
    fn new(file: &'a str, map: &'a Map<String, Value>, place: Place) -> Self {
        Fields { file, map, place }
    }

    /// A field that must be present.
    fn required<T: DeserializeOwned>(&self, key: &str) -> Result<T, CodegenError> {
        match self.optional(key)? {
            Some(value) => Ok(value),
            None => Err(match &self.place {
                Place::Field(_) => self.error_at(key, "missing field"),
                Place::Instruction { .. } => self.error(format!("missing field {key:?}")),
            }),
        }
    }

    /// A field that must be present and be an array, borrowed rather than
    /// deserialized (the instruction list is most of the file).
    fn array(&self, key: &str) -> Result<&'a [Value], CodegenError> {
        match self.map.get(key) {
            Some(Value::Array(items)) => Ok(items),
            Some(other) => {
                Err(self.error_at(key, format!("expected an array, found {}", describe(other))))
            }
            None => Err(self.error_at(key, "missing field")),
        }
    }

    /// A field that may be absent.
    fn optional<T: DeserializeOwned>(&self, key: &str) -> Result<Option<T>, CodegenError> {
        let Some(value) = self.map.get(key) else {
            return Ok(None);
        };
        T::deserialize(value)
            .map(Some)
            .map_err(|error| match &self.place {
                Place::Field(_) => self.error_at(key, error.to_string()),
                Place::Instruction { .. } => self.error(format!("field {key:?}: {error}")),
            })
    }

    /// An error about this object as a whole.
    fn error(&self, message: impl Into<String>) -> CodegenError {
        let location = match &self.place {
            Place::Field(path) if path.is_empty() => None,
            Place::Field(path) => Some(Location::Field(path.clone())),
            Place::Instruction { index, op } => Some(Location::Instruction {
                index: *index,
                op: op.clone(),
            }),
        };
        CodegenError::invalid(self.file, location, message)
    }

    /// An error about one field of this object.
    fn error_at(&self, key: &str, message: impl Into<String>) -> CodegenError {
        match &self.place {
            Place::Field(path) if path.is_empty() => {
                CodegenError::invalid(self.file, Some(Location::Field(key.to_owned())), message)
            }
            Place::Field(path) => CodegenError::invalid(
                self.file,
                Some(Location::Field(format!("{path}.{key}"))),
                message,
            ),
            Place::Instruction { .. } => self.error(format!("field {key:?}: {}", message.into())),
        }
    }
}

/// A short description of a JSON value's type, for "expected X, found Y".
fn describe(value: &Value) -> &'static str {
    match value {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINIMAL: &str = r#"{"format": "flightgen-ir", "format_version": 2, "name": "k", "doc": "d",
        "inputs": [{"name": "x", "nrow": 1, "ncol": 1, "colind": [0, 1], "row": [0]}],
        "outputs": [{"name": "y", "nrow": 1, "ncol": 1, "colind": [0, 1], "row": [0]}],
        "n_slots": 2, "tables": [], "future_field": {"ignored": true},
        "instructions": [
            {"op": "input", "arg": 0, "nz": 0, "out": 0},
            {"op": "const", "bits": "0x3ff0000000000000", "value": "1.0", "out": 1},
            {"op": "atan2", "in": [0, 1], "out": 1},
            {"op": "output", "in": [1], "res": 0, "nz": 0}
        ]}"#;

    #[test]
    fn decodes_a_minimal_file() {
        let ir = decode(MINIMAL, "k.json").unwrap();
        assert_eq!(ir.name, "k");
        assert_eq!((ir.casadi_version, ir.source), (None, None));
        assert_eq!(ir.inputs[0].row_labels, Vec::<String>::new());
        assert_eq!(ir.inputs[0].doc, "");
        assert_eq!(
            ir.instructions,
            [
                Instruction::Input {
                    arg: 0,
                    nz: 0,
                    out: 0
                },
                Instruction::Const {
                    value: Constant::from_f64(1.0),
                    out: 1
                },
                Instruction::Binary {
                    op: crate::op::BinaryOp::Atan2,
                    lhs: 0,
                    rhs: 1,
                    out: 1
                },
                Instruction::Output {
                    slot: 1,
                    res: 0,
                    nz: 0
                },
            ]
        );
    }

    #[test]
    fn errors_name_the_nested_field() {
        let broken = MINIMAL.replace(
            r#""colind": [0, 1], "row": [0]}],
        "n_slots""#,
            r#""colind": [0, 1], "row": [1]}],
        "n_slots""#,
        );
        assert_eq!(
            decode(&broken, "k.json").unwrap_err().to_string(),
            "k.json: outputs[0].row: entry 0 is 1, not below nrow = 1"
        );
    }

    #[test]
    fn first_error_in_document_order() {
        // Both the version and an instruction are wrong: the version is reported.
        let broken = MINIMAL
            .replace(r#""format_version": 2"#, r#""format_version": 7"#)
            .replace("atan2", "nope");
        let error = decode(&broken, "k.json").unwrap_err();
        assert_eq!(
            error.location(),
            Some(&Location::Field("format_version".to_owned()))
        );
    }
}
