//! Model files over WGS-84 (`[vehicle] aircraft = …`, `environment.earth =
//! "wgs84"`, `[initial.wings_level_trim]`): the 747 and the Stevens & Lewis
//! F-16 trimmed in the run by their `<prefix>_wgs84_trim` kernels and flown
//! for 60 s on the round-Earth kernels with their controls held
//! (core/scenarios/b747-wgs84-level.toml, f16-wgs84-level.toml).
//!
//! What holds them: the trim zeroes dV/dt, dv_D/dt and q̇ (to 1e-10); the
//! lateral axis is not trimmed, and what moves it is the horizontal Coriolis
//! acceleration of flight over the rotating Earth, a_c = 2 Ω |sin φ| V,
//! perpendicular to the path. Whatever of it the aircraft's response turns
//! into the vertical or along the path, altitude and speed cannot change
//! faster than it supplies (short of a mode amplifying it): |Δh| ≤ ½ a_c t²
//! and |ΔV| ≤ a_c t over the run, from the physics, not from a run's output.

use flightgen::simulate::{earth_output as y, simulate_earth, EarthSimulation, Options, Scenario};
use flightgen_tests::repo_root;

const EARTH_RATE: f64 = 7.292_115e-5;

fn run(name: &str) -> (Scenario, EarthSimulation) {
    let scenario = Scenario::load(repo_root().join("core/scenarios").join(name)).expect(name);
    let run = simulate_earth(&scenario, &Options::default()).expect("the run");
    (scenario, run)
}

/// The start is the trim asked for, and the run holds altitude and speed
/// within the Coriolis bounds above.
fn holds_altitude_and_speed(run: &EarthSimulation) {
    let trim = run.vehicle_trim.as_ref().expect("a model file's trim");
    assert!(trim.residual <= 1e-10, "{trim:?}");
    let first = &run.samples[0].outputs;
    let (h0, v0, lat) = (first[y::H], first[y::AIRSPEED], first[y::LAT]);
    let coriolis = 2.0 * EARTH_RATE * lat.sin().abs() * v0;
    for sample in &run.samples {
        let t = sample.t;
        let (h, v) = (sample.outputs[y::H], sample.outputs[y::AIRSPEED]);
        assert!(
            (h - h0).abs() <= 0.5 * coriolis * t * t,
            "{}: at t = {t} s, h = {h} m, from {h0} m (bound ½ a_c t², a_c = {coriolis} m/s²)",
            trim.vehicle
        );
        assert!(
            (v - v0).abs() <= coriolis * t,
            "{}: at t = {t} s, V = {v} m/s, from {v0} m/s (bound a_c t)",
            trim.vehicle
        );
    }
    assert_eq!(run.samples.last().unwrap().t, 60.0);
}

/// The run starts where the scenario asks: its altitude, and its airspeed
/// the Earth-relative speed (still air), to the geodetic conversion's and
/// the trim's rounding.
fn starts_at(run: &EarthSimulation, h: f64, v_n: f64, v_e: f64) {
    let first = &run.samples[0].outputs;
    assert!((first[y::H] - h).abs() < 1e-6, "h {}", first[y::H]);
    let speed = v_n.hypot(v_e);
    assert!(
        (first[y::AIRSPEED] - speed).abs() < 1e-9 * speed,
        "V {}",
        first[y::AIRSPEED]
    );
}

#[test]
fn the_747_trimmed_over_wgs84_holds_altitude_and_speed_for_60_s() {
    let (_, run) = run("b747-wgs84-level.toml");
    starts_at(
        &run,
        12_192.0,
        166.877_200_360_025_22,
        166.877_200_360_025_22,
    );
    holds_altitude_and_speed(&run);
    let trim = run.vehicle_trim.as_ref().unwrap();
    // Aileron and rudder held at zero, throttle and elevator inside travel.
    let control = |name: &str| trim.controls.iter().find(|(n, _)| *n == name).unwrap().1;
    assert_eq!((control("da"), control("dr")), (0.0, 0.0));
    assert!((0.0..=1.0).contains(&control("dt")), "{trim:?}");
    assert!(trim.own_states.is_empty());
}

