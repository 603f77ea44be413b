//! Hand-written rigid-body equations of motion (source text, section 4.1) and
//! their small-perturbation form about a longitudinal equilibrium (section 4.2).
//!
//! Everything here is typed in by hand from the scalar equations of
//! `docs/conventions.md`; nothing calls or copies generated code, so that a
//! mistake in the derivation or the code generator shows up as a disagreement.
//! The arrays are in the orders of `docs/conventions.md`:
//! state `(u, v, w, p, q, r, φ, θ, ψ, x_N, y_E, z_D)`, input
//! `(X, Y, Z, L, M, N)`, parameters `(m, g, Ix, Iy, Iz, Ixz)` or, for the full
//! tensor, `(m, g, Ix, Iy, Iz, Ixy, Iyz, Ixz)`.

use nalgebra::{Matrix3, SMatrix, Vector3};

/// State derivative of a vehicle with left/right symmetry (`Ixy = Iyz = 0`),
/// from the scalar force, moment, Euler-kinematics and navigation equations.
pub fn state_derivative(x: &[f64; 12], input: &[f64; 6], params: &[f64; 6]) -> [f64; 12] {
    let [u, v, w, p, q, r, phi, theta, psi, _, _, _] = *x;
    let [x_force, y_force, z_force, roll_moment, pitch_moment, yaw_moment] = *input;
    let [m, g, ix, iy, iz, ixz] = *params;

    let (sin_phi, cos_phi) = phi.sin_cos();
    let (sin_theta, cos_theta) = theta.sin_cos();

    // Force equations: X − m g sinθ = m (u̇ + q w − r v), and so on.
    let u_dot = x_force / m - g * sin_theta - q * w + r * v;
    let v_dot = y_force / m + g * cos_theta * sin_phi - r * u + p * w;
    let w_dot = z_force / m + g * cos_theta * cos_phi - p * v + q * u;

    // Moment equations. L and N are coupled through Ixz:
    //   Ix ṗ − Ixz ṙ = L − (Iz − Iy) q r + Ixz p q
    //  −Ixz ṗ + Iz ṙ = N − (Iy − Ix) p q − Ixz q r
    // solved by Cramer's rule with Γ = Ix Iz − Ixz².
    let roll_rhs = roll_moment - (iz - iy) * q * r + ixz * p * q;
    let yaw_rhs = yaw_moment - (iy - ix) * p * q - ixz * q * r;
    let gamma = ix * iz - ixz * ixz;
    let p_dot = (iz * roll_rhs + ixz * yaw_rhs) / gamma;
    let r_dot = (ixz * roll_rhs + ix * yaw_rhs) / gamma;
    // M = Iy q̇ + (Ix − Iz) r p + Ixz (p² − r²)
    let q_dot = (pitch_moment - (ix - iz) * r * p - ixz * (p * p - r * r)) / iy;

    let mut xdot = [0.0; 12];
    xdot[..6].copy_from_slice(&[u_dot, v_dot, w_dot, p_dot, q_dot, r_dot]);
    xdot[6..9].copy_from_slice(&euler_rates(p, q, r, phi, theta));
    xdot[9..].copy_from_slice(&navigation(u, v, w, phi, theta, psi));
    xdot
}

