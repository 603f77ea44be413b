//! Trim at [`LANES`] independent conditions at once, on the batched trim
//! kernel `aircraft_trim_batch`.
//!
//! Each lane runs exactly the scalar Newton iteration of [`super::trim_with_limits`]
//! (same start, step limits, line search, tolerances and iteration count),
//! written as a per-lane state machine: every round evaluates the kernel once
//! for all lanes, at each lane's own next point, and each lane then takes
//! its own scalar decision (LU solve, step shortening, backtracking). A lane
//! that has converged or failed is masked: it keeps evaluating its last
//! point, and its result no longer changes. Because each lane of the batched
//! kernel computes the scalar kernel's bits, each lane's answer is the
//! scalar trim's, and the limit checks and the diagnosis of a point that does
//! not trim are the scalar code's own ([`super::finish`], `diagnosis`).

use nalgebra::{Matrix3, Vector3};

use super::{
    check_params_and_limits, check_request, diagnosis, finish, TrimError, TrimLimits, TrimPoint,
    TrimRequest, MAX_ITERATIONS, MAX_STEP, RESIDUAL_TOLERANCE,
};
use crate::aircraft::Aircraft;
use crate::generated::aircraft_trim;
use crate::layout::AIRCRAFT_PARAM_LEN;

/// Conditions per batch: 4 f64 lanes fill an AVX2 register.
pub const LANES: usize = 4;

/// The scalar trim's starting point (α, δe, δT): see [`super::trim_with_limits`].
const START: [f64; 3] = [0.05, 0.0, 0.5];

/// Backtracking halvings per Newton step, as in the scalar line search.
const MAX_HALVINGS: usize = 20;

/// The trim limits an aircraft file gives, as [`super::trim`] takes them.
pub fn file_limits(aircraft: &Aircraft) -> TrimLimits {
    let limits = &aircraft.limits;
    TrimLimits {
        alpha: (limits.alpha_min, limits.alpha_max),
        elevator: (limits.elevator_min, limits.elevator_max),
        throttle: (limits.throttle_min, limits.throttle_max),
    }
}

/// Where one lane's Newton iteration stands.
#[derive(Clone, Copy)]
enum Phase {
    /// Waiting for the residual at the starting point.
    Start,
    /// Waiting for the residual at `candidate = z + step`, after `halvings`
    /// halvings of the step.
    Candidate {
        step: Vector3<f64>,
        candidate: Vector3<f64>,
        halvings: usize,
    },
    /// Finished, with what the scalar `newton` would return.
    Done(Outcome),
}

/// One lane of the iteration: the scalar `newton`'s variables.
#[derive(Clone, Copy)]
struct Lane {
    z: Vector3<f64>,
    r: Vector3<f64>,
    jacobian: Matrix3<f64>,
    best: f64,
    iteration: usize,
    phase: Phase,
}

impl Lane {
    fn new() -> Self {
        Lane {
            z: Vector3::from(START),
            r: Vector3::zeros(),
            jacobian: Matrix3::zeros(),
            best: f64::INFINITY,
            iteration: 0,
            phase: Phase::Start,
        }
    }

    /// The point this lane wants evaluated next (its last one once done).
    fn point(&self) -> Vector3<f64> {
        match self.phase {
            Phase::Candidate { candidate, .. } => candidate,
            Phase::Start | Phase::Done(_) => self.z,
        }
    }

    fn done(&self) -> bool {
        matches!(self.phase, Phase::Done(_))
    }

    /// Takes the residual and Jacobian at [`Self::point`].
    fn take(&mut self, r: Vector3<f64>, jacobian: Matrix3<f64>) {
        match self.phase {
            Phase::Done(_) => {}
            Phase::Start => {
                (self.r, self.jacobian) = (r, jacobian);
                self.begin_iteration();
            }
            Phase::Candidate {
                step,
                candidate,
                halvings,
            } => {
                let better = r.amax().is_finite() && r.norm() < self.r.norm();
                if better || halvings == MAX_HALVINGS {
                    self.z = candidate;
                    (self.r, self.jacobian) = (r, jacobian);
                    self.iteration += 1;
                    self.begin_iteration();
                } else {
                    let step = step * 0.5;
                    self.phase = Phase::Candidate {
                        step,
                        candidate: self.z + step,
                        halvings: halvings + 1,
                    };
                }
            }
        }
    }

    /// The top of the scalar loop: test convergence, then propose a step.
    fn begin_iteration(&mut self) {
        let failed = |lane: &Lane| Phase::Done(Err((MAX_ITERATIONS, lane.best)));
        let size = self.r.amax();
        if !size.is_finite() {
            self.phase = failed(self);
            return;
        }
        self.best = self.best.min(size);
        if size <= RESIDUAL_TOLERANCE {
            self.phase = Phase::Done(Ok((self.z, size, self.iteration)));
            return;
        }
        if self.iteration == MAX_ITERATIONS {
            self.phase = failed(self);
            return;
        }
        let Some(step) = super::newton_step(&self.jacobian, &self.r) else {
            self.phase = failed(self);
            return;
        };
        let shrink = (0..3)
            .map(|i| (step[i].abs() / MAX_STEP[i]).max(1.0))
            .fold(1.0, f64::max);
        let step = step / shrink;
        self.phase = Phase::Candidate {
            step,
            candidate: self.z + step,
            halvings: 0,
        };
    }
}

