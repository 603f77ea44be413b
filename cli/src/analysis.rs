//! Loading the model file and running the library's analysis on it.

use std::path::Path;

use flightgen::aircraft::{Aircraft, FlightCondition, Limits, ModelFile, Outside};
use flightgen::derivatives::StateSpace;
use flightgen::linearize::{try_linearize, Axes, Linearization};
use flightgen::trim::{trim, TrimPoint, TrimRequest};

use crate::{ConditionArgs, Failure};

/// The model file named on the command line, with its `--set` overrides.
pub fn load(args: &ConditionArgs) -> Result<ModelFile, Failure> {
    let mut model =
        ModelFile::load(&args.aircraft).map_err(|error| Failure::Input(error.to_string()))?;
    for assignment in &args.set {
        let names: &[&str] = match &model {
            ModelFile::Coefficients(_) => &flightgen::layout::AIRCRAFT_PARAM_NAMES,
            ModelFile::F16(_) => &flightgen::layout::F16_PARAM_NAMES,
            ModelFile::NescF16(_) => &flightgen::layout::NESC_F16_PARAM_NAMES,
            ModelFile::Derivatives(_) => {
                return Err(Failure::Input(format!(
                "--set {assignment}: {} is a derivative table, whose values cannot be overridden; \
                     edit the file or give a coefficient-form or F-16 file",
                args.aircraft.display()
            )))
            }
        };
        let bad = |why: String| {
            Failure::Input(format!(
                "--set {assignment}: {why}. The parameters of {} are (SI units): {}",
                args.aircraft.display(),
                names.join(", ")
            ))
        };
        let (name, value) = assignment
            .split_once('=')
            .ok_or_else(|| bad("write NAME=VALUE, e.g. --set xcg=0.30".to_owned()))?;
        let (name, value) = (name.trim(), value.trim());
        let value: f64 = value
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| bad(format!("`{value}` is not a finite number")))?;
        let known = match &mut model {
            ModelFile::Coefficients(aircraft) => aircraft.set_param(name, value),
            ModelFile::F16(aircraft) => aircraft.set_param(name, value),
            ModelFile::NescF16(aircraft) => aircraft.set_param(name, value),
            ModelFile::Derivatives(_) => None,
        };
        known.ok_or_else(|| bad(format!("`{name}` is not a parameter of this aircraft")))?;
    }
    Ok(model)
}

/// A coefficient-form aircraft, or an input error naming what was given.
pub fn coefficient_aircraft(args: &ConditionArgs) -> Result<Aircraft, Failure> {
    match load(args)? {
        ModelFile::Coefficients(aircraft) => Ok(aircraft),
        ModelFile::Derivatives(_) => Err(Failure::Input(format!(
            "{} is a derivative table (kind = \"derivatives\"); this command needs a \
             coefficient-form aircraft (kind = \"coefficients\"), the F-16 (kind = \"f16\") or \
             the NESC F-16 (kind = \"nesc-f16\"). `flightgen modes` takes all four.",
            args.aircraft.display()
        ))),
        ModelFile::F16(_) => Err(Failure::Input(format!(
            "{} is the F-16 (kind = \"f16\"), which this command does not take",
            args.aircraft.display()
        ))),
        ModelFile::NescF16(_) => Err(Failure::Input(format!(
            "{} is the NESC F-16 (kind = \"nesc-f16\"), which this command does not take",
            args.aircraft.display()
        ))),
    }
}

/// The file's default condition with the command line's overrides.
pub fn request(aircraft: &Aircraft, args: &ConditionArgs) -> TrimRequest {
    condition_request(&aircraft.flight_condition, args)
}

/// A file's default condition `default` with the command line's overrides.
pub fn condition_request(default: &FlightCondition, args: &ConditionArgs) -> TrimRequest {
    let default = *default;
    let altitude = args.altitude.unwrap_or(default.altitude);
    let speed = match (args.speed, args.altitude) {
        (Some(speed), _) => speed,
        // A Mach-specified default keeps its Mach number at a new altitude.
        (None, Some(_)) if default.mach.is_some() && default.speed.is_none() => FlightCondition {
            altitude,
            ..default
        }
        .true_airspeed(),
        _ => default.true_airspeed(),
    };
    TrimRequest {
        speed,
        altitude,
        gamma: args.gamma.map_or(default.gamma, f64::to_radians),
    }
}

/// The warnings a request outside the file's declared envelope carries
/// when the file allows it (`limits.outside = "warn"`); with `"error"`, the
/// default, such a request is bad input.
pub fn envelope(
    aircraft: &Aircraft,
    file: &Path,
    request: &TrimRequest,
) -> Result<Vec<String>, Failure> {
    limits_envelope(&aircraft.limits, file, request.speed)
}

