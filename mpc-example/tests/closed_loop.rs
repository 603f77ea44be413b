//! The NMPC example: its gradient is the cost's, and in closed loop it
//! tracks a 3° pitch-attitude step within a stated error while every
//! applied control respects its position and rate limits.

use flightgen::trim::{trim, TrimRequest};
use flightgen_mpc_example::closed_loop::{b747, run, Scenario, ALTITUDE_M, SPEED_M_S};
use flightgen_mpc_example::problem::{Problem, INPUTS, STEP_S, VARIABLES};

/// After the command has stood this long, s…
const SETTLED_AFTER_S: f64 = 2.5;
/// …|θ − θ_command| stays within this, rad (0.05°; the run settles to a few
/// thousandths of a degree).
const TRACKING_ERROR_RAD: f64 = 0.05 * std::f64::consts::PI / 180.0;
/// Overshoot allowed above the command, rad (0.1°).
const OVERSHOOT_RAD: f64 = 0.1 * std::f64::consts::PI / 180.0;
/// Rounding allowed on a rate limit: PANOC projects onto the box exactly,
/// the limit itself is previous ± rate·h, rounded.
const RATE_ROUNDING: f64 = 1e-12;

#[test]
fn tracks_a_pitch_step_within_every_limit() {
    let aircraft = b747().expect("the shipped 747 loads");
    let scenario = Scenario {
        duration_s: 6.0,
        command_at_s: 0.5,
        ..Scenario::pitch_step(&aircraft)
    };
    let samples = run(&aircraft, &scenario).expect("the closed loop runs");
    let limits = scenario.limits;
    let mut at_rate_limit = [false; INPUTS];
    let mut previous = [samples[0].elevator_rad, samples[0].throttle];
    for s in &samples {
        let applied = [s.elevator_rad, s.throttle];
        for i in 0..INPUTS {
            assert!(
                limits.low[i] <= applied[i] && applied[i] <= limits.high[i],
                "t = {} s: input {i} = {} outside [{}, {}]",
                s.t_s,
                applied[i],
                limits.low[i],
                limits.high[i]
            );
            let reach = limits.rate[i] * STEP_S;
            let moved = (applied[i] - previous[i]).abs();
            assert!(
                moved <= reach * (1.0 + RATE_ROUNDING),
                "t = {} s: input {i} moved {moved} > {reach} in one period",
                s.t_s
            );
            at_rate_limit[i] |= moved >= reach * (1.0 - 1e-9);
        }
        previous = applied;
        let error = s.theta_rad - s.theta_ref_rad;
        assert!(
            error <= OVERSHOOT_RAD,
            "t = {} s: θ overshoots its command by {error} rad",
            s.t_s
        );
        if s.t_s >= scenario.command_at_s + SETTLED_AFTER_S {
            assert!(
                error.abs() <= TRACKING_ERROR_RAD,
                "t = {} s: |θ − θ_command| = {} rad",
                s.t_s,
                error.abs()
            );
        }
    }
    // The step is large enough that the elevator's rate limit binds.
    assert!(
        at_rate_limit[0],
        "the elevator never moved at its rate limit: the test does not exercise it"
    );
}

#[test]
fn gradient_is_the_central_difference_of_the_cost() {
    let aircraft = b747().expect("the shipped 747 loads");
    let scenario = Scenario::pitch_step(&aircraft);
    let request = TrimRequest {
        speed: SPEED_M_S,
        altitude: ALTITUDE_M,
        gamma: 0.0,
    };
    let point = trim(&aircraft, &request).expect("the 747 trims");
    let params = aircraft.params();
    let problem = Problem {
        params: &params,
        x0: point.state,
        held: point.controls,
        previous: [point.elevator, point.throttle],
        theta_ref: point.theta + scenario.command_rad,
        speed_ref: SPEED_M_S,
        weights: scenario.weights,
        limits: scenario.limits,
    };
    let mut rng = fastrand::Rng::with_seed(0x004D_5043);
    // Controls spread over a fifth of their ranges about the trim, moves
    // beyond their rate limits (so the penalty is in play).
    let w: Vec<f64> = (0..VARIABLES)
        .map(|j| {
            let i = j % INPUTS;
            let base = [point.elevator, point.throttle][i];
            base + 0.1 * limits_span(&scenario, i) * (2.0 * rng.f64() - 1.0)
        })
        .collect();
    let mut gradient = [0.0; VARIABLES];
    problem.gradient(&w, &mut gradient);
    for j in 0..VARIABLES {
        let h = f64::EPSILON.cbrt() * w[j].abs().max(1.0);
        let (mut plus, mut minus) = (w.clone(), w.clone());
        plus[j] += h;
        minus[j] -= h;
        let difference = (problem.cost(&plus) - problem.cost(&minus)) / (plus[j] - minus[j]);
        // Central differences: truncation and rounding of about 1e-9 of the
        // cost's scale; 1e-6 relative, as every finite-difference test here.
        let tolerance = 1e-6 * gradient[j].abs().max(problem.cost(&w)).max(1.0);
        assert!(
            (gradient[j] - difference).abs() <= tolerance,
            "∂J/∂w[{j}] = {}, central difference {difference}",
            gradient[j]
        );
    }
}

fn limits_span(scenario: &Scenario, i: usize) -> f64 {
    scenario.limits.high[i] - scenario.limits.low[i]
}
