"""Steady, wings-level flight (docs/conventions.md; core/src/trim.rs).

The trim unknowns z = (α, δe, δT) and the requested condition
c = (V, h, γ) fix the whole state: u = V cos α, w = V sin α, θ = α + γ,
z_d = −h, everything else zero. The residual is r = (u̇, ẇ, q̇) of the
aircraft, and its exact Jacobian ∂r/∂z comes from automatic differentiation
through that construction, so trim needs neither the 12×12 nor the 12×4
Jacobian: a Newton step costs one small kernel call.
"""

from __future__ import annotations

import casadi as ca

from .aircraft import aircraft_model

UNKNOWN_NAMES: tuple[str, ...] = ("alpha", "de", "dt")
UNKNOWN_UNITS: tuple[str, ...] = ("rad", "rad", "0…1")
CONDITION_NAMES: tuple[str, ...] = ("V", "h", "gamma")
CONDITION_UNITS: tuple[str, ...] = ("m/s", "m", "rad")
RESIDUAL_NAMES: tuple[str, ...] = ("u_dot", "w_dot", "q_dot")
RESIDUAL_UNITS: tuple[str, ...] = ("m/s²", "m/s²", "rad/s²")
RESIDUAL_STATES: tuple[int, ...] = (0, 2, 4)


def trim_state(z: ca.SX, c: ca.SX) -> tuple[ca.SX, ca.SX]:
    """The state (12) and controls (4) that z and c stand for."""
    alpha, elevator, throttle = z[0], z[1], z[2]
    speed, altitude, gamma = c[0], c[1], c[2]
    zero = ca.SX(0)
    x = ca.vertcat(
        speed * ca.cos(alpha), zero, speed * ca.sin(alpha),
        zero, zero, zero,
        zero, alpha + gamma, zero,
        zero, zero, -altitude,
    )
    u = ca.vertcat(elevator, zero, zero, throttle)
    return x, u


def trim_residual(z: ca.SX, c: ca.SX, p: ca.SX) -> ca.SX:
    """r = (u̇, ẇ, q̇) at the trim state."""
    x, u = trim_state(z, c)
    xdot = aircraft_model(x, u, p).xdot
    return ca.vertcat(*(xdot[i] for i in RESIDUAL_STATES))
