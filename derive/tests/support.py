"""Shared helpers for the derive tests: random points, evaluation, comparison."""

from __future__ import annotations

import math
import random
from typing import Sequence

import casadi as ca


def evaluate(function: ca.Function, *arguments: Sequence[float]) -> list[list[float]]:
    """Nonzeros (CCS order) of every output of a casadi.Function."""
    results = function(*[ca.DM(list(argument)) for argument in arguments])
    if function.n_out() == 1:
        results = [results]
    return [[float(value) for value in ca.DM(result).nonzeros()] for result in results]


def dense_column_major(function: ca.Function, output: int, nonzeros: Sequence[float]) -> list[list[float]]:
    """Rows × columns matrix of one output, from its CCS nonzeros."""
    sparsity = function.sparsity_out(output)
    matrix = [[0.0] * sparsity.size2() for _ in range(sparsity.size1())]
    colind, row = sparsity.colind(), sparsity.row()
    for column in range(sparsity.size2()):
        for k in range(colind[column], colind[column + 1]):
            matrix[row[k]][column] = nonzeros[k]
    return matrix


def uniform(rng: random.Random, ranges: Sequence[tuple[float, float]]) -> list[float]:
    return [rng.uniform(low, high) for low, high in ranges]


def rigid_body_state(rng: random.Random) -> list[float]:
    return uniform(rng, [(-100, 250), (-30, 30), (-40, 40), (-2, 2), (-2, 2), (-2, 2),
                         (-3, 3), (-1.3, 1.3), (-3, 3), (-1e4, 1e4), (-1e4, 1e4), (-1e4, 100)])


def geodetic_state(rng: random.Random) -> list[float]:
    """(lat, lon, h, v_NED, Euler angles, inertial body rates): anywhere on
    the globe, from below sea level to low orbit, any attitude."""
    return uniform(rng, [(-1.57, 1.57), (-3.14, 3.14), (-500, 1e6), (-300, 300), (-300, 300), (-300, 300),
                         (-3.1, 3.1), (-1.5, 1.5), (-3.1, 3.1), (-2, 2), (-2, 2), (-2, 2)])


def earth_state(rng: random.Random) -> list[float]:
    """ECEF position and velocity, a quaternion of norm within 1e-3 of 1 (so
    that the norm-keeping term is exercised), body rates. Below 30 km: the
    output kernels evaluate every atmosphere layer (if_else), and the lowest
    layer's power law has a real value only below 44 km, and a sphere's
    altitude differs from WGS-84's by up to 22 km."""
    lat, lon, h = rng.uniform(-1.5, 1.5), rng.uniform(-3.1, 3.1), rng.uniform(-500, 3e4)
    # WGS-84 (a, e²), so that h is the geodetic altitude on every Earth model.
    a, e2 = 6_378_137.0, 6.69437999014e-3
    normal = a / math.sqrt(1 - e2 * math.sin(lat) ** 2)
    position = [(normal + h) * math.cos(lat) * math.cos(lon), (normal + h) * math.cos(lat) * math.sin(lon),
                (normal * (1 - e2) + h) * math.sin(lat)]
    quaternion = [rng.gauss(0, 1) for _ in range(4)]
    scale = rng.uniform(0.999, 1.001) / math.sqrt(sum(c * c for c in quaternion))
    return [*position, *uniform(rng, [(-300, 300)] * 3), *(c * scale for c in quaternion),
            *uniform(rng, [(-2, 2)] * 3)]


def earth_parameters(rng: random.Random) -> list[float]:
    """(m, Ix, Iy, Iz, Ixy, Iyz, Ixz) of a positive definite full tensor."""
    m, _, ix, iy, iz, ixy, iyz, ixz = full_tensor_parameters(rng)
    return [m, ix, iy, iz, ixy, iyz, ixz]


def rigid_body_input(rng: random.Random) -> list[float]:
    return uniform(rng, [(-1e5, 1e5)] * 3 + [(-1e5, 1e5)] * 3)


