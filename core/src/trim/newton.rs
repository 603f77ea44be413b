//! The one Newton iteration of every trim: on r(z) = 0 of a steady-flight
//! trim kernel (`<vehicle>_trim_steady`: the residual and its exact
//! Jacobian ∂r/∂z), from a start, with the step shortened per unknown by
//! its unit and a halving line search.
//!
//! It is written as a state machine ([`Newton`]): the caller evaluates the
//! kernel at [`Newton::point`] and hands the result to [`Newton::take`]
//! until [`Newton::outcome`] is set. [`solve`] drives one with a scalar
//! kernel; `batch.rs` drives four, one per lane of a batched kernel, whose
//! lanes compute the scalar kernel's bits, so a lane's answer is the scalar
//! trim's.
//!
//! It is generic over the number of unknowns, as nalgebra's dimensions are:
//! `Const<6>` for the aircraft's own steady kernel (its vectors and LU on
//! the stack, unrolled), `Dyn` for a vehicle whose count comes from its
//! registry entry.

use nalgebra::allocator::Allocator;
use nalgebra::{DMatrix, DVector, DefaultAllocator, Dim, DimMin, OMatrix, OVector, U1};

use super::{MAX_ITERATIONS, RESIDUAL_TOLERANCE};

/// Iterations before giving up: the steady trim's kernels have more
/// unknowns and rougher tables than the first wings-level trim had.
const ITERATIONS: usize = MAX_ITERATIONS * 2;
/// Halvings of a step before the line search takes it anyway.
const MAX_HALVINGS: usize = 30;

/// The largest Newton step (before the line search) for an unknown of `unit`.
fn max_step(unit: &str) -> f64 {
    match unit {
        "rad" => 0.1,
        "%" => 20.0,
        _ => 0.2,
    }
}

/// The root, its residual (largest |rᵢ|) and the iterations taken, or the
/// iterations and the smallest residual reached.
pub(crate) type Outcome<D> = Result<(OVector<f64, D>, f64, usize), (usize, f64)>;

/// A number of unknowns, and what nalgebra needs to solve for that many.
pub(crate) trait Unknowns: Dim + DimMin<Self, Output = Self> {}
impl<D: Dim + DimMin<D, Output = D>> Unknowns for D {}

/// Where the iteration stands.
#[derive(Clone, Debug)]
enum Phase<D: Unknowns>
where
    DefaultAllocator: Allocator<D>,
{
    /// Waiting for the residual at the start.
    Start,
    /// Waiting for the residual at `z + step`, after `halvings` halvings.
    Candidate {
        step: OVector<f64, D>,
        candidate: OVector<f64, D>,
        halvings: usize,
    },
    Done(Outcome<D>),
}

/// One Newton iteration in progress.
#[derive(Clone, Debug)]
pub(crate) struct Newton<D: Unknowns>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    z: OVector<f64, D>,
    r: OVector<f64, D>,
    jacobian: OMatrix<f64, D, D>,
    max_steps: OVector<f64, D>,
    best: f64,
    iteration: usize,
    phase: Phase<D>,
}

impl<D: Unknowns> Newton<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// An iteration from `start`, whose unknowns have the kernel's `units`.
    pub(crate) fn new(start: OVector<f64, D>, units: &[&str]) -> Self {
        let d = start.shape_generic().0;
        let mut max_steps = OVector::from_element_generic(d, U1, max_step(""));
        for (step, unit) in max_steps.iter_mut().zip(units) {
            *step = max_step(unit);
        }
        Newton {
            r: OVector::zeros_generic(d, U1),
            jacobian: OMatrix::zeros_generic(d, d),
            z: start,
            max_steps,
            best: f64::INFINITY,
            iteration: 0,
            phase: Phase::Start,
        }
    }

    /// An iteration that is over before it starts (a lane with nothing to solve).
    pub(crate) fn finished(start: OVector<f64, D>, outcome: Outcome<D>) -> Self {
        let mut newton = Newton::new(start, &[]);
        newton.phase = Phase::Done(outcome);
        newton
    }

    /// The point to evaluate next (the last one once done).
    pub(crate) fn point(&self) -> &OVector<f64, D> {
        match &self.phase {
            Phase::Candidate { candidate, .. } => candidate,
            Phase::Start | Phase::Done(_) => &self.z,
        }
    }

    /// The result, once the iteration is over.
    pub(crate) fn outcome(&self) -> Option<&Outcome<D>> {
        match &self.phase {
            Phase::Done(outcome) => Some(outcome),
            _ => None,
        }
    }

    /// Takes the residual and its Jacobian at [`Self::point`].
    pub(crate) fn take(&mut self, r: OVector<f64, D>, jacobian: OMatrix<f64, D, D>) {
        match std::mem::replace(&mut self.phase, Phase::Start) {
            Phase::Done(outcome) => self.phase = Phase::Done(outcome),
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
                        candidate: &self.z + &step,
                        step,
                        halvings: halvings + 1,
                    };
                }
            }
        }
    }

    /// The top of the loop: test convergence, then propose a step.
    fn begin_iteration(&mut self) {
        let size = self.r.amax();
        if size.is_finite() {
            self.best = self.best.min(size);
        }
        self.phase = if !size.is_finite() {
            Phase::Done(Err((ITERATIONS, self.best)))
        } else if size <= RESIDUAL_TOLERANCE {
            Phase::Done(Ok((self.z.clone(), size, self.iteration)))
        } else if self.iteration == ITERATIONS {
            Phase::Done(Err((ITERATIONS, self.best)))
        } else {
            match self.step() {
                Some(step) => Phase::Candidate {
                    candidate: &self.z + &step,
                    step,
                    halvings: 0,
                },
                None => Phase::Done(Err((ITERATIONS, self.best))),
            }
        };
    }

    /// The Newton step J δ = −r, shortened so that no unknown moves more
    /// than its unit's largest step.
    fn step(&self) -> Option<OVector<f64, D>> {
        let step = match self.jacobian.clone().lu().solve(&-&self.r) {
            Some(step) => step,
            None => self.least_squares_step()?,
        };
        let shrink = (0..step.len())
            .map(|i| (step[i].abs() / self.max_steps[i]).max(1.0))
            .fold(1.0, f64::max);
        Some(step / shrink)
    }

    /// The least-squares step of a singular Jacobian. That is a region where
    /// a branch makes a residual independent of an unknown (the F-16's engine
    /// below military power with an afterburner command ignores the
    /// throttle): the step still moves the unknowns that matter, out of that
    /// region. Rare, so solved in dynamic storage, whatever `D` is.
    fn least_squares_step(&self) -> Option<OVector<f64, D>> {
        let n = self.r.len();
        let jacobian = DMatrix::from_column_slice(n, n, self.jacobian.as_slice());
        let r = DVector::from_column_slice(self.r.as_slice());
        let step = jacobian.svd(true, true).solve(&-r, 1e-12).ok()?;
        Some(OVector::from_column_slice_generic(
            self.r.shape_generic().0,
            U1,
            step.as_slice(),
        ))
    }
}

/// Newton from `start` on `residual(z) = (r, ∂r/∂z)`, for unknowns of `units`.
pub(crate) fn solve<D: Unknowns>(
    start: OVector<f64, D>,
    units: &[&str],
    mut residual: impl FnMut(&OVector<f64, D>) -> (OVector<f64, D>, OMatrix<f64, D, D>),
) -> Outcome<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let mut newton = Newton::new(start, units);
    loop {
        if let Some(outcome) = newton.outcome() {
            return outcome.clone();
        }
        let (r, jacobian) = residual(newton.point());
        newton.take(r, jacobian);
    }
}
