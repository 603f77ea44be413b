//! `trim`, `linearize` and `modes` through the general steady-flight trim,
//! for any [`Vehicle`]: the F-16 always, a coefficient-form aircraft when a
//! turn or pull-up is asked for. Body axes; the first 12 states are the
//! shared ones, the F-16's engine power follows.

use std::fmt::Write;

use flightgen::derivatives::StateSpace;
use flightgen::linearize::{LATERAL_STATES, LONGITUDINAL_STATES};
use flightgen::trim::steady::{trim_steady, SteadyRequest, SteadyTrim};
use flightgen::vehicle::{ControlRole, Vehicle};
use nalgebra::SMatrix;
use serde_json::{json, Map, Value};

use crate::analysis::{condition_request, limits_envelope, print_warnings};
use crate::numbers::fixed;
use crate::report::{all_modes, matrix_rows, matrix_table, mode_name, Figures};
use crate::{ConditionArgs, Failure};

/// The request of the command line: the file's default condition with the
/// overrides, and the turn or pitch rate (deg/s on the command line).
fn request(default: &flightgen::aircraft::FlightCondition, args: &ConditionArgs) -> SteadyRequest {
    let base = condition_request(default, args);
    SteadyRequest {
        speed: base.speed,
        altitude: base.altitude,
        gamma: base.gamma,
        turn_rate: args.turn_rate.map_or(0.0, f64::to_radians),
        pitch_rate: args.pitch_rate.map_or(0.0, f64::to_radians),
    }
}

/// The trim of the command line's request, or the failure with its exit code.
pub fn trimmed<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    default: &flightgen::aircraft::FlightCondition,
    args: &ConditionArgs,
) -> Result<(SteadyTrim<NX, NU>, Vec<String>), Failure> {
    let request = request(default, args);
    let result = trim_steady(vehicle, &request);
    if let Err(error) = &result {
        if error.is_invalid_input() {
            return Err(Failure::Input(error.to_string()));
        }
    }
    let warnings = limits_envelope(vehicle.limits(), &args.aircraft, request.speed)?;
    print_warnings(&warnings);
    let point = result.map_err(|error| Failure::Analysis(error.to_string()))?;
    Ok((point, warnings))
}

/// A JSON key for a quantity `name` in `unit`: `elevator_rad`, `throttle`, `power_percent`.
fn keyed(name: &str, unit: &str) -> String {
    match unit {
        "rad" => format!("{name}_rad"),
        "rad/s" => format!("{name}_rad_s"),
        "%" => format!("{name}_percent"),
        _ => name.to_owned(),
    }
}

/// The trim's flat JSON fields (the keys of docs/cli.md "trim").
pub fn trim_fields<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    point: &SteadyTrim<NX, NU>,
) -> Map<String, Value> {
    let r = point.request;
    // p = −ψ̇ sin θ is −0 in straight flight; adding +0 prints it as 0.
    let [p, q, rr] = point.rates().map(|rate| rate + 0.0);
    let mut map = Map::new();
    let mut put = |key: String, value: Value| {
        map.insert(key, value);
    };
    put("speed_m_s".into(), json!(r.speed));
    put("altitude_m".into(), json!(r.altitude));
    put(
        "mach".into(),
        json!(vehicle.mach(&point.state, &point.controls)),
    );
    put("gamma_rad".into(), json!(r.gamma));
    put("turn_rate_rad_s".into(), json!(r.turn_rate));
    put("pitch_rate_rad_s".into(), json!(r.pitch_rate));
    put("alpha_rad".into(), json!(point.alpha));
    put("beta_rad".into(), json!(point.beta));
    put("theta_rad".into(), json!(point.theta()));
    put("phi_rad".into(), json!(point.phi()));
    put("p_rad_s".into(), json!(p));
    put("q_rad_s".into(), json!(q));
    put("r_rad_s".into(), json!(rr));
    for role in ControlRole::ALL {
        let i = V::control(role);
        put(
            keyed(role.name(), V::CONTROL_UNITS[i]),
            json!(point.controls[i]),
        );
    }
    for i in 12..NX {
        put(
            keyed(V::STATE_NAMES[i], V::STATE_UNITS[i]),
            json!(point.state[i]),
        );
    }
    put("residual".into(), json!(point.residual));
    put("iterations".into(), json!(point.iterations));
    map
}

