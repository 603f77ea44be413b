//! Trim: steady, wings-level flight at a given airspeed, altitude and
//! flight-path angle, of the coefficient-form aircraft, with the diagnosis
//! of a condition that has none.
//!
//! It is the straight, wings-level case of the steady-flight trim
//! ([`steady`]): the same kernel `aircraft_trim_steady` at zero turn and
//! pull-up rate, the same Newton iteration ([`newton`]) from the same start.
//! Of its unknowns (α, β, δe, δa, δr, δT), β and the lateral controls stay
//! at zero by symmetry, and a trim is (α, δe, δT); the state is `u = V cos
//! α`, `w = V sin α`, `θ = α + γ`, `z_d = −h`, every other state and control
//! zero.
//!
//! Newton solves without bounds, then the solution is checked against the
//! aircraft's limits, so an impossible trim is reported with what it would
//! have needed rather than as a failure to converge. The `diagnosis` module
//! puts that in flight terms: the lift coefficient needed against what the
//! model gives within its α range, the thrust needed against what the engines
//! give, and whether to fly faster, slower, lower or less steeply.

use core::fmt;

use nalgebra::{Const, SMatrix, SVector, Vector3};

use crate::aircraft::Aircraft;
use crate::generated::aircraft_trim_steady as kernel;
use crate::layout::{
    control_index, index_of, state_index, AIRCRAFT_PARAM_LEN, AIRCRAFT_PARAM_NAMES, CONTROL_LEN,
    STATE_LEN,
};

pub mod batch;
pub(crate) mod diagnosis;
pub(crate) mod newton;
pub mod steady;

/// Largest `|u̇|`, `|ẇ|` (m/s²) or `|q̇|` (rad/s²) accepted as trimmed.
pub const RESIDUAL_TOLERANCE: f64 = 1e-10;
/// Newton iterations before giving up.
pub const MAX_ITERATIONS: usize = 30;
/// Altitudes (m) over which the standard-atmosphere model is trusted.
pub const ALTITUDE_RANGE: (f64, f64) = (-5_000.0, 32_000.0);

/// The flight condition to trim at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrimRequest {
    /// True airspeed V (m/s).
    pub speed: f64,
    /// Altitude h = −z_d (m).
    pub altitude: f64,
    /// Flight-path angle γ (rad), positive climbing.
    pub gamma: f64,
}

/// Bounds the trim must respect (from the aircraft file).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrimLimits {
    /// Angle of attack range (rad) over which the aerodynamic model holds.
    pub alpha: (f64, f64),
    /// Elevator travel (rad).
    pub elevator: (f64, f64),
    /// Throttle range (–), within [0, 1].
    pub throttle: (f64, f64),
}

/// A converged trim point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrimPoint {
    /// The condition that was asked for.
    pub request: TrimRequest,
    /// Angle of attack α (rad).
    pub alpha: f64,
    /// Pitch angle θ = α + γ (rad).
    pub theta: f64,
    /// Elevator δe (rad).
    pub elevator: f64,
    /// Throttle δT (–).
    pub throttle: f64,
    /// The full state at trim, in the order of
    /// [`STATE_NAMES`](crate::layout::STATE_NAMES).
    pub state: [f64; STATE_LEN],
    /// The full control vector at trim, in the order of
    /// [`CONTROL_NAMES`](crate::layout::CONTROL_NAMES).
    pub controls: [f64; CONTROL_LEN],
    /// Largest |u̇|, |ẇ| (m/s²) or |q̇| (rad/s²) at the solution.
    pub residual: f64,
    /// Newton iterations taken.
    pub iterations: usize,
}

