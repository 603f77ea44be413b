//! Optimization passes over the SSA [`Graph`], and their registry.
//!
//! Each pass is a function `&Graph -> Graph` in its own module, registered
//! with a name and a one-line summary in [`PIPELINE`] (the passes that keep
//! the program's meaning bit for bit) or [`INEXACT`] (the rewrites that may
//! move the last bit, skipped when [`crate::Options::exact`] asks for
//! CasADi's bits). The registry is the one list of passes: [`describe`]
//! prints it for `flightgen-codegen --list-passes` and the `--exact` help,
//! and the docs link there. A new pass is one more module and one more entry.
//!
//! Every pass is deterministic: passes walk nodes in order and key their maps
//! with `BTreeMap`, so no hash-map iteration order can reach the output.
//! The passes of [`PIPELINE`] are checked with a reference interpreter to
//! keep every output bit on every repository IR file; those of [`INEXACT`]
//! are checked against the exact pipeline to 1e-12 instead.

use crate::graph::Graph;

mod constant_folding;
pub(crate) mod dead_code;
mod reciprocal_division;
mod sin_cos;
mod tan_from_sin_cos;
mod trig_of_atan2;
mod value_numbering;

/// A graph transformation, as the registry lists it.
pub(crate) struct Pass {
    /// Its module under `passes/`.
    name: &'static str,
    /// What it does, in one line.
    summary: &'static str,
    run: fn(&Graph) -> Graph,
}

/// The passes that keep the meaning bit for bit, in order.
const PIPELINE: &[Pass] = &[
    Pass {
        name: "value_numbering",
        summary: "common subexpressions, commutative operands in a canonical order",
        run: value_numbering::run,
    },
    Pass {
        name: "constant_folding",
        summary: "exact (correctly rounded) arithmetic on constants",
        run: constant_folding::run,
    },
    Pass {
        name: "value_numbering",
        summary: "again: folding can make distinct expressions equal (`2 * 3` and `6`)",
        run: value_numbering::run,
    },
    Pass {
        name: "dead_code",
        summary: "before pairing, so a dead `sin` does not turn its `cos` into a `sin_cos`",
        run: dead_code::run,
    },
    Pass {
        name: "sin_cos",
        summary: "`sin` and `cos` of one argument as one `sin_cos` call",
        run: sin_cos::run,
    },
    Pass {
        name: "dead_code",
        summary: "removes what no output needs",
        run: dead_code::run,
    },
];

/// The rewrites that may move the last bit, in order; each is followed by
/// value numbering (a reciprocal or square the IR already had is shared) and
/// dead-code removal.
const INEXACT: &[Pass] = &[
    Pass {
        name: "trig_of_atan2",
        summary: "`sin`/`cos` of `atan2(y, x)` as `y/√(x²+y²)`, `x/√(x²+y²)`",
        run: trig_of_atan2::run,
    },
    Pass {
        name: "tan_from_sin_cos",
        summary: "`tan t` as `sin t / cos t` where `sin_cos(t)` is already computed",
        run: tan_from_sin_cos::run,
    },
    Pass {
        // Last, so that the divisions the others make share reciprocals too.
        name: "reciprocal_division",
        summary: "`a / d` as `a * r`, one `r = 1/d` per non-constant denominator",
        run: reciprocal_division::run,
    },
];

/// The rewrite the emitter makes rather than a pass (`emit/expr.rs`,
/// `expr::Math`): skipped with `--exact` like the [`INEXACT`] passes, its
/// bound measured by `tests/tests/elementary.rs`.
const POLYNOMIAL_ELEMENTARY: (&str, &str) = (
    "polynomial_elementary",
    "`sin_cos` (and a lone `sin` or `cos`), `atan2`, `asin` as flightgen's own fdlibm \
     polynomials, `exp` as its own table-driven one (core/src/batch/elementary.rs, each within \
     2 ulp of the standard library's), and `pow(x, y)` as its `exp(y ln x)` with a \
     table-driven `ln` for a positive normal `x`, finite `y` and `|y ln x| < 8` (within \
     about 8 ulp of `powf`), `powf` elsewhere: the same bits in the scalar and the batched \
     kernels, which evaluate them in vector registers",
);

/// Runs every pass of [`PIPELINE`]: the result computes the same bits as
/// the IR.
pub(crate) fn optimize(graph: &Graph) -> Graph {
    PIPELINE
        .iter()
        .fold(graph.clone(), |graph, pass| (pass.run)(&graph))
}

/// [`optimize`], then, unless `exact`, the [`INEXACT`] rewrites.
pub(crate) fn optimize_with(graph: &Graph, exact: bool) -> Graph {
    let exact_graph = optimize(graph);
    if exact {
        return exact_graph;
    }
    INEXACT.iter().fold(exact_graph, |graph, pass| {
        dead_code::run(&value_numbering::run(&(pass.run)(&graph)))
    })
}

