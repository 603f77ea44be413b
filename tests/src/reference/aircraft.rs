//! Hand-written nonlinear aircraft model.
//!
//! `ẋ = f(x, u, p)` exactly as `docs/conventions.md` ("Aircraft: arrays",
//! "Aircraft: model") writes it, coded by hand from the equations and never from
//! generated code: the generated aircraft kernel is tested against this.
//!
//! The only non-obvious step is α̇. CL and Cm depend on `α̇ = (u ẇ − w u̇)/(u² + w²)`,
//! so the X and Z force equations are implicit in u̇ and ẇ. The forces are affine
//! in α̇, so the two force equations become a 2×2 linear system in (u̇, ẇ), solved
//! here by Cramer's rule; q̇ then uses the solved α̇.

use flightgen::frames::{body_state_from_stability, stability_from_body};
use flightgen::layout::{AIRCRAFT_PARAM_LEN, CONTROL_LEN, STATE_LEN};

use super::atmosphere::{standard_atmosphere, SEA_LEVEL_DENSITY_KG_M3};

/// The 44 parameters under their names, so the equations below read like the
/// conventions page rather than like array arithmetic.
struct Params {
    mass: f64,
    g: f64,
    ix: f64,
    iy: f64,
    iz: f64,
    ixz: f64,
    s_ref: f64,
    c_bar: f64,
    b_span: f64,
    thrust_max: f64,
    thrust_density_exponent: f64,
    thrust_z_offset: f64,
    mach_ref: f64,
    c_lift_0: f64,
    c_lift_alpha: f64,
    c_lift_mach: f64,
    c_lift_q: f64,
    c_lift_alpha_dot: f64,
    c_lift_de: f64,
    c_drag_0: f64,
    c_drag_k: f64,
    c_lift_min_drag: f64,
    c_drag_mach: f64,
    c_m_0: f64,
    c_m_alpha: f64,
    c_m_mach: f64,
    c_m_q: f64,
    c_m_alpha_dot: f64,
    c_m_de: f64,
    c_y_beta: f64,
    c_y_p: f64,
    c_y_r: f64,
    c_y_da: f64,
    c_y_dr: f64,
    c_roll_beta: f64,
    c_roll_p: f64,
    c_roll_r: f64,
    c_roll_da: f64,
    c_roll_dr: f64,
    c_n_beta: f64,
    c_n_p: f64,
    c_n_r: f64,
    c_n_da: f64,
    c_n_dr: f64,
}

impl Params {
    fn new(p: &[f64; AIRCRAFT_PARAM_LEN]) -> Self {
        Params {
            mass: p[0],
            g: p[1],
            ix: p[2],
            iy: p[3],
            iz: p[4],
            ixz: p[5],
            s_ref: p[6],
            c_bar: p[7],
            b_span: p[8],
            thrust_max: p[9],
            thrust_density_exponent: p[10],
            thrust_z_offset: p[11],
            mach_ref: p[12],
            c_lift_0: p[13],
            c_lift_alpha: p[14],
            c_lift_mach: p[15],
            c_lift_q: p[16],
            c_lift_alpha_dot: p[17],
            c_lift_de: p[18],
            c_drag_0: p[19],
            c_drag_k: p[20],
            c_lift_min_drag: p[21],
            c_drag_mach: p[22],
            c_m_0: p[23],
            c_m_alpha: p[24],
            c_m_mach: p[25],
            c_m_q: p[26],
            c_m_alpha_dot: p[27],
            c_m_de: p[28],
            c_y_beta: p[29],
            c_y_p: p[30],
            c_y_r: p[31],
            c_y_da: p[32],
            c_y_dr: p[33],
            c_roll_beta: p[34],
            c_roll_p: p[35],
            c_roll_r: p[36],
            c_roll_da: p[37],
            c_roll_dr: p[38],
            c_n_beta: p[39],
            c_n_p: p[40],
            c_n_r: p[41],
            c_n_da: p[42],
            c_n_dr: p[43],
        }
    }
}

/// Air data and atmosphere at one state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AirData {
    /// True airspeed V = sqrt(u² + v² + w²), m/s.
    pub speed_m_s: f64,
    /// Angle of attack α = atan2(w, u), rad.
    pub alpha_rad: f64,
    /// Sideslip β = asin(v / V), rad.
    pub beta_rad: f64,
    /// Mach number M = V / a, –.
    pub mach: f64,
    /// Dynamic pressure q̄ = ½ ρ V², Pa.
    pub dynamic_pressure_pa: f64,
    /// Density ρ at h = −z_d, kg/m³.
    pub density_kg_m3: f64,
    /// Speed of sound a at h = −z_d, m/s.
    pub speed_of_sound_m_s: f64,
}

