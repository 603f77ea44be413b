//! The NESC check cases' column names, and a round-Earth sample in them.

use super::units::{
    feet, feet_per_minute, knots, pounds_per_square_foot, rankine, slug_per_cubic_foot,
};
use crate::simulate::EarthSample;

/// The columns `--format nesc` writes, in order, with the files' own names
/// and units (NASA/TM-2015-218675; `fe` velocities Earth-relative in NED,
/// `ge` positions ECEF, rates inertial in body axes).
pub const COLUMNS: [&str; 25] = [
    "time",
    "gePosition_ft_X",
    "gePosition_ft_Y",
    "gePosition_ft_Z",
    "feVelocity_ft_s_X",
    "feVelocity_ft_s_Y",
    "feVelocity_ft_s_Z",
    "altitudeMsl_ft",
    "longitude_deg",
    "latitude_deg",
    "localGravity_ft_s2",
    "eulerAngle_deg_Yaw",
    "eulerAngle_deg_Pitch",
    "eulerAngle_deg_Roll",
    "bodyAngularRateWrtEi_deg_s_Roll",
    "bodyAngularRateWrtEi_deg_s_Pitch",
    "bodyAngularRateWrtEi_deg_s_Yaw",
    "altitudeRateWrtMsl_ft_min",
    "speedOfSound_ft_s",
    "airDensity_slug_ft3",
    "ambientPressure_lbf_ft2",
    "ambientTemperature_dgR",
    "mach",
    "dynamicPressure_lbf_ft2",
    "trueAirspeed_nmi_h",
];

/// Columns whose values are angles, compared modulo 360°.
pub const ANGLE_COLUMNS: [&str; 5] = [
    "longitude_deg",
    "latitude_deg",
    "eulerAngle_deg_Yaw",
    "eulerAngle_deg_Pitch",
    "eulerAngle_deg_Roll",
];

/// One sample as a row of [`COLUMNS`]. The altitude is geodetic (the NESC
/// `altitudeMsl` of an ellipsoid without geoid).
pub fn row(sample: &EarthSample) -> [f64; 25] {
    use crate::simulate::earth_output as y;
    let (x, o) = (&sample.state, &sample.outputs);
    let deg = f64::to_degrees;
    [
        sample.t,
        feet(x[0]),
        feet(x[1]),
        feet(x[2]),
        feet(o[y::V_N]),
        feet(o[y::V_N + 1]),
        feet(o[y::V_N + 2]),
        feet(o[y::H]),
        deg(o[y::LON]),
        deg(o[y::LAT]),
        feet(o[y::GRAVITATION]),
        deg(o[y::PSI]),
        deg(o[y::THETA]),
        deg(o[y::PHI]),
        deg(x[10]),
        deg(x[11]),
        deg(x[12]),
        feet_per_minute(-o[y::V_N + 2]),
        feet(o[y::SPEED_OF_SOUND]),
        slug_per_cubic_foot(o[y::DENSITY]),
        pounds_per_square_foot(o[y::PRESSURE]),
        rankine(o[y::TEMPERATURE]),
        o[y::MACH],
        pounds_per_square_foot(o[y::DYNAMIC_PRESSURE]),
        knots(o[y::AIRSPEED]),
    ]
}
