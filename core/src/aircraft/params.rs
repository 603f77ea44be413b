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

    /// Sets the parameter called `name` (as in [`AIRCRAFT_PARAM_NAMES`]) to
    /// `value`, for a run with one value of the file overridden; `None` when
    /// there is no such parameter. The value is not validated: the trim and
    /// the kernels take any finite number.
    pub fn set_param(&mut self, name: &str, value: f64) -> Option<()> {
        let index = AIRCRAFT_PARAM_NAMES.iter().position(|n| *n == name)?;
        let field = match index {
            0 => &mut self.mass.mass,
            1 => &mut self.g,
            2 => &mut self.mass.ix,
            3 => &mut self.mass.iy,
            4 => &mut self.mass.iz,
            5 => &mut self.mass.ixz,
            6 => &mut self.geometry.s_ref,
            7 => &mut self.geometry.c_bar,
            8 => &mut self.geometry.b_span,
            9 => &mut self.thrust.max_sea_level,
            10 => &mut self.thrust.density_exponent,
            11 => &mut self.thrust.z_offset,
            12 => &mut self.aero.mach_ref,
            13 => &mut self.aero.c_lift_0,
            14 => &mut self.aero.c_lift_alpha,
            15 => &mut self.aero.c_lift_mach,
            16 => &mut self.aero.c_lift_q,
            17 => &mut self.aero.c_lift_alpha_dot,
            18 => &mut self.aero.c_lift_de,
            19 => &mut self.aero.c_drag_0,
            20 => &mut self.aero.c_drag_k,
            21 => &mut self.aero.c_lift_min_drag,
            22 => &mut self.aero.c_drag_mach,
            23 => &mut self.aero.c_m_0,
            24 => &mut self.aero.c_m_alpha,
            25 => &mut self.aero.c_m_mach,
            26 => &mut self.aero.c_m_q,
            27 => &mut self.aero.c_m_alpha_dot,
            28 => &mut self.aero.c_m_de,
            29 => &mut self.aero.c_y_beta,
            30 => &mut self.aero.c_y_p,
            31 => &mut self.aero.c_y_r,
            32 => &mut self.aero.c_y_da,
            33 => &mut self.aero.c_y_dr,
            34 => &mut self.aero.c_roll_beta,
            35 => &mut self.aero.c_roll_p,
            36 => &mut self.aero.c_roll_r,
            37 => &mut self.aero.c_roll_da,
            38 => &mut self.aero.c_roll_dr,
            39 => &mut self.aero.c_n_beta,
            40 => &mut self.aero.c_n_p,
            41 => &mut self.aero.c_n_r,
            42 => &mut self.aero.c_n_da,
            43 => &mut self.aero.c_n_dr,
            _ => return None,
        };
        *field = value;
        Some(())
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
