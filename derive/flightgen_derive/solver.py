"""Derivatives for solvers (docs/mpc.md): directional derivatives of a
vehicle's state derivative f(x, u; p) without forming its Jacobian, one
classical Runge–Kutta step of it, and the Hessian of the Lagrangian λᵀf.

Each function here takes SX expressions and returns SX expressions; the
kernels that export them are registered in kernels.py ("kernels for
solvers"). The derivatives are CasADi's AD: `jtimes` in forward mode for
J·d, in reverse mode for Jᵀλ (one sweep, never the matrix), `jacobian` for
the step's Jacobians and `hessian` for ∇²(λᵀf).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import casadi as ca

Dynamics = Callable[[ca.SX, ca.SX], ca.SX]


def jacobian_times(f: ca.SX, x: ca.SX, u: ca.SX, dx: ca.SX, du: ca.SX) -> ca.SX:
    """∂f/∂x·dx + ∂f/∂u·du, by one forward sweep."""
    return ca.jtimes(f, ca.vertcat(x, u), ca.vertcat(dx, du))


@dataclass(frozen=True)
class Adjoint:
    """(∂f/∂x)ᵀλ and (∂f/∂u)ᵀλ: the gradient of λᵀf with respect to x and u."""

    x: ca.SX
    u: ca.SX


def transpose_jacobian_times(f: ca.SX, x: ca.SX, u: ca.SX, lam: ca.SX) -> Adjoint:
    """(∂f/∂(x, u))ᵀλ, by one reverse sweep, split into its x and u parts."""
    both = ca.jtimes(f, ca.vertcat(x, u), lam, True)
    n = x.numel()
    return Adjoint(both[:n], both[n:])


def rk4_step(f: Dynamics, x: ca.SX, u: ca.SX, h: ca.SX) -> ca.SX:
    """One classical Runge–Kutta step of ẋ = f(x, u) over h (s), u held
    constant over the step (zero-order hold), as flightgen's simulator steps."""
    k1 = f(x, u)
    k2 = f(x + h / 2 * k1, u)
    k3 = f(x + h / 2 * k2, u)
    k4 = f(x + h * k3, u)
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def lagrangian_hessian(f: ca.SX, x: ca.SX, u: ca.SX, lam: ca.SX) -> ca.SX:
    """∇²(λᵀf) over z = (x, u): the full symmetric matrix, with CasADi's
    structural sparsity (the entries that are zero for every x, u, p, λ are
    absent)."""
    hessian, _ = ca.hessian(ca.dot(lam, f), ca.vertcat(x, u))
    return hessian
