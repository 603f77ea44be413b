//! `trim`, `linearize` and `modes` of any [`Vehicle`], through the one
//! steady-flight trim (straight, climbing, turning or pulling up). The first
//! 12 states are the shared ones; a vehicle's extra states (the F-16's
//! engine power) follow.

use std::fmt::Write;

use flightgen::aircraft::Outside;
use flightgen::linearize::{linearize_vehicle, Axes, LinearModel};
use flightgen::trim::steady::{
    trim_steady_beyond_limits, SteadyRequest, SteadyTrim, SteadyTrimError,
};
use flightgen::vehicle::{ControlRole, Vehicle};
use serde_json::{json, Map, Value};

use crate::analysis::{condition_request, limits_envelope, print_warnings};
use crate::numbers::fixed;
use crate::report::{all_modes, matrix_rows, matrix_table, mode_rows, modes_json};
use crate::{AxesArg, ConditionArgs, Failure, LimitsArg};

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

/// The trim of the command line's request with its warnings, or the
/// failure with its exit code. With `--limits warn` a trim beyond the
/// file's limits is returned, each exceeded limit a warning.
pub fn trimmed<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    args: &ConditionArgs,
) -> Result<(SteadyTrim<NX, NU>, Vec<String>), Failure> {
    let request = request(vehicle.flight_condition(), args);
    let warn = args.limits == Some(LimitsArg::Warn);
    let result = trim_steady_beyond_limits(vehicle, &request);
    if let Err(error) = &result {
        if error.is_invalid_input() {
            return Err(Failure::Input(error.to_string()));
        }
    }
    let policy = if warn {
        Outside::Warn
    } else {
        vehicle.limits().outside
    };
    let mut warnings = limits_envelope(vehicle.limits(), policy, &args.aircraft, request.speed)?;
    let no_trim = |error: SteadyTrimError| {
        let explained = vehicle.explain_no_trim(&request);
        Failure::Analysis(explained.unwrap_or_else(|| error.to_string()))
    };
    let (point, mut exceeded) = result.map_err(no_trim)?;
    if !warn && !exceeded.is_empty() {
        return Err(no_trim(exceeded.swap_remove(0)));
    }
    warnings.extend(
        exceeded
            .iter()
            .filter_map(SteadyTrimError::beyond_limit)
            .map(|limit| {
                format!(
            "{}: {limit}; computed anyway (`--limits warn`), but the model may not hold there",
            args.aircraft.display()
        )
            }),
    );
    print_warnings(&warnings);
    Ok((point, warnings))
}

/// The options of the condition that came from the command line; the rest
/// are the file's.
fn given(args: &ConditionArgs) -> Vec<&'static str> {
    [
        ("speed", args.speed.is_some()),
        ("altitude", args.altitude.is_some()),
        ("gamma", args.gamma.is_some()),
        ("turn_rate", args.turn_rate.is_some()),
        ("pitch_rate", args.pitch_rate.is_some()),
    ]
    .into_iter()
    .filter_map(|(name, given)| given.then_some(name))
    .collect()
}

/// Where the condition's values came from, in words.
fn condition_source(args: &ConditionArgs) -> String {
    let given = given(args);
    match given.len() {
        0 => "the file's flight condition".to_owned(),
        _ => format!(
            "{} from the command line, the rest from the file",
            given.join(", ")
        ),
    }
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
    warnings: &[String],
) -> String {
    let r = point.request;
    let mut text = format!("{title} {}\n", args.aircraft.display());
    let _ = writeln!(text, "  {:<20} {}", "aircraft", vehicle.name());
    let _ = writeln!(
        text,
        "  {:<20} V {} m/s, h {} m, M {}, γ {}°, ψ̇ {}°/s, q_pull {}°/s  ({})",
        "condition",
        fixed(r.speed, 3),
        fixed(r.altitude, 1),
        fixed(vehicle.mach(&point.state, &point.controls), 4),
        fixed(r.gamma.to_degrees(), 3),
        fixed(r.turn_rate.to_degrees(), 3),
        fixed(r.pitch_rate.to_degrees(), 3),
        condition_source(args),
    );
    if !args.set.is_empty() {
        let _ = writeln!(text, "  {:<20} {}", "overridden", args.set.join(", "));
    }
    for warning in warnings {
        let _ = writeln!(text, "  {:<20} {warning}", "warning");
    }
    text
}

