//! The linear model of any [`Vehicle`] at a steady trim, in body or
//! stability axes: what `flightgen linearize` and `modes` report for every
//! kind of vehicle.

use nalgebra::SMatrix;

use super::{to_stability_axes, Axes, LinearizeError, LATERAL_STATES, LONGITUDINAL_STATES};
use crate::derivatives::StateSpace;
use crate::trim::steady::SteadyTrim;
use crate::vehicle::{ControlRole, Vehicle};

/// `Δẋ = A Δx + B Δu` of a vehicle with `NX` states and `NU` controls at a
/// trim, in the vehicle's own state and control order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearModel<const NX: usize, const NU: usize> {
    /// Axes of the velocity, rate and attitude states.
    pub axes: Axes,
    /// ∂ẋ/∂x.
    pub a: SMatrix<f64, NX, NX>,
    /// ∂ẋ/∂u.
    pub b: SMatrix<f64, NX, NU>,
    /// The longitudinal controls (elevator, throttle) and the lateral ones
    /// (aileron, rudder), as indices into u.
    controls: ([usize; 2], [usize; 2]),
}

impl<const NX: usize, const NU: usize> LinearModel<NX, NU> {
    /// The (u, w, q, θ) block with controls (elevator, throttle).
    pub fn longitudinal(&self) -> StateSpace {
        self.subsystem(&LONGITUDINAL_STATES, &self.controls.0)
    }

    /// The (v, p, r, φ) block with controls (aileron, rudder).
    pub fn lateral(&self) -> StateSpace {
        self.subsystem(&LATERAL_STATES, &self.controls.1)
    }

    fn subsystem(&self, states: &[usize; 4], controls: &[usize; 2]) -> StateSpace {
        super::subsystem(&self.a, &self.b, states, controls)
    }

    /// Largest entry of A coupling the longitudinal and lateral blocks
    /// (both directions): zero, up to rounding, at a symmetric trim.
    pub fn coupling(&self) -> f64 {
        let mut largest = 0.0_f64;
        for &i in &LONGITUDINAL_STATES {
            for &j in &LATERAL_STATES {
                largest = largest.max(self.a[(i, j)].abs()).max(self.a[(j, i)].abs());
            }
        }
        largest
    }
}

/// Why a trim has no stability-axis model.
fn stability_axes_refused<const NX: usize, const NU: usize>(trim: &SteadyTrim<NX, NU>) -> bool {
    trim.request.turn_rate != 0.0 || trim.phi() != 0.0
}

/// The exact linear model of `vehicle` at `trim`, from its fused kernel.
/// Stability axes need a wings-level trim (straight flight or a pull-up):
/// the transform's attitude rows hold for φ0 = 0 only, so a turn is
/// refused with [`LinearizeError::StabilityAxesInTurn`]. A non-finite
/// state, control or model is an error, as in [`super::try_linearize`].
pub fn linearize_vehicle<V: Vehicle<NX, NU>, const NX: usize, const NU: usize>(
    vehicle: &V,
    trim: &SteadyTrim<NX, NU>,
    axes: Axes,
) -> Result<LinearModel<NX, NU>, LinearizeError> {
    let arrays: [(&'static str, &[f64]); 3] = [
        ("parameter", vehicle.params()),
        ("state", &trim.state),
        ("control", &trim.controls),
    ];
    for (what, values) in arrays {
        if let Some((index, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(LinearizeError::NonFiniteInput { what, index, value });
        }
    }
    if axes == Axes::Stability && stability_axes_refused(trim) {
        return Err(LinearizeError::StabilityAxesInTurn { phi: trim.phi() });
    }
    let (_, mut a, mut b) = vehicle.jacobians(&trim.state, &trim.controls);
    if axes == Axes::Stability {
        to_stability_axes(&mut a, &mut b, trim.alpha, trim.request.gamma);
    }
    if !a.iter().chain(b.iter()).all(|v| v.is_finite()) {
        return Err(LinearizeError::NonFiniteModel);
    }
    let role = V::control;
    Ok(LinearModel {
        axes,
        a,
        b,
        controls: (
            [role(ControlRole::Elevator), role(ControlRole::Throttle)],
            [role(ControlRole::Aileron), role(ControlRole::Rudder)],
        ),
    })
}
