//! A wired control law, and what it commands at an instant.

use super::sensed::{Quantity, Senses};
use super::Law;

/// A change of an input at a time: a command stepped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// From this time on, s.
    pub t: f64,
    /// Added to the input (its SI unit).
    pub by: f64,
}

/// Where an input of the law comes from, before its scale and steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InputBase {
    /// A number.
    Value(f64),
    /// The quantity as sensed now.
    Sensed(Quantity),
    /// The quantity as sensed at t = 0 (a command held where the run began).
    AtStart(Quantity),
    /// The vehicle's control of this index in the trim the run started from.
    Trim(usize),
    /// Solved at the start so that the law sets the vehicle's control
    /// `control` to its trim value: the law then holds the trim it starts
    /// from (its trim inputs, balanced against its feedback there). Newton's
    /// method starts from `start`, which must lie where the law's output is
    /// not at a limit.
    Balance {
        /// The control, by index of the vehicle's controls.
        control: usize,
        /// Where the solution is sought from.
        start: f64,
    },
    /// The run's lateral deviation from a course line, m, positive right of
    /// it: `∫ (v_E cos χ_line − v_N sin χ_line) dt` (= ∫ V_g sin(χ − χ_line)
    /// dt) from zero at `since`, where χ_line, rad, is the law's input
    /// `line` (its value with its scale and steps) and v_N, v_E the
    /// Earth-relative velocity: the line runs through where the vehicle is
    /// at `since`. The run integrates it beside the vehicle.
    CrossTrack {
        /// The law's input, by index, that is the line's true course.
        line: usize,
        /// When the deviation starts to be integrated, s.
        since: f64,
    },
}

/// What the law's inputs are read from at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Reading<'a> {
    /// The time, s (commands as of it).
    pub t: f64,
    /// What the run senses now.
    pub now: &'a Senses,
    /// What it sensed at t = 0.
    pub start: &'a Senses,
    /// The trim's controls.
    pub trim: &'a [f64],
    /// The lateral deviation from the course line, m ([`InputBase::CrossTrack`]).
    pub cross_track: f64,
}

/// One input of the law: `scale · base + Σ steps up to now`.
#[derive(Clone, Debug, PartialEq)]
pub struct Input {
    /// Where it comes from.
    pub base: InputBase,
    /// Factor on the base.
    pub scale: f64,
    /// Changes at times.
    pub steps: Vec<Step>,
}

/// One control of the vehicle the law sets: `control = scale · y[output]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Output {
    /// The vehicle's control, by index of its kernels' controls.
    pub control: usize,
    /// The law's output, by index.
    pub output: usize,
    /// Factor from the law's output to the control.
    pub scale: f64,
}

/// A scenario's `[controller]`: a law and its wiring.
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    /// The law.
    pub law: &'static Law,
    /// Time between the law's samples, s; zero for a continuous law.
    pub sample_period: f64,
    /// One per input of the law, in its order.
    pub inputs: Vec<Input>,
    /// The vehicle's controls the law sets; the others hold their trim.
    pub outputs: Vec<Output>,
}

impl Input {
    pub(super) fn at(&self, r: &Reading<'_>) -> f64 {
        let base = match self.base {
            InputBase::Value(v) => v,
            InputBase::Sensed(q) => q.of(r.now),
            InputBase::AtStart(q) => q.of(r.start),
            InputBase::Trim(i) => r.trim.get(i).copied().unwrap_or(f64::NAN),
            // Replaced by its solved value before a run ([`Controller::balanced`]).
            InputBase::Balance { .. } => f64::NAN,
            InputBase::CrossTrack { .. } => r.cross_track,
        };
        let stepped: f64 = (self.steps.iter())
            .filter(|s| r.t >= s.t)
            .map(|s| s.by)
            .sum();
        self.scale * base + stepped
    }
}

/// Newton steps allowed to balance a law's trim inputs: a law linear in them
/// needs one, a clipped one a few.
const BALANCE_ITERATIONS: usize = 20;

/// Buffers for the law's inputs and outputs, made once per run.
#[derive(Clone, Debug)]
pub(crate) struct Scratch {
    x: Vec<f64>,
    y: Vec<f64>,
}

