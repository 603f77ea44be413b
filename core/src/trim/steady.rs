//! Steady flight for every vehicle: level, climbing or descending, in a
//! coordinated turn at a turn rate ψ̇, or at the instant of a pull-up at a
//! pitch rate — Stevens & Lewis 3rd ed. §3.6 (docs/conventions.md
//! "Steady-flight trim").
//!
//! The unknowns are z = (α, β, the vehicle's controls in its own order, its
//! extra states); the condition c = (V, h, γ, ψ̇, q_pull) and the
//! turn-coordination and rate-of-climb constraints fix φ, θ and the body
//! rates. The generated `<vehicle>_trim_steady` kernel gives the residual
//! (u̇, v̇, ẇ, ṗ, q̇, ṙ, the extra states' derivatives), its exact Jacobian
//! and the state; Newton's method with a step limit and a backtracking line
//! search (the F-16's tables are piecewise linear) solves r(z) = 0 to
//! [`RESIDUAL_TOLERANCE`]. A turn or pull-up is reached by continuation
//! from the level trim when Newton does not converge from it directly.

use core::fmt;

use nalgebra::DVector;

use super::{check_request, TrimError, TrimRequest, RESIDUAL_TOLERANCE};
use crate::layout::state_index as s;
use crate::vehicle::{ControlRole, Vehicle};

/// A steady flight condition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteadyRequest {
    /// True airspeed V (m/s).
    pub speed: f64,
    /// Altitude h = −z_d (m).
    pub altitude: f64,
    /// Flight-path angle γ (rad), positive climbing.
    pub gamma: f64,
    /// Turn rate ψ̇ (rad/s), positive to the right; 0 for straight flight.
    pub turn_rate: f64,
    /// Pull-up pitch rate q (rad/s) with wings level; 0 unless pulling up.
    /// A turn and a pull-up at once is refused.
    pub pitch_rate: f64,
}

impl SteadyRequest {
    /// Straight flight at `speed`, `altitude` and `gamma`.
    pub fn straight(speed: f64, altitude: f64, gamma: f64) -> Self {
        Self {
            speed,
            altitude,
            gamma,
            turn_rate: 0.0,
            pitch_rate: 0.0,
        }
    }

    fn condition(&self) -> [f64; 5] {
        [
            self.speed,
            self.altitude,
            self.gamma,
            self.turn_rate,
            self.pitch_rate,
        ]
    }
}

/// A converged steady trim of a vehicle with `NX` states and `NU` controls.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteadyTrim<const NX: usize, const NU: usize> {
    /// The condition asked for.
    pub request: SteadyRequest,
    /// Angle of attack α (rad).
    pub alpha: f64,
    /// Sideslip β (rad).
    pub beta: f64,
    /// The full state (heading ψ and position zero), vehicle order.
    pub state: [f64; NX],
    /// The controls, vehicle order.
    pub controls: [f64; NU],
    /// Largest |residual| at the solution (m/s², rad/s², %/s).
    pub residual: f64,
    /// Newton iterations taken (all continuation steps together).
    pub iterations: usize,
}

impl<const NX: usize, const NU: usize> SteadyTrim<NX, NU> {
    /// Bank angle φ (rad).
    pub fn phi(&self) -> f64 {
        self.state[s::PHI]
    }
    /// Pitch angle θ (rad).
    pub fn theta(&self) -> f64 {
        self.state[s::THETA]
    }
    /// Body rates (p, q, r), rad/s.
    pub fn rates(&self) -> [f64; 3] {
        [self.state[s::P], self.state[s::Q], self.state[s::R]]
    }
}