/// Air data of state `x` (conventions: "Air data", "Atmosphere").
pub fn air_data(x: &[f64; STATE_LEN]) -> AirData {
    let (u, v, w) = (x[0], x[1], x[2]);
    let atmosphere = standard_atmosphere(-x[11]);
    let speed = (u * u + v * v + w * w).sqrt();
    AirData {
        speed_m_s: speed,
        alpha_rad: w.atan2(u),
        beta_rad: (v / speed).asin(),
        mach: speed / atmosphere.speed_of_sound_m_s,
        dynamic_pressure_pa: 0.5 * atmosphere.density_kg_m3 * speed * speed,
        density_kg_m3: atmosphere.density_kg_m3,
        speed_of_sound_m_s: atmosphere.speed_of_sound_m_s,
    }
}

/// The six aerodynamic coefficients (conventions: "Coefficients").
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AeroCoefficients {
    /// Lift coefficient CL, –.
    pub c_lift: f64,
    /// Drag coefficient CD, –.
    pub c_drag: f64,
    /// Pitching-moment coefficient Cm, –.
    pub c_m: f64,
    /// Side-force coefficient CY, –.
    pub c_y: f64,
    /// Rolling-moment coefficient Cl, stability axes at the current α, –.
    pub c_roll: f64,
    /// Yawing-moment coefficient Cn, stability axes at the current α, –.
    pub c_n: f64,
}

/// Aerodynamic coefficients at state `x`, controls `u` and a given α̇ (rad/s).
///
/// α̇ is an argument, not computed here, because it depends on u̇ and ẇ: see
/// [`state_derivative`].
pub fn aero_coefficients(
    x: &[f64; STATE_LEN],
    u: &[f64; CONTROL_LEN],
    params: &[f64; AIRCRAFT_PARAM_LEN],
    alpha_dot_rad_s: f64,
) -> AeroCoefficients {
    aero_coefficients_in(
        &air_data(x),
        &[x[3], x[4], x[5]],
        u,
        params,
        alpha_dot_rad_s,
    )
}

/// Aerodynamic coefficients in the air `air` at the body rates relative to
/// it `rates` (rad/s), controls `u` and a given α̇ (rad/s): the flat and the
/// round Earth alike.
pub fn aero_coefficients_in(
    air: &AirData,
    rates: &[f64; 3],
    u: &[f64; CONTROL_LEN],
    params: &[f64; AIRCRAFT_PARAM_LEN],
    alpha_dot_rad_s: f64,
) -> AeroCoefficients {
    let p = Params::new(params);
    let [roll_rate, pitch_rate, yaw_rate] = *rates;
    let (elevator, aileron, rudder) = (u[0], u[1], u[2]);
    let (alpha, beta, speed) = (air.alpha_rad, air.beta_rad, air.speed_m_s);
    let delta_mach = air.mach - p.mach_ref;

    let q_hat = pitch_rate * p.c_bar / (2.0 * speed);
    let alpha_dot_hat = alpha_dot_rad_s * p.c_bar / (2.0 * speed);
    // Lateral rates in stability axes at the current α.
    let p_stability = roll_rate * alpha.cos() + yaw_rate * alpha.sin();
    let r_stability = yaw_rate * alpha.cos() - roll_rate * alpha.sin();
    let p_hat = p_stability * p.b_span / (2.0 * speed);
    let r_hat = r_stability * p.b_span / (2.0 * speed);

    let c_lift_static = p.c_lift_0 + p.c_lift_alpha * alpha + p.c_lift_mach * delta_mach;
    let c_lift = c_lift_static
        + p.c_lift_q * q_hat
        + p.c_lift_alpha_dot * alpha_dot_hat
        + p.c_lift_de * elevator;
    let lift_excess = c_lift_static - p.c_lift_min_drag;
    let c_drag = p.c_drag_0 + p.c_drag_k * lift_excess * lift_excess + p.c_drag_mach * delta_mach;
    let c_m = p.c_m_0
        + p.c_m_alpha * alpha
        + p.c_m_mach * delta_mach
        + p.c_m_q * q_hat
        + p.c_m_alpha_dot * alpha_dot_hat
        + p.c_m_de * elevator;
    let c_y = p.c_y_beta * beta
        + p.c_y_p * p_hat
        + p.c_y_r * r_hat
        + p.c_y_da * aileron
        + p.c_y_dr * rudder;
    let c_roll = p.c_roll_beta * beta
        + p.c_roll_p * p_hat
        + p.c_roll_r * r_hat
        + p.c_roll_da * aileron
        + p.c_roll_dr * rudder;
    let c_n = p.c_n_beta * beta
        + p.c_n_p * p_hat
        + p.c_n_r * r_hat
        + p.c_n_da * aileron
        + p.c_n_dr * rudder;

    AeroCoefficients {
        c_lift,
        c_drag,
        c_m,
        c_y,
        c_roll,
        c_n,
    }
}

