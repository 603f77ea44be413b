//! Monte Carlo: many dispersed copies of an aircraft scenario, flown in
//! lanes on the batched kernels.
//!
//! - **What varies** is declared in the scenario's `[dispersions]` section
//!   ([`Dispersions`]): the trim request and start state, the aircraft's
//!   kernel parameters, and a steady wind, each Gaussian or uniform.
//! - **Each run** is drawn from its own random streams (module `random`), so
//!   the runs are the same for a given seed whatever the thread count.
//! - **Each run starts** from the trim of its own (dispersed) aircraft at its
//!   own (dispersed) condition, found by the batched trim
//!   ([`crate::trim::batch::trim_lanes`], the scalar trim's answer in every
//!   lane), plus the file's `initial.perturbation` and the dispersed state
//!   offsets; an explicit `initial.state` start takes the offsets only.
//! - **The flight** is fixed-step RK4 at the scenario's `integrator.step`
//!   (the same integrator and segments as [`super::simulate`] with
//!   `--integrator rk4`; a file that names `dopri5` is still flown by RK4),
//!   [`LANES`] runs at a time through `aircraft_xdot_batch`, batches spread
//!   over threads by rayon with the `parallel` feature (on the calling
//!   thread without it: the same runs either way). The controls (trim plus the file's inputs) are
//!   clamped to the aircraft file's position limits ([`clamp_to_travel`]),
//!   and a run that was clamped is reported as saturated.
//! - **Wind** is steady and uniform: the state's u, v, w are then the
//!   velocity through the air (the kernel's aerodynamics see them, and a
//!   steady wind adds no inertial acceleration), and the wind is added to
//!   the position rates (ẋ_N, ẏ_E, ż_D).
//! - A run stops, as [`super::simulate`] does, when |θ| passes 89.9° or a
//!   state is not finite; its lane is then frozen and no longer sampled.
//!
//! With no dispersion every run is the nominal scenario and equals
//! `simulate` with RK4 bit for bit (`tests/tests/montecarlo.rs`).

mod dispersions;
mod percentiles;
mod random;

use std::path::Path;

#[cfg(feature = "parallel")]
use rayon::prelude::*;

pub use dispersions::{Dispersion, Dispersions, Target, INITIAL_EXTRA_NAMES, WIND_NAMES};
pub use percentiles::quantiles;
pub use random::{Distribution, SplitMix64};

use super::integrate::Stepper;
use super::{
    clamp_to_travel, control_ranges, control_rates, inputs_at, output_state, segment_ends,
    InitialState, Integrator, Method, Scenario, StopReason, Vehicle, SAMPLE_AIR_DATA_NAMES,
    SAMPLE_AIR_DATA_UNITS, THETA_LIMIT_RAD,
};
use crate::aircraft::{Aircraft, AircraftFileError, Reason};
use crate::generated::{aircraft_air_data, aircraft_xdot};
use crate::layout::{
    state_index, AIRCRAFT_PARAM_LEN, AIR_DATA_LEN, CONTROL_LEN, STATE_LEN, STATE_NAMES, STATE_UNITS,
};
use crate::trim::batch::{file_limits, trim_lanes};
use crate::trim::{TrimError, TrimRequest};

/// Runs flown together in one batch (f64 × 4 fills an AVX2 register).
pub const LANES: usize = crate::trim::batch::LANES;
/// Entries of one output sample: the state, then the air data V, α, β, h.
pub const CHANNEL_LEN: usize = STATE_LEN + SAMPLE_AIR_DATA_NAMES.len();
/// Names of a sample's entries: [`STATE_NAMES`], then [`SAMPLE_AIR_DATA_NAMES`].
pub const CHANNEL_NAMES: [&str; CHANNEL_LEN] = concat(&STATE_NAMES, &SAMPLE_AIR_DATA_NAMES);
/// Units of [`CHANNEL_NAMES`].
pub const CHANNEL_UNITS: [&str; CHANNEL_LEN] = concat(&STATE_UNITS, &SAMPLE_AIR_DATA_UNITS);
/// The percentiles of the time-history bands, as fractions: 5 %, 50 %, 95 %.
pub const PERCENTILES: [f64; 3] = [0.05, 0.5, 0.95];

