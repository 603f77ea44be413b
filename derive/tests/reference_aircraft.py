"""The aircraft model of docs/conventions.md, typed again in plain Python
floats, independently of the CasADi derivation."""

from __future__ import annotations

import math
from typing import Sequence

from flightgen_derive.aircraft import PARAMETER_NAMES

R0, G0, R, GAMMA, T0, P0 = 6_356_766.0, 9.80665, 287.05287, 1.4, 288.15, 101_325.0
RHO0 = P0 / (R * T0)


def atmosphere(h: float) -> tuple[float, float, float, float]:
    """(T, p, ρ, a) of the U.S. Standard Atmosphere 1976 at geometric altitude h."""
    big_h = R0 * h / (R0 + h)
    t11 = T0 - 0.0065 * 11_000
    p11 = P0 * (t11 / T0) ** (G0 / (R * 0.0065))
    p20 = p11 * math.exp(-G0 * 9_000 / (R * t11))
    if big_h < 11_000:
        t = T0 - 0.0065 * big_h
        p = P0 * (t / T0) ** (G0 / (R * 0.0065))
    elif big_h < 20_000:
        t = t11
        p = p11 * math.exp(-G0 * (big_h - 11_000) / (R * t11))
    else:
        t = t11 + 0.001 * (big_h - 20_000)
        p = p20 * (t / t11) ** (-G0 / (R * 0.001))
    return t, p, p / (R * t), math.sqrt(GAMMA * R * t)


def named(p: Sequence[float]) -> dict[str, float]:
    return dict(zip(PARAMETER_NAMES, p, strict=True))


def forces_and_moments(x: Sequence[float], u: Sequence[float], p: Sequence[float], alpha_dot: float) -> dict[str, float]:
    """Air data, coefficients and the total body-axis force and moment for a given α̇."""
    k = named(p)
    uu, v, w, pr, q, r = x[:6]
    de, da, dr, dt = u
    V = math.sqrt(uu * uu + v * v + w * w)
    alpha, beta, h = math.atan2(w, uu), math.asin(v / V), -x[11]
    _, _, rho, a = atmosphere(h)
    mach, qbar = V / a, 0.5 * rho * V * V
    ca_, sa = math.cos(alpha), math.sin(alpha)
    p_hat = (pr * ca_ + r * sa) * k["b_span"] / (2 * V)
    r_hat = (r * ca_ - pr * sa) * k["b_span"] / (2 * V)
    q_hat = q * k["c_bar"] / (2 * V)
    ad_hat = alpha_dot * k["c_bar"] / (2 * V)
    dm = mach - k["mach_ref"]
    cl_static = k["c_lift_0"] + k["c_lift_alpha"] * alpha + k["c_lift_mach"] * dm
    cl = cl_static + k["c_lift_q"] * q_hat + k["c_lift_alpha_dot"] * ad_hat + k["c_lift_de"] * de
    cd = k["c_drag_0"] + k["c_drag_k"] * (cl_static - k["c_lift_min_drag"]) ** 2 + k["c_drag_mach"] * dm
    cm = (k["c_m_0"] + k["c_m_alpha"] * alpha + k["c_m_mach"] * dm + k["c_m_q"] * q_hat
          + k["c_m_alpha_dot"] * ad_hat + k["c_m_de"] * de)
    cy = k["c_y_beta"] * beta + k["c_y_p"] * p_hat + k["c_y_r"] * r_hat + k["c_y_da"] * da + k["c_y_dr"] * dr
    cl_roll = (k["c_roll_beta"] * beta + k["c_roll_p"] * p_hat + k["c_roll_r"] * r_hat
               + k["c_roll_da"] * da + k["c_roll_dr"] * dr)
    cn = k["c_n_beta"] * beta + k["c_n_p"] * p_hat + k["c_n_r"] * r_hat + k["c_n_da"] * da + k["c_n_dr"] * dr
    thrust = dt * k["thrust_max"] * (rho / RHO0) ** k["thrust_density_exponent"]
    qs = qbar * k["s_ref"]
    return {
        "V": V, "alpha": alpha, "beta": beta, "h": h, "mach": mach, "qbar": qbar, "rho": rho, "a": a,
        "CL": cl, "CD": cd, "Cm": cm, "CY": cy, "Cl": cl_roll, "Cn": cn, "thrust": thrust, "alpha_dot": alpha_dot,
        "X": qs * (cl * sa - cd * ca_) + thrust,
        "Y": qs * cy,
        "Z": -qs * (cl * ca_ + cd * sa),
        "L": qs * k["b_span"] * (cl_roll * ca_ - cn * sa),
        "M": qs * k["c_bar"] * cm + k["thrust_z_offset"] * thrust,
        "N": qs * k["b_span"] * (cl_roll * sa + cn * ca_),
    }
