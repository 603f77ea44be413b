//! Any vehicle kind over a round Earth (`[vehicle] aircraft = …` with a
//! round `environment.earth`): trimmed wings level over WGS-84 in the run
//! (`<prefix>_wgs84_trim`, [`super::trim::solve_wings_level`]), its
//! controls held there, and flown on the Earth's kernels with the force,
//! moment and own-state rates of `<prefix>_force_moment` (docs/conventions.md,
//! "Round-Earth vehicles"). Reached through the registry
//! ([`AnyVehicle::visit_round_earth`](crate::vehicle::AnyVehicle::visit_round_earth)),
//! so it names no kind.

use crate::vehicle::Registry;
use nalgebra::{Const, DimMin};

use super::model::{earth_output as y, EarthOutputs, EarthState, Kernels};
use super::run::{outputs_in_wind, stopped};
use super::trim::{
    solve_wings_level, WingsLevelNewton, WingsLevelRequest, WingsLevelSolution, WingsLevelTrimError,
};
use super::vehicle::Aerodynamics;
use super::wind::Wind;
use super::{Earth, EarthSample, EarthSimulation, Refusal, VehicleTrim};
use crate::control::{Controller, Reading, Scratch, Senses};
use crate::simulate::integrate::Stepper;
use crate::simulate::{segment_ends, InitialState, Integrator, Scenario, SimulationError, Vehicle};
use crate::vehicle::{RoundEarthVehicle, RoundEarthVisitor};

/// The outputs a force-and-moment kernel reads, in the order of its `x`
/// (u_a, v_a, w_a, ω_BE, h, ρ, a).
pub(super) const AIR: [usize; 9] = [
    y::U_A,
    y::U_A + 1,
    y::U_A + 2,
    y::P_E,
    y::P_E + 1,
    y::P_E + 2,
    y::H,
    y::DENSITY,
    y::SPEED_OF_SOUND,
];

/// [`fly`] as a visitor of the scenario's vehicle.
pub(crate) struct FlyOverEarth<'a, R: Registry> {
    pub scenario: &'a Scenario<R>,
    pub earth: Earth,
    pub kernels: Kernels,
    pub integrator: Integrator,
    pub request: WingsLevelRequest,
}

impl<R: Registry> RoundEarthVisitor for FlyOverEarth<'_, R> {
    type Output = Result<EarthSimulation, SimulationError>;
    fn visit<V: RoundEarthVehicle<NS, NU, NZ>, const NS: usize, const NU: usize, const NZ: usize>(
        self,
        vehicle: &V,
    ) -> Self::Output
    where
        Const<NZ>: DimMin<Const<NZ>, Output = Const<NZ>>,
    {
        fly(&self, vehicle)
    }
}

/// Newton's start and steps for any vehicle: the NESC F-16's for θ,
/// throttle and elevator ([`super::trim`]), the own states from zero with
/// unlimited steps (their rates are the engine's lag, linear in them).
fn newton<V: RoundEarthVehicle<NS, NU, NZ>, const NS: usize, const NU: usize, const NZ: usize>(
    vehicle: &V,
) -> WingsLevelNewton<NZ> {
    let base = super::trim::NESC_F16_START;
    WingsLevelNewton {
        start: core::array::from_fn(|i| if i < 3 { base.start[i] } else { 0.0 }),
        max_step: core::array::from_fn(|i| {
            if i < 3 {
                base.max_step[i]
            } else {
                f64::INFINITY
            }
        }),
        travel: vehicle.trim_travel(),
        names: V::UNKNOWN_NAMES,
    }
}

/// Where a run starts: its wings-level trim over WGS-84, the trim's
/// controls, the state on the run's Earth, and the law (if any) balanced
/// there with what it senses at the start.
pub(super) struct Started<const NS: usize, const NU: usize, const NZ: usize> {
    pub trim: WingsLevelSolution<NZ, NS>,
    pub controls: [f64; NU],
    pub x0: [f64; NS],
    pub law: Option<(Controller, Senses)>,
}

/// Trims `vehicle` wings level at `request` over WGS-84 and balances the
/// scenario's law there.
pub(super) fn started<
    V: RoundEarthVehicle<NS, NU, NZ>,
    const NS: usize,
    const NU: usize,
    const NZ: usize,
    R: Registry,