#[test]
fn the_f16_trimmed_over_wgs84_holds_altitude_speed_and_power_for_60_s() {
    let (_, run) = run("f16-wgs84-level.toml");
    starts_at(&run, 304.8, 108.194_125_746_641_16, 108.194_125_746_641_16);
    holds_altitude_and_speed(&run);
    let trim = run.vehicle_trim.as_ref().unwrap();
    assert_eq!(trim.own_states, ["power"]);
    // The engine sits where its lag holds it (ṗower = 0 at the trim's
    // throttle) and the throttle does not move: the power stays put, to
    // the rounding of 6000 RK4 steps.
    let p0 = trim.own_samples[0][0];
    assert!(p0 > 0.0 && p0 < 100.0, "power {p0} %");
    for power in &trim.own_samples {
        assert!(
            (power[0] - p0).abs() <= 1e-9 * p0,
            "power {} from {p0}",
            power[0]
        );
    }
    assert_eq!(trim.own_samples.len(), run.samples.len());
}

/// Over another round Earth the WGS-84 trim is refused, by name of the field.
#[test]
fn a_wings_level_trim_over_a_sphere_is_refused() {
    let scenario =
        Scenario::load(repo_root().join("core/scenarios/b747-wgs84-level.toml")).unwrap();
    let options = Options {
        earth: Some(flightgen::simulate::Earth::Sphere),
        ..Options::default()
    };
    let error = simulate_earth(&scenario, &options).unwrap_err().to_string();
    assert!(
        error.contains("environment.earth") && error.contains("WGS-84"),
        "{error}"
    );
}

/// A control law of one's own in the loop: the pitch-attitude hold of
/// derive/daveml/pitch-hold/ flies the 747 (core/scenarios/b747-pitch-hold.toml).
/// Before the command's step at 5 s it holds the trim (θ within 1e-6 rad of
/// its start: its pitch-rate feedback is relative to NED, zero in the trim);
/// 10 s after the +2° step θ has risen by at least 1.5° and never passes the
/// command by more than 0.1°. A proportional hold at fixed throttle, it
/// then sags as the climb bleeds the speed (1.4° at 60 s). With the elevator
/// held at its trim instead, θ stays within 0.01° of its start: the law flew.
#[test]
fn a_pitch_attitude_hold_of_ones_own_flies_the_747() {
    let (scenario, run) = run("b747-pitch-hold.toml");
    let controller = scenario.controller.as_ref().expect("a [controller]");
    assert_eq!(controller.law.name, "pitch_hold_law");
    let theta = |s: &flightgen::simulate::EarthSample| s.outputs[y::THETA];
    let start = theta(&run.samples[0]);
    let rise = |s: &flightgen::simulate::EarthSample| (theta(s) - start).to_degrees();
    for s in run.samples.iter().filter(|s| s.t <= 5.0) {
        assert!(
            rise(s).to_radians().abs() < 1e-6,
            "t = {}: θ moved {}° before the step",
            s.t,
            rise(s)
        );
    }
    let at_15 = run.samples.iter().find(|s| s.t == 15.0).expect("t = 15 s");
    assert!(rise(at_15) >= 1.5, "θ rose {}° by 15 s", rise(at_15));
    let highest = run
        .samples
        .iter()
        .map(rise)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(highest <= 2.1, "θ rose {highest}°, past its 2° command");
    let mut held = scenario.clone();
    held.controller = None;
    let open = simulate_earth(&held, &Options::default()).expect("the run");
    let drift = open
        .samples
        .iter()
        .map(|s| (theta(s) - start).to_degrees().abs())
        .fold(0.0, f64::max);
    assert!(drift < 0.01, "θ drifts {drift}° with the elevator held");
}

