//! Control inputs over time: constants, steps and doublets, each on one
//! channel. Every shape is piecewise constant, so the simulation integrates
//! between switch times with constant inputs.

/// The shape of one input signal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InputShape {
    /// `amplitude` for the whole run.
    Constant,
    /// 0 before `start`, `amplitude` from `start` on.
    Step {
        /// Switch time, s.
        start: f64,
    },
    /// `+amplitude` for `width` from `start`, then `−amplitude` for `width`,
    /// then 0.
    Doublet {
        /// Time the first half begins, s.
        start: f64,
        /// Length of each half, s.
        width: f64,
    },
}

/// One input signal, added to a channel of the control (or force/moment) vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputSignal {
    /// Index of the channel: aircraft controls (δe, δa, δr, δT) = 0…3, or
    /// rigid-body forces and moments (X, Y, Z, L, M, N) = 0…5.
    pub channel: usize,
    /// The signal's shape.
    pub shape: InputShape,
    /// Size of the signal, in the channel's unit (rad, throttle fraction, N
    /// or N·m).
    pub amplitude: f64,
}

impl InputSignal {
    /// The signal's value at time `t` (s). At a switch time the new value
    /// holds (steps are right-continuous).
    pub fn value_at(&self, t: f64) -> f64 {
        match self.shape {
            InputShape::Constant => self.amplitude,
            InputShape::Step { start } => {
                if t >= start {
                    self.amplitude
                } else {
                    0.0
                }
            }
            InputShape::Doublet { start, width } => {
                if t < start || t >= start + 2.0 * width {
                    0.0
                } else if t < start + width {
                    self.amplitude
                } else {
                    -self.amplitude
                }
            }
        }
    }

    /// The times at which the signal jumps.
    pub fn switch_times(&self) -> Vec<f64> {
        match self.shape {
            InputShape::Constant => Vec::new(),
            InputShape::Step { start } => vec![start],
            InputShape::Doublet { start, width } => {
                vec![start, start + width, start + 2.0 * width]
            }
        }
    }
}

/// The sum of `signals` on top of `base`, at time `t`.
pub fn inputs_at<const N: usize>(base: &[f64; N], signals: &[InputSignal], t: f64) -> [f64; N] {
    let mut value = *base;
    for signal in signals {
        value[signal.channel] += signal.value_at(t);
    }
    value
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn doublet_is_up_then_down_then_zero() {
        let doublet = InputSignal {
            channel: 0,
            shape: InputShape::Doublet {
                start: 1.0,
                width: 0.5,
            },
            amplitude: 0.1,
        };
        let values: Vec<f64> = [0.99, 1.0, 1.49, 1.5, 1.99, 2.0, 5.0]
            .iter()
            .map(|&t| doublet.value_at(t))
            .collect();
        assert_eq!(values, [0.0, 0.1, 0.1, -0.1, -0.1, 0.0, 0.0]);
        assert_eq!(doublet.switch_times(), [1.0, 1.5, 2.0]);
    }

    #[test]
    fn signals_on_one_channel_add_up_on_the_base() {
        let signals = [
            InputSignal {
                channel: 1,
                shape: InputShape::Constant,
                amplitude: 2.0,
            },
            InputSignal {
                channel: 1,
                shape: InputShape::Step { start: 3.0 },
                amplitude: 1.0,
            },
        ];
        assert_eq!(inputs_at(&[5.0, 10.0], &signals, 2.0), [5.0, 12.0]);
        assert_eq!(inputs_at(&[5.0, 10.0], &signals, 3.0), [5.0, 13.0]);
    }
}