impl Controller {
    /// Buffers of the law's sizes.
    pub(crate) fn scratch(&self) -> Scratch {
        Scratch {
            x: vec![0.0; self.law.inputs.len()],
            y: vec![0.0; self.law.outputs.len()],
        }
    }

    /// The law's inputs at the reading into `x`.
    pub fn law_inputs(&self, reading: &Reading<'_>, x: &mut [f64]) {
        for (value, input) in x.iter_mut().zip(&self.inputs) {
            *value = input.at(reading);
        }
    }

    /// Whether an input is the lateral deviation from a course line, which
    /// the run then integrates.
    pub fn tracks_a_course_line(&self) -> bool {
        self.course_line().is_some()
    }

    /// The input, by index, that is the course line's course, and when
    /// the deviation from it starts to be integrated, s.
    pub(super) fn course_line(&self) -> Option<(usize, f64)> {
        self.inputs.iter().find_map(|i| match i.base {
            InputBase::CrossTrack { line, since } => Some((line, since)),
            _ => None,
        })
    }

    /// The rate of the lateral deviation from the course line at the
    /// reading, m/s ([`InputBase::CrossTrack`]); zero without a line.
    pub fn cross_track_rate(&self, reading: &Reading<'_>) -> f64 {
        let Some((line, _)) = self.course_line().filter(|&(_, since)| reading.t >= since) else {
            return 0.0;
        };
        let course = self.inputs[line].at(reading);
        let v = &reading.now.outputs[crate::simulate::earth_output::V_N..];
        v[1] * course.cos() - v[0] * course.sin()
    }

    /// The vehicle's controls at the reading: the trim's, with the law's
    /// outputs in the controls it sets.
    pub(crate) fn controls(
        &self,
        reading: &Reading<'_>,
        scratch: &mut Scratch,
        controls: &mut [f64],
    ) {
        self.law_inputs(reading, &mut scratch.x);
        (self.law.evaluate)(&scratch.x, &mut scratch.y);
        controls.copy_from_slice(reading.trim);
        for output in &self.outputs {
            controls[output.control] = output.scale * scratch.y[output.output];
        }
    }

    /// This controller with each [`InputBase::Balance`] input replaced by the
    /// value that makes the law, at the start, set its control to the trim's
    /// value: Newton's method on the law's exact Jacobian. Else why not.
    pub fn balanced(&self, start: &Senses, trim: &[f64]) -> Result<Controller, String> {
        let unknowns: Vec<(usize, usize)> = (self.inputs.iter().enumerate())
            .filter_map(|(i, input)| match input.base {
                InputBase::Balance { control, .. } => Some((i, control)),
                _ => None,
            })
            .collect();
        let mut solved = self.clone();
        for input in &mut solved.inputs {
            if let InputBase::Balance { start, .. } = input.base {
                input.base = InputBase::Value(start);
            }
        }
        if unknowns.is_empty() {
            return Ok(solved);
        }
        let equations: Vec<Output> = (unknowns.iter())
            .map(|&(_, control)| self.outputs.iter().find(|o| o.control == control).copied())
            .collect::<Option<_>>()
            .ok_or("a balanced input names a control the law does not set")?;
        for _ in 0..BALANCE_ITERATIONS {
            let step = solved.balance_step(start, trim, &unknowns, &equations)?;
            let largest = step.iter().fold(0.0_f64, |m, d| m.max(d.abs()));
            for (&(i, _), d) in unknowns.iter().zip(&step) {
                if let InputBase::Value(v) = &mut solved.inputs[i].base {
                    *v += d;
                }
            }
            if largest <= 1e-13 {
                return Ok(solved);
            }
        }
        Err(format!(
            "the balanced inputs did not converge in {BALANCE_ITERATIONS} Newton steps"
        ))
    }