def symmetric_parameters(rng: random.Random) -> list[float]:
    ix, iz = rng.uniform(1e3, 5e4), rng.uniform(1e3, 5e4)
    # |Ixz| < sqrt(Ix Iz) keeps the tensor positive definite.
    ixz = rng.uniform(-0.5, 0.5) * math.sqrt(ix * iz)
    return [rng.uniform(500, 3e4), rng.uniform(9.7, 9.9), ix, rng.uniform(1e3, 5e4), iz, ixz]


def full_tensor_parameters(rng: random.Random) -> list[float]:
    m, g, ix, iy, iz, ixz = symmetric_parameters(rng)
    ixy = rng.uniform(-0.2, 0.2) * math.sqrt(ix * iy)
    iyz = rng.uniform(-0.2, 0.2) * math.sqrt(iy * iz)
    return [m, g, ix, iy, iz, ixy, iyz, ixz]


# A generic jet transport-like aircraft, in the order of docs/conventions.md;
# tests perturb every value by up to ±30 % so that no coefficient is special.
NOMINAL_AIRCRAFT: tuple[float, ...] = (
    12_000.0, 9.80665, 2.5e4, 1.2e5, 1.4e5, 2.0e3,      # mass, g, ix, iy, iz, ixz
    50.0, 3.0, 18.0,                                     # s_ref, c_bar, b_span
    6.0e4, 0.7, 0.3,                                     # thrust_max, exponent, z offset
    0.5,                                                 # mach_ref
    0.2, 5.0, 0.1, 5.0, 2.0, 0.4,                        # lift
    0.02, 0.05, 0.1, 0.01,                               # drag
    0.02, -0.8, -0.05, -15.0, -5.0, -1.2,                # pitch
    -0.8, 0.05, 0.3, 0.02, 0.2,                          # side force
    -0.1, -0.4, 0.1, 0.15, 0.01,                         # roll
    0.12, -0.03, -0.2, -0.01, -0.08,                     # yaw
)


def aircraft_parameters(rng: random.Random) -> list[float]:
    values = [value * rng.uniform(0.7, 1.3) for value in NOMINAL_AIRCRAFT]
    values[1] = NOMINAL_AIRCRAFT[1]
    return values


def aircraft_state(rng: random.Random) -> list[float]:
    # All three atmosphere layers and both continuations (below 0, above 32 km).
    return uniform(rng, [(60, 250), (-20, 20), (-25, 35), (-1, 1), (-1, 1), (-1, 1),
                         (-1.5, 1.5), (-1.2, 1.2), (-3, 3), (-1e4, 1e4), (-1e4, 1e4), (-36_000, 400)])


def aircraft_controls(rng: random.Random) -> list[float]:
    return uniform(rng, [(-0.3, 0.3), (-0.3, 0.3), (-0.3, 0.3), (0.0, 1.0)])


def f16_point(rng: random.Random) -> list[list[float]]:
    """State, controls and parameters of the F-16 strictly inside table cells
    (a tenth of a cell or more from every breakpoint, and away from the
    engine's and the ADC's thresholds), so that a central difference sees one
    linear piece of every table; the cells run beyond every table's edge."""
    from flightgen_derive import f16

    def inside(spacing: float, first_cell: int, last_cell: int) -> float:
        return spacing * (rng.randint(first_cell, last_cell) + rng.uniform(0.1, 0.9))

    symbol = ca.SX.sym("s")
    gearing = ca.Function("tgear", [symbol], [f16.throttle_gearing(symbol)])
    while True:
        altitude = inside(10_000.0, -1, 5) * f16.BookUnits.METRE_PER_FOOT
        power = rng.choice([rng.uniform(2.0, 48.0), rng.uniform(52.0, 98.0)])
        throttle = rng.choice([rng.uniform(0.0, 0.75), rng.uniform(0.79, 1.0)])
        commanded = float(gearing(throttle))
        target = {(True, False): 60.0, (False, True): 40.0}.get((commanded >= 50.0, power >= 50.0), commanded)
        near_tropopause = abs(altitude - f16.Atmosphere.TROPOPAUSE) < 300.0
        if not near_tropopause and min(abs(target - power - 25.0), abs(target - power - 50.0)) > 1.0:
            break
    a = f16.Atmosphere
    tfac = 1.0 - a.LAPSE * altitude
    temperature = a.T_ABOVE_TROPOPAUSE if altitude >= a.TROPOPAUSE else a.T0 * tfac
    speed = inside(0.2, 0, 6) * math.sqrt(a.GAMMA * a.GAS_CONSTANT * temperature)
    alpha, beta = math.radians(inside(5.0, -3, 10)), math.radians(inside(5.0, -8, 7))
    x = [speed * math.cos(alpha) * math.cos(beta), speed * math.sin(beta), speed * math.sin(alpha) * math.cos(beta),
         *uniform(rng, [(-1, 1)] * 3 + [(-1.5, 1.5), (-1.2, 1.2), (-3, 3), (-1e4, 1e4), (-1e4, 1e4)]),
         -altitude, power]
    u = [throttle, math.radians(inside(12.0, -3, 2)), *(math.radians(d) for d in uniform(rng, [(-25, 25), (-35, 35)]))]
    return [x, u, f16.BOOK.parameters(rng.uniform(0.25, 0.45))]