const fn concat(
    a: &[&'static str; STATE_LEN],
    b: &[&'static str; SAMPLE_AIR_DATA_NAMES.len()],
) -> [&'static str; CHANNEL_LEN] {
    let mut out = [""; CHANNEL_LEN];
    let mut i = 0;
    while i < CHANNEL_LEN {
        out[i] = if i < STATE_LEN {
            a[i]
        } else {
            b[i - STATE_LEN]
        };
        i += 1;
    }
    out
}

/// The state of a whole batch, lane-minor: entry `i` of lane `k` is
/// `[i * LANES + k]`, so that RK4 updates every lane's states in one loop.
const BATCH_LEN: usize = STATE_LEN * LANES;

/// A scenario ready to be flown dispersed.
#[derive(Clone, Debug)]
pub struct MonteCarlo {
    /// The nominal scenario.
    pub scenario: Scenario,
    /// What varies from run to run.
    pub dispersions: Dispersions,
    /// The RK4 step every run is flown with, s (`integrator.step`).
    pub step: f64,
    aircraft: Aircraft,
}

/// How one run ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// Flew the whole duration.
    Completed,
    /// Its dispersed aircraft has no trim at its dispersed condition.
    NoTrim(TrimError),
    /// Stopped early, as [`super::simulate`] stops.
    Stopped {
        /// End of the integration segment in which the state was refused, s
        /// (segments end at every output time and input switch).
        t: f64,
        /// Why.
        reason: StopReason,
    },
}

impl Outcome {
    /// `completed`, `no_trim` or `stopped`, as in the per-run CSV.
    pub fn status(&self) -> &'static str {
        match self {
            Outcome::Completed => "completed",
            Outcome::NoTrim(_) => "no_trim",
            Outcome::Stopped { .. } => "stopped",
        }
    }

    /// Why the run did not complete, in words; empty when it did.
    pub fn reason(&self) -> String {
        match self {
            Outcome::Completed => String::new(),
            Outcome::NoTrim(error) => error.to_string(),
            Outcome::Stopped { t, reason } => {
                let why = match reason {
                    StopReason::PitchNearVertical => "|θ| passed 89.9°",
                    StopReason::NonFinite => "the state became non-finite",
                    StopReason::StepSizeUnderflow => "the step size underflowed",
                };
                format!("stopped by t = {t} s: {why}")
            }
        }
    }
}

/// One flown run.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// Its index, 0-based: with the seed, what its random values depend on.
    pub index: u64,
    /// The sampled value of each dispersion, in the order of
    /// [`Dispersions::entries`].
    pub values: Vec<f64>,
    /// How it ended.
    pub outcome: Outcome,
    /// One sample per output time reached (all of them when completed),
    /// entries as [`CHANNEL_NAMES`]; ψ wrapped to (−π, π].
    pub samples: Vec<[f64; CHANNEL_LEN]>,
    /// Which controls (as [`CONTROL_NAMES`](crate::layout::CONTROL_NAMES))
    /// were commanded beyond the aircraft's position limits and clamped.
    pub saturated: [bool; CONTROL_LEN],
    /// Outcome figures, from every sample (also when the samples are not
    /// kept).
    pub figures: Figures,
}

/// Outcome figures of one run, from its samples (NaN for a run without
/// samples).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Figures {
    /// Largest |α|, rad.
    pub max_abs_alpha: f64,
    /// Largest |q|, rad/s.
    pub max_abs_q: f64,
    /// Lowest altitude h, m.
    pub min_altitude: f64,
    /// True airspeed at the last sample, m/s.
    pub final_speed: f64,
    /// Altitude at the last sample, m.
    pub final_altitude: f64,
}

/// Index of an entry of [`CHANNEL_NAMES`].
pub const fn channel(name: &str) -> usize {
    crate::layout::index_of(&CHANNEL_NAMES, name)
}