/// State derivative of a vehicle without left/right symmetry, from the vector
/// moment equation `G = I ω̇ + ω × (I ω)` with the full inertia tensor
/// `[[Ix, −Ixy, −Ixz], [−Ixy, Iy, −Iyz], [−Ixz, −Iyz, Iz]]`, solved for ω̇
/// with a numerical 3×3 inverse. A singular tensor gives NaN rates.
pub fn state_derivative_full_tensor(
    x: &[f64; 12],
    input: &[f64; 6],
    params: &[f64; 8],
) -> [f64; 12] {
    let [u, v, w, p, q, r, phi, theta, psi, _, _, _] = *x;
    let [x_force, y_force, z_force, roll_moment, pitch_moment, yaw_moment] = *input;
    let [m, g, ix, iy, iz, ixy, iyz, ixz] = *params;

    let velocity = Vector3::new(u, v, w);
    let omega = Vector3::new(p, q, r);
    let force = Vector3::new(x_force, y_force, z_force);
    let moment = Vector3::new(roll_moment, pitch_moment, yaw_moment);
    let inertia = Matrix3::new(ix, -ixy, -ixz, -ixy, iy, -iyz, -ixz, -iyz, iz);

    // F/m + g_body = V̇ + ω × V, gravity in body axes from the second column of
    // the 3-2-1 rotation applied to (0, 0, g).
    let (sin_phi, cos_phi) = phi.sin_cos();
    let (sin_theta, cos_theta) = theta.sin_cos();
    let gravity = g * Vector3::new(-sin_theta, cos_theta * sin_phi, cos_theta * cos_phi);
    let velocity_dot = force / m + gravity - omega.cross(&velocity);

    let inertia_inverse = inertia
        .try_inverse()
        .unwrap_or_else(|| Matrix3::repeat(f64::NAN));
    let omega_dot = inertia_inverse * (moment - omega.cross(&(inertia * omega)));

    let mut xdot = [0.0; 12];
    xdot[..3].copy_from_slice(velocity_dot.as_slice());
    xdot[3..6].copy_from_slice(omega_dot.as_slice());
    xdot[6..9].copy_from_slice(&euler_rates(p, q, r, phi, theta));
    xdot[9..].copy_from_slice(&navigation(u, v, w, phi, theta, psi));
    xdot
}

/// (φ̇, θ̇, ψ̇) for the 3-2-1 sequence; singular at θ = ±90°.
fn euler_rates(p: f64, q: f64, r: f64, phi: f64, theta: f64) -> [f64; 3] {
    let (sin_phi, cos_phi) = phi.sin_cos();
    let q_sin_r_cos = q * sin_phi + r * cos_phi;
    [
        p + q_sin_r_cos * theta.tan(),
        q * cos_phi - r * sin_phi,
        q_sin_r_cos / theta.cos(),
    ]
}

/// (ẋ_N, ẏ_E, ż_D) = L_BEᵀ (u, v, w), each entry of L_BE written out.
fn navigation(u: f64, v: f64, w: f64, phi: f64, theta: f64, psi: f64) -> [f64; 3] {
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (ss, cs) = psi.sin_cos();
    [
        ct * cs * u + (sf * st * cs - cf * ss) * v + (cf * st * cs + sf * ss) * w,
        ct * ss * u + (sf * st * ss + cf * cs) * v + (cf * st * ss - sf * cs) * w,
        -st * u + sf * ct * v + cf * ct * w,
    ]
}

/// A steady longitudinal equilibrium (source text, 4.2): the velocity and
/// gravity lie in the plane of symmetry, wings level, no rotation
/// (`v = p = q = r = φ = 0`). Level flight has `θ0 = atan2(w0, u0)`; a climb has
/// a larger θ0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LongitudinalEquilibrium {
    /// Body-axis forward velocity u0, m/s.
    pub u0: f64,
    /// Body-axis downward velocity w0, m/s.
    pub w0: f64,
    /// Pitch angle θ0, rad.
    pub theta0: f64,
    /// Heading ψ0, rad: enters only the navigation rows.
    pub psi0: f64,
}

impl LongitudinalEquilibrium {
    /// The equilibrium as a state array, at the origin of the earth axes.
    pub fn state(&self) -> [f64; 12] {
        let (u0, w0, theta0, psi0) = (self.u0, self.w0, self.theta0, self.psi0);
        [u0, 0.0, w0, 0.0, 0.0, 0.0, 0.0, theta0, psi0, 0.0, 0.0, 0.0]
    }

    /// The force and moment that hold the equilibrium: they cancel gravity,
    /// `X0 = m g sinθ0`, `Z0 = −m g cosθ0`, and nothing else.
    pub fn input(&self, params: &[f64; 6]) -> [f64; 6] {
        let [m, g, ..] = *params;
        let (sin_theta, cos_theta) = self.theta0.sin_cos();
        [m * g * sin_theta, 0.0, -m * g * cos_theta, 0.0, 0.0, 0.0]
    }
}

