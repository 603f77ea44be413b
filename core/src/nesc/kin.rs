//! A column a simulator leaves out, computed from the columns it publishes:
//! so that the spread of a quantity among the simulators counts every one
//! of them, not only those that write it in that form (in cases 13–16
//! sim_04 writes no ECEF position, altitude rate or true airspeed, and
//! sim_02 no ECEF position).

use super::units::{feet, knots};
use super::Table;
use crate::aircraft::english_units::METRES_PER_FOOT;

/// The value of `name` at time `t` from `table`'s other columns, if it is
/// one of the kin quantities and the table has what it needs.
pub fn kin_value(table: &Table, name: &str, t: f64) -> Option<f64> {
    let row = table.row_at(t)?;
    let get = |column: &str| Some(row[table.column(column)?]);
    let velocity = || -> Option<[f64; 3]> {
        Some([
            get("feVelocity_ft_s_X")?,
            get("feVelocity_ft_s_Y")?,
            get("feVelocity_ft_s_Z")?,
        ])
    };
    match name {
        // ḣ = −v_D.
        "altitudeRateWrtMsl_ft_min" => Some(-60.0 * velocity()?[2]),
        // The cases with a control law fly in still air: V = |v_E|.
        "trueAirspeed_nmi_h" => {
            let v = velocity()?;
            let speed_m_s = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() * METRES_PER_FOOT;
            Some(knots(speed_m_s))
        }
        "gePosition_ft_X" | "gePosition_ft_Y" | "gePosition_ft_Z" => {
            let lat = get("latitude_deg")?.to_radians();
            let lon = get("longitude_deg")?.to_radians();
            let h = get("altitudeMsl_ft")? * METRES_PER_FOOT;
            let axis = (name.as_bytes()[name.len() - 1] - b'X') as usize;
            Some(feet(ecef(lat, lon, h)[axis]))
        }
        _ => None,
    }
}

/// The WGS-84 ECEF position (m) of a geodetic point, by the generated
/// kernel.
fn ecef(lat: f64, lon: f64, h: f64) -> [f64; 3] {
    let mut g = [0.0; 12];
    g[..3].copy_from_slice(&[lat, lon, h]);
    let mut x = [0.0; 13];
    crate::generated::earth_wgs84_state_from_geodetic(&g, &mut x);
    [x[0], x[1], x[2]]
}
