//! Value numbering: one value per distinct computation.
//!
//! Two nodes with the same op and the same operand values compute the same
//! value, so the second is replaced by the first. Nodes are compared as
//! [`Node`] values in a `BTreeMap`; constants compare by their bits, so `0.0`
//! and `-0.0` (or two NaN payloads) stay apart. Commutative ops get a
//! canonical operand order first, so `a * b` and `b * a` meet. The canonical
//! order puts constants last, which also reads better: `x * 2.0`.
//!
//! `fmin` and `fmax` count as commutative although `fmax(-0.0, 0.0)` may
//! differ from `fmax(0.0, -0.0)` in the sign of the zero: IEEE 754 and C
//! leave that sign unspecified, so CasADi promises nothing about it either.

use std::collections::BTreeMap;

use crate::graph::{Graph, Node, ValueId};

/// Merges every node equal to an earlier one.
pub(crate) fn run(graph: &Graph) -> Graph {
    let mut known: BTreeMap<Node, ValueId> = BTreeMap::new();
    graph.rebuild(|new, _, node| {
        let node = canonical(new, node);
        *known.entry(node).or_insert_with(|| new.push(node))
    })
}

/// `node` with the operands of a commutative op in canonical order:
/// non-constants before constants, then by value.
fn canonical(graph: &Graph, node: Node) -> Node {
    match node {
        Node::Binary(op, a, b) if op.is_commutative() => {
            let key = |value: ValueId| (graph.constant(value).is_some(), value);
            if key(b) < key(a) {
                Node::Binary(op, b, a)
            } else {
                node
            }
        }
        _ => node,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ir::Constant;
    use crate::op::{BinaryOp, UnaryOp};
    use crate::passes::testing::{assert_same_meaning, assert_same_value};

    fn nodes(graph: &Graph) -> Vec<Node> {
        graph.nodes().map(|(_, node)| *node).collect()
    }

    #[test]
    fn merges_repeated_and_commuted_expressions() {
        let mut graph = Graph::default();
        let x = graph.push(Node::Input { arg: 0, nz: 0 });
        let y = graph.push(Node::Input { arg: 0, nz: 1 });
        let x_again = graph.push(Node::Input { arg: 0, nz: 0 });
        let mut outputs = Vec::new();
        for op in [
            BinaryOp::Add,
            BinaryOp::Mul,
            BinaryOp::Fmin,
            BinaryOp::Fmax,
            BinaryOp::Eq,
            BinaryOp::Ne,
            BinaryOp::And,
            BinaryOp::Or,
            BinaryOp::Hypot,
        ] {
            outputs.push(graph.push(Node::Binary(op, x, y)));
            outputs.push(graph.push(Node::Binary(op, y, x_again)));
        }
        let s1 = graph.push(Node::Unary(UnaryOp::Sin, x));
        let s2 = graph.push(Node::Unary(UnaryOp::Sin, x_again));
        outputs.extend([s1, s2]);
        graph.outputs = vec![outputs];

        let numbered = run(&graph);
        // Up to the sign of a zero from fmin/fmax (see the module docs).
        assert_same_value(&graph, &numbered, &[2]);
        // Two inputs, nine binary ops, one sine.
        assert_eq!(numbered.len(), 12);
        let outputs = &numbered.outputs[0];
        for pair in outputs.chunks(2) {
            assert_eq!(pair[0], pair[1]);
        }
    }

    #[test]
    fn keeps_non_commutative_operand_order() {
        let mut graph = Graph::default();
        let x = graph.push(Node::Input { arg: 0, nz: 0 });
        let y = graph.push(Node::Input { arg: 0, nz: 1 });
        let mut outputs = Vec::new();
        for op in [
            BinaryOp::Sub,
            BinaryOp::Div,
            BinaryOp::Pow,
            BinaryOp::Atan2,
            BinaryOp::Lt,
            BinaryOp::Le,
            BinaryOp::Fmod,
            BinaryOp::Copysign,
            BinaryOp::IfElseZero,
        ] {
            outputs.push(graph.push(Node::Binary(op, x, y)));
            outputs.push(graph.push(Node::Binary(op, y, x)));
        }
        graph.outputs = vec![outputs];
        let numbered = run(&graph);
        assert_eq!(numbered.len(), graph.len());
        assert_same_meaning(&graph, &numbered, &[2]);
    }

    #[test]
    fn constants_merge_by_bits_and_go_last() {
        let mut graph = Graph::default();
        let x = graph.push(Node::Input { arg: 0, nz: 0 });
        let zero = graph.push(Node::Const(Constant::from_f64(0.0)));
        let zero_again = graph.push(Node::Const(Constant::from_f64(0.0)));
        let minus_zero = graph.push(Node::Const(Constant::from_f64(-0.0)));
        let a = graph.push(Node::Binary(BinaryOp::Add, zero, x));
        let b = graph.push(Node::Binary(BinaryOp::Add, x, zero_again));
        let c = graph.push(Node::Binary(BinaryOp::Add, minus_zero, x));
        graph.outputs = vec![vec![a, b, c]];
        let numbered = run(&graph);
        assert_same_meaning(&graph, &numbered, &[1]);
        assert_eq!(
            nodes(&numbered),
            [
                Node::Input { arg: 0, nz: 0 },
                Node::Const(Constant::from_f64(0.0)),
                Node::Const(Constant::from_f64(-0.0)),
                Node::Binary(BinaryOp::Add, ValueId(0), ValueId(1)),
                Node::Binary(BinaryOp::Add, ValueId(0), ValueId(2)),
            ]
        );
        assert_eq!(numbered.outputs, [vec![ValueId(3), ValueId(3), ValueId(4)]]);
    }
}