/// Why no trim was returned.
#[derive(Clone, Debug, PartialEq)]
pub enum TrimError {
    /// An input of the request is NaN or infinite.
    NonFinite {
        /// Which input.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// An entry of the aircraft's kernel parameter array is NaN or infinite.
    NonFiniteParameter {
        /// Its index in the array, as in
        /// [`AIRCRAFT_PARAM_NAMES`].
        index: usize,
        /// Its value.
        value: f64,
    },
    /// A bound of [`TrimLimits`] is NaN (an infinite bound is allowed: no limit).
    NonFiniteLimit {
        /// Which bound.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// The airspeed is zero or negative.
    SpeedNotPositive(f64),
    /// The altitude is outside [`ALTITUDE_RANGE`].
    AltitudeOutOfRange(f64),
    /// |γ| ≥ 90°: not a trimmable flight-path angle.
    GammaOutOfRange(f64),
    /// Steady flight needs a lift coefficient W cos γ / (q̄ S) beyond what
    /// the aerodynamic model gives anywhere within its α range and the
    /// elevator travel (so Newton's method found no root).
    LiftOutOfReach {
        /// The lift coefficient needed (–).
        lift_coefficient: f64,
        /// The lowest and highest CL at the α and elevator limits (–).
        available: (f64, f64),
        /// Dynamic pressure q̄ (Pa).
        dynamic_pressure: f64,
        /// The model's α range (rad).
        alpha_range: (f64, f64),
    },
    /// Newton's method did not reach [`RESIDUAL_TOLERANCE`], although the
    /// lift needed is within the model's reach.
    DidNotConverge {
        /// Iterations taken.
        iterations: usize,
        /// The smallest residual reached.
        residual: f64,
        /// The lift coefficient needed, W cos γ / (q̄ S) (–).
        lift_coefficient: f64,
        /// The lowest and highest CL at the α and elevator limits (–).
        available: (f64, f64),
    },
    /// The trim needs an angle of attack outside the aerodynamic model's range.
    AlphaOutOfRange {
        /// Required α (rad).
        alpha: f64,
        /// Model range (rad).
        range: (f64, f64),
        /// CL at the required α (–).
        lift_coefficient: f64,
        /// CL at the α limit crossed, same elevator and Mach (–).
        lift_at_limit: f64,
    },
    /// The trim needs more elevator than the aircraft has.
    ElevatorOutOfRange {
        /// Required δe (rad).
        elevator: f64,
        /// Travel (rad).
        range: (f64, f64),
    },
    /// The trim needs more thrust than the engines give, or less than idle.
    ThrottleOutOfRange {
        /// Required δT (–).
        throttle: f64,
        /// Available range (–).
        range: (f64, f64),
        /// Thrust the trim needs (N).
        thrust: f64,
        /// Thrust at the ends of the throttle range, at this condition (N).
        thrust_range: (f64, f64),
        /// Which way the condition would have to change.
        shortfall: ThrustShortfall,
    },
}

/// Why the thrust does not fit, found by trimming the neighbouring
/// conditions without bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ThrustShortfall {
    /// Flying faster needs less thrust (induced drag dominates).
    TooSlow,
    /// Flying slower needs less thrust (profile drag dominates).
    TooFast,
    /// Neither faster nor slower needs less thrust: the engines are too weak
    /// at this altitude for any speed.
    TooHigh,
    /// The same speed and altitude trim in level flight.
    ClimbTooSteep,
    /// Less than idle thrust is needed while descending.
    DescentTooSteep,
    /// Less than idle thrust is needed without descending.
    IdleTooHigh,
}

impl ThrustShortfall {
    fn advice(self) -> &'static str {
        match self {
            ThrustShortfall::TooSlow => "too slow: flying faster needs less thrust",
            ThrustShortfall::TooFast => "too fast: flying slower needs less thrust",
            ThrustShortfall::TooHigh => {
                "too high: the engines are too weak at this altitude at any speed; fly lower"
            }
            ThrustShortfall::ClimbTooSteep => {
                "too steep a climb: this speed and altitude trim in level flight"
            }
            ThrustShortfall::DescentTooSteep => {
                "too steep a descent: the drag is lower than idle thrust"
            }
            ThrustShortfall::IdleTooHigh => {
                "idle thrust is higher than the drag: fly faster or descend"
            }
        }
    }
}

