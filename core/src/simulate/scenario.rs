//! Scenario files: what to simulate, from where, with which inputs, for how
//! long, and how. TOML, SI units, angles in radians; documented field by
//! field in `docs/cli.md`.
//!
//! Errors use the model files' [`AircraftFileError`]: file, dotted field path
//! (array entries as `input[2].width`), line, what is wrong and the fix.

use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::de::{DeTable, DeValue};

use super::inputs::{InputShape, InputSignal};
use super::integrate::Integrator;
use crate::aircraft::toml_location::SourceFile;
use crate::aircraft::{
    validate, Aircraft, AircraftFileError, AircraftFileErrorKind as Kind, ModelFile,
};
// The state names are also the field names of `initial.state` and
// `initial.perturbation`; the input channels are the kernels' input names.
use crate::layout::{CONTROL_NAMES, FORCE_MOMENT_NAMES, STATE_NAMES};
use crate::trim::TrimRequest;

/// Largest |θ| (rad) the simulation accepts: 89.9°. The Euler kinematics
/// divide by cos θ, so nearer ±90° the attitude is meaningless.
pub const THETA_LIMIT_RAD: f64 = 89.9 * core::f64::consts::PI / 180.0;
/// Most output samples a scenario may ask for (keeps a mistyped interval
/// from filling the disk).
pub const MAX_SAMPLES: usize = 10_000_000;

/// A rigid body with left/right symmetry and no aerodynamics: the
/// `rigid_body_xdot` kernel's parameters.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RigidBody {
    /// Mass m, kg.
    pub mass: f64,
    /// Gravitational acceleration, m/s² (0 for no gravity).
    pub g: f64,
    /// Ix = ∫(y² + z²) dm, body axes, kg·m².
    pub ix: f64,
    /// Iy, kg·m².
    pub iy: f64,
    /// Iz, kg·m².
    pub iz: f64,
    /// Ixz = ∫ x z dm (positive integral), kg·m².
    pub ixz: f64,
}

impl RigidBody {
    /// The kernel's parameter array (m, g, Ix, Iy, Iz, Ixz).
    pub fn params(&self) -> [f64; 6] {
        [self.mass, self.g, self.ix, self.iy, self.iz, self.ixz]
    }
}

/// What is simulated.
#[derive(Clone, Debug, PartialEq)]
pub enum Vehicle {
    /// A coefficient-form aircraft file.
    Aircraft {
        /// The file's path (resolved against the scenario file's directory).
        path: PathBuf,
        /// The loaded aircraft.
        aircraft: Box<Aircraft>,
    },
    /// A rigid body without aerodynamics.
    RigidBody(RigidBody),
}

/// Where the simulation starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InitialState {
    /// An explicit state (kernel order, SI, rad).
    State([f64; 12]),
    /// The aircraft's trim at `request`, plus `perturbation` (added to the
    /// trim state, kernel order).
    Trim {
        /// The flight condition to trim at.
        request: TrimRequest,
        /// Added to the trim state.
        perturbation: [f64; 12],
    },
}

/// The integration method a scenario names, or the command line chooses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Fixed-step classical Runge–Kutta; needs `integrator.step`.
    Rk4,
    /// Adaptive Dormand–Prince 5(4); needs `integrator.rtol` and `integrator.atol`.
    Dopri5,
}

/// A parsed and validated scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The scenario's file label (path).
    pub file: String,
    /// Human-readable name.
    pub name: String,
    /// The vehicle.
    pub vehicle: Vehicle,
    /// The initial condition.
    pub initial: InitialState,
    /// Control (aircraft) or force/moment (rigid body) inputs, added on top of
    /// the trim controls (trim start) or on zero (explicit start).
    pub inputs: Vec<InputSignal>,
    /// Length of the run, s.
    pub duration: f64,
    /// Time between output samples, s; `duration` is a whole number of them.
    pub output_interval: f64,
    /// The method `integrator.method` names.
    pub method: Method,
    rk4: Result<Integrator, AircraftFileError>,
    dopri5: Result<Integrator, AircraftFileError>,
}

