//! # flightgen
//!
//! Fast, allocation-free flight-dynamics kernels with exact Jacobians, and the
//! analysis built on them.
//!
//! The equations of motion are derived symbolically with CasADi (`derive/`),
//! exported as a straight-line JSON IR (`ir/`), and turned into Rust by
//! `flightgen-codegen`. The result lives in [`generated`]: one flat function per
//! kernel, generic over [`Real`], taking fixed-size arrays and writing into
//! caller-provided outputs. Those kernels never allocate and never panic, and
//! they build without `std`.
//!
//! The kernels do not check their inputs: they are straight-line IEEE 754
//! arithmetic, so NaN in gives NaN out (exactly the outputs that depend on a
//! NaN input are NaN; the others keep their values) and infinities follow
//! IEEE rules. The analysis functions check instead: [`trim::trim_with_limits`]
//! rejects non-finite requests, parameters and limits, [`linearize::try_linearize`]
//! non-finite inputs and models, and [`modes::longitudinal_modes`] and
//! [`modes::lateral_modes`] non-finite matrices, each with an error that names
//! the value (`tests/tests/nonfinite_analysis.rs`).
//!
//! [`layout`] names every entry of every kernel array, with its unit, from the
//! generated kernels themselves. Above the kernels, with the default `std`
//! feature, sit the typed structs (state, inputs, parameters), the standard
//! atmosphere and frame rotations the analysis needs, and the analysis: trim,
//! linearization, modes and simulation. The hand-written references the
//! kernels are tested against are not part of the library: they live with the
//! tests (crate `flightgen-tests`).
//!
//! Every convention (axes, angles, signs, units, array layouts) is written
//! down in `docs/conventions.md` of the repository.
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]

pub mod batch;
mod real;
pub use batch::{avx2_available, Lane, Lanes, Mask};
pub use real::Real;

#[rustfmt::skip]
pub mod generated;
pub mod layout;
#[cfg(feature = "all-kernels")]
mod layout_rules;

#[cfg(feature = "std")]
pub mod aircraft;
#[cfg(feature = "std")]
pub mod atmosphere;
#[cfg(feature = "std")]
pub mod control;
#[cfg(feature = "std")]
pub mod derivatives;
#[cfg(feature = "std")]
mod eigenvalues;
#[cfg(feature = "std")]
pub mod frames;
#[cfg(feature = "std")]
pub mod linearize;
#[cfg(feature = "std")]
pub mod modes;
#[cfg(feature = "std")]
pub mod nesc;
#[cfg(feature = "std")]
pub mod rigid_body;
#[cfg(feature = "std")]
pub mod simulate;
#[cfg(feature = "std")]
pub mod sparse;
#[cfg(feature = "std")]
pub mod sweep;
#[cfg(feature = "std")]
pub mod trim;
#[cfg(feature = "std")]
pub mod vehicle;
/// The nalgebra of the [`vehicle::Vehicle`] interface's matrices, for
/// crates that implement it (and for the macros that do, [`registry!`]).
#[cfg(feature = "std")]
pub use nalgebra;

// The README's Rust examples, compiled and run by `cargo test --doc`; only
// under doctest, so the crate's documentation does not carry the README.
#[cfg(all(doctest, feature = "std"))]
#[doc = include_str!("../../README.md")]
mod readme {}
