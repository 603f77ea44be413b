//! The 747 elevator doublet (`core/scenarios/b747-elevator-doublet.toml`):
//! the two integrators agree, a small doublet's nonlinear response stays
//! close to the linear model's, and a large one's does not (the point of
//! `flightgen simulate --linear`).

use std::path::{Path, PathBuf};

use flightgen::simulate::{simulate, Method, Options, Scenario, Simulation};

fn scenarios() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../core/scenarios")
}

const DOUBLET: &str = "b747-elevator-doublet.toml";
/// The shipped doublet's amplitude line, 1° of elevator.
const ONE_DEGREE: &str = "amplitude = 0.017453292519943295";

/// The shipped scenario with its doublet amplitude multiplied by `scale`.
fn doublet(scale: f64) -> Scenario {
    let path = scenarios().join(DOUBLET);
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.contains(ONE_DEGREE), "the shipped doublet is 1°");
    let text = text.replace(
        ONE_DEGREE,
        &format!("amplitude = {}", 1f64.to_radians() * scale),
    );
    Scenario::from_toml_str(&text, DOUBLET, &scenarios()).unwrap()
}

fn run(scenario: &Scenario, method: Method, linear: bool) -> Simulation {
    simulate(
        scenario,
        &Options {
            method: Some(method),
            linear,
            earth: None,
        },
    )
    .unwrap()
}

/// Longitudinal states compared below: u, w (m/s), q (rad/s), θ (rad).
const LONGITUDINAL: [(usize, &str); 4] = [(0, "u"), (2, "w"), (4, "q"), (7, "theta")];

#[test]
fn rk4_and_dopri5_agree() {
    let scenario = doublet(1.0);
    let (rk4, dopri5) = (
        run(&scenario, Method::Rk4, false),
        run(&scenario, Method::Dopri5, false),
    );
    assert_eq!(rk4.samples.len(), 601);
    assert_eq!(rk4.samples.len(), dopri5.samples.len());
    // RK4 at 10 ms on a short period of ωn ≈ 1 rad/s has a global error of
    // order (ωn h)⁴ ≈ 1e-8 relative; dopri5 holds 1e-9. Both are far below
    // 1e-6·max(1, |x|) in every state (SI units).
    let mut worst = 0.0_f64;
    for (a, b) in rk4.samples.iter().zip(&dopri5.samples) {
        for i in 0..12 {
            let error = (a.state[i] - b.state[i]).abs() / b.state[i].abs().max(1.0);
            worst = worst.max(error);
        }
    }
    eprintln!(
        "rk4 vs dopri5: worst {worst:.2e}; dopri5 {:?}",
        dopri5.stats
    );
    assert!(worst <= 1e-6, "rk4 and dopri5 differ by {worst:.3e}");
}

/// Largest |nonlinear − linear| relative to the largest |nonlinear − trim|,
/// over the run, for each longitudinal state.
fn linear_mismatch(simulation: &Simulation) -> Vec<(&'static str, f64)> {
    let trim = simulation
        .start
        .as_ref()
        .expect("a trim start")
        .state
        .clone();
    LONGITUDINAL
        .iter()
        .map(|&(i, name)| {
            let (mut peak, mut mismatch) = (0.0_f64, 0.0_f64);
            for s in &simulation.samples {
                let linear = s.linear.expect("linear columns");
                peak = peak.max((s.state[i] - trim[i]).abs());
                mismatch = mismatch.max((s.state[i] - linear[i]).abs());
            }
            (name, mismatch / peak)
        })
        .collect()
}

#[test]
fn small_doublet_stays_close_to_the_linear_model() {
    // A 1° doublet moves α by about half a degree and q by a few tenths of a
    // degree per second. w, q and θ then follow the linear model to 1% of
    // their excursion. u moves least (the doublet barely excites the
    // phugoid), and u = V cos α carries the second-order −V Δα²/2 directly,
    // so its relative mismatch is larger: 10%. (Measured: u 5.5%, w 0.11%,
    // q 0.07%, θ 0.22%.)
    let mismatch = linear_mismatch(&run(&doublet(1.0), Method::Dopri5, true));
    eprintln!("1° doublet: {mismatch:?}");
    for (name, ratio) in &mismatch {
        let tolerance = if *name == "u" { 0.10 } else { 0.01 };
        assert!(
            *ratio <= tolerance,
            "{name}: linear off by {:.2}% of the response",
            100.0 * ratio
        );
    }
}

