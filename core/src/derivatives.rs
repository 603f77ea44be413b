//! Dimensional stability derivatives, derivative tables and linear models.
//!
//! A [`DerivativeTable`] is a linear aircraft model written the way flight-
//! dynamics texts publish one: a reference flight condition and the dimensional
//! stability derivatives (Xu = ∂X/∂u, …) in stability axes. It comes from a
//! `kind = "derivatives"` file (see `docs/aircraft-files.md`) or from the
//! closed-form derivatives of a coefficient-form aircraft
//! (in the tests, `flightgen_tests::reference::stability_derivatives`); both go through the same
//! state-space assembly here.
//!
//! The small-perturbation equations are Etkin & Reid's (*Dynamics of Flight*,
//! eqs. 4.9,18 and 4.9,19), with the Zẇ and Mẇ terms solved exactly:
//!
//! ```text
//! longitudinal, x = (Δu, Δw, Δq, Δθ), u = (δe, δT):
//!   m Δu̇ − Xẇ Δẇ    = Xu Δu + Xw Δw + Xq Δq − m g cosθ0 Δθ + Xδe δe + XδT δT
//!   (m − Zẇ) Δẇ     = Zu Δu + Zw Δw + (Zq + m u0) Δq − m g sinθ0 Δθ + Zδe δe + ZδT δT
//!   Iy Δq̇ − Mẇ Δẇ   = Mu Δu + Mw Δw + Mq Δq + Mδe δe + MδT δT
//!   Δθ̇ = Δq
//! lateral, x = (Δv, Δp, Δr, Δφ), u = (δa, δr):
//!   m Δv̇            = Yv Δv + Yp Δp + (Yr − m u0) Δr + m g cosθ0 Δφ + Yδa δa + Yδr δr
//!   Ix Δṗ − Ixz Δṙ  = Lv Δv + Lp Δp + Lr Δr + Lδa δa + Lδr δr
//!   Iz Δṙ − Ixz Δṗ  = Nv Δv + Np Δp + Nr Δr + Nδa δa + Nδr δr
//!   Δφ̇ = Δp + tanθ0 Δr
//! ```
//!
//! Etkin neglects Xq and Xẇ; they are kept (default zero) because keeping them
//! costs nothing and this crate's own aircraft model gives them exactly zero.
//! Ixz here is Etkin's Izx (conventions.md, "Inertia").
//!
//! Conversions to and from dimensionless derivatives follow Etkin & Reid
//! Tables 4.4 and 4.5.

use nalgebra::{Matrix4, Matrix4x2, RowVector4};

/// The reference (equilibrium) flight condition of a derivative table.
/// Stability axes: x along the equilibrium velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReferenceCondition {
    /// Equilibrium airspeed u0 along stability x, m/s.
    pub u0: f64,
    /// Air density ρ, kg/m³.
    pub rho: f64,
    /// Equilibrium pitch angle of the stability axes θ0 (the flight-path angle
    /// in steady flight), rad.
    pub theta0: f64,
    /// Gravitational acceleration g, m/s².
    pub g: f64,
    /// Mass m, kg.
    pub mass: f64,
    /// Wing reference area S, m².
    pub s_ref: f64,
    /// Mean aerodynamic chord c̄, m.
    pub c_bar: f64,
    /// Wing span b, m.
    pub b_span: f64,
}

impl ReferenceCondition {
    /// Dynamic pressure q̄ = ½ ρ u0², Pa.
    pub fn dynamic_pressure(&self) -> f64 {
        0.5 * self.rho * self.u0 * self.u0
    }

    /// Weight coefficient Cw0 = m g / (½ ρ u0² S), –.
    pub fn weight_coefficient(&self) -> f64 {
        self.mass * self.g / (self.dynamic_pressure() * self.s_ref)
    }

    /// The scales of the longitudinal derivatives (reference length c̄).
    fn longitudinal_scales(&self) -> Scales {
        Scales::new(self, self.c_bar)
    }