/// The outcome figures of a run's samples.
fn figures(samples: &[[f64; CHANNEL_LEN]]) -> Figures {
    let (alpha, q, h, speed) = (channel("alpha"), channel("q"), channel("h"), channel("V"));
    let over = |index: usize, init: f64, f: fn(f64, f64) -> f64, g: fn(f64) -> f64| {
        if samples.is_empty() {
            return f64::NAN;
        }
        samples.iter().map(|s| g(s[index])).fold(init, f)
    };
    let last = |index: usize| samples.last().map_or(f64::NAN, |s| s[index]);
    Figures {
        max_abs_alpha: over(alpha, 0.0, f64::max, f64::abs),
        max_abs_q: over(q, 0.0, f64::max, f64::abs),
        min_altitude: over(h, f64::INFINITY, f64::min, |v| v),
        final_speed: last(speed),
        final_altitude: last(h),
    }
}

/// What a set of runs gives: every run (without its samples unless asked)
/// and the percentile bands of the time histories.
#[derive(Clone, Debug, PartialEq)]
pub struct Ensemble {
    /// The seed the runs were drawn with.
    pub seed: u64,
    /// Every run, in index order.
    pub runs: Vec<Run>,
    /// The output times, s.
    pub times: Vec<f64>,
    /// For each output time and channel, the [`PERCENTILES`] over the runs
    /// that reached it (NaN where none did).
    pub bands: Vec<[[f64; PERCENTILES.len()]; CHANNEL_LEN]>,
    /// For each output time, how many runs reached it.
    pub counts: Vec<usize>,
}

fn refusal(scenario: &Scenario, field: &str, problem: &str, fix: &str) -> AircraftFileError {
    AircraftFileError::new(
        scenario.file.clone(),
        Some(field.to_owned()),
        Reason::InvalidValue,
        problem,
        fix,
    )
}