impl Scenario {
    /// Reads, parses and validates a scenario file. A vehicle's aircraft file
    /// is found relative to the scenario file's directory.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, AircraftFileError> {
        let path = path.as_ref();
        let (text, label) = crate::aircraft::load::read(path)?;
        let directory = path.parent().unwrap_or(Path::new(""));
        Self::from_toml_str(&text, &label, directory)
    }

    /// Parses and validates scenario text; `file_label` names it in errors and
    /// `directory` is where a relative `vehicle.aircraft` path starts.
    pub fn from_toml_str(
        text: &str,
        file_label: &str,
        directory: &Path,
    ) -> Result<Self, AircraftFileError> {
        let source = SourceFile {
            text,
            label: file_label,
        };
        let locate = Locator { text, file_label };
        check_kind(&source, &locate)?;
        let file: ScenarioFile = toml::from_str(text).map_err(|e| source.toml_error(&e))?;
        build(file, &source, &locate, directory)
    }

    /// The integrator for `method` (the file's own, or a command-line
    /// override), or an error naming the field the file lacks for it.
    pub fn integrator(&self, method: Method) -> Result<Integrator, AircraftFileError> {
        match method {
            Method::Rk4 => self.rk4.clone(),
            Method::Dopri5 => self.dopri5.clone(),
        }
    }

    /// Number of output samples, including t = 0 and t = duration.
    pub fn sample_count(&self) -> usize {
        (self.duration / self.output_interval).round() as usize + 1
    }
}