/// A sampled law holds its output from one sample to the next, whatever
/// else ends the integrator's segments: the pitch hold sampled every 0.3 s
/// (a period no output time falls on but every third second) flies the same
/// with samples every 0.1 s as every 1 s, to rounding.
#[test]
fn a_sampled_law_holds_its_output_between_samples_across_output_times() {
    let (mut scenario, _) = run("b747-pitch-hold.toml");
    scenario
        .controller
        .as_mut()
        .expect("a controller")
        .sample_period = 0.3;
    let coarse = simulate_earth(&scenario, &Options::default()).expect("the run");
    scenario.output_interval = 0.1;
    let fine = simulate_earth(&scenario, &Options::default()).expect("the run");
    assert_eq!(fine.samples.len(), 10 * (coarse.samples.len() - 1) + 1);
    for sample in &coarse.samples {
        let twin = fine
            .samples
            .iter()
            .find(|s| (s.t - sample.t).abs() < 1e-9)
            .expect("the same time");
        for (a, b) in sample.outputs.iter().zip(&twin.outputs) {
            assert!(
                (a - b).abs() <= 1e-9 * b.abs().max(1.0),
                "t = {}: {a} vs {b}",
                sample.t
            );
        }
    }
}

/// The bank-angle hold of derive/laws/bank_hold.py, a law written in CasADi
/// (core/scenarios/b747-bank-hold.toml), by its name in the registry of laws.
fn bank_hold_law() -> &'static flightgen::control::Law {
    flightgen::control::LAWS
        .iter()
        .find(|law| law.name == "bank_hold")
        .expect("bank_hold in flightgen::control::LAWS")
}

fn b747() -> flightgen::aircraft::Aircraft {
    use flightgen::aircraft::{shipped, Aircraft};
    Aircraft::from_toml_str(shipped::B747, "b747").expect("the 747")
}

/// The law's kernel is its equation (the hand-written reference of
/// tests/src/reference/bank_hold.rs) at 4000 random inputs, both surfaces
/// within their travel and at their stops: to 4 ulps of max(1, |y|), the
/// same few operations rounded in another order at most. Its Jacobian is the
/// reference's exactly (the gains, or zero at a stop: binary constants), and
/// central differences' to 1e-8 away from the stops (a piecewise-linear law:
/// only rounding, about ε·|y|/h ≈ 1e-10 at the step h ≈ 6e-6, enters them).
#[test]
fn the_casadi_bank_hold_is_its_equation_with_its_exact_jacobian() {
    use flightgen_tests::reference::bank_hold::{self as reference, Travel};
    let law = bank_hold_law();
    assert_eq!(
        law.inputs,
        [
            "bankAngle",
            "rollRate",
            "yawRate",
            "bankAngleCommand",
            "aileronTrim",
            "rudderTrim"
        ]
    );
    assert_eq!(
        law.input_units,
        ["rad", "rad/s", "rad/s", "rad", "rad", "rad"]
    );
    assert_eq!(law.outputs, ["aileronDeflection", "rudderDeflection"]);
    assert_eq!(law.output_units, ["rad", "rad"]);
    let limits = b747().limits;
    assert_eq!(
        (limits.aileron_min, limits.rudder_min),
        (-limits.aileron_max, -limits.rudder_max)
    );
    let travel = Travel {
        aileron: limits.aileron_max,
        rudder: limits.rudder_max,
    };
    let evaluate = |x: &[f64; 6]| {
        let mut y = [f64::NAN; 2];
        (law.evaluate)(x, &mut y);
        y
    };
    let mut rng = fastrand::Rng::with_seed(24);
    let (mut inside, mut stopped) = (0, 0);
    for _ in 0..4000 {
        let mut x = [0.0; 6];
        for (value, half) in x.iter_mut().zip([0.5, 0.3, 0.5, 0.5, 0.1, 0.1]) {
            *value = half * (2.0 * rng.f64() - 1.0);
        }
        let label = flightgen_tests::compare::vector_label(law.outputs);
        let expected = reference::outputs(&x, travel);
        flightgen_tests::compare::assert_close(
            "bank_hold",
            &evaluate(&x),
            &expected,
            4.0 * f64::EPSILON,
            &label,
        );
        let mut dy_dx = [f64::NAN; 12];
        (law.jacobian)(&x, &mut dy_dx);
        assert_eq!(dy_dx, reference::jacobian(&x, travel), "∂y/∂x at {x:?}");
        let margin = 1e-3;
        let clear = expected[0].abs() < travel.aileron - margin
            && expected[1].abs() < travel.rudder - margin;
        if expected[0].abs() == travel.aileron || expected[1].abs() == travel.rudder {
            stopped += 1;
        }
        if !clear {
            continue;
        }
        inside += 1;
        let column_major = flightgen_tests::finite_difference::jacobian(evaluate, &x, &[1.0; 6]);
        for (k, &fd) in column_major.iter().enumerate() {
            let (column, row) = (k / 2, k % 2);
            assert!(
                (dy_dx[row * 6 + column] - fd).abs() <= 1e-8,
                "∂y{row}/∂x{column} {} vs {fd}",
                dy_dx[row * 6 + column]
            );
        }
    }
    assert!(
        inside >= 400 && stopped >= 400,
        "{inside} points inside the travel, {stopped} at a stop"
    );
}

