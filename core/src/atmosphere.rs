//! The U.S. Standard Atmosphere 1976, as the aircraft kernels see it: the
//! layers of `docs/conventions.md` ("Atmosphere"), evaluated by the generated
//! `aircraft_air_data` kernel, so that the library and the equations of
//! motion can never use two different atmospheres.

use crate::generated::aircraft_air_data;
use crate::layout::{
    index_of, state_index, AIRCRAFT_PARAM_LEN, AIR_DATA_LEN, AIR_DATA_NAMES, CONTROL_LEN, STATE_LEN,
};

/// Air properties at one altitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Air {
    /// Density ρ, kg/m³.
    pub density_kg_m3: f64,
    /// Speed of sound a, m/s.
    pub speed_of_sound_m_s: f64,
}

/// The standard atmosphere at geometric altitude `altitude_m` (h = −z_d), m.
///
/// ρ and a depend on the altitude alone. The kernel also computes the
/// aircraft's forces from the rest of its inputs, which are zero here: those
/// outputs are meaningless (the kernel never panics) and are not read.
pub fn standard_atmosphere(altitude_m: f64) -> Air {
    const DENSITY: usize = index_of(&AIR_DATA_NAMES, "rho");
    const SPEED_OF_SOUND: usize = index_of(&AIR_DATA_NAMES, "a");
    let mut state = [0.0; STATE_LEN];
    state[state_index::Z_D] = -altitude_m;
    // A nonzero airspeed keeps the angle computations away from 0/0.
    state[state_index::U] = 1.0;
    let mut y = [0.0; AIR_DATA_LEN];
    aircraft_air_data::aircraft_air_data(
        &state,
        &[0.0; CONTROL_LEN],
        &[0.0; AIRCRAFT_PARAM_LEN],
        &mut y,
    );
    Air {
        density_kg_m3: y[DENSITY],
        speed_of_sound_m_s: y[SPEED_OF_SOUND],
    }
}