fn header<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    title: &str,
    vehicle: &V,
    args: &ConditionArgs,
    point: &SteadyTrim<NX, NU>,
) -> String {
    let r = point.request;
    let mut text = format!("{title} {}\n", args.aircraft.display());
    let _ = writeln!(text, "  {:<20} {}", "aircraft", vehicle.name());
    let _ = writeln!(
        text,
        "  {:<20} V {} m/s, h {} m, M {}, γ {}°, ψ̇ {}°/s, q_pull {}°/s",
        "condition",
        fixed(r.speed, 3),
        fixed(r.altitude, 1),
        fixed(vehicle.mach(&point.state, &point.controls), 4),
        fixed(r.gamma.to_degrees(), 3),
        fixed(r.turn_rate.to_degrees(), 3),
        fixed(r.pitch_rate.to_degrees(), 3),
    );
    if !args.set.is_empty() {
        let _ = writeln!(text, "  {:<20} {}", "overridden", args.set.join(", "));
    }
    text
}

/// The trim's rows for the text output.
fn trim_rows<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    point: &SteadyTrim<NX, NU>,
) -> Vec<(String, String)> {
    let deg = |v: f64| format!("{}°", fixed(v.to_degrees(), 4));
    let deg_s = |v: f64| format!("{}°/s", fixed(v.to_degrees(), 4));
    let [p, q, r] = point.rates();
    let mut rows = vec![
        ("angle of attack α".to_owned(), deg(point.alpha)),
        ("sideslip β".to_owned(), deg(point.beta)),
        ("pitch θ".to_owned(), deg(point.theta())),
        ("bank φ".to_owned(), deg(point.phi())),
        (
            "rates p, q, r".to_owned(),
            format!("{}, {}, {}", deg_s(p), deg_s(q), deg_s(r)),
        ),
    ];
    for i in 0..NU {
        let value = if V::CONTROL_UNITS[i] == "rad" {
            deg(point.controls[i])
        } else {
            fixed(point.controls[i], 5)
        };
        rows.push((V::CONTROL_NAMES[i].to_owned(), value));
    }
    for i in 12..NX {
        rows.push((
            V::STATE_NAMES[i].to_owned(),
            format!("{} {}", fixed(point.state[i], 4), V::STATE_UNITS[i]),
        ));
    }
    rows.push(("residual".to_owned(), format!("{:.2e}", point.residual)));
    rows.push(("iterations".to_owned(), point.iterations.to_string()));
    rows
}

fn context_json<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    args: &ConditionArgs,
    point: &SteadyTrim<NX, NU>,
    warnings: &[String],
) -> Value {
    json!({
        "aircraft": vehicle.name(),
        "file": args.aircraft.display().to_string(),
        "set": args.set,
        "warnings": warnings,
        "trim": Value::Object(trim_fields(vehicle, point)),
    })
}

/// `flightgen trim` through the general trim.
pub fn trim<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    default: &flightgen::aircraft::FlightCondition,
    args: &ConditionArgs,
) -> Result<String, Failure> {
    let (point, warnings) = trimmed(vehicle, default, args)?;
    if args.json {
        let mut map = Map::new();
        map.insert("aircraft".into(), json!(vehicle.name()));
        map.insert("file".into(), json!(args.aircraft.display().to_string()));
        map.insert("set".into(), json!(args.set));
        map.extend(trim_fields(vehicle, &point));
        map.insert("warnings".into(), json!(warnings));
        return Ok(format!("{:#}\n", Value::Object(map)));
    }
    let mut text = header("Trim of", vehicle, args, &point);
    for (name, value) in trim_rows::<V, NX, NU>(&point) {
        let _ = writeln!(text, "  {name:<20} {value}");
    }
    Ok(text)
}