/// The 747's aileron that holds a steady turn, and the bank error a
/// proportional hold then keeps, from the sample's own motion: in a steady
/// turn the rolling and yawing moments vanish (ω̇ = 0; the inertial coupling
/// (Iy − Iz) q r left out is 2e2 N·m against the aileron's 3.5e6 N·m per rad),
/// so with the rates p̂, r̂ (stability axes, × b/2V, as the model's
/// aerodynamics take them) and the damper's rudder K_r r,
/// Clβ β + Clδa δa = −(Clp p̂ + Clr r̂ + Clδr δr) and the same with Cn: two
/// equations for β and δa. The law's δa = −K_φ (φ_cmd − φ) + K_p p (trim
/// δa = δr = 0) then leaves φ_cmd − φ = (K_p p − δa)/K_φ.
fn steady_turn_bank_error(aircraft: &flightgen::aircraft::Aircraft, outputs: &[f64]) -> f64 {
    use flightgen_tests::reference::bank_hold::{BANK_GAIN, ROLL_RATE_GAIN, YAW_RATE_GAIN};
    let (d, b) = (&aircraft.aero, aircraft.geometry.b_span);
    let (p, r) = (outputs[y::P_E], outputs[y::P_E + 2]);
    let (u, w) = (outputs[y::U_A], outputs[y::U_A + 2]);
    let (speed, alpha) = (outputs[y::AIRSPEED], w.atan2(u));
    let (p_hat, r_hat) = (
        (p * alpha.cos() + r * alpha.sin()) * b / (2.0 * speed),
        (r * alpha.cos() - p * alpha.sin()) * b / (2.0 * speed),
    );
    let rudder = YAW_RATE_GAIN * r;
    let roll = -(d.c_roll_p * p_hat + d.c_roll_r * r_hat + d.c_roll_dr * rudder);
    let yaw = -(d.c_n_p * p_hat + d.c_n_r * r_hat + d.c_n_dr * rudder);
    let aileron = (d.c_roll_beta * yaw - d.c_n_beta * roll)
        / (d.c_roll_beta * d.c_n_da - d.c_n_beta * d.c_roll_da);
    (ROLL_RATE_GAIN * p - aileron) / BANK_GAIN
}