/// The small-perturbation equations `Δẋ = A Δx + B Δu` of the rigid body about
/// a longitudinal equilibrium, for a vehicle with left/right symmetry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SmallPerturbation {
    /// ∂ẋ/∂x, 12×12, state order of `docs/conventions.md`.
    pub a: SMatrix<f64, 12, 12>,
    /// ∂ẋ/∂u, 12×6, input order `(X, Y, Z, L, M, N)`.
    pub b: SMatrix<f64, 12, 6>,
}

/// The small-perturbation matrices about `equilibrium`, written term by term
/// from the equations: every product of two perturbations is dropped, and the
/// equilibrium values `v0 = p0 = q0 = r0 = φ0 = 0` are put in.
pub fn small_perturbation(
    equilibrium: &LongitudinalEquilibrium,
    params: &[f64; 6],
) -> SmallPerturbation {
    const U: usize = 0;
    const V: usize = 1;
    const W: usize = 2;
    const P: usize = 3;
    const Q: usize = 4;
    const R: usize = 5;
    const PHI: usize = 6;
    const THETA: usize = 7;
    const PSI: usize = 8;
    const X_N: usize = 9;
    const Y_E: usize = 10;
    const Z_D: usize = 11;
    const X: usize = 0;
    const Y: usize = 1;
    const Z: usize = 2;
    const L: usize = 3;
    const M: usize = 4;
    const N: usize = 5;

    let LongitudinalEquilibrium {
        u0,
        w0,
        theta0,
        psi0,
    } = *equilibrium;
    let [m, g, ix, iy, iz, ixz] = *params;
    let (st, ct) = theta0.sin_cos();
    let (ss, cs) = psi0.sin_cos();
    let gamma = ix * iz - ixz * ixz;

    let mut a = SMatrix::<f64, 12, 12>::zeros();
    let mut b = SMatrix::<f64, 12, 6>::zeros();

    // Δu̇ = ΔX/m − g cosθ0 Δθ − w0 Δq
    a[(U, Q)] = -w0;
    a[(U, THETA)] = -g * ct;
    b[(U, X)] = 1.0 / m;
    // Δv̇ = ΔY/m + g cosθ0 Δφ + w0 Δp − u0 Δr
    a[(V, P)] = w0;
    a[(V, R)] = -u0;
    a[(V, PHI)] = g * ct;
    b[(V, Y)] = 1.0 / m;
    // Δẇ = ΔZ/m − g sinθ0 Δθ + u0 Δq
    a[(W, Q)] = u0;
    a[(W, THETA)] = -g * st;
    b[(W, Z)] = 1.0 / m;

    // The gyroscopic terms are products of rates, so they drop out:
    // Ix Δṗ − Ixz Δṙ = ΔL, Iy Δq̇ = ΔM, −Ixz Δṗ + Iz Δṙ = ΔN.
    b[(P, L)] = iz / gamma;
    b[(P, N)] = ixz / gamma;
    b[(Q, M)] = 1.0 / iy;
    b[(R, L)] = ixz / gamma;
    b[(R, N)] = ix / gamma;

    // Δφ̇ = Δp + tanθ0 Δr, Δθ̇ = Δq, Δψ̇ = Δr / cosθ0
    a[(PHI, P)] = 1.0;
    a[(PHI, R)] = st / ct;
    a[(THETA, Q)] = 1.0;
    a[(PSI, R)] = 1.0 / ct;

    // Navigation, L_BEᵀ (u, v, w) at φ0 = 0, v0 = 0:
    // ẋ_N = cθ cψ u + (sφ sθ cψ − cφ sψ) v + (cφ sθ cψ + sφ sψ) w
    a[(X_N, U)] = ct * cs;
    a[(X_N, V)] = -ss;
    a[(X_N, W)] = st * cs;
    a[(X_N, PHI)] = ss * w0;
    a[(X_N, THETA)] = -st * cs * u0 + ct * cs * w0;
    a[(X_N, PSI)] = -ct * ss * u0 - st * ss * w0;
    // ẏ_E = cθ sψ u + (sφ sθ sψ + cφ cψ) v + (cφ sθ sψ − sφ cψ) w
    a[(Y_E, U)] = ct * ss;
    a[(Y_E, V)] = cs;
    a[(Y_E, W)] = st * ss;
    a[(Y_E, PHI)] = -cs * w0;
    a[(Y_E, THETA)] = -st * ss * u0 + ct * ss * w0;
    a[(Y_E, PSI)] = ct * cs * u0 + st * cs * w0;
    // ż_D = −sθ u + sφ cθ v + cφ cθ w
    a[(Z_D, U)] = -st;
    a[(Z_D, W)] = ct;
    a[(Z_D, THETA)] = -ct * u0 - st * w0;

    SmallPerturbation { a, b }
}

