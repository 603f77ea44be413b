//! `sin` and `cos` of an `atan2` as algebra.
//!
//! For `t = atan2(y, x)`, `sin t = y / √(x² + y²)` and `cos t = x / √(x² + y²)`
//! in every quadrant. The aircraft computes `α = atan2(w, u)` and then rotates
//! its forces through `sin α`, `cos α`: one square root and a reciprocal
//! instead of a `sin_cos` call. The `atan2` itself stays where α is used as an
//! angle.
//!
//! Not bit-exact (a few units in the last place), and different where the
//! identity fails in floating point: at `x = y = 0` the rewrite gives NaN
//! where `atan2` gives sin 0, cos 1, and beyond ~1e154 the squares overflow.
//! So it runs only when [`crate::Options::exact`] is off.

use std::collections::BTreeMap;

use crate::graph::{Graph, Node, Part, ValueId};
use crate::op::{BinaryOp, UnaryOp};

/// Replaces every `sin`/`cos` (single or paired) of an `atan2` by `y·r`, `x·r`
/// with one `r = 1/√(x² + y²)` per `atan2`.
pub(crate) fn run(graph: &Graph) -> Graph {
    // Old atan2 value → its operands (y, x) in the new graph.
    let mut operands: BTreeMap<ValueId, (ValueId, ValueId)> = BTreeMap::new();
    // Old atan2 value → r in the new graph.
    let mut reciprocal_norm: BTreeMap<ValueId, ValueId> = BTreeMap::new();
    graph.rebuild(|new, old, node| {
        if let (Node::Binary(BinaryOp::Atan2, ..), Node::Binary(_, y, x)) = (graph.node(old), node)
        {
            operands.insert(old, (y, x));
            return new.push(node);
        }
        let (angle, part) = match *graph.node(old) {
            Node::Unary(UnaryOp::Sin, t) => (t, Part::Sin),
            Node::Unary(UnaryOp::Cos, t) => (t, Part::Cos),
            Node::SinCosPart(pair, part) => match *graph.node(pair) {
                Node::SinCos(t) => (t, part),
                _ => return new.push(node),
            },
            _ => return new.push(node),
        };
        let Some(&(y, x)) = operands.get(&angle) else {
            return new.push(node);
        };
        let r = *reciprocal_norm.entry(angle).or_insert_with(|| {
            let yy = new.push(Node::Unary(UnaryOp::Sq, y));
            let xx = new.push(Node::Unary(UnaryOp::Sq, x));
            let sum = new.push(Node::Binary(BinaryOp::Add, xx, yy));
            let norm = new.push(Node::Unary(UnaryOp::Sqrt, sum));
            new.push(Node::Unary(UnaryOp::Inv, norm))
        });
        let side = match part {
            Part::Sin => y,
            Part::Cos => x,
        };
        new.push(Node::Binary(BinaryOp::Mul, side, r))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::evaluate::evaluate;

    #[test]
    fn sine_and_cosine_of_atan2_become_ratios_in_every_quadrant() {
        let mut graph = Graph::default();
        let y = graph.push(Node::Input { arg: 0, nz: 0 });
        let x = graph.push(Node::Input { arg: 0, nz: 1 });
        let t = graph.push(Node::Binary(BinaryOp::Atan2, y, x));
        let pair = graph.push(Node::SinCos(t));
        let s = graph.push(Node::SinCosPart(pair, Part::Sin));
        let c = graph.push(Node::SinCosPart(pair, Part::Cos));
        let lone = graph.push(Node::Unary(UnaryOp::Sin, t));
        graph.outputs = vec![vec![t, s, c, lone]];
        let rewritten = crate::passes::dead_code::run(&run(&graph));
        assert!(!rewritten.nodes().any(|(_, n)| matches!(n, Node::SinCos(_))));
        for (yv, xv) in [(0.3, 2.0), (-1.5, 0.2), (0.7, -3.0), (-2.0, -0.5)] {
            let inputs = vec![vec![yv, xv]];
            let (a, b) = (evaluate(&graph, &inputs), evaluate(&rewritten, &inputs));
            for (exact, fast) in a[0].iter().zip(&b[0]) {
                assert!(
                    (exact - fast).abs() <= 4.0 * f64::EPSILON,
                    "{exact} vs {fast}"
                );
            }
        }
    }
}
