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

/// F16_inertia.dml's mass in kg.
pub fn mass_kg() -> f64 {
    MASS_SLUG * SLUG_KG
}
