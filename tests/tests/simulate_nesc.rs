//! NESC atmospheric check case 2 (NASA TM-2015-218675), the tumbling brick
//! without damping, through `core/scenarios/nesc-case2-tumbling-brick.toml`:
//! the t = 1 s reference and the two invariants of torque-free motion over
//! all 30 s.
//!
//! The facts, copied from the check-case description (the project never
//! reads ../shared):
//! - brick: m = 0.155404754 slug; principal inertia Ixx, Iyy, Izz =
//!   0.00189422, 0.006211019, 0.007194665 slug·ft², no products; no
//!   aerodynamic forces or moments; free fall, so no gravity moment;
//! - start: φ = θ = ψ = 0, p, q, r = 10, 20, 30 deg/s, at rest, 30 s;
//! - reference at t = 1 s (rotating WGS-84 Earth, several NASA tools agreeing
//!   to about 1e-4): p, q, r = 4.2588, 23.1199, 28.3798 deg/s;
//!   ψ, θ, φ = 31.7765, 18.6894, 12.5900 deg;
//! - the rates do not depend on the Earth model; the Euler angles of a flat,
//!   non-rotating Earth differ from NASA's by about 0.003° at 1 s, growing to
//!   about 0.1° by 30 s;
//! - conserved: ½(Ix p² + Iy q² + Iz r²) and |(Ix p, Iy q, Iz r)|.

use std::path::PathBuf;

use flightgen::simulate::{simulate, Method, Options, Scenario, Vehicle};

const KILOGRAMS_PER_SLUG: f64 = 14.593902937;
const KG_M2_PER_SLUG_FT2: f64 = 1.3558179483;

fn scenario() -> Scenario {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../core/scenarios/nesc-case2-tumbling-brick.toml");
    Scenario::load(path).expect("the shipped scenario loads")
}

fn run(method: Method) -> flightgen::simulate::Simulation {
    simulate(
        &scenario(),
        &Options {
            method: Some(method),
            linear: false,
            earth: None,
        },
    )
    .expect("the brick tumbles for 30 s")
}

#[test]
fn scenario_holds_the_brick_in_si_units() {
    let Vehicle::RigidBody(body) = scenario().vehicle else {
        panic!("the brick is a rigid body")
    };
    let expected = [
        0.155404754 * KILOGRAMS_PER_SLUG,
        0.00189422 * KG_M2_PER_SLUG_FT2,
        0.006211019 * KG_M2_PER_SLUG_FT2,
        0.007194665 * KG_M2_PER_SLUG_FT2,
    ];
    for (value, expected) in [body.mass(), body.ix(), body.iy(), body.iz()]
        .iter()
        .zip(expected)
    {
        assert!(
            (value - expected).abs() <= 1e-15 * expected,
            "{value} vs {expected}"
        );
    }
    assert_eq!(body.ixz(), 0.0);
}

#[test]
fn samples_every_tenth_of_a_second_for_30_s() {
    let simulation = run(Method::Dopri5);
    assert_eq!(simulation.samples.len(), 301);
    for (k, sample) in simulation.samples.iter().enumerate() {
        assert!(
            (sample.t - 0.1 * k as f64).abs() < 1e-12,
            "sample {k} at {}",
            sample.t
        );
    }
}