    /// The scales of the lateral derivatives (reference length b).
    fn lateral_scales(&self) -> Scales {
        Scales::new(self, self.b_span)
    }

    /// The equilibrium parts of Xu and Zu, N·s/m (see
    /// [`LongitudinalDerivatives::to_dimensionless`]).
    fn equilibrium_u_terms(&self) -> (f64, f64) {
        let (sin_theta0, cos_theta0) = self.theta0.sin_cos();
        let weight_term = 2.0 * self.mass * self.g / self.u0;
        (weight_term * sin_theta0, -weight_term * cos_theta0)
    }
}

/// What a dimensionless derivative is multiplied by to give the dimensional
/// one (Etkin & Reid Tables 4.4 and 4.5), for one reference length ℓ: c̄ for
/// the longitudinal derivatives, b for the lateral ones. Moments carry one
/// more ℓ than forces.
struct Scales {
    /// ½ρu0S, kg/s: force per velocity (Xu, Xw, Zu, Zw, Yv).
    force_per_velocity: f64,
    /// ½ρu0Sℓ, kg·m/s: moment per velocity (Mu, Mw, Lv, Nv).
    moment_per_velocity: f64,
    /// ¼ρu0Sℓ, kg·m/s: force per rate (Xq, Zq, Yp, Yr).
    force_per_rate: f64,
    /// ¼ρu0Sℓ², kg·m²/s: moment per rate (Mq, Lp, Lr, Np, Nr).
    moment_per_rate: f64,
    /// ¼ρSℓ, kg: force per ẇ (Xẇ, Zẇ).
    force_per_acceleration: f64,
    /// ¼ρSℓ², kg·m: moment per ẇ (Mẇ).
    moment_per_acceleration: f64,
    /// q̄S, N: force per unit control.
    control_force: f64,
    /// q̄Sℓ, N·m: moment per unit control.
    control_moment: f64,
}

impl Scales {
    fn new(c: &ReferenceCondition, length: f64) -> Self {
        let force_per_velocity = 0.5 * c.rho * c.u0 * c.s_ref;
        let force_per_rate = 0.25 * c.rho * c.u0 * c.s_ref * length;
        let force_per_acceleration = 0.25 * c.rho * c.s_ref * length;
        let control_force = c.dynamic_pressure() * c.s_ref;
        Self {
            force_per_velocity,
            moment_per_velocity: force_per_velocity * length,
            force_per_rate,
            moment_per_rate: force_per_rate * length,
            force_per_acceleration,
            moment_per_acceleration: force_per_acceleration * length,
            control_force,
            control_moment: control_force * length,
        }
    }
}

/// Longitudinal dimensional stability derivatives, stability axes. Forces in
/// N, moments in N·m, per m/s (u, w), per rad/s (q) or per m/s² (ẇ).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LongitudinalDerivatives {
    /// ∂X/∂u, N·s/m.
    pub x_u: f64,
    /// ∂X/∂w, N·s/m.
    pub x_w: f64,
    /// ∂X/∂q, N·s/rad.
    pub x_q: f64,
    /// ∂X/∂ẇ, N·s²/m.
    pub x_w_dot: f64,
    /// ∂Z/∂u, N·s/m.
    pub z_u: f64,
    /// ∂Z/∂w, N·s/m.
    pub z_w: f64,
    /// ∂Z/∂q, N·s/rad.
    pub z_q: f64,
    /// ∂Z/∂ẇ, N·s²/m.
    pub z_w_dot: f64,
    /// ∂M/∂u, N·s.
    pub m_u: f64,
    /// ∂M/∂w, N·s.
    pub m_w: f64,
    /// ∂M/∂q, N·m·s/rad.
    pub m_q: f64,
    /// ∂M/∂ẇ, N·s².
    pub m_w_dot: f64,
}