/// Thrust T = δT T_max (ρ/ρ0)^n along body x, N.
pub fn thrust_n(throttle: f64, density_kg_m3: f64, params: &[f64; AIRCRAFT_PARAM_LEN]) -> f64 {
    let p = Params::new(params);
    throttle
        * p.thrust_max
        * (density_kg_m3 / SEA_LEVEL_DENSITY_KG_M3).powf(p.thrust_density_exponent)
}

/// Net aerodynamic plus propulsive force and moment in body axes,
/// `[X, Y, Z, L, M, N]` (N, N·m), at a given α̇ (rad/s).
pub fn forces_and_moments(
    x: &[f64; STATE_LEN],
    u: &[f64; CONTROL_LEN],
    params: &[f64; AIRCRAFT_PARAM_LEN],
    alpha_dot_rad_s: f64,
) -> [f64; 6] {
    forces_and_moments_in(
        &air_data(x),
        &[x[3], x[4], x[5]],
        u,
        params,
        alpha_dot_rad_s,
    )
}

/// Net force and moment in the air `air` at the body rates `rates` relative
/// to it, at a given α̇: [`forces_and_moments`] over any Earth.
pub fn forces_and_moments_in(
    air: &AirData,
    rates: &[f64; 3],
    u: &[f64; CONTROL_LEN],
    params: &[f64; AIRCRAFT_PARAM_LEN],
    alpha_dot_rad_s: f64,
) -> [f64; 6] {
    let p = Params::new(params);
    let c = aero_coefficients_in(air, rates, u, params, alpha_dot_rad_s);
    let thrust = thrust_n(u[3], air.density_kg_m3, params);
    let (sin_alpha, cos_alpha) = air.alpha_rad.sin_cos();
    let qs = air.dynamic_pressure_pa * p.s_ref;
    [
        qs * (c.c_lift * sin_alpha - c.c_drag * cos_alpha) + thrust,
        qs * c.c_y,
        -qs * (c.c_lift * cos_alpha + c.c_drag * sin_alpha),
        qs * p.b_span * (c.c_roll * cos_alpha - c.c_n * sin_alpha),
        qs * p.c_bar * c.c_m + p.thrust_z_offset * thrust,
        qs * p.b_span * (c.c_roll * sin_alpha + c.c_n * cos_alpha),
    ]
}

/// α̇ = (u ẇ − w u̇)/(u² + w²), rad/s, from the state and the body accelerations.
pub fn alpha_dot_rad_s(x: &[f64; STATE_LEN], u_dot: f64, w_dot: f64) -> f64 {
    let (u, w) = (x[0], x[2]);
    (u * w_dot - w * u_dot) / (u * u + w * w)
}

