//! Each subcommand's output, as a table for people or JSON for programs.
//! Every answer names the aircraft, the flight condition and the trim point
//! it was computed at.

use std::fmt::Write;

use flightgen::aircraft::Aircraft;
use flightgen::derivatives::StateSpace;
use flightgen::layout::{control_index, state_index, CONTROL_NAMES, STATE_NAMES};
use flightgen::linearize::Axes;
use flightgen::modes::{
    lateral_modes, longitudinal_modes, AmplitudeTime, LateralModes, LongitudinalModes, Mode,
    ModeKind, LATERAL_STATE_NAMES, LONGITUDINAL_STATE_NAMES,
};
use flightgen::trim::TrimPoint;
use serde_json::{json, Value};

use crate::analysis::{
    coefficient_aircraft, envelope, linearized, load, mach, subsystems, trimmed, Origin,
};
use crate::numbers::{fixed, matrix_entry, significant};
use crate::{AxesArg, ConditionArgs, Failure};

fn json_text(value: &Value) -> String {
    format!("{value:#}\n")
}

/// The options of the condition that came from the command line; the rest
/// are the file's.
fn given(args: &ConditionArgs) -> Vec<&'static str> {
    [
        ("speed", args.speed.is_some()),
        ("altitude", args.altitude.is_some()),
        ("gamma", args.gamma.is_some()),
    ]
    .into_iter()
    .filter_map(|(name, given)| given.then_some(name))
    .collect()
}

/// The condition a trim point was computed at, in words, and where each
/// value came from.
fn condition_text(aircraft: &Aircraft, args: &ConditionArgs, point: &TrimPoint) -> String {
    let request = point.request;
    let given = given(args);
    let source = match given.len() {
        0 => "the file's flight condition".to_owned(),
        3 => "all from the command line".to_owned(),
        _ => format!(
            "{} from the command line, the rest from the file",
            given.join(", ")
        ),
    };
    format!(
        "V {} m/s, h {} m, M {}, γ {}°  ({source})",
        fixed(request.speed, 3),
        fixed(request.altitude, 1),
        fixed(mach(aircraft, point), 4),
        fixed(request.gamma.to_degrees(), 3),
    )
}

fn trim_text(point: &TrimPoint) -> String {
    let deg = |v: f64| fixed(v.to_degrees(), 4);
    format!(
        "α {}°, θ {}°, δe {}°, δT {}",
        deg(point.alpha),
        deg(point.theta),
        deg(point.elevator),
        fixed(point.throttle, 4)
    )
}

/// The header of a table computed at a trim: the aircraft, the condition
/// and (`with_trim`) the trim point.
fn trim_header(
    title: &str,
    aircraft: &Aircraft,
    args: &ConditionArgs,
    point: &TrimPoint,
    with_trim: bool,
) -> String {
    // The file's name for the aircraft may mention the condition its data
    // came from; the condition line is the one computed here.
    let mut text = format!("{title} {}\n", args.aircraft.display());
    let _ = writeln!(text, "  {:<20} {}", "aircraft", aircraft.name);
    let _ = writeln!(
        text,
        "  {:<20} {}",
        "condition",
        condition_text(aircraft, args, point)
    );
    if with_trim {
        let _ = writeln!(text, "  {:<20} {}", "trim", trim_text(point));
    }
    text
}

/// The warnings of a trimmed request (outside an envelope the file allows
/// to be left), for the JSON; stderr has them already.
fn warnings(aircraft: &Aircraft, args: &ConditionArgs, point: &TrimPoint) -> Vec<String> {
    envelope(aircraft, &args.aircraft, &point.request).unwrap_or_default()
}

