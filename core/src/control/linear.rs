//! A wired law to first order: how the vehicle's controls, and the rate of
//! the lateral deviation it may integrate, change with what the run senses
//! (docs/cli.md, "Closed-loop linearization"). From the law's exact
//! Jacobian kernel and the wiring's scales; the commands, the start's
//! values and the trim are constants.

use nalgebra::DMatrix;

use super::controller::{Controller, InputBase, Reading};
use super::sensed::{Quantity, QUANTITIES};
use crate::simulate::earth_output::V_N;

/// Derivatives with respect to what the run senses: the output kernel's
/// `y`, the sensed kernel's `s`, and the lateral deviation from a course
/// line (m).
#[derive(Clone, Debug, PartialEq)]
pub struct SensedGradient {
    /// With respect to each output of `earth_*_outputs` (rows × 24).
    pub outputs: DMatrix<f64>,
    /// With respect to each value of `earth_*_sensed` (rows × 8).
    pub sensed: DMatrix<f64>,
    /// With respect to the lateral deviation (rows × 1).
    pub cross_track: DMatrix<f64>,
}

impl SensedGradient {
    fn zeros(rows: usize) -> Self {
        let [outputs, sensed] = QUANTITIES;
        SensedGradient {
            outputs: DMatrix::zeros(rows, outputs.len()),
            sensed: DMatrix::zeros(rows, sensed.len()),
            cross_track: DMatrix::zeros(rows, 1),
        }
    }

    /// Adds `by` to the derivative of row `row` with respect to the source
    /// of `base`, where it is read now (constants have none).
    fn add(&mut self, row: usize, base: InputBase, by: f64) {
        match base {
            InputBase::Sensed(Quantity::Output(i)) => self.outputs[(row, i)] += by,
            InputBase::Sensed(Quantity::Sensed(i)) => self.sensed[(row, i)] += by,
            InputBase::CrossTrack { .. } => self.cross_track[(row, 0)] += by,
            InputBase::Value(_)
            | InputBase::AtStart(_)
            | InputBase::Trim(_)
            | InputBase::Balance { .. } => {}
        }
    }
}

impl Controller {
    /// ∂(the vehicle's `controls` controls)/∂(what is sensed) at the
    /// reading: Σ over the law's outputs wired to a control of
    /// `scale · ∂y/∂x · ∂x/∂(sensed)`. The controls it does not set hold
    /// their trim: rows of zeros.
    pub fn gain(&self, reading: &Reading<'_>, controls: usize) -> SensedGradient {
        let (nx, ny) = (self.law.inputs.len(), self.law.outputs.len());
        let (mut x, mut dy_dx) = (vec![0.0; nx], vec![0.0; nx * ny]);
        self.law_inputs(reading, &mut x);
        (self.law.jacobian)(&x, &mut dy_dx);
        let mut gain = SensedGradient::zeros(controls);
        for output in &self.outputs {
            for (i, input) in self.inputs.iter().enumerate() {
                let by = output.scale * dy_dx[output.output * nx + i] * input.scale;
                gain.add(output.control, input.base, by);
            }
        }
        gain
    }

    /// ∂(the lateral deviation's rate)/∂(what is sensed) at the reading
    /// (one row), the linearization of [`Controller::cross_track_rate`];
    /// `None` when the law tracks no course line or the deviation is not
    /// integrated yet.
    pub fn cross_track_rate_gradient(&self, reading: &Reading<'_>) -> Option<SensedGradient> {
        let (line, since) = self.course_line()?;
        if reading.t < since {
            return None;
        }
        let course = self.inputs[line].at(reading);
        let v = &reading.now.outputs[V_N..];
        let mut gradient = SensedGradient::zeros(1);
        gradient.outputs[(0, V_N)] = -course.sin();
        gradient.outputs[(0, V_N + 1)] = course.cos();
        let by_course = -v[1] * course.sin() - v[0] * course.cos();
        gradient.add(
            0,
            self.inputs[line].base,
            by_course * self.inputs[line].scale,
        );
        Some(gradient)
    }
}
