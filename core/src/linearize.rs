//! Linearization at trim, from the generated (exact) Jacobians.
//!
//! In body axes, `A = ∂ẋ/∂x` and `B = ∂ẋ/∂u` at the trim point, straight from
//! the fused kernel.
//!
//! In stability axes the state is re-expressed in axes rotated about y by the
//! trim angle of attack α0, so that x_s lies along the trim velocity. Near the
//! trim point this is a change of coordinates `x_s = h(x)`, so the stability
//! model is the similarity transform `A_s = H A H⁻¹`, `B_s = H B` with
//! `H = ∂h/∂x`:
//!
//! - velocities and rates: `(u_s, w_s) = (u cos α0 + w sin α0, −u sin α0 + w cos α0)`,
//!   the same for `(p_s, r_s)`; v and q are unchanged;
//! - attitude: the small rotation that perturbs the body perturbs the stability
//!   frame by the same vector, re-expressed through α0, which gives
//!   `Δφ_s = Δφ cos θ0 / cos γ`, `Δθ_s = Δθ`, `Δψ_s = Δψ − Δφ sin α0 / cos γ`;
//! - positions are unchanged.
//!
//! The transform carries the inertia with it: the source text's "re-evaluate
//! Ix, Iz and Ixz for each equilibrium" is what `H A H⁻¹` does to the moment
//! equations. The tests' closed-form stability derivatives
//! (`flightgen_tests::reference::stability_derivatives`) do the same
//! explicitly, and the tests hold the two together.

use nalgebra::SMatrix;

use crate::aircraft::Aircraft;
use crate::derivatives::StateSpace;
use crate::generated::aircraft_fused;
use crate::layout::{control_index as c, state_index as s, CONTROL_LEN, STATE_LEN};
use crate::sparse::{scatter_ccs, Sparsity};
use crate::trim::TrimPoint;

pub mod batch;
mod model;

pub use model::{linearize_vehicle, LinearModel};

/// Which axes the velocity, rate and attitude states are expressed in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axes {
    /// Body axes, as the kernels use them.
    Body,
    /// Stability axes at the trim angle of attack.
    Stability,
}

/// State indices of the longitudinal subsystem: (u, w, q, θ).
pub const LONGITUDINAL_STATES: [usize; 4] = [s::U, s::W, s::Q, s::THETA];
/// Control indices of the longitudinal subsystem: (δe, δT).
pub const LONGITUDINAL_CONTROLS: [usize; 2] = [c::ELEVATOR, c::THROTTLE];
/// State indices of the lateral-directional subsystem: (v, p, r, φ).
pub const LATERAL_STATES: [usize; 4] = [s::V, s::P, s::R, s::PHI];
/// Control indices of the lateral-directional subsystem: (δa, δr).
pub const LATERAL_CONTROLS: [usize; 2] = [c::AILERON, c::RUDDER];

/// The full linear model `Δẋ = A Δx + B Δu` at a trim point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linearization {
    /// Axes of the velocity, rate and attitude states.
    pub axes: Axes,
    /// ∂ẋ/∂x, rows and columns in the order of
    /// [`STATE_NAMES`](crate::layout::STATE_NAMES).
    pub a: SMatrix<f64, STATE_LEN, STATE_LEN>,
    /// ∂ẋ/∂u, columns in the order of [`CONTROL_NAMES`](crate::layout::CONTROL_NAMES).
    pub b: SMatrix<f64, STATE_LEN, CONTROL_LEN>,
}

impl Linearization {
    /// The (u, w, q, θ) block with controls (δe, δT).
    pub fn longitudinal(&self) -> StateSpace {
        self.subsystem(&LONGITUDINAL_STATES, &LONGITUDINAL_CONTROLS)
    }

    /// The (v, p, r, φ) block with controls (δa, δr).
    pub fn lateral(&self) -> StateSpace {
        self.subsystem(&LATERAL_STATES, &LATERAL_CONTROLS)
    }

    fn subsystem(&self, states: &[usize; 4], controls: &[usize; 2]) -> StateSpace {
        subsystem(&self.a, &self.b, states, controls)
    }

    /// Largest magnitude among the entries coupling the longitudinal and
    /// lateral subsystems (both directions, states and controls). Zero, up to
    /// rounding, at a symmetric equilibrium.
    pub fn coupling(&self) -> f64 {
        let mut largest = 0.0_f64;
        for (rows, cols, controls) in [
            (&LONGITUDINAL_STATES, &LATERAL_STATES, &LATERAL_CONTROLS),
            (
                &LATERAL_STATES,
                &LONGITUDINAL_STATES,
                &LONGITUDINAL_CONTROLS,
            ),
        ] {
            for &i in rows {
                for &j in cols {
                    largest = largest.max(self.a[(i, j)].abs());
                }
                for &j in controls {
                    largest = largest.max(self.b[(i, j)].abs());
                }
            }
        }
        largest
    }
}