impl TrimError {
    /// True when the request or the inputs themselves are invalid (not
    /// finite, not positive, outside the model's altitude or flight-path
    /// range), as opposed to a valid request that has no trim.
    pub fn is_invalid_input(&self) -> bool {
        matches!(
            self,
            TrimError::NonFinite { .. }
                | TrimError::NonFiniteParameter { .. }
                | TrimError::NonFiniteLimit { .. }
                | TrimError::SpeedNotPositive(_)
                | TrimError::AltitudeOutOfRange(_)
                | TrimError::GammaOutOfRange(_)
        )
    }
}

impl fmt::Display for TrimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let deg = f64::to_degrees;
        match *self {
            TrimError::NonFinite { field, value } => {
                write!(f, "{field} is {value}; it must be a finite number")
            }
            TrimError::NonFiniteParameter { index, value } => write!(
                f,
                "aircraft parameter {index} (`{}`) is {value}; every parameter must be a finite number",
                AIRCRAFT_PARAM_NAMES[index]
            ),
            TrimError::NonFiniteLimit { field, value } => {
                write!(f, "trim limit {field} is {value}; give a number")
            }
            TrimError::SpeedNotPositive(v) => {
                write!(f, "airspeed {v} m/s is not positive")
            }
            TrimError::AltitudeOutOfRange(h) => write!(
                f,
                "altitude {h} m is outside the standard atmosphere's range {} m to {} m",
                ALTITUDE_RANGE.0, ALTITUDE_RANGE.1
            ),
            TrimError::GammaOutOfRange(g) => write!(
                f,
                "flight-path angle {:.3}° is not between -90° and 90°",
                deg(g)
            ),
            TrimError::LiftOutOfReach {
                lift_coefficient,
                available,
                dynamic_pressure,
                alpha_range,
            } => lift_out_of_reach(f, lift_coefficient, available, dynamic_pressure, alpha_range),
            TrimError::DidNotConverge {
                iterations,
                residual,
                lift_coefficient,
                available,
            } => write!(
                f,
                "no trim found, although the lift coefficient needed, {lift_coefficient:.3}, is within the model's \
                 CL {:.3}…{:.3}: Newton's method stalled after {iterations} iterations at residual {residual:.3e} \
                 (needs {RESIDUAL_TOLERANCE:e}); check that the elevator can balance the pitching moment (c_m_*) \
                 and that the thrust model is sound",
                available.0, available.1
            ),
            TrimError::AlphaOutOfRange {
                alpha,
                range,
                lift_coefficient,
                lift_at_limit,
            } => alpha_out_of_range(f, alpha, range, lift_coefficient, lift_at_limit),
            TrimError::ElevatorOutOfRange { elevator, range } => write!(
                f,
                "no trim: it needs elevator {:.2}°, outside the travel {:.2}°…{:.2}°",
                deg(elevator),
                deg(range.0),
                deg(range.1)
            ),
            TrimError::ThrottleOutOfRange {
                throttle,
                range,
                thrust,
                thrust_range,
                shortfall,
            } => throttle_out_of_range(f, throttle, range, thrust, thrust_range, shortfall),
        }
    }
}

/// [`TrimError::LiftOutOfReach`] in words: the CL needed, the model's end it is past, which way out.
fn lift_out_of_reach(
    f: &mut fmt::Formatter<'_>,
    lift_coefficient: f64,
    available: (f64, f64),
    dynamic_pressure: f64,
    alpha_range: (f64, f64),
) -> fmt::Result {
    let (limit, bound, advice) = if lift_coefficient > available.1 {
        (
            available.1,
            "at most",
            "too slow for this altitude, or too high for this speed: fly faster or lower",
        )
    } else {
        (
            available.0,
            "at least",
            "too fast for this altitude: fly slower or higher",
        )
    };
    write!(
        f,
        "no trim: steady flight needs a lift coefficient CL = W cos γ / (q̄ S) = {lift_coefficient:.3} at q̄ = {dynamic_pressure:.0} Pa, \
         but the model gives {bound} CL {limit:.3} within α {:.2}°…{:.2}° and the elevator travel ({advice})",
        alpha_range.0.to_degrees(),
        alpha_range.1.to_degrees(),
    )
}

