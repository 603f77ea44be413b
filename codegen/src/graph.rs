//! The SSA graph every pass works on.
//!
//! A [`Graph`] is a list of [`Node`]s in a valid evaluation order: a node's
//! operands always come before it. A [`ValueId`] is a position in that list.
//! Outputs are a list of values per output argument, one per nonzero.
//!
//! Passes never mutate a graph in place: each builds a new one with
//! [`Graph::rebuild`], which walks the old nodes in order and lets the pass
//! decide what each becomes. Rebuilding keeps every pass a small function,
//! keeps the order (and so the emitted code) deterministic, and makes
//! "operands come first" hold by construction.

use std::sync::Arc;

use crate::ir::table::{Table, TablePart, MAX_DIMENSIONS};
use crate::ir::Constant;
use crate::op::{BinaryOp, UnaryOp};

/// A value: the index of the node that defines it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) struct ValueId(pub usize);

/// Which half of a [`Node::SinCos`] pair a [`Node::SinCosPart`] is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) enum Part {
    Sin,
    Cos,
}

/// One value of the program.
///
/// `Ord` is derived so nodes can key a `BTreeMap` (value numbering).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) enum Node {
    /// Nonzero `nz` of input `arg`.
    Input { arg: usize, nz: usize },
    /// A constant.
    Const(Constant),
    /// `op(operand)`.
    Unary(UnaryOp, ValueId),
    /// `op(lhs, rhs)`.
    Binary(BinaryOp, ValueId, ValueId),
    /// `(sin a, cos a)`, computed together. Not a number itself: read only
    /// through the two [`Node::SinCosPart`]s that follow it.
    SinCos(ValueId),
    /// The sine or cosine of a [`Node::SinCos`].
    SinCosPart(ValueId, Part),
    /// A lookup of table `table` (an index into [`Graph::tables`]) at
    /// `args`: value and slopes, computed together. Not a number itself:
    /// read only through the [`Node::TablePart`]s that follow it.
    Lookup(usize, Args),
    /// The value or a slope of a [`Node::Lookup`].
    TablePart(ValueId, TablePart),
}

/// The arguments of a [`Node::Lookup`], one per axis of its table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) struct Args {
    len: u8,
    values: [ValueId; MAX_DIMENSIONS],
}

impl Args {
    /// The arguments `values` (1 to [`MAX_DIMENSIONS`] of them).
    pub(crate) fn new(values: &[ValueId]) -> Self {
        debug_assert!((1..=MAX_DIMENSIONS).contains(&values.len()));
        let mut padded = [ValueId(0); MAX_DIMENSIONS];
        padded[..values.len()].copy_from_slice(values);
        Args {
            len: values.len() as u8,
            values: padded,
        }
    }

    /// The arguments, in axis order.
    pub(crate) fn as_slice(&self) -> &[ValueId] {
        &self.values[..usize::from(self.len)]
    }
}

impl Node {
    /// The values this node reads, in order.
    pub(crate) fn operands(&self) -> impl Iterator<Item = ValueId> {
        let mut operands = [None; MAX_DIMENSIONS];
        match *self {
            Node::Input { .. } | Node::Const(_) => {}
            Node::Unary(_, a)
            | Node::SinCos(a)
            | Node::SinCosPart(a, _)
            | Node::TablePart(a, _) => operands[0] = Some(a),
            Node::Binary(_, a, b) => operands[..2].copy_from_slice(&[Some(a), Some(b)]),
            Node::Lookup(_, args) => {
                for (slot, &arg) in operands.iter_mut().zip(args.as_slice()) {
                    *slot = Some(arg);
                }
            }
        }
        operands.into_iter().flatten()
    }

    /// The same node reading `map(operand)` instead of each operand.
    pub(crate) fn map_operands(self, mut map: impl FnMut(ValueId) -> ValueId) -> Node {
        match self {
            Node::Input { .. } | Node::Const(_) => self,
            Node::Unary(op, a) => Node::Unary(op, map(a)),
            Node::Binary(op, a, b) => {
                let a = map(a);
                Node::Binary(op, a, map(b))
            }
            Node::SinCos(a) => Node::SinCos(map(a)),
            Node::SinCosPart(a, part) => Node::SinCosPart(map(a), part),
            Node::Lookup(table, args) => {
                let mapped: Vec<ValueId> = args.as_slice().iter().map(|&a| map(a)).collect();
                Node::Lookup(table, Args::new(&mapped))
            }
            Node::TablePart(a, part) => Node::TablePart(map(a), part),
        }
    }
}