>(
    run: &FlyOverEarth<'_, R>,
    vehicle: &V,
    air: &Air,
) -> Result<Started<NS, NU, NZ>, SimulationError>
where
    Const<NZ>: DimMin<Const<NZ>, Output = Const<NZ>>,
{
    let c = run.request.condition();
    if !c.iter().all(|v| v.is_finite()) {
        return Err(SimulationError::WingsLevelTrim(
            WingsLevelTrimError::NonFinite,
        ));
    }
    let trim = solve_wings_level(&newton(vehicle), |z| vehicle.wings_level(z, &c))
        .map_err(SimulationError::WingsLevelTrim)?;
    let controls = vehicle.trim_controls(&trim.z);
    let x0 = match run.earth {
        Earth::Wgs84 => trim.state,
        _ => carried_over(&trim.state, &run.kernels),
    };
    let law = match &run.scenario.controller {
        Some(law) => {
            let start = air.senses(&earth_part(&x0));
            let balanced = law.balanced(&start, &controls).map_err(|problem| {
                crate::simulate::refusal(
                    run.scenario,
                    "controller.inputs",
                    &format!("the law cannot hold the trim it starts from: {problem}"),
                    "balance each trim input of the law against a control it sets, or wire it to a value",
                )
            })?;
            Some((balanced, start))
        }
        None => None,
    };
    Ok(Started {
        trim,
        controls,
        x0,
        law,
    })
}

/// Trims `vehicle` wings level at `request` over WGS-84 and flies it, its
/// controls held at the trim or set by the scenario's controller.
fn fly<
    V: RoundEarthVehicle<NS, NU, NZ>,
    const NS: usize,
    const NU: usize,
    const NZ: usize,
    R: Registry,
>(
    run: &FlyOverEarth<'_, R>,
    vehicle: &V,
) -> Result<EarthSimulation, SimulationError>
where
    Const<NZ>: DimMin<Const<NZ>, Output = Const<NZ>>,
{
    let air = Air {
        kernels: run.kernels,
        wind: run.scenario.environment.wind,
    };
    let Started {
        trim,
        controls,
        x0,
        law,
    } = started(run, vehicle, &air)?;
    let loop_ = law.as_ref().map(|(law, start)| InTheLoop::new(law, *start));
    let tracked = loop_.as_ref().is_some_and(|l| l.law.tracks_a_course_line());
    let (samples, own, stats) = if tracked {
        integrate::<V, NS, NU, NZ, R, 1>(run, vehicle, &air, &x0, &controls, loop_)?
    } else {
        integrate::<V, NS, NU, NZ, R, 0>(run, vehicle, &air, &x0, &controls, loop_)?
    };
    Ok(EarthSimulation {
        earth: run.earth,
        samples,
        integrator: run.integrator,
        stats,
        mass_properties: vehicle.earth_parameters(),
        aerodynamics: Aerodynamics::None,
        vehicle_trim: Some(VehicleTrim {
            vehicle: vehicle.vehicle_name().to_owned(),
            theta: trim.z[0],
            residual: trim.residual,
            controls: V::CONTROL_NAMES.iter().copied().zip(controls).collect(),
            own_states: V::STATE_NAMES[13..].to_vec(),
            own_samples: own,
        }),
        controlled: run.scenario.controller.is_some(),
    })
}

/// The WGS-84 trim's state `x` on the run's Earth (`kernels`): the same
/// geodetic latitude, longitude and altitude, NED velocity and Euler angles
/// (`earth_*_state_from_geodetic`), the same inertial body rates and own
/// states. It is not in equilibrium there: that Earth's gravity and frame
/// differ (`initial.wings_level_trim.trimmed_over`).
fn carried_over<const NS: usize>(x: &[f64; NS], kernels: &Kernels) -> [f64; NS] {
    let mut outputs = [0.0; crate::generated::earth_wgs84_outputs::Y_NNZ];
    crate::generated::earth_wgs84_outputs::earth_wgs84_outputs(
        &earth_part(x),
        &[0.0; 3],
        &mut outputs,
    );
    let mut geodetic = [0.0; 12];
    geodetic[..3].copy_from_slice(&[outputs[y::LAT], outputs[y::LON], outputs[y::H]]);
    geodetic[3..6].copy_from_slice(&outputs[y::V_N..y::V_N + 3]);
    geodetic[6..9].copy_from_slice(&[outputs[y::PHI], outputs[y::THETA], outputs[y::PSI]]);
    geodetic[9..].copy_from_slice(&x[10..13]);
    let mut earth = [0.0; 13];
    (kernels.state_from_geodetic)(&geodetic, &mut earth);
    core::array::from_fn(|i| if i < 13 { earth[i] } else { x[i] })
}

/// The Earth's 13 of a vehicle's state.
pub(super) fn earth_part<const NS: usize>(x: &[f64; NS]) -> EarthState {
    core::array::from_fn(|i| x[i])
}

/// The Earth's kernels in the scenario's wind.
pub(super) struct Air {
    pub kernels: Kernels,
    pub wind: Wind,
}