def steady_trim_point(kernel, rng: random.Random) -> list[list[float]]:
    """(z, c, p) of a steady-flight trim kernel: α, β and the controls of a
    sensible flight (the F-16's engine power, too), a condition that climbs or
    descends and turns or pulls up, and the vehicle's parameters."""
    from flightgen_derive import f16

    f16_kernel = kernel.name.startswith("f16_")
    alpha, beta = rng.uniform(-0.1, 0.5), rng.uniform(-0.1, 0.1)
    if kernel.name.startswith("nesc_f16_"):
        # The NESC F-16 has no engine state; its parameters are (cg % MAC, mass kg, g).
        z = [alpha, beta, rng.uniform(0.0, 1.0), *(rng.uniform(-0.3, 0.3) for _ in range(3))]
        p = [rng.uniform(20.0, 40.0), 637.1595 * 14.593902937206362 * rng.uniform(0.9, 1.1), rng.uniform(9.7, 9.9)]
    elif f16_kernel:
        z = [alpha, beta, rng.uniform(0.0, 1.0), *(rng.uniform(-0.3, 0.3) for _ in range(3)), rng.uniform(0.0, 100.0)]
        p = f16.BOOK.parameters(rng.uniform(0.2, 0.45))
    else:
        z = [alpha, beta, *(rng.uniform(-0.3, 0.3) for _ in range(3)), rng.uniform(0.0, 1.0)]
        p = aircraft_parameters(rng)
    c = [rng.uniform(60.0, 250.0), rng.uniform(0.0, 10_000.0), rng.uniform(-0.2, 0.2),
         rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2)]
    return [z, c, p]