/// Why a steady trim was not returned.
#[derive(Clone, Debug, PartialEq)]
pub enum SteadyTrimError {
    /// The speed, altitude or γ is invalid (as for [`super::trim`]).
    Request(TrimError),
    /// The turn rate or pitch rate is NaN or infinite.
    NonFiniteRate {
        /// Which.
        field: &'static str,
        /// Its value.
        value: f64,
    },
    /// Both a turn rate and a pull-up pitch rate were asked for.
    TurnAndPullUp {
        /// ψ̇ (rad/s).
        turn_rate: f64,
        /// q (rad/s).
        pitch_rate: f64,
    },
    /// Newton's method did not reach the tolerance.
    DidNotConverge {
        /// Iterations taken.
        iterations: usize,
        /// Smallest residual reached.
        residual: f64,
    },
    /// The trim needs an angle of attack outside the model's range.
    AlphaOutOfRange {
        /// α needed (rad).
        alpha: f64,
        /// The model's range (rad).
        range: (f64, f64),
        /// Whether the request is a pull-up (what "too tight" means).
        pull_up: bool,
    },
    /// The trim needs a control beyond its travel.
    ControlOutOfRange {
        /// The control's name: the role it plays ([`Vehicle::control_name`]).
        control: &'static str,
        /// Its unit.
        unit: &'static str,
        /// The value needed.
        value: f64,
        /// Its travel.
        range: (f64, f64),
    },
}

impl SteadyTrimError {
    /// For a limit the trim lies beyond, the limit and the value, as a
    /// warning says it ("α = 45.62° is beyond the model's −10.00°…45.00°");
    /// `None` for every other error.
    pub fn beyond_limit(&self) -> Option<String> {
        let deg = f64::to_degrees;
        match *self {
            SteadyTrimError::AlphaOutOfRange { alpha, range, .. } => Some(format!(
                "α = {}° is beyond the model's {}°…{}°",
                apart(
                    deg(alpha),
                    deg(if alpha > range.1 { range.1 } else { range.0 })
                ),
                apart(deg(range.0), deg(alpha)),
                apart(deg(range.1), deg(alpha))
            )),
            SteadyTrimError::ControlOutOfRange {
                control,
                unit,
                value,
                range,
            } => {
                let (scale, suffix) = if unit == "rad" {
                    (deg(1.0), "°")
                } else {
                    (1.0, "")
                };
                let bound = if value > range.1 { range.1 } else { range.0 };
                Some(format!(
                    "{control} {}{suffix} is beyond its travel {}{suffix}…{}{suffix}",
                    apart(value * scale, bound * scale),
                    apart(range.0 * scale, value * scale),
                    apart(range.1 * scale, value * scale)
                ))
            }
            _ => None,
        }
    }

    /// True for a request that is itself invalid (exit code 2 on the command line).
    pub fn is_invalid_input(&self) -> bool {
        match self {
            SteadyTrimError::Request(error) => error.is_invalid_input(),
            SteadyTrimError::NonFiniteRate { .. } | SteadyTrimError::TurnAndPullUp { .. } => true,
            _ => false,
        }
    }
}

impl fmt::Display for SteadyTrimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let deg = f64::to_degrees;
        match *self {
            SteadyTrimError::Request(ref error) => error.fmt(f),
            SteadyTrimError::NonFiniteRate { field, value } => {
                write!(f, "{field} is {value}; it must be a finite number")
            }
            SteadyTrimError::TurnAndPullUp { turn_rate, pitch_rate } => write!(
                f,
                "a turn (turn rate {:.3}°/s) and a pull-up (pitch rate {:.3}°/s) at once is not a steady \
                 flight this trim solves: give one of the two, the other zero",
                deg(turn_rate),
                deg(pitch_rate)
            ),
            SteadyTrimError::DidNotConverge { iterations, residual } => write!(
                f,
                "no trim found: Newton's method stalled after {iterations} iterations at residual {residual:.3e} \
                 (needs {RESIDUAL_TOLERANCE:e}); the condition may be outside what the aircraft can fly \
                 (try a lower turn rate, another speed or altitude)"
            ),
            SteadyTrimError::AlphaOutOfRange { alpha, range, pull_up } => write!(
                f,
                "no trim within the aerodynamic model: it needs α = {}°, outside the model's {}°…{}° \
                 ({})",
                apart(deg(alpha), deg(range.1)),
                apart(deg(range.0), deg(alpha)),
                apart(deg(range.1), deg(alpha)),
                match (alpha > range.1, pull_up) {
                    (true, false) => "beyond stall: too slow, or too tight a turn",
                    (true, true) => "beyond stall: too slow, or too hard a pull-up",
                    (false, _) => "too fast: negative lift needed",
                }
            ),
            SteadyTrimError::ControlOutOfRange { control, unit, value, range } => {
                if unit == "rad" {
                    write!(
                        f,
                        "no trim: it needs {control} {:.2}°, outside its travel {:.2}°…{:.2}°",
                        deg(value),
                        deg(range.0),
                        deg(range.1)
                    )
                } else {
                    write!(
                        f,
                        "no trim: it needs {control} {value:.3}, outside its range {:.3}…{:.3}",
                        range.0, range.1
                    )
                }
            }
        }
    }
}

