//! Trim at [`LANES`] independent conditions at once, on the batched
//! steady-flight kernel `aircraft_trim_steady_batch`.
//!
//! Each lane runs the one Newton iteration of every trim ([`super::newton`])
//! from the scalar trim's start: every round evaluates the kernel once for
//! all lanes, at each lane's own next point, and each lane then takes its
//! own scalar decision (LU solve, step shortening, backtracking). A lane
//! that has converged or failed keeps evaluating its last point, and its
//! result no longer changes. Because each lane of the batched kernel
//! computes the scalar kernel's bits, each lane's answer is the scalar
//! trim's, and the limit checks and the diagnosis of a point that does not
//! trim are the scalar code's own ([`super::finish`], `diagnosis`).

use nalgebra::Vector3;

use super::newton::{Newton, Outcome};
use super::{
    check_params_and_limits, check_request, diagnosis, finish, steady_jacobian, steady_unknowns,
    straight_condition, wings_level_unknowns, TrimError, TrimLimits, TrimPoint, TrimRequest, START,
};
use super::{SteadyResidual, SteadyUnknownCount};
use crate::aircraft::Aircraft;
use crate::generated::aircraft_trim_steady as kernel;
use crate::layout::AIRCRAFT_PARAM_LEN;

/// Conditions per batch: 4 f64 lanes fill an AVX2 register.
pub const LANES: usize = 4;

/// The trim limits an aircraft file gives, as [`super::trim`] takes them.
pub fn file_limits(aircraft: &Aircraft) -> TrimLimits {
    let limits = &aircraft.limits;
    TrimLimits {
        alpha: (limits.alpha_min, limits.alpha_max),
        elevator: (limits.elevator_min, limits.elevator_max),
        throttle: (limits.throttle_min, limits.throttle_max),
    }
}

/// The kernel's arguments of every lane, lane-minor: `rows[i][k]` is row i of lane k.
fn lanes_of<const R: usize>(row: impl Fn(usize, usize) -> f64) -> [[f64; LANES]; R] {
    core::array::from_fn(|i| core::array::from_fn(|k| row(i, k)))
}

/// Newton's method in every lane; a lane whose `active` is false starts
/// done and its outcome is meaningless.
fn newton_lanes(
    params: &[[f64; AIRCRAFT_PARAM_LEN]; LANES],
    requests: &[TrimRequest; LANES],
    active: [bool; LANES],
) -> [Outcome<SteadyUnknownCount>; LANES] {
    let start = steady_unknowns(&Vector3::from(START));
    let mut lanes: [Newton<SteadyUnknownCount>; LANES] =
        core::array::from_fn(|k| match active[k] {
            true => Newton::new(start, &kernel::Z_ROW_UNITS),
            false => Newton::finished(start, Err((0, f64::NAN))),
        });
    let p = lanes_of::<AIRCRAFT_PARAM_LEN>(|i, k| params[k][i]);
    let c = lanes_of::<{ kernel::C_NROW }>(|i, k| straight_condition(&requests[k])[i]);
    let mut r = [[0.0; LANES]; kernel::R_NROW];
    let mut dr_dz = [[0.0; LANES]; kernel::DR_DZ_NNZ];
    let mut x = [[0.0; LANES]; kernel::X_TRIM_NNZ];
    while !lanes.iter().all(|lane| lane.outcome().is_some()) {
        let z = lanes_of::<{ kernel::Z_NROW }>(|i, k| lanes[k].point()[i]);
        kernel::aircraft_trim_steady_batch(&z, &c, &p, &mut r, &mut dr_dz, &mut x);
        for (k, lane) in lanes.iter_mut().enumerate() {
            let residual = SteadyResidual::from_fn(|i, _| r[i][k]);
            lane.take(
                residual,
                steady_jacobian(&core::array::from_fn(|n| dr_dz[n][k])),
            );
        }
    }
    lanes.map(|lane| match lane.outcome() {
        Some(outcome) => *outcome,
        // The loop above ends only when every lane is done.
        None => Err((0, f64::NAN)),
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
        match &outcomes[k] {
            Ok((z, residual, iterations)) => finish(
                params,
                limits,
                request,
                &wings_level_unknowns(z),
                *residual,
                *iterations,
            ),
            Err((iterations, residual)) => Err(diagnosis::no_root(
                params,
                limits,
                request,
                *iterations,
                *residual,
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