/// [`envelope`] for any file's `[limits]` at true airspeed `speed` (m/s).
pub fn limits_envelope(limits: &Limits, file: &Path, speed: f64) -> Result<Vec<String>, Failure> {
    let Some(why) = limits.speed_outside(speed) else {
        return Ok(Vec::new());
    };
    match limits.outside {
        Outside::Error => Err(Failure::Input(format!(
            "{}: {why}, and the file refuses requests outside it (`limits.outside = \"error\"`, the default). \
             Fix: ask for a speed inside the envelope, or set `outside = \"warn\"` in the file's [limits] to compute it with a warning",
            file.display()
        ))),
        Outside::Warn => Ok(vec![format!(
            "{}: {why}; computed anyway (`limits.outside = \"warn\"`), but the model may not hold there",
            file.display()
        )]),
    }
}

/// Prints each warning on stderr.
pub fn print_warnings(warnings: &[String]) {
    for warning in warnings {
        eprintln!("warning: {warning}");
    }
}

/// Trim at the requested condition, within the file's envelope (a warning
/// on stderr for a request outside it that the file allows).
pub fn trimmed(aircraft: &Aircraft, args: &ConditionArgs) -> Result<TrimPoint, Failure> {
    let request = request(aircraft, args);
    // An invalid request (not finite, not positive) says so first; then the
    // envelope, so that a refused request is bad input even where it has no trim.
    let result = trim(aircraft, &request);
    if let Err(error) = &result {
        if error.is_invalid_input() {
            return Err(Failure::Input(error.to_string()));
        }
    }
    print_warnings(&envelope(aircraft, &args.aircraft, &request)?);
    result.map_err(|error| Failure::Analysis(error.to_string()))
}

/// Trim, then linearize.
pub fn linearized(
    aircraft: &Aircraft,
    args: &ConditionArgs,
    axes: Axes,
) -> Result<(TrimPoint, Linearization), Failure> {
    let point = trimmed(aircraft, args)?;
    let model = try_linearize(aircraft, &point, axes)
        .map_err(|error| Failure::Analysis(error.to_string()))?;
    Ok((point, model))
}

/// The Mach number at a trim point, from the air-data kernel (its `mach`
/// output: the standard atmosphere's speed of sound at the trim altitude).
pub fn mach(aircraft: &Aircraft, point: &TrimPoint) -> f64 {
    use flightgen::generated::aircraft_air_data::{aircraft_air_data, Y_ROW_LABELS};
    let mut y = [0.0; Y_ROW_LABELS.len()];
    aircraft_air_data(&point.state, &point.controls, &aircraft.params(), &mut y);
    Y_ROW_LABELS
        .iter()
        .position(|label| *label == "mach")
        .map_or(f64::NAN, |i| y[i])
}

/// Where the models of `flightgen modes` come from.
pub enum Origin {
    /// A coefficient-form aircraft, linearized in stability axes at a trim.
    Trim {
        /// The aircraft.
        aircraft: Box<Aircraft>,
        /// The trim point.
        point: TrimPoint,
    },
    /// A derivative table, at its own reference condition.
    Table(Box<flightgen::derivatives::DerivativeTable>),
}

/// The longitudinal and (if present) lateral models the modes come from:
/// stability axes at trim for a coefficient-form aircraft, the table's own
/// models for a derivative table; and where they came from.
pub fn subsystems(
    args: &ConditionArgs,
) -> Result<(StateSpace, Option<StateSpace>, Origin), Failure> {
    match load(args)? {
        ModelFile::Coefficients(aircraft) => {
            let (point, model) = linearized(&aircraft, args, Axes::Stability)?;
            Ok((
                model.longitudinal(),
                Some(model.lateral()),
                Origin::Trim {
                    aircraft: Box::new(aircraft),
                    point,
                },
            ))
        }
        ModelFile::F16(_) | ModelFile::NescF16(_) => Err(Failure::Input(format!(
            "{} is an F-16 table model, whose modes come from its own trim (flightgen modes takes it directly)",
            args.aircraft.display()
        ))),
        ModelFile::Derivatives(table) => {
            if args.manoeuvre() || !args.set.is_empty() {
                return Err(Failure::Input(format!(
                    "{} is a derivative table, valid only at its own flight condition; \
                     drop --turn-rate, --pitch-rate and --set",
                    args.aircraft.display()
                )));
            }
            if args.speed.is_some() || args.altitude.is_some() || args.gamma.is_some() {
                return Err(Failure::Input(format!(
                    "{} is a derivative table, valid only at its own flight condition; \
                     drop --speed, --altitude and --gamma",
                    args.aircraft.display()
                )));
            }
            Ok((
                table.longitudinal_model(),
                table.lateral_model(),
                Origin::Table(Box::new(table)),
            ))
        }
    }
}
