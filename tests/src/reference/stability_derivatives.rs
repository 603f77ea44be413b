//! Closed-form dimensional stability derivatives from dimensionless coefficients.
//!
//! The textbook relations (Etkin & Reid, Tables 4.4 and 4.5), specialised to
//! exactly the aircraft model of
//! `docs/conventions.md`, evaluated at one symmetric, wings-level flight
//! condition and expressed in stability axes at its α0:
//!
//! - speed derivatives include `∂q̄/∂u = ρ u0` and the Mach derivatives through
//!   `∂M/∂u = 1/a`;
//! - `∂α/∂w = 1/u0`, `∂α̇/∂ẇ = 1/u0`, so `∂α̇̂/∂ẇ = c̄/(2u0²)`; `∂q̂/∂q = c̄/(2u0)`;
//! - drag follows the polar on the static lift only, so Xq = Xẇ = Xδe = 0;
//! - thrust lies along body x, at angle α0 below stability x (XδT ∝ cosα0,
//!   ZδT ∝ −sinα0), and does not vary with speed;
//! - the lateral rates are the stability-axis rates, `∂p̂/∂p_s = b/(2u0)`, and
//!   Cl, Cn are already stability-axis moments;
//! - the inertia is rotated to stability axes through α0.
//!
//! The derivatives are the true partial derivatives of the model's forces at
//! the given point (no equilibrium identity is used to simplify them). The
//! linear model assembled from them
//! ([`DerivativeTable::longitudinal_model`], [`DerivativeTable::lateral_model`])
//! is the model's Jacobian when the point is an equilibrium (u̇ = ẇ = q̇ = 0);
//! only then is α̇ zero there, which Etkin's equations assume.

use flightgen::derivatives::{
    DerivativeTable, LateralControlDerivatives, LateralDerivatives, LateralTable,
    LongitudinalControlDerivatives, LongitudinalDerivatives, LongitudinalTable, ReferenceCondition,
};
use flightgen::frames::stability_axis_inertia;
use flightgen::layout::AIRCRAFT_PARAM_LEN;

use super::atmosphere::{standard_atmosphere, SEA_LEVEL_DENSITY_KG_M3};

/// A symmetric, wings-level flight condition (normally a trim point): no
/// sideslip, no rates, no bank, neutral aileron and rudder.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrimPoint {
    /// True airspeed V0, m/s.
    pub speed: f64,
    /// Angle of attack α0 (body x to the velocity), rad.
    pub alpha: f64,
    /// Body-axis pitch angle θ0, rad. The stability axes' pitch is θ0 − α0
    /// (the flight-path angle).
    pub theta: f64,
    /// Elevator δe0, rad.
    pub elevator: f64,
    /// Throttle δT0, 0…1.
    pub throttle: f64,
    /// Geometric altitude h, m.
    pub altitude: f64,
}

impl TrimPoint {
    /// The body-axis state (conventions order) of this point, heading north at
    /// the origin.
    pub fn state(&self) -> [f64; 12] {
        let (sin_a, cos_a) = self.alpha.sin_cos();
        let mut x = [0.0; 12];
        x[0] = self.speed * cos_a;
        x[2] = self.speed * sin_a;
        x[7] = self.theta;
        x[11] = -self.altitude;
        x
    }

    /// The controls (δe, δa, δr, δT) of this point.
    pub fn controls(&self) -> [f64; 4] {
        [self.elevator, 0.0, 0.0, self.throttle]
    }
}