/// `flightgen linearize` through the general trim (body axes).
pub fn linearize<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    default: &flightgen::aircraft::FlightCondition,
    args: &ConditionArgs,
) -> Result<String, Failure> {
    let (point, warnings) = trimmed(vehicle, default, args)?;
    let (_, a, b) = vehicle.jacobians(&point.state, &point.controls);
    if a.iter().chain(b.iter()).any(|v| !v.is_finite()) {
        return Err(Failure::Analysis(
            "the linear model has a non-finite entry".to_owned(),
        ));
    }
    if args.json {
        let mut value = context_json(vehicle, args, &point, &warnings);
        value["axes"] = json!("body");
        value["states"] = json!(V::STATE_NAMES.to_vec());
        value["state_units"] = json!(V::STATE_UNITS.to_vec());
        value["inputs"] = json!(V::CONTROL_NAMES.to_vec());
        value["input_units"] = json!(V::CONTROL_UNITS.to_vec());
        value["layout"] = json!({
            "order": "row-major",
            "A": {"rows": "states (row i is the derivative of state i)", "columns": "states"},
            "B": {"rows": "states (row i is the derivative of state i)", "columns": "inputs"},
            "meaning": "A[i][j] = ∂ẋ_i/∂x_j, B[i][j] = ∂ẋ_i/∂u_j, in the units of states and inputs",
        });
        value["A"] = json!(matrix_rows(&a));
        value["B"] = json!(matrix_rows(&b));
        return Ok(format!("{value:#}\n"));
    }
    Ok(format!(
        "{}  {:<20} body; SI units, angles in rad; rows ẋ_i, columns x_j or u_j\n\n{}\n{}",
        header("Linear model of", vehicle, args, &point),
        "axes",
        matrix_table("A = ∂ẋ/∂x", &a, &V::STATE_NAMES, &V::STATE_NAMES),
        matrix_table("B = ∂ẋ/∂u", &b, &V::STATE_NAMES, &V::CONTROL_NAMES),
    ))
}

/// The 4×4 block of `a` on `states`.
fn block<const NX: usize>(a: &SMatrix<f64, NX, NX>, states: &[usize; 4]) -> StateSpace {
    StateSpace {
        a: SMatrix::from_fn(|i, j| a[(states[i], states[j])]),
        b: None,
    }
}

/// Largest entry of `a` coupling the longitudinal and lateral blocks.
fn coupling<const NX: usize>(a: &SMatrix<f64, NX, NX>) -> f64 {
    let mut largest = 0.0_f64;
    for &i in &LONGITUDINAL_STATES {
        for &j in &LATERAL_STATES {
            largest = largest.max(a[(i, j)].abs()).max(a[(j, i)].abs());
        }
    }
    largest
}

