//! Frames: stability axes, the body axes rotated about y by the equilibrium
//! angle of attack α0 (`docs/conventions.md`, "Frames"), and the 3-2-1 Euler
//! rotation from earth axes. The inertia is re-evaluated for each α0, and a
//! state can be carried between the two sets of axes.

use crate::derivatives::LateralInertia;
use crate::layout::{state_index as s, STATE_LEN};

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
/// (`docs/conventions.md`, L_BE).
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
pub fn body_state_from_stability(x_s: &[f64; STATE_LEN], alpha0: f64) -> [f64; STATE_LEN] {
    let (u, w) = body_from_stability(x_s[s::U], x_s[s::W], alpha0);
    let (p, r) = body_from_stability(x_s[s::P], x_s[s::R], alpha0);
    let l_se = earth_to_frame(x_s[s::PHI], x_s[s::THETA], x_s[s::PSI]);
    // Body components from stability components: rows of the body_from_stability rotation.
    let (sin_a, cos_a) = alpha0.sin_cos();
    let l_bs = [[cos_a, 0.0, -sin_a], [0.0, 1.0, 0.0], [sin_a, 0.0, cos_a]];
    let l_be = |row: usize, col: usize| (0..3).map(|k| l_bs[row][k] * l_se[k][col]).sum::<f64>();
    let theta = (-l_be(0, 2)).asin();
    let phi = l_be(1, 2).atan2(l_be(2, 2));
    let psi = l_be(0, 1).atan2(l_be(0, 0));
    let mut x = *x_s;
    (x[s::U], x[s::W], x[s::P], x[s::R]) = (u, w, p, r);
    (x[s::PHI], x[s::THETA], x[s::PSI]) = (phi, theta, psi);
    x
}
