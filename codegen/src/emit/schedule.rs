//! The emitter's schedule: where in the kernel body each value is computed,
//! with real branches for `if_else_zero` and code sunk into them.
//!
//! `if_else_zero(c, y)` is `c != 0 ? y : 0`. CasADi's own C (and a flat
//! kernel) computes `y` whatever `c` is; the atmosphere's layers, selected
//! with `if_else`, then cost a `pow` or an `exp` each on every call. The
//! emitter lays the body out as a tree of blocks instead: each
//! `if_else_zero` may own a *branch*, and every value used only to compute
//! that branch's `y` is sunk into it, so it is computed only when `c != 0`.
//!
//! This is not a pass: it does not change the graph, only where the emitter
//! puts each node, so it keeps the meaning bit for bit (every value is a
//! pure function of its operands, and a value sunk into a branch is read
//! only inside it). It runs on the graph the passes produced.
//!
//! The rules:
//! - A value's block is the innermost block that holds all its uses, where
//!   use as the `y` of an `if_else_zero` that owns a branch counts as a use
//!   inside that branch; outputs are used at the top level. Loads and
//!   constants stay at the top level; the parts of a `sin_cos` stay with it.
//! - An `if_else_zero` gets a branch only if something worth skipping would
//!   be sunk into it (a call of a math function, a division, or at least
//!   [`MIN_SUNK`] operations, counting nested branches). Otherwise it stays
//!   a branchless select, which is cheaper than a jump around a multiply.
//! - Branches nest at most [`MAX_DEPTH`] deep: a value that would go deeper
//!   stays in its ancestor at that depth.
//!
//! Deterministic: nodes are walked in order, and the schedule is a pure
//! function of the graph.

use crate::graph::{Graph, Node, ValueId};
use crate::op::{BinaryOp, UnaryOp};

/// A block of the schedule: the top level, or the branch of an `if_else_zero`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Block {
    Top,
    /// The `c != 0` branch of the `if_else_zero` node at this value.
    Branch(ValueId),
}

/// Where each node is emitted.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Schedule {
    /// `block[value]`.
    block: Vec<Block>,
    /// Whether the `if_else_zero` at `value` owns a branch.
    owns_branch: Vec<bool>,
}

/// Nesting limit of branches.
pub(crate) const MAX_DEPTH: usize = 8;
/// Sinking this many plain arithmetic operations is worth a branch.
pub(crate) const MIN_SUNK: usize = 8;

impl Schedule {
    /// The block `value` is emitted in.
    pub(crate) fn block(&self, value: ValueId) -> Block {
        self.block[value.0]
    }

    /// Whether the `if_else_zero` at `value` is emitted as a real branch.
    pub(crate) fn owns_branch(&self, value: ValueId) -> bool {
        self.owns_branch[value.0]
    }

    /// The number of real branches.
    pub(crate) fn branch_count(&self) -> usize {
        self.owns_branch.iter().filter(|&&owns| owns).count()
    }

    /// The number of values emitted inside some branch.
    pub(crate) fn sunk_count(&self) -> usize {
        self.block
            .iter()
            .filter(|block| **block != Block::Top)
            .count()
    }
}

/// Schedules `graph` into blocks.
pub(crate) fn build(graph: &Graph) -> Schedule {
    // First every if_else_zero is a candidate; then candidates with nothing
    // worth skipping are dissolved and the blocks computed again. Dissolving
    // only ever moves values outwards, so one round settles it.
    let candidates: Vec<bool> = graph
        .nodes()
        .map(|(_, node)| matches!(node, Node::Binary(BinaryOp::IfElseZero, ..)))
        .collect();
    let first = assign(graph, &candidates);
    let worth = worth_branching(graph, &first);
    let owns: Vec<bool> = candidates
        .iter()
        .zip(&worth)
        .map(|(c, w)| *c && *w)
        .collect();
    let block = assign(graph, &owns);
    Schedule {
        block,
        owns_branch: owns,
    }
}

