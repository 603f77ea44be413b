//! `tan t` as `sin t / cos t` where `sin_cos(t)` is already computed.
//!
//! The Euler kinematics need `tan θ` next to the `sin θ`, `cos θ` of the
//! gravity and navigation terms; the division (which the reciprocal pass then
//! shares with `ψ̇ = (…)/cos θ`) costs a fraction of a `tan` call. Not
//! bit-exact, so it runs only when [`crate::Options::exact`] is off.

use std::collections::BTreeMap;

use crate::graph::{Graph, Node, Part, ValueId};
use crate::op::{BinaryOp, UnaryOp};

/// Replaces `tan(t)` by `sin(t) / cos(t)` when a `sin_cos(t)` pair comes
/// before it.
pub(crate) fn run(graph: &Graph) -> Graph {
    // Old argument t → (sin, cos) of its pair in the new graph, as they appear.
    let mut parts: BTreeMap<ValueId, (Option<ValueId>, Option<ValueId>)> = BTreeMap::new();
    graph.rebuild(|new, old, node| match *graph.node(old) {
        Node::SinCosPart(pair, part) => {
            let value = new.push(node);
            if let Node::SinCos(t) = *graph.node(pair) {
                let entry = parts.entry(t).or_default();
                match part {
                    Part::Sin => entry.0 = Some(value),
                    Part::Cos => entry.1 = Some(value),
                }
            }
            value
        }
        Node::Unary(UnaryOp::Tan, t) => match parts.get(&t) {
            Some(&(Some(sin), Some(cos))) => new.push(Node::Binary(BinaryOp::Div, sin, cos)),
            _ => new.push(node),
        },
        _ => new.push(node),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::evaluate::evaluate;

    #[test]
    fn tangent_after_a_sin_cos_pair_becomes_their_ratio() {
        let mut graph = Graph::default();
        let t = graph.push(Node::Input { arg: 0, nz: 0 });
        let pair = graph.push(Node::SinCos(t));
        let s = graph.push(Node::SinCosPart(pair, Part::Sin));
        let c = graph.push(Node::SinCosPart(pair, Part::Cos));
        let tan = graph.push(Node::Unary(UnaryOp::Tan, t));
        graph.outputs = vec![vec![s, c, tan]];
        let rewritten = run(&graph);
        assert!(!rewritten
            .nodes()
            .any(|(_, n)| matches!(n, Node::Unary(UnaryOp::Tan, _))));
        for value in [0.3, -1.2, 1.4, 2.5] {
            let inputs = vec![vec![value]];
            let (a, b) = (evaluate(&graph, &inputs), evaluate(&rewritten, &inputs));
            for (exact, fast) in a[0].iter().zip(&b[0]) {
                assert!((exact - fast).abs() <= 4.0 * f64::EPSILON * exact.abs().max(1.0));
            }
        }
    }
}