/// What the scalar `newton` returns: the root, its residual and the
/// iterations, or the iterations and the smallest residual reached.
type Outcome = Result<(Vector3<f64>, f64, usize), (usize, f64)>;

/// Newton's method in every lane; a lane whose `active` is false starts done
/// and its outcome is meaningless.
fn newton_lanes(
    params: &[[f64; AIRCRAFT_PARAM_LEN]; LANES],
    requests: &[TrimRequest; LANES],
    active: [bool; LANES],
) -> [Outcome; LANES] {
    let mut lanes = [Lane::new(); LANES];
    for (lane, &active) in lanes.iter_mut().zip(&active) {
        if !active {
            lane.phase = Phase::Done(Err((0, f64::NAN)));
        }
    }
    let mut p = [[0.0; LANES]; AIRCRAFT_PARAM_LEN];
    let mut c = [[0.0; LANES]; 3];
    for k in 0..LANES {
        for (i, row) in p.iter_mut().enumerate() {
            row[k] = params[k][i];
        }
        c[0][k] = requests[k].speed;
        c[1][k] = requests[k].altitude;
        c[2][k] = requests[k].gamma;
    }
    const _: () = assert!(aircraft_trim::DR_DZ_NNZ == 9);
    let (mut r, mut dr_dz) = ([[0.0; LANES]; 3], [[0.0; LANES]; 9]);
    while !lanes.iter().all(Lane::done) {
        let mut z = [[0.0; LANES]; 3];
        for (k, lane) in lanes.iter().enumerate() {
            let point = lane.point();
            for (i, row) in z.iter_mut().enumerate() {
                row[k] = point[i];
            }
        }
        aircraft_trim::aircraft_trim_batch(&z, &c, &p, &mut r, &mut dr_dz);
        for (k, lane) in lanes.iter_mut().enumerate() {
            let residual = Vector3::new(r[0][k], r[1][k], r[2][k]);
            // Column-major 3×3, as the scalar `residual_and_jacobian` reads it.
            let jacobian = Matrix3::from_fn(|i, j| dr_dz[3 * j + i][k]);
            lane.take(residual, jacobian);
        }
    }
    lanes.map(|lane| match lane.phase {
        Phase::Done(outcome) => outcome,
        // The loop above ends only when every lane is done.
        Phase::Start | Phase::Candidate { .. } => Err((0, f64::NAN)),
    })
}

/// [`super::trim_with_limits`] at `LANES` conditions at once, each with its
/// own kernel parameters (a Monte Carlo run's dispersed aircraft, or the same
/// aircraft in every lane). Each lane's result equals the scalar trim's of
/// that lane.
pub fn trim_lanes(
    params: &[[f64; AIRCRAFT_PARAM_LEN]; LANES],
    limits: &TrimLimits,
    requests: &[TrimRequest; LANES],
) -> [Result<TrimPoint, TrimError>; LANES] {
    let checked: [Result<(), TrimError>; LANES] = core::array::from_fn(|k| {
        check_request(&requests[k])?;
        check_params_and_limits(&params[k], limits)
    });
    let active = core::array::from_fn(|k| checked[k].is_ok());
    // A lane with an invalid request is done before it starts; its kernel
    // values (whatever they are) stay in its lane.
    let outcomes = newton_lanes(params, requests, active);
    core::array::from_fn(|k| {
        checked[k].clone()?;
        let (params, request) = (&params[k], &requests[k]);
        match outcomes[k] {
            Ok((z, residual, iterations)) => {
                finish(params, limits, request, &z, residual, iterations)
            }
            Err((iterations, residual)) => Err(diagnosis::no_root(
                params, limits, request, iterations, residual,
            )),
        }
    })
}

/// [`super::trim`] at every request, `LANES` at a time on the batched kernel
/// (the last batch padded with copies of its first request, whose results
/// are dropped). Each result equals the scalar trim's of that request.
pub fn trim_many(
    aircraft: &Aircraft,
    requests: &[TrimRequest],
) -> Vec<Result<TrimPoint, TrimError>> {
    let params = [aircraft.params(); LANES];
    let limits = file_limits(aircraft);
    let mut out = Vec::with_capacity(requests.len());
    for chunk in requests.chunks(LANES) {
        let batch: [TrimRequest; LANES] =
            core::array::from_fn(|k| *chunk.get(k).unwrap_or(&chunk[0]));
        out.extend(
            trim_lanes(&params, &limits, &batch)
                .into_iter()
                .take(chunk.len()),
        );
    }
    out
}