/// The 4×4 block of `a` on `states`, with the columns of `b` on `controls`.
pub(crate) fn subsystem<const NX: usize, const NU: usize>(
    a: &SMatrix<f64, NX, NX>,
    b: &SMatrix<f64, NX, NU>,
    states: &[usize; 4],
    controls: &[usize; 2],
) -> StateSpace {
    StateSpace {
        a: SMatrix::from_fn(|i, j| a[(states[i], states[j])]),
        b: Some(SMatrix::from_fn(|i, j| b[(states[i], controls[j])])),
    }
}

/// The (x, z) component pairs that rotate through α0: velocity and rate.
const ROTATED_PAIRS: [(usize, usize); 2] = [(s::U, s::W), (s::P, s::R)];

/// The entries of `H` (or `H⁻¹`) that differ from the identity: for each of
/// [`TRANSFORMED_PAIRS`] `(i, k)`, the 2×2 block `[[h_ii, h_ik], [h_ki, h_kk]]`.
/// Everything else of the 12×12 matrix is the identity's, so the products
/// with it are done on these blocks alone ([`left_multiply`],
/// [`right_multiply`]) and the dense matrix is built only when asked for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct PairBlocks([[[f64; 2]; 2]; 3]);

impl PairBlocks {
    /// `H = ∂x_s/∂x`'s blocks.
    fn forward(alpha0: f64, gamma: f64) -> Self {
        let (sin, cos) = alpha0.sin_cos();
        let theta0 = alpha0 + gamma;
        let rotation = [[cos, sin], [-sin, cos]];
        // Rows and columns (φ, ψ): Δφ_s = Δφ cos θ0 / cos γ, Δψ_s = Δψ − Δφ sin α0 / cos γ.
        let attitude = [[theta0.cos() / gamma.cos(), 0.0], [-sin / gamma.cos(), 1.0]];
        PairBlocks([rotation, rotation, attitude])
    }

    /// `H⁻¹`'s blocks, written out rather than inverted numerically.
    fn inverse(alpha0: f64, gamma: f64) -> Self {
        let (sin, cos) = alpha0.sin_cos();
        let theta0 = alpha0 + gamma;
        let rotation = [[cos, -sin], [sin, cos]];
        // Δφ = Δφ_s cos γ / cos θ0;  Δψ = Δψ_s + Δφ sin α0 / cos γ.
        let attitude = [[gamma.cos() / theta0.cos(), 0.0], [sin / theta0.cos(), 1.0]];
        PairBlocks([rotation, rotation, attitude])
    }

    /// The dense 12×12 matrix.
    fn dense(&self) -> SMatrix<f64, STATE_LEN, STATE_LEN> {
        let mut h = SMatrix::<f64, STATE_LEN, STATE_LEN>::identity();
        for ((i, k), block) in TRANSFORMED_PAIRS.into_iter().zip(&self.0) {
            h[(i, i)] = block[0][0];
            h[(i, k)] = block[0][1];
            h[(k, i)] = block[1][0];
            h[(k, k)] = block[1][1];
        }
        h
    }
}

/// `H = ∂x_s/∂x` at a trim with angle of attack `alpha0` and flight-path
/// angle `gamma` (rad).
pub fn stability_transform(alpha0: f64, gamma: f64) -> SMatrix<f64, STATE_LEN, STATE_LEN> {
    PairBlocks::forward(alpha0, gamma).dense()
}

/// Inverse of [`stability_transform`], written out rather than inverted
/// numerically.
pub fn stability_transform_inverse(alpha0: f64, gamma: f64) -> SMatrix<f64, STATE_LEN, STATE_LEN> {
    PairBlocks::inverse(alpha0, gamma).dense()
}

/// Turns the body-axis `(a, b)` into the stability-axis model
/// `(H A H⁻¹, H B)`, in place. The first 12 states are the shared ones;
/// a vehicle's extra states (the F-16's engine power) are not rotated, so
/// `H` is the identity on them.
pub(crate) fn to_stability_axes<const NX: usize, const NU: usize>(
    a: &mut SMatrix<f64, NX, NX>,
    b: &mut SMatrix<f64, NX, NU>,
    alpha0: f64,
    gamma: f64,
) {
    let h = PairBlocks::forward(alpha0, gamma);
    right_multiply(a, &PairBlocks::inverse(alpha0, gamma));
    left_multiply(&h, a);
    left_multiply(&h, b);
}

