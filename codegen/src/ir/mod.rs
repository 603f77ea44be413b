//! The IR (format version 2, ARCHITECTURE.md) as typed Rust values.
//!
//! [`decode`] turns JSON text into an [`Ir`], checking everything that can be
//! checked one field at a time: JSON syntax and types, the format and
//! version, identifiers, sparsity patterns, label lengths, op names, arity
//! and constants. What needs the whole program (slot liveness, input and
//! output indices, output coverage) is checked while building the SSA graph,
//! in [`crate::ssa`].

mod constant;
mod decode;
mod identifier;
mod sparsity;
pub(crate) mod table;

pub(crate) use constant::Constant;
pub(crate) use decode::decode;
pub(crate) use identifier::{is_feature_name, is_rust_identifier};
pub(crate) use sparsity::Sparsity;

use crate::op::{BinaryOp, UnaryOp};
use table::{Table, TablePart};

/// The `format` field every IR file carries.
pub(crate) const FORMAT: &str = "flightgen-ir";

/// The only `format_version` this codegen reads.
pub(crate) const FORMAT_VERSION: u64 = 2;

/// One IR file.
#[derive(Clone, Debug)]
pub(crate) struct Ir {
    /// Kernel (function and module) name, a Rust identifier.
    pub name: String,
    /// What the kernel computes, for people.
    pub doc: String,
    /// The CasADi version that exported it, if recorded.
    pub casadi_version: Option<String>,
    /// The derivation source file, if recorded.
    pub source: Option<String>,
    /// The cargo feature of the crate it is generated into that the kernel
    /// sits behind (its batched twins also behind `batched`), if any.
    pub cargo_feature: Option<String>,
    /// Inputs, in CasADi argument order.
    pub inputs: Vec<Argument>,
    /// Outputs, in CasADi result order.
    pub outputs: Vec<Argument>,
    /// Number of work slots; every slot index is below it.
    pub n_slots: u64,
    /// The tables the program looks up, each once.
    pub tables: Vec<Table>,
    /// The straight-line program.
    pub instructions: Vec<Instruction>,
}

/// An input or output of the kernel.
#[derive(Clone, Debug)]
pub(crate) struct Argument {
    /// Argument name, a Rust identifier.
    pub name: String,
    /// What it holds, for people.
    pub doc: String,
    /// Its compressed-column pattern.
    pub sparsity: Sparsity,
    /// One label per row, or none.
    pub row_labels: Vec<String>,
    /// One unit per row, or none.
    pub row_units: Vec<String>,
    /// One label per column, or none.
    pub col_labels: Vec<String>,
}

/// A slot index, as written in the IR (checked against `n_slots` in `ssa`).
pub(crate) type Slot = u64;

/// One decoded instruction: shape checked, indices not yet.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Instruction {
    /// `out = inputs[arg][nz]`
    Input { arg: u64, nz: u64, out: Slot },
    /// `outputs[res][nz] = slot`
    Output { slot: Slot, res: u64, nz: u64 },
    /// `out = value`
    Const { value: Constant, out: Slot },
    /// `out = slot`
    Assign { slot: Slot, out: Slot },
    /// `out = op(operand)`
    Unary {
        op: UnaryOp,
        operand: Slot,
        out: Slot,
    },
    /// `out = op(lhs, rhs)`
    Binary {
        op: BinaryOp,
        lhs: Slot,
        rhs: Slot,
        out: Slot,
    },
    /// `out = part of tables[table] at args` (`table` or `table_slope`);
    /// `args` has one slot per axis of the table.
    Table {
        table: usize,
        part: TablePart,
        args: Vec<Slot>,
        out: Slot,
    },
}

impl Instruction {
    /// The IR name of the instruction's op.
    pub(crate) fn op_name(&self) -> &'static str {
        match self {
            Instruction::Input { .. } => "input",
            Instruction::Output { .. } => "output",
            Instruction::Const { .. } => "const",
            Instruction::Assign { .. } => "assign",
            Instruction::Unary { op, .. } => op.name(),
            Instruction::Binary { op, .. } => op.name(),
            Instruction::Table {
                part: TablePart::Value,
                ..
            } => "table",
            Instruction::Table { .. } => "table_slope",
        }
    }
}
