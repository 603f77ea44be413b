//! Loading the model file and running the library's analysis on it.

use flightgen::aircraft::{Aircraft, ModelFile};
use flightgen::derivatives::StateSpace;
use flightgen::linearize::{try_linearize, Axes, Linearization};
use flightgen::trim::{trim, TrimPoint, TrimRequest};

use crate::{ConditionArgs, Failure};

/// The model file named on the command line.
pub fn load(args: &ConditionArgs) -> Result<ModelFile, Failure> {
    ModelFile::load(&args.aircraft).map_err(|error| Failure::Input(error.to_string()))
}

/// A coefficient-form aircraft, or an input error naming what was given.
pub fn coefficient_aircraft(args: &ConditionArgs) -> Result<Aircraft, Failure> {
    match load(args)? {
        ModelFile::Coefficients(aircraft) => Ok(aircraft),
        ModelFile::Derivatives(_) => Err(Failure::Input(format!(
            "{} is a derivative table (kind = \"derivatives\"); this command needs a \
             coefficient-form aircraft (kind = \"coefficients\"). `flightgen modes` takes both.",
            args.aircraft.display()
        ))),
    }
}

/// The file's default condition with the command line's overrides.
pub fn request(aircraft: &Aircraft, args: &ConditionArgs) -> TrimRequest {
    let default = aircraft.flight_condition;
    let altitude = args.altitude.unwrap_or(default.altitude);
    let speed = match (args.speed, args.altitude) {
        (Some(speed), _) => speed,
        // A Mach-specified default keeps its Mach number at a new altitude.
        (None, Some(_)) if default.mach.is_some() && default.speed.is_none() => {
            flightgen::aircraft::FlightCondition {
                altitude,
                ..default
            }
            .true_airspeed()
        }
        _ => default.true_airspeed(),
    };
    TrimRequest {
        speed,
        altitude,
        gamma: args.gamma.map_or(default.gamma, f64::to_radians),
    }
}

/// Trim at the requested condition.
pub fn trimmed(aircraft: &Aircraft, args: &ConditionArgs) -> Result<TrimPoint, Failure> {
    trim(aircraft, &request(aircraft, args)).map_err(|error| {
        if error.is_invalid_input() {
            Failure::Input(error.to_string())
        } else {
            Failure::Analysis(error.to_string())
        }
    })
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
        ModelFile::Derivatives(table) => {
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
