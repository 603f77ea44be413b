//! Hand-written references, written from the equations of the source text
//! (see `docs/conventions.md`), never from generated code. The tests compare the
//! generated kernels against these.

pub mod aircraft;
pub mod atmosphere;
pub mod rigid_body;
pub mod stability_derivatives;
