"""Rigid-body equations of motion (source text, section 4.1).

Derived from the vector forms, as the source text does:

- force equations:  F = m (V̇ + ω × V), with gravity L_BE (0, 0, g)ᵀ,
- moment equations: G = I ω̇ + ω × (I ω), with the full inertia tensor,
- Euler kinematics and navigation equations (docs/conventions.md).

Every function takes and returns casadi.SX column vectors, so the same
equations serve the rigid-body kernels and the aircraft model.
"""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

from .frames import body_to_earth, earth_to_body

STATE_NAMES: tuple[str, ...] = (
    "u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "x_n", "y_e", "z_d",
)
STATE_UNITS: tuple[str, ...] = (
    "m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s", "rad", "rad", "rad", "m", "m", "m",
)
STATE_DERIVATIVE_UNITS: tuple[str, ...] = (
    "m/s²", "m/s²", "m/s²", "rad/s²", "rad/s²", "rad/s²",
    "rad/s", "rad/s", "rad/s", "m/s", "m/s", "m/s",
)
FORCE_MOMENT_NAMES: tuple[str, ...] = ("X", "Y", "Z", "L", "M", "N")
FORCE_MOMENT_UNITS: tuple[str, ...] = ("N", "N", "N", "N·m", "N·m", "N·m")

SYMMETRIC_PARAMETER_NAMES: tuple[str, ...] = ("m", "g", "Ix", "Iy", "Iz", "Ixz")
SYMMETRIC_PARAMETER_UNITS: tuple[str, ...] = ("kg", "m/s²", "kg·m²", "kg·m²", "kg·m²", "kg·m²")
FULL_TENSOR_PARAMETER_NAMES: tuple[str, ...] = ("m", "g", "Ix", "Iy", "Iz", "Ixy", "Iyz", "Ixz")
FULL_TENSOR_PARAMETER_UNITS: tuple[str, ...] = (
    "kg", "m/s²", "kg·m²", "kg·m²", "kg·m²", "kg·m²", "kg·m²", "kg·m²",
)


@dataclass(frozen=True)
class InertiaTensor:
    """Moments and (positive-integral) products of inertia about the body axes."""

    ix: ca.SX
    iy: ca.SX
    iz: ca.SX
    ixy: ca.SX
    iyz: ca.SX
    ixz: ca.SX

    @staticmethod
    def symmetric(ix: ca.SX, iy: ca.SX, iz: ca.SX, ixz: ca.SX) -> "InertiaTensor":
        """Left/right symmetry: Ixy = Iyz = 0 as structural zeros, so that
        every term they would contribute vanishes from the expression graph."""
        return InertiaTensor(ix, iy, iz, ca.SX(0), ca.SX(0), ixz)

    def matrix(self) -> ca.SX:
        """I = [[Ix, -Ixy, -Ixz], [-Ixy, Iy, -Iyz], [-Ixz, -Iyz, Iz]]."""
        return ca.vertcat(
            ca.horzcat(self.ix, -self.ixy, -self.ixz),
            ca.horzcat(-self.ixy, self.iy, -self.iyz),
            ca.horzcat(-self.ixz, -self.iyz, self.iz),
        )


def gravity_body(g: ca.SX, phi: ca.SX, theta: ca.SX) -> ca.SX:
    """Gravitational acceleration in body axes: L_BE (0, 0, g)ᵀ.

    Heading does not matter (source text: "we can ignore the first rotation");
    ψ only multiplies the structural zeros of (0, 0, g), so it drops out of the
    graph and the Jacobian keeps no spurious ψ column.
    """
    heading_irrelevant = ca.SX(0)
    return ca.mtimes(earth_to_body(phi, theta, heading_irrelevant), ca.vertcat(0, 0, g))


def force_equations(
    force: ca.SX, mass: ca.SX, g: ca.SX, velocity: ca.SX, angular_rate: ca.SX,
    phi: ca.SX, theta: ca.SX,
) -> ca.SX:
    """V̇ from F + m g_B = m (V̇ + ω × V), with F the aerodynamic plus
    propulsive force (X, Y, Z) in body axes."""
    return force / mass + gravity_body(g, phi, theta) - ca.cross(angular_rate, velocity)


