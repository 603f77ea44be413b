//! Hand-written reference of the NESC F-16 as a 6-DOF aircraft: the
//! aerodynamics of [`AeroReference`], the propulsion and mass properties of
//! the NESC files (nasa/simupy-flight @ 70754e6, `F16_prop.dml`,
//! `F16_inertia.dml`; the F-16 README's rule that the summed aero and
//! propulsive force and moment are transferred from the moment reference
//! centre at 35 % MAC to the centre of mass), and the rigid body of
//! [`reference::rigid_body`](crate::reference::rigid_body) with the US 1976
//! atmosphere of [`reference::atmosphere`](crate::reference::atmosphere).
//!
//! Written from those equations, not from generated code: the thrust tables
//! are read from `derive/daveml/nesc-f16/prop.dml` by string search (as the
//! aero reference reads its tables) and interpolated here. Inputs and outputs
//! in SI, in the order of the kernels `nesc_f16_xdot` and
//! `nesc_f16_force_moment`; controls (throttle 0…1 = PLA/100 %, elevator TED
//! +, aileron + for left roll, rudder TEL +, rad).

use std::fs;

use crate::nesc_f16_aero_reference::{grid, AeroReference, Grid};
use crate::reference::{atmosphere, rigid_body};
use crate::repo_root;

const FOOT_M: f64 = 0.3048;
const POUND_FORCE_N: f64 = 0.453_592_37 * 9.806_65;
const SLUG_KG: f64 = POUND_FORCE_N / FOOT_M;
const SLUG_FT2_KG_M2: f64 = SLUG_KG * FOOT_M * FOOT_M;
/// F16_inertia.dml: Ixx, Iyy, Izz, Izx (slug·ft²); Ixy = Iyz = 0.
const INERTIA_SLUG_FT2: [f64; 4] = [9496.0, 55814.0, 63100.0, 982.0];
/// F16_inertia.dml's reference chord, ft.
const CBAR_FT: f64 = 11.32;
/// The moment reference centre, % MAC.
const MRC_PCT_MAC: f64 = 35.0;
/// F16_prop.dml's military power, % PLA.
const MILITARY_PLA_PCT: f64 = 50.0;
/// F16_inertia.dml's totalMass, slug.
pub const MASS_SLUG: f64 = 637.1595;

/// The NESC F-16 reference: its aero and its three thrust tables.
pub struct NescF16Reference {
    aero: AeroReference,
    idle: Grid,
    military: Grid,
    maximum: Grid,
}

impl NescF16Reference {
    /// Reads the project's DAVE-ML files of the NESC F-16.
    pub fn load() -> Self {
        let path = repo_root().join("derive/daveml/nesc-f16/prop.dml");
        let text = fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        Self {
            aero: AeroReference::load(),
            idle: grid(&text, "T_IDLE_table"),
            military: grid(&text, "T_MIL_table"),
            maximum: grid(&text, "T_MAX_table"),
        }
    }

    /// Thrust along +x body, N: idle → military below 50 % PLA, military →
    /// maximum above, each bilinear in (Mach, altitude ft), held at the
    /// tables' edges.
    pub fn thrust_n(&self, pla_pct: f64, altitude_m: f64, mach: f64) -> f64 {
        let h_ft = altitude_m / FOOT_M;
        let [idle, military, maximum] =
            [&self.idle, &self.military, &self.maximum].map(|t| t.at2(mach, h_ft));
        let lbf = if pla_pct < MILITARY_PLA_PCT {
            idle + (military - idle) * pla_pct / MILITARY_PLA_PCT
        } else {
            military
                + (maximum - military) * (pla_pct - MILITARY_PLA_PCT) / (100.0 - MILITARY_PLA_PCT)
        };
        lbf * POUND_FORCE_N
    }

    /// Force (N) and moment about the centre of mass (N·m), body axes, from
    /// air = (u_a, v_a, w_a m/s, p, q, r rad/s, h m, ρ kg/m³, a m/s).
    pub fn force_moment(&self, air: &[f64; 9], u: &[f64; 4], cg_pct_mac: f64) -> [f64; 6] {
        let [ua, va, wa, p, q, r, h, rho, a] = *air;
        let speed = (ua * ua + va * va + wa * wa).sqrt();
        let (alpha, beta) = (wa.atan2(ua), (va / speed).asin());
        let [throttle, elevator, aileron, rudder] = *u;
        let c = self
            .aero
            .evaluate(&[speed, alpha, beta, p, q, r, elevator, aileron, rudder]);
        let (chord, span, area) = (c[0], c[1], c[2]);
        let qs = 0.5 * rho * speed * speed * area;
        let thrust = self.thrust_n(100.0 * throttle, h, speed / a);
        let force = [qs * c[3] + thrust, qs * c[4], qs * c[5]];
        let moment = [qs * span * c[6], qs * chord * c[7], qs * span * c[8]];
        // Centre of mass forward of the reference by 0.01 c̄ (35 − cg): M_cm = M_mrc − r × F.
        let dx = 0.01 * CBAR_FT * (MRC_PCT_MAC - cg_pct_mac) * FOOT_M;
        [
            force[0],
            force[1],
            force[2],
            moment[0],
            moment[1] + dx * force[2],
            moment[2] - dx * force[1],
        ]
    }

