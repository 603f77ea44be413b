//! `environment.wind`: the air mass's velocity over the Earth.

/// The wind, NED, m/s, as a function of geodetic altitude.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Wind {
    /// Still air.
    #[default]
    Still,
    /// The same everywhere.
    Steady {
        /// NED components, m/s.
        ned: [f64; 3],
    },
    /// Each component linear in geodetic altitude through two points, and
    /// extrapolated beyond them (NESC case 8's shear).
    LinearInAltitude {
        /// The two altitudes, m (distinct).
        altitude: [f64; 2],
        /// The NED wind at each, m/s.
        ned: [[f64; 3]; 2],
    },
}

impl Wind {
    /// The wind at geodetic altitude `h` (m), NED, m/s.
    pub fn at(&self, h: f64) -> [f64; 3] {
        match *self {
            Wind::Still => [0.0; 3],
            Wind::Steady { ned } => ned,
            Wind::LinearInAltitude { altitude, ned } => {
                let s = (h - altitude[0]) / (altitude[1] - altitude[0]);
                core::array::from_fn(|i| ned[0][i] + s * (ned[1][i] - ned[0][i]))
            }
        }
    }

    /// d(wind)/dh, NED, 1/s: the same at every altitude.
    pub fn gradient(&self) -> [f64; 3] {
        match *self {
            Wind::Still | Wind::Steady { .. } => [0.0; 3],
            Wind::LinearInAltitude { altitude, ned } => {
                core::array::from_fn(|i| (ned[1][i] - ned[0][i]) / (altitude[1] - altitude[0]))
            }
        }
    }

    /// Whether the wind depends on the altitude (the outputs then take two
    /// kernel calls: one for h, one with the wind there).
    pub(crate) fn varies(&self) -> bool {
        matches!(self, Wind::LinearInAltitude { .. })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shear_passes_through_its_two_points_and_is_linear_between() {
        let wind = Wind::LinearInAltitude {
            altitude: [9144.0, 0.0],
            ned: [[0.0, 21.336, 0.0], [0.0, -6.096, 0.0]],
        };
        assert_eq!(wind.at(9144.0), [0.0, 21.336, 0.0]);
        assert_eq!(wind.at(0.0), [0.0, -6.096, 0.0]);
        let middle = wind.at(4572.0)[1];
        assert!((middle - 0.5 * (21.336 - 6.096)).abs() < 1e-12, "{middle}");
    }
}