/// Longitudinal control derivatives: elevator (per rad) and throttle (per unit
/// δT), stability axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LongitudinalControlDerivatives {
    /// ∂X/∂δe, N/rad.
    pub x_de: f64,
    /// ∂Z/∂δe, N/rad.
    pub z_de: f64,
    /// ∂M/∂δe, N·m/rad.
    pub m_de: f64,
    /// ∂X/∂δT, N.
    pub x_dt: f64,
    /// ∂Z/∂δT, N.
    pub z_dt: f64,
    /// ∂M/∂δT, N·m.
    pub m_dt: f64,
}

/// The longitudinal part of a derivative table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LongitudinalTable {
    /// Pitch moment of inertia Iy, kg·m².
    pub iy: f64,
    /// Stability derivatives.
    pub derivatives: LongitudinalDerivatives,
    /// Control derivatives, if the table has them.
    pub controls: Option<LongitudinalControlDerivatives>,
}

/// Lateral-directional dimensional stability derivatives, stability axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LateralDerivatives {
    /// ∂Y/∂v, N·s/m.
    pub y_v: f64,
    /// ∂Y/∂p, N·s/rad.
    pub y_p: f64,
    /// ∂Y/∂r, N·s/rad.
    pub y_r: f64,
    /// ∂L/∂v, N·s.
    pub l_v: f64,
    /// ∂L/∂p, N·m·s/rad.
    pub l_p: f64,
    /// ∂L/∂r, N·m·s/rad.
    pub l_r: f64,
    /// ∂N/∂v, N·s.
    pub n_v: f64,
    /// ∂N/∂p, N·m·s/rad.
    pub n_p: f64,
    /// ∂N/∂r, N·m·s/rad.
    pub n_r: f64,
}

/// Lateral control derivatives: aileron and rudder, per rad, stability axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LateralControlDerivatives {
    /// ∂Y/∂δa, N/rad.
    pub y_da: f64,
    /// ∂Y/∂δr, N/rad.
    pub y_dr: f64,
    /// ∂L/∂δa, N·m/rad.
    pub l_da: f64,
    /// ∂L/∂δr, N·m/rad.
    pub l_dr: f64,
    /// ∂N/∂δa, N·m/rad.
    pub n_da: f64,
    /// ∂N/∂δr, N·m/rad.
    pub n_dr: f64,
}

/// Roll–yaw inertia in stability axes (it changes with the equilibrium α).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LateralInertia {
    /// Ix, stability axes, kg·m².
    pub ix: f64,
    /// Iz, stability axes, kg·m².
    pub iz: f64,
    /// Ixz = ∫ x z dm, stability axes (Etkin's Izx), kg·m².
    pub ixz: f64,
}

/// The lateral-directional part of a derivative table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LateralTable {
    /// Roll–yaw inertia, stability axes.
    pub inertia: LateralInertia,
    /// Stability derivatives.
    pub derivatives: LateralDerivatives,
    /// Control derivatives, if the table has them.
    pub controls: Option<LateralControlDerivatives>,
}

/// A linear aircraft model as a reference condition plus dimensional
/// derivatives, SI units, stability axes.
#[derive(Clone, Debug, PartialEq)]
pub struct DerivativeTable {
    /// Human-readable name.
    pub name: String,
    /// Reference flight condition, mass and geometry.
    pub condition: ReferenceCondition,
    /// Longitudinal part (always present).
    pub longitudinal: LongitudinalTable,
    /// Lateral-directional part, if the table has one.
    pub lateral: Option<LateralTable>,
}

/// A 4-state linear model ẋ = A x + B u.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateSpace {
    /// System matrix A, SI units per state (see the assembling function).
    pub a: Matrix4<f64>,
    /// Control matrix B, if control derivatives were given.
    pub b: Option<Matrix4x2<f64>>,
}

impl DerivativeTable {
    /// Longitudinal model, x = (Δu m/s, Δw m/s, Δq rad/s, Δθ rad),
    /// u = (δe rad, δT).
    pub fn longitudinal_model(&self) -> StateSpace {
        longitudinal_state_space(&self.condition, &self.longitudinal)
    }

