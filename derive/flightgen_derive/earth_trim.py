"""Steady, wings-level flight over a round, rotating Earth: the start the
NESC check cases 11 and 12 trim (docs/conventions.md, "Round-Earth trim").

The aircraft flies at a given geodetic position and Earth-relative NED
velocity, wings level (φ = 0) at heading ψ and pitch θ, its attitude held
steady relative to the local north-east-down frame. That frame turns, with
respect to inertial space, at the Earth's rate plus the transport rate of
flight over the curved Earth (B. L. Stevens, F. L. Lewis, E. N. Johnson,
*Aircraft Control and Simulation*, 3rd ed., 2016, section 1.8):

    ω_EI^N = ω_E (cos φ, 0, −sin φ),
    ω_NE^N = (v_E / (R_N + h), −v_N / (R_M + h), −v_E tan φ / (R_N + h)),

with the WGS-84 radii of curvature in the prime vertical (the N of NIMA
TR8350.2, 3rd ed., 2000, eq. 4-14) and in the meridian (the standard result
for an ellipsoid of revolution; Stevens, Lewis & Johnson, chapter 1)

    R_N = a / √(1 − e² sin² φ),   R_M = a (1 − e²) / (1 − e² sin² φ)^(3/2).

The inertial body rates are then ω_BI = C_BN (ω_EI^N + ω_NE^N).

The residual a trim drives to zero: the time derivatives of the airspeed
and of the down velocity v_D (each the directional derivative of the output
kernel's value along ẋ, so exact on the ellipsoid, the turning NED frame
included) and the pitch acceleration q̇.
"""

from __future__ import annotations

import casadi as ca

from . import earth

CONDITION_NAMES: tuple[str, ...] = ("lat", "lon", "h", "v_n", "v_e", "v_d", "psi")
CONDITION_UNITS: tuple[str, ...] = ("rad", "rad", "m", "m/s", "m/s", "m/s", "rad")
RESIDUAL_NAMES: tuple[str, ...] = ("airspeed_dot", "v_d_dot", "q_dot")
RESIDUAL_UNITS: tuple[str, ...] = ("m/s²", "m/s²", "rad/s²")

_OUTPUT_NAMES = tuple(name for name, _ in earth.OUTPUTS)
AIRSPEED = _OUTPUT_NAMES.index("airspeed")
V_D = _OUTPUT_NAMES.index("v_d")
PITCH_RATE = earth.STATE_NAMES.index("q")


def radii_of_curvature(planet: earth.Planet, lat: ca.SX) -> tuple[ca.SX, ca.SX]:
    """(R_N, R_M): prime-vertical and meridian radii of curvature, m."""
    e2 = planet.eccentricity_squared
    w2 = 1 - e2 * ca.sin(lat) ** 2
    prime_vertical = planet.equatorial_radius / ca.sqrt(w2)
    return prime_vertical, prime_vertical * (1 - e2) / w2


def local_frame_rate(planet: earth.Planet, lat: ca.SX, h: ca.SX, v_ned: ca.SX) -> ca.SX:
    """ω_NI^N = ω_EI^N + ω_NE^N: the inertial rate of the local NED frame
    carried along at the NED velocity v_ned, NED axes."""
    prime_vertical, meridian = radii_of_curvature(planet, lat)
    v_n, v_e = v_ned[0], v_ned[1]
    omega = planet.rotation_rate
    return ca.vertcat(
        omega * ca.cos(lat) + v_e / (prime_vertical + h),
        -v_n / (meridian + h),
        -omega * ca.sin(lat) - v_e * ca.tan(lat) / (prime_vertical + h),
    )


def body_from_ned(phi: ca.SX, theta: ca.SX, psi: ca.SX) -> ca.SX:
    """C_BN of the 3-2-1 Euler angles, as the quaternion of earth.py has it."""
    return earth.body_from_ecef(earth.quaternion_from_euler(phi, theta, psi))


def level_state(planet: earth.Planet, c: ca.SX, theta: ca.SX) -> ca.SX:
    """The 13-state x at the condition c (CONDITION_NAMES), wings level at
    pitch θ, its attitude steady relative to NED."""
    lat, lon, h, v_ned, psi = c[0], c[1], c[2], c[3:6], c[6]
    rates = ca.mtimes(body_from_ned(0, theta, psi), local_frame_rate(planet, lat, h, v_ned))
    return earth.state_from_geodetic(planet, ca.vertcat(lat, lon, h, v_ned, 0, theta, psi, rates))


def residual(planet: earth.Planet, x: ca.SX, xdot: ca.SX) -> ca.SX:
    """(dV/dt, dv_D/dt, q̇) at x, still air, ẋ given. The directional
    derivative is taken at a symbolic state and then evaluated at x (jtimes
    differentiates with respect to symbols only)."""
    point, direction = ca.SX.sym("x", x.numel()), ca.SX.sym("xdot", x.numel())
    y = earth.outputs(planet, point, ca.SX.zeros(3))
    rates = ca.Function("rates", [point, direction],
                        [ca.jtimes(ca.vertcat(y[AIRSPEED], y[V_D]), point, direction)])
    return ca.vertcat(rates(x, xdot), xdot[PITCH_RATE])
