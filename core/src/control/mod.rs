//! A control law in the loop: a scenario's `[controller]` (docs/cli.md,
//! "`[controller]`").
//!
//! A law is a generated kernel from labelled inputs to labelled outputs in
//! SI, with its Jacobian: a DAVE-ML file flagged `law = true` in its
//! model.toml ([`LAWS`], docs/daveml.md "Control laws"). The scenario wires
//! each of the law's inputs to a quantity the run senses, to its value at the
//! start, to a control of the trim or to a number, each scaled and stepped at
//! scheduled times (a command), and each of the vehicle's controls it names
//! to an output of the law. The law runs continuously or at a sample period,
//! its outputs held between samples; the integrator splits its steps at the
//! sample and step times, so within a step the commands are constant.
//!
//! Only the generated kernels compute: the law's, and the Earth's
//! `earth_*_outputs` and `earth_*_sensed` for what the law senses.

mod controller;
mod law;
mod laws;
mod linear;
mod section;
mod sensed;

pub(crate) use controller::Scratch;
pub use controller::{Controller, Input, InputBase, Output, Reading, Step};
pub use law::{dense_jacobian, Law};
pub use laws::LAWS;
pub use linear::SensedGradient;
pub(crate) use section::{controller, ControllerSection};
pub use sensed::{Quantity, Senses, QUANTITIES};

/// The law named `name`.
pub fn law(name: &str) -> Option<&'static Law> {
    LAWS.iter().find(|law| law.name == name)
}