#[cfg(test)]
mod tests {
    use super::*;

    const PARAMS: [f64; 6] = [1200.0, 9.81, 1400.0, 2100.0, 3300.0, 120.0];

    #[test]
    fn torque_free_symmetric_top_keeps_its_rates_on_the_principal_axes() {
        // Ixz = 0, rotation about x only: no gyroscopic coupling, ω̇ = 0.
        let x = [0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let params = [1.0, 0.0, 2.0, 3.0, 4.0, 0.0];
        let xdot = state_derivative(&x, &[0.0; 6], &params);
        assert_eq!(&xdot[3..6], &[0.0, 0.0, 0.0]);
        assert_eq!(xdot[6], 3.0);
    }

    #[test]
    fn moment_equations_hold_for_the_solved_rates() {
        // Put ṗ, q̇, ṙ back into the source text's three moment equations.
        let x = [
            80.0, 3.0, -4.0, 1.5, -2.0, 2.5, 0.3, 0.2, 1.0, 0.0, 0.0, 0.0,
        ];
        let input = [100.0, -50.0, 30.0, 4000.0, -2500.0, 1800.0];
        let [_, _, ix, iy, iz, ixz] = PARAMS;
        let (p, q, r) = (x[3], x[4], x[5]);
        let xdot = state_derivative(&x, &input, &PARAMS);
        let (p_dot, q_dot, r_dot) = (xdot[3], xdot[4], xdot[5]);
        let l = ix * p_dot + (iz - iy) * q * r - ixz * (r_dot + p * q);
        let m = iy * q_dot + (ix - iz) * r * p + ixz * (p * p - r * r);
        let n = iz * r_dot + (iy - ix) * p * q - ixz * (p_dot - q * r);
        for (got, want) in [l, m, n].into_iter().zip(&input[3..]) {
            assert!((got - want).abs() <= 1e-12 * want.abs(), "{got} vs {want}");
        }
    }

    #[test]
    fn full_tensor_without_products_xy_yz_matches_the_scalar_equations() {
        let x = [
            80.0, 3.0, -4.0, 1.5, -2.0, 2.5, 0.3, 1.2, 1.0, 5.0, 6.0, -7.0,
        ];
        let input = [100.0, -50.0, 30.0, 4000.0, -2500.0, 1800.0];
        let [m, g, ix, iy, iz, ixz] = PARAMS;
        let scalar = state_derivative(&x, &input, &PARAMS);
        let tensor = state_derivative_full_tensor(&x, &input, &[m, g, ix, iy, iz, 0.0, 0.0, ixz]);
        for (a, b) in tensor.iter().zip(&scalar) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
        }
    }

    #[test]
    fn equilibrium_input_holds_the_equilibrium() {
        let equilibrium = LongitudinalEquilibrium {
            u0: 60.0,
            w0: 4.0,
            theta0: 0.2,
            psi0: 0.5,
        };
        let xdot = state_derivative(&equilibrium.state(), &equilibrium.input(&PARAMS), &PARAMS);
        for rate in &xdot[..9] {
            assert!(rate.abs() <= 1e-13, "{xdot:?}");
        }
    }
}
