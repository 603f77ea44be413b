//! Simulation over a round Earth: the sphere, the rotating sphere and the
//! WGS-84 ellipsoid of `earth_*` kernels (docs/conventions.md, "Round
//! Earths"), in a steady or sheared wind, with the vehicles of the NASA NESC
//! check cases (NASA/TM-2015-218675), the NESC F-16 from its round-Earth trim
//! among them.
//!
//! ```no_run
//! use flightgen::simulate::{simulate_earth, Options, Scenario};
//!
//! let scenario = Scenario::load("core/scenarios/nesc/atmos-06.toml")?;
//! let run = simulate_earth(&scenario, &Options::default())?;
//! let last = run.samples.last().unwrap();
//! println!("h = {} m at t = {} s", last.outputs[2], last.t);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Only the generated kernels are used: `earth_*_state_from_geodetic` for the
//! start, `earth_*_xdot` for the motion and `earth_*_outputs` for the air
//! data the aerodynamics read and for every sample; for the NESC F-16,
//! `nesc_f16_wgs84_trim` for the start and `nesc_f16_force_moment` for the
//! air's force and moment.

mod closed_loop;
mod daveml;
mod daveml_models;
mod daveml_section;
mod initial;
mod model;
mod nesc_f16;
mod run;
mod section;
mod trim;
mod vehicle;
mod vehicle_run;
mod wind;

pub use closed_loop::{closed_loop_rates, linearize_closed_loop, ClosedLoop, CROSS_TRACK};
pub use daveml::{daveml_model, daveml_models, DavemlAerodynamics, DavemlModel, ForceMomentKernel};
pub use model::{earth_output, Earth, EarthOutputs, EarthState};
pub use run::simulate_earth;
pub use trim::{
    solve_wings_level, trim_wings_level, WingsLevelEvaluation, WingsLevelNewton, WingsLevelRequest,
    WingsLevelSolution, WingsLevelTrim, WingsLevelTrimError,
};
pub use vehicle::{Aerodynamics, Body};
pub use wind::Wind;

pub(crate) use daveml_section::{daveml_vehicle, DavemlSection};
pub(crate) use nesc_f16::{
    initial as wings_level_initial, vehicle as nesc_f16_vehicle, NescF16Section, WingsLevelSection,
};
pub(crate) use section::{
    body_vehicle, check, environment, geodetic_initial, DampedBodySection, DragBodySection,
    EnvironmentSection, GeodeticSection, InertBodySection,
};

use super::{IntegratorStats, Scenario, SimulationError};
use crate::aircraft::toml_file::TomlFile;
use crate::aircraft::{FileError, Reason};
use crate::vehicle::Registry;

/// A scenario's `[environment]`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Environment {
    /// The planet.
    pub earth: Earth,
    /// The wind (round Earths only).
    pub wind: Wind,
}

/// One output sample of a round-Earth run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EarthSample {
    /// Time, s.
    pub t: f64,
    /// The state (the kernels' `x`: ECEF position, Earth-relative velocity,
    /// q_BE, inertial body rates).
    pub state: EarthState,
    /// The output kernel's `y` at the state, in the scenario's wind.
    pub outputs: EarthOutputs,
}

/// A finished round-Earth run.
#[derive(Clone, Debug, PartialEq)]
pub struct EarthSimulation {
    /// The Earth flown over.
    pub earth: Earth,
    /// One sample per output time, from 0 to the duration.
    pub samples: Vec<EarthSample>,
    /// The integrator used.
    pub integrator: super::Integrator,
    /// Work done.
    pub stats: IntegratorStats,
    /// The vehicle's mass properties, the kernels' `p`.
    pub mass_properties: [f64; 7],
    /// The vehicle's aerodynamics (what the air did, for margins that scale
    /// with it); [`Aerodynamics::None`] for a model file, whose own kernels
    /// fly it.
    pub aerodynamics: Aerodynamics,
    /// A model file's wings-level trim and its own states (`vehicle.aircraft`
    /// runs only).
    pub vehicle_trim: Option<VehicleTrim>,
    /// Whether a control law (`[controller]`) flew the vehicle.
    pub controlled: bool,
}

/// The wings-level trim a model file's round-Earth run started from, and its
/// own states (after the Earth's 13) at every sample.
#[derive(Clone, Debug, PartialEq)]
pub struct VehicleTrim {
    /// The file's name of the vehicle.
    pub vehicle: String,
    /// Pitch angle θ with respect to NED, rad.
    pub theta: f64,
    /// Largest residual component left (m/s², rad/s², own rates).
    pub residual: f64,
    /// The controls held, by the kernels' labels.
    pub controls: Vec<(&'static str, f64)>,
    /// The own states' names (the F-16's `power`).
    pub own_states: Vec<&'static str>,
    /// The own states at each sample, in the samples' order.
    pub own_samples: Vec<Vec<f64>>,
}

/// A scenario that cannot fly as asked: the field at fault, what is wrong,
/// the fix. Found when the file is read (with its line) or, under a
/// command-line override of the Earth, when the run starts.
pub(crate) struct Refusal {
    field: &'static str,
    problem: &'static str,
    fix: &'static str,
}

impl Refusal {
    pub(crate) fn new(field: &'static str, problem: &'static str, fix: &'static str) -> Self {
        Refusal {
            field,
            problem,
            fix,
        }
    }

    pub(crate) fn in_file(self, file: &TomlFile<'_>) -> FileError {
        file.field_error(self.field, Reason::InvalidValue, self.problem, self.fix)
    }

    pub(crate) fn at_run<R: Registry>(self, scenario: &Scenario<R>) -> SimulationError {
        super::refusal(scenario, self.field, self.problem, self.fix)
    }
}