    /// Lateral model, x = (Δv m/s, Δp rad/s, Δr rad/s, Δφ rad),
    /// u = (δa rad, δr rad); `None` if the table has no lateral part.
    pub fn lateral_model(&self) -> Option<StateSpace> {
        self.lateral
            .as_ref()
            .map(|lateral| lateral_state_space(&self.condition, lateral))
    }
}

/// Longitudinal state space (Etkin & Reid eq. 4.9,18), with (m − Zẇ), Mẇ and
/// Xẇ handled exactly. x = (Δu, Δw, Δq, Δθ), u = (δe, δT).
pub fn longitudinal_state_space(
    condition: &ReferenceCondition,
    table: &LongitudinalTable,
) -> StateSpace {
    let c = condition;
    let d = &table.derivatives;
    let (sin_theta0, cos_theta0) = c.theta0.sin_cos();
    let weight = c.mass * c.g;

    // The ẇ equation stands alone once Zẇ is moved to the left: solve it first,
    // then substitute Δẇ into the u and q equations, which carry Xẇ Δẇ and Mẇ Δẇ.
    let mass_with_z_w_dot = c.mass - d.z_w_dot;
    let w_row = RowVector4::new(d.z_u, d.z_w, d.z_q + c.mass * c.u0, -weight * sin_theta0)
        / mass_with_z_w_dot;
    let u_row =
        (RowVector4::new(d.x_u, d.x_w, d.x_q, -weight * cos_theta0) + w_row * d.x_w_dot) / c.mass;
    let q_row = (RowVector4::new(d.m_u, d.m_w, d.m_q, 0.0) + w_row * d.m_w_dot) / table.iy;
    let theta_row = RowVector4::new(0.0, 0.0, 1.0, 0.0);
    let a = Matrix4::from_rows(&[u_row, w_row, q_row, theta_row]);

    let b = table.controls.map(|k| {
        let w = [k.z_de / mass_with_z_w_dot, k.z_dt / mass_with_z_w_dot];
        let u = [
            (k.x_de + d.x_w_dot * w[0]) / c.mass,
            (k.x_dt + d.x_w_dot * w[1]) / c.mass,
        ];
        let q = [
            (k.m_de + d.m_w_dot * w[0]) / table.iy,
            (k.m_dt + d.m_w_dot * w[1]) / table.iy,
        ];
        Matrix4x2::new(u[0], u[1], w[0], w[1], q[0], q[1], 0.0, 0.0)
    });
    StateSpace { a, b }
}

/// Lateral state space (Etkin & Reid eq. 4.9,19), with the roll–yaw inertia
/// coupling through Ixz solved exactly. x = (Δv, Δp, Δr, Δφ), u = (δa, δr).
pub fn lateral_state_space(condition: &ReferenceCondition, table: &LateralTable) -> StateSpace {
    let c = condition;
    let d = &table.derivatives;
    let LateralInertia { ix, iz, ixz } = table.inertia;
    // [Ix −Ixz; −Ixz Iz] (ṗ, ṙ) = (L, N)  ⇒  (ṗ, ṙ) = [Iz Ixz; Ixz Ix] (L, N) / Γ.
    let gamma = ix * iz - ixz * ixz;
    let roll = |l: f64, n: f64| (iz * l + ixz * n) / gamma;
    let yaw = |l: f64, n: f64| (ixz * l + ix * n) / gamma;

    let a = Matrix4::new(
        d.y_v / c.mass,
        d.y_p / c.mass,
        d.y_r / c.mass - c.u0,
        c.g * c.theta0.cos(),
        roll(d.l_v, d.n_v),
        roll(d.l_p, d.n_p),
        roll(d.l_r, d.n_r),
        0.0,
        yaw(d.l_v, d.n_v),
        yaw(d.l_p, d.n_p),
        yaw(d.l_r, d.n_r),
        0.0,
        0.0,
        1.0,
        c.theta0.tan(),
        0.0,
    );
    let b = table.controls.map(|k| {
        Matrix4x2::new(
            k.y_da / c.mass,
            k.y_dr / c.mass,
            roll(k.l_da, k.n_da),
            roll(k.l_dr, k.n_dr),
            yaw(k.l_da, k.n_da),
            yaw(k.l_dr, k.n_dr),
            0.0,
            0.0,
        )
    });
    StateSpace { a, b }
}

