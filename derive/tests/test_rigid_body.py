"""Section 4.1: the vector-form derivation against the source text's scalar equations."""

from __future__ import annotations

import math
import random
import unittest

import casadi as ca

from flightgen_derive import frames, rigid_body
from flightgen_derive.kernels import KERNELS_BY_NAME

from .support import (
    evaluate, full_tensor_parameters, rigid_body_input,
    rigid_body_state, symmetric_parameters,
)

POINTS = 200


def scalar_state_derivative(x: list[float], f: list[float], prm: list[float]) -> list[float]:
    """The source text's scalar equations (docs/conventions.md), typed by hand.

    Force equations:
        X − m g sinθ      = m (u̇ + q w − r v)
        Y + m g cosθ sinφ = m (v̇ + r u − p w)
        Z + m g cosθ cosφ = m (ẇ + p v − q u)
    Moment equations (Ixy = Iyz = 0):
        L = Ix ṗ + (Iz − Iy) q r − Ixz (ṙ + p q)
        M = Iy q̇ + (Ix − Iz) r p + Ixz (p² − r²)
        N = Iz ṙ + (Iy − Ix) p q − Ixz (ṗ − q r)
    """
    u, v, w, p, q, r, phi, theta, psi = x[:9]
    X, Y, Z, L, M, N = f
    m, g, ix, iy, iz, ixz = prm
    u_dot = X / m - g * math.sin(theta) - (q * w - r * v)
    v_dot = Y / m + g * math.cos(theta) * math.sin(phi) - (r * u - p * w)
    w_dot = Z / m + g * math.cos(theta) * math.cos(phi) - (p * v - q * u)
    # L and N rearranged as  Ix ṗ − Ixz ṙ = l,  −Ixz ṗ + Iz ṙ = n.
    l = L - (iz - iy) * q * r + ixz * p * q
    n = N - (iy - ix) * p * q - ixz * q * r
    gamma = ix * iz - ixz ** 2
    p_dot = (iz * l + ixz * n) / gamma
    r_dot = (ixz * l + ix * n) / gamma
    q_dot = (M - (ix - iz) * r * p - ixz * (p ** 2 - r ** 2)) / iy
    sphi, cphi, cth = math.sin(phi), math.cos(phi), math.cos(theta)
    phi_dot = p + (q * sphi + r * cphi) * math.tan(theta)
    theta_dot = q * cphi - r * sphi
    psi_dot = (q * sphi + r * cphi) / cth
    l_be = conventions_earth_to_body(phi, theta, psi)
    position_dot = [sum(l_be[j][i] * (u, v, w)[j] for j in range(3)) for i in range(3)]
    return [u_dot, v_dot, w_dot, p_dot, q_dot, r_dot, phi_dot, theta_dot, psi_dot, *position_dot]


def conventions_earth_to_body(phi: float, theta: float, psi: float) -> list[list[float]]:
    """L_BE exactly as printed in docs/conventions.md."""
    sphi, cphi, sth, cth, spsi, cpsi = (math.sin(phi), math.cos(phi), math.sin(theta),
                                        math.cos(theta), math.sin(psi), math.cos(psi))
    return [
        [cth * cpsi, cth * spsi, -sth],
        [sphi * sth * cpsi - cphi * spsi, sphi * sth * spsi + cphi * cpsi, sphi * cth],
        [cphi * sth * cpsi + sphi * spsi, cphi * sth * spsi - sphi * cpsi, cphi * cth],
    ]


class FramesTest(unittest.TestCase):
    def test_product_of_rotations_is_the_conventions_matrix(self) -> None:
        angles = ca.SX.sym("angles", 3)
        function = ca.Function("l_be", [angles], [frames.earth_to_body(angles[0], angles[1], angles[2])])
        rng = random.Random(1)
        for _ in range(POINTS):
            phi, theta, psi = rng.uniform(-3, 3), rng.uniform(-1.5, 1.5), rng.uniform(-3, 3)
            matrix = function(ca.DM([phi, theta, psi]))
            expected = conventions_earth_to_body(phi, theta, psi)
            for i in range(3):
                for j in range(3):
                    self.assertAlmostEqual(float(matrix[i, j]), expected[i][j], delta=1e-15)

    def test_body_to_earth_is_the_transpose(self) -> None:
        angles = ca.SX.sym("angles", 3)
        product = ca.mtimes(frames.body_to_earth(*ca.vertsplit(angles)), frames.earth_to_body(*ca.vertsplit(angles)))
        identity = ca.Function("identity", [angles], [product])(ca.DM([0.3, -0.7, 2.1]))
        for i in range(3):
            for j in range(3):
                self.assertAlmostEqual(float(identity[i, j]), 1.0 if i == j else 0.0, delta=1e-15)