impl std::error::Error for SteadyTrimError {}

/// `value` with two decimals, or with as many more as it takes to tell it
/// from `other` (so that a message never says "needs 20.00° but ends at 20.00°").
fn apart(value: f64, other: f64) -> String {
    (2..=12)
        .map(|digits| (format!("{value:.digits$}"), format!("{other:.digits$}")))
        .find(|(a, b)| a != b)
        .map_or_else(|| format!("{value:.2}"), |(a, _)| a)
}

/// Newton on r(z) = 0 at condition `c` from `start` ([`super::newton`]):
/// the root, its residual and the iterations, or the iterations and the
/// smallest residual.
fn newton<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    c: &[f64; 5],
    start: DVector<f64>,
) -> super::newton::Outcome<nalgebra::Dyn> {
    super::newton::solve(start, vehicle.unknown_units(), |z| {
        let (r, jacobian, _) = vehicle.steady_residual(z, c);
        (r, jacobian)
    })
}

/// The vehicle's starting guess: a few degrees of α, the controls centred
/// (throttle at half), each extra state at `extra`.
fn start<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    alpha: f64,
    extra: f64,
) -> DVector<f64> {
    let mut z = DVector::zeros(2 + NU + NX - 12);
    z[0] = alpha;
    z[2 + V::control(ControlRole::Throttle)] = 0.5;
    for i in 2 + NU..z.len() {
        z[i] = extra;
    }
    z
}

fn check(request: &SteadyRequest) -> Result<(), SteadyTrimError> {
    check_request(&TrimRequest {
        speed: request.speed,
        altitude: request.altitude,
        gamma: request.gamma,
    })
    .map_err(SteadyTrimError::Request)?;
    for (field, value) in [
        ("turn rate", request.turn_rate),
        ("pitch rate", request.pitch_rate),
    ] {
        if !value.is_finite() {
            return Err(SteadyTrimError::NonFiniteRate { field, value });
        }
    }
    if request.turn_rate != 0.0 && request.pitch_rate != 0.0 {
        return Err(SteadyTrimError::TurnAndPullUp {
            turn_rate: request.turn_rate,
            pitch_rate: request.pitch_rate,
        });
    }
    Ok(())
}

/// Trims `vehicle` in steady flight at `request`, within the limits of its
/// file (α range, control travel): a trim beyond them is an error that
/// names the limit and the value needed.
pub fn trim_steady<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    request: &SteadyRequest,
) -> Result<SteadyTrim<NX, NU>, SteadyTrimError> {
    let (trim, mut exceeded) = trim_steady_beyond_limits(vehicle, request)?;
    match exceeded.is_empty() {
        true => Ok(trim),
        false => Err(exceeded.swap_remove(0)),
    }
}