/// ẋ, ∂ẋ/∂x and ∂ẋ/∂u of the aircraft kernel at one point, the Jacobians
/// scattered into dense matrices.
pub fn evaluate_jacobians(
    aircraft: &Aircraft,
    state: &[f64; STATE_LEN],
    controls: &[f64; CONTROL_LEN],
) -> (
    [f64; STATE_LEN],
    SMatrix<f64, STATE_LEN, STATE_LEN>,
    SMatrix<f64, STATE_LEN, CONTROL_LEN>,
) {
    use aircraft_fused::{
        DXDOT_DU_COLIND, DXDOT_DU_NCOL, DXDOT_DU_NNZ, DXDOT_DU_NROW, DXDOT_DU_ROW, DXDOT_DX_COLIND,
        DXDOT_DX_NCOL, DXDOT_DX_NNZ, DXDOT_DX_NROW, DXDOT_DX_ROW,
    };
    const DXDOT_DX: Sparsity = Sparsity::new(
        DXDOT_DX_NROW,
        DXDOT_DX_NCOL,
        &DXDOT_DX_COLIND,
        &DXDOT_DX_ROW,
    );
    const DXDOT_DU: Sparsity = Sparsity::new(
        DXDOT_DU_NROW,
        DXDOT_DU_NCOL,
        &DXDOT_DU_COLIND,
        &DXDOT_DU_ROW,
    );
    let mut xdot = [0.0; STATE_LEN];
    let mut dxdot_dx = [0.0; DXDOT_DX_NNZ];
    let mut dxdot_du = [0.0; DXDOT_DU_NNZ];
    aircraft_fused::aircraft_fused(
        state,
        controls,
        &aircraft.params(),
        &mut xdot,
        &mut dxdot_dx,
        &mut dxdot_du,
    );
    let mut a = SMatrix::<f64, STATE_LEN, STATE_LEN>::zeros();
    let mut b = SMatrix::<f64, STATE_LEN, CONTROL_LEN>::zeros();
    scatter_ccs(&DXDOT_DX, &dxdot_dx, &mut a);
    scatter_ccs(&DXDOT_DU, &dxdot_du, &mut b);
    (xdot, a, b)
}

/// Why [`try_linearize`] returned no model.
#[derive(Clone, Debug, PartialEq)]
pub enum LinearizeError {
    /// An input is NaN or infinite.
    NonFiniteInput {
        /// `parameter`, `state`, `control`, `alpha` or `gamma`.
        what: &'static str,
        /// Index in its array (0 for a scalar); a parameter's index is as in
        /// [`AIRCRAFT_PARAM_NAMES`](crate::layout::AIRCRAFT_PARAM_NAMES).
        index: usize,
        /// The value.
        value: f64,
    },
    /// The inputs are finite but the model is not (an overflow, or a
    /// singular stability-axis transform at θ0 = ±90°).
    NonFiniteModel,
    /// Stability axes were asked for at a banked (turning) trim, where the
    /// transform's attitude rows, written for φ0 = 0, do not hold.
    StabilityAxesInTurn {
        /// The trim's bank angle φ0 (rad).
        phi: f64,
    },
}

impl core::fmt::Display for LinearizeError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            LinearizeError::NonFiniteInput { what, index, value } => write!(
                f,
                "cannot linearize: {what} {index} is {value}; every input must be a finite number"
            ),
            LinearizeError::NonFiniteModel => write!(
                f,
                "cannot linearize: the linear model has a NaN or infinite entry (the trim point is outside the model's range)"
            ),
            LinearizeError::StabilityAxesInTurn { phi } => write!(
                f,
                "stability axes are defined here for wings-level trims (straight flight or a pull-up), and this turn banks φ = {:.3}°: use --axes body",
                phi.to_degrees()
            ),
        }
    }
}

impl std::error::Error for LinearizeError {}

