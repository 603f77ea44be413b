//! The layout of a kernel body, shared by the scalar kernel (`kernel.rs`)
//! and its batched twin (`batch.rs`): which values are computed in which
//! block, in what order, and the names a `sin_cos` pair binds.

use std::collections::{BTreeMap, BTreeSet};

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

use super::ident;
use super::names::LocalNames;
use super::schedule::{Block, Schedule};
use crate::graph::{Graph, Node, Part, ValueId};
use crate::ir::Ir;

/// The blocks of the kernel body and what each holds, in emission order:
/// at the top level, loads first (by argument, then nonzero; they depend on
/// nothing, so hoisting them keeps the order valid), then everything else in
/// graph order; inside a branch, its values in graph order.
pub(super) struct Layout {
    /// The values of each block (constants and `sin_cos` parts are listed
    /// where they stand, for naming, but have no statement of their own).
    contents: BTreeMap<Block, Vec<ValueId>>,
    /// The chunk each value's statement is in ([`CHUNKED_ABOVE`]); all 0
    /// when the body is not chunked.
    chunk: BTreeMap<ValueId, usize>,
}

/// Top-level values above which the body is emitted in chunks of
/// [`CHUNK`]: `let (a, b, …) = { …; (a, b, …) };`, each chunk binding what
/// the later ones read. rustc nests a scope per `let`, and with debug
/// information (even line tables) LLVM's verifier walks that nesting
/// recursively: about 3000 `let`s in a row overflow its stack. No kernel
/// below this size is chunked, so their text is as before.
const CHUNKED_ABOVE: usize = 2048;
/// Top-level values per chunk.
const CHUNK: usize = 1024;

impl Layout {
    pub(super) fn new(graph: &Graph, schedule: &Schedule) -> Self {
        let mut loads: Vec<(usize, usize, ValueId)> = graph
            .nodes()
            .filter_map(|(value, node)| match *node {
                Node::Input { arg, nz } => Some((arg, nz, value)),
                _ => None,
            })
            .collect();
        loads.sort();
        let mut contents: BTreeMap<Block, Vec<ValueId>> = BTreeMap::new();
        contents.insert(
            Block::Top,
            loads.into_iter().map(|(_, _, value)| value).collect(),
        );
        for (value, node) in graph.nodes() {
            if !matches!(node, Node::Input { .. }) {
                contents
                    .entry(schedule.block(value))
                    .or_default()
                    .push(value);
            }
        }
        let mut layout = Layout {
            contents,
            chunk: BTreeMap::new(),
        };
        layout.chunk = layout.chunks(graph);
        layout
    }

    /// The chunk of every value: of its top-level ancestor (a branch's
    /// values are its owner's), and a pair's or a lookup's parts that of
    /// the statement that binds them.
    fn chunks(&self, graph: &Graph) -> BTreeMap<ValueId, usize> {
        let top = self.block(Block::Top);
        let size = if top.len() > CHUNKED_ABOVE {
            CHUNK
        } else {
            usize::MAX
        };
        let mut chunk = BTreeMap::new();
        for (position, &value) in top.iter().enumerate() {
            let mut stack = vec![value];
            while let Some(v) = stack.pop() {
                chunk.insert(v, position / size);
                stack.extend(self.block(Block::Branch(v)));
            }
        }
        for (value, node) in graph.nodes() {
            if let Node::SinCosPart(parent, _) | Node::TablePart(parent, _) = *node {
                let c = chunk.get(&parent).copied().unwrap_or(0);
                chunk.insert(value, c);
            }
        }
        chunk
    }

    /// The chunk of `value`'s statement.
    pub(super) fn chunk_of(&self, value: ValueId) -> usize {
        self.chunk.get(&value).copied().unwrap_or(0)
    }

    /// For each chunk, the names it binds that a later chunk or an output
    /// reads.
    fn live_out(&self, graph: &Graph, names: &LocalNames, chunks: usize) -> Vec<Vec<Ident>> {
        let mut live = vec![BTreeSet::new(); chunks];
        let mut mark = |used: ValueId, at: usize| {
            let c = self.chunk_of(used);
            if c < at && names.get(used).is_some() {
                live[c].insert(used);
            }
        };
        for (value, node) in graph.nodes() {
            node.operands()
                .for_each(|used| mark(used, self.chunk_of(value)));
        }
        graph
            .outputs
            .iter()
            .flatten()
            .for_each(|&used| mark(used, chunks));
        live.into_iter()
            .map(|set| {
                set.into_iter()
                    .filter_map(|v| names.get(v).map(ident))
                    .collect()
            })
            .collect()
    }