/// Closed-form stability-axis derivative table of the aircraft with parameter
/// array `params` (conventions.md order) at `point`.
pub fn stability_derivatives(
    params: &[f64; AIRCRAFT_PARAM_LEN],
    point: &TrimPoint,
) -> DerivativeTable {
    let [mass, g, ix, iy, iz, ixz, s, c_bar, b, thrust_max, density_exponent, z_thrust, mach_ref, ..] =
        *params;
    let [c_lift_0, c_lift_alpha, c_lift_mach, c_lift_q, c_lift_alpha_dot, c_lift_de] = [
        params[13], params[14], params[15], params[16], params[17], params[18],
    ];
    let [c_drag_0, c_drag_k, c_lift_min_drag, c_drag_mach] =
        [params[19], params[20], params[21], params[22]];
    let [c_m_0, c_m_alpha, c_m_mach, c_m_q, c_m_alpha_dot, c_m_de] = [
        params[23], params[24], params[25], params[26], params[27], params[28],
    ];
    let [c_y_beta, c_y_p, c_y_r, c_y_da, c_y_dr] =
        [params[29], params[30], params[31], params[32], params[33]];
    let [c_roll_beta, c_roll_p, c_roll_r, c_roll_da, c_roll_dr] =
        [params[34], params[35], params[36], params[37], params[38]];
    let [c_n_beta, c_n_p, c_n_r, c_n_da, c_n_dr] =
        [params[39], params[40], params[41], params[42], params[43]];

    let atmosphere = standard_atmosphere(point.altitude);
    let rho = atmosphere.density_kg_m3;
    let a = atmosphere.speed_of_sound_m_s;
    let v0 = point.speed;
    let alpha0 = point.alpha;
    let qs = 0.5 * rho * v0 * v0 * s;
    let delta_mach = v0 / a - mach_ref;

    // Coefficients at the point (q̂ = α̇̂ = 0).
    let c_lift_static = c_lift_0 + c_lift_alpha * alpha0 + c_lift_mach * delta_mach;
    let c_lift = c_lift_static + c_lift_de * point.elevator;
    let c_drag =
        c_drag_0 + c_drag_k * (c_lift_static - c_lift_min_drag).powi(2) + c_drag_mach * delta_mach;
    let c_m = c_m_0 + c_m_alpha * alpha0 + c_m_mach * delta_mach + c_m_de * point.elevator;
    let d_c_drag_d_c_lift_static = 2.0 * c_drag_k * (c_lift_static - c_lift_min_drag);

    // Coefficient slopes per unit perturbation of the stability-axis state.
    let per_u = 1.0 / a; // ∂M/∂u
    let per_w = 1.0 / v0; // ∂α/∂w
    let per_q = c_bar / (2.0 * v0); // ∂q̂/∂q
    let per_w_dot = c_bar / (2.0 * v0 * v0); // ∂α̇̂/∂ẇ
    let per_lateral_rate = b / (2.0 * v0); // ∂p̂/∂p_s, ∂r̂/∂r_s
    let per_v = 1.0 / v0; // ∂β/∂v
    let d_c_lift_du = c_lift_mach * per_u;
    let d_c_drag_du = (d_c_drag_d_c_lift_static * c_lift_mach + c_drag_mach) * per_u;
    let d_c_lift_dw = c_lift_alpha * per_w;
    let d_c_drag_dw = d_c_drag_d_c_lift_static * c_lift_alpha * per_w;
    // ∂q̄/∂u · S = ρ u0 S.
    let dqs_du = rho * v0 * s;

    // Stability axes at the point: X_s = q̄S(CL sinα_s − CD cosα_s) + T cosα0,
    // Z_s = −q̄S(CL cosα_s + CD sinα_s) − T sinα0 with α_s = α − α0 = 0, and
    // ∂α_s/∂w = 1/u0.
    let derivatives = LongitudinalDerivatives {
        x_u: -dqs_du * c_drag - qs * d_c_drag_du,
        x_w: qs * (c_lift * per_w - d_c_drag_dw),
        x_q: 0.0,
        x_w_dot: 0.0,
        z_u: -dqs_du * c_lift - qs * d_c_lift_du,
        z_w: -qs * (d_c_lift_dw + c_drag * per_w),
        z_q: -qs * c_lift_q * per_q,
        z_w_dot: -qs * c_lift_alpha_dot * per_w_dot,
        m_u: dqs_du * c_bar * c_m + qs * c_bar * c_m_mach * per_u,
        m_w: qs * c_bar * c_m_alpha * per_w,
        m_q: qs * c_bar * c_m_q * per_q,
        m_w_dot: qs * c_bar * c_m_alpha_dot * per_w_dot,
    };
    let thrust_per_throttle = thrust_max * (rho / SEA_LEVEL_DENSITY_KG_M3).powf(density_exponent);
    let (sin_a0, cos_a0) = alpha0.sin_cos();
    let longitudinal_controls = LongitudinalControlDerivatives {
        x_de: 0.0,
        z_de: -qs * c_lift_de,
        m_de: qs * c_bar * c_m_de,
        x_dt: thrust_per_throttle * cos_a0,
        z_dt: -thrust_per_throttle * sin_a0,
        m_dt: z_thrust * thrust_per_throttle,
    };

    let qsb = qs * b;
    let lateral = LateralDerivatives {
        y_v: qs * c_y_beta * per_v,
        y_p: qs * c_y_p * per_lateral_rate,
        y_r: qs * c_y_r * per_lateral_rate,
        l_v: qsb * c_roll_beta * per_v,
        l_p: qsb * c_roll_p * per_lateral_rate,
        l_r: qsb * c_roll_r * per_lateral_rate,
        n_v: qsb * c_n_beta * per_v,
        n_p: qsb * c_n_p * per_lateral_rate,
        n_r: qsb * c_n_r * per_lateral_rate,
    };
    let lateral_controls = LateralControlDerivatives {
        y_da: qs * c_y_da,
        y_dr: qs * c_y_dr,
        l_da: qsb * c_roll_da,
        l_dr: qsb * c_roll_dr,
        n_da: qsb * c_n_da,
        n_dr: qsb * c_n_dr,
    };

    DerivativeTable {
        name: format!(
            "closed-form derivatives at V = {v0} m/s, α = {alpha0} rad, h = {} m",
            point.altitude
        ),
        condition: ReferenceCondition {
            u0: v0,
            rho,
            theta0: point.theta - alpha0,
            g,
            mass,
            s_ref: s,
            c_bar,
            b_span: b,
        },
        longitudinal: LongitudinalTable {
            iy,
            derivatives,
            controls: Some(longitudinal_controls),
        },
        lateral: Some(LateralTable {
            inertia: stability_axis_inertia(ix, iz, ixz, alpha0),
            derivatives: lateral,
            controls: Some(lateral_controls),
        }),
    }
}