/// The condition and trim point as JSON, for `linearize` and `modes`.
fn trim_context_json(aircraft: &Aircraft, args: &ConditionArgs, point: &TrimPoint) -> Value {
    json!({
        "warnings": warnings(aircraft, args, point),
        "aircraft": aircraft.name,
        "file": args.aircraft.display().to_string(),
        "condition": {
            "speed_m_s": point.request.speed,
            "altitude_m": point.request.altitude,
            "mach": mach(aircraft, point),
            "gamma_rad": point.request.gamma,
            "from_command_line": given(args),
        },
        "trim": {
            "alpha_rad": point.alpha,
            "theta_rad": point.theta,
            "elevator_rad": point.elevator,
            "throttle": point.throttle,
            "residual": point.residual,
            "iterations": point.iterations,
        },
    })
}

/// Both F-16s always, and a coefficient-form aircraft in a turn or pull-up,
/// go through the general trim ([`crate::steady_report`]).
enum Route {
    Wingslevel(Box<Aircraft>),
    Steady(flightgen::vehicle::LoadedVehicle),
    /// A derivative table: `modes` only.
    Table,
}

fn route(args: &ConditionArgs) -> Result<Route, Failure> {
    use flightgen::aircraft::ModelFile;
    use flightgen::vehicle::{CoefficientVehicle, F16Vehicle, LoadedVehicle, NescF16Vehicle};
    match load(args)? {
        ModelFile::F16(aircraft) => Ok(Route::Steady(LoadedVehicle::F16(Box::new(
            F16Vehicle::new(aircraft),
        )))),
        ModelFile::NescF16(aircraft) => Ok(Route::Steady(LoadedVehicle::NescF16(Box::new(
            NescF16Vehicle::new(aircraft),
        )))),
        ModelFile::Coefficients(aircraft) if args.manoeuvre() => Ok(Route::Steady(
            LoadedVehicle::Coefficients(Box::new(CoefficientVehicle::new(aircraft))),
        )),
        ModelFile::Coefficients(aircraft) => Ok(Route::Wingslevel(Box::new(aircraft))),
        ModelFile::Derivatives(_) => Ok(Route::Table),
    }
}

/// Runs `$f` (a generic function of `steady_report`) on the loaded vehicle.
macro_rules! on_vehicle {
    ($vehicle:expr, $f:path, $args:expr) => {
        match &$vehicle {
            flightgen::vehicle::LoadedVehicle::F16(v) => {
                $f(v.as_ref(), &v.aircraft.flight_condition, $args)
            }
            flightgen::vehicle::LoadedVehicle::NescF16(v) => {
                $f(v.as_ref(), &v.aircraft.flight_condition, $args)
            }
            flightgen::vehicle::LoadedVehicle::Coefficients(v) => {
                $f(v.as_ref(), &v.aircraft.flight_condition, $args)
            }
        }
    };
}

/// `flightgen trim`.
pub fn trim(args: &ConditionArgs) -> Result<String, Failure> {
    let aircraft = match route(args)? {
        Route::Wingslevel(aircraft) => *aircraft,
        Route::Steady(vehicle) => return on_vehicle!(vehicle, crate::steady_report::trim, args),
        Route::Table => coefficient_aircraft(args)?,
    };
    let t = trimmed(&aircraft, args)?;
    if args.json {
        return Ok(json_text(&json!({
            "aircraft": aircraft.name,
            "file": args.aircraft.display().to_string(),
            "speed_m_s": t.request.speed,
            "altitude_m": t.request.altitude,
            "mach": mach(&aircraft, &t),
            "gamma_rad": t.request.gamma,
            "from_command_line": given(args),
            "set": args.set,
            "turn_rate_rad_s": 0.0,
            "pitch_rate_rad_s": 0.0,
            "alpha_rad": t.alpha,
            "beta_rad": 0.0,
            "theta_rad": t.theta,
            "phi_rad": t.state[state_index::PHI],
            "p_rad_s": t.state[state_index::P],
            "q_rad_s": t.state[state_index::Q],
            "r_rad_s": t.state[state_index::R],
            "elevator_rad": t.elevator,
            "aileron_rad": t.controls[control_index::AILERON],
            "rudder_rad": t.controls[control_index::RUDDER],
            "throttle": t.throttle,
            "residual": t.residual,
            "iterations": t.iterations,
            "warnings": warnings(&aircraft, args, &t),
        })));
    }
    let mut text = trim_header("Trim of", &aircraft, args, &t, false);
    let deg = |v: f64| format!("{}°", fixed(v.to_degrees(), 4));
    let rows = [
        ("angle of attack α", deg(t.alpha)),
        ("pitch θ", deg(t.theta)),
        ("elevator δe", deg(t.elevator)),
        ("throttle δT", fixed(t.throttle, 4)),
        (
            "residual",
            format!(
                "{:.2e} (largest of |u̇|, |ẇ| in m/s², |q̇| in rad/s²)",
                t.residual
            ),
        ),
        ("iterations", t.iterations.to_string()),
    ];
    for (name, value) in rows {
        let _ = writeln!(text, "  {name:<20} {value}");
    }
    Ok(text)
}

