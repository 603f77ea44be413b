//! Round-Earth vehicles: mass properties and the NESC check cases'
//! aerodynamic models, the force and moment computed from the output
//! kernel's air data.
//!
//! Air-relative velocity is the output kernel's (u_a, v_a, w_a), the body's
//! velocity minus the wind. Damping uses the body's rates relative to the
//! Earth, ω_BE (**choice**, docs/conventions.md "Round Earths"): the air mass
//! translates with the wind and does not turn, so these are the air-relative
//! rates; the shear's own vorticity (∂w/∂h, 3e-3 rad/s in case 8) is left
//! out, as the NESC simulators leave it out.

use super::daveml::DavemlAerodynamics;
use super::model::{earth_output as y, EarthOutputs};
use crate::generated::nesc_f16_force_moment;

/// A vehicle flown over a round Earth.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// The kernels' parameters `p`: m, Ix, Iy, Iz, Ixy, Iyz, Ixz (kg, kg·m²).
    pub mass_properties: [f64; 7],
    /// The forces and moments of the air.
    pub aerodynamics: Aerodynamics,
    /// Where the vehicle's data come from (the file's `source`).
    pub source: String,
}

/// The aerodynamic models of the NESC check cases (NASA/TM-2015-218675),
/// and an imported DAVE-ML model's.
#[derive(Clone, Debug, PartialEq)]
pub enum Aerodynamics {
    /// No aerodynamic force or moment (`vehicle.inert_body`).
    None,
    /// Rate damping only, the NESC brick (`vehicle.damped_body`):
    /// L = q̄ S b Clp p b/(2V), M = q̄ S c Cmq q c/(2V), N = q̄ S b Cnr r b/(2V).
    Damping {
        /// Reference area S, m².
        area: f64,
        /// Reference span b, m.
        span: f64,
        /// Reference chord c, m.
        chord: f64,
        /// Roll damping, per radian of p b/(2V).
        clp: f64,
        /// Pitch damping, per radian of q c/(2V).
        cmq: f64,
        /// Yaw damping, per radian of r b/(2V).
        cnr: f64,
    },
    /// Drag along the air-relative velocity with a constant coefficient, the
    /// NESC cannonball (`vehicle.drag_body`): F = −q̄ S CD v_a/|v_a|.
    ConstantDrag {
        /// Reference area S, m².
        area: f64,
        /// Drag coefficient, –.
        cd: f64,
    },
    /// An imported DAVE-ML model's generated force and moment
    /// (`vehicle.daveml`, daveml.rs).
    Daveml(DavemlAerodynamics),
    /// The NESC F-16 (`vehicle.nesc_f16`): the `nesc_f16_force_moment`
    /// kernel, its controls held where the round-Earth trim left them.
    NescF16 {
        /// Centre of mass, % MAC.
        cg_pct_mac: f64,
        /// Throttle (0…1), elevator, aileron, rudder (rad): the kernel's `u`.
        controls: [f64; 4],
    },
}

/// The outputs the `nesc_f16_force_moment` kernel reads, in the order of its
/// `x` (its `X_ROW_LABELS`; a test below checks the names): air-relative body
/// velocity, the body's rates relative to the air (the Earth's, in still or
/// steady air), altitude, density, speed of sound.
const NESC_F16_AIR: [usize; 9] = [
    y::U_A,
    y::U_A + 1,
    y::U_A + 2,
    y::P_E,
    y::P_E + 1,
    y::P_E + 2,
    y::H,
    y::DENSITY,
    y::SPEED_OF_SOUND,
];

impl Aerodynamics {
    /// Body-axis force (N) and moment (N·m) at the outputs `y`. Written as
    /// ρ V (…) rather than q̄ (…)/V, so that they are finite (zero) at rest.
    pub fn force_moment(&self, y: &EarthOutputs) -> [f64; 6] {
        let (density, airspeed) = (y[y::DENSITY], y[y::AIRSPEED]);
        match *self {
            Aerodynamics::None => [0.0; 6],
            Aerodynamics::Daveml(ref model) => model.force_moment(y),
            Aerodynamics::Damping {
                area,
                span,
                chord,
                clp,
                cmq,
                cnr,
            } => {
                let k = 0.25 * density * airspeed * area;
                let [p, q, r] = [y[y::P_E], y[y::P_E + 1], y[y::P_E + 2]];
                [
                    0.0,
                    0.0,
                    0.0,
                    k * span * span * clp * p,
                    k * chord * chord * cmq * q,
                    k * span * span * cnr * r,
                ]
            }
            Aerodynamics::ConstantDrag { area, cd } => {
                let k = -0.5 * density * airspeed * area * cd;
                let [u, v, w] = [y[y::U_A], y[y::U_A + 1], y[y::U_A + 2]];
                [k * u, k * v, k * w, 0.0, 0.0, 0.0]
            }
            Aerodynamics::NescF16 {
                cg_pct_mac,
                controls,
            } => {
                let air = NESC_F16_AIR.map(|i| y[i]);
                let mut out = [0.0; 6];
                nesc_f16_force_moment(&air, &controls, &[cg_pct_mac], &mut out);
                out
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::NESC_F16_AIR;
    use crate::generated::{earth_wgs84_outputs, nesc_f16_force_moment};

    /// Each air-data input of the force kernel is the output of its name
    /// (the body rates p, q, r are the outputs p_e, q_e, r_e).
    #[test]
    fn nesc_f16_air_data_are_the_outputs_of_their_names() {
        for (label, &i) in nesc_f16_force_moment::X_ROW_LABELS
            .iter()
            .zip(&NESC_F16_AIR)
        {
            let output = earth_wgs84_outputs::Y_ROW_LABELS[i];
            let expected = match *label {
                "p" | "q" | "r" => format!("{label}_e"),
                other => other.to_owned(),
            };
            assert_eq!(output, expected);
        }
    }
}
