//! Nonlinear MPC of the 747's pitch attitude on flightgen's generated
//! kernels and OpEn's PANOC, with no C compiler in the build
//! (docs/mpc.md).
//!
//! - [`problem`]: single shooting over a 2-s horizon on `aircraft_rk4_step`,
//!   the exact gradient by one backward sweep of `aircraft_rk4_step_vjp`;
//! - [`open`]: the thin adapter to OpEn's closures and one PANOC solve;
//! - [`closed_loop`]: the closed loop on the nonlinear model;
//! - [`plot`]: the closed-loop response as PNG and CSV.

pub mod closed_loop;
pub mod open;
pub mod plot;
pub mod problem;
