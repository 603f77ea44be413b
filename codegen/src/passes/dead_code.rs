//! Dead-code removal: keep only what the outputs need.

use crate::graph::Graph;

/// Removes every node no output depends on.
pub(crate) fn run(graph: &Graph) -> Graph {
    let mut live = vec![false; graph.len()];
    for value in graph.outputs.iter().flatten() {
        live[value.0] = true;
    }
    // Operands come before their users, so one backward sweep suffices.
    for (value, node) in graph.nodes().rev() {
        if live[value.0] {
            for operand in node.operands() {
                live[operand.0] = true;
            }
        }
    }
    graph.retain(&live)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::Node;
    use crate::op::UnaryOp;
    use crate::passes::testing::assert_same_meaning;

    #[test]
    fn removes_unused_nodes_and_loads() {
        let mut graph = Graph::default();
        let x = graph.push(Node::Input { arg: 0, nz: 0 });
        let y = graph.push(Node::Input { arg: 0, nz: 1 });
        let dead = graph.push(Node::Unary(UnaryOp::Exp, y));
        let _dead_too = graph.push(Node::Unary(UnaryOp::Sin, dead));
        let live = graph.push(Node::Unary(UnaryOp::Neg, x));
        graph.outputs = vec![vec![live]];
        let pruned = run(&graph);
        assert_eq!(pruned.len(), 2);
        assert_same_meaning(&graph, &pruned, &[2]);
    }

    #[test]
    fn keeps_everything_live() {
        let mut graph = Graph::default();
        let x = graph.push(Node::Input { arg: 0, nz: 0 });
        let e = graph.push(Node::Unary(UnaryOp::Exp, x));
        graph.outputs = vec![vec![e, x]];
        assert_eq!(run(&graph), graph);
    }
}
