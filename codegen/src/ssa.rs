//! Slot program → SSA graph, checking what needs the whole program.
//!
//! CasADi's work vector reuses slots (live-variable allocation), so the same
//! slot may hold many values over the program. Walking the instructions in
//! order while remembering which value each slot holds *now* turns slot
//! reads into value references: that is all SSA construction takes for
//! straight-line code. `assign` becomes no node at all, only a second slot
//! holding the same value.
//!
//! The slot table is a `BTreeMap` keyed by slot index, not a vector of
//! `n_slots` entries, so a file claiming `n_slots = 10^18` costs nothing.

use std::collections::BTreeMap;

use crate::error::{CodegenError, Location};
use crate::graph::{Args, Graph, Node, ValueId};
use crate::ir::{Instruction, Ir, Slot};

/// Builds the graph of `ir`; `file` is the name used in errors.
pub(crate) fn build(ir: &Ir, file: &str) -> Result<Graph, CodegenError> {
    let mut builder = Builder {
        ir,
        file,
        graph: Graph::with_tables(ir.tables.clone()),
        slots: BTreeMap::new(),
        stored: ir
            .outputs
            .iter()
            .map(|output| vec![None; output.sparsity.nnz()])
            .collect(),
    };
    for (index, instruction) in ir.instructions.iter().enumerate() {
        builder.instruction(index, instruction)?;
    }
    builder.finish()
}

/// The graph as the instructions are read into it.
struct Builder<'a> {
    ir: &'a Ir,
    file: &'a str,
    graph: Graph,
    /// The value each slot holds now.
    slots: BTreeMap<Slot, ValueId>,
    /// For each output nonzero: its value and the instruction that stored it.
    stored: Vec<Vec<Option<(ValueId, usize)>>>,
}

/// The instruction being read, for its errors.
struct At<'a> {
    file: &'a str,
    index: usize,
    instruction: &'a Instruction,
}

impl At<'_> {
    fn error(&self, message: String) -> CodegenError {
        CodegenError::invalid(
            self.file,
            Some(Location::Instruction {
                index: self.index,
                op: Some(self.instruction.op_name().to_owned()),
            }),
            message,
        )
    }
}

