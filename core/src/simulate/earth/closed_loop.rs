//! A round-Earth run with a control law, linearized at the trim it starts
//! from (docs/cli.md, "Closed-loop linearization").
//!
//! The run's rates are a chain of generated kernels, and so is their
//! Jacobian: the Earth's outputs, sensed values and free air acceleration
//! (`earth_*_output_jacobians`, the wind's altitude gradient through h),
//! the vehicle's force and moment (`<prefix>_force_moment_jacobian`), the
//! Earth's equations (`earth_*_fused`) and the law (`<law>_jacobian`). With
//! the controls held, `Δẋ = A Δx + B Δu`; the law feeds back `Δu = K Δx`.
//! A continuous law closes the loop as `A + B K`. A sampled one holds its
//! controls over a period T, so the loop is the map from one sample to the
//! next, `Φ + Γ K` with `Φ = e^{AT}` and `Γ = ∫₀ᵀ e^{Aτ} dτ B` (the top row
//! of `exp([[A, B], [0, 0]] T)`), whose eigenvalues z are reported as
//! `ln z / T`. A law that integrates its lateral deviation from a course
//! line adds that integral as a last state.

use nalgebra::{Complex, Const, DMatrix, DimMin};

use super::model::{earth_output as y, ByStateAndWind, Kernels};
use super::run::outputs_in_wind;
use super::vehicle_run::{earth_part, rates, started, Air, FlyOverEarth, Started, AIR};
use crate::control::{Controller, Reading, SensedGradient, Senses};
use crate::simulate::{Scenario, SimulationError, Vehicle};
use crate::vehicle::{Registry, RoundEarthVehicle, RoundEarthVisitor};

/// The state's name of the lateral deviation a law integrates, m.
pub const CROSS_TRACK: &str = "cross_track";

/// A closed loop linearized at its trim.
#[derive(Clone, Debug, PartialEq)]
pub struct ClosedLoop {
    /// The law's name.
    pub law: &'static str,
    /// Its sample period, s; zero for a continuous law.
    pub sample_period: f64,
    /// The state's names: the vehicle's (the Earth's 13, then its own),
    /// then [`CROSS_TRACK`] for a law that integrates one.
    pub states: Vec<&'static str>,
    /// The vehicle's controls.
    pub controls: Vec<&'static str>,
    /// The state at the trim (SI; the cross-track integral zero).
    pub state: Vec<f64>,
    /// The trim's controls.
    pub trim_controls: Vec<f64>,
    /// The controls the law sets at the trim.
    pub law_controls: Vec<f64>,
    /// The law, its balanced inputs solved.
    pub controller: Controller,
    /// What the law senses at the trim, t = 0 (its `at_start` inputs).
    pub start: Senses,
    /// ∂ẋ/∂x with the controls held, 1/s (states × states).
    pub a: DMatrix<f64>,
    /// ∂ẋ/∂u (states × controls).
    pub b: DMatrix<f64>,
    /// ∂u/∂x, the law's feedback (controls × states).
    pub k: DMatrix<f64>,
}

impl ClosedLoop {
    /// The closed loop: `A + B K` for a continuous law (1/s), the map over
    /// one sample period `Φ + Γ K` for a sampled one (–).
    pub fn closed(&self) -> DMatrix<f64> {
        if self.sample_period == 0.0 {
            return &self.a + &self.b * &self.k;
        }
        let (n, m) = self.b.shape();
        let mut augmented = DMatrix::zeros(n + m, n + m);
        augmented.view_mut((0, 0), (n, n)).copy_from(&self.a);
        augmented.view_mut((0, n), (n, m)).copy_from(&self.b);
        let exp = (augmented * self.sample_period).exp();
        let (phi, gamma) = (exp.view((0, 0), (n, n)), exp.view((0, n), (n, m)));
        phi + gamma * &self.k
    }

    /// The eigenvalues of `A`, 1/s, by real part, most stable first.
    pub fn open_eigenvalues(&self) -> Vec<Complex<f64>> {
        sorted(self.a.complex_eigenvalues().iter().copied().collect())
    }