/// The names of the [`INEXACT`] rewrites, in order, then the emitter's
/// [`POLYNOMIAL_ELEMENTARY`].
pub(crate) fn inexact_names() -> Vec<&'static str> {
    INEXACT
        .iter()
        .map(|pass| pass.name)
        .chain([POLYNOMIAL_ELEMENTARY.0])
        .collect()
}

/// The registry as text: every pass in order, with its summary.
pub(crate) fn describe() -> String {
    let width = PIPELINE
        .iter()
        .chain(INEXACT)
        .map(|pass| pass.name.len())
        .chain([POLYNOMIAL_ELEMENTARY.0.len()])
        .max()
        .unwrap_or(0);
    let mut text =
        String::from("Passes that keep CasADi's bits, in order (codegen/src/passes/):\n");
    let line = |text: &mut String, number: usize, pass: &Pass| {
        text.push_str(&format!(
            "  {number}. {:<width$}  {}\n",
            pass.name, pass.summary
        ));
    };
    for (index, pass) in PIPELINE.iter().enumerate() {
        line(&mut text, index + 1, pass);
    }
    text.push_str(&format!(
        "Then {} rewrites that may move the last bit (skipped with --exact), in order, \
         each pass followed by value_numbering and dead_code:\n",
        INEXACT.len() + 1
    ));
    for (index, pass) in INEXACT.iter().enumerate() {
        line(&mut text, PIPELINE.len() + index + 1, pass);
    }
    let (name, summary) = POLYNOMIAL_ELEMENTARY;
    text.push_str(&format!(
        "  {}. {name:<width$}  {summary} (made by the emitter)\n",
        PIPELINE.len() + INEXACT.len() + 1
    ));
    text.push_str(
        "Then the emitter's schedule (codegen/src/emit/schedule.rs) sinks the code only an \
         if_else_zero needs into a real branch: it changes where values are computed, not what.\n",
    );
    text
}

#[cfg(test)]
pub(crate) mod testing {
    //! Helpers shared by the pass tests.

    use crate::graph::{evaluate::evaluate, Graph};

    /// Every IR file of the repository's `ir/`, sorted by path, decoded and
    /// built into its graph. Panics when `ir/` is missing or holds no IR
    /// file: the tests that loop over it must not pass by checking nothing.
    pub(crate) fn repository_ir() -> Vec<(std::path::PathBuf, crate::ir::Ir, Graph)> {
        ir_in(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../ir"))
    }

    /// [`repository_ir`] of the directory `dir`.
    fn ir_in(dir: &std::path::Path) -> Vec<(std::path::PathBuf, crate::ir::Ir, Graph)> {
        let entries = std::fs::read_dir(dir)
            .unwrap_or_else(|error| panic!("{}: {error} (run scripts/regen)", dir.display()));
        let mut paths: Vec<_> = entries
            .map(|entry| entry.unwrap().path())
            .filter(|path| path.extension().is_some_and(|ext| ext == "json"))
            .collect();
        paths.sort();
        assert!(
            !paths.is_empty(),
            "{}: no IR files (run scripts/regen)",
            dir.display()
        );
        paths
            .into_iter()
            .map(|path| {
                let text = std::fs::read_to_string(&path).unwrap();
                let ir = crate::ir::decode(&text, "ir.json").unwrap();
                let graph = crate::ssa::build(&ir, "ir.json").unwrap();
                (path, ir, graph)
            })
            .collect()
    }

    /// The next draw in 0.1…2.1 from `state`.
    pub(crate) fn draw(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1);
        0.1 + 2.0 * (*state >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Random inputs in [0.1, 2.1) for every nonzero of every input of `ir`.
    pub(crate) fn sample_inputs(ir: &crate::ir::Ir, state: &mut u64) -> Vec<Vec<f64>> {
        ir.inputs
            .iter()
            .map(|input| {
                // An integration step (an RK4-step kernel's `h`, s) a
                // hundred times shorter: 0.1…2.1 s of a model whose other
                // inputs are just as arbitrary diverges within the step.
                let scale = if input.row_labels == ["h"] && input.row_units == ["s"] {
                    0.01
                } else {
                    1.0
                };
                (0..input.sparsity.nnz())
                    .map(|_| scale * draw(state))
                    .collect()
            })
            .collect()
    }

    #[test]
    #[should_panic(expected = "no IR files")]
    fn an_empty_ir_directory_fails() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("notes.txt"), "not IR").unwrap();
        ir_in(dir.path());
    }