impl MonteCarlo {
    /// Reads a scenario file and its `[dispersions]`.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, AircraftFileError> {
        let path = path.as_ref();
        let (text, label) = crate::aircraft::load::read(path)?;
        let directory = path.parent().unwrap_or(Path::new(""));
        Self::from_toml_str(&text, &label, directory)
    }

    /// [`Self::load`] from text; arguments as [`Scenario::from_toml_str`].
    pub fn from_toml_str(
        text: &str,
        file_label: &str,
        directory: &Path,
    ) -> Result<Self, AircraftFileError> {
        let scenario = Scenario::from_toml_str(text, file_label, directory)?;
        let dispersions = Dispersions::from_toml_str(text, file_label, &scenario)?;
        Self::new(scenario, dispersions)
    }

    /// A scenario and its dispersions, checked for what Monte Carlo flies:
    /// an aircraft over the flat Earth, from a trim or an explicit state,
    /// with an `integrator.step` for RK4.
    pub fn new(scenario: Scenario, dispersions: Dispersions) -> Result<Self, AircraftFileError> {
        let Some(aircraft) = lanes_aircraft(&scenario) else {
            return Err(refusal(
                &scenario,
                "vehicle",
                &format!(
                    "montecarlo flies its runs in lanes on the coefficient-form aircraft's batched kernels so far, and this scenario flies {}",
                    flown(&scenario)
                ),
                "use `flightgen simulate` for it, or fly a coefficient-form aircraft (`[vehicle] aircraft = \"...\"`)",
            ));
        };
        if let InitialState::Trim { request, psi, .. } = scenario.initial {
            if request.turn_rate != 0.0 || request.pitch_rate != 0.0 || psi != 0.0 {
                return Err(refusal(
                    &scenario,
                    "initial.trim",
                    "montecarlo's runs start from the wings-level trim at heading 0, and this one turns, pulls up or gives `psi`",
                    "drop `turn_rate`, `pitch_rate` and `psi` from `initial.trim`, or fly it with `flightgen simulate`",
                ));
            }
        }
        if let Some(control) = control_rates(&aircraft)
            .iter()
            .zip(crate::layout::CONTROL_NAMES)
            .find_map(|(rate, name)| rate.map(|_| name))
        {
            return Err(refusal(
                &scenario,
                "vehicle.aircraft",
                &format!("its aircraft file gives `{control}` a rate limit, which `simulate` models and montecarlo does not yet"),
                "remove the file's `*_rate_max` limits for the dispersed runs, or fly the scenario with `flightgen simulate`",
            ));
        }
        if scenario.environment.earth.is_round()
            || matches!(
                scenario.initial,
                InitialState::Geodetic(_) | InitialState::WingsLevelTrim(_)
            )
        {
            return Err(refusal(
                &scenario,
                "environment.earth",
                "montecarlo flies over the flat Earth, and this scenario flies over a round one",
                "use `flightgen simulate` for round-Earth scenarios",
            ));
        }
        let Integrator::Rk4 { step } = scenario.integrator(Method::Rk4)? else {
            unreachable!("the RK4 integrator of a scenario is RK4")
        };
        Ok(MonteCarlo {
            scenario,
            dispersions,
            step,
            aircraft,
        })
    }

    /// The integrator every run is flown with.
    pub fn integrator(&self) -> Integrator {
        Integrator::Rk4 { step: self.step }
    }

    /// The output times, s: those of [`super::simulate`].
    pub fn times(&self) -> Vec<f64> {
        let (ends, is_output) = segment_ends(&self.scenario);
        ends.into_iter()
            .zip(is_output)
            .filter_map(|(t, output)| output.then_some(t))
            .collect()
    }

    /// Flies runs `first .. first + count` (`count` ≤ [`LANES`]) as one
    /// batch under `seed`.
    pub fn fly_batch(&self, seed: u64, first: u64, count: usize) -> Vec<Run> {
        assert!(count <= LANES, "at most LANES runs per batch");
        if count == 0 {
            return Vec::new();
        }
        // Padding lanes fly copies of the first run; they are dropped.
        let indices: [u64; LANES] = core::array::from_fn(|k| first + (k.min(count - 1)) as u64);
        let values = indices.map(|run| self.dispersions.sample(seed, run));
        let setups: [Setup; LANES] = core::array::from_fn(|k| self.setup(&values[k]));
        let mut runs = self.fly_lanes(&setups);
        runs.truncate(count);
        for (run, (index, values)) in runs.iter_mut().zip(indices.into_iter().zip(values)) {
            run.index = index;
            run.values = values;
        }
        runs
    }

    /// Flies `runs` runs under `seed`, batches on rayon's threads; keeps
    /// each run's samples only when `keep_samples`. `progress(n)` is called
    /// as each batch of `n` runs finishes (from any thread).
    pub fn fly(
        &self,
        seed: u64,
        runs: u64,
        keep_samples: bool,
        progress: &(dyn Fn(usize) + Sync),
    ) -> Ensemble {
        let batches = runs.div_ceil(LANES as u64);
        let batch = |batch: u64| {
            let first = batch * LANES as u64;
            let count = (runs - first).min(LANES as u64) as usize;
            let flown = self.fly_batch(seed, first, count);
            progress(count);
            flown
        };
        #[cfg(feature = "parallel")]
        let mut flown: Vec<Run> = (0..batches).into_par_iter().flat_map_iter(batch).collect();
        #[cfg(not(feature = "parallel"))]
        let mut flown: Vec<Run> = (0..batches).flat_map(batch).collect();
        let times = self.times();
        let band = |sample: usize| {
            let mut column = Vec::with_capacity(flown.len());
            let mut count = 0;
            let bands = core::array::from_fn(|c| {
                column.clear();
                column.extend(
                    flown
                        .iter()
                        .filter_map(|run| run.samples.get(sample).map(|s| s[c])),
                );
                count = column.len();
                quantiles(&mut column, &PERCENTILES).unwrap_or([f64::NAN; PERCENTILES.len()])
            });
            (bands, count)
        };
        #[cfg(feature = "parallel")]
        let (bands, counts): (Vec<_>, Vec<_>) = (0..times.len()).into_par_iter().map(band).unzip();
        #[cfg(not(feature = "parallel"))]
        let (bands, counts): (Vec<_>, Vec<_>) = (0..times.len()).map(band).unzip();
        if !keep_samples {
            for run in &mut flown {
                run.samples = Vec::new();
            }
        }
        Ensemble {
            seed,
            runs: flown,
            times,
            bands,
            counts,
        }
    }

    /// Where one run starts, from its sampled values.
    fn setup(&self, values: &[f64]) -> Setup {
        let mut setup = Setup {
            params: self.aircraft.params(),
            request: None,
            start: [0.0; STATE_LEN],
            alpha: 0.0,
            offsets: [None; STATE_LEN],
            wind: [0.0; 3],
        };
        let (mut request, perturbation) = match self.scenario.initial {
            InitialState::Trim {
                request,
                perturbation,
                ..
            } => (Some(wings_level(&request)), perturbation),
            InitialState::State(state) => (None, state),
            // Refused by `new` (round Earth).
            InitialState::Geodetic(_) | InitialState::WingsLevelTrim(_) => (None, [0.0; STATE_LEN]),
        };
        for (entry, &value) in self.dispersions.entries.iter().zip(values) {
            match entry.target {
                Target::Trim(field) => {
                    if let Some(request) = &mut request {
                        match field {
                            0 => request.speed += value,
                            1 => request.altitude += value,
                            _ => request.gamma += value,
                        }
                    }
                }
                Target::Alpha => setup.alpha += value,
                Target::State(index) => {
                    *setup.offsets[index].get_or_insert(0.0) += value;
                }
                Target::Parameter { index, relative } => {
                    let nominal = setup.params[index];
                    setup.params[index] = if relative {
                        nominal * (1.0 + value)
                    } else {
                        nominal + value
                    };
                }
                Target::Wind(index) => setup.wind[index] += value,
            }
        }
        setup.request = request;
        setup.start = perturbation;
        setup
    }

    /// Flies one batch of runs from their setups.
    fn fly_lanes(&self, setups: &[Setup; LANES]) -> Vec<Run> {
        use state_index as s;
        let scenario = &self.scenario;
        let travel = control_ranges(&self.aircraft);
        let mut params: [[f64; AIRCRAFT_PARAM_LEN]; LANES] =
            core::array::from_fn(|k| setups[k].params);
        let mut outcome: [Option<Outcome>; LANES] = Default::default();
        let mut x0 = [[0.0; STATE_LEN]; LANES];
        let mut base = [[0.0; CONTROL_LEN]; LANES];
        match scenario.initial {
            InitialState::Trim { request, .. } => {
                let request = wings_level(&request);
                let requests: [TrimRequest; LANES] =
                    core::array::from_fn(|k| setups[k].request.unwrap_or(request));
                let trims = trim_lanes(&params, &file_limits(&self.aircraft), &requests);
                for (k, trim) in trims.into_iter().enumerate() {
                    match trim {
                        // As `simulate`: the trim state plus the perturbation.
                        Ok(point) => {
                            x0[k] = core::array::from_fn(|i| point.state[i] + setups[k].start[i]);
                            base[k] = point.controls;
                        }
                        Err(error) => outcome[k] = Some(Outcome::NoTrim(error)),
                    }
                }
            }
            InitialState::State(_)
            | InitialState::Geodetic(_)
            | InitialState::WingsLevelTrim(_) => {
                for k in 0..LANES {
                    x0[k] = setups[k].start;
                }
            }
        }
        for (x, setup) in x0.iter_mut().zip(setups) {
            // Skipped at zero, so that an undispersed run keeps its bits.
            if setup.alpha != 0.0 {
                let speed = x[s::U].hypot(x[s::W]);
                let (sin, cos) = (x[s::W].atan2(x[s::U]) + setup.alpha).sin_cos();
                (x[s::U], x[s::W]) = (speed * cos, speed * sin);
            }
            for (value, offset) in x.iter_mut().zip(setup.offsets) {
                if let Some(offset) = offset {
                    *value += offset;
                }
            }
        }
        let mut runs: Vec<Run> = (0..LANES)
            .map(|_| Run {
                index: 0,
                values: Vec::new(),
                outcome: Outcome::Completed,
                samples: Vec::new(),
                saturated: [false; CONTROL_LEN],
                figures: figures(&[]),
            })
            .collect();
        // Lanes without a start fly a copy of one that has one (and are
        // not sampled); if none has, nothing flies.
        let Some(donor) = (0..LANES).find(|&k| outcome[k].is_none()) else {
            for (run, outcome) in runs.iter_mut().zip(outcome) {
                run.outcome = outcome.unwrap_or(Outcome::Completed);
            }
            return runs;
        };
        for k in 0..LANES {
            if outcome[k].is_some() {
                (x0[k], base[k], params[k]) = (x0[donor], base[donor], params[donor]);
            }
        }
        let p: [[f64; LANES]; AIRCRAFT_PARAM_LEN] =
            core::array::from_fn(|i| core::array::from_fn(|k| params[k][i]));
        let wind: [[f64; 3]; LANES] = core::array::from_fn(|k| setups[k].wind);
        let windy: [bool; LANES] = core::array::from_fn(|k| wind[k] != [0.0; 3]);
        let mut x = [0.0; BATCH_LEN];
        for k in 0..LANES {
            for i in 0..STATE_LEN {
                x[i * LANES + k] = x0[k][i];
            }
        }
        // The controls at `t`, clamped, and which were clamped in each lane.
        let controls_at = |t: f64| {
            let mut u = [[0.0; LANES]; CONTROL_LEN];
            let mut clamped = [[false; CONTROL_LEN]; LANES];
            for k in 0..LANES {
                let mut c = inputs_at(&base[k], &scenario.inputs, t);
                clamped[k] = clamp_to_travel(&mut c, &travel);
                for j in 0..CONTROL_LEN {
                    u[j][k] = c[j];
                }
            }
            (u, clamped)
        };
        let mut samples: [Vec<[f64; CHANNEL_LEN]>; LANES] = Default::default();
        let mut saturated = [[false; CONTROL_LEN]; LANES];
        let mut record = |x: &[f64; BATCH_LEN], t: f64, outcome: &[Option<Outcome>; LANES]| {
            let (u, _) = controls_at(t);
            let xs: [[f64; LANES]; STATE_LEN] =
                core::array::from_fn(|i| core::array::from_fn(|k| x[i * LANES + k]));
            let mut y = [[0.0; LANES]; AIR_DATA_LEN];
            aircraft_air_data::aircraft_air_data_batch(&xs, &u, &p, &mut y);
            for k in (0..LANES).filter(|&k| outcome[k].is_none()) {
                let state = output_state(&core::array::from_fn(|i| xs[i][k]));
                samples[k].push(core::array::from_fn(|c| {
                    if c < STATE_LEN {
                        state[c]
                    } else {
                        y[c - STATE_LEN][k]
                    }
                }));
            }
        };
        record(&x, 0.0, &outcome);
        let (ends, is_output) = segment_ends(scenario);
        let mut stepper = Stepper::new(self.integrator());
        for (i, pair) in ends.windows(2).enumerate() {
            let (t0, t1) = (pair[0], pair[1]);
            // Held over the segment, as `simulate` holds them.
            let (u, clamped) = controls_at(0.5 * (t0 + t1));
            for k in (0..LANES).filter(|&k| outcome[k].is_none()) {
                for j in 0..CONTROL_LEN {
                    saturated[k][j] |= clamped[k][j];
                }
            }
            let mut f = |x: &[f64; BATCH_LEN], xdot: &mut [f64; BATCH_LEN]| {
                let xs: [[f64; LANES]; STATE_LEN] =
                    core::array::from_fn(|i| core::array::from_fn(|k| x[i * LANES + k]));
                let mut rates = [[0.0; LANES]; STATE_LEN];
                aircraft_xdot::aircraft_xdot_batch(&xs, &u, &p, &mut rates);
                for k in (0..LANES).filter(|&k| windy[k]) {
                    rates[s::X_N][k] += wind[k][0];
                    rates[s::Y_E][k] += wind[k][1];
                    rates[s::Z_D][k] += wind[k][2];
                }
                for i in 0..STATE_LEN {
                    for k in 0..LANES {
                        xdot[i * LANES + k] = rates[i][k];
                    }
                }
            };
            // Whether each lane's state was refused in this segment, and
            // whether it was finite then.
            let mut refused: [Option<bool>; LANES] = [None; LANES];
            let mut accept = |next: &[f64; BATCH_LEN]| {
                for k in 0..LANES {
                    if outcome[k].is_some() || refused[k].is_some() {
                        continue;
                    }
                    let finite = (0..STATE_LEN).all(|i| next[i * LANES + k].is_finite());
                    if !finite || next[s::THETA * LANES + k].abs() > THETA_LIMIT_RAD {
                        refused[k] = Some(finite);
                    }
                }
                // The batch goes on; a refused lane is stopped below.
                true
            };
            let start = x;
            // Never fails: `accept` refuses nothing.
            let _ = stepper.segment(&mut f, &mut accept, t0, t1, &mut x);
            for (k, refused) in refused.iter().enumerate() {
                if let Some(finite) = refused {
                    let reason = if *finite {
                        StopReason::PitchNearVertical
                    } else {
                        StopReason::NonFinite
                    };
                    outcome[k] = Some(Outcome::Stopped { t: t1, reason });
                    // Frozen at its last good output so it stays finite.
                    for i in 0..STATE_LEN {
                        x[i * LANES + k] = start[i * LANES + k];
                    }
                }
            }
            if is_output[i + 1] {
                record(&x, t1, &outcome);
            }
            if outcome.iter().all(Option::is_some) {
                break;
            }
        }
        for (k, run) in runs.iter_mut().enumerate() {
            run.outcome = outcome[k].take().unwrap_or(Outcome::Completed);
            run.samples = core::mem::take(&mut samples[k]);
            run.saturated = saturated[k];
            run.figures = figures(&run.samples);
        }
        runs
    }
}