class VectorFormTest(unittest.TestCase):
    def test_vector_form_equals_source_scalar_equations(self) -> None:
        function = KERNELS_BY_NAME["rigid_body_xdot"].build()
        rng = random.Random(2)
        for _ in range(POINTS):
            x, f, prm = rigid_body_state(rng), rigid_body_input(rng), symmetric_parameters(rng)
            (xdot,) = evaluate(function, x, f, prm)
            expected = scalar_state_derivative(x, f, prm)
            # Norm-wise relative error per group of equations: a single
            # component can be a near-cancelling sum (q̇ = (M − …)/Iy), where
            # two correct evaluation orders differ by more than 1e-14 of it.
            for group in (slice(0, 3), slice(3, 6), slice(6, 9), slice(9, 12)):
                actual_group, expected_group = xdot[group], expected[group]
                norm = max(max(map(abs, expected_group)), 1e-300)
                error = max(abs(a - e) for a, e in zip(actual_group, expected_group)) / norm
                self.assertLessEqual(error, 1e-14, f"{rigid_body.STATE_NAMES[group]}: {actual_group} vs {expected_group}")

    def test_symmetric_case_is_the_gamma_solution(self) -> None:
        """ṗ and ṙ have the single denominator Γ = Ix Iz − Ixz², and q̇ the
        single denominator Iy: no factor of Ixy, Iyz (or Iy/Iy) survives."""
        x, u, p = ca.SX.sym("x", 12), ca.SX.sym("u", 6), ca.SX.sym("p", 6)
        mass, g, inertia = rigid_body.symmetric_parameters(p)
        omega_dot = rigid_body.moment_equations(u[3:6], inertia, x[3:6])
        ix, iy, iz, ixz = p[2], p[3], p[4], p[5]
        omega = x[3:6]
        l = u[3] - (iz - iy) * omega[1] * omega[2] + ixz * omega[0] * omega[1]
        n = u[5] - (iy - ix) * omega[0] * omega[1] - ixz * omega[1] * omega[2]
        gamma = ix * iz - ixz ** 2
        # ṗ Γ, ṙ Γ and q̇ Iy against the hand-solved numerators.
        solved = ca.vertcat(omega_dot[0] * gamma, omega_dot[2] * gamma, omega_dot[1] * iy)
        by_hand = ca.vertcat(
            iz * l + ixz * n,
            ixz * l + ix * n,
            u[4] - (ix - iz) * omega[2] * omega[0] - ixz * (omega[0] ** 2 - omega[2] ** 2),
        )
        f = ca.Function("numerators", [x, u, p], [solved, by_hand])
        rng = random.Random(3)
        for _ in range(POINTS):
            x0, u0, p0 = rigid_body_state(rng), rigid_body_input(rng), symmetric_parameters(rng)
            actual, expected = evaluate(f, x0, u0, p0)
            norm = max(map(abs, expected))
            self.assertLessEqual(max(abs(a - e) for a, e in zip(actual, expected)) / norm, 1e-14)
        # Structurally, the pitch equation does not involve Ix Iz − Ixz².
        self.assertFalse(ca.depends_on(omega_dot[1], u[3]))
        self.assertFalse(ca.depends_on(omega_dot[1], u[5]))

    def test_gravity_does_not_depend_on_heading(self) -> None:
        jacobian = KERNELS_BY_NAME["rigid_body_dxdot_dx"].build().sparsity_out(0)
        psi = rigid_body.STATE_NAMES.index("psi")
        for row in range(6):
            self.assertFalse(jacobian.has_nz(row, psi), rigid_body.STATE_NAMES[row])


class FullTensorTest(unittest.TestCase):
    def test_full_tensor_with_zero_products_equals_symmetric(self) -> None:
        symmetric = KERNELS_BY_NAME["rigid_body_fused"].build()
        full = KERNELS_BY_NAME["rigid_body_full_tensor_fused"].build()
        rng = random.Random(4)
        for _ in range(POINTS):
            x, f, (m, g, ix, iy, iz, ixz) = rigid_body_state(rng), rigid_body_input(rng), symmetric_parameters(rng)
            expected = evaluate(symmetric, x, f, [m, g, ix, iy, iz, ixz])
            actual = evaluate(full, x, f, [m, g, ix, iy, iz, 0.0, 0.0, ixz])
            self.assertEqual(actual[0], expected[0])
            for output in (1, 2):
                # The full-tensor Jacobians have a larger pattern: compare dense.
                a = ca.DM(full.sparsity_out(output), actual[output])
                e = ca.DM(symmetric.sparsity_out(output), expected[output])
                self.assertLessEqual(float(ca.mmax(ca.fabs(a - e))), 0.0)

    def test_full_tensor_satisfies_vector_moment_equation(self) -> None:
        """I ω̇ + ω × (I ω) = G for a tensor with all products nonzero."""
        function = KERNELS_BY_NAME["rigid_body_full_tensor_xdot"].build()
        rng = random.Random(5)
        for _ in range(POINTS):
            x, f, prm = rigid_body_state(rng), rigid_body_input(rng), full_tensor_parameters(rng)
            (xdot,) = evaluate(function, x, f, prm)
            _, _, ix, iy, iz, ixy, iyz, ixz = prm
            tensor = [[ix, -ixy, -ixz], [-ixy, iy, -iyz], [-ixz, -iyz, iz]]
            omega, omega_dot = x[3:6], xdot[3:6]
            h = [sum(tensor[i][j] * omega[j] for j in range(3)) for i in range(3)]
            cross = [omega[1] * h[2] - omega[2] * h[1], omega[2] * h[0] - omega[0] * h[2], omega[0] * h[1] - omega[1] * h[0]]
            for i in range(3):
                moment = sum(tensor[i][j] * omega_dot[j] for j in range(3)) + cross[i]
                self.assertAlmostEqual(moment, f[3 + i], delta=1e-9 * max(1.0, max(map(abs, f[3:6]))))


if __name__ == "__main__":
    unittest.main()