    /// ẋ (12) on a flat Earth: x body-axis state, u controls, p = (cg % MAC,
    /// mass kg, g m/s²); US 1976 air at h = −z_d, still air.
    pub fn xdot(&self, x: &[f64; 12], u: &[f64; 4], p: &[f64; 3]) -> [f64; 12] {
        let h = -x[11];
        let air = atmosphere::standard_atmosphere(h);
        let fm = self.force_moment(
            &[
                x[0],
                x[1],
                x[2],
                x[3],
                x[4],
                x[5],
                h,
                air.density_kg_m3,
                air.speed_of_sound_m_s,
            ],
            u,
            p[0],
        );
        let [ix, iy, iz, ixz] = INERTIA_SLUG_FT2.map(|i| i * SLUG_FT2_KG_M2);
        rigid_body::state_derivative(x, &fm, &[p[1], p[2], ix, iy, iz, ixz])
    }
}

/// F16_inertia.dml's Ix, Iy, Iz, Ixz in kg·m² (Ixy = Iyz = 0).
pub fn inertia_kg_m2() -> [f64; 4] {
    INERTIA_SLUG_FT2.map(|i| i * SLUG_FT2_KG_M2)
}

/// F16_inertia.dml's mass in kg.
pub fn mass_kg() -> f64 {
    MASS_SLUG * SLUG_KG
}

/// The NESC F-16 in wings-level steady flight over WGS-84, as the kernel
/// `nesc_f16_wgs84_trim` states it (docs/conventions.md, "Round-Earth
/// trim"), written from the equations with the round-Earth reference of
/// [`crate::earth_reference`]: z = (θ rad, throttle, elevator rad), c = (lat,
/// lon rad, h m, v_N, v_E, v_D m/s, ψ rad), p = (cg % MAC, mass kg).
pub mod wgs84_trim {
    use super::{NescF16Reference, INERTIA_SLUG_FT2, SLUG_FT2_KG_M2};
    use crate::earth_reference::{
        air_of, body_from_ned, ecef_from_body, outputs, state_derivative, state_from_geodetic,
        Planet, M3, WGS84,
    };

    /// (R_N, R_M): the prime-vertical and meridian radii of curvature at
    /// geodetic latitude `lat`, m: N = a/W of NIMA TR8350.2 eq. 4-14 and
    /// M = a (1 − e²)/W³, W = √(1 − e² sin² φ).
    pub fn radii(planet: &Planet, lat: f64) -> (f64, f64) {
        let e2 = planet.flattening * (2.0 - planet.flattening);
        let w = (1.0 - e2 * lat.sin().powi(2)).sqrt();
        let prime_vertical = planet.equatorial_radius_m / w;
        (
            prime_vertical,
            planet.equatorial_radius_m * (1.0 - e2) / (w * w * w),
        )
    }

    /// The inertial body rates of an attitude held steady relative to NED:
    /// C_BN (ω_EI + ω_NE), with the transport rate of Stevens, Lewis &
    /// Johnson §1.8 written as the rates of latitude and longitude,
    /// ω_NE^N = (λ̇ cos φ, −φ̇, −λ̇ sin φ), φ̇ = v_N/(R_M + h), λ̇ = v_E/((R_N + h) cos φ).
    pub fn rates(c: &[f64; 7], theta: f64) -> [f64; 3] {
        let [lat, _, h, vn, ve, _, psi] = *c;
        let (rn, rm) = radii(&WGS84, lat);
        let lat_rate = vn / (rm + h);
        let lon_rate = ve / ((rn + h) * lat.cos());
        let earth = WGS84.rotation_rate_rad_s;
        let ned = [
            (earth + lon_rate) * lat.cos(),
            -lat_rate,
            -(earth + lon_rate) * lat.sin(),
        ];
        let c_bn = body_from_ned(0.0, theta, psi);
        core::array::from_fn(|i| (0..3).map(|j| c_bn[i][j] * ned[j]).sum())
    }

