//! Division as multiplication by a reciprocal.
//!
//! `a / d` becomes `a * r` with one `r = 1 / d` per denominator: where
//! several values are divided by the same `d` (the mass, `u² + w²`, the α̇
//! determinant, Γ), that is one division and several multiplications instead
//! of several divisions, which is what limits the aircraft Jacobians (a
//! division costs as much as a dozen multiplications).
//!
//! The rule is applied to every division by a non-constant, even a lone one,
//! so that a value computes the same bits in every kernel that contains it:
//! the fused kernel's ẋ stays bit for bit the ẋ of `aircraft_xdot`. Division
//! by a constant is left alone (its reciprocal is usually not exact).
//!
//! The result can differ from `a / d` in the last bit (two roundings instead
//! of one), so this is the one pass that does not keep meaning bit for bit;
//! it runs only when [`crate::Options::exact`] is off.

use std::collections::BTreeMap;

use crate::graph::{Graph, Node, ValueId};
use crate::op::{BinaryOp, UnaryOp};

/// Rewrites `a / d` into `a * (1 / d)` for every non-constant `d`, with one
/// reciprocal per `d`.
pub(crate) fn run(graph: &Graph) -> Graph {
    // Old denominator → its reciprocal in the new graph.
    let mut reciprocal: BTreeMap<ValueId, ValueId> = BTreeMap::new();
    graph.rebuild(|new, old, node| match (graph.node(old), node) {
        (&Node::Binary(BinaryOp::Div, _, old_d), Node::Binary(BinaryOp::Div, a, d))
            if graph.constant(old_d).is_none() =>
        {
            let r = *reciprocal
                .entry(old_d)
                .or_insert_with(|| new.push(Node::Unary(UnaryOp::Inv, d)));
            new.push(Node::Binary(BinaryOp::Mul, a, r))
        }
        (_, node) => new.push(node),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ir::Constant;

    #[test]
    fn each_denominator_becomes_one_reciprocal() {
        let mut graph = Graph::default();
        let a = graph.push(Node::Input { arg: 0, nz: 0 });
        let b = graph.push(Node::Input { arg: 0, nz: 1 });
        let d = graph.push(Node::Input { arg: 0, nz: 2 });
        let two = graph.push(Node::Const(Constant::from_f64(2.0)));
        let x = graph.push(Node::Binary(BinaryOp::Div, a, d));
        let y = graph.push(Node::Binary(BinaryOp::Div, b, d));
        let z = graph.push(Node::Binary(BinaryOp::Div, a, two));
        graph.outputs = vec![vec![x, y, z]];
        let rewritten = run(&graph);
        let count = |op: BinaryOp| {
            rewritten
                .nodes()
                .filter(|(_, n)| matches!(n, Node::Binary(o, _, _) if *o == op))
                .count()
        };
        // a/d and b/d share one 1/d; a/2 stays a division by the constant.
        assert_eq!(count(BinaryOp::Div), 1);
        assert_eq!(count(BinaryOp::Mul), 2);
        let inverses = rewritten
            .nodes()
            .filter(|(_, n)| matches!(n, Node::Unary(UnaryOp::Inv, _)))
            .count();
        assert_eq!(inverses, 1);
    }
}
