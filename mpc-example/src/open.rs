//! The thin adapter between a [`Problem`] and OpEn: its closures in OpEn's
//! signatures, `Fn(&[f64], &mut f64)` and `Fn(&[f64], &mut [f64])`
//! returning `Result<(), SolverError>`, and one PANOC solve. The kernels
//! and the problem know nothing of OpEn; this file is all that does.

use optimization_engine::constraints::Rectangle;
use optimization_engine::panoc::{PANOCCache, PANOCOptimizer};
use optimization_engine::SolverError;

use crate::problem::{Problem, VARIABLES};

/// PANOC's limit on iterations per solve.
pub const MAX_ITERATIONS: usize = 500;
/// Tolerance on PANOC's fixed-point residual (the decision variables' units).
pub const TOLERANCE: f64 = 1e-6;
/// L-BFGS memory.
pub const LBFGS_MEMORY: usize = 10;

/// The cost closure OpEn calls.
pub fn cost<'a>(
    problem: &'a Problem<'a>,
) -> impl Fn(&[f64], &mut f64) -> Result<(), SolverError> + 'a {
    move |w, cost| {
        *cost = problem.cost(w);
        finite(cost.is_finite(), "the MPC cost is not finite")
    }
}

/// The gradient closure OpEn calls.
pub fn gradient<'a>(
    problem: &'a Problem<'a>,
) -> impl Fn(&[f64], &mut [f64]) -> Result<(), SolverError> + 'a {
    move |w, gradient| {
        problem.gradient(w, gradient);
        finite(
            gradient.iter().all(|g| g.is_finite()),
            "the MPC gradient is not finite",
        )
    }
}

fn finite(ok: bool, what: &'static str) -> Result<(), SolverError> {
    if ok {
        Ok(())
    } else {
        Err(SolverError::NotFiniteComputation(what))
    }
}

/// A fresh PANOC cache for the problem's size.
pub fn cache() -> PANOCCache<f64> {
    PANOCCache::new(VARIABLES, TOLERANCE, LBFGS_MEMORY)
}

/// What one solve did.
#[derive(Clone, Copy, Debug)]
pub struct Solved {
    pub iterations: usize,
    pub converged: bool,
    pub cost: f64,
}

/// Solves `problem` by PANOC from the warm start `w`, which it overwrites.
pub fn solve(
    problem: &Problem,
    cache: &mut PANOCCache<f64>,
    w: &mut [f64; VARIABLES],
) -> Result<Solved, SolverError> {
    let (low, high) = problem.bounds();
    let bounds = Rectangle::new(Some(&low), Some(&high));
    let open = optimization_engine::Problem::new(&bounds, gradient(problem), cost(problem));
    let status = PANOCOptimizer::new(open, cache)
        .with_max_iter(MAX_ITERATIONS)
        .solve(w)?;
    Ok(Solved {
        iterations: status.iterations(),
        converged: status.has_converged(),
        cost: status.cost_value(),
    })
}
