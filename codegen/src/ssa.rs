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
    let mut graph = Graph::with_tables(ir.tables.clone());
    let mut slots: BTreeMap<Slot, ValueId> = BTreeMap::new();
    // For each output nonzero: its value and the instruction that stored it.
    let mut stored: Vec<Vec<Option<(ValueId, usize)>>> = ir
        .outputs
        .iter()
        .map(|output| vec![None; output.sparsity.nnz()])
        .collect();

    for (index, instruction) in ir.instructions.iter().enumerate() {
        let error = |message: String| {
            CodegenError::invalid(
                file,
                Some(Location::Instruction {
                    index,
                    op: Some(instruction.op_name().to_owned()),
                }),
                message,
            )
        };
        let read = |slot: Slot| -> Result<ValueId, CodegenError> {
            if slot >= ir.n_slots {
                return Err(error(format!(
                    "reads slot {slot}, but n_slots is {}",
                    ir.n_slots
                )));
            }
            slots
                .get(&slot)
                .copied()
                .ok_or_else(|| error(format!("reads slot {slot} before it is written")))
        };
        let check_write = |slot: Slot| -> Result<Slot, CodegenError> {
            if slot >= ir.n_slots {
                return Err(error(format!(
                    "writes slot {slot}, but n_slots is {}",
                    ir.n_slots
                )));
            }
            Ok(slot)
        };

        let (out, value) = match *instruction {
            Instruction::Input { arg, nz, out } => {
                let Some(input) = ir.inputs.get(to_index(arg)) else {
                    return Err(error(format!(
                        "arg {arg} is out of range: the kernel has {} inputs",
                        ir.inputs.len()
                    )));
                };
                let nnz = input.sparsity.nnz();
                if to_index(nz) >= nnz {
                    return Err(error(format!(
                        "nz {nz} is out of range: input {arg} ({}) has {nnz} nonzeros",
                        input.name
                    )));
                }
                let out = check_write(out)?;
                (
                    out,
                    graph.push(Node::Input {
                        arg: to_index(arg),
                        nz: to_index(nz),
                    }),
                )
            }
            Instruction::Output { slot, res, nz } => {
                let value = read(slot)?;
                let Some(output) = ir.outputs.get(to_index(res)) else {
                    return Err(error(format!(
                        "res {res} is out of range: the kernel has {} outputs",
                        ir.outputs.len()
                    )));
                };
                let Some(cell) = stored[to_index(res)].get_mut(to_index(nz)) else {
                    return Err(error(format!(
                        "nz {nz} is out of range: output {res} ({}) has {} nonzeros",
                        output.name,
                        output.sparsity.nnz()
                    )));
                };
                if let Some((_, first)) = cell {
                    return Err(error(format!(
                        "writes nonzero {nz} of output {res} ({}) a second time (first by instruction {first})",
                        output.name
                    )));
                }
                *cell = Some((value, index));
                continue;
            }
            Instruction::Const { value, out } => {
                (check_write(out)?, graph.push(Node::Const(value)))
            }
            Instruction::Assign { slot, out } => {
                let value = read(slot)?;
                (check_write(out)?, value)
            }
            Instruction::Unary { op, operand, out } => {
                let operand = read(operand)?;
                (check_write(out)?, graph.push(Node::Unary(op, operand)))
            }
            Instruction::Binary { op, lhs, rhs, out } => {
                let (lhs, rhs) = (read(lhs)?, read(rhs)?);
                (check_write(out)?, graph.push(Node::Binary(op, lhs, rhs)))
            }
            Instruction::Table {
                table,
                part,
                ref args,
                out,
            } => {
                let args = args
                    .iter()
                    .map(|&slot| read(slot))
                    .collect::<Result<Vec<_>, _>>()?;
                let out = check_write(out)?;
                // One lookup per instruction here; value numbering merges
                // the lookups of one table at the same arguments.
                let lookup = graph.push(Node::Lookup(table, Args::new(&args)));
                (out, graph.push(Node::TablePart(lookup, part)))
            }
        };
        slots.insert(out, value);
    }

    for (res, (output, cells)) in ir.outputs.iter().zip(&stored).enumerate() {
        let entries = output.sparsity.entries();
        for (nz, (cell, (row, column))) in cells.iter().zip(entries).enumerate() {
            if cell.is_none() {
                return Err(CodegenError::invalid(
                    file,
                    Some(Location::Field(format!("outputs[{res}]"))),
                    format!(
                        "nonzero {nz} (row {row}, column {column}) of {} is never written",
                        output.name
                    ),
                ));
            }
        }
    }
    graph.outputs = stored
        .iter()
        .map(|cells| cells.iter().flatten().map(|(value, _)| *value).collect())
        .collect();
    Ok(graph)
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
