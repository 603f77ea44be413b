//! The quantities a control law can sense: every output of the round-Earth
//! output kernel and every value of its `_sensed` kernel, by their labels.

use crate::generated::{earth_wgs84_outputs, earth_wgs84_sensed};
use crate::simulate::EarthOutputs;

/// What the law senses at one instant: the output kernel's `y` and the
/// sensed kernel's `s` at the state (the labels are the same on every
/// round Earth).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Senses {
    /// `earth_*_outputs`' y.
    pub outputs: EarthOutputs,
    /// `earth_*_sensed`' s.
    pub sensed: [f64; earth_wgs84_sensed::S_NNZ],
}

/// A sensed quantity: where in [`Senses`] it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// `outputs[i]`.
    Output(usize),
    /// `sensed[i]`.
    Sensed(usize),
}

/// Every quantity's label, outputs first.
pub const QUANTITIES: [&[&str]; 2] = [
    &earth_wgs84_outputs::Y_ROW_LABELS,
    &earth_wgs84_sensed::S_ROW_LABELS,
];

impl Quantity {
    /// The quantity labelled `label`.
    pub fn named(label: &str) -> Option<Quantity> {
        let [outputs, sensed] = QUANTITIES;
        if let Some(i) = outputs.iter().position(|&l| l == label) {
            return Some(Quantity::Output(i));
        }
        sensed
            .iter()
            .position(|&l| l == label)
            .map(Quantity::Sensed)
    }

    /// Its value in `senses`.
    pub fn of(self, senses: &Senses) -> f64 {
        match self {
            Quantity::Output(i) => senses.outputs[i],
            Quantity::Sensed(i) => senses.sensed[i],
        }
    }
}

/// Every label, for an error message.
pub(crate) fn every_label() -> String {
    QUANTITIES
        .iter()
        .flat_map(|labels| labels.iter())
        .copied()
        .collect::<Vec<_>>()
        .join(", ")
}