/// The name a control goes by in the output: the role it plays (one name
/// per role for every vehicle), with the vehicle's own label beside it.
fn control_label<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(i: usize) -> String {
    match ControlRole::ALL
        .into_iter()
        .find(|&role| V::control(role) == i)
    {
        Some(role) if role.name() == V::CONTROL_NAMES[i] => role.name().to_owned(),
        Some(role) => format!("{} ({})", role.name(), V::CONTROL_NAMES[i]),
        None => V::CONTROL_NAMES[i].to_owned(),
    }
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
        rows.push((control_label::<V, NX, NU>(i), value));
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
    let r = point.request;
    json!({
        "aircraft": vehicle.name(),
        "file": args.aircraft.display().to_string(),
        "set": args.set,
        "warnings": warnings,
        "condition": {
            "speed_m_s": r.speed,
            "altitude_m": r.altitude,
            "mach": vehicle.mach(&point.state, &point.controls),
            "gamma_rad": r.gamma,
            "turn_rate_rad_s": r.turn_rate,
            "pitch_rate_rad_s": r.pitch_rate,
            "from_command_line": given(args),
        },
        "trim": Value::Object(trim_fields(vehicle, point)),
    })
}

/// `flightgen trim`.
pub fn trim<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    args: &ConditionArgs,
) -> Result<String, Failure> {
    let (point, warnings) = trimmed(vehicle, args)?;
    if args.json {
        let mut map = Map::new();
        map.insert("aircraft".into(), json!(vehicle.name()));
        map.insert("file".into(), json!(args.aircraft.display().to_string()));
        map.insert("set".into(), json!(args.set));
        map.insert("from_command_line".into(), json!(given(args)));
        map.extend(trim_fields(vehicle, &point));
        map.insert("warnings".into(), json!(warnings));
        return Ok(format!("{:#}\n", Value::Object(map)));
    }
    let mut text = header("Trim of", vehicle, args, &point, &warnings);
    for (name, value) in trim_rows::<V, NX, NU>(&point) {
        let _ = writeln!(text, "  {name:<20} {value}");
    }
    Ok(text)
}

/// The linear model at the trim, or the failure with its exit code (a
/// refused choice of axes is bad input).
fn linear_model<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    point: &SteadyTrim<NX, NU>,
    axes: Axes,
) -> Result<LinearModel<NX, NU>, Failure> {
    linearize_vehicle(vehicle, point, axes).map_err(|error| match error {
        flightgen::linearize::LinearizeError::StabilityAxesInTurn { .. } => {
            Failure::Input(error.to_string())
        }
        _ => Failure::Analysis(error.to_string()),
    })
}

fn axes_name(axes: Axes) -> &'static str {
    match axes {
        Axes::Body => "body",
        Axes::Stability => "stability",
    }
}

/// The trim row of `linearize` and `modes`: α, β, θ, φ and each control.
fn trim_line<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    point: &SteadyTrim<NX, NU>,
) -> String {
    let deg = |v: f64| fixed(v.to_degrees(), 4);
    let mut line = format!(
        "α {}°, β {}°, θ {}°, φ {}°",
        deg(point.alpha),
        deg(point.beta),
        deg(point.theta()),
        deg(point.phi())
    );
    for (i, value) in point.controls.iter().enumerate() {
        let value = if V::CONTROL_UNITS[i] == "rad" {
            format!("{}°", deg(*value))
        } else {
            fixed(*value, 4)
        };
        let _ = write!(line, ", {} {value}", control_label::<V, NX, NU>(i));
    }
    line
}