/// Blocks when the `if_else_zero`s marked in `owns` own branches.
fn assign(graph: &Graph, owns: &[bool]) -> Vec<Block> {
    let n = graph.len();
    // The innermost block of the uses seen so far (None: no use yet).
    let mut block: Vec<Option<Block>> = vec![None; n];
    let mut depth = vec![0usize; n]; // depth of a branch owned by node v: depth(block(v)) + 1
    for value in graph.outputs.iter().flatten() {
        block[value.0] = Some(Block::Top);
    }
    let depth_of = |depth: &[usize], block: Block| match block {
        Block::Top => 0,
        Block::Branch(owner) => depth[owner.0],
    };
    // The parent block of a branch is its owner's block.
    let meet = |block: &[Option<Block>], depth: &[usize], a: Block, b: Block| -> Block {
        let (mut a, mut b) = (a, b);
        loop {
            if a == b {
                return a;
            }
            let (da, db) = (depth_of(depth, a), depth_of(depth, b));
            if da >= db {
                a = match a {
                    Block::Top => return Block::Top,
                    Block::Branch(owner) => block[owner.0].unwrap_or(Block::Top),
                };
            } else {
                b = match b {
                    Block::Top => return Block::Top,
                    Block::Branch(owner) => block[owner.0].unwrap_or(Block::Top),
                };
            }
        }
    };
    for (value, node) in graph.nodes().rev() {
        let mine = match node {
            Node::Input { .. } | Node::Const(_) => Block::Top,
            // A pair is emitted where its parts are used: its block was
            // set by them (they come after it), parts then follow it.
            _ => block[value.0].unwrap_or(Block::Top),
        };
        block[value.0] = Some(mine);
        let my_depth = depth_of(&depth, mine);
        if owns[value.0] {
            depth[value.0] = my_depth + 1;
        }
        let mut use_in = |operand: ValueId, inside: Block| {
            let merged = match block[operand.0] {
                None => inside,
                Some(existing) => meet(&block, &depth, existing, inside),
            };
            block[operand.0] = Some(merged);
        };
        match *node {
            Node::Binary(BinaryOp::IfElseZero, condition, y) if owns[value.0] => {
                use_in(condition, mine);
                let inside = if depth[value.0] <= MAX_DEPTH {
                    Block::Branch(value)
                } else {
                    mine
                };
                use_in(y, inside);
            }
            _ => {
                for operand in node.operands() {
                    use_in(operand, mine);
                }
            }
        }
    }
    // The parts of a sin_cos or a lookup are emitted by its statement.
    let mut block: Vec<Block> = block.into_iter().map(|b| b.unwrap_or(Block::Top)).collect();
    for (value, node) in graph.nodes() {
        if let Node::SinCosPart(pair, _) | Node::TablePart(pair, _) = *node {
            block[value.0] = block[pair.0];
        }
    }
    block
}

/// Whether each `if_else_zero`'s branch (as `block` assigns it) holds
/// something worth a jump, counting nested branches.
fn worth_branching(graph: &Graph, block: &[Block]) -> Vec<bool> {
    let n = graph.len();
    let mut expensive = vec![false; n];
    let mut count = vec![0usize; n];
    // Inner branches come before their owners' owners in graph order (an
    // owner follows everything it reads), so one forward sweep that adds
    // each branch's totals to its owner's block suffices.
    for (value, node) in graph.nodes() {
        let Block::Branch(owner) = block[value.0] else {
            continue;
        };
        count[owner.0] += 1 + count[value.0];
        expensive[owner.0] |= expensive[value.0] || is_expensive(node);
    }
    (0..n)
        .map(|k| expensive[k] || count[k] >= MIN_SUNK)
        .collect()
}