/// Longitudinal dimensionless derivatives, stability axes, per radian
/// (Etkin & Reid Table 4.4). `_u` derivatives are with respect to û = Δu/u0,
/// `_q` to q̂ = q c̄/(2u0), `_alpha_dot` to α̇ c̄/(2u0). Cx and Cz are the
/// force coefficients along stability x and z (not CD, CL).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DimensionlessLongitudinal {
    /// ∂Cx/∂û, –.
    pub c_x_u: f64,
    /// ∂Cx/∂α, 1/rad.
    pub c_x_alpha: f64,
    /// ∂Cx/∂q̂, 1/rad.
    pub c_x_q: f64,
    /// ∂Cx/∂α̇̂, 1/rad.
    pub c_x_alpha_dot: f64,
    /// ∂Cz/∂û, –.
    pub c_z_u: f64,
    /// ∂Cz/∂α, 1/rad.
    pub c_z_alpha: f64,
    /// ∂Cz/∂q̂, 1/rad.
    pub c_z_q: f64,
    /// ∂Cz/∂α̇̂, 1/rad.
    pub c_z_alpha_dot: f64,
    /// ∂Cm/∂û, –.
    pub c_m_u: f64,
    /// ∂Cm/∂α, 1/rad.
    pub c_m_alpha: f64,
    /// ∂Cm/∂q̂, 1/rad.
    pub c_m_q: f64,
    /// ∂Cm/∂α̇̂, 1/rad.
    pub c_m_alpha_dot: f64,
}

/// Longitudinal dimensionless control derivatives, stability axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DimensionlessLongitudinalControls {
    /// ∂Cx/∂δe, 1/rad.
    pub c_x_de: f64,
    /// ∂Cz/∂δe, 1/rad.
    pub c_z_de: f64,
    /// ∂Cm/∂δe, 1/rad.
    pub c_m_de: f64,
    /// ∂Cx/∂δT, –.
    pub c_x_dt: f64,
    /// ∂Cz/∂δT, –.
    pub c_z_dt: f64,
    /// ∂Cm/∂δT, –.
    pub c_m_dt: f64,
}

/// Lateral dimensionless derivatives, stability axes, per radian (Etkin & Reid
/// Table 4.5). `_p`, `_r` are with respect to p̂ = p b/(2u0), r̂ = r b/(2u0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DimensionlessLateral {
    /// ∂CY/∂β, 1/rad.
    pub c_y_beta: f64,
    /// ∂CY/∂p̂, 1/rad.
    pub c_y_p: f64,
    /// ∂CY/∂r̂, 1/rad.
    pub c_y_r: f64,
    /// ∂Cl/∂β, 1/rad.
    pub c_l_beta: f64,
    /// ∂Cl/∂p̂, 1/rad.
    pub c_l_p: f64,
    /// ∂Cl/∂r̂, 1/rad.
    pub c_l_r: f64,
    /// ∂Cn/∂β, 1/rad.
    pub c_n_beta: f64,
    /// ∂Cn/∂p̂, 1/rad.
    pub c_n_p: f64,
    /// ∂Cn/∂r̂, 1/rad.
    pub c_n_r: f64,
}

/// Lateral dimensionless control derivatives, stability axes, per radian.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DimensionlessLateralControls {
    /// ∂CY/∂δa, 1/rad.
    pub c_y_da: f64,
    /// ∂CY/∂δr, 1/rad.
    pub c_y_dr: f64,
    /// ∂Cl/∂δa, 1/rad.
    pub c_l_da: f64,
    /// ∂Cl/∂δr, 1/rad.
    pub c_l_dr: f64,
    /// ∂Cn/∂δa, 1/rad.
    pub c_n_da: f64,
    /// ∂Cn/∂δr, 1/rad.
    pub c_n_dr: f64,
}