/// A control law written in CasADi in the loop: the bank-angle hold with a
/// yaw damper of derive/laws/bank_hold.py flies the 747
/// (core/scenarios/b747-bank-hold.toml). Before the +10° step at 5 s it
/// holds the trim's wings level against the horizontal Coriolis acceleration
/// a_c = 2 Ω |sin φ_geo| V of the untrimmed lateral axis: |φ| ≤ a_c/g, the
/// bank that would balance all of it (0.12°). From 40 s on (the roll
/// loop's ζ ωn ≈ 0.43 /s has left e^−15 of the step), φ is where a
/// proportional hold settles:
/// short of the command by the steady turn's aileron over K_φ
/// ([`steady_turn_bank_error`]), which is under 1°, to 3e-4 rad: the moment
/// balance's neglected inertial coupling (2e2 N·m, 3e-5 rad of bank), the
/// Earth-relative rates used for the law's NED-relative ones (the transport
/// rate V/R ≈ 4e-5 rad/s, 4e-5 rad of bank) and what is left of the
/// Dutch roll and spiral, each well inside it. With aileron and rudder held
/// at their trim instead, φ stays within 0.1° of level: the law flew.
#[test]
fn a_casadi_bank_hold_flies_the_747_to_its_command() {
    let (scenario, run) = run("b747-bank-hold.toml");
    assert_eq!(
        scenario
            .controller
            .as_ref()
            .expect("a [controller]")
            .law
            .name,
        "bank_hold"
    );
    let command = 10f64.to_radians();
    let aircraft = b747();
    let first = &run.samples[0].outputs;
    let coriolis = 2.0 * EARTH_RATE * first[y::LAT].sin().abs() * first[y::AIRSPEED];
    const G: f64 = 9.80665;
    for s in &run.samples {
        let phi = s.outputs[y::PHI];
        if s.t <= 5.0 {
            assert!(
                phi.abs() <= coriolis / G,
                "t = {}: φ = {phi} rad before the step",
                s.t
            );
        } else if s.t >= 40.0 {
            let error = steady_turn_bank_error(&aircraft, &s.outputs);
            assert!(
                error.abs() < 1f64.to_radians(),
                "t = {}: a steady bank error of {error} rad",
                s.t
            );
            assert!(
                (command - phi - error).abs() <= 3e-4,
                "t = {}: φ = {}°, the command {}° less the steady error {}°",
                s.t,
                phi.to_degrees(),
                command.to_degrees(),
                error.to_degrees()
            );
        }
    }
    let mut held = scenario.clone();
    held.controller = None;
    let open = simulate_earth(&held, &Options::default()).expect("the run");
    let bank = open
        .samples
        .iter()
        .map(|s| s.outputs[y::PHI].abs())
        .fold(0.0, f64::max);
    assert!(
        bank < 0.1f64.to_radians(),
        "φ reaches {}° with aileron and rudder held",
        bank.to_degrees()
    );
}

/// The 747's sampled pitch-attitude hold (a kind whose force and moment
/// read the free air acceleration) linearized at its trim: A + B K is the
/// derivative of the run's rates (central differences); sampled ever
/// faster, the loop's roots `ln z / T` tend to those of the continuous law,
/// each within 1 % at T = 1 ms (a hold over T delays the law by about T/2,
/// which moves a root λ by about λ² T/2, under 0.2 % here); and the law
/// moves the short period (its fastest pair, −0.37 ± 0.88i 1/s open loop)
/// to a faster one.
#[test]
fn a_sampled_pitch_hold_linearizes_to_the_continuous_law_as_its_period_shrinks() {
    use flightgen_tests::closed_loop_check::assert_matches_differences;
    let path = repo_root().join("core/scenarios/b747-pitch-hold.toml");
    let mut scenario = Scenario::load(&path).expect("the scenario");
    let sampled = assert_matches_differences(&scenario);
    assert_eq!(sampled.sample_period, 0.02);
    let roots = |scenario: &Scenario, period: f64| {
        let mut scenario = scenario.clone();
        scenario.controller.as_mut().expect("a law").sample_period = period;
        flightgen::simulate::linearize_closed_loop(&scenario)
            .expect("the loop")
            .closed_eigenvalues()
    };
    let continuous = roots(&scenario, 0.0);
    for λ in roots(&scenario, 1e-3) {
        let nearest = continuous
            .iter()
            .map(|c| (c - λ).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest <= 0.01 * λ.norm() + 1e-6,
            "{λ} is {nearest} from the continuous roots {continuous:?}"
        );
    }
    let fastest_pair = |roots: &[nalgebra::Complex<f64>]| {
        roots
            .iter()
            .filter(|λ| λ.im > 0.0)
            .map(|λ| -λ.re)
            .fold(0.0, f64::max)
    };
    let open = sampled.open_eigenvalues();
    assert!(
        fastest_pair(&sampled.closed_eigenvalues()) > 2.0 * fastest_pair(&open),
        "closed {:?} open {open:?}",
        sampled.closed_eigenvalues()
    );
    scenario.controller = None;
    assert!(
        flightgen::simulate::linearize_closed_loop(&scenario).is_err(),
        "no law, no loop"
    );
}