    /// The top-level statements, in chunks when the body is long
    /// ([`CHUNKED_ABOVE`]); `statement` as for [`Layout::statements`].
    pub(super) fn top_statements(
        &self,
        graph: &Graph,
        names: &LocalNames,
        statement: &mut dyn FnMut(ValueId, Option<Vec<TokenStream>>) -> Option<TokenStream>,
    ) -> Vec<TokenStream> {
        let top = self.block(Block::Top);
        if top.len() <= CHUNKED_ABOVE {
            return self.statements(Block::Top, statement);
        }
        let chunks = top.len().div_ceil(CHUNK);
        let live = self.live_out(graph, names, chunks);
        top.chunks(CHUNK)
            .zip(live)
            .map(|(values, bound)| {
                let body = self.walk(values, statement);
                quote!(let (#(#bound,)*) = { #(#body)* (#(#bound,)*) };)
            })
            .collect()
    }

    /// Every value with a statement, in the order the statements appear in
    /// the text (a branch's contents right after the `let` that owns it).
    pub(super) fn order(&self) -> Vec<ValueId> {
        let mut order = Vec::new();
        let mut stack: Vec<std::slice::Iter<'_, ValueId>> = vec![self.block(Block::Top).iter()];
        while let Some(top) = stack.last_mut() {
            let Some(&value) = top.next() else {
                stack.pop();
                continue;
            };
            order.push(value);
            if let Some(inner) = self.contents.get(&Block::Branch(value)) {
                stack.push(inner.iter());
            }
        }
        order
    }

    fn block(&self, block: Block) -> &[ValueId] {
        self.contents.get(&block).map_or(&[], Vec::as_slice)
    }

    /// The statements of `block`: `statement(value, inner)` makes the
    /// statement of `value`, given the statements of the branch it owns.
    /// Walks with an explicit stack, so deep nesting cannot overflow it.
    pub(super) fn statements(
        &self,
        block: Block,
        statement: &mut dyn FnMut(ValueId, Option<Vec<TokenStream>>) -> Option<TokenStream>,
    ) -> Vec<TokenStream> {
        self.walk(self.block(block), statement)
    }

    /// The statements of `values` (a block or a run of the top level) and
    /// of the branches they own.
    fn walk(
        &self,
        values: &[ValueId],
        statement: &mut dyn FnMut(ValueId, Option<Vec<TokenStream>>) -> Option<TokenStream>,
    ) -> Vec<TokenStream> {
        // Each frame: the values of a block still to emit, what has been
        // emitted so far, and the owner waiting for this block.
        struct Frame<'a> {
            values: std::slice::Iter<'a, ValueId>,
            done: Vec<TokenStream>,
            owner: Option<ValueId>,
        }
        let mut stack = vec![Frame {
            values: values.iter(),
            done: Vec::new(),
            owner: None,
        }];
        loop {
            let frame = stack.last_mut().expect("the top frame stays until the end");
            match frame.values.next() {
                Some(&value) => {
                    if let Some(inner) = self.contents.get(&Block::Branch(value)) {
                        stack.push(Frame {
                            values: inner.iter(),
                            done: Vec::new(),
                            owner: Some(value),
                        });
                    } else if let Some(tokens) = statement(value, None) {
                        frame.done.push(tokens);
                    }
                }
                None => {
                    let finished = stack.pop().expect("a frame");
                    let Some(owner) = finished.owner else {
                        return finished.done;
                    };
                    let parent = stack.last_mut().expect("an owner's frame is below it");
                    if let Some(tokens) = statement(owner, Some(finished.done)) {
                        parent.done.push(tokens);
                    }
                }
            }
        }
    }
}

/// The names bound by a `sin_cos` pair: its two parts, or `_` for a part no
/// one reads.
pub(super) fn pair_names(graph: &Graph, names: &LocalNames, pair: ValueId) -> (Ident, Ident) {
    let part_name = |wanted: Part| {
        graph
            .nodes()
            .find(|(_, node)| **node == Node::SinCosPart(pair, wanted))
            .and_then(|(value, _)| names.get(value))
            .map_or_else(|| Ident::new("_", Span::call_site()), ident)
    };
    (part_name(Part::Sin), part_name(Part::Cos))
}

/// Each output nonzero's store, in output and nonzero order:
/// `store(output, nonzero, value)`.
pub(super) fn output_stores(
    ir: &Ir,
    graph: &Graph,
    store: impl Fn(&Ident, Literal, ValueId) -> TokenStream,
) -> Vec<TokenStream> {
    let mut stores = Vec::new();
    for (output, values) in ir.outputs.iter().zip(&graph.outputs) {
        let output_name = ident(&output.name);
        for (nz, &value) in values.iter().enumerate() {
            stores.push(store(&output_name, Literal::usize_unsuffixed(nz), value));
        }
    }
    stores
}