impl Air {
    /// What a control law senses at `x`.
    pub(super) fn senses(&self, x: &EarthState) -> Senses {
        self.senses_beside(x, outputs_in_wind(&self.kernels, &self.wind, x))
    }

    /// What a control law senses at `x`, whose outputs are `outputs`.
    pub(super) fn senses_beside(&self, x: &EarthState, outputs: EarthOutputs) -> Senses {
        let mut sensed = [0.0; crate::generated::earth_wgs84_sensed::S_NNZ];
        (self.kernels.sensed)(x, &self.wind.at(outputs[y::H]), &mut sensed);
        Senses { outputs, sensed }
    }
}

/// A controller flying the vehicle: its law, what it sensed at the start
/// (its `at_start` inputs) and its buffers.
struct InTheLoop<'a> {
    law: &'a Controller,
    start: Senses,
    scratch: Scratch,
}

impl<'a> InTheLoop<'a> {
    fn new(law: &'a Controller, start: Senses) -> Self {
        InTheLoop {
            law,
            start,
            scratch: law.scratch(),
        }
    }

    /// A sampled law's controls at `t0`, at Earth state `x` with the run's
    /// `integrals`, into `held`.
    fn sample<const NT: usize>(
        &mut self,
        air: &Air,
        t0: f64,
        (x, integrals): (&EarthState, &[f64; NT]),
        trim: &[f64],
        held: &mut [f64],
    ) {
        let now = air.senses(x);
        let reading = Reading {
            t: t0,
            now: &now,
            start: &self.start,
            trim,
            cross_track: cross_track(integrals),
        };
        self.law.controls(&reading, &mut self.scratch, held);
    }

    /// The loop at one evaluation of a segment starting at `t0`, at Earth
    /// state `x` with `outputs`: a continuous law's controls into
    /// `controls` (a sampled law's stay as held), and the rates of the
    /// run's `integrals`.
    fn close<const NT: usize>(
        &mut self,
        air: &Air,
        t0: f64,
        (x, outputs): (&EarthState, EarthOutputs),
        (trim, integrals): (&[f64], &[f64; NT]),
        controls: &mut [f64],
        integral_rates: &mut [f64; NT],
    ) {
        let continuous = self.law.sample_period == 0.0;
        if !continuous && NT == 0 {
            return;
        }
        let now = air.senses_beside(x, outputs);
        let reading = Reading {
            t: t0,
            now: &now,
            start: &self.start,
            trim,
            cross_track: cross_track(integrals),
        };
        if continuous {
            self.law.controls(&reading, &mut self.scratch, controls);
        }
        if let Some(rate) = integral_rates.first_mut() {
            *rate = self.law.cross_track_rate(&reading);
        }
    }
}

/// Samples and own states at the output times, and the integrator's work.
type Flown = (
    Vec<EarthSample>,
    Vec<Vec<f64>>,
    crate::simulate::IntegratorStats,
);

/// Integrates from `x0` over the scenario's segments, with `NT` integrals
/// beside the vehicle's state (one for a law that senses its lateral
/// deviation from a course line, else none). Within a segment the commands
/// are constant; a continuous law sets the controls at every evaluation, a
/// sampled one at its sample times, held until the next.
fn integrate<
    V: RoundEarthVehicle<NS, NU, NZ>,
    const NS: usize,
    const NU: usize,
    const NZ: usize,
    R: Registry,
    const NT: usize,
