//! ẋ and the dense Jacobians of the rigid-body kernels at a few fixed points,
//! printed to 13 significant digits and kept as insta snapshots, so that any
//! change to the model's numbers shows up in review as a diff of named
//! values (a kernel-source snapshot shows *that* the code changed; this shows
//! *what* it now computes).
//!
//! The points are generic on purpose (no zero rates, bank or sideslip), so
//! that every structural non-zero is exercised and no printed value is the
//! rounding noise of a cancellation.

use flightgen::layout::{
    FORCE_MOMENT_NAMES, FULL_INERTIA_PARAM_NAMES, RIGID_BODY_PARAM_NAMES, STATE_NAMES,
};
use flightgen::rigid_body::{ForcesMoments, FullInertiaParams, Jacobians, RigidBodyParams, State};
use flightgen_tests::format;

/// A business jet with a sizeable Ixz (kg, m/s², kg·m²).
fn business_jet() -> RigidBodyParams {
    RigidBodyParams::new(9000.0, 9.80665, 2.3e4, 6.1e4, 7.9e4, 1.6e3).expect("plausible vehicle")
}

/// The same jet with a lopsided store: all three products of inertia.
fn asymmetric_jet() -> FullInertiaParams {
    FullInertiaParams::new(9000.0, 9.80665, 2.3e4, 6.1e4, 7.9e4, 900.0, -450.0, 1.6e3)
        .expect("plausible vehicle")
}

/// Cruise with small disturbances in every variable.
const CRUISE: ([f64; 12], [f64; 6]) = (
    [
        205.0, 3.5, 9.0, 0.02, -0.015, 0.03, 0.05, 0.045, 1.2, 1500.0, -800.0, -9000.0,
    ],
    [4.1e3, -900.0, -8.7e4, 1.2e3, -2.5e3, 800.0],
);

/// A 60° banked turn, pulling.
const BANKED_TURN: ([f64; 12], [f64; 6]) = (
    [
        150.0, -2.0, 12.0, 0.05, 0.11, 0.07, 1.05, 0.12, -2.3, -3.0e4, 1.2e4, -4000.0,
    ],
    [9.0e3, 1.5e3, -1.7e5, -4.0e3, 1.1e4, -2.2e3],
);

/// Tumbling steeply nose-up after a departure: large rates, θ = 75°.
const TUMBLE: ([f64; 12], [f64; 6]) = (
    [
        60.0, 25.0, -40.0, 2.5, -1.8, 3.2, -2.2, 1.309, 0.4, 200.0, 300.0, -1500.0,
    ],
    [-2.0e4, 6.0e3, 3.0e4, 2.0e4, -3.0e4, 1.5e4],
);

fn describe(
    params_names: &[&str],
    params: &[f64],
    (x, u): ([f64; 12], [f64; 6]),
    jacobians: &Jacobians,
) -> String {
    [
        format::vector("parameters", params_names, params),
        format::vector("state x", &STATE_NAMES, &x),
        format::vector("input u", &FORCE_MOMENT_NAMES, &u),
        format::vector("xdot", &STATE_NAMES, &jacobians.state_derivative.to_array()),
        format::matrix(
            "dxdot_dx (row / column)",
            &STATE_NAMES,
            &STATE_NAMES,
            jacobians.dxdot_dx.as_slice(),
        ),
        format::matrix(
            "dxdot_du (row / column)",
            &STATE_NAMES,
            &FORCE_MOMENT_NAMES,
            jacobians.dxdot_du.as_slice(),
        ),
    ]
    .join("\n")
}

fn symmetric(point: ([f64; 12], [f64; 6])) -> String {
    let params = business_jet();
    let jacobians = params.jacobians(&State::from(point.0), &ForcesMoments::from(point.1));
    describe(
        &RIGID_BODY_PARAM_NAMES,
        &params.to_array(),
        point,
        &jacobians,
    )
}

#[test]
fn rigid_body_at_cruise() {
    insta::assert_snapshot!(symmetric(CRUISE));
}

#[test]
fn rigid_body_in_a_banked_turn() {
    insta::assert_snapshot!(symmetric(BANKED_TURN));
}

#[test]
fn rigid_body_tumbling() {
    insta::assert_snapshot!(symmetric(TUMBLE));
}

#[test]
fn full_tensor_rigid_body_tumbling() {
    let params = asymmetric_jet();
    let jacobians = params.jacobians(&State::from(TUMBLE.0), &ForcesMoments::from(TUMBLE.1));
    insta::assert_snapshot!(describe(
        &FULL_INERTIA_PARAM_NAMES,
        &params.to_array(),
        TUMBLE,
        &jacobians
    ));
}