    /// A unit quaternion q with R(q) = m (Shepperd's method: from the
    /// largest of the four squared components).
    pub fn quaternion_of(m: &M3) -> [f64; 4] {
        let t = m[0][0] + m[1][1] + m[2][2];
        let squares = [
            1.0 + t,
            1.0 + 2.0 * m[0][0] - t,
            1.0 + 2.0 * m[1][1] - t,
            1.0 + 2.0 * m[2][2] - t,
        ];
        let k = (0..4)
            .max_by(|&a, &b| squares[a].total_cmp(&squares[b]))
            .unwrap_or(0);
        let s = 2.0 * squares[k].sqrt();
        let pairs = [
            m[2][1] - m[1][2],
            m[0][2] - m[2][0],
            m[1][0] - m[0][1],
            m[1][0] + m[0][1],
            m[0][2] + m[2][0],
            m[2][1] + m[1][2],
        ];
        let [w, x, y, z] = match k {
            0 => [s / 4.0, pairs[0] / s, pairs[1] / s, pairs[2] / s],
            1 => [pairs[0] / s, s / 4.0, pairs[3] / s, pairs[4] / s],
            2 => [pairs[1] / s, pairs[3] / s, s / 4.0, pairs[5] / s],
            _ => [pairs[2] / s, pairs[4] / s, pairs[5] / s, s / 4.0],
        };
        debug_assert!((ecef_from_body(&[w, x, y, z])[0][0] - m[0][0]).abs() < 1e-12);
        [w, x, y, z]
    }

    /// The 13-state at z, c: position and velocity of the geodetic point,
    /// C_BE = C_BN(0, θ, ψ) C_NE as a quaternion, the steady rates.
    pub fn state(z: &[f64; 3], c: &[f64; 7]) -> [f64; 13] {
        let [lat, lon, h, vn, ve, vd, psi] = *c;
        let g = [lat, lon, h, vn, ve, vd, 0.0, z[0], psi, 0.0, 0.0, 0.0];
        let (r, v, c_be) = state_from_geodetic(&WGS84, &g);
        let c_eb: M3 = core::array::from_fn(|i| core::array::from_fn(|j| c_be[j][i]));
        let q = quaternion_of(&c_eb);
        let w = rates(c, z[0]);
        [
            r[0], r[1], r[2], v[0], v[1], v[2], q[0], q[1], q[2], q[3], w[0], w[1], w[2],
        ]
    }

    /// The residual (dV/dt, dv_D/dt, q̇) at state x with controls
    /// (throttle, elevator, 0, 0), still air.
    pub fn residual_at(
        f16: &NescF16Reference,
        x: &[f64; 13],
        throttle: f64,
        elevator: f64,
        p: &[f64; 2],
    ) -> [f64; 3] {
        let y = outputs(&WGS84, x, &[0.0; 3]);
        let fm = f16.force_moment(&air_of(&y), &[throttle, elevator, 0.0, 0.0], p[0]);
        let [ix, iy, iz, ixz] = INERTIA_SLUG_FT2.map(|i| i * SLUG_FT2_KG_M2);
        let xdot = state_derivative(&WGS84, x, &fm, &[p[1], ix, iy, iz, 0.0, 0.0, ixz]);
        level_flight_residual(x, &xdot, &y)
    }

    /// (dV/dt, dv_D/dt, q̇) at state x, still air, of ẋ with outputs y.
    /// dV/dt = v·v̇/|v| (the airspeed is |v| in still air); dv_D/dt =
    /// d/dt(−n̂·v) = −n̂·v̇ − ṅ̂·v, with n̂ the ellipsoid's upward normal
    /// turning at φ̇ north and λ̇ cos φ east as the aircraft moves:
    /// ṅ̂·v = v_N²/(R_M + h) + v_E²/(R_N + h).
    pub fn level_flight_residual(x: &[f64; 13], xdot: &[f64; 13], y: &[f64; 24]) -> [f64; 3] {
        let v = [x[3], x[4], x[5]];
        let v_dot = [xdot[3], xdot[4], xdot[5]];
        let speed = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let (lat, lon, h) = (y[0], y[1], y[2]);
        let (vn, ve) = (y[3], y[4]);
        let up = [lat.cos() * lon.cos(), lat.cos() * lon.sin(), lat.sin()];
        let (rn, rm) = radii(&WGS84, lat);
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        [
            dot(v, v_dot) / speed,
            -dot(up, v_dot) - (vn * vn / (rm + h) + ve * ve / (rn + h)),
            xdot[11],
        ]
    }

    /// The residual at z, c, p.
    pub fn residual(f16: &NescF16Reference, z: &[f64; 3], c: &[f64; 7], p: &[f64; 2]) -> [f64; 3] {
        residual_at(f16, &state(z, c), z[1], z[2], p)
    }
}