#[test]
fn linear_model_error_is_second_order_in_the_amplitude() {
    // The linear model is the exact first-order expansion at the trim, so
    // |nonlinear − linear| is O(a²) while the response is O(a): halving the
    // doublet halves the relative mismatch of every state. Ratio 0.5 ± 0.05
    // (the O(a³) terms shift it by about 5% between 1° and 0.5°; measured
    // 0.49 to 0.52). A wrong Jacobian entry would leave a first-order error
    // and a ratio near 1.
    let full = linear_mismatch(&run(&doublet(1.0), Method::Dopri5, true));
    let half = linear_mismatch(&run(&doublet(0.5), Method::Dopri5, true));
    for ((name, full), (_, half)) in full.iter().zip(&half) {
        let ratio = half / full;
        assert!(
            (ratio - 0.5).abs() <= 0.05,
            "{name}: mismatch ratio {ratio:.3} between a 0.5° and a 1° doublet"
        );
    }
}

#[test]
fn large_doublet_departs_from_the_linear_model() {
    // 8° of elevator for 1 s each way: α swings by several degrees, where
    // u = V cos α, the quadratic drag polar and the dynamic pressure no
    // longer act linearly. Some state must be off by more than 20% of its
    // response. (Measured: u 64%; w, q, θ 0.5 to 1.8%.)
    let mismatch = linear_mismatch(&run(&doublet(8.0), Method::Dopri5, true));
    eprintln!("8° doublet: {mismatch:?}");
    let worst = mismatch.iter().map(|(_, r)| *r).fold(0.0, f64::max);
    assert!(worst > 0.2, "the linear model still fits: {mismatch:?}");
}

#[test]
fn linear_columns_start_at_the_same_state() {
    let simulation = run(&doublet(1.0), Method::Rk4, true);
    let first = &simulation.samples[0];
    assert_eq!(Some(first.state), first.linear);
    // Air data at t = 0 is the trim: V and h as requested, α as trimmed, β 0.
    let trim = simulation.start.as_ref().unwrap();
    let [v, alpha, beta, h] = first.air_data.unwrap();
    assert!((v - trim.request.speed).abs() < 1e-9);
    assert!((alpha - trim.alpha).abs() < 1e-12);
    assert!(beta.abs() < 1e-15);
    assert!((h - trim.request.altitude).abs() < 1e-9);
}

/// A 30° doublet on the 747 (elevator travel ±25°, trim near 0°): the
/// elevator is held at its limits during both halves and reported, never
/// exceeded; a 1° doublet saturates nothing.
#[test]
fn a_doublet_beyond_the_elevator_travel_is_clamped_and_reported() {
    assert!(run(&doublet(1.0), Method::Rk4, false)
        .saturations
        .is_empty());
    let run = run(&doublet(30.0), Method::Rk4, false);
    let aircraft =
        flightgen::aircraft::Aircraft::load(scenarios().join("../aircraft/b747.toml")).unwrap();
    let limit = aircraft.limits.elevator_max;
    let trim_elevator =
        run.start.as_ref().unwrap().controls[flightgen::layout::control_index::ELEVATOR];
    assert!(
        trim_elevator + 30f64.to_radians() > limit,
        "the doublet must exceed the travel"
    );
    let [saturation] = run.saturations.as_slice() else {
        panic!("one saturated control expected: {:?}", run.saturations)
    };
    assert_eq!(saturation.control, "elevator");
    // The doublet's first half runs from 1 s to 2 s, the second to 3 s;
    // both are beyond the ±25° travel.
    assert!((saturation.first_time - 1.0).abs() < 1e-9, "{saturation:?}");
    assert!((saturation.duration - 2.0).abs() < 1e-9, "{saturation:?}");
    // Both halves (trim ± 30°) pass a limit; the one further beyond it is
    // the worst command, held at that limit.
    let amplitude = 1f64.to_radians() * 30.0;
    let (up, down) = (trim_elevator + amplitude, trim_elevator - amplitude);
    let (worst, at) = if up - limit >= aircraft.limits.elevator_min - down {
        (up, limit)
    } else {
        (down, aircraft.limits.elevator_min)
    };
    assert_eq!(
        (saturation.worst_command, saturation.limit),
        (worst, at),
        "{saturation:?}"
    );
}