impl Builder<'_> {
    /// The value in `slot`, which must have been written.
    fn read(&self, at: &At, slot: Slot) -> Result<ValueId, CodegenError> {
        if slot >= self.ir.n_slots {
            return Err(at.error(format!(
                "reads slot {slot}, but n_slots is {}",
                self.ir.n_slots
            )));
        }
        self.slots
            .get(&slot)
            .copied()
            .ok_or_else(|| at.error(format!("reads slot {slot} before it is written")))
    }

    /// `slot`, if the kernel has it.
    fn check_write(&self, at: &At, slot: Slot) -> Result<Slot, CodegenError> {
        if slot >= self.ir.n_slots {
            return Err(at.error(format!(
                "writes slot {slot}, but n_slots is {}",
                self.ir.n_slots
            )));
        }
        Ok(slot)
    }

    /// Reads instruction `index` into the graph.
    fn instruction(&mut self, index: usize, instruction: &Instruction) -> Result<(), CodegenError> {
        let at = At {
            file: self.file,
            index,
            instruction,
        };
        let (out, value) = match *instruction {
            Instruction::Input { arg, nz, out } => {
                let node = self.input(&at, arg, nz)?;
                (self.check_write(&at, out)?, self.graph.push(node))
            }
            Instruction::Output { slot, res, nz } => {
                let value = self.read(&at, slot)?;
                return self.output(&at, value, res, nz);
            }
            Instruction::Const { value, out } => (
                self.check_write(&at, out)?,
                self.graph.push(Node::Const(value)),
            ),
            Instruction::Assign { slot, out } => {
                let value = self.read(&at, slot)?;
                (self.check_write(&at, out)?, value)
            }
            Instruction::Unary { op, operand, out } => {
                let operand = self.read(&at, operand)?;
                let out = self.check_write(&at, out)?;
                (out, self.graph.push(Node::Unary(op, operand)))
            }
            Instruction::Binary { op, lhs, rhs, out } => {
                let (lhs, rhs) = (self.read(&at, lhs)?, self.read(&at, rhs)?);
                let out = self.check_write(&at, out)?;
                (out, self.graph.push(Node::Binary(op, lhs, rhs)))
            }
            Instruction::Table {
                table,
                part,
                ref args,
                out,
            } => {
                let args = args
                    .iter()
                    .map(|&slot| self.read(&at, slot))
                    .collect::<Result<Vec<_>, _>>()?;
                let out = self.check_write(&at, out)?;
                // One lookup per instruction here; value numbering merges
                // the lookups of one table at the same arguments.
                let lookup = self.graph.push(Node::Lookup(table, Args::new(&args)));
                (out, self.graph.push(Node::TablePart(lookup, part)))
            }
        };
        self.slots.insert(out, value);
        Ok(())
    }

    /// The node of nonzero `nz` of input `arg`, if the kernel has it.
    fn input(&self, at: &At, arg: u64, nz: u64) -> Result<Node, CodegenError> {
        let Some(input) = self.ir.inputs.get(to_index(arg)) else {
            return Err(at.error(format!(
                "arg {arg} is out of range: the kernel has {} inputs",
                self.ir.inputs.len()
            )));
        };
        let nnz = input.sparsity.nnz();
        if to_index(nz) >= nnz {
            return Err(at.error(format!(
                "nz {nz} is out of range: input {arg} ({}) has {nnz} nonzeros",
                input.name
            )));
        }
        Ok(Node::Input {
            arg: to_index(arg),
            nz: to_index(nz),
        })
    }

    /// Stores `value` as nonzero `nz` of output `res`, once.
    fn output(&mut self, at: &At, value: ValueId, res: u64, nz: u64) -> Result<(), CodegenError> {
        let Some(output) = self.ir.outputs.get(to_index(res)) else {
            return Err(at.error(format!(
                "res {res} is out of range: the kernel has {} outputs",
                self.ir.outputs.len()
            )));
        };
        let Some(cell) = self.stored[to_index(res)].get_mut(to_index(nz)) else {
            return Err(at.error(format!(
                "nz {nz} is out of range: output {res} ({}) has {} nonzeros",
                output.name,
                output.sparsity.nnz()
            )));
        };
        if let Some((_, first)) = cell {
            return Err(at.error(format!(
                "writes nonzero {nz} of output {res} ({}) a second time (first by instruction {first})",
                output.name
            )));
        }
        *cell = Some((value, at.index));
        Ok(())
    }

    /// The graph, once every output nonzero is written.
    fn finish(mut self) -> Result<Graph, CodegenError> {
        for (res, (output, cells)) in self.ir.outputs.iter().zip(&self.stored).enumerate() {
            let entries = output.sparsity.entries();
            for (nz, (cell, (row, column))) in cells.iter().zip(entries).enumerate() {
                if cell.is_none() {
                    return Err(CodegenError::invalid(
                        self.file,
                        Some(Location::Field(format!("outputs[{res}]"))),
                        format!(
                            "nonzero {nz} (row {row}, column {column}) of {} is never written",
                            output.name
                        ),
                    ));
                }
            }
        }
        self.graph.outputs = self
            .stored
            .iter()
            .map(|cells| cells.iter().flatten().map(|(value, _)| *value).collect())
            .collect();
        Ok(self.graph)
    }
}

