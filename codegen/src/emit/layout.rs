//! The layout of a kernel body, shared by the scalar kernel (`kernel.rs`)
//! and its batched twin (`batch.rs`): which values are computed in which
//! block, in what order, and the names a `sin_cos` pair binds.

use std::collections::BTreeMap;

use proc_macro2::{Ident, Span, TokenStream};

use super::ident;
use super::names::LocalNames;
use super::schedule::{Block, Schedule};
use crate::graph::{Graph, Node, Part, ValueId};

/// The blocks of the kernel body and what each holds, in emission order:
/// at the top level, loads first (by argument, then nonzero; they depend on
/// nothing, so hoisting them keeps the order valid), then everything else in
/// graph order; inside a branch, its values in graph order.
pub(super) struct Layout {
    /// The values of each block (constants and `sin_cos` parts are listed
    /// where they stand, for naming, but have no statement of their own).
    contents: BTreeMap<Block, Vec<ValueId>>,
}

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
        Layout { contents }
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
        // Each frame: the values of a block still to emit, what has been
        // emitted so far, and the owner waiting for this block.
        struct Frame<'a> {
            values: std::slice::Iter<'a, ValueId>,
            done: Vec<TokenStream>,
            owner: Option<ValueId>,
        }
        let mut stack = vec![Frame {
            values: self.block(block).iter(),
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