/// A straight-line program in SSA form.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct Graph {
    nodes: Vec<Node>,
    /// `outputs[res][nz]`: the value stored in nonzero `nz` of output `res`.
    pub outputs: Vec<Vec<ValueId>>,
    /// The tables [`Node::Lookup`]s read, as the IR declares them.
    pub tables: Arc<[Table]>,
}

impl Graph {
    /// An empty graph whose lookups read `tables`.
    pub(crate) fn with_tables(tables: Vec<Table>) -> Self {
        Graph {
            tables: tables.into(),
            ..Graph::default()
        }
    }

    /// Appends a node whose operands are already in the graph.
    pub(crate) fn push(&mut self, node: Node) -> ValueId {
        debug_assert!(node.operands().all(|operand| operand.0 < self.nodes.len()));
        self.nodes.push(node);
        ValueId(self.nodes.len() - 1)
    }

    /// The node defining `value`.
    pub(crate) fn node(&self, value: ValueId) -> &Node {
        &self.nodes[value.0]
    }

    /// The constant `value` is, if it is one.
    pub(crate) fn constant(&self, value: ValueId) -> Option<Constant> {
        match self.node(value) {
            Node::Const(constant) => Some(*constant),
            _ => None,
        }
    }

    /// All nodes with their values, in evaluation order.
    pub(crate) fn nodes(
        &self,
    ) -> impl DoubleEndedIterator<Item = (ValueId, &Node)> + ExactSizeIterator {
        self.nodes
            .iter()
            .enumerate()
            .map(|(index, node)| (ValueId(index), node))
    }

    /// The number of nodes.
    pub(crate) fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Builds a new graph from this one, node by node in order.
    ///
    /// `rewrite` gets the new graph so far, the node's value in the old graph
    /// and the node with its operands already translated into the new graph.
    /// It returns the new value that stands for the old one (usually by
    /// pushing the node, perhaps changed, or by returning an existing value).
    /// Outputs are translated at the end.
    pub(crate) fn rebuild(
        &self,
        mut rewrite: impl FnMut(&mut Graph, ValueId, Node) -> ValueId,
    ) -> Graph {
        let mut new = Graph {
            nodes: Vec::with_capacity(self.nodes.len()),
            outputs: Vec::new(),
            tables: Arc::clone(&self.tables),
        };
        let mut translated: Vec<ValueId> = Vec::with_capacity(self.nodes.len());
        for (old, node) in self.nodes() {
            let node = node.map_operands(|operand| translated[operand.0]);
            translated.push(rewrite(&mut new, old, node));
        }
        new.outputs = self
            .outputs
            .iter()
            .map(|values| values.iter().map(|value| translated[value.0]).collect())
            .collect();
        new
    }

    /// Keeps only the nodes `keep` says yes to; the others must not be read
    /// by kept nodes or outputs.
    pub(crate) fn retain(&self, keep: &[bool]) -> Graph {
        let mut new = Graph {
            nodes: Vec::new(),
            outputs: Vec::new(),
            tables: Arc::clone(&self.tables),
        };
        let mut translated = vec![ValueId(usize::MAX); self.nodes.len()];
        for (old, node) in self.nodes() {
            if keep[old.0] {
                translated[old.0] = new.push(node.map_operands(|operand| translated[operand.0]));
            }
        }
        new.outputs = self
            .outputs
            .iter()
            .map(|values| values.iter().map(|value| translated[value.0]).collect())
            .collect();
        new
    }
}

#[cfg(test)]
pub(crate) mod evaluate {
    //! A reference interpreter, so tests can check that passes keep meaning.

    use super::{Graph, Node, Part, TablePart};

