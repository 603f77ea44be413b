//! Linear models at [`LANES`] trim points at once, from the batched fused
//! kernel `aircraft_fused_batch`.
//!
//! Each lane of the batched kernel computes the scalar kernel's bits, and the
//! change to stability axes is [`super::linearize`]'s own, so each lane's
//! model equals [`super::linearize`] of that point.

use nalgebra::SMatrix;

use super::to_stability_axes;
use super::{Axes, Linearization};
use crate::generated::aircraft_fused;
use crate::layout::{AIRCRAFT_PARAM_LEN, CONTROL_LEN, STATE_LEN};
use crate::sparse::{scatter_ccs, Sparsity};
use crate::trim::TrimPoint;

pub use crate::trim::batch::LANES;

const DXDOT_DX: Sparsity = Sparsity::new(
    aircraft_fused::DXDOT_DX_NROW,
    aircraft_fused::DXDOT_DX_NCOL,
    &aircraft_fused::DXDOT_DX_COLIND,
    &aircraft_fused::DXDOT_DX_ROW,
);
const DXDOT_DU: Sparsity = Sparsity::new(
    aircraft_fused::DXDOT_DU_NROW,
    aircraft_fused::DXDOT_DU_NCOL,
    &aircraft_fused::DXDOT_DU_COLIND,
    &aircraft_fused::DXDOT_DU_ROW,
);

/// [`super::linearize`] at up to `LANES` trim points, each with its own kernel
/// parameters; `None` in, `None` out (a lane without a trim).
pub fn linearize_lanes(
    params: &[[f64; AIRCRAFT_PARAM_LEN]; LANES],
    points: [Option<&TrimPoint>; LANES],
    axes: Axes,
) -> [Option<Linearization>; LANES] {
    if points.iter().all(Option::is_none) {
        return [None; LANES];
    }
    let mut x = [[0.0; LANES]; STATE_LEN];
    let mut u = [[0.0; LANES]; CONTROL_LEN];
    let mut p = [[0.0; LANES]; AIRCRAFT_PARAM_LEN];
    for (k, point) in points.iter().enumerate() {
        // A lane without a point is evaluated at the first point (finite,
        // and dropped below).
        let Some(point) = point.or_else(|| points.iter().flatten().next().copied()) else {
            continue;
        };
        for (row, value) in x.iter_mut().zip(point.state) {
            row[k] = value;
        }
        for (row, value) in u.iter_mut().zip(point.controls) {
            row[k] = value;
        }
        for (i, row) in p.iter_mut().enumerate() {
            row[k] = params[k][i];
        }
    }
    let mut xdot = [[0.0; LANES]; STATE_LEN];
    let mut dxdot_dx = [[0.0; LANES]; aircraft_fused::DXDOT_DX_NNZ];
    let mut dxdot_du = [[0.0; LANES]; aircraft_fused::DXDOT_DU_NNZ];
    aircraft_fused::aircraft_fused_batch(&x, &u, &p, &mut xdot, &mut dxdot_dx, &mut dxdot_du);
    core::array::from_fn(|k| {
        let point = points[k]?;
        let a_nonzeros: [f64; aircraft_fused::DXDOT_DX_NNZ] =
            core::array::from_fn(|i| dxdot_dx[i][k]);
        let b_nonzeros: [f64; aircraft_fused::DXDOT_DU_NNZ] =
            core::array::from_fn(|i| dxdot_du[i][k]);
        let mut a = SMatrix::<f64, STATE_LEN, STATE_LEN>::zeros();
        let mut b = SMatrix::<f64, STATE_LEN, CONTROL_LEN>::zeros();
        scatter_ccs(&DXDOT_DX, &a_nonzeros, &mut a);
        scatter_ccs(&DXDOT_DU, &b_nonzeros, &mut b);
        Some(in_axes(a, b, point, axes))
    })
}

/// The body-axis model `a`, `b` at `point`, in `axes`: the same change of
/// coordinates as [`super::linearize`].
fn in_axes(
    mut a: SMatrix<f64, STATE_LEN, STATE_LEN>,
    mut b: SMatrix<f64, STATE_LEN, CONTROL_LEN>,
    point: &TrimPoint,
    axes: Axes,
) -> Linearization {
    if axes == Axes::Stability {
        to_stability_axes(&mut a, &mut b, point.alpha, point.request.gamma);
    }
    Linearization { axes, a, b }
}