/// State derivative ẋ of the aircraft (12 states, conventions order).
pub fn state_derivative(
    x: &[f64; STATE_LEN],
    u: &[f64; CONTROL_LEN],
    params: &[f64; AIRCRAFT_PARAM_LEN],
) -> [f64; STATE_LEN] {
    let p = Params::new(params);
    let (vel_u, vel_v, vel_w) = (x[0], x[1], x[2]);
    let (roll_rate, pitch_rate, yaw_rate) = (x[3], x[4], x[5]);
    let (phi, theta, psi) = (x[6], x[7], x[8]);
    let (sin_phi, cos_phi) = phi.sin_cos();
    let (sin_theta, cos_theta) = theta.sin_cos();
    let (sin_psi, cos_psi) = psi.sin_cos();

    // Translational accelerations other than the aerodynamic force: gravity
    // and the ω × V term, from m (V̇ + ω × V) = F + m g.
    let kinematic_u = -p.g * sin_theta - pitch_rate * vel_w + yaw_rate * vel_v;
    let kinematic_v = p.g * cos_theta * sin_phi - yaw_rate * vel_u + roll_rate * vel_w;
    let kinematic_w = p.g * cos_theta * cos_phi - roll_rate * vel_v + pitch_rate * vel_u;

    // The forces are affine in α̇: F(α̇) = F(0) + (dF/dα̇) α̇. Only CL carries
    // α̇ into X and Z, through X = q̄S CL sinα and Z = −q̄S CL cosα.
    let air = air_data(x);
    let forces_without_alpha_dot = forces_and_moments(x, u, params, 0.0);
    let d_c_lift_d_alpha_dot = p.c_lift_alpha_dot * p.c_bar / (2.0 * air.speed_m_s);
    let qs = air.dynamic_pressure_pa * p.s_ref;
    let (sin_alpha, cos_alpha) = air.alpha_rad.sin_cos();
    let du_dot_d_alpha_dot = qs * d_c_lift_d_alpha_dot * sin_alpha / p.mass;
    let dw_dot_d_alpha_dot = -qs * d_c_lift_d_alpha_dot * cos_alpha / p.mass;
    let u_dot_without_alpha_dot = forces_without_alpha_dot[0] / p.mass + kinematic_u;
    let w_dot_without_alpha_dot = forces_without_alpha_dot[2] / p.mass + kinematic_w;

    // u̇ = u̇₀ + b_u α̇ and ẇ = ẇ₀ + b_w α̇ with α̇ = (u ẇ − w u̇)/d, d = u² + w²:
    //   (1 + b_u w/d) u̇ − (b_u u/d) ẇ = u̇₀
    //   (b_w w/d) u̇ + (1 − b_w u/d) ẇ = ẇ₀
    let d = vel_u * vel_u + vel_w * vel_w;
    let a11 = 1.0 + du_dot_d_alpha_dot * vel_w / d;
    let a12 = -du_dot_d_alpha_dot * vel_u / d;
    let a21 = dw_dot_d_alpha_dot * vel_w / d;
    let a22 = 1.0 - dw_dot_d_alpha_dot * vel_u / d;
    let determinant = a11 * a22 - a12 * a21;
    let u_dot = (u_dot_without_alpha_dot * a22 - a12 * w_dot_without_alpha_dot) / determinant;
    let w_dot = (a11 * w_dot_without_alpha_dot - a21 * u_dot_without_alpha_dot) / determinant;
    let alpha_dot = alpha_dot_rad_s(x, u_dot, w_dot);

    let [_, force_y, _, moment_l, moment_m, moment_n] = forces_and_moments(x, u, params, alpha_dot);
    let v_dot = force_y / p.mass + kinematic_v;

    // Moment equations (conventions, "Rigid body: equations"). L and N are
    // coupled through Ixz: Ix ṗ − Ixz ṙ = L', −Ixz ṗ + Iz ṙ = N'.
    let l_prime = moment_l - (p.iz - p.iy) * pitch_rate * yaw_rate + p.ixz * roll_rate * pitch_rate;
    let n_prime = moment_n - (p.iy - p.ix) * roll_rate * pitch_rate - p.ixz * pitch_rate * yaw_rate;
    let gamma = p.ix * p.iz - p.ixz * p.ixz;
    let p_dot = (p.iz * l_prime + p.ixz * n_prime) / gamma;
    let r_dot = (p.ixz * l_prime + p.ix * n_prime) / gamma;
    let q_dot = (moment_m
        - (p.ix - p.iz) * yaw_rate * roll_rate
        - p.ixz * (roll_rate * roll_rate - yaw_rate * yaw_rate))
        / p.iy;

    // Euler kinematics, 3-2-1.
    let tan_theta = sin_theta / cos_theta;
    let phi_dot = roll_rate + (pitch_rate * sin_phi + yaw_rate * cos_phi) * tan_theta;
    let theta_dot = pitch_rate * cos_phi - yaw_rate * sin_phi;
    let psi_dot = (pitch_rate * sin_phi + yaw_rate * cos_phi) / cos_theta;

    // Navigation: earth-frame velocity = L_BEᵀ (u, v, w).
    let l_be = [
        [cos_theta * cos_psi, cos_theta * sin_psi, -sin_theta],
        [
            sin_phi * sin_theta * cos_psi - cos_phi * sin_psi,
            sin_phi * sin_theta * sin_psi + cos_phi * cos_psi,
            sin_phi * cos_theta,
        ],
        [
            cos_phi * sin_theta * cos_psi + sin_phi * sin_psi,
            cos_phi * sin_theta * sin_psi - sin_phi * cos_psi,
            cos_phi * cos_theta,
        ],
    ];
    let body_velocity = [vel_u, vel_v, vel_w];
    let earth_velocity = |column: usize| {
        (0..3)
            .map(|row| l_be[row][column] * body_velocity[row])
            .sum::<f64>()
    };

    [
        u_dot,
        v_dot,
        w_dot,
        p_dot,
        q_dot,
        r_dot,
        phi_dot,
        theta_dot,
        psi_dot,
        earth_velocity(0),
        earth_velocity(1),
        earth_velocity(2),
    ]
}