    /// Runs the graph on `inputs[arg][nz]`, giving `outputs[res][nz]`.
    pub(crate) fn evaluate(graph: &Graph, inputs: &[Vec<f64>]) -> Vec<Vec<f64>> {
        evaluate_rounded(graph, inputs, &mut |value| value)
    }

    /// [`evaluate`] with each value an input or an operation gives passed
    /// through `round` (to move it by a unit in the last place, say).
    pub(crate) fn evaluate_rounded(
        graph: &Graph,
        inputs: &[Vec<f64>],
        round: &mut dyn FnMut(f64) -> f64,
    ) -> Vec<Vec<f64>> {
        let mut values: Vec<f64> = Vec::with_capacity(graph.len());
        for (_, node) in graph.nodes() {
            let value = match *node {
                Node::Input { arg, nz } => inputs[arg][nz],
                Node::Const(constant) => constant.value(),
                Node::Unary(op, a) => op.eval(values[a.0]),
                Node::Binary(op, a, b) => op.eval(values[a.0], values[b.0]),
                // The pair's own slot is never read as a number; keep the
                // argument there so the parts can find it.
                Node::SinCos(a) => values[a.0],
                Node::SinCosPart(pair, Part::Sin) => values[pair.0].sin(),
                Node::SinCosPart(pair, Part::Cos) => values[pair.0].cos(),
                // Like a pair: the lookup's slot is never read as a number.
                Node::Lookup(..) => f64::NAN,
                Node::TablePart(lookup, part) => {
                    let Node::Lookup(table, args) = *graph.node(lookup) else {
                        unreachable!("a table part reads a lookup")
                    };
                    let arguments: Vec<f64> = args.as_slice().iter().map(|a| values[a.0]).collect();
                    let (value, slopes) = graph.tables[table].evaluate(&arguments);
                    match part {
                        TablePart::Value => value,
                        TablePart::Slope(axis) => slopes[usize::from(axis)],
                    }
                }
            };
            // A constant is exact, and a pair's or lookup's slot no number.
            let computed = !matches!(node, Node::Const(_) | Node::SinCos(_) | Node::Lookup(..));
            values.push(if computed { round(value) } else { value });
        }
        graph
            .outputs
            .iter()
            .map(|output| output.iter().map(|value| values[value.0]).collect())
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Graph {
        let mut graph = Graph::default();
        let x = graph.push(Node::Input { arg: 0, nz: 0 });
        let two = graph.push(Node::Const(Constant::from_f64(2.0)));
        let product = graph.push(Node::Binary(BinaryOp::Mul, x, two));
        let _unused = graph.push(Node::Unary(UnaryOp::Sin, x));
        graph.outputs = vec![vec![product, x]];
        graph
    }

    #[test]
    fn operands_in_order() {
        let node = Node::Binary(BinaryOp::Sub, ValueId(3), ValueId(1));
        assert_eq!(
            node.operands().collect::<Vec<_>>(),
            [ValueId(3), ValueId(1)]
        );
        assert_eq!(Node::Input { arg: 0, nz: 0 }.operands().count(), 0);
        assert_eq!(
            Node::SinCosPart(ValueId(2), Part::Cos)
                .operands()
                .collect::<Vec<_>>(),
            [ValueId(2)]
        );
    }

    #[test]
    fn rebuild_identity_is_equal() {
        let graph = sample();
        assert_eq!(graph.rebuild(|new, _, node| new.push(node)), graph);
    }

    #[test]
    fn rebuild_translates_operands_and_outputs() {
        let graph = sample();
        // Replace the constant 2 by 3: the product must read the new constant.
        let rebuilt = graph.rebuild(|new, _, node| match node {
            Node::Const(_) => new.push(Node::Const(Constant::from_f64(3.0))),
            other => new.push(other),
        });
        assert_eq!(
            evaluate::evaluate(&rebuilt, &[vec![5.0]]),
            [vec![15.0, 5.0]]
        );
    }

    #[test]
    fn retain_drops_nodes() {
        let graph = sample();
        let kept = graph.retain(&[true, true, true, false]);
        assert_eq!(kept.len(), 3);
        assert_eq!(evaluate::evaluate(&kept, &[vec![5.0]]), [vec![10.0, 5.0]]);
    }
}