/// [`trim_steady`] that returns a trim beyond the file's limits too, with
/// every limit it exceeds (in the order α, then the controls): for a user
/// reproducing a book's trim past a model's range, or exploring an
/// envelope (`--limits warn`).
pub fn trim_steady_beyond_limits<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    request: &SteadyRequest,
) -> Result<(SteadyTrim<NX, NU>, Vec<SteadyTrimError>), SteadyTrimError> {
    check(request)?;
    let target = request.condition();
    let level = SteadyRequest::straight(request.speed, request.altitude, request.gamma).condition();
    let mut iterations = 0;
    let mut best = f64::INFINITY;
    // Level flight first, from a few angles of attack (low speeds trim at
    // high α, where a start at 3° may stall on the tables' kinks) and, for
    // an engine state, below and above military power.
    let mut level_root = None;
    let starts = [0.05, 0.3, 0.6, 0.8]
        .into_iter()
        .flat_map(|alpha| [(alpha, 20.0), (alpha, 60.0)]);
    for (alpha, extra) in starts {
        if NX == 12 && extra != 20.0 {
            continue;
        }
        match newton(vehicle, &level, start::<V, NX, NU>(alpha, extra)) {
            Ok((z, _, n)) => {
                iterations += n;
                level_root = Some(z);
                break;
            }
            Err((n, residual)) => {
                iterations += n;
                best = best.min(residual);
            }
        }
    }
    let Some(mut z) = level_root else {
        return Err(SteadyTrimError::DidNotConverge {
            iterations,
            residual: best,
        });
    };
    // Then the turn or pull-up, directly or in ever smaller steps of the rate.
    if target != level {
        let mut reached = None;
        'halving: for steps in [1, 2, 4, 8, 16, 32] {
            let mut guess = z.clone();
            for k in 1..=steps {
                let fraction = k as f64 / steps as f64;
                let mut c = level;
                c[3] = target[3] * fraction;
                c[4] = target[4] * fraction;
                match newton(vehicle, &c, guess.clone()) {
                    Ok((root, _, n)) => {
                        iterations += n;
                        guess = root;
                    }
                    Err((n, residual)) => {
                        iterations += n;
                        best = best.min(residual);
                        continue 'halving;
                    }
                }
            }
            reached = Some(guess);
            break;
        }
        let Some(root) = reached else {
            return Err(SteadyTrimError::DidNotConverge {
                iterations,
                residual: best,
            });
        };
        z = root;
    }
    finish(vehicle, request, &z, iterations)
}

fn finish<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    request: &SteadyRequest,
    z: &DVector<f64>,
    iterations: usize,
) -> Result<(SteadyTrim<NX, NU>, Vec<SteadyTrimError>), SteadyTrimError> {
    let (r, _, state) = vehicle.steady_residual(z, &request.condition());
    let controls: [f64; NU] = core::array::from_fn(|i| z[2 + i]);
    let trim = SteadyTrim {
        request: *request,
        alpha: z[0],
        beta: z[1],
        state,
        controls,
        residual: r.amax(),
        iterations,
    };
    let exceeded = exceeded_limits(vehicle, &trim);
    Ok((trim, exceeded))
}

/// Every limit of the vehicle's file that `trim` lies beyond.
fn exceeded_limits<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    trim: &SteadyTrim<NX, NU>,
) -> Vec<SteadyTrimError> {
    let limits = vehicle.limits();
    let mut exceeded = Vec::new();
    if !(limits.alpha_min..=limits.alpha_max).contains(&trim.alpha) {
        exceeded.push(SteadyTrimError::AlphaOutOfRange {
            alpha: trim.alpha,
            range: (limits.alpha_min, limits.alpha_max),
            pull_up: trim.request.pitch_rate != 0.0,
        });
    }
    for (i, (low, high)) in vehicle.control_limits().into_iter().enumerate() {
        if !(low..=high).contains(&trim.controls[i]) {
            exceeded.push(SteadyTrimError::ControlOutOfRange {
                control: V::control_name(i),
                unit: V::CONTROL_UNITS[i],
                value: trim.controls[i],
                range: (low, high),
            });
        }
    }
    exceeded
}
