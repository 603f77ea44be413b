//! The Earth models a scenario can choose, and the generated kernels of each.

use nalgebra::DMatrix;
use serde::Deserialize;

use crate::vehicle::kernels::dense_ccs;

use crate::generated::{
    earth_rotating_sphere_air_acceleration, earth_rotating_sphere_outputs,
    earth_rotating_sphere_xdot, earth_sphere_air_acceleration, earth_sphere_outputs,
    earth_sphere_state_from_geodetic, earth_sphere_xdot, earth_wgs84_air_acceleration,
    earth_wgs84_outputs, earth_wgs84_state_from_geodetic, earth_wgs84_xdot,
};
use crate::generated::{earth_rotating_sphere_sensed, earth_sphere_sensed, earth_wgs84_sensed};

/// `environment.earth`: the planet under the vehicle (docs/conventions.md,
/// "Round Earths").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Earth {
    /// Flat and non-rotating, constant gravity (`rigid_body_xdot`,
    /// `aircraft_xdot`).
    #[default]
    Flat,
    /// A non-rotating sphere, 1/r² gravitation (`earth_sphere_*`).
    Sphere,
    /// The same sphere turning at the WGS-84 rate (`earth_rotating_sphere_*`).
    RotatingSphere,
    /// The rotating WGS-84 ellipsoid, J2 gravitation (`earth_wgs84_*`).
    Wgs84,
}

/// The round-Earth state: ECEF position, Earth-relative velocity, q_BE,
/// inertial body rates (the kernels' `x`).
pub type EarthState = [f64; 13];
/// The round-Earth outputs (the kernels' `y`).
pub type EarthOutputs = [f64; 24];

/// The generated kernels of one round Earth.
#[derive(Clone, Copy)]
pub(crate) struct Kernels {
    pub xdot: fn(&EarthState, &[f64; 6], &[f64; 7], &mut EarthState),
    pub outputs: fn(&EarthState, &[f64; 3], &mut EarthOutputs),
    pub state_from_geodetic: fn(&[f64; 12], &mut EarthState),
    /// The free air acceleration a₀ in a steady wind (docs/conventions.md,
    /// "Round-Earth vehicles").
    pub air_acceleration: fn(&EarthState, &[f64; 3], &mut [f64; 3]),
    /// What a control law senses beside the outputs (crate::control).
    pub sensed: fn(&EarthState, &[f64; 3], &mut [f64; earth_wgs84_sensed::S_NNZ]),
    /// `earth_*_fused`'s Jacobians, dense.
    pub jacobians: fn(&EarthState, &[f64; 6], &[f64; 7]) -> StateJacobians,
    /// `earth_*_output_jacobians`, dense.
    pub output_jacobians: fn(&EarthState, &[f64; 3]) -> OutputJacobians,
}

/// An Earth's ∂ẋ/∂x and ∂ẋ/∂(force, moment) at one point.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct StateJacobians {
    /// 13 × 13.
    pub state: DMatrix<f64>,
    /// 13 × 6.
    pub force_moment: DMatrix<f64>,
}

/// A function's Jacobians with respect to the state and the wind.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct ByStateAndWind {
    /// Rows × 13.
    pub state: DMatrix<f64>,
    /// Rows × 3.
    pub wind: DMatrix<f64>,
}

/// What a closed loop's linearization chains through: the Jacobians of the
/// outputs, the sensed values and the free air acceleration.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct OutputJacobians {
    pub outputs: ByStateAndWind,
    pub sensed: ByStateAndWind,
    pub air_acceleration: ByStateAndWind,
}

/// A function of `(x, u, p)` giving `earth_*_fused`'s Jacobians of the
/// kernel module `$fused` dense (each Earth's sparsity is its own).
macro_rules! state_jacobians {
    ($fused:ident) => {{
        fn dense(x: &EarthState, u: &[f64; 6], p: &[f64; 7]) -> StateJacobians {
            use crate::generated::$fused as k;
            let mut xdot = [0.0; 13];
            let (mut dx, mut du) = ([0.0; k::DXDOT_DX_NNZ], [0.0; k::DXDOT_DU_NNZ]);
            k::$fused(x, u, p, &mut xdot, &mut dx, &mut du);
            StateJacobians {
                state: dense_ccs(13, 13, &k::DXDOT_DX_COLIND, &k::DXDOT_DX_ROW, &dx),
                force_moment: dense_ccs(13, 6, &k::DXDOT_DU_COLIND, &k::DXDOT_DU_ROW, &du),
            }
        }
        dense
    }};
}