    #[test]
    #[should_panic(expected = "run scripts/regen")]
    fn a_missing_ir_directory_fails() {
        let dir = tempfile::tempdir().unwrap();
        ir_in(&dir.path().join("ir"));
    }

    /// Inputs that exercise signs, zeros, infinities and NaN.
    const SAMPLES: &[f64] = &[
        0.0,
        -0.0,
        1.0,
        -2.5,
        0.75,
        3.0,
        1e300,
        -1e-300,
        f64::INFINITY,
        f64::NAN,
    ];

    /// Asserts that `before` and `after` compute the same bits (any NaN
    /// equal to any NaN) on a spread of inputs. `shape[arg]` is the nnz.
    pub(crate) fn assert_same_meaning(before: &Graph, after: &Graph, shape: &[usize]) {
        assert_agree(before, after, shape, |a, b| a.to_bits() == b.to_bits());
    }

    /// Like [`assert_same_meaning`], but `0.0` and `-0.0` count as equal.
    pub(crate) fn assert_same_value(before: &Graph, after: &Graph, shape: &[usize]) {
        assert_agree(before, after, shape, |a, b| a == b);
    }

    fn assert_agree(
        before: &Graph,
        after: &Graph,
        shape: &[usize],
        equal: impl Fn(f64, f64) -> bool,
    ) {
        for offset in 0..SAMPLES.len() {
            let inputs: Vec<Vec<f64>> = shape
                .iter()
                .enumerate()
                .map(|(arg, &nnz)| {
                    (0..nnz)
                        .map(|nz| SAMPLES[(offset + 3 * arg + nz) % SAMPLES.len()])
                        .collect()
                })
                .collect();
            let expected = evaluate(before, &inputs);
            let actual = evaluate(after, &inputs);
            let same = expected
                .iter()
                .flatten()
                .zip(actual.iter().flatten())
                .all(|(a, b)| equal(*a, *b) || (a.is_nan() && b.is_nan()));
            assert!(same, "inputs {inputs:?}: {expected:?} != {actual:?}");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::testing::{draw, repository_ir, sample_inputs};
    use super::*;
    use crate::graph::evaluate::{evaluate, evaluate_rounded};
    use crate::graph::{Node, ValueId};
    use crate::ir::Constant;
    use crate::op::{BinaryOp, UnaryOp};

    #[test]
    fn pipeline_optimizes_and_keeps_meaning() {
        let mut graph = Graph::default();
        let x = graph.push(Node::Input { arg: 0, nz: 0 });
        let y = graph.push(Node::Input { arg: 0, nz: 1 });
        let two = graph.push(Node::Const(Constant::from_f64(2.0)));
        let three = graph.push(Node::Const(Constant::from_f64(3.0)));
        let six = graph.push(Node::Binary(BinaryOp::Mul, two, three));
        let a = graph.push(Node::Binary(BinaryOp::Mul, x, six));
        let b = graph.push(Node::Binary(BinaryOp::Mul, six, x));
        let sin = graph.push(Node::Unary(UnaryOp::Sin, a));
        let cos = graph.push(Node::Unary(UnaryOp::Cos, b));
        let sum = graph.push(Node::Binary(BinaryOp::Add, sin, cos));
        let _dead = graph.push(Node::Unary(UnaryOp::Tan, y));
        graph.outputs = vec![vec![sum, y]];

        let optimized = optimize(&graph);
        testing::assert_same_meaning(&graph, &optimized, &[2]);
        let nodes: Vec<Node> = optimized.nodes().map(|(_, node)| *node).collect();
        assert_eq!(
            nodes,
            [
                Node::Input { arg: 0, nz: 0 },
                Node::Input { arg: 0, nz: 1 },
                Node::Const(Constant::from_f64(6.0)),
                Node::Binary(BinaryOp::Mul, ValueId(0), ValueId(2)),
                Node::SinCos(ValueId(3)),
                Node::SinCosPart(ValueId(4), crate::graph::Part::Sin),
                Node::SinCosPart(ValueId(4), crate::graph::Part::Cos),
                Node::Binary(BinaryOp::Add, ValueId(5), ValueId(6)),
            ]
        );
        assert_eq!(optimized.outputs, [vec![ValueId(7), ValueId(1)]]);
    }

    #[test]
    fn inexact_rewrites_stay_within_rounding_of_the_exact_pipeline() {
        // Two roundings instead of one per rewritten division, a few more for
        // sin/cos of atan2: the kernels' outputs move by a few units in the
        // last place. Held to the 1e-12 (|a − b| ≤ 1e-12·max(1, |b|)) the
        // kernels are held to against the hand-written references, or to
        // twice what rounding alone moves that output at that point
        // (`rounding_spread`), where that is more: the inputs here are drawn
        // in 0.1…2.1 whatever they stand for, and some land where the
        // function itself amplifies every rounding inside it (the steady-trim
        // kernels' rate-of-climb constraint, which divides by
        // cos²α cos²β − sin²γ near its zero; an imported 737 flown at 2 m/s),
        // where any order of the same operations differs by as much.
        let mut rewritten_somewhere = false;
        for (path, ir, graph) in repository_ir() {
            let (exact, fast) = (optimize_with(&graph, true), optimize_with(&graph, false));
            rewritten_somewhere |= exact != fast;
            let mut state = 0x2545_f491_4f6c_dd1d_u64;
            let mut rounding = 0x9e37_79b9_7f4a_7c15_u64;
            for _ in 0..20 {
                let inputs = sample_inputs(&ir, &mut state);
                let expected = evaluate(&exact, &inputs);
                let actual = evaluate(&fast, &inputs);
                let spread = rounding_spread(&exact, &inputs, &expected, &mut rounding);
                let pairs = expected.iter().flatten().zip(actual.iter().flatten());
                for ((b, a), spread) in pairs.zip(&spread) {
                    let bound = (1e-12 * b.abs().max(1.0)).max(2.0 * spread);
                    assert!(
                        (a - b).abs() <= bound || (a.is_nan() && b.is_nan()),
                        "{}: {a} vs exact {b}, rounding alone moves it by {spread:e}",
                        path.display()
                    );
                }
            }
        }
        assert!(rewritten_somewhere);
    }

    /// How far rounding alone moves each output of `graph` from `at_inputs`
    /// (its outputs at `inputs`, flattened): the largest change over eight
    /// evaluations with every input and every operation's result moved up
    /// or down by one unit in the last place at random (`state`), as any
    /// other order of the same operations would round them.
    fn rounding_spread(
        graph: &Graph,
        inputs: &[Vec<f64>],
        at_inputs: &[Vec<f64>],
        state: &mut u64,
    ) -> Vec<f64> {
        let exact: Vec<f64> = at_inputs.iter().flatten().copied().collect();
        let mut spread = vec![0.0_f64; exact.len()];
        for _ in 0..8 {
            let mut round = |value: f64| {
                value
                    * if draw(state) < 1.1 {
                        1.0 + f64::EPSILON
                    } else {
                        1.0 - f64::EPSILON / 2.0
                    }
            };
            let moved = evaluate_rounded(graph, inputs, &mut round);
            for ((s, a), b) in spread.iter_mut().zip(moved.iter().flatten()).zip(&exact) {
                *s = s.max((a - b).abs());
            }
        }
        spread
    }

    /// The passes keep the meaning of every IR file in the repository's
    /// `ir/`, on pseudo-random inputs.
    #[test]
    fn pipeline_keeps_meaning_of_repository_ir() {
        for (path, ir, graph) in repository_ir() {
            let optimized = optimize(&graph);
            let mut state = 0x9e37_79b9_7f4a_7c15_u64;
            for _ in 0..20 {
                let inputs = sample_inputs(&ir, &mut state);
                let (expected, actual) = (evaluate(&graph, &inputs), evaluate(&optimized, &inputs));
                for (a, b) in expected.iter().flatten().zip(actual.iter().flatten()) {
                    assert!(
                        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
                        "{}: {a} != {b}",
                        path.display()
                    );
                }
            }
        }
    }

    #[test]
    fn the_registry_lists_every_pass_in_order() {
        let text = describe();
        let names: Vec<&str> = PIPELINE.iter().chain(INEXACT).map(|p| p.name).collect();
        let mut from = 0;
        for name in names {
            let at = text[from..]
                .find(&format!(". {name} "))
                .unwrap_or_else(|| panic!("{name} missing or out of order in\n{text}"));
            from += at + 1;
        }
        assert_eq!(
            inexact_names(),
            [
                "trig_of_atan2",
                "tan_from_sin_cos",
                "reciprocal_division",
                "polynomial_elementary"
            ]
        );
        assert!(
            text.contains("Then 4 rewrites that may move the last bit"),
            "{text}"
        );
        assert!(text.contains(". polynomial_elementary "), "{text}");
    }

    #[test]
    fn pipeline_is_deterministic() {
        let mut graph = Graph::default();
        let x = graph.push(Node::Input { arg: 0, nz: 0 });
        let s = graph.push(Node::Unary(UnaryOp::Sin, x));
        let c = graph.push(Node::Unary(UnaryOp::Cos, x));
        let p = graph.push(Node::Binary(BinaryOp::Mul, c, s));
        graph.outputs = vec![vec![p]];
        assert_eq!(optimize(&graph), optimize(&graph));
    }
}