    /// The closed loop's eigenvalues, 1/s: of `A + B K`, or `ln z / T` of
    /// the sampled map's z; by real part, most stable first.
    pub fn closed_eigenvalues(&self) -> Vec<Complex<f64>> {
        let z = self.closed().complex_eigenvalues();
        let t = self.sample_period;
        sorted(if t == 0.0 {
            z.iter().copied().collect()
        } else {
            z.iter().map(|z| z.ln() / t).collect()
        })
    }
}

fn sorted(mut values: Vec<Complex<f64>>) -> Vec<Complex<f64>> {
    values.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    values
}

/// Linearizes a scenario with a `[controller]` at the trim it starts from;
/// a scenario without a law, over the flat Earth or of a body is refused.
pub fn linearize_closed_loop<R: Registry>(
    scenario: &Scenario<R>,
) -> Result<ClosedLoop, SimulationError> {
    let (kernels, vehicle) = loop_of(scenario)?;
    let earth = scenario.environment.earth;
    let integrator = scenario
        .integrator(scenario.method)
        .map_err(SimulationError::Scenario)?;
    let request = super::vehicle_run::start(scenario, earth).map_err(|r| r.at_run(scenario))?;
    vehicle.visit_round_earth(Linearize(FlyOverEarth {
        scenario,
        earth,
        kernels,
        integrator,
        request,
    }))
}

/// The Earth's kernels and the vehicle of a scenario whose loop can be
/// linearized; else why not.
fn loop_of<R: Registry>(scenario: &Scenario<R>) -> Result<(Kernels, &R), SimulationError> {
    let refuse = |field, problem, fix| Err(crate::simulate::refusal(scenario, field, problem, fix));
    if scenario.controller.is_none() {
        return refuse(
            "controller",
            "this is a scenario file that flies no control law, so there is no closed loop to linearize",
            "`flightgen simulate` runs it; add a [controller] (docs/cli.md) to linearize its loop, or linearize the aircraft file it names (`flightgen linearize <aircraft.toml>`)",
        );
    }
    match (scenario.environment.earth.kernels(), &scenario.vehicle) {
        (Some(kernels), Vehicle::Model { vehicle, .. }) => Ok((kernels, vehicle)),
        _ => refuse(
            "environment.earth",
            "a closed loop is linearized over a round Earth, with an aircraft file as its vehicle",
            "choose a round Earth (`earth = \"wgs84\"`) and `[vehicle] aircraft = …`",
        ),
    }
}

/// The loop's rates `ẋ = f(x, κ(x))` at each of `states` (the order of
/// [`ClosedLoop::states`]) at t = 0, the law's controls `κ(x)` set at x:
/// what [`ClosedLoop::a`] `+ b k` linearizes, from the run's own functions,
/// for checking it by differences.
pub fn closed_loop_rates<R: Registry>(
    scenario: &Scenario<R>,
    states: &[Vec<f64>],
) -> Result<Vec<Vec<f64>>, SimulationError> {
    let closed_loop = linearize_closed_loop(scenario)?;
    let (kernels, vehicle) = loop_of(scenario)?;
    let air = Air {
        kernels,
        wind: scenario.environment.wind,
    };
    vehicle.visit_round_earth(Rates {
        air: &air,
        closed_loop: &closed_loop,
        states,
    })
}

/// [`closed_loop_rates`] as a visitor of the scenario's vehicle.
struct Rates<'a> {
    air: &'a Air,
    closed_loop: &'a ClosedLoop,
    states: &'a [Vec<f64>],
}