/// A function of `(x, w)` giving the kernel `$kernel`'s six Jacobians
/// dense.
macro_rules! output_jacobians {
    ($kernel:ident) => {{
        fn dense(x: &EarthState, w: &[f64; 3]) -> OutputJacobians {
            use crate::generated::$kernel as k;
            let (mut yx, mut yw) = ([0.0; k::DY_DX_NNZ], [0.0; k::DY_DW_NNZ]);
            let (mut sx, mut sw) = ([0.0; k::DS_DX_NNZ], [0.0; k::DS_DW_NNZ]);
            let (mut ax, mut aw) = ([0.0; k::DA_DX_NNZ], [0.0; k::DA_DW_NNZ]);
            k::$kernel(x, w, &mut yx, &mut yw, &mut sx, &mut sw, &mut ax, &mut aw);
            let pair = |n,
                        (cx, rx, vx): (&[usize], &[usize], &[f64]),
                        (cw, rw, vw): (&[usize], &[usize], &[f64])| {
                ByStateAndWind {
                    state: dense_ccs(n, 13, cx, rx, vx),
                    wind: dense_ccs(n, 3, cw, rw, vw),
                }
            };
            OutputJacobians {
                outputs: pair(
                    k::DY_DX_NROW,
                    (&k::DY_DX_COLIND, &k::DY_DX_ROW, &yx),
                    (&k::DY_DW_COLIND, &k::DY_DW_ROW, &yw),
                ),
                sensed: pair(
                    k::DS_DX_NROW,
                    (&k::DS_DX_COLIND, &k::DS_DX_ROW, &sx),
                    (&k::DS_DW_COLIND, &k::DS_DW_ROW, &sw),
                ),
                air_acceleration: pair(
                    k::DA_DX_NROW,
                    (&k::DA_DX_COLIND, &k::DA_DX_ROW, &ax),
                    (&k::DA_DW_COLIND, &k::DA_DW_ROW, &aw),
                ),
            }
        }
        dense
    }};
}

impl Earth {
    /// The value as a scenario file writes it.
    pub fn name(self) -> &'static str {
        match self {
            Earth::Flat => "flat",
            Earth::Sphere => "sphere",
            Earth::RotatingSphere => "rotating-sphere",
            Earth::Wgs84 => "wgs84",
        }
    }

    /// Whether the round-Earth kernels integrate this Earth.
    pub fn is_round(self) -> bool {
        self != Earth::Flat
    }

    /// The kernels of a round Earth; `None` for the flat one.
    pub(crate) fn kernels(self) -> Option<Kernels> {
        match self {
            Earth::Flat => None,
            Earth::Sphere => Some(Kernels {
                xdot: earth_sphere_xdot,
                outputs: earth_sphere_outputs,
                state_from_geodetic: earth_sphere_state_from_geodetic,
                air_acceleration: earth_sphere_air_acceleration,
                sensed: earth_sphere_sensed,
                jacobians: state_jacobians!(earth_sphere_fused),
                output_jacobians: output_jacobians!(earth_sphere_output_jacobians),
            }),
            Earth::RotatingSphere => Some(Kernels {
                xdot: earth_rotating_sphere_xdot,
                outputs: earth_rotating_sphere_outputs,
                // Position, velocity and attitude of a geodetic point do not
                // depend on the rotation.
                state_from_geodetic: earth_sphere_state_from_geodetic,
                air_acceleration: earth_rotating_sphere_air_acceleration,
                sensed: earth_rotating_sphere_sensed,
                jacobians: state_jacobians!(earth_rotating_sphere_fused),
                output_jacobians: output_jacobians!(earth_rotating_sphere_output_jacobians),
            }),
            Earth::Wgs84 => Some(Kernels {
                xdot: earth_wgs84_xdot,
                outputs: earth_wgs84_outputs,
                state_from_geodetic: earth_wgs84_state_from_geodetic,
                air_acceleration: earth_wgs84_air_acceleration,
                sensed: earth_wgs84_sensed,
                jacobians: state_jacobians!(earth_wgs84_fused),
                output_jacobians: output_jacobians!(earth_wgs84_output_jacobians),
            }),
        }
    }
}

/// Index of `label` among the output kernels' row labels (the same for
/// every round Earth), at compile time: a renamed output is a build error.
const fn output_index(label: &str) -> usize {
    crate::layout::index_of(&earth_wgs84_outputs::Y_ROW_LABELS, label)
}

/// Indices into [`EarthOutputs`], by the output kernels' labels.
pub mod earth_output {
    use super::output_index;
    /// Geodetic latitude, rad.
    pub const LAT: usize = output_index("lat");
    /// Longitude, rad.
    pub const LON: usize = output_index("lon");
    /// Geodetic altitude, m.
    pub const H: usize = output_index("h");
    /// North velocity (east and down follow), Earth-relative, m/s.
    pub const V_N: usize = output_index("v_n");
    /// Euler bank angle with respect to NED, rad.
    pub const PHI: usize = output_index("phi");
    /// Euler pitch angle, rad.
    pub const THETA: usize = output_index("theta");
    /// Euler heading, rad.
    pub const PSI: usize = output_index("psi");
    /// Roll rate with respect to the Earth (q_e and r_e follow), rad/s.
    pub const P_E: usize = output_index("p_e");
    /// Air-relative body velocity u_a (v_a and w_a follow), m/s.
    pub const U_A: usize = output_index("u_a");
    /// True airspeed, m/s.
    pub const AIRSPEED: usize = output_index("airspeed");
    /// Ambient temperature, K.
    pub const TEMPERATURE: usize = output_index("temperature");
    /// Ambient pressure, Pa.
    pub const PRESSURE: usize = output_index("pressure");
    /// Air density, kg/m³.
    pub const DENSITY: usize = output_index("density");
    /// Speed of sound, m/s.
    pub const SPEED_OF_SOUND: usize = output_index("speed_of_sound");
    /// Mach number, –.
    pub const MACH: usize = output_index("mach");
    /// Dynamic pressure, Pa.
    pub const DYNAMIC_PRESSURE: usize = output_index("dynamic_pressure");
    /// Magnitude of the gravitation, m/s².
    pub const GRAVITATION: usize = output_index("gravitation");
}
