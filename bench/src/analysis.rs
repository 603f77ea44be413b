//! One trim + linearization + modes, a sweep of many conditions (scalar, and
//! batched as `flightgen sweep` runs it), and a Monte Carlo ensemble as
//! `flightgen montecarlo` flies it.

use flightgen::aircraft::Aircraft;
use flightgen::linearize::{linearize, Axes};
use flightgen::modes::{lateral_modes, longitudinal_modes};
use flightgen::trim::{trim, TrimRequest};
use rayon::prelude::*;

/// What one condition gives: trim unknowns and the short-period and dutch
/// roll eigenvalue magnitudes (to compare with Python).
#[derive(Clone, Copy, Debug)]
pub struct Outcome {
    pub alpha: f64,
    pub elevator: f64,
    pub throttle: f64,
    /// Eigenvalues of the body-axis longitudinal and lateral A, sorted by
    /// (re, im) (the same A Python forms).
    pub eigenvalues: [(f64, f64); 8],
}

/// Trim, body- and stability-axis linearization, and both sets of modes.
pub fn analyse(aircraft: &Aircraft, request: &TrimRequest) -> Option<Outcome> {
    let point = trim(aircraft, request).ok()?;
    let model = linearize(aircraft, &point, Axes::Stability);
    let longitudinal = longitudinal_modes(&model.longitudinal().a).ok()?;
    let lateral = lateral_modes(&model.lateral().a).ok()?;
    std::hint::black_box((&longitudinal, &lateral));
    let body = linearize(aircraft, &point, Axes::Body);
    let mut eigenvalues = [(0.0, 0.0); 8];
    for (slot, lambda) in eigenvalues.iter_mut().zip(
        flightgen::modes::eigenvalues(&body.longitudinal().a)
            .into_iter()
            .chain(flightgen::modes::eigenvalues(&body.lateral().a)),
    ) {
        *slot = (lambda.re, lambda.im);
    }
    eigenvalues[..4].sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    eigenvalues[4..].sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    Some(Outcome {
        alpha: point.alpha,
        elevator: point.elevator,
        throttle: point.throttle,
        eigenvalues,
    })
}

/// Only what the timed figure does: trim, stability-axis linearization, modes.
pub fn trim_linearize_modes(aircraft: &Aircraft, request: &TrimRequest) -> bool {
    let Ok(point) = trim(aircraft, request) else {
        return false;
    };
    let model = linearize(aircraft, &point, Axes::Stability);
    let longitudinal = longitudinal_modes(&model.longitudinal().a);
    let lateral = lateral_modes(&model.lateral().a);
    std::hint::black_box((&longitudinal, &lateral));
    longitudinal.is_ok() && lateral.is_ok()
}

/// The sweep grid: `n` conditions over speed 180–260 m/s and altitude
/// 6–13 km, level flight.
pub fn sweep_grid(n: usize) -> Vec<TrimRequest> {
    let side = (n as f64).sqrt().ceil() as usize;
    (0..n)
        .map(|k| {
            let (i, j) = (k % side, k / side);
            TrimRequest {
                speed: 180.0 + 80.0 * i as f64 / (side - 1).max(1) as f64,
                altitude: 6_000.0 + 7_000.0 * j as f64 / (side - 1).max(1) as f64,
                gamma: 0.0,
            }
        })
        .collect()
}

/// Runs the sweep on the rayon pool; returns how many conditions trimmed.
pub fn sweep(aircraft: &Aircraft, grid: &[TrimRequest]) -> usize {
    grid.par_iter()
        .filter(|request| trim_linearize_modes(aircraft, request))
        .count()
}

/// The sweep as `flightgen sweep` runs it: `flightgen::sweep::sweep_map`,
/// batches of lanes on the batched trim and fused kernels, modes per lane,
/// on rayon's pool; returns how many conditions trimmed.
pub fn sweep_batched(aircraft: &Aircraft, grid: &[TrimRequest]) -> usize {
    flightgen::sweep::sweep_map(aircraft, grid, Axes::Stability, |_, point| point.is_ok())
        .into_iter()
        .filter(|&trimmed| trimmed)
        .count()
}

/// The Monte Carlo scenario of the targets: the 747 elevator doublet with
/// its dispersions.
pub const MONTECARLO_SCENARIO: &str = "core/scenarios/b747-elevator-doublet-dispersed.toml";

/// `runs` dispersed runs of `mc` under seed 1, as `flightgen montecarlo`
/// flies them (batches on the batched ẋ, rayon's pool, percentile bands);
/// returns how many runs completed.
pub fn montecarlo(mc: &flightgen::simulate::montecarlo::MonteCarlo, runs: u64) -> usize {
    let ensemble = mc.fly(1, runs, false, &|_| {});
    ensemble
        .runs
        .iter()
        .filter(|run| {
            matches!(
                run.outcome,
                flightgen::simulate::montecarlo::Outcome::Completed
            )
        })
        .count()
}