// ---------------------------------------------------------------------------
// The raw file.

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
    #[allow(dead_code)] // Checked by `check_kind`; here for deny_unknown_fields.
    kind: String,
    name: String,
    duration: f64,
    output_interval: f64,
    vehicle: VehicleSection,
    initial: InitialSection,
    integrator: IntegratorSection,
    #[serde(default)]
    input: Vec<InputSection>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct VehicleSection {
    #[serde(default)]
    aircraft: Option<String>,
    #[serde(default)]
    rigid_body: Option<RigidBody>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct InitialSection {
    #[serde(default)]
    state: Option<FullState>,
    #[serde(default)]
    trim: Option<TrimSection>,
    #[serde(default)]
    perturbation: Option<PartialState>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FullState {
    u: f64,
    v: f64,
    w: f64,
    p: f64,
    q: f64,
    r: f64,
    phi: f64,
    theta: f64,
    psi: f64,
    x_n: f64,
    y_e: f64,
    z_d: f64,
}

impl FullState {
    fn array(&self) -> [f64; 12] {
        [
            self.u, self.v, self.w, self.p, self.q, self.r, self.phi, self.theta, self.psi,
            self.x_n, self.y_e, self.z_d,
        ]
    }
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct PartialState {
    u: Option<f64>,
    v: Option<f64>,
    w: Option<f64>,
    p: Option<f64>,
    q: Option<f64>,
    r: Option<f64>,
    phi: Option<f64>,
    theta: Option<f64>,
    psi: Option<f64>,
    x_n: Option<f64>,
    y_e: Option<f64>,
    z_d: Option<f64>,
}

impl PartialState {
    fn array(&self) -> [f64; 12] {
        [
            self.u, self.v, self.w, self.p, self.q, self.r, self.phi, self.theta, self.psi,
            self.x_n, self.y_e, self.z_d,
        ]
        .map(|value| value.unwrap_or(0.0))
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TrimSection {
    #[serde(default)]
    speed: Option<f64>,
    #[serde(default)]
    altitude: Option<f64>,
    #[serde(default)]
    gamma: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct IntegratorSection {
    method: Method,
    #[serde(default)]
    step: Option<f64>,
    #[serde(default)]
    rtol: Option<f64>,
    #[serde(default)]
    atol: Option<f64>,
}

#[derive(Clone, Copy, Deserialize)]
#[serde(rename_all = "lowercase")]
enum ShapeName {
    Constant,
    Step,
    Doublet,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct InputSection {
    channel: String,
    shape: ShapeName,
    amplitude: f64,
    #[serde(default)]
    start: Option<f64>,
    #[serde(default)]
    width: Option<f64>,
}

// ---------------------------------------------------------------------------
// Locating fields, including array entries (`input[2].width`).

struct Locator<'a> {
    text: &'a str,
    file_label: &'a str,
}

impl Locator<'_> {
    /// 1-based line of the value at `path`, or of the deepest part of it
    /// that exists.
    fn line_of(&self, path: &str) -> Option<usize> {
        let document = DeTable::parse(self.text).ok()?;
        let mut table: &DeTable<'_> = document.get_ref();
        let mut best = None;
        for part in path.split('.') {
            let (key, index) = match part.split_once('[') {
                Some((key, rest)) => (key, rest.trim_end_matches(']').parse::<usize>().ok()),
                None => (part, None),
            };
            let Some(mut value) = table.get(key) else {
                break;
            };
            best = Some(value.span().start);
            if let Some(index) = index {
                let Some(entry) = value.get_ref().get(index) else {
                    break;
                };
                value = entry;
                best = Some(value.span().start);
            }
            match value.get_ref() {
                DeValue::Table(inner) => table = inner,
                _ => break,
            }
        }
        let offset: usize = best?;
        Some(
            self.text[..offset.min(self.text.len())]
                .matches('\n')
                .count()
                + 1,
        )
    }

    fn error(
        &self,
        path: &str,
        kind: Kind,
        problem: impl Into<String>,
        fix: impl Into<String>,
    ) -> AircraftFileError {
        AircraftFileError {
            file: self.file_label.to_owned(),
            field: Some(path.to_owned()),
            line: self.line_of(path),
            kind,
            problem: problem.into(),
            fix: fix.into(),
        }
    }
}

// ---------------------------------------------------------------------------
// Validation.

fn check_kind(source: &SourceFile<'_>, locate: &Locator<'_>) -> Result<(), AircraftFileError> {
    let document = DeTable::parse(source.text).map_err(|e| source.toml_error(&e))?;
    let Some(kind) = document.get_ref().get("kind") else {
        return Err(AircraftFileError {
            file: source.label.to_owned(),
            field: Some("kind".to_owned()),
            line: None,
            kind: Kind::MissingField,
            problem: "required top-level field `kind` is missing".to_owned(),
            fix: "add `kind = \"scenario\"` as the first line".to_owned(),
        });
    };
    match kind.get_ref().as_str() {
        Some("scenario") => Ok(()),
        Some(model @ ("coefficients" | "derivatives")) => Err(locate.error(
            "kind",
            Kind::WrongFileKind,
            format!("this is a `{model}` model file, but a scenario file was expected"),
            "write a scenario file (`kind = \"scenario\"`) that names this file in `[vehicle] aircraft = \"...\"`",
        )),
        _ => Err(locate.error(
            "kind",
            Kind::InvalidValue,
            "`kind` must be \"scenario\"",
            "write `kind = \"scenario\"` (with quotes) as the first line",
        )),
    }
}

fn build(
    file: ScenarioFile,
    source: &SourceFile<'_>,
    locate: &Locator<'_>,
    directory: &Path,
) -> Result<Scenario, AircraftFileError> {
    // Times.
    for (path, value) in [
        ("duration", file.duration),
        ("output_interval", file.output_interval),
    ] {
        validate::finite(source, path, value)?;
        validate::positive(source, path, value, "s")?;
    }
    let intervals = file.duration / file.output_interval;
    if (intervals - intervals.round()).abs() > 1e-9 * intervals.max(1.0) {
        return Err(locate.error(
            "output_interval",
            Kind::InvalidValue,
            format!(
                "duration {} s is not a whole number of output intervals of {} s ({intervals:.6} of them)",
                file.duration, file.output_interval
            ),
            "choose an output_interval that divides the duration (e.g. 0.1 s for 30 s)",
        ));
    }
    if intervals.round() + 1.0 > MAX_SAMPLES as f64 {
        return Err(locate.error(
            "output_interval",
            Kind::InvalidValue,
            format!(
                "{} output samples are more than the {MAX_SAMPLES} allowed",
                intervals.round() + 1.0
            ),
            "use a longer output_interval or a shorter duration",
        ));
    }

    // Vehicle.
    let vehicle = match (&file.vehicle.aircraft, &file.vehicle.rigid_body) {
        (Some(relative), None) => {
            let path = directory.join(relative);
            match ModelFile::load(&path)? {
                ModelFile::Coefficients(aircraft) => Vehicle::Aircraft {
                    path,
                    aircraft: Box::new(aircraft),
                },
                ModelFile::Derivatives(_) => {
                    return Err(locate.error(
                        "vehicle.aircraft",
                        Kind::WrongFileKind,
                        format!("{} is a derivative table (a linear model), which cannot be simulated nonlinearly", path.display()),
                        "name a coefficient-form aircraft file (kind = \"coefficients\")",
                    ))
                }
            }
        }
        (None, Some(body)) => {
            let paths =
                ["mass", "g", "ix", "iy", "iz", "ixz"].map(|f| format!("vehicle.rigid_body.{f}"));
            for (path, value) in paths.iter().zip(body.params()) {
                validate::finite(source, path, value)?;
            }
            validate::positive(source, &paths[0], body.mass, "kg")?;
            validate::non_negative(source, &paths[1], body.g, "m/s²")?;
            validate::inertia(
                source,
                [&paths[2], &paths[3], &paths[4], &paths[5]],
                [body.ix, body.iy, body.iz, body.ixz],
            )?;
            Vehicle::RigidBody(*body)
        }
        (some_aircraft, _) => {
            let both = some_aircraft.is_some();
            return Err(locate.error(
                "vehicle",
                Kind::ExactlyOneOf,
                if both {
                    "[vehicle] gives both `aircraft` and `rigid_body`".to_owned()
                } else {
                    "[vehicle] gives neither `aircraft` nor `rigid_body`".to_owned()
                },
                "give exactly one: `aircraft = \"path/to/aircraft.toml\"` (relative to this file) or `rigid_body = { mass = …, g = …, ix = …, iy = …, iz = …, ixz = … }`",
            ));
        }
    };

    // Initial state.
    let initial = match (&file.initial.state, &file.initial.trim) {
        (Some(state), None) => {
            if file.initial.perturbation.is_some() {
                return Err(locate.error(
                    "initial.perturbation",
                    Kind::InvalidValue,
                    "a perturbation applies to a trim start, but this file gives an explicit `initial.state`",
                    "add the perturbation to `initial.state` itself, or start from `initial.trim`",
                ));
            }
            let state = state.array();
            for (name, value) in STATE_NAMES.iter().zip(state) {
                validate::finite(source, &format!("initial.state.{name}"), value)?;
            }
            theta_in_range(locate, "initial.state.theta", state[7])?;
            InitialState::State(state)
        }
        (None, Some(trim)) => {
            let Vehicle::Aircraft { aircraft, .. } = &vehicle else {
                return Err(locate.error(
                    "initial.trim",
                    Kind::InvalidValue,
                    "a rigid body has no aerodynamics and so no trim",
                    "start a rigid body from an explicit `initial.state = { u = …, …, z_d = … }`",
                ));
            };
            for (name, value) in [
                ("speed", trim.speed),
                ("altitude", trim.altitude),
                ("gamma", trim.gamma),
            ] {
                if let Some(value) = value {
                    validate::finite(source, &format!("initial.trim.{name}"), value)?;
                }
            }
            if let Some(speed) = trim.speed {
                validate::positive(source, "initial.trim.speed", speed, "m/s")?;
            }
            if let Some(gamma) = trim.gamma {
                validate::radians(source, "initial.trim.gamma", gamma)?;
            }
            let perturbation = file
                .initial
                .perturbation
                .as_ref()
                .map(PartialState::array)
                .unwrap_or_default();
            for (name, value) in STATE_NAMES.iter().zip(perturbation) {
                validate::finite(source, &format!("initial.perturbation.{name}"), value)?;
            }
            InitialState::Trim {
                request: trim_request(aircraft, trim),
                perturbation,
            }
        }
        (state, _) => {
            return Err(locate.error(
                "initial",
                Kind::ExactlyOneOf,
                if state.is_some() {
                    "[initial] gives both `state` and `trim`"
                } else {
                    "[initial] gives neither `state` nor `trim`"
                },
                "give exactly one: `state = { u = …, …, z_d = … }` (all 12 states, SI, rad) or `trim = {}` (the aircraft file's flight condition; may set speed, altitude, gamma) with an optional `perturbation`",
            ));
        }
    };

    // Inputs.
    let channels: &[&str] = match vehicle {
        Vehicle::Aircraft { .. } => &CONTROL_NAMES,
        Vehicle::RigidBody(_) => &FORCE_MOMENT_NAMES,
    };
    let mut inputs = Vec::with_capacity(file.input.len());
    for (i, input) in file.input.iter().enumerate() {
        inputs.push(input_signal(locate, i, input, channels, file.duration)?);
    }

    // Integrator.
    let integrator = &file.integrator;
    let section_line = locate.line_of("integrator");
    let missing = |field: &str, method: &str| AircraftFileError {
        file: locate.file_label.to_owned(),
        field: Some(format!("integrator.{field}")),
        line: section_line,
        kind: Kind::MissingField,
        problem: format!(
            "the {method} integrator needs `integrator.{field}`, which the file does not give"
        ),
        fix: match field {
            "step" => "add `step = 0.01` (s; at most output_interval) to [integrator]".to_owned(),
            _ => "add `rtol = 1e-9` and `atol = 1e-9` to [integrator]".to_owned(),
        },
    };
    if let Some(step) = integrator.step {
        validate::finite(source, "integrator.step", step)?;
        validate::positive(source, "integrator.step", step, "s")?;
        if step > file.output_interval {
            return Err(locate.error(
                "integrator.step",
                Kind::InvalidValue,
                format!(
                    "the RK4 step {step} s is longer than the output interval {} s",
                    file.output_interval
                ),
                "make the step at most the output interval (steps end on every output time anyway)",
            ));
        }
    }
    for (name, value) in [("rtol", integrator.rtol), ("atol", integrator.atol)] {
        if let Some(value) = value {
            validate::finite(source, &format!("integrator.{name}"), value)?;
            validate::positive(source, &format!("integrator.{name}"), value, "")?;
        }
    }
    if let Some(rtol) = integrator.rtol {
        // Below about 100 ulp no step can meet the tolerance.
        if rtol < 100.0 * f64::EPSILON {
            return Err(locate.error(
                "integrator.rtol",
                Kind::InvalidValue,
                format!(
                    "rtol = {rtol:e} is below what double precision can deliver (about 2.2e-14)"
                ),
                "use rtol ≥ 1e-13; 1e-9 to 1e-12 is plenty for flight dynamics",
            ));
        }
    }
    let rk4 = integrator
        .step
        .map(|step| Integrator::Rk4 { step })
        .ok_or_else(|| missing("step", "rk4"));
    let dopri5 = match (integrator.rtol, integrator.atol) {
        (Some(rtol), Some(atol)) => Ok(Integrator::Dopri5 { rtol, atol }),
        (None, _) => Err(missing("rtol", "dopri5")),
        (_, None) => Err(missing("atol", "dopri5")),
    };
    match integrator.method {
        Method::Rk4 => {
            rk4.clone()?;
        }
        Method::Dopri5 => {
            dopri5.clone()?;
        }
    }

    Ok(Scenario {
        file: locate.file_label.to_owned(),
        name: file.name,
        vehicle,
        initial,
        inputs,
        duration: file.duration,
        output_interval: file.output_interval,
        method: integrator.method,
        rk4,
        dopri5,
    })
}

fn theta_in_range(locate: &Locator<'_>, path: &str, theta: f64) -> Result<(), AircraftFileError> {
    if theta.abs() <= THETA_LIMIT_RAD {
        return Ok(());
    }
    Err(locate.error(
        path,
        Kind::InvalidValue,
        format!(
            "θ = {theta} rad ({:.3}°) is beyond ±89.9°, where the Euler angles are singular",
            theta.to_degrees()
        ),
        "give θ in radians, within ±1.5691 rad (±89.9°)",
    ))
}

/// The file's trim section over the aircraft's default condition. As on the
/// command line, a Mach-specified default keeps its Mach number at a new
/// altitude.
fn trim_request(aircraft: &Aircraft, trim: &TrimSection) -> TrimRequest {
    let default = aircraft.flight_condition;
    let altitude = trim.altitude.unwrap_or(default.altitude);
    let speed = match trim.speed {
        Some(speed) => speed,
        None => crate::aircraft::FlightCondition {
            altitude,
            ..default
        }
        .true_airspeed(),
    };
    TrimRequest {
        speed,
        altitude,
        gamma: trim.gamma.unwrap_or(default.gamma),
    }
}

fn input_signal(
    locate: &Locator<'_>,
    index: usize,
    input: &InputSection,
    channels: &[&str],
    duration: f64,
) -> Result<InputSignal, AircraftFileError> {
    let path = |field: &str| format!("input[{index}].{field}");
    let Some(channel) = channels.iter().position(|c| *c == input.channel) else {
        let vehicle = if channels.len() == 4 {
            "an aircraft"
        } else {
            "a rigid body"
        };
        return Err(locate.error(
            &path("channel"),
            Kind::InvalidValue,
            format!("`{}` is not an input channel of {vehicle}", input.channel),
            format!(
                "use one of {}",
                channels
                    .iter()
                    .map(|c| format!("\"{c}\""))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ));
    };
    let finite = |field: &str, value: f64| {
        if value.is_finite() {
            Ok(())
        } else {
            Err(locate.error(
                &path(field),
                Kind::NotFinite,
                format!("the value is {value}, but every number must be finite"),
                "replace it with a finite number",
            ))
        }
    };
    finite("amplitude", input.amplitude)?;
    let needs = |field: &str, value: Option<f64>, shape: &str| {
        value.ok_or_else(|| {
            locate.error(
                &path(field),
                Kind::MissingField,
                format!("a {shape} input needs `{field}` (s), which this entry does not give"),
                format!("add `{field} = …` (s) to this [[input]] entry"),
            )
        })
    };
    let forbids = |field: &str, value: Option<f64>, shape: &str| match value {
        Some(_) => Err(locate.error(
            &path(field),
            Kind::InvalidValue,
            format!("a {shape} input has no `{field}`"),
            format!("remove `{field}`, or change `shape`"),
        )),
        None => Ok(()),
    };
    let shape = match input.shape {
        ShapeName::Constant => {
            forbids("start", input.start, "constant")?;
            forbids("width", input.width, "constant")?;
            InputShape::Constant
        }
        ShapeName::Step => {
            forbids("width", input.width, "step")?;
            InputShape::Step {
                start: needs("start", input.start, "step")?,
            }
        }
        ShapeName::Doublet => InputShape::Doublet {
            start: needs("start", input.start, "doublet")?,
            width: needs("width", input.width, "doublet")?,
        },
    };
    if let InputShape::Step { start } | InputShape::Doublet { start, .. } = shape {
        finite("start", start)?;
        if !(0.0..duration).contains(&start) {
            return Err(locate.error(
                &path("start"),
                Kind::InvalidValue,
                format!("start = {start} s is outside the run (0 to {duration} s)"),
                "give a start time from 0 up to the duration, in seconds",
            ));
        }
    }
    if let InputShape::Doublet { width, .. } = shape {
        finite("width", width)?;
        if width <= 0.0 {
            return Err(locate.error(
                &path("width"),
                Kind::NotPositive,
                format!("must be greater than zero, but is {width}"),
                "give the length of each half of the doublet, in seconds",
            ));
        }
    }
    Ok(InputSignal {
        channel,
        shape,
        amplitude: input.amplitude,
    })
}