impl LongitudinalDerivatives {
    /// Dimensionless form (Etkin & Reid Table 4.4, inverted). Cxu and Czu
    /// leave out the equilibrium parts of Xu and Zu, `ρ u0 S Cw0 sinθ0` and
    /// `−ρ u0 S Cw0 cosθ0` (that is `2 m g sinθ0 / u0` and
    /// `−2 m g cosθ0 / u0`), which come from differentiating ½ρV² at
    /// equilibrium.
    pub fn to_dimensionless(&self, c: &ReferenceCondition) -> DimensionlessLongitudinal {
        let s = c.longitudinal_scales();
        let (x_u_equilibrium, z_u_equilibrium) = c.equilibrium_u_terms();
        DimensionlessLongitudinal {
            c_x_u: (self.x_u - x_u_equilibrium) / s.force_per_velocity,
            c_x_alpha: self.x_w / s.force_per_velocity,
            c_x_q: self.x_q / s.force_per_rate,
            c_x_alpha_dot: self.x_w_dot / s.force_per_acceleration,
            c_z_u: (self.z_u - z_u_equilibrium) / s.force_per_velocity,
            c_z_alpha: self.z_w / s.force_per_velocity,
            c_z_q: self.z_q / s.force_per_rate,
            c_z_alpha_dot: self.z_w_dot / s.force_per_acceleration,
            c_m_u: self.m_u / s.moment_per_velocity,
            c_m_alpha: self.m_w / s.moment_per_velocity,
            c_m_q: self.m_q / s.moment_per_rate,
            c_m_alpha_dot: self.m_w_dot / s.moment_per_acceleration,
        }
    }
}

impl DimensionlessLongitudinal {
    /// Dimensional form (Etkin & Reid Table 4.4): e.g. Xu = ρu0S Cw0 sinθ0 +
    /// ½ρu0S Cxu, Zẇ = ¼ρSc̄ Czα̇, Mq = ¼ρu0Sc̄² Cmq.
    pub fn to_dimensional(&self, c: &ReferenceCondition) -> LongitudinalDerivatives {
        let s = c.longitudinal_scales();
        let (x_u_equilibrium, z_u_equilibrium) = c.equilibrium_u_terms();
        LongitudinalDerivatives {
            x_u: x_u_equilibrium + s.force_per_velocity * self.c_x_u,
            x_w: s.force_per_velocity * self.c_x_alpha,
            x_q: s.force_per_rate * self.c_x_q,
            x_w_dot: s.force_per_acceleration * self.c_x_alpha_dot,
            z_u: z_u_equilibrium + s.force_per_velocity * self.c_z_u,
            z_w: s.force_per_velocity * self.c_z_alpha,
            z_q: s.force_per_rate * self.c_z_q,
            z_w_dot: s.force_per_acceleration * self.c_z_alpha_dot,
            m_u: s.moment_per_velocity * self.c_m_u,
            m_w: s.moment_per_velocity * self.c_m_alpha,
            m_q: s.moment_per_rate * self.c_m_q,
            m_w_dot: s.moment_per_acceleration * self.c_m_alpha_dot,
        }
    }
}

impl LongitudinalControlDerivatives {
    /// Dimensionless form: forces over q̄S, moments over q̄Sc̄.
    pub fn to_dimensionless(&self, c: &ReferenceCondition) -> DimensionlessLongitudinalControls {
        let s = c.longitudinal_scales();
        DimensionlessLongitudinalControls {
            c_x_de: self.x_de / s.control_force,
            c_z_de: self.z_de / s.control_force,
            c_m_de: self.m_de / s.control_moment,
            c_x_dt: self.x_dt / s.control_force,
            c_z_dt: self.z_dt / s.control_force,
            c_m_dt: self.m_dt / s.control_moment,
        }
    }
}