/// [`linearize`], with its inputs checked: a NaN or infinite parameter,
/// state, control, α0 or γ is an error, and so is a model with a non-finite
/// entry. [`linearize`] itself follows the kernels (NaN in gives NaN out).
pub fn try_linearize(
    aircraft: &Aircraft,
    trim: &TrimPoint,
    axes: Axes,
) -> Result<Linearization, LinearizeError> {
    let arrays: [(&'static str, &[f64]); 5] = [
        ("parameter", &aircraft.params()),
        ("state", &trim.state),
        ("control", &trim.controls),
        ("alpha", core::slice::from_ref(&trim.alpha)),
        ("gamma", core::slice::from_ref(&trim.request.gamma)),
    ];
    for (what, values) in arrays {
        if let Some((index, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(LinearizeError::NonFiniteInput { what, index, value });
        }
    }
    let model = linearize(aircraft, trim, axes);
    if model.a.iter().chain(model.b.iter()).all(|v| v.is_finite()) {
        Ok(model)
    } else {
        Err(LinearizeError::NonFiniteModel)
    }
}

/// The rows (and columns) where the stability transform differs from the
/// identity: the (u, w) and (p, r) rotations through α0, and φ, ψ.
const TRANSFORMED_PAIRS: [(usize, usize); 3] =
    [ROTATED_PAIRS[0], ROTATED_PAIRS[1], (s::PHI, s::PSI)];

/// `m ← h · m` for `h` of [`stability_transform`]'s shape (or its inverse):
/// the identity outside [`TRANSFORMED_PAIRS`], so only those row pairs are
/// mixed. A dense 12×12 product would spend ~1,700 multiplications on ten
/// entries.
fn left_multiply<const R: usize, const C: usize>(h: &PairBlocks, m: &mut SMatrix<f64, R, C>) {
    for ((i, k), block) in TRANSFORMED_PAIRS.into_iter().zip(&h.0) {
        for j in 0..C {
            let (mi, mk) = (m[(i, j)], m[(k, j)]);
            m[(i, j)] = block[0][0] * mi + block[0][1] * mk;
            m[(k, j)] = block[1][0] * mi + block[1][1] * mk;
        }
    }
}

/// `m ← m · h` for `h` of [`stability_transform`]'s shape: only the column
/// pairs of [`TRANSFORMED_PAIRS`] are mixed.
fn right_multiply<const R: usize, const C: usize>(m: &mut SMatrix<f64, R, C>, h: &PairBlocks) {
    for ((i, k), block) in TRANSFORMED_PAIRS.into_iter().zip(&h.0) {
        for row in 0..R {
            let (mi, mk) = (m[(row, i)], m[(row, k)]);
            m[(row, i)] = mi * block[0][0] + mk * block[1][0];
            m[(row, k)] = mi * block[0][1] + mk * block[1][1];
        }
    }
}

/// The exact linear model of `aircraft` at `trim` in the chosen axes. Like
/// the kernels it is built on, it never panics, and a NaN in the inputs gives
/// NaN entries; use [`try_linearize`] to get an error instead.
pub fn linearize(aircraft: &Aircraft, trim: &TrimPoint, axes: Axes) -> Linearization {
    let (_, mut a, mut b) = evaluate_jacobians(aircraft, &trim.state, &trim.controls);
    if axes == Axes::Stability {
        to_stability_axes(&mut a, &mut b, trim.alpha, trim.request.gamma);
    }
    Linearization { axes, a, b }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn structured_products_equal_dense_products_of_the_stability_transform() {
        let m = SMatrix::<f64, STATE_LEN, STATE_LEN>::from_fn(|i, j| {
            ((i * 7 + j * 3) % 11) as f64 - 5.0
        });
        let b =
            SMatrix::<f64, STATE_LEN, CONTROL_LEN>::from_fn(|i, j| ((i * 5 + j) % 7) as f64 - 3.0);
        for (alpha, gamma) in [(0.08, 0.0), (-0.15, 0.3), (0.3, -0.2)] {
            let h = stability_transform(alpha, gamma);
            let h_inv = stability_transform_inverse(alpha, gamma);
            // Every entry of H outside the transformed pairs is the identity's.
            for i in 0..STATE_LEN {
                for j in 0..STATE_LEN {
                    let in_pair = TRANSFORMED_PAIRS
                        .iter()
                        .any(|&(a, c)| (i == a || i == c) && (j == a || j == c));
                    if !in_pair {
                        let identity = if i == j { 1.0 } else { 0.0 };
                        assert_eq!(h[(i, j)], identity);
                        assert_eq!(h_inv[(i, j)], identity);
                    }
                }
            }
            let (blocks, blocks_inv) = (
                PairBlocks::forward(alpha, gamma),
                PairBlocks::inverse(alpha, gamma),
            );
            let product = |f: &dyn Fn(&mut SMatrix<f64, STATE_LEN, STATE_LEN>)| {
                let mut out = m;
                f(&mut out);
                out
            };
            let hm = product(&|m| left_multiply(&blocks, m));
            assert!((hm - h * m).amax() <= 1e-14 * m.amax());
            let mut hb = b;
            left_multiply(&blocks, &mut hb);
            assert!((hb - h * b).amax() <= 1e-14 * b.amax());
            let mh = product(&|m| right_multiply(m, &blocks_inv));
            assert!((mh - m * h_inv).amax() <= 1e-13 * m.amax());
        }
    }
}
