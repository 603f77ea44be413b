//! Pairing `sin(a)` and `cos(a)` into one `a.sin_cos()`.
//!
//! Sine and cosine of one argument share their argument reduction, and a
//! `sin_cos` call computes both for little more than the price of one (C
//! compilers rarely merge them on their own: gcc merged one pair of seven in
//! the rigid-body equations). The pair goes where the first of the two stood;
//! both halves depend only on `a`, so that position is valid for both.

use std::collections::BTreeMap;

use crate::graph::{Graph, Node, Part, ValueId};
use crate::op::UnaryOp;

/// Replaces each `sin(a)`, `cos(a)` couple by a [`Node::SinCos`] pair.
///
/// Runs after value numbering, so each argument has at most one `sin` and one
/// `cos`; after dead-code removal, so both are used.
pub(crate) fn run(graph: &Graph) -> Graph {
    // Arguments (old values) with both a sine and a cosine.
    let mut seen: BTreeMap<ValueId, (bool, bool)> = BTreeMap::new();
    for (_, node) in graph.nodes() {
        match *node {
            Node::Unary(UnaryOp::Sin, a) => seen.entry(a).or_default().0 = true,
            Node::Unary(UnaryOp::Cos, a) => seen.entry(a).or_default().1 = true,
            _ => {}
        }
    }
    // Per paired argument (old value): its two parts, once made.
    let mut pairs: BTreeMap<ValueId, Option<(ValueId, ValueId)>> = seen
        .into_iter()
        .filter(|(_, (sin, cos))| *sin && *cos)
        .map(|(a, _)| (a, None))
        .collect();

    graph.rebuild(|new, old, node| {
        // The old node names the argument as `pairs` knows it; the new one,
        // as the new graph does.
        let (part, old_argument, argument) = match (*graph.node(old), node) {
            (Node::Unary(UnaryOp::Sin, old_argument), Node::Unary(_, argument)) => {
                (Part::Sin, old_argument, argument)
            }
            (Node::Unary(UnaryOp::Cos, old_argument), Node::Unary(_, argument)) => {
                (Part::Cos, old_argument, argument)
            }
            _ => return new.push(node),
        };
        let Some(slot) = pairs.get_mut(&old_argument) else {
            return new.push(node);
        };
        let (sin, cos) = *slot.get_or_insert_with(|| {
            let pair = new.push(Node::SinCos(argument));
            (
                new.push(Node::SinCosPart(pair, Part::Sin)),
                new.push(Node::SinCosPart(pair, Part::Cos)),
            )
        });
        match part {
            Part::Sin => sin,
            Part::Cos => cos,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::passes::testing::assert_same_meaning;

    fn count(graph: &Graph, wanted: impl Fn(&Node) -> bool) -> usize {
        graph.nodes().filter(|(_, node)| wanted(node)).count()
    }

    #[test]
    fn pairs_sine_and_cosine_of_one_argument() {
        let mut graph = Graph::default();
        let x = graph.push(Node::Input { arg: 0, nz: 0 });
        let y = graph.push(Node::Input { arg: 0, nz: 1 });
        let cos_x = graph.push(Node::Unary(UnaryOp::Cos, x));
        let sin_y = graph.push(Node::Unary(UnaryOp::Sin, y));
        let sin_x = graph.push(Node::Unary(UnaryOp::Sin, x));
        let product = graph.push(Node::Binary(crate::op::BinaryOp::Mul, sin_x, cos_x));
        graph.outputs = vec![vec![product, sin_y, cos_x]];

        let paired = run(&graph);
        assert_same_meaning(&graph, &paired, &[2]);
        assert_eq!(count(&paired, |node| matches!(node, Node::SinCos(_))), 1);
        assert_eq!(
            count(&paired, |node| matches!(node, Node::Unary(UnaryOp::Sin, _))),
            1,
            "sin(y) stays alone"
        );
        assert_eq!(
            count(&paired, |node| matches!(node, Node::Unary(UnaryOp::Cos, _))),
            0
        );
        // The pair sits where cos(x), the first of the two, was.
        assert_eq!(*paired.node(ValueId(2)), Node::SinCos(x));
    }

    #[test]
    fn leaves_lone_functions_alone() {
        let mut graph = Graph::default();
        let x = graph.push(Node::Input { arg: 0, nz: 0 });
        let sin_x = graph.push(Node::Unary(UnaryOp::Sin, x));
        let cos_sin = graph.push(Node::Unary(UnaryOp::Cos, sin_x));
        graph.outputs = vec![vec![cos_sin]];
        assert_eq!(run(&graph), graph);
    }
}