def nesc_f16_point(kernel_name: str, rng: random.Random) -> list[list[float]]:
    """Inputs of the NESC F-16 kernels (nesc_f16.py) strictly inside table
    cells (a tenth of a cell or more from every breakpoint of F16_aero.dml and
    F16_prop.dml), β ≠ 0 (Cl0 and Cn0 are odd in β), Mach below the
    propulsion tables' clamp at 1 and away from the US 1976 tropopause, so a
    central difference sees one smooth piece."""
    from flightgen_derive import atmosphere, nesc_f16

    def inside(spacing: float, first_cell: int, last_cell: int) -> float:
        return spacing * (rng.randint(first_cell, last_cell) + rng.uniform(0.1, 0.9))

    foot = 0.3048
    while True:
        altitude = inside(10_000.0, 0, 4) * foot
        if abs(atmosphere.geopotential_altitude(altitude) - 11_000.0) > 300.0:
            break
    air = atmosphere.standard_atmosphere(altitude)
    speed_of_sound = float(air.speed_of_sound)
    speed = inside(0.2, 0, 4) * speed_of_sound
    alpha, beta = math.radians(inside(5.0, -2, 10)), math.radians(inside(5.0, -6, 5))
    velocity = [speed * math.cos(alpha) * math.cos(beta), speed * math.sin(beta),
                speed * math.sin(alpha) * math.cos(beta)]
    rates = uniform(rng, [(-1, 1)] * 3)
    u = [rng.uniform(0.0, 1.0), math.radians(inside(12.0, -2, 1)),
         *(math.radians(d) for d in uniform(rng, [(-20, 20), (-28, 28)]))]
    cg = rng.uniform(20.0, 40.0)
    if kernel_name.startswith("nesc_f16_force_moment"):
        return [[*velocity, *rates, altitude, float(air.density), speed_of_sound], u, [cg]]
    mass = 637.1595 * 14.593902937206362 * rng.uniform(0.9, 1.1)
    if kernel_name == "nesc_f16_wgs84_trim":
        # Wings level at heading ψ and θ = α + γ, the velocity of the speed
        # above along the course ψ + β (so β ≠ 0), climbing or descending a little.
        psi, gamma = rng.uniform(-3.1, 3.1), rng.uniform(-0.05, 0.05)
        course = psi + beta
        v_ned = [speed * math.cos(gamma) * math.cos(course), speed * math.cos(gamma) * math.sin(course),
                 -speed * math.sin(gamma)]
        c = [rng.uniform(-1.4, 1.4), rng.uniform(-3.1, 3.1), altitude, *v_ned, psi]
        return [[alpha + gamma, u[0], u[1]], c, [cg, mass]]
    x = [*velocity, *rates, *uniform(rng, [(-1.5, 1.5), (-1.2, 1.2), (-3, 3), (-1e4, 1e4), (-1e4, 1e4)]), -altitude]
    assert nesc_f16.PARAMETER_NAMES == ("cg", "mass", "g")
    return [x, u, [cg, mass, rng.uniform(9.7, 9.9)]]


def round_earth_vehicle_point(kernel, rng: random.Random) -> list[list[float]]:
    """Inputs of the coefficient aircraft's and the S&L F-16's round-Earth
    kernels (earth_vehicle.py): air data of a sensible flight, the free air
    acceleration and inertial rates, the own states (the F-16's power); or,
    for a trim, (θ, throttle, elevator, own states), a condition anywhere on
    the globe and the parameters."""
    from flightgen_derive import atmosphere

    f16_kernel = kernel.name.startswith("f16_")
    if f16_kernel:
        x, u, p = f16_point(rng)
        altitude, own = -x[11], [x[12]]
    else:
        x, u, p = aircraft_state(rng), aircraft_controls(rng), aircraft_parameters(rng)
        altitude, own = rng.uniform(0.0, 10_000.0), []
    if kernel.name.endswith("_wgs84_trim"):
        speed = math.sqrt(sum(v * v for v in x[0:3]))
        psi, course = rng.uniform(-3.1, 3.1), rng.uniform(-3.1, 3.1)
        c = [rng.uniform(-1.4, 1.4), rng.uniform(-3.1, 3.1), altitude,
             speed * math.cos(course), speed * math.sin(course), rng.uniform(-5.0, 5.0), psi]
        throttle, elevator = (u[0], u[1]) if f16_kernel else (u[3], u[0])
        return [[rng.uniform(-0.1, 0.3), throttle, elevator, *own], c, p]
    air = atmosphere.standard_atmosphere(altitude)
    data = [*x[0:6], altitude, float(air.density), float(air.speed_of_sound)]
    motion = [*uniform(rng, [(-15, 15)] * 3), *uniform(rng, [(-1, 1)] * 3), *own]
    return [data, motion, u, p]


def earth_parameters_point(kernel, rng: random.Random) -> list[float]:
    """The p of a `<prefix>_earth_parameters` kernel: the kind's parameters."""
    from flightgen_derive import f16
    if kernel.name.startswith("nesc_f16_"):
        return [rng.uniform(20.0, 40.0), 637.1595 * 14.593902937206362 * rng.uniform(0.9, 1.1)]
    if kernel.name.startswith("f16_"):
        return f16.BOOK.parameters(rng.uniform(0.25, 0.45))
    return aircraft_parameters(rng)
