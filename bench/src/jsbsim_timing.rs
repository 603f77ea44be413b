//! The imported JSBSim aircraft beside JSBSim itself (`bench/python/jsbsim_bench.py`):
//! each registered kind's ẋ kernel at JSBSim's trim against one JSBSim
//! `run()` step there, and 60 s of flight from that trim with the controls
//! held, flightgen's RK4 at JSBSim's own step against JSBSim's run from
//! Python. The kinds are [`flightgen_tests::jsbsim_kinds::registered`]'s,
//! as for tests/tests/jsbsim_aircraft.rs.

use crate::harness::{self, Candidate, Plan};
use crate::repeat::with_spread;
use flightgen::simulate::{simulate, Options, Scenario};
use flightgen::trim::steady::{trim_steady, SteadyRequest};
use flightgen::vehicle::{Model, Vehicle, VehicleVisitor};
use flightgen_tests::jsbsim_kinds::{registered, JsbsimKind};
use serde_json::{json, Value};
use std::hint::black_box;
use std::path::Path;
use std::process::Command;

/// The aim (29, item 7): ẋ this many times faster than JSBSim's step.
pub const STEP_RATIO_TARGET: f64 = 100.0;
/// How far flightgen's trim α may be from JSBSim's for the two to be "the
/// same state", rad. The kinds' trim test holds them to 2e-4 with JSBSim's
/// density and effective gravity; here the altitude is JSBSim's own and g
/// the aircraft file's, and gravitation alone moves α by about 1e-4
/// (derive/flightgen_derive/jsbsim/trim_check.py).
const SAME_STATE_ALPHA_RAD: f64 = 1e-3;

fn run_jsbsim(python: &Path, root: &Path, quick: bool, slugs: &[&str]) -> Value {
    let output = root.join("target/bench/jsbsim-results.json");
    std::fs::create_dir_all(output.parent().unwrap()).unwrap();
    eprintln!("  JSBSim from Python ({})", python.display());
    let status = Command::new(python)
        .arg(root.join("bench/python/jsbsim_bench.py"))
        .arg(&output)
        .args(quick.then_some("--quick"))
        .args(slugs)
        .status()
        .expect("Python runs");
    assert!(status.success(), "bench/python/jsbsim_bench.py failed");
    serde_json::from_str(&std::fs::read_to_string(&output).unwrap()).unwrap()
}

/// Trims the vehicle at JSBSim's condition and times its ẋ there: (ns per
/// call, the trim's α).
struct TimeXdot {
    plan: Plan,
    speed: f64,
    altitude: f64,
}

impl VehicleVisitor for TimeXdot {
    type Output = (f64, f64);

    fn visit<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
        self,
        vehicle: &V,
    ) -> (f64, f64) {
        let request = SteadyRequest::straight(self.speed, self.altitude, 0.0);
        let point =
            trim_steady(vehicle, &request).unwrap_or_else(|e| panic!("{}: {e}", vehicle.name()));
        let (x, u) = (point.state, point.controls);
        let mut candidates = [Candidate {
            label: "flightgen",
            run: Box::new(|calls| {
                for _ in 0..calls {
                    black_box(vehicle.xdot(black_box(&x), black_box(&u)));
                }
            }),
        }];
        (harness::measure(self.plan, &mut candidates)[0], point.alpha)
    }
}