/// `flightgen modes` through the general trim: the five modes of the
/// (u, w, q, θ) and (v, p, r, φ) blocks of the body-axis A (their eigenvalues
/// are those of the stability-axis blocks: the change of axes is a similarity
/// within each block), and each extra state's own root. The F-16's power row
/// of A depends on the power alone (PDOT), so A is block-triangular and
/// ∂ṗower/∂power is an eigenvalue: the engine lag.
pub fn modes<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    default: &flightgen::aircraft::FlightCondition,
    args: &ConditionArgs,
) -> Result<String, Failure> {
    let (point, warnings) = trimmed(vehicle, default, args)?;
    let (_, a, _) = vehicle.jacobians(&point.state, &point.controls);
    let modes = all_modes(
        &block(&a, &LONGITUDINAL_STATES),
        Some(&block(&a, &LATERAL_STATES)),
    )?;
    let extra: Vec<(&str, f64)> = (12..NX)
        .filter(|&i| (0..NX).all(|j| j == i || a[(i, j)] == 0.0))
        .map(|i| (V::STATE_NAMES[i], a[(i, i)]))
        .collect();
    let coupled = coupling(&a);
    if args.json {
        let mut list: Vec<Value> = modes
            .iter()
            .map(|(m, states)| {
                let mut entry = Figures::of(m).json();
                entry.insert("name".to_owned(), json!(mode_name(m.kind)));
                entry.insert(
                    "shape".to_owned(),
                    json!({"states": states, "magnitude": m.shape.magnitude, "phase_deg": m.shape.phase_deg}),
                );
                Value::Object(entry)
            })
            .collect();
        for (state, root) in &extra {
            list.push(json!({
                "name": if *state == "power" { "engine".to_owned() } else { state.to_string() },
                "re": root, "im": 0.0, "oscillatory": false,
                "time_constant": (*root != 0.0).then(|| 1.0 / root.abs()),
                "state": state,
            }));
        }
        let mut value = context_json(vehicle, args, &point, &warnings);
        value["axes"] = json!("body-axis blocks (eigenvalues equal the stability-axis blocks')");
        value["block_coupling"] = json!(coupled);
        value["modes"] = json!(list);
        value["missing"] = json!([]);
        return Ok(format!("{value:#}\n"));
    }
    let mut text = header("Modes of", vehicle, args, &point);
    let _ = writeln!(
        text,
        "  {:<20} α {}°, β {}°, φ {}°",
        "trim",
        fixed(point.alpha.to_degrees(), 4),
        fixed(point.beta.to_degrees(), 4),
        fixed(point.phi().to_degrees(), 4)
    );
    let _ = writeln!(
        text,
        "  {:<20} the (u, w, q, θ) and (v, p, r, φ) blocks; largest entry coupling them {}",
        "from",
        crate::numbers::significant(coupled)
    );
    let _ = writeln!(
        text,
        "  {:<13} {:>24} {:>10} {:>7} {:>10} {:>7} {:>16}",
        "mode", "eigenvalue λ (1/s)", "ωn (rad/s)", "ζ", "period (s)", "τ (s)", "t½ or t2 (s)"
    );
    let dash = || "–".to_owned();
    for (m, _) in &modes {
        let f = Figures::of(m);
        let eigenvalue = if f.wn.is_some() {
            format!("{} ±{}i", fixed(f.re, 5), fixed(f.im, 5))
        } else {
            fixed(f.re, 5)
        };
        let amplitude = match m.amplitude_time {
            flightgen::modes::AmplitudeTime::Half(t) => format!("half in {t:.2}"),
            flightgen::modes::AmplitudeTime::Double(t) => format!("double in {t:.2}"),
            flightgen::modes::AmplitudeTime::Neutral => "neutral".to_string(),
        };
        let _ = writeln!(
            text,
            "  {:<13} {:>24} {:>10} {:>7} {:>10} {:>7} {:>16}",
            mode_name(m.kind),
            eigenvalue,
            f.wn.map_or_else(dash, |v| fixed(v, 5)),
            f.zeta.map_or_else(dash, |v| fixed(v, 4)),
            f.period.map_or_else(dash, |v| fixed(v, 2)),
            f.time_constant.map_or_else(dash, |v| fixed(v, 2)),
            amplitude
        );
    }
    for (state, root) in &extra {
        let name = if *state == "power" { "engine" } else { state };
        let tau = if *root != 0.0 {
            fixed(1.0 / root.abs(), 2)
        } else {
            dash()
        };
        let amplitude = if *root < 0.0 {
            format!("half in {:.2}", std::f64::consts::LN_2 / -root)
        } else {
            "neutral".to_owned()
        };
        let _ = writeln!(
            text,
            "  {:<13} {:>24} {:>10} {:>7} {:>10} {:>7} {:>16}",
            name,
            fixed(*root, 5),
            dash(),
            dash(),
            dash(),
            tau,
            amplitude
        );
    }
    Ok(text)
}