/// Where one run starts and what it flies, from its sampled values.
#[derive(Clone, Copy, Debug)]
struct Setup {
    /// The aircraft's kernel parameters.
    params: [f64; AIRCRAFT_PARAM_LEN],
    /// The trim request (trim starts only).
    request: Option<TrimRequest>,
    /// Added to the trim state (the file's perturbation), or the explicit
    /// start state.
    start: [f64; STATE_LEN],
    /// Added to the angle of attack, rad.
    alpha: f64,
    /// Added to each state entry (only where dispersed).
    offsets: [Option<f64>; STATE_LEN],
    /// Steady wind, NED, m/s.
    wind: [f64; 3],
}

/// The wings-level request of a straight steady one (`new` refuses the rest).
fn wings_level(request: &crate::trim::steady::SteadyRequest) -> TrimRequest {
    TrimRequest {
        speed: request.speed,
        altitude: request.altitude,
        gamma: request.gamma,
    }
}

/// The coefficient-form aircraft whose batched kernels the lanes fly, if
/// the scenario flies one (its vehicle's file is an [`Aircraft`]).
pub(crate) fn lanes_aircraft(scenario: &Scenario) -> Option<Aircraft> {
    match &scenario.vehicle {
        Vehicle::Model { vehicle, .. } => vehicle.file_any().downcast_ref::<Aircraft>().cloned(),
        _ => None,
    }
}

/// What a scenario flies, in words.
fn flown(scenario: &Scenario) -> String {
    match &scenario.vehicle {
        Vehicle::Model { vehicle, .. } => {
            format!(
                "{} (`kind = \"{}\"`)",
                vehicle.kind().what,
                vehicle.kind().name
            )
        }
        _ => "a body without an aircraft file".to_owned(),
    }
}
