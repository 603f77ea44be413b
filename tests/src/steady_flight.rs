//! Hand-written reference of the steady-flight construction of Stevens &
//! Lewis, *Aircraft Control and Simulation*, 3rd ed., §3.6: the bank angle of
//! the turn-coordination constraint, the pitch angle of the rate-of-climb
//! constraint and the body rates of a steady turn or pull-up. Written from
//! the book's formulas (docs/conventions.md "Steady-flight trim"), not from
//! derive/ or the generated kernels.

/// φ (rad) of a coordinated turn at α, β, γ (rad) and G = ψ̇ V / g.
pub fn coordinated_bank(alpha: f64, beta: f64, gamma: f64, g_factor: f64) -> f64 {
    let a = 1.0 - g_factor * alpha.tan() * beta.sin();
    let b = gamma.sin() / beta.cos();
    let c = 1.0 + g_factor * g_factor * beta.cos() * beta.cos();
    let tan_phi = g_factor
        * (beta.cos() / alpha.cos())
        * ((a - b * b)
            + b * alpha.tan()
                * (c * (1.0 - b * b) + g_factor * g_factor * beta.sin().powi(2)).sqrt())
        / (a * a - b * b * (1.0 + c * alpha.tan().powi(2)));
    tan_phi.atan()
}

/// θ (rad) of the rate-of-climb constraint at α, β, φ, γ (rad).
pub fn climb_pitch(alpha: f64, beta: f64, phi: f64, gamma: f64) -> f64 {
    let a = alpha.cos() * beta.cos();
    let b = phi.sin() * beta.sin() + phi.cos() * alpha.sin() * beta.cos();
    let sg = gamma.sin();
    ((a * b + sg * (a * a - sg * sg + b * b).sqrt()) / (a * a - sg * sg)).atan()
}

/// The 12 body-axis states (u, v, w, p, q, r, φ, θ, ψ, x_N, y_E, z_D) of
/// steady flight at α, β and condition c = (V, h, γ, ψ̇, q_pull), with gravity
/// `g` (m/s²); heading and position zero.
pub fn body_state(alpha: f64, beta: f64, c: &[f64; 5], g: f64) -> [f64; 12] {
    let [speed, altitude, gamma, turn_rate, pull] = *c;
    let phi = coordinated_bank(alpha, beta, gamma, turn_rate * speed / g);
    let theta = climb_pitch(alpha, beta, phi, gamma);
    [
        speed * alpha.cos() * beta.cos(),
        speed * beta.sin(),
        speed * alpha.sin() * beta.cos(),
        -turn_rate * theta.sin(),
        turn_rate * phi.sin() * theta.cos() + pull,
        turn_rate * phi.cos() * theta.cos(),
        phi,
        theta,
        0.0,
        0.0,
        0.0,
        -altitude,
    ]
}