/// The hand-written model written in stability axes at α0: the time
/// derivative of a stability-axis state (see
/// [`body_state_from_stability`]).
///
/// Velocity and rate derivatives rotate back by α0 (the stability frame is
/// fixed to the body); the stability-axis Euler angles obey the same 3-2-1
/// kinematics with the stability-axis rates (p_s, q, r_s). Its Jacobian at an
/// equilibrium is what stability-axis derivative tables describe.
pub fn stability_axis_state_derivative(
    x_s: &[f64; STATE_LEN],
    controls: &[f64; CONTROL_LEN],
    params: &[f64; AIRCRAFT_PARAM_LEN],
    alpha0: f64,
) -> [f64; STATE_LEN] {
    let body = body_state_from_stability(x_s, alpha0);
    let xdot = state_derivative(&body, controls, params);
    let (u_dot_s, w_dot_s) = stability_from_body(xdot[0], xdot[2], alpha0);
    let (p_dot_s, r_dot_s) = stability_from_body(xdot[3], xdot[5], alpha0);
    let (p_s, q, r_s) = (x_s[3], x_s[4], x_s[5]);
    let (sin_phi, cos_phi) = x_s[6].sin_cos();
    let (sin_theta, cos_theta) = x_s[7].sin_cos();
    [
        u_dot_s,
        xdot[1],
        w_dot_s,
        p_dot_s,
        xdot[4],
        r_dot_s,
        p_s + (q * sin_phi + r_s * cos_phi) * sin_theta / cos_theta,
        q * cos_phi - r_s * sin_phi,
        (q * sin_phi + r_s * cos_phi) / cos_theta,
        xdot[9],
        xdot[10],
        xdot[11],
    ]
}

/// The air data of a round-Earth force-and-moment kernel's `x` = (u_a, v_a,
/// w_a m/s, p, q, r rad/s, h m, ρ kg/m³, a m/s): the atmosphere is the one
/// given, not the standard atmosphere at h (which the aircraft never reads).
pub fn air_data_of(air: &[f64; 9]) -> AirData {
    let [u, v, w, .., density, speed_of_sound] = *air;
    let speed = (u * u + v * v + w * w).sqrt();
    AirData {
        speed_m_s: speed,
        alpha_rad: w.atan2(u),
        beta_rad: (v / speed).asin(),
        mach: speed / speed_of_sound,
        dynamic_pressure_pa: 0.5 * density * speed * speed,
        density_kg_m3: density,
        speed_of_sound_m_s: speed_of_sound,
    }
}

/// Force and moment over a round Earth (`aircraft_force_moment`): air data
/// `air`, `s` = (a_u, a_v, a_w m/s², inertial p, q, r rad/s), with the
/// body-frame rate of the air-relative velocity (u̇_a, ẇ_a) = (X, Z)/m +
/// (a_u, a_w). The forces are affine in α̇, F = F₀ + F′ α̇, with F′ from CL's
/// α̇ term alone; α̇ = (u_a ẇ_a − w_a u̇_a)/(u_a² + w_a²) is then one linear
/// equation: α̇ (1 − (u_a Z′ − w_a X′)/(m d)) = (u_a ẇ₀ − w_a u̇₀)/d.
pub fn round_earth_forces_and_moments(
    air: &[f64; 9],
    s: &[f64; 6],
    u: &[f64; CONTROL_LEN],
    params: &[f64; AIRCRAFT_PARAM_LEN],
) -> [f64; 6] {
    let p = Params::new(params);
    let data = air_data_of(air);
    let rates = [air[3], air[4], air[5]];
    let (ua, wa) = (air[0], air[2]);
    let without = forces_and_moments_in(&data, &rates, u, params, 0.0);
    let qs = data.dynamic_pressure_pa * p.s_ref;
    let d_c_lift = p.c_lift_alpha_dot * p.c_bar / (2.0 * data.speed_m_s);
    let (sin_alpha, cos_alpha) = data.alpha_rad.sin_cos();
    let (x_slope, z_slope) = (qs * d_c_lift * sin_alpha, -qs * d_c_lift * cos_alpha);
    let u_dot = without[0] / p.mass + s[0];
    let w_dot = without[2] / p.mass + s[2];
    let d = ua * ua + wa * wa;
    let alpha_dot =
        (ua * w_dot - wa * u_dot) / d / (1.0 - (ua * z_slope - wa * x_slope) / (p.mass * d));
    forces_and_moments_in(&data, &rates, u, params, alpha_dot)
}