/// p, q, r at t = 1 s, deg/s, and ψ, θ, φ, deg, from both integrators.
#[test]
fn matches_the_nasa_reference_at_one_second() {
    for method in [Method::Dopri5, Method::Rk4] {
        let simulation = run(method);
        let at_1s = &simulation.samples[10];
        assert!((at_1s.t - 1.0).abs() < 1e-12);
        let [p, q, r] = [3, 4, 5].map(|i| at_1s.state[i].to_degrees());
        let [phi, theta, psi] = [6, 7, 8].map(|i| at_1s.state[i].to_degrees());
        eprintln!(
            "{method:?}: p q r = {p:.6} {q:.6} {r:.6} deg/s; psi theta phi = {psi:.6} {theta:.6} {phi:.6} deg"
        );
        // The rates are independent of the Earth model: they must round to
        // the published four decimals (half a unit in the last place).
        for (value, reference) in [(p, 4.2588), (q, 23.1199), (r, 28.3798)] {
            assert!(
                (value - reference).abs() <= 0.5e-4,
                "{method:?}: rate {value:.6} deg/s vs {reference}"
            );
        }
        // The angles differ by the flat-vs-rotating-Earth frame, stated as
        // about 0.003° at 1 s. Bound: the NED frame turns at the Earth rate,
        // 7.292115e-5 rad/s = 0.004178°/s (the brick barely moves, so there is
        // no transport rate); an attitude error δ maps into ψ and φ with a
        // gain up to 1/cos θ = 1.056 at θ = 18.7°: 0.00441°, plus half a unit
        // of the published last digit, 0.00005°. Tolerance 0.0045°.
        for (value, reference) in [(psi, 31.7765), (theta, 18.6894), (phi, 12.5900)] {
            assert!(
                (value - reference).abs() <= 0.0045,
                "{method:?}: angle {value:.6}° vs {reference}°"
            );
        }
    }
}

/// ½ωᵀIω and |Iω| over all 30 s, relative to their initial values.
///
/// Tolerance 1e-11 for both integrators, and why: dopri5 holds each step's
/// local error below rtol = 1e-12 (the scenario's), and for this smooth,
/// bounded motion the accumulated drift stays within ten local tolerances.
/// RK4 with the file's 1 ms step has a local relative error of order
/// (ω h)⁵/120 ≈ 1e-18 (ω ≈ 0.65 rad/s), about 3e-14 after 30 000 steps.
/// (Measured: 1.5e-14 and 3.4e-14.) A wrong sign or inertia in the moment
/// equations breaks conservation at the 1e-3 level, far above this.
#[test]
fn kinetic_energy_and_angular_momentum_are_conserved() {
    let Vehicle::RigidBody(body) = scenario().vehicle else {
        unreachable!()
    };
    for method in [Method::Dopri5, Method::Rk4] {
        let simulation = run(method);
        let invariants = |s: &[f64; 12]| {
            let (hx, hy, hz) = (body.ix() * s[3], body.iy() * s[4], body.iz() * s[5]);
            (
                0.5 * (body.ix() * s[3] * s[3] + body.iy() * s[4] * s[4] + body.iz() * s[5] * s[5]),
                (hx * hx + hy * hy + hz * hz).sqrt(),
            )
        };
        let (energy0, momentum0) = invariants(&simulation.samples[0].state);
        let mut worst = (0.0_f64, 0.0_f64);
        for sample in &simulation.samples {
            let (energy, momentum) = invariants(&sample.state);
            worst.0 = worst.0.max((energy / energy0 - 1.0).abs());
            worst.1 = worst.1.max((momentum / momentum0 - 1.0).abs());
        }
        eprintln!(
            "{method:?}: worst relative drift: energy {:.2e}, |H| {:.2e}",
            worst.0, worst.1
        );
        assert!(worst.0 <= 1e-11, "{method:?}: energy drift {:.3e}", worst.0);
        assert!(
            worst.1 <= 1e-11,
            "{method:?}: momentum drift {:.3e}",
            worst.1
        );
    }
}

/// The heading passes 360° several times, so the wrapped output must jump
/// from near +180° to near −180°, and stay in (−180°, 180°].
#[test]
fn heading_is_wrapped_and_wraps_several_times() {
    let simulation = run(Method::Dopri5);
    let mut wraps = 0;
    for pair in simulation.samples.windows(2) {
        let (a, b) = (pair[0].state[8], pair[1].state[8]);
        assert!(b > -std::f64::consts::PI && b <= std::f64::consts::PI);
        if (b - a).abs() > std::f64::consts::PI {
            wraps += 1;
        }
    }
    assert!(wraps >= 2, "ψ wrapped {wraps} times");
}
