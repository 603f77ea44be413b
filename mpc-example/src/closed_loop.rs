//! The closed loop: the 747 trimmed in level flight at 40,000 ft, a step in
//! commanded pitch attitude, and the MPC solved by PANOC once per control
//! period while the nonlinear model flies on (RK4 on the generated kernel
//! at a finer step than the prediction's).

use core::fmt;

use flightgen::aircraft::{shipped, Aircraft};
use flightgen::generated::aircraft_rk4_step::aircraft_rk4_step;
use flightgen::layout::{control_index, state_index, STATE_LEN};
use flightgen::trim::{trim, TrimRequest};
use optimization_engine::SolverError;

use crate::open;
use crate::problem::{Limits, Problem, Weights, INPUTS, STEP_S, VARIABLES};

/// The flight condition: the 747's file's (M 0.8 at 40,000 ft), as true airspeed.
pub const SPEED_M_S: f64 = 236.0;
/// Its altitude, m.
pub const ALTITUDE_M: f64 = 12_192.0;

/// A closed-loop run.
#[derive(Clone, Copy, Debug)]
pub struct Scenario {
    pub duration_s: f64,
    /// The pitch-attitude step, rad, added to the trim attitude at `command_at_s`.
    pub command_rad: f64,
    pub command_at_s: f64,
    /// RK4 steps of the simulated aircraft per control period.
    pub plant_substeps: usize,
    pub weights: Weights,
    pub limits: Limits,
}

impl Scenario {
    /// A 3° pitch-up step at 1 s, 15 s of flight; the 747 file's elevator
    /// travel (±25°) and throttle range (0…1), and rate limits the file does
    /// not give, assumed here: elevator 15°/s, throttle 0.2 per second.
    pub fn pitch_step(aircraft: &Aircraft) -> Self {
        let l = &aircraft.limits;
        Self {
            duration_s: 15.0,
            command_rad: 3f64.to_radians(),
            command_at_s: 1.0,
            plant_substeps: 5,
            weights: Weights::default(),
            limits: Limits {
                low: [l.elevator_min, l.throttle_min],
                high: [l.elevator_max, l.throttle_max],
                rate: [15f64.to_radians(), 0.2],
            },
        }
    }
}

/// One control period: the state at its start and the controls applied over it.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    pub t_s: f64,
    pub theta_rad: f64,
    pub theta_ref_rad: f64,
    pub q_rad_s: f64,
    pub speed_m_s: f64,
    pub altitude_m: f64,
    pub elevator_rad: f64,
    pub throttle: f64,
    /// PANOC's iterations for this period's solve, and whether it met its
    /// tolerance (else its last iterate, feasible, was applied).
    pub iterations: usize,
    pub converged: bool,
}

/// Why a run stopped.
#[derive(Debug)]
pub enum Error {
    Aircraft(String),
    Solver { t_s: f64, error: SolverError },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Aircraft(message) => write!(f, "the 747: {message}"),
            Error::Solver { t_s, error } => write!(f, "PANOC failed at t = {t_s} s: {error}"),
        }
    }
}

impl std::error::Error for Error {}

/// The shipped 747.
pub fn b747() -> Result<Aircraft, Error> {
    Aircraft::from_toml_str(shipped::B747, "b747").map_err(|e| Error::Aircraft(e.to_string()))
}

/// Flies `scenario` from the trim; one [`Sample`] per control period.
pub fn run(aircraft: &Aircraft, scenario: &Scenario) -> Result<Vec<Sample>, Error> {
    let request = TrimRequest {
        speed: SPEED_M_S,
        altitude: ALTITUDE_M,
        gamma: 0.0,
    };
    let point = trim(aircraft, &request).map_err(|e| Error::Aircraft(e.to_string()))?;
    let params = aircraft.params();
    let (mut x, held) = (point.state, point.controls);
    let mut applied = [held[control_index::ELEVATOR], held[control_index::THROTTLE]];
    let mut w = [0.0; VARIABLES];
    w.chunks_mut(INPUTS)
        .for_each(|step| step.copy_from_slice(&applied));
    let mut cache = open::cache();
    let periods = (scenario.duration_s / STEP_S).round() as usize;
    let mut samples = Vec::with_capacity(periods);
    for period in 0..periods {
        let t_s = period as f64 * STEP_S;
        let step = if t_s >= scenario.command_at_s {
            scenario.command_rad
        } else {
            0.0
        };
        let problem = Problem {
            params: &params,
            x0: x,
            held,
            previous: applied,
            theta_ref: point.theta + step,
            speed_ref: SPEED_M_S,
            weights: scenario.weights,
            limits: scenario.limits,
        };
        let solved = open::solve(&problem, &mut cache, &mut w)
            .map_err(|error| Error::Solver { t_s, error })?;
        applied.copy_from_slice(&w[..INPUTS]);
        samples.push(sample(t_s, &x, problem.theta_ref, applied, solved));
        x = fly(&x, held, applied, &params, scenario.plant_substeps);
        // Warm start: the plan shifted by one period (its last step kept).
        w.copy_within(INPUTS.., 0);
    }
    Ok(samples)
}

fn sample(
    t_s: f64,
    x: &[f64; STATE_LEN],
    theta_ref_rad: f64,
    applied: [f64; INPUTS],
    solved: open::Solved,
) -> Sample {
    use state_index::{Q, THETA, U, V, W, Z_D};
    Sample {
        t_s,
        theta_rad: x[THETA],
        theta_ref_rad,
        q_rad_s: x[Q],
        speed_m_s: (x[U] * x[U] + x[V] * x[V] + x[W] * x[W]).sqrt(),
        altitude_m: -x[Z_D],
        elevator_rad: applied[0],
        throttle: applied[1],
        iterations: solved.iterations,
        converged: solved.converged,
    }
}

/// One control period of the nonlinear aircraft, the controls held.
fn fly(
    x: &[f64; STATE_LEN],
    held: [f64; 4],
    applied: [f64; INPUTS],
    params: &[f64; 44],
    substeps: usize,
) -> [f64; STATE_LEN] {
    let mut u = held;
    u[control_index::ELEVATOR] = applied[0];
    u[control_index::THROTTLE] = applied[1];
    let h = [STEP_S / substeps as f64];
    let mut x = *x;
    for _ in 0..substeps {
        let mut next = [0.0; STATE_LEN];
        aircraft_rk4_step(&x, &u, params, &h, &mut next);
        x = next;
    }
    x
}