/// An index from the file as `usize`; one that does not fit is out of range
/// of anything, and saturating keeps it so.
fn to_index(index: u64) -> usize {
    usize::try_from(index).unwrap_or(usize::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::evaluate::evaluate;
    use crate::ir::decode;

    fn ir(instructions: &str, n_slots: u64) -> Ir {
        let json = format!(
            r#"{{"format": "flightgen-ir", "format_version": 2, "name": "k", "doc": "", "tables": [],
            "inputs": [{{"name": "x", "nrow": 2, "ncol": 1, "colind": [0, 2], "row": [0, 1]}}],
            "outputs": [{{"name": "y", "nrow": 2, "ncol": 1, "colind": [0, 2], "row": [0, 1]}}],
            "n_slots": {n_slots}, "instructions": [{instructions}]}}"#
        );
        decode(&json, "k.json").unwrap()
    }

    fn error(instructions: &str, n_slots: u64) -> String {
        build(&ir(instructions, n_slots), "k.json")
            .unwrap_err()
            .to_string()
    }

    #[test]
    fn reused_slots_become_distinct_values() {
        // Live-variable style: slot 0 holds x0, then x0 * x1, then its negation.
        let ir = ir(
            r#"{"op": "input", "arg": 0, "nz": 0, "out": 0},
               {"op": "input", "arg": 0, "nz": 1, "out": 1},
               {"op": "output", "in": [0], "res": 0, "nz": 1},
               {"op": "mul", "in": [0, 1], "out": 0},
               {"op": "neg", "in": [0], "out": 0},
               {"op": "assign", "in": [0], "out": 1},
               {"op": "output", "in": [1], "res": 0, "nz": 0}"#,
            2,
        );
        let graph = build(&ir, "k.json").unwrap();
        assert_eq!(graph.len(), 4, "assign adds no node");
        assert_eq!(evaluate(&graph, &[vec![3.0, 5.0]]), [vec![-15.0, 3.0]]);
    }

    #[test]
    fn huge_n_slots_costs_nothing() {
        let ir = ir(
            r#"{"op": "input", "arg": 0, "nz": 0, "out": 999999999999999},
               {"op": "output", "in": [999999999999999], "res": 0, "nz": 0},
               {"op": "output", "in": [999999999999999], "res": 0, "nz": 1}"#,
            u64::MAX,
        );
        build(&ir, "k.json").unwrap();
    }

    #[test]
    fn slot_errors() {
        assert_eq!(
            error(r#"{"op": "neg", "in": [0], "out": 1}"#, 2),
            "k.json: instruction 0 (neg): reads slot 0 before it is written"
        );
        assert_eq!(
            error(r#"{"op": "input", "arg": 0, "nz": 0, "out": 2}"#, 2),
            "k.json: instruction 0 (input): writes slot 2, but n_slots is 2"
        );
        assert_eq!(
            error(r#"{"op": "output", "in": [7], "res": 0, "nz": 0}"#, 2),
            "k.json: instruction 0 (output): reads slot 7, but n_slots is 2"
        );
    }

    #[test]
    fn index_errors() {
        assert_eq!(
            error(r#"{"op": "input", "arg": 1, "nz": 0, "out": 0}"#, 2),
            "k.json: instruction 0 (input): arg 1 is out of range: the kernel has 1 inputs"
        );
        assert_eq!(
            error(r#"{"op": "input", "arg": 0, "nz": 18446744073709551615, "out": 0}"#, 2),
            "k.json: instruction 0 (input): nz 18446744073709551615 is out of range: input 0 (x) has 2 nonzeros"
        );
        let load = r#"{"op": "input", "arg": 0, "nz": 0, "out": 0},"#;
        assert_eq!(
            error(
                &format!(r#"{load} {{"op": "output", "in": [0], "res": 1, "nz": 0}}"#),
                2
            ),
            "k.json: instruction 1 (output): res 1 is out of range: the kernel has 1 outputs"
        );
        assert_eq!(
            error(
                &format!(r#"{load} {{"op": "output", "in": [0], "res": 0, "nz": 2}}"#),
                2
            ),
            "k.json: instruction 1 (output): nz 2 is out of range: output 0 (y) has 2 nonzeros"
        );
    }

    #[test]
    fn output_coverage_errors() {
        let load = r#"{"op": "input", "arg": 0, "nz": 0, "out": 0},"#;
        let store = |nz| format!(r#"{{"op": "output", "in": [0], "res": 0, "nz": {nz}}}"#);
        assert_eq!(
            error(&format!("{load} {}, {}", store(0), store(0)), 2),
            "k.json: instruction 2 (output): writes nonzero 0 of output 0 (y) a second time (first by instruction 1)"
        );
        assert_eq!(
            error(&format!("{load} {}", store(0)), 2),
            "k.json: outputs[0]: nonzero 1 (row 1, column 0) of y is never written"
        );
    }
}