/// [`TrimError::AlphaOutOfRange`] in words: the α needed and the model's end.
fn alpha_out_of_range(
    f: &mut fmt::Formatter<'_>,
    alpha: f64,
    range: (f64, f64),
    lift_coefficient: f64,
    lift_at_limit: f64,
) -> fmt::Result {
    let (which, limit, advice) = if alpha > range.1 {
        (
            "α_max",
            range.1,
            "too slow for this altitude, or too heavy: beyond stall",
        )
    } else {
        ("α_min", range.0, "too fast: negative lift needed")
    };
    write!(
        f,
        "no trim within the aerodynamic model: it needs α = {:.2}° for CL = {lift_coefficient:.3}, \
         but the model ends at {which} = {:.2}°, where CL = {lift_at_limit:.3} ({advice})",
        alpha.to_degrees(),
        limit.to_degrees(),
    )
}

/// [`TrimError::ThrottleOutOfRange`] in words: the thrust needed against the end of the throttle.
fn throttle_out_of_range(
    f: &mut fmt::Formatter<'_>,
    throttle: f64,
    range: (f64, f64),
    thrust: f64,
    thrust_range: (f64, f64),
    shortfall: ThrustShortfall,
) -> fmt::Result {
    let (end, available, setting) = if throttle > range.1 {
        ("full throttle", thrust_range.1, range.1)
    } else {
        ("idle", thrust_range.0, range.0)
    };
    write!(
        f,
        "no trim: it needs {:.1} kN of thrust (throttle {throttle:.3}), but {end} ({setting:.3}) gives {:.1} kN here ({})",
        thrust / 1e3,
        available / 1e3,
        shortfall.advice()
    )
}

impl std::error::Error for TrimError {}

/// The state and controls a trim unknown z = (α, δe, δT) stands for.
fn trim_state(request: &TrimRequest, z: &Vector3<f64>) -> ([f64; STATE_LEN], [f64; CONTROL_LEN]) {
    use state_index as s;
    let (alpha, elevator, throttle) = (z[0], z[1], z[2]);
    let (sin_alpha, cos_alpha) = alpha.sin_cos();
    let mut state = [0.0; STATE_LEN];
    state[s::U] = request.speed * cos_alpha;
    state[s::W] = request.speed * sin_alpha;
    state[s::THETA] = alpha + request.gamma;
    state[s::Z_D] = -request.altitude;
    let mut controls = [0.0; CONTROL_LEN];
    controls[control_index::ELEVATOR] = elevator;
    controls[control_index::THROTTLE] = throttle;
    (state, controls)
}

/// The positions of α, δe and δT among the steady trim's unknowns.
const ALPHA: usize = index_of(&kernel::Z_ROW_LABELS, "alpha");
const ELEVATOR: usize = index_of(&kernel::Z_ROW_LABELS, "de");
const THROTTLE: usize = index_of(&kernel::Z_ROW_LABELS, "dt");

/// The steady trim's unknowns of a wings-level z = (α, δe, δT): β and the
/// lateral controls zero.
pub(crate) fn steady_unknowns(z: &Vector3<f64>) -> SteadyUnknowns {
    let mut steady = SteadyUnknowns::zeros();
    (steady[ALPHA], steady[ELEVATOR], steady[THROTTLE]) = (z[0], z[1], z[2]);
    steady
}

/// How many unknowns the aircraft's steady trim kernel has.
pub(crate) type SteadyUnknownCount = Const<{ kernel::Z_NROW }>;
/// Those unknowns.
pub(crate) type SteadyUnknowns = SVector<f64, { kernel::Z_NROW }>;
/// Its residual, one per unknown.
pub(crate) type SteadyResidual = SVector<f64, { kernel::R_NROW }>;
/// Its ∂r/∂z.
pub(crate) type SteadyJacobian = SMatrix<f64, { kernel::DR_DZ_NROW }, { kernel::DR_DZ_NCOL }>;