/// A matrix as JSON rows.
pub(crate) fn matrix_rows<const R: usize, const C: usize>(
    m: &nalgebra::SMatrix<f64, R, C>,
) -> Vec<Vec<f64>> {
    (0..R)
        .map(|i| (0..C).map(|j| m[(i, j)]).collect())
        .collect()
}

/// A matrix as a text table, rows named `<state>dot`, columns by `cols`.
pub(crate) fn matrix_table<const R: usize, const C: usize>(
    title: &str,
    m: &nalgebra::SMatrix<f64, R, C>,
    rows: &[&str],
    cols: &[&str],
) -> String {
    let mut text = format!("{title}\n{:>8}", "");
    for col in cols {
        let _ = write!(text, "{col:>12}");
    }
    text.push('\n');
    let scale = m.amax();
    for (i, row) in rows.iter().enumerate() {
        let _ = write!(text, "{:>8}", format!("{row}dot"));
        for j in 0..C {
            let _ = write!(text, "{:>12}", matrix_entry(m[(i, j)], scale));
        }
        text.push('\n');
    }
    text
}

/// `flightgen linearize`.
pub fn linearize(args: &ConditionArgs, axes: AxesArg) -> Result<String, Failure> {
    let aircraft = match route(args)? {
        Route::Wingslevel(aircraft) => *aircraft,
        Route::Steady(vehicle) => {
            if matches!(axes, AxesArg::Stability) {
                return Err(Failure::Input(format!(
                    "--axes stability is defined for wings-level trims of a coefficient-form aircraft; \
                     {} at this condition linearizes in body axes: use --axes body",
                    args.aircraft.display()
                )));
            }
            return on_vehicle!(vehicle, crate::steady_report::linearize, args);
        }
        Route::Table => coefficient_aircraft(args)?,
    };
    let axes = match axes {
        AxesArg::Body => Axes::Body,
        AxesArg::Stability => Axes::Stability,
    };
    let (point, model) = linearized(&aircraft, args, axes)?;
    let axes_name = match axes {
        Axes::Body => "body",
        Axes::Stability => "stability",
    };
    if args.json {
        use flightgen::generated::aircraft_xdot::{U_ROW_UNITS, X_ROW_UNITS};
        let mut value = trim_context_json(&aircraft, args, &point);
        value["axes"] = json!(axes_name);
        value["states"] = json!(STATE_NAMES);
        value["state_units"] = json!(X_ROW_UNITS);
        value["inputs"] = json!(CONTROL_NAMES);
        value["input_units"] = json!(U_ROW_UNITS);
        value["layout"] = json!({
            "order": "row-major",
            "A": {"rows": "states (row i is the derivative of state i)", "columns": "states"},
            "B": {"rows": "states (row i is the derivative of state i)", "columns": "inputs"},
            "meaning": "A[i][j] = ∂ẋ_i/∂x_j, B[i][j] = ∂ẋ_i/∂u_j, in the units of states and inputs",
        });
        value["A"] = json!(matrix_rows(&model.a));
        value["B"] = json!(matrix_rows(&model.b));
        return Ok(json_text(&value));
    }
    Ok(format!(
        "{}  {:<20} {axes_name}; SI units, angles in rad; rows ẋ_i, columns x_j or u_j\n\n{}\n{}",
        trim_header("Linear model of", &aircraft, args, &point, true),
        "axes",
        matrix_table("A = ∂ẋ/∂x", &model.a, &STATE_NAMES, &STATE_NAMES),
        matrix_table("B = ∂ẋ/∂u", &model.b, &STATE_NAMES, &CONTROL_NAMES),
    ))
}