impl RoundEarthVisitor for Rates<'_> {
    type Output = Result<Vec<Vec<f64>>, SimulationError>;
    fn visit<V: RoundEarthVehicle<NS, NU, NZ>, const NS: usize, const NU: usize, const NZ: usize>(
        self,
        vehicle: &V,
    ) -> Self::Output
    where
        Const<NZ>: DimMin<Const<NZ>, Output = Const<NZ>>,
    {
        let (l, p_earth) = (self.closed_loop, vehicle.earth_parameters());
        let trim: [f64; NU] = core::array::from_fn(|i| l.trim_controls[i]);
        let mut scratch = l.controller.scratch();
        let rate = |x: &Vec<f64>| {
            let state: [f64; NS] = core::array::from_fn(|i| x[i]);
            let outputs = outputs_in_wind(&self.air.kernels, &self.air.wind, &earth_part(&state));
            let now = self.air.senses_beside(&earth_part(&state), outputs);
            let reading = Reading {
                t: 0.0,
                now: &now,
                start: &l.start,
                trim: &trim,
                cross_track: x.get(NS).copied().unwrap_or(0.0),
            };
            let mut controls = trim;
            l.controller.controls(&reading, &mut scratch, &mut controls);
            let mut xdot = [0.0; NS];
            rates(
                self.air, vehicle, &p_earth, &state, &outputs, &controls, &mut xdot,
            );
            let integral = (x.len() > NS).then(|| l.controller.cross_track_rate(&reading));
            xdot.iter().copied().chain(integral).collect()
        };
        Ok(self.states.iter().map(rate).collect())
    }
}

/// [`linearize_closed_loop`] as a visitor of the scenario's vehicle.
struct Linearize<'a, R: Registry>(FlyOverEarth<'a, R>);

impl<R: Registry> RoundEarthVisitor for Linearize<'_, R> {
    type Output = Result<ClosedLoop, SimulationError>;
    fn visit<V: RoundEarthVehicle<NS, NU, NZ>, const NS: usize, const NU: usize, const NZ: usize>(
        self,
        vehicle: &V,
    ) -> Self::Output
    where
        Const<NZ>: DimMin<Const<NZ>, Output = Const<NZ>>,
    {
        let run = &self.0;
        let air = Air {
            kernels: run.kernels,
            wind: run.scenario.environment.wind,
        };
        let Started {
            controls, x0, law, ..
        } = started(run, vehicle, &air)?;
        // `loop_of` has refused a scenario without a law.
        let Some((controller, start)) = law else {
            let problem = "the scenario flies no control law";
            return Err(crate::simulate::refusal(
                run.scenario,
                "controller",
                problem,
                "add a [controller]",
            ));
        };
        Ok(at_trim(vehicle, &air, &x0, &controls, controller, start))
    }
}

/// The loop at the trim state `x0` with the trim's `controls`.
fn at_trim<V: RoundEarthVehicle<NS, NU, NZ>, const NS: usize, const NU: usize, const NZ: usize>(
    vehicle: &V,
    air: &Air,
    x0: &[f64; NS],
    controls: &[f64; NU],
    controller: Controller,
    start: Senses,
) -> ClosedLoop {
    let now = air.senses(&earth_part(x0));
    let reading = Reading {
        t: 0.0,
        now: &now,
        start: &start,
        trim: controls,
        cross_track: 0.0,
    };
    let mut law_controls = *controls;
    controller.controls(&reading, &mut controller.scratch(), &mut law_controls);
    let tracked = usize::from(controller.tracks_a_course_line());
    let n = NS + tracked;
    let sensitivity = Sensitivity::at(&air.kernels, air, x0, n);
    let (a_vehicle, b_vehicle) = held_controls(vehicle, air, x0, &law_controls, &sensitivity);
    let mut a = DMatrix::zeros(n, n);
    a.view_mut((0, 0), (NS, NS)).copy_from(&a_vehicle);
    if let Some(rate) = controller.cross_track_rate_gradient(&reading) {
        a.row_mut(NS).copy_from(&sensitivity.of(&rate));
    }
    let mut b = DMatrix::zeros(n, NU);
    b.view_mut((0, 0), (NS, NU)).copy_from(&b_vehicle);
    let k = sensitivity.of(&controller.gain(&reading, NU));
    let mut states = V::STATE_NAMES.to_vec();
    states.extend((tracked == 1).then_some(CROSS_TRACK));
    ClosedLoop {
        law: controller.law.name,
        sample_period: controller.sample_period,
        states,
        controls: V::CONTROL_NAMES.to_vec(),
        state: x0
            .iter()
            .copied()
            .chain((tracked == 1).then_some(0.0))
            .collect(),
        trim_controls: controls.to_vec(),
        law_controls: law_controls.to_vec(),
        controller,
        start,
        a,
        b,
        k,
    }
}

