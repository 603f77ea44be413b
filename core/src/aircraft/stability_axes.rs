//! Stability axes: body axes rotated about y by the equilibrium angle of attack
//! α0 (conventions.md, "Frames"). The inertia is re-evaluated for each α0, and
//! the nonlinear model can be written in these axes so that its Jacobian is
//! directly comparable with stability-axis derivative tables.

use crate::derivatives::LateralInertia;
use crate::reference::aircraft::{state_derivative, CONTROL_COUNT, PARAM_COUNT, STATE_COUNT};

/// Stability-axis components (x_s, z_s) of a vector with body components
/// (x, z): x_s = x cosα0 + z sinα0, z_s = −x sinα0 + z cosα0.
pub fn stability_from_body(x: f64, z: f64, alpha0: f64) -> (f64, f64) {
    let (sin_a, cos_a) = alpha0.sin_cos();
    (x * cos_a + z * sin_a, -x * sin_a + z * cos_a)
}

/// Body components (x, z) of a vector with stability-axis components
/// (x_s, z_s): the inverse rotation of [`stability_from_body`].
pub fn body_from_stability(x_s: f64, z_s: f64, alpha0: f64) -> (f64, f64) {
    let (sin_a, cos_a) = alpha0.sin_cos();
    (x_s * cos_a - z_s * sin_a, x_s * sin_a + z_s * cos_a)
}

/// Roll–yaw inertia in stability axes from body-axis Ix, Iz, Ixz (kg·m²) and
/// α0 (rad). With x_s = x cosα0 + z sinα0 and z_s = −x sinα0 + z cosα0:
///
/// ```text
/// Ix_s  = Ix cos²α0 + Iz sin²α0 − Ixz sin 2α0
/// Iz_s  = Ix sin²α0 + Iz cos²α0 + Ixz sin 2α0
/// Ixz_s = Ixz cos 2α0 + ½ (Ix − Iz) sin 2α0
/// ```
pub fn stability_axis_inertia(ix: f64, iz: f64, ixz: f64, alpha0: f64) -> LateralInertia {
    let (sin_a, cos_a) = alpha0.sin_cos();
    let (sin_2a, cos_2a) = (2.0 * alpha0).sin_cos();
    LateralInertia {
        ix: ix * cos_a * cos_a + iz * sin_a * sin_a - ixz * sin_2a,
        iz: ix * sin_a * sin_a + iz * cos_a * cos_a + ixz * sin_2a,
        ixz: ixz * cos_2a + 0.5 * (ix - iz) * sin_2a,
    }
}

/// Rotation matrix from earth to frame components for 3-2-1 Euler angles
/// (conventions.md, L_BE).
fn earth_to_frame(phi: f64, theta: f64, psi: f64) -> [[f64; 3]; 3] {
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    [
        [ct * cp, ct * sp, -st],
        [sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct],
        [cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct],
    ]
}

/// The body-axis state of a stability-axis state `x_s` (same layout as the
/// body state: u_s, v, w_s, p_s, q, r_s, φ_s, θ_s, ψ_s, position).
///
/// Velocities and rates rotate by α0. The Euler angles do not simply shift
/// (θ = θ_s + α0 holds only wings level), so they are recovered from
/// L_BE = R_y(α0) L_SE.
pub fn body_state_from_stability(x_s: &[f64; STATE_COUNT], alpha0: f64) -> [f64; STATE_COUNT] {
    let (u, w) = body_from_stability(x_s[0], x_s[2], alpha0);
    let (p, r) = body_from_stability(x_s[3], x_s[5], alpha0);
    let l_se = earth_to_frame(x_s[6], x_s[7], x_s[8]);
    // Body components from stability components: rows of the body_from_stability rotation.
    let (sin_a, cos_a) = alpha0.sin_cos();
    let l_bs = [[cos_a, 0.0, -sin_a], [0.0, 1.0, 0.0], [sin_a, 0.0, cos_a]];
    let l_be = |row: usize, col: usize| (0..3).map(|k| l_bs[row][k] * l_se[k][col]).sum::<f64>();
    let theta = (-l_be(0, 2)).asin();
    let phi = l_be(1, 2).atan2(l_be(2, 2));
    let psi = l_be(0, 1).atan2(l_be(0, 0));
    [
        u, x_s[1], w, p, x_s[4], r, phi, theta, psi, x_s[9], x_s[10], x_s[11],
    ]
}

/// The hand-written nonlinear model written in stability axes at α0: the time
/// derivative of a stability-axis state (see [`body_state_from_stability`]).
///
/// Velocity and rate derivatives rotate back by α0 (the stability frame is
/// fixed to the body); the stability-axis Euler angles obey the same 3-2-1
/// kinematics with the stability-axis rates (p_s, q, r_s). Its Jacobian at an
/// equilibrium is what stability-axis derivative tables describe.
pub fn stability_axis_state_derivative(
    x_s: &[f64; STATE_COUNT],
    controls: &[f64; CONTROL_COUNT],
    params: &[f64; PARAM_COUNT],
    alpha0: f64,
) -> [f64; STATE_COUNT] {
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
