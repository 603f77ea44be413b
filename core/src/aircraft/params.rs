//! The aircraft kernels' parameter array: the contract with the generated
//! aircraft kernels, whose names and order are
//! [`AIRCRAFT_PARAM_NAMES`](crate::layout::AIRCRAFT_PARAM_NAMES).

use super::model::Aircraft;
use crate::layout::{AIRCRAFT_PARAM_LEN, AIRCRAFT_PARAM_NAMES};

impl Aircraft {
    /// The parameter array, SI units, in the order of [`AIRCRAFT_PARAM_NAMES`].
    pub fn params(&self) -> [f64; AIRCRAFT_PARAM_LEN] {
        let (m, geo, t, a) = (&self.mass, &self.geometry, &self.thrust, &self.aero);
        [
            m.mass,
            self.g,
            m.ix,
            m.iy,
            m.iz,
            m.ixz,
            geo.s_ref,
            geo.c_bar,
            geo.b_span,
            t.max_sea_level,
            t.density_exponent,
            t.z_offset,
            a.mach_ref,
            a.c_lift_0,
            a.c_lift_alpha,
            a.c_lift_mach,
            a.c_lift_q,
            a.c_lift_alpha_dot,
            a.c_lift_de,
            a.c_drag_0,
            a.c_drag_k,
            a.c_lift_min_drag,
            a.c_drag_mach,
            a.c_m_0,
            a.c_m_alpha,
            a.c_m_mach,
            a.c_m_q,
            a.c_m_alpha_dot,
            a.c_m_de,
            a.c_y_beta,
            a.c_y_p,
            a.c_y_r,
            a.c_y_da,
            a.c_y_dr,
            a.c_roll_beta,
            a.c_roll_p,
            a.c_roll_r,
            a.c_roll_da,
            a.c_roll_dr,
            a.c_n_beta,
            a.c_n_p,
            a.c_n_r,
            a.c_n_da,
            a.c_n_dr,
        ]
    }

    /// The file path (e.g. `mass.ixz`, `aero.c_m_q`) of each parameter-array
    /// entry, in array order; `g` is top-level.
    pub fn param_file_paths() -> [String; AIRCRAFT_PARAM_LEN] {
        core::array::from_fn(|index| {
            let name = AIRCRAFT_PARAM_NAMES[index];
            match index {
                0 => "mass.mass".to_owned(),
                1 => "g".to_owned(),
                2..=5 => format!("mass.{name}"),
                6..=8 => format!("geometry.{name}"),
                9 => "thrust.max_sea_level".to_owned(),
                10 => "thrust.density_exponent".to_owned(),
                11 => "thrust.z_offset".to_owned(),
                _ => format!("aero.{name}"),
            }
        })
    }
}