/// (α, δe, δT) of the steady trim's unknowns.
pub(crate) fn wings_level_unknowns(z: &SteadyUnknowns) -> Vector3<f64> {
    Vector3::new(z[ALPHA], z[ELEVATOR], z[THROTTLE])
}

/// The steady condition (V, h, γ, ψ̇ = 0, q_pull = 0) of a request.
pub(crate) fn straight_condition(request: &TrimRequest) -> [f64; 5] {
    [request.speed, request.altitude, request.gamma, 0.0, 0.0]
}

/// The residual (u̇ … ṙ) of straight flight and its Jacobian ∂r/∂z.
fn residual_and_jacobian(
    params: &[f64; AIRCRAFT_PARAM_LEN],
    request: &TrimRequest,
    z: &SteadyUnknowns,
) -> (SteadyResidual, SteadyJacobian) {
    let mut zz = [0.0; kernel::Z_NROW];
    zz.copy_from_slice(z.as_slice());
    let (mut r, mut dr, mut x) = (
        [0.0; kernel::R_NROW],
        [0.0; kernel::DR_DZ_NNZ],
        [0.0; kernel::X_TRIM_NNZ],
    );
    kernel::aircraft_trim_steady(
        &zz,
        &straight_condition(request),
        params,
        &mut r,
        &mut dr,
        &mut x,
    );
    let jacobian = steady_jacobian(&dr);
    (SteadyResidual::from(r), jacobian)
}

/// The dense ∂r/∂z of the kernel's nonzeros.
pub(crate) fn steady_jacobian(nonzeros: &[f64; kernel::DR_DZ_NNZ]) -> SteadyJacobian {
    crate::vehicle::kernels::dense_ccs_sized(
        Const,
        Const,
        &kernel::DR_DZ_COLIND,
        &kernel::DR_DZ_ROW,
        nonzeros,
    )
}

pub(crate) fn check_request(request: &TrimRequest) -> Result<(), TrimError> {
    for (field, value) in [
        ("speed", request.speed),
        ("altitude", request.altitude),
        ("gamma", request.gamma),
    ] {
        if !value.is_finite() {
            return Err(TrimError::NonFinite { field, value });
        }
    }
    if request.speed <= 0.0 {
        return Err(TrimError::SpeedNotPositive(request.speed));
    }
    if !(ALTITUDE_RANGE.0..=ALTITUDE_RANGE.1).contains(&request.altitude) {
        return Err(TrimError::AltitudeOutOfRange(request.altitude));
    }
    if request.gamma.abs() >= core::f64::consts::FRAC_PI_2 {
        return Err(TrimError::GammaOutOfRange(request.gamma));
    }
    Ok(())
}

fn check_params_and_limits(
    params: &[f64; AIRCRAFT_PARAM_LEN],
    limits: &TrimLimits,
) -> Result<(), TrimError> {
    if let Some((index, &value)) = params.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(TrimError::NonFiniteParameter { index, value });
    }
    for (field, value) in [
        ("alpha_min", limits.alpha.0),
        ("alpha_max", limits.alpha.1),
        ("elevator_min", limits.elevator.0),
        ("elevator_max", limits.elevator.1),
        ("throttle_min", limits.throttle.0),
        ("throttle_max", limits.throttle.1),
    ] {
        if value.is_nan() {
            return Err(TrimError::NonFiniteLimit { field, value });
        }
    }
    Ok(())
}

/// The one Newton iteration ([`newton`]) on straight flight from the
/// wings-level `start`: the root (α, δe, δT), its residual and the
/// iterations taken, or the iterations and the smallest residual reached.
fn newton(
    params: &[f64; AIRCRAFT_PARAM_LEN],
    request: &TrimRequest,
    start: Vector3<f64>,
) -> Result<(Vector3<f64>, f64, usize), (usize, f64)> {
    newton::solve(steady_unknowns(&start), &kernel::Z_ROW_UNITS, |z| {
        residual_and_jacobian(params, request, z)
    })
    .map(|(z, residual, iterations)| (wings_level_unknowns(&z), residual, iterations))
}