def solve_inertia_system(inertia: InertiaTensor, rhs: ca.SX) -> ca.SX:
    """Exact symbolic solution of I ω̇ = rhs.

    q̇ is eliminated first (Schur complement on the y row). With Ixy = Iyz = 0
    as structural zeros the coupling terms vanish from the graph and what is
    left is exactly the source text's 2×2 solution for ṗ, ṙ with
    Γ = Ix Iz − Ixz², and q̇ = rhs_y / Iy. A general-purpose solve (QR, or the
    3×3 adjugate) would instead leave factors such as Iy/Iy in the graph.
    """
    matrix = inertia.matrix()
    # Coupling of q̇ into the L and N rows (and, by symmetry, of ṗ, ṙ into M).
    coupling_roll, coupling_yaw = matrix[0, 1], matrix[2, 1]
    pitch = matrix[1, 1]
    s00 = matrix[0, 0] - coupling_roll * coupling_roll / pitch
    s01 = matrix[0, 2] - coupling_roll * coupling_yaw / pitch
    s10 = matrix[2, 0] - coupling_yaw * coupling_roll / pitch
    s11 = matrix[2, 2] - coupling_yaw * coupling_yaw / pitch
    r0 = rhs[0] - coupling_roll * rhs[1] / pitch
    r1 = rhs[2] - coupling_yaw * rhs[1] / pitch
    gamma = s00 * s11 - s01 * s10
    p_dot = (s11 * r0 - s01 * r1) / gamma
    r_dot = (s00 * r1 - s10 * r0) / gamma
    q_dot = (rhs[1] - coupling_roll * p_dot - coupling_yaw * r_dot) / pitch
    return ca.vertcat(p_dot, q_dot, r_dot)


def moment_equations(moment: ca.SX, inertia: InertiaTensor, angular_rate: ca.SX) -> ca.SX:
    """ω̇ from G = I ω̇ + ω × (I ω), with G = (L, M, N) in body axes."""
    angular_momentum = ca.mtimes(inertia.matrix(), angular_rate)
    return solve_inertia_system(inertia, moment - ca.cross(angular_rate, angular_momentum))


def euler_kinematics(phi: ca.SX, theta: ca.SX, angular_rate: ca.SX) -> ca.SX:
    """(φ̇, θ̇, ψ̇) from (p, q, r); singular at θ = ±90°."""
    p, q, r = angular_rate[0], angular_rate[1], angular_rate[2]
    sin_phi, cos_phi = ca.sin(phi), ca.cos(phi)
    pitch_yaw_in_vertical_plane = q * sin_phi + r * cos_phi
    return ca.vertcat(
        p + pitch_yaw_in_vertical_plane * ca.tan(theta),
        q * cos_phi - r * sin_phi,
        pitch_yaw_in_vertical_plane / ca.cos(theta),
    )


def navigation_equations(phi: ca.SX, theta: ca.SX, psi: ca.SX, velocity: ca.SX) -> ca.SX:
    """(ẋ_N, ẏ_E, ż_D) = L_BEᵀ (u, v, w)."""
    return ca.mtimes(body_to_earth(phi, theta, psi), velocity)


@dataclass(frozen=True)
class RigidBodyState:
    """Named views of the 12-state vector (docs/conventions.md order)."""

    velocity: ca.SX
    angular_rate: ca.SX
    phi: ca.SX
    theta: ca.SX
    psi: ca.SX
    position: ca.SX

    @staticmethod
    def from_vector(x: ca.SX) -> "RigidBodyState":
        return RigidBodyState(x[0:3], x[3:6], x[6], x[7], x[8], x[9:12])


def state_derivative(
    x: ca.SX, force: ca.SX, moment: ca.SX, mass: ca.SX, g: ca.SX, inertia: InertiaTensor,
) -> ca.SX:
    """ẋ (12) of the rigid body under body-axis force (X, Y, Z) and moment (L, M, N)."""
    s = RigidBodyState.from_vector(x)
    return ca.vertcat(
        force_equations(force, mass, g, s.velocity, s.angular_rate, s.phi, s.theta),
        moment_equations(moment, inertia, s.angular_rate),
        euler_kinematics(s.phi, s.theta, s.angular_rate),
        navigation_equations(s.phi, s.theta, s.psi, s.velocity),
    )


def symmetric_parameters(p: ca.SX) -> tuple[ca.SX, ca.SX, InertiaTensor]:
    """(m, g, inertia) from p = (m, g, Ix, Iy, Iz, Ixz)."""
    return p[0], p[1], InertiaTensor.symmetric(p[2], p[3], p[4], p[5])


def full_tensor_parameters(p: ca.SX) -> tuple[ca.SX, ca.SX, InertiaTensor]:
    """(m, g, inertia) from p = (m, g, Ix, Iy, Iz, Ixy, Iyz, Ixz)."""
    return p[0], p[1], InertiaTensor(p[2], p[3], p[4], p[5], p[6], p[7])