pub(crate) fn mode_name(kind: ModeKind) -> &'static str {
    match kind {
        ModeKind::ShortPeriod => "short_period",
        ModeKind::Phugoid => "phugoid",
        ModeKind::RollSubsidence => "roll",
        ModeKind::Spiral => "spiral",
        ModeKind::DutchRoll => "dutch_roll",
    }
}

pub(crate) fn all_modes(
    longitudinal: &StateSpace,
    lateral: Option<&StateSpace>,
) -> Result<Vec<(Mode, [&'static str; 4])>, Failure> {
    let analysis = |e: flightgen::modes::ModesError| Failure::Analysis(e.to_string());
    let long = longitudinal_modes(&longitudinal.a).map_err(analysis)?;
    let lat = lateral
        .map(|lateral| lateral_modes(&lateral.a).map_err(analysis))
        .transpose()?;
    Ok(mode_list(&long, lat.as_ref()))
}

/// Every mode, in the order they are reported (short period, phugoid, roll,
/// spiral, Dutch roll), each with the names of its subsystem's states.
pub(crate) fn mode_list(
    long: &LongitudinalModes,
    lat: Option<&LateralModes>,
) -> Vec<(Mode, [&'static str; 4])> {
    let mut modes: Vec<(Mode, [&str; 4])> = long
        .short_period
        .modes()
        .iter()
        .chain(long.phugoid.modes())
        .map(|m| (*m, LONGITUDINAL_STATE_NAMES))
        .collect();
    if let Some(lat) = lat {
        modes.extend(
            [lat.roll_subsidence, lat.spiral]
                .iter()
                .chain(lat.dutch_roll.modes())
                .map(|m| (*m, LATERAL_STATE_NAMES)),
        );
    }
    modes
}

/// The figures of one mode, as printed and as exported. A real root has a
/// time constant instead of a natural frequency and damping ratio (which
/// would only be |λ| and ±1), and no period.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Figures {
    /// Re λ, 1/s.
    pub re: f64,
    /// |Im λ|, rad/s.
    pub im: f64,
    /// ωn = |λ|, rad/s: oscillatory modes only.
    pub wn: Option<f64>,
    /// ζ = −Re λ/|λ|: oscillatory modes only.
    pub zeta: Option<f64>,
    /// 2π/|Im λ|, s: oscillatory modes only.
    pub period: Option<f64>,
    /// τ = 1/|λ|, s: real roots only (none for λ = 0).
    pub time_constant: Option<f64>,
    /// ln 2/(−Re λ), s: stable modes.
    pub time_to_half: Option<f64>,
    /// ln 2/Re λ, s: unstable modes.
    pub time_to_double: Option<f64>,
}

impl Figures {
    pub(crate) fn of(mode: &Mode) -> Self {
        let oscillatory = mode.is_oscillatory();
        let (time_to_half, time_to_double) = match mode.amplitude_time {
            AmplitudeTime::Half(t) => (Some(t), None),
            AmplitudeTime::Double(t) => (None, Some(t)),
            AmplitudeTime::Neutral => (None, None),
        };
        Figures {
            re: mode.eigenvalue.re,
            im: mode.eigenvalue.im.abs(),
            wn: oscillatory.then_some(mode.natural_frequency),
            zeta: oscillatory.then_some(mode.damping_ratio),
            period: mode.period,
            time_constant: (!oscillatory && mode.natural_frequency > 0.0)
                .then(|| 1.0 / mode.natural_frequency),
            time_to_half,
            time_to_double,
        }
    }

    /// The JSON fields (null where a figure does not apply).
    pub(crate) fn json(&self) -> serde_json::Map<String, Value> {
        fields(json!({
            "re": self.re,
            "im": self.im,
            "oscillatory": self.wn.is_some(),
            "wn": self.wn,
            "zeta": self.zeta,
            "period": self.period,
            "time_constant": self.time_constant,
            "time_to_half": self.time_to_half,
            "time_to_double": self.time_to_double,
        }))
    }
}

/// The fields of a JSON object (none for any other value).
pub(crate) fn fields(value: Value) -> serde_json::Map<String, Value> {
    match value {
        Value::Object(map) => map,
        _ => serde_json::Map::new(),
    }
}

/// Modes a model cannot give, and why.
fn missing_modes(origin: &Origin, file: &str) -> Vec<(&'static str, String)> {
    match origin {
        Origin::Table(table) if table.lateral.is_none() => [
            ModeKind::RollSubsidence,
            ModeKind::Spiral,
            ModeKind::DutchRoll,
        ]
        .map(|kind| {
            (
                mode_name(kind),
                format!(
                    "{file} has no [lateral] section, and a derivative table gives only the modes of the parts it has"
                ),
            )
        })
        .to_vec(),
        _ => Vec::new(),
    }
}

/// `flightgen modes`.
pub fn modes(args: &ConditionArgs) -> Result<String, Failure> {
    if let Route::Steady(vehicle) = route(args)? {
        return on_vehicle!(vehicle, crate::steady_report::modes, args);
    }
    let (longitudinal, lateral, origin) = subsystems(args)?;
    let modes = all_modes(&longitudinal, lateral.as_ref())?;
    let file = args.aircraft.display().to_string();
    let missing = missing_modes(&origin, &file);
    if args.json {
        let list: Vec<Value> = modes
            .iter()
            .map(|(m, states)| {
                let mut entry = Figures::of(m).json();
                entry.insert("name".to_owned(), json!(mode_name(m.kind)));
                entry.insert(
                    "shape".to_owned(),
                    json!({
                        "states": states,
                        "magnitude": m.shape.magnitude,
                        "phase_deg": m.shape.phase_deg,
                    }),
                );
                Value::Object(entry)
            })
            .collect();
        let mut value = match &origin {
            Origin::Trim { aircraft, point } => trim_context_json(aircraft, args, point),
            Origin::Table(table) => json!({
                "aircraft": table.name,
                "file": file,
                "condition": {
                    "reference": "the derivative table's own (stability axes)",
                    "speed_m_s": table.condition.u0,
                    "density_kg_m3": table.condition.rho,
                    "theta0_rad": table.condition.theta0,
                },
                "trim": Value::Null,
                "warnings": [],
            }),
        };
        value["modes"] = json!(list);
        value["missing"] = missing
            .iter()
            .map(|(name, reason)| json!({"name": name, "reason": reason}))
            .collect();
        return Ok(json_text(&value));
    }
    let mut text = match &origin {
        Origin::Trim { aircraft, point } => {
            trim_header("Modes of", aircraft, args, point, true)
                + "  stability axes at the trim\n"
        }
        Origin::Table(table) => format!(
            "Modes of {file}\n  {:<20} {}\n  {:<20} its reference condition: u0 {} m/s, ρ {} kg/m³, θ0 {}° (stability axes)\n",
            "aircraft",
            table.name,
            "condition",
            fixed(table.condition.u0, 3),
            significant(table.condition.rho),
            fixed(table.condition.theta0.to_degrees(), 3),
        ),
    };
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
            AmplitudeTime::Half(t) => format!("half in {t:.2}"),
            AmplitudeTime::Double(t) => format!("double in {t:.2}"),
            AmplitudeTime::Neutral => "neutral".to_string(),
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
    // One line per reason: the modes it leaves out, then why.
    let mut reasons: Vec<&String> = missing.iter().map(|(_, reason)| reason).collect();
    reasons.dedup();
    for reason in reasons {
        let names: Vec<&str> = missing
            .iter()
            .filter(|(_, r)| r == reason)
            .map(|(name, _)| *name)
            .collect();
        let _ = writeln!(text, "  not computed: {}. {reason}", names.join(", "));
    }
    Ok(text)
}
