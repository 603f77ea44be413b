//! Operation counts of a generated kernel.

use std::collections::BTreeMap;

use crate::graph::{Graph, Node};

/// What a kernel costs, before and after optimization.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct KernelStats {
    /// Instructions in the IR, before optimization (loads, stores and
    /// constants included, as CasADi counts them).
    pub ir_instructions: usize,
    /// Arithmetic operations in the emitted kernel: every op except loads,
    /// stores and constants. A `sin_cos` pair counts once.
    pub operations: usize,
    /// Emitted operations per op name (`"mul"`, `"sin_cos"`, ...).
    pub op_counts: BTreeMap<&'static str, usize>,
    /// How many `sin`/`cos` couples became one `sin_cos` call.
    pub sin_cos_pairs: usize,
}

impl KernelStats {
    /// Counts the operations of an optimized graph.
    pub(crate) fn count(graph: &Graph, ir_instructions: usize) -> Self {
        let mut op_counts: BTreeMap<&'static str, usize> = BTreeMap::new();
        for (_, node) in graph.nodes() {
            let name = match node {
                Node::Unary(op, _) => op.name(),
                Node::Binary(op, ..) => op.name(),
                Node::SinCos(_) => "sin_cos",
                Node::Lookup(..) => "table",
                Node::Input { .. }
                | Node::Const(_)
                | Node::SinCosPart(..)
                | Node::TablePart(..) => continue,
            };
            *op_counts.entry(name).or_default() += 1;
        }
        KernelStats {
            ir_instructions,
            operations: op_counts.values().sum(),
            sin_cos_pairs: op_counts.get("sin_cos").copied().unwrap_or(0),
            op_counts,
        }
    }

    /// `210 — 80 mul, 60 add, 7 sin_cos, 1 tan`: the total, then each op,
    /// most frequent first (ties by name).
    pub fn operations_summary(&self) -> String {
        let mut counts: Vec<(&str, usize)> = self
            .op_counts
            .iter()
            .map(|(&name, &count)| (name, count))
            .collect();
        counts.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(b.0)));
        let breakdown: Vec<String> = counts
            .iter()
            .map(|(name, count)| format!("{count} {name}"))
            .collect();
        if breakdown.is_empty() {
            self.operations.to_string()
        } else {
            format!("{} — {}", self.operations, breakdown.join(", "))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::Part;
    use crate::ir::Constant;
    use crate::op::{BinaryOp, UnaryOp};

    #[test]
    fn counts_operations_by_kind() {
        let mut graph = Graph::default();
        let x = graph.push(Node::Input { arg: 0, nz: 0 });
        let c = graph.push(Node::Const(Constant::from_f64(2.0)));
        let pair = graph.push(Node::SinCos(x));
        let s = graph.push(Node::SinCosPart(pair, Part::Sin));
        let k = graph.push(Node::SinCosPart(pair, Part::Cos));
        let m = graph.push(Node::Binary(BinaryOp::Mul, s, c));
        let n = graph.push(Node::Binary(BinaryOp::Mul, k, m));
        let t = graph.push(Node::Unary(UnaryOp::Tan, n));
        graph.outputs = vec![vec![t]];
        let stats = KernelStats::count(&graph, 11);
        assert_eq!(stats.ir_instructions, 11);
        assert_eq!(stats.operations, 4);
        assert_eq!(stats.sin_cos_pairs, 1);
        assert_eq!(stats.operations_summary(), "4 — 2 mul, 1 sin_cos, 1 tan");
    }

    #[test]
    fn summary_of_nothing() {
        assert_eq!(
            KernelStats::count(&Graph::default(), 0).operations_summary(),
            "0"
        );
    }
}