    /// One Newton step of [`Self::balanced`]: the change of the unknown
    /// inputs that zeroes the equations' residuals, to first order.
    fn balance_step(
        &self,
        start: &Senses,
        trim: &[f64],
        unknowns: &[(usize, usize)],
        equations: &[Output],
    ) -> Result<Vec<f64>, String> {
        let (nx, ny) = (self.law.inputs.len(), self.law.outputs.len());
        let (mut x, mut y, mut dy_dx) = (vec![0.0; nx], vec![0.0; ny], vec![0.0; nx * ny]);
        let reading = Reading {
            t: 0.0,
            now: start,
            start,
            trim,
            cross_track: 0.0,
        };
        self.law_inputs(&reading, &mut x);
        (self.law.evaluate)(&x, &mut y);
        (self.law.jacobian)(&x, &mut dy_dx);
        let n = unknowns.len();
        let residual = nalgebra::DVector::from_fn(n, |r, _| {
            let e = equations[r];
            e.scale * y[e.output] - trim[e.control]
        });
        let jacobian = nalgebra::DMatrix::from_fn(n, n, |r, c| {
            let (e, input) = (equations[r], unknowns[c].0);
            e.scale * dy_dx[e.output * nx + input] * self.inputs[input].scale
        });
        let step = jacobian.lu().solve(&(-residual)).ok_or(
            "the law's outputs do not depend on its balanced inputs there (a singular Jacobian)",
        )?;
        Ok(step.iter().copied().collect())
    }

    /// The times in (0, `duration`) at which the law samples, a command
    /// steps or a lateral deviation starts: the integrator's steps end there.
    pub fn switch_times(&self, duration: f64) -> Vec<f64> {
        let mut times: Vec<f64> = self
            .inputs
            .iter()
            .flat_map(|i| i.steps.iter().map(|s| s.t))
            .chain(self.course_line().map(|(_, since)| since))
            .collect();
        if self.sample_period > 0.0 {
            let count = (duration / self.sample_period).ceil() as usize;
            times.extend((1..count).map(|k| k as f64 * self.sample_period));
        }
        times.retain(|&t| t > 0.0 && t < duration);
        times
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulate::earth_output::V_N;

    /// A controller of the pitch hold whose first input is the lateral
    /// deviation from the line of course `course` (its second input) since
    /// `since`.
    fn tracking(course: f64, since: f64) -> Controller {
        let law = crate::control::law("pitch_hold_law").expect("the example law");
        let mut inputs: Vec<Input> = (law.inputs.iter())
            .map(|_| Input {
                base: InputBase::Value(0.0),
                scale: 1.0,
                steps: vec![],
            })
            .collect();
        inputs[0].base = InputBase::CrossTrack { line: 1, since };
        inputs[1].base = InputBase::Value(course);
        Controller {
            law,
            sample_period: 0.0,
            inputs,
            outputs: vec![],
        }
    }

    fn senses(v_n: f64, v_e: f64) -> Senses {
        let mut outputs = [0.0; crate::generated::earth_wgs84_outputs::Y_NNZ];
        outputs[V_N] = v_n;
        outputs[V_N + 1] = v_e;
        Senses {
            outputs,
            sensed: [0.0; crate::generated::earth_wgs84_sensed::S_NNZ],
        }
    }

    /// The deviation grows at V_g sin(χ − χ_line), χ the ground track: right
    /// of the line positive; not before `since`.
    #[test]
    fn the_cross_track_rate_is_the_ground_speed_across_the_line() {
        for (v_n, v_e, course) in [(100.0, 0.0, 0.3), (-50.0, 120.0, -2.0), (0.0, -80.0, 3.1)] {
            let now = senses(v_n, v_e);
            let law = tracking(course, 2.0);
            let reading = |t| Reading {
                t,
                now: &now,
                start: &now,
                trim: &[],
                cross_track: 0.0,
            };
            let ground_track = f64::atan2(v_e, v_n);
            let expected = f64::hypot(v_n, v_e) * (ground_track - course).sin();
            let rate = law.cross_track_rate(&reading(2.0));
            assert!(
                (rate - expected).abs() <= 1e-12 * expected.abs().max(1.0),
                "{rate} {expected}"
            );
            assert_eq!(law.cross_track_rate(&reading(1.999)), 0.0);
            // The integral starts at a segment's end.
            assert_eq!(law.switch_times(5.0), vec![2.0]);
        }
    }

    /// The input reads the integral the run hands it.
    #[test]
    fn the_input_is_the_integrated_deviation() {
        let now = senses(1.0, 0.0);
        let law = tracking(0.0, 0.0);
        let mut x = vec![f64::NAN; law.law.inputs.len()];
        let reading = Reading {
            t: 0.0,
            now: &now,
            start: &now,
            trim: &[],
            cross_track: 7.5,
        };
        law.law_inputs(&reading, &mut x);
        assert_eq!(x[0], 7.5);
    }
}
