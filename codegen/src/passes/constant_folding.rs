//! Constant folding of exact IEEE-754 arithmetic.
//!
//! Only ops whose result IEEE-754 defines exactly (correctly rounded,
//! `is_correctly_rounded` in `op.rs`: `add sub mul div neg twice sq inv sqrt
//! fabs`) are folded, with the same `eval` the reference interpreter uses.
//! Folding them gives
//! the bits the kernel would compute at run time in `f64`, on every machine.
//! Transcendental functions (`sin`, `exp`, `pow`, ...) are never folded: their
//! last bit depends on the math library, and folding would make generated
//! code depend on the machine that generated it.
//!
//! A result that is NaN is not folded either: which NaN payload an operation
//! returns varies between CPUs, and the output must be byte-identical
//! everywhere. (For `f32` kernels, a folded constant is the exact `f64`
//! result rounded once to `f32`, which is at least as accurate as computing
//! in `f32`.)

use crate::graph::{Graph, Node};
use crate::ir::Constant;
/// Replaces exact arithmetic on constants by its result.
pub(crate) fn run(graph: &Graph) -> Graph {
    graph.rebuild(|new, _, node| match fold(new, node) {
        Some(value) => new.push(Node::Const(value)),
        None => new.push(node),
    })
}

/// The constant `node` evaluates to, if it is exact arithmetic on constants
/// with a non-NaN result.
fn fold(graph: &Graph, node: Node) -> Option<Constant> {
    let result = match node {
        Node::Unary(op, a) if op.is_correctly_rounded() => op.eval(graph.constant(a)?.value()),
        Node::Binary(op, a, b) if op.is_correctly_rounded() => {
            op.eval(graph.constant(a)?.value(), graph.constant(b)?.value())
        }
        _ => return None,
    };
    (!result.is_nan()).then(|| Constant::from_f64(result))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph::ValueId;
    use crate::op::{BinaryOp, UnaryOp};
    use crate::passes::testing::assert_same_meaning;

    fn constant(graph: &mut Graph, value: f64) -> ValueId {
        graph.push(Node::Const(Constant::from_f64(value)))
    }

    /// Folds `node` built from constants `a` (and `b`), returning the result
    /// if it became a constant.
    fn folded(build: impl Fn(ValueId, ValueId) -> Node, a: f64, b: f64) -> Option<f64> {
        let mut graph = Graph::default();
        let (a, b) = (constant(&mut graph, a), constant(&mut graph, b));
        let result = graph.push(build(a, b));
        graph.outputs = vec![vec![result]];
        let folded = run(&graph);
        assert_same_meaning(&graph, &folded, &[]);
        folded.constant(folded.outputs[0][0]).map(Constant::value)
    }

    #[test]
    fn folds_exact_arithmetic() {
        let binary = |op| move |a, b| Node::Binary(op, a, b);
        let unary = |op| move |a, _| Node::Unary(op, a);
        assert_eq!(folded(binary(BinaryOp::Add), 0.1, 0.2), Some(0.1 + 0.2));
        assert_eq!(folded(binary(BinaryOp::Sub), 1.0, 3.0), Some(-2.0));
        assert_eq!(folded(binary(BinaryOp::Mul), 1.5, 4.0), Some(6.0));
        assert_eq!(folded(binary(BinaryOp::Div), 1.0, 3.0), Some(1.0 / 3.0));
        assert_eq!(folded(binary(BinaryOp::Div), 1.0, 0.0), Some(f64::INFINITY));
        assert_eq!(folded(unary(UnaryOp::Neg), 2.0, 0.0), Some(-2.0));
        assert_eq!(folded(unary(UnaryOp::Twice), 2.5, 0.0), Some(5.0));
        assert_eq!(folded(unary(UnaryOp::Sq), -3.0, 0.0), Some(9.0));
        assert_eq!(folded(unary(UnaryOp::Inv), 4.0, 0.0), Some(0.25));
        assert_eq!(folded(unary(UnaryOp::Sqrt), 2.0, 0.0), Some(2f64.sqrt()));
        assert_eq!(folded(unary(UnaryOp::Fabs), -7.0, 0.0), Some(7.0));
        let minus_zero = folded(unary(UnaryOp::Neg), 0.0, 0.0).unwrap();
        assert_eq!(minus_zero.to_bits(), (-0.0f64).to_bits());
    }

    #[test]
    fn never_folds_transcendental_functions() {
        for op in [
            UnaryOp::Sin,
            UnaryOp::Cos,
            UnaryOp::Tan,
            UnaryOp::Exp,
            UnaryOp::Log,
            UnaryOp::Atan,
            UnaryOp::Sinh,
            UnaryOp::Floor,
            UnaryOp::Sign,
        ] {
            assert_eq!(
                folded(move |a, _| Node::Unary(op, a), 0.5, 0.0),
                None,
                "{op:?}"
            );
        }
        for op in [
            BinaryOp::Pow,
            BinaryOp::ConstPow,
            BinaryOp::Atan2,
            BinaryOp::Hypot,
            BinaryOp::Fmod,
            BinaryOp::Lt,
            BinaryOp::Fmin,
        ] {
            assert_eq!(
                folded(move |a, b| Node::Binary(op, a, b), 0.5, 2.0),
                None,
                "{op:?}"
            );
        }
    }

    #[test]
    fn never_folds_to_nan() {
        assert_eq!(
            folded(
                |a, b| Node::Binary(BinaryOp::Sub, a, b),
                f64::INFINITY,
                f64::INFINITY
            ),
            None
        );
        assert_eq!(
            folded(|a, _| Node::Unary(UnaryOp::Sqrt, a), -1.0, 0.0),
            None
        );
        assert_eq!(
            folded(|a, b| Node::Binary(BinaryOp::Add, a, b), f64::NAN, 1.0),
            None
        );
    }

    #[test]
    fn folds_chains_in_one_pass() {
        // (2 * 3) + 1: the sum sees the folded product.
        let mut graph = Graph::default();
        let two = constant(&mut graph, 2.0);
        let three = constant(&mut graph, 3.0);
        let one = constant(&mut graph, 1.0);
        let product = graph.push(Node::Binary(BinaryOp::Mul, two, three));
        let sum = graph.push(Node::Binary(BinaryOp::Add, product, one));
        graph.outputs = vec![vec![sum]];
        let folded = run(&graph);
        assert_eq!(
            folded.constant(folded.outputs[0][0]).map(Constant::value),
            Some(7.0)
        );
    }

    #[test]
    fn leaves_non_constant_operands_alone() {
        let mut graph = Graph::default();
        let x = graph.push(Node::Input { arg: 0, nz: 0 });
        let two = constant(&mut graph, 2.0);
        let product = graph.push(Node::Binary(BinaryOp::Mul, x, two));
        graph.outputs = vec![vec![product]];
        assert_eq!(run(&graph), graph);
    }
}