impl DimensionlessLongitudinalControls {
    /// Dimensional form: forces times q̄S, moments times q̄Sc̄.
    pub fn to_dimensional(&self, c: &ReferenceCondition) -> LongitudinalControlDerivatives {
        let s = c.longitudinal_scales();
        LongitudinalControlDerivatives {
            x_de: s.control_force * self.c_x_de,
            z_de: s.control_force * self.c_z_de,
            m_de: s.control_moment * self.c_m_de,
            x_dt: s.control_force * self.c_x_dt,
            z_dt: s.control_force * self.c_z_dt,
            m_dt: s.control_moment * self.c_m_dt,
        }
    }
}

impl LateralDerivatives {
    /// Dimensionless form (Etkin & Reid Table 4.5, inverted).
    pub fn to_dimensionless(&self, c: &ReferenceCondition) -> DimensionlessLateral {
        let s = c.lateral_scales();
        DimensionlessLateral {
            c_y_beta: self.y_v / s.force_per_velocity,
            c_y_p: self.y_p / s.force_per_rate,
            c_y_r: self.y_r / s.force_per_rate,
            c_l_beta: self.l_v / s.moment_per_velocity,
            c_l_p: self.l_p / s.moment_per_rate,
            c_l_r: self.l_r / s.moment_per_rate,
            c_n_beta: self.n_v / s.moment_per_velocity,
            c_n_p: self.n_p / s.moment_per_rate,
            c_n_r: self.n_r / s.moment_per_rate,
        }
    }
}

impl DimensionlessLateral {
    /// Dimensional form (Etkin & Reid Table 4.5): Yv = ½ρu0S CYβ,
    /// Lv = ½ρu0Sb Clβ, Yp = ¼ρu0Sb CYp, Lp = ¼ρu0Sb² Clp, and so on.
    pub fn to_dimensional(&self, c: &ReferenceCondition) -> LateralDerivatives {
        let s = c.lateral_scales();
        LateralDerivatives {
            y_v: s.force_per_velocity * self.c_y_beta,
            y_p: s.force_per_rate * self.c_y_p,
            y_r: s.force_per_rate * self.c_y_r,
            l_v: s.moment_per_velocity * self.c_l_beta,
            l_p: s.moment_per_rate * self.c_l_p,
            l_r: s.moment_per_rate * self.c_l_r,
            n_v: s.moment_per_velocity * self.c_n_beta,
            n_p: s.moment_per_rate * self.c_n_p,
            n_r: s.moment_per_rate * self.c_n_r,
        }
    }
}

impl LateralControlDerivatives {
    /// Dimensionless form: side force over q̄S, moments over q̄Sb.
    pub fn to_dimensionless(&self, c: &ReferenceCondition) -> DimensionlessLateralControls {
        let s = c.lateral_scales();
        DimensionlessLateralControls {
            c_y_da: self.y_da / s.control_force,
            c_y_dr: self.y_dr / s.control_force,
            c_l_da: self.l_da / s.control_moment,
            c_l_dr: self.l_dr / s.control_moment,
            c_n_da: self.n_da / s.control_moment,
            c_n_dr: self.n_dr / s.control_moment,
        }
    }
}

impl DimensionlessLateralControls {
    /// Dimensional form: side force times q̄S, moments times q̄Sb.
    pub fn to_dimensional(&self, c: &ReferenceCondition) -> LateralControlDerivatives {
        let s = c.lateral_scales();
        LateralControlDerivatives {
            y_da: s.control_force * self.c_y_da,
            y_dr: s.control_force * self.c_y_dr,
            l_da: s.control_moment * self.c_l_da,
            l_dr: s.control_moment * self.c_l_dr,
            n_da: s.control_moment * self.c_n_da,
            n_dr: s.control_moment * self.c_n_dr,
        }
    }
}