/// `seconds` (JSBSim's `run_seconds`) of flight from the trim, controls
/// held, RK4 at JSBSim's step.
fn hold_scenario(aircraft: &Path, jsbsim: &Value, seconds: f64) -> Scenario {
    let text = format!(
        "kind = \"scenario\"\nname = \"controls held at the trim\"\nduration = {seconds:?}\n\
         output_interval = 1.0\n[vehicle]\naircraft = {:?}\n\
         [initial]\ntrim = {{ speed = {:?}, altitude = {:?} }}\n\
         [integrator]\nmethod = \"rk4\"\nstep = {:?}\n",
        aircraft.file_name().unwrap().to_str().unwrap(),
        jsbsim["speed_m_s"].as_f64().unwrap(),
        jsbsim["altitude_m"].as_f64().unwrap(),
        jsbsim["dt_s"].as_f64().unwrap(),
    );
    Scenario::from_toml_str(
        &text,
        "the JSBSim bench's scenario",
        aircraft.parent().unwrap(),
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

fn time_aircraft(
    plan: Plan,
    kind: &JsbsimKind,
    quick: bool,
    jsbsim: &Value,
    seconds: f64,
) -> Value {
    let slug = &kind.slug;
    assert_eq!(
        jsbsim["slug"],
        slug.as_str(),
        "JSBSim's results in the kinds' order"
    );
    let Ok(Model::Vehicle(vehicle)) = Model::load(&kind.aircraft) else {
        panic!("{} is not a vehicle", kind.aircraft.display());
    };
    let (xdot_ns, alpha) = vehicle.visit(TimeXdot {
        plan,
        speed: jsbsim["speed_m_s"].as_f64().unwrap(),
        altitude: jsbsim["altitude_m"].as_f64().unwrap(),
    });
    let jsbsim_alpha = jsbsim["alpha_rad"].as_f64().unwrap();
    assert!(
        (alpha - jsbsim_alpha).abs() < SAME_STATE_ALPHA_RAD,
        "{slug}: flightgen's trim α {alpha} rad is not JSBSim's {jsbsim_alpha} rad"
    );
    let scenario = hold_scenario(&kind.aircraft, jsbsim, seconds);
    let (run_ns, run) = harness::once(if quick { 1 } else { 5 }, || {
        simulate(black_box(&scenario), &Options::default()).expect("the held trim flies")
    });
    let (step_ns, jsbsim_run_s) = (
        jsbsim["step_ns"].as_f64().unwrap(),
        jsbsim["run_s"].as_f64().unwrap(),
    );
    eprintln!("  timed JSBSim's {slug} and its kind");
    json!({
        "name": slug,
        "dt_s": jsbsim["dt_s"],
        "alpha_rad": {"flightgen": alpha, "jsbsim": jsbsim_alpha},
        "xdot_ns": xdot_ns,
        "jsbsim_step_ns": step_ns,
        "step_ratio": step_ns / xdot_ns,
        "run_steps": {"flightgen": run.stats.steps, "jsbsim": jsbsim["run_steps"]},
        "run_ms": {"flightgen": run_ns * 1e-6, "jsbsim": jsbsim_run_s * 1e3},
        "run_ratio": jsbsim_run_s * 1e9 / run_ns,
    })
}

/// The report's `jsbsim` entry.
pub fn time(plan: Plan, root: &Path, python: &Path, quick: bool) -> Value {
    let kinds = registered();
    let slugs: Vec<&str> = kinds.iter().map(|kind| kind.slug.as_str()).collect();
    let result = run_jsbsim(python, root, quick, &slugs);
    let seconds = result["run_seconds"].as_f64().unwrap();
    let aircraft: Vec<Value> = kinds
        .iter()
        .zip(result["aircraft"].as_array().unwrap())
        .map(|(kind, entry)| time_aircraft(plan, kind, quick, entry, seconds))
        .collect();
    json!({
        "run_seconds": seconds,
        "step_ratio_target": STEP_RATIO_TARGET,
        "aircraft": aircraft,
    })
}

/// The entry as lines for people.
pub fn print(entry: &Value, spread: &Value) {
    if entry.is_null() {
        return;
    }
    println!();
    println!(
        "JSBSim's aircraft at JSBSim's trim, controls held (aim: ẋ ≥ {STEP_RATIO_TARGET}× faster than one JSBSim step):"
    );
    for (k, a) in entry["aircraft"].as_array().unwrap().iter().enumerate() {
        let s = &spread["aircraft"][k];
        println!(
            "  {:<6} ẋ {} ns, JSBSim step {} ns: {}×; {} s in {} RK4 steps {} ms, JSBSim {} ms: {}×",
            a["name"].as_str().unwrap(),
            with_spread(&a["xdot_ns"], &s["xdot_ns"], 0),
            with_spread(&a["jsbsim_step_ns"], &s["jsbsim_step_ns"], 0),
            with_spread(&a["step_ratio"], &s["step_ratio"], 1),
            entry["run_seconds"],
            a["run_steps"]["flightgen"],
            with_spread(&a["run_ms"]["flightgen"], &s["run_ms"]["flightgen"], 1),
            with_spread(&a["run_ms"]["jsbsim"], &s["run_ms"]["jsbsim"], 1),
            with_spread(&a["run_ratio"], &s["run_ratio"], 1),
        );
    }
}