/// What the run senses, differentiated with respect to the loop's state
/// (`n` columns: the vehicle's, then the cross-track integral), the wind's
/// change with altitude included.
struct Sensitivity {
    /// Of the output kernel's y.
    outputs: DMatrix<f64>,
    /// Of the sensed kernel's s.
    sensed: DMatrix<f64>,
    /// Of the free air acceleration a₀.
    air_acceleration: DMatrix<f64>,
}

impl Sensitivity {
    fn at<const NS: usize>(kernels: &Kernels, air: &Air, x: &[f64; NS], n: usize) -> Self {
        let x13 = earth_part(x);
        let h = outputs_in_wind(kernels, &air.wind, &x13)[y::H];
        let j = (kernels.output_jacobians)(&x13, &air.wind.at(h));
        let dh_dx = j.outputs.state.row(y::H).into_owned();
        let gradient = nalgebra::Vector3::from(air.wind.gradient());
        let total = |f: &ByStateAndWind| {
            let mut wide = DMatrix::zeros(f.state.nrows(), n);
            let along = &f.state + &f.wind * gradient * &dh_dx;
            wide.view_mut((0, 0), (f.state.nrows(), 13))
                .copy_from(&along);
            wide
        };
        Sensitivity {
            outputs: total(&j.outputs),
            sensed: total(&j.sensed),
            air_acceleration: total(&j.air_acceleration),
        }
    }

    /// `g`'s derivative with respect to the loop's state.
    fn of(&self, g: &SensedGradient) -> DMatrix<f64> {
        let mut d = &g.outputs * &self.outputs + &g.sensed * &self.sensed;
        // Only a law that integrates a deviation reads one; it is the last state.
        if g.cross_track.iter().any(|&v| v != 0.0) {
            let last = d.ncols() - 1;
            d.column_mut(last).copy_from(&g.cross_track.column(0));
        }
        d
    }
}

/// A and B of the vehicle with its controls held at `u`: the force and
/// moment's Jacobians through the air data and s, then the Earth's.
fn held_controls<
    V: RoundEarthVehicle<NS, NU, NZ>,
    const NS: usize,
    const NU: usize,
    const NZ: usize,
>(
    vehicle: &V,
    air: &Air,
    x: &[f64; NS],
    u: &[f64; NU],
    sensitivity: &Sensitivity,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let x13 = earth_part(x);
    let outputs = outputs_in_wind(&air.kernels, &air.wind, &x13);
    let mut a0 = [0.0; 3];
    (air.kernels.air_acceleration)(&x13, &air.wind.at(outputs[y::H]), &mut a0);
    let air_data = AIR.map(|i| outputs[i]);
    let force_moment = vehicle.force_moment(&air_data, &a0, x, u, &mut [0.0; NS]);
    let f = vehicle.force_moment_jacobian(&air_data, &a0, x, u);
    let d_air = DMatrix::from_fn(9, NS, |r, c| sensitivity.outputs[(AIR[r], c)]);
    let d_motion = DMatrix::from_fn(6 + NS - 13, NS, |r, c| match r {
        0..=2 => sensitivity.air_acceleration[(r, c)],
        _ => f64::from(u8::from(c == 10 + r - 3)),
    });
    let d_force_moment = &f.air * d_air + &f.motion * d_motion;
    let e = (air.kernels.jacobians)(&x13, &force_moment, &vehicle.earth_parameters());
    let mut a = DMatrix::zeros(NS, NS);
    a.view_mut((0, 0), (13, 13)).copy_from(&e.state);
    let mut translational_rotational = a.view_mut((0, 0), (13, NS));
    translational_rotational += &e.force_moment * d_force_moment.rows(0, 6);
    a.view_mut((13, 0), (NS - 13, NS))
        .copy_from(&d_force_moment.rows(6, NS - 13));
    let mut b = DMatrix::zeros(NS, NU);
    b.view_mut((0, 0), (13, NU))
        .copy_from(&(&e.force_moment * f.controls.rows(0, 6)));
    b.view_mut((13, 0), (NS - 13, NU))
        .copy_from(&f.controls.rows(6, NS - 13));
    (a, b)
}