>(
    run: &FlyOverEarth<'_, R>,
    vehicle: &V,
    air: &Air,
    x0: &[f64; NS],
    trim: &[f64; NU],
    mut loop_: Option<InTheLoop<'_>>,
) -> Result<Flown, SimulationError> {
    let p_earth = vehicle.earth_parameters();
    let (ends, is_output) = segment_ends(run.scenario);
    let mut stepper = Stepper::new(run.integrator);
    let mut state = (*x0, [0.0; NT]);
    let mut samples = Vec::with_capacity(ends.len());
    let mut own = Vec::with_capacity(ends.len());
    let mut sample = |t: f64, x: &[f64; NS]| {
        let state = earth_part(x);
        let outputs = outputs_in_wind(&air.kernels, &air.wind, &state);
        samples.push(EarthSample { t, state, outputs });
        own.push(x[13..].to_vec());
    };
    sample(0.0, &state.0);
    // A sampled law's controls, held from one sample to the next across
    // every segment between them.
    let (mut held, mut next_sample) = (*trim, 0.0);
    for (pair, &output) in ends.windows(2).zip(&is_output[1..]) {
        let t0 = pair[0];
        if let Some(l) = loop_.as_mut().filter(|l| l.law.sample_period > 0.0) {
            if t0 >= next_sample - 1e-9 * l.law.sample_period {
                l.sample(air, t0, (&earth_part(&state.0), &state.1), trim, &mut held);
                next_sample = ((t0 / l.law.sample_period).round() + 1.0) * l.law.sample_period;
            }
        }
        let mut rhs = |s: &([f64; NS], [f64; NT]), rate: &mut ([f64; NS], [f64; NT])| {
            let x13 = earth_part(&s.0);
            let outputs = outputs_in_wind(&air.kernels, &air.wind, &x13);
            let mut controls = held;
            if let Some(l) = loop_.as_mut() {
                l.close(
                    air,
                    t0,
                    (&x13, outputs),
                    (trim, &s.1),
                    &mut controls,
                    &mut rate.1,
                );
            }
            rates(
                air,
                vehicle,
                &p_earth,
                &s.0,
                &outputs,
                &controls,
                &mut rate.0,
            );
        };
        let mut accept = |s: &([f64; NS], [f64; NT])| s.0.iter().chain(&s.1).all(|v| v.is_finite());
        stepper
            .segment(&mut rhs, &mut accept, pair[0], pair[1], &mut state)
            .map_err(stopped)?;
        if output {
            sample(pair[1], &state.0);
        }
    }
    Ok((samples, own, stepper.stats))
}

/// The lateral deviation among a run's integrals, m (zero without one).
fn cross_track<const NT: usize>(integrals: &[f64; NT]) -> f64 {
    integrals.first().copied().unwrap_or(0.0)
}

/// The vehicle's state rates at `x`, whose outputs are `outputs`, with
/// `controls`.
pub(super) fn rates<
    V: RoundEarthVehicle<NS, NU, NZ>,
    const NS: usize,
    const NU: usize,
    const NZ: usize,
>(
    air: &Air,
    vehicle: &V,
    p_earth: &[f64; 7],
    x: &[f64; NS],
    outputs: &EarthOutputs,
    controls: &[f64; NU],
    xdot: &mut [f64; NS],
) {
    let x13 = earth_part(x);
    let mut a0 = [0.0; 3];
    (air.kernels.air_acceleration)(&x13, &air.wind.at(outputs[y::H]), &mut a0);
    let fm = vehicle.force_moment(&AIR.map(|i| outputs[i]), &a0, x, controls, xdot);
    let mut earth_rate = [0.0; 13];
    (air.kernels.xdot)(&x13, &fm, p_earth, &mut earth_rate);
    xdot[..13].copy_from_slice(&earth_rate);
}

/// The run of a scenario whose vehicle is a model file (`vehicle.aircraft`)
/// over a round Earth; `None` for the other vehicles (the bodies of
/// [`super::run`]).
pub(crate) fn of<R: Registry>(
    scenario: &Scenario<R>,
    earth: Earth,
    kernels: Kernels,
    integrator: Integrator,
) -> Option<Result<EarthSimulation, SimulationError>> {
    let Vehicle::Model { vehicle, .. } = &scenario.vehicle else {
        return None;
    };
    let flight = start(scenario, earth)
        .map_err(|r| r.at_run(scenario))
        .and_then(|request| {
            vehicle.visit_round_earth(FlyOverEarth {
                scenario,
                earth,
                kernels,
                integrator,
                request,
            })
        });
    Some(flight)
}

/// The condition a model file's round-Earth run trims at: its
/// `initial.wings_level_trim`, over WGS-84 (the trim kernels' Earth), with
/// no `[[input]]` (the controls hold the trim's); else why not.
pub(crate) fn start<R: Registry>(
    scenario: &Scenario<R>,
    earth: Earth,
) -> Result<WingsLevelRequest, Refusal> {
    if !scenario.inputs.is_empty() {
        return Err(Refusal::new(
            "input",
            "a round-Earth run holds the controls of its trim and takes no [[input]] entries",
            "remove the [[input]] entries, or fly over the flat Earth",
        ));
    }
    match scenario.initial {
        InitialState::WingsLevelTrim(request)
            if earth != Earth::Wgs84 && !request.over_another_earth =>
        {
            Err(Refusal::new(
                "environment.earth",
                "the wings-level trim is over WGS-84 only (the `<kernels>_wgs84_trim` kernels)",
                super::nesc_f16::NOT_OVER_WGS84_FIX,
            ))
        }
        InitialState::WingsLevelTrim(request) => Ok(request),
        _ => Err(Refusal::new(
            "initial",
            "an aircraft file flies over a round Earth from its wings-level trim, computed in the run",
            "give `[initial.wings_level_trim]` (lat, lon, h, v_n, v_e, v_d, psi), or fly over the flat Earth",
        )),
    }
}