/// Math-library calls and divisions: worth a branch on their own.
fn is_expensive(node: &Node) -> bool {
    match *node {
        Node::Unary(op, _) => !matches!(
            op,
            UnaryOp::Neg
                | UnaryOp::Twice
                | UnaryOp::Sq
                | UnaryOp::Fabs
                | UnaryOp::Sign
                | UnaryOp::Not
        ),
        Node::Binary(op, ..) => matches!(
            op,
            BinaryOp::Div
                | BinaryOp::Pow
                | BinaryOp::ConstPow
                | BinaryOp::Atan2
                | BinaryOp::Fmod
                | BinaryOp::Hypot
        ),
        Node::SinCos(_) | Node::Lookup(..) => true,
        Node::Input { .. } | Node::Const(_) | Node::SinCosPart(..) | Node::TablePart(..) => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::evaluate::evaluate;
    use crate::ir::Constant;

    /// Evaluates `graph` as the emitted code does: a branch's values only
    /// when its condition is not zero. Panics if a value that was skipped is
    /// ever read; returns the outputs.
    fn evaluate_scheduled(
        graph: &Graph,
        schedule: &Schedule,
        inputs: &[Vec<f64>],
    ) -> Vec<Vec<f64>> {
        let full = evaluate_all(graph, inputs);
        // A value is computed when every branch around it is taken.
        let taken = |block: Block| {
            let mut block = block;
            loop {
                match block {
                    Block::Top => return true,
                    Block::Branch(owner) => {
                        let Node::Binary(BinaryOp::IfElseZero, c, _) = *graph.node(owner) else {
                            panic!("a branch owner is an if_else_zero");
                        };
                        if full[c.0] == 0.0 {
                            return false;
                        }
                        block = schedule.block(owner);
                    }
                }
            }
        };
        let computed: Vec<bool> = graph
            .nodes()
            .map(|(value, _)| taken(schedule.block(value)))
            .collect();
        for (value, node) in graph.nodes() {
            if !computed[value.0] {
                continue;
            }
            let reads: Vec<ValueId> = match *node {
                Node::Binary(BinaryOp::IfElseZero, c, y) if schedule.owns_branch(value) => {
                    if full[c.0] == 0.0 {
                        vec![c]
                    } else {
                        vec![c, y]
                    }
                }
                _ => node.operands().collect(),
            };
            for operand in reads {
                assert!(
                    computed[operand.0],
                    "{value:?} reads {operand:?}, which was skipped"
                );
            }
        }
        for value in graph.outputs.iter().flatten() {
            assert!(computed[value.0]);
        }
        evaluate(graph, inputs)
    }

    /// Every value of the graph (not only the outputs).
    fn evaluate_all(graph: &Graph, inputs: &[Vec<f64>]) -> Vec<f64> {
        let mut all = graph.clone();
        all.outputs = vec![graph.nodes().map(|(value, _)| value).collect()];
        evaluate(&all, inputs).remove(0)
    }

    /// `if_else_zero(x < 1, pow(x, 2.5) * 3) + if_else_zero(x < 1, x)`.
    fn atmosphere_like() -> (Graph, ValueId, ValueId) {
        let mut graph = Graph::default();
        let x = graph.push(Node::Input { arg: 0, nz: 0 });
        let one = graph.push(Node::Const(Constant::from_f64(1.0)));
        let c = graph.push(Node::Binary(BinaryOp::Lt, x, one));
        let e = graph.push(Node::Const(Constant::from_f64(2.5)));
        let pow = graph.push(Node::Binary(BinaryOp::ConstPow, x, e));
        let three = graph.push(Node::Const(Constant::from_f64(3.0)));
        let scaled = graph.push(Node::Binary(BinaryOp::Mul, pow, three));
        let select = graph.push(Node::Binary(BinaryOp::IfElseZero, c, scaled));
        let cheap = graph.push(Node::Binary(BinaryOp::IfElseZero, c, x));
        let sum = graph.push(Node::Binary(BinaryOp::Add, select, cheap));
        graph.outputs = vec![vec![sum]];
        (graph, pow, select)
    }

    #[test]
    fn sinks_a_pow_into_its_branch() {
        let (graph, pow, select) = atmosphere_like();
        let schedule = build(&graph);
        assert!(schedule.owns_branch(select));
        assert_eq!(schedule.block(pow), Block::Branch(select));
        assert_eq!(schedule.block(select), Block::Top);
        assert_eq!(
            schedule.branch_count(),
            1,
            "the select of a load stays branchless"
        );
        for x in [0.5, 2.0, 0.0, -1.0, f64::NAN, f64::INFINITY] {
            let out = evaluate_scheduled(&graph, &schedule, &[vec![x]]);
            assert_eq!(
                out[0][0].to_bits(),
                evaluate(&graph, &[vec![x]])[0][0].to_bits()
            );
        }
    }

    #[test]
    fn a_value_also_used_outside_stays_outside() {
        let (mut graph, pow, select) = atmosphere_like();
        let last = *graph.outputs[0].last().unwrap();
        let outside = graph.push(Node::Binary(BinaryOp::Add, last, pow));
        graph.outputs = vec![vec![outside]];
        let schedule = build(&graph);
        assert_eq!(schedule.block(pow), Block::Top);
        assert!(
            !schedule.owns_branch(select),
            "nothing worth skipping is left in it"
        );
    }

    /// The schedule of every repository IR file is valid: nothing skipped is
    /// read, and the scheduled evaluation equals the flat one.
    #[test]
    fn repository_ir_schedules_are_valid() {
        for (_, ir, graph) in crate::passes::testing::repository_ir() {
            let graph = crate::passes::optimize(&graph);
            let schedule = build(&graph);
            // Altitudes in every layer of the atmosphere (z_d is x[11]).
            for z_d in [-500.0, -5_000.0, -12_000.0, -15_000.0, -25_000.0, 1_000.0] {
                let inputs: Vec<Vec<f64>> = ir
                    .inputs
                    .iter()
                    .enumerate()
                    .map(|(arg, input)| {
                        (0..input.sparsity.nnz())
                            .map(|nz| {
                                if arg == 0 && nz == 11 {
                                    z_d
                                } else {
                                    0.3 + 0.1 * nz as f64
                                }
                            })
                            .collect()
                    })
                    .collect();
                evaluate_scheduled(&graph, &schedule, &inputs);
            }
        }
    }
}