/// `flightgen linearize`.
pub fn linearize<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    args: &ConditionArgs,
    axes: AxesArg,
) -> Result<String, Failure> {
    let axes = match axes {
        AxesArg::Body => Axes::Body,
        AxesArg::Stability => Axes::Stability,
    };
    let (point, warnings) = trimmed(vehicle, args)?;
    let model = linear_model(vehicle, &point, axes)?;
    if args.json {
        let mut value = context_json(vehicle, args, &point, &warnings);
        value["axes"] = json!(axes_name(axes));
        value["states"] = json!(V::STATE_NAMES.to_vec());
        value["state_units"] = json!(V::STATE_UNITS.to_vec());
        value["inputs"] = json!(V::CONTROL_NAMES.to_vec());
        value["input_units"] = json!(V::CONTROL_UNITS.to_vec());
        value["layout"] = crate::report::layout_json();
        value["A"] = json!(matrix_rows(&model.a));
        value["B"] = json!(matrix_rows(&model.b));
        return Ok(format!("{value:#}\n"));
    }
    Ok(format!(
        "{}  {:<20} {}\n  {:<20} {}; SI units, angles in rad; rows ẋ_i, columns x_j or u_j\n\n{}\n{}",
        header("Linear model of", vehicle, args, &point, &warnings),
        "trim",
        trim_line::<V, NX, NU>(&point),
        "axes",
        axes_name(axes),
        matrix_table("A = ∂ẋ/∂x", &model.a, &V::STATE_NAMES, &V::STATE_NAMES),
        matrix_table("B = ∂ẋ/∂u", &model.b, &V::STATE_NAMES, &V::CONTROL_NAMES),
    ))
}

/// Each extra state's own root, where its row of A depends on it alone
/// (the F-16's power: A is then block-triangular and ∂ṗower/∂power is an
/// eigenvalue, the engine lag).
fn extra_roots<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    model: &LinearModel<NX, NU>,
) -> Vec<(&'static str, f64)> {
    (12..NX)
        .filter(|&i| (0..NX).all(|j| j == i || model.a[(i, j)] == 0.0))
        .map(|i| (V::STATE_NAMES[i], model.a[(i, i)]))
        .collect()
}

/// `flightgen modes`: the five modes of the longitudinal (u, w, q, θ) and
/// lateral (v, p, r, φ) blocks of A, in stability axes at a wings-level
/// trim and in body axes in a turn (the eigenvalues of each block are the
/// same in both: the change of axes is a similarity within it), and each
/// extra state's own root.
pub fn modes<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    args: &ConditionArgs,
) -> Result<String, Failure> {
    let (point, warnings) = trimmed(vehicle, args)?;
    let axes = if point.request.turn_rate == 0.0 && point.phi() == 0.0 {
        Axes::Stability
    } else {
        Axes::Body
    };
    let model = linear_model(vehicle, &point, axes)?;
    let modes = all_modes(&model.longitudinal(), Some(&model.lateral()))?;
    let extra = extra_roots::<V, NX, NU>(&model);
    if args.json {
        let mut list = modes_json(&modes);
        for (state, root) in &extra {
            list.push(json!({
                "name": extra_mode_name(state),
                "re": root, "im": 0.0, "oscillatory": false,
                "time_constant": (*root != 0.0).then(|| 1.0 / root.abs()),
                "state": state,
            }));
        }
        let mut value = context_json(vehicle, args, &point, &warnings);
        value["axes"] = json!(axes_name(axes));
        value["block_coupling"] = json!(model.coupling());
        value["modes"] = json!(list);
        value["missing"] = json!([]);
        return Ok(format!("{value:#}\n"));
    }
    let mut text = header("Modes of", vehicle, args, &point, &warnings);
    let _ = writeln!(text, "  {:<20} {}", "trim", trim_line::<V, NX, NU>(&point));
    let _ = writeln!(
        text,
        "  {:<20} the (u, w, q, θ) and (v, p, r, φ) blocks in {} axes; largest entry coupling them {}",
        "from",
        axes_name(axes),
        crate::numbers::significant(model.coupling())
    );
    mode_rows(&mut text, &modes);
    for (state, root) in &extra {
        extra_row(&mut text, extra_mode_name(state), *root);
    }
    Ok(text)
}

/// The name of an extra state's mode: the F-16's power is its engine.
fn extra_mode_name(state: &str) -> &str {
    if state == "power" {
        "engine"
    } else {
        state
    }
}

/// One row of the modes table for a real root that is not a flight mode.
fn extra_row(text: &mut String, name: &str, root: f64) {
    let dash = || "–".to_owned();
    let tau = if root != 0.0 {
        fixed(1.0 / root.abs(), 2)
    } else {
        dash()
    };
    let amplitude = if root < 0.0 {
        format!("half in {:.2}", std::f64::consts::LN_2 / -root)
    } else {
        "neutral".to_owned()
    };
    let _ = writeln!(
        text,
        "  {:<13} {:>24} {:>10} {:>7} {:>10} {:>7} {:>16}",
        name,
        fixed(root, 5),
        dash(),
        dash(),
        dash(),
        tau,
        amplitude
    );
}