/// A few degrees of α, neutral elevator, half throttle: inside every
/// sensible aircraft's envelope, and the line search does the rest (the
/// steady trim's first start too).
pub(crate) const START: [f64; 3] = [0.05, 0.0, 0.5];

/// Trims `aircraft` within `limits` instead of the limits its file gives.
///
/// Returns the trim point, or a [`TrimError`] saying why no trim within the
/// limits exists, in flight terms (the lift or thrust needed against what is
/// available). Never returns NaN: a NaN or infinite request, parameter or
/// (NaN) limit is an error before any kernel runs.
pub fn trim_with_limits(
    aircraft: &Aircraft,
    limits: &TrimLimits,
    request: &TrimRequest,
) -> Result<TrimPoint, TrimError> {
    let params = &aircraft.params();
    check_request(request)?;
    check_params_and_limits(params, limits)?;
    match newton(params, request, Vector3::from(START)) {
        Ok((z, residual, iterations)) => finish(params, limits, request, &z, residual, iterations),
        Err((iterations, residual)) => Err(diagnosis::no_root(
            params, limits, request, iterations, residual,
        )),
    }
}

fn finish(
    params: &[f64; AIRCRAFT_PARAM_LEN],
    limits: &TrimLimits,
    request: &TrimRequest,
    z: &Vector3<f64>,
    residual: f64,
    iterations: usize,
) -> Result<TrimPoint, TrimError> {
    let (alpha, elevator, throttle) = (z[0], z[1], z[2]);
    let inside = |value: f64, range: (f64, f64)| range.0 <= value && value <= range.1;
    if !inside(alpha, limits.alpha) {
        return Err(diagnosis::alpha_out_of_range(params, limits, request, z));
    }
    if !inside(throttle, limits.throttle) {
        return Err(diagnosis::throttle_out_of_range(params, limits, request, z));
    }
    if !inside(elevator, limits.elevator) {
        return Err(TrimError::ElevatorOutOfRange {
            elevator,
            range: limits.elevator,
        });
    }
    let (state, controls) = trim_state(request, z);
    Ok(TrimPoint {
        request: *request,
        alpha,
        theta: state[state_index::THETA],
        elevator,
        throttle,
        state,
        controls,
        residual,
        iterations,
    })
}

/// Trims an aircraft loaded from its file, within the limits the file gives.
pub fn trim(aircraft: &Aircraft, request: &TrimRequest) -> Result<TrimPoint, TrimError> {
    let limits = &aircraft.limits;
    let trim_limits = TrimLimits {
        alpha: (limits.alpha_min, limits.alpha_max),
        elevator: (limits.elevator_min, limits.elevator_max),
        throttle: (limits.throttle_min, limits.throttle_max),
    };
    trim_with_limits(aircraft, &trim_limits, request)
}

/// A run's start for the coefficient-form aircraft (the registry's
/// `straight_trim` of that kind): in straight flight its wings-level trim
/// (the steady trim's bits, as the batched Monte Carlo lanes compute
/// them), whose error names the lift or thrust in the way; otherwise the
/// steady trim.
pub(crate) fn straight_start(
    vehicle: &crate::vehicle::CoefficientVehicle,
    request: &steady::SteadyRequest,
) -> Result<steady::SteadyTrim<STATE_LEN, CONTROL_LEN>, steady::SteadyTrimError> {
    if request.turn_rate != 0.0 || request.pitch_rate != 0.0 {
        return steady::trim_steady(vehicle, request);
    }
    let straight = TrimRequest {
        speed: request.speed,
        altitude: request.altitude,
        gamma: request.gamma,
    };
    let point = trim(&vehicle.file, &straight).map_err(steady::SteadyTrimError::Request)?;
    Ok(steady::SteadyTrim {
        request: *request,
        alpha: point.alpha,
        beta: 0.0,
        state: point.state,
        controls: point.controls,
        residual: point.residual,
        iterations: point.iterations,
    })
}
