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
//! the fused kernel's ẋ stays bit for bit the ẋ of `aircraft_xdot`. A
//! division by a constant `c` becomes a multiplication by the constant
//! `1/c` (rounded once, here) where `c` and `1/c` are both normal numbers:
//! the atmosphere's `/ 62190` and the thrust's `/ 1.225` sit on the chain
//! from the altitude to every force, where a division's latency is paid in
//! full (measured: the aircraft ẋ 5–7 % faster).
//!
//! The result can differ from `a / d` in the last bit (two roundings instead
//! of one), so this pass does not keep meaning bit for bit; it runs only
//! when [`crate::Options::exact`] is off.

use std::collections::BTreeMap;

use crate::graph::{Graph, Node, ValueId};
use crate::ir::Constant;
use crate::op::{BinaryOp, UnaryOp};

/// Rewrites `a / d` into `a * (1 / d)` for every non-constant `d`, with one
/// reciprocal per `d`.
pub(crate) fn run(graph: &Graph) -> Graph {
    // Old denominator → its reciprocal in the new graph.
    let mut reciprocal: BTreeMap<ValueId, ValueId> = BTreeMap::new();
    graph.rebuild(|new, old, node| match (graph.node(old), node) {
        (&Node::Binary(BinaryOp::Div, _, old_d), Node::Binary(BinaryOp::Div, a, _))
            if graph.constant(old_d).is_some_and(has_normal_reciprocal) =>
        {
            let c = graph.constant(old_d).expect("matched a constant").value();
            let r = new.push(Node::Const(Constant::from_f64(1.0 / c)));
            new.push(Node::Binary(BinaryOp::Mul, a, r))
        }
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

/// Whether a division by `c` may become a multiplication by `1/c`: both
/// normal, so the product differs from the quotient by rounding only (a
/// subnormal or infinite `1/c` would lose the quotient altogether).
fn has_normal_reciprocal(c: Constant) -> bool {
    let c = c.value();
    c.is_normal() && (1.0 / c).is_normal()
}

#[cfg(test)]
mod tests {
    use super::*;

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
        // a/d and b/d share one 1/d; a/2 becomes a · 0.5.
        assert_eq!(count(BinaryOp::Div), 0);
        assert_eq!(count(BinaryOp::Mul), 3);
        assert!(rewritten
            .nodes()
            .any(|(_, n)| *n == Node::Const(Constant::from_f64(0.5))));
        let inverses = rewritten
            .nodes()
            .filter(|(_, n)| matches!(n, Node::Unary(UnaryOp::Inv, _)))
            .count();
        assert_eq!(inverses, 1);
    }

    #[test]
    fn a_constant_without_a_normal_reciprocal_stays_a_divisor() {
        for c in [0.0, f64::MIN_POSITIVE / 4.0, 1e308 * 10.0, f64::NAN, 1e-309] {
            let mut graph = Graph::default();
            let a = graph.push(Node::Input { arg: 0, nz: 0 });
            let d = graph.push(Node::Const(Constant::from_f64(c)));
            let x = graph.push(Node::Binary(BinaryOp::Div, a, d));
            graph.outputs = vec![vec![x]];
            let rewritten = run(&graph);
            let divisions = rewritten
                .nodes()
                .filter(|(_, n)| matches!(n, Node::Binary(BinaryOp::Div, _, _)))
                .count();
            assert_eq!(divisions, 1, "a / {c:e}");
        }
    }
}
