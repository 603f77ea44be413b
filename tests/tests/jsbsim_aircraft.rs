//! The imported JSBSim aircraft that are vehicle kinds of this repository
//! (`jsbsim = "<slug>"` in derive/vehicles.toml, docs/jsbsim.md "As a
//! vehicle"), trimmed through the library's generated kernels and checked
//! against JSBSim's own trims at the same conditions: JSBSim's
//! `do_simple_trim` 0 at 45° N heading north, recorded from JSBSim 1.3.3 in
//! `tests/data/jsbsim/<slug>-trims.toml` by `scripts/import-jsbsim
//! --register` (derive/flightgen_derive/jsbsim/trims.py; derive's
//! test_jsbsim_trim.py holds the file to a fresh JSBSim).
//!
//! The same condition here is JSBSim's true airspeed, the altitude where the
//! US 1976 atmosphere has JSBSim's density, and JSBSim's effective gravity
//! as the kernels' `g`, level. The tolerances are the JSBSim issue's: α and
//! θ within 2e-4 rad, the elevator position within 2e-3 rad, the total
//! thrust within 1%; the thrust is the import's stated law, throttle × the
//! sum of the engines' `thrust_max_<i>` (docs/jsbsim.md, "approximated").

use std::fs;
use std::path::Path;

use flightgen::trim::steady::{trim_steady, SteadyRequest};
use flightgen::vehicle::{ControlRole, Model, Vehicle, VehicleVisitor};
use flightgen_tests::jsbsim_kinds::{registered, JsbsimKind};
use flightgen_tests::reference::atmosphere::standard_atmosphere;

const ANGLE_RAD: f64 = 2e-4;
const ELEVATOR_RAD: f64 = 2e-3;
const THRUST_RELATIVE: f64 = 0.01;

/// One of JSBSim's trims, as the check data records it (SI).
struct JsbsimTrim {
    speed: f64,
    density: f64,
    g: f64,
    alpha: f64,
    theta: f64,
    elevator: f64,
    thrust: f64,
}

fn trims(path: &Path) -> Vec<JsbsimTrim> {
    let text = fs::read_to_string(path).unwrap();
    let table: toml::Table = text
        .parse()
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let rows = table["trim"].as_array().expect("[[trim]]");
    rows.iter()
        .map(|row| {
            let value = |key: &str| {
                row[key]
                    .as_float()
                    .unwrap_or_else(|| panic!("{}: {key}", path.display()))
            };
            JsbsimTrim {
                speed: value("speed"),
                density: value("density"),
                g: value("g"),
                alpha: value("alpha"),
                theta: value("theta"),
                elevator: value("elevator"),
                thrust: value("thrust"),
            }
        })
        .collect()
}

/// The altitude (m) where the US 1976 atmosphere has `density` (kg/m³),
/// by bisection: density falls with altitude.
fn altitude_of_density(density: f64) -> f64 {
    let (mut low, mut high) = (-1_000.0_f64, 30_000.0_f64);
    for _ in 0..100 {
        let middle = 0.5 * (low + high);
        if standard_atmosphere(middle).density_kg_m3 > density {
            low = middle;
        } else {
            high = middle;
        }
    }
    0.5 * (low + high)
}

/// What flightgen's trim found: α, θ, elevator position (rad), thrust (N).
struct Trimmed(JsbsimTrim);

impl VehicleVisitor for Trimmed {
    type Output = [f64; 4];

    fn visit<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(self, vehicle: &V) -> [f64; 4] {
        let t = self.0;
        let request = SteadyRequest::straight(t.speed, altitude_of_density(t.density), 0.0);
        let point =
            trim_steady(vehicle, &request).unwrap_or_else(|e| panic!("{}: {e}", vehicle.name()));
        let thrust_max: f64 = vehicle
            .param_names()
            .iter()
            .zip(vehicle.params())
            .filter(|(name, _)| name.starts_with("thrust_max_"))
            .map(|(_, value)| value)
            .sum();
        let control = |role| point.controls[V::control(role)];
        [
            point.alpha,
            point.theta(),
            control(ControlRole::Elevator),
            control(ControlRole::Throttle) * thrust_max,
        ]
    }
}

#[test]
fn every_registered_jsbsim_aircraft_trims_as_jsbsim_does() {
    let registered = registered();
    assert!(!registered.is_empty(), "no tests/data/jsbsim/*-trims.toml");
    for JsbsimKind {
        trims: data,
        aircraft,
        ..
    } in registered
    {
        let file = fs::read_to_string(&aircraft)
            .unwrap_or_else(|e| panic!("{}: {e} (its kind's aircraft file)", aircraft.display()));
        for jsbsim in trims(&data) {
            // JSBSim's effective gravity as the kernels' g.
            let text = format!("{file}\n[parameters]\ng = {:?}\n", jsbsim.g);
            let label = aircraft.display().to_string();
            let Ok(Model::Vehicle(vehicle)) = Model::from_toml_str(&text, &label) else {
                panic!("{label} is not a vehicle");
            };
            let expected = [jsbsim.alpha, jsbsim.theta, jsbsim.elevator, jsbsim.thrust];
            let at = format!(
                "{label} at {} m/s, ρ {} kg/m³",
                jsbsim.speed, jsbsim.density
            );
            let found = vehicle.visit(Trimmed(jsbsim));
            let tolerances = [
                ANGLE_RAD,
                ANGLE_RAD,
                ELEVATOR_RAD,
                THRUST_RELATIVE * expected[3],
            ];
            for (((name, ours), theirs), tolerance) in ["α", "θ", "elevator", "thrust"]
                .iter()
                .zip(found)
                .zip(expected)
                .zip(tolerances)
            {
                assert!(
                    (ours - theirs).abs() <= tolerance,
                    "{at}: {name} {ours} against JSBSim's {theirs} (tolerance {tolerance})"
                );
            }
        }
    }
}
