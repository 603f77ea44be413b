//! Hand-written references of the coefficient aircraft and the Stevens &
//! Lewis F-16 over a round Earth (docs/conventions.md, "Round-Earth
//! vehicles"): their wings-level trim residuals over WGS-84, from the
//! round-Earth reference ([`crate::earth_reference`]: outputs, free air
//! acceleration, state derivative), each aircraft's reference force and
//! moment ([`crate::reference::aircraft::round_earth_forces_and_moments`],
//! [`crate::f16_reference::round_earth_force_moment`]) and the NESC F-16's
//! level-flight residual and level state
//! ([`crate::nesc_f16_reference::wgs84_trim`]). Written from the equations,
//! not from generated code.

use crate::earth_reference::{air_acceleration, air_of, outputs, state_derivative, WGS84};
use crate::f16_reference::{self, book, units, Tables};
use crate::nesc_f16_reference::wgs84_trim::{level_flight_residual, state};
use crate::reference::aircraft::round_earth_forces_and_moments;

/// The 747's residual (dV/dt, dv_D/dt, q̇) at z = (θ rad, throttle,
/// elevator rad), c (lat, lon rad, h m, v_N, v_E, v_D m/s, ψ rad) and its 44
/// parameters p; aileron and rudder zero, still air.
pub fn aircraft_residual(z: &[f64; 3], c: &[f64; 7], p: &[f64; 44]) -> [f64; 3] {
    let x = state(z, c);
    let y = outputs(&WGS84, &x, &[0.0; 3]);
    let a = air_acceleration(&WGS84, &x, &[0.0; 3]);
    let s = [a[0], a[1], a[2], x[10], x[11], x[12]];
    // Controls (δe, δa, δr, δT).
    let fm = round_earth_forces_and_moments(&air_of(&y), &s, &[z[2], 0.0, 0.0, z[1]], p);
    // p = (m, g, Ix, Iy, Iz, Ixz, …); the Earth's p = (m, Ix, Iy, Iz, Ixy, Iyz, Ixz).
    let xdot = state_derivative(&WGS84, &x, &fm, &[p[0], p[2], p[3], p[4], 0.0, 0.0, p[5]]);
    level_flight_residual(&x, &xdot, &y)
}

/// The F-16's mass (kg) and inertia (Ix, Iy, Iz, Ixz, kg·m²) from the book.
fn f16_mass_properties() -> (f64, [f64; 4]) {
    let inertia =
        [book::JXX, book::JYY, book::JZZ, book::JXZ].map(|j| j * units::KG_M2_PER_SLUG_FT2);
    (units::KILOGRAMS_PER_SLUG / book::INVERSE_MASS, inertia)
}

/// The F-16's residual (dV/dt, dv_D/dt, q̇, power rate) at z = (θ rad,
/// throttle, elevator rad, power %), c as above and the moment reference
/// xcg; aileron and rudder zero, still air.
pub fn f16_residual(t: &Tables, z: &[f64; 4], c: &[f64; 7], xcg: f64) -> [f64; 4] {
    let x = state(&[z[0], z[1], z[2]], c);
    let y = outputs(&WGS84, &x, &[0.0; 3]);
    let s = [f64::NAN, f64::NAN, f64::NAN, x[10], x[11], x[12], z[3]];
    let fm =
        f16_reference::round_earth_force_moment(t, &air_of(&y), &s, &[z[1], z[2], 0.0, 0.0], xcg);
    let (mass, [ix, iy, iz, ixz]) = f16_mass_properties();
    let force_moment = [fm[0], fm[1], fm[2], fm[3], fm[4], fm[5]];
    let xdot = state_derivative(
        &WGS84,
        &x,
        &force_moment,
        &[mass, ix, iy, iz, 0.0, 0.0, ixz],
    );
    let [dv, dvd, qdot] = level_flight_residual(&x, &xdot, &y);
    [dv, dvd, qdot, fm[6]]
}
