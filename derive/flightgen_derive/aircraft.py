"""The aircraft: aerodynamics and propulsion driving the rigid body of
section 4.1 (docs/conventions.md "Aircraft").

α̇ is exact, α̇ = (u ẇ − w u̇)/(u² + w²). CL and Cm depend on α̇, so the X and
Z force equations are implicit in u̇ and ẇ. They are linear in (u̇, ẇ):
the 2×2 system is read off by differentiating the residual, and solved
exactly (Cramer's rule); q̇ then uses the solved α̇.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import TypeVar

import casadi as ca

from . import earth_vehicle, rigid_body
from .aerodynamics import (
    AirData, CoefficientDerivatives, Coefficients, Controls, Geometry, Propulsion,
    aerodynamic_force_moment, air_data, air_data_in, coefficients, nondimensional_rates,
    propulsive_force_moment, thrust,
)
from .atmosphere import AtmosphereState

CONTROL_NAMES: tuple[str, ...] = ("de", "da", "dr", "dt")
CONTROL_UNITS: tuple[str, ...] = ("rad", "rad", "rad", "0…1")

PARAMETERS: tuple[tuple[str, str], ...] = (
    ("mass", "kg"), ("g", "m/s²"),
    ("ix", "kg·m²"), ("iy", "kg·m²"), ("iz", "kg·m²"), ("ixz", "kg·m²"),
    ("s_ref", "m²"), ("c_bar", "m"), ("b_span", "m"),
    ("thrust_max", "N"), ("thrust_density_exponent", "–"), ("thrust_z_offset", "m"),
    ("mach_ref", "–"),
    ("c_lift_0", "–"), ("c_lift_alpha", "1/rad"), ("c_lift_mach", "–"), ("c_lift_q", "1/rad"),
    ("c_lift_alpha_dot", "1/rad"), ("c_lift_de", "1/rad"),
    ("c_drag_0", "–"), ("c_drag_k", "–"), ("c_lift_min_drag", "–"), ("c_drag_mach", "–"),
    ("c_m_0", "–"), ("c_m_alpha", "1/rad"), ("c_m_mach", "–"), ("c_m_q", "1/rad"),
    ("c_m_alpha_dot", "1/rad"), ("c_m_de", "1/rad"),
    ("c_y_beta", "1/rad"), ("c_y_p", "1/rad"), ("c_y_r", "1/rad"), ("c_y_da", "1/rad"), ("c_y_dr", "1/rad"),
    ("c_roll_beta", "1/rad"), ("c_roll_p", "1/rad"), ("c_roll_r", "1/rad"), ("c_roll_da", "1/rad"),
    ("c_roll_dr", "1/rad"),
    ("c_n_beta", "1/rad"), ("c_n_p", "1/rad"), ("c_n_r", "1/rad"), ("c_n_da", "1/rad"), ("c_n_dr", "1/rad"),
)
PARAMETER_NAMES: tuple[str, ...] = tuple(name for name, _ in PARAMETERS)
PARAMETER_UNITS: tuple[str, ...] = tuple(unit for _, unit in PARAMETERS)

Group = TypeVar("Group", Geometry, Propulsion, CoefficientDerivatives)

AIR_DATA_OUTPUTS: tuple[tuple[str, str], ...] = (
    ("V", "m/s"), ("alpha", "rad"), ("beta", "rad"), ("h", "m"), ("mach", "–"),
    ("qbar", "Pa"), ("rho", "kg/m³"), ("a", "m/s"),
    ("CL", "–"), ("CD", "–"), ("Cm", "–"), ("CY", "–"), ("Cl", "–"), ("Cn", "–"),
    ("thrust", "N"), ("alpha_dot", "rad/s"),
    ("X", "N"), ("Y", "N"), ("Z", "N"), ("L", "N·m"), ("M", "N·m"), ("N", "N·m"),
)


@dataclass(frozen=True)
class AircraftParameters:
    mass: ca.SX
    g: ca.SX
    inertia: rigid_body.InertiaTensor
    geometry: Geometry
    propulsion: Propulsion
    derivatives: CoefficientDerivatives

    @staticmethod
    def from_vector(p: ca.SX) -> "AircraftParameters":
        if p.numel() != len(PARAMETERS):
            raise ValueError(f"aircraft parameters: {p.numel()} given, {len(PARAMETERS)} expected")
        named = {name: p[index] for index, name in enumerate(PARAMETER_NAMES)}

        def build(group: type[Group]) -> Group:
            # Field names are the parameter names, so the table is the single source of the order.
            return group(**{field.name: named[field.name] for field in fields(group)})

        return AircraftParameters(
            mass=named["mass"],
            g=named["g"],
            inertia=rigid_body.InertiaTensor.symmetric(named["ix"], named["iy"], named["iz"], named["ixz"]),
            geometry=build(Geometry),
            propulsion=build(Propulsion),
            derivatives=build(CoefficientDerivatives),
        )


@dataclass(frozen=True)
class AircraftModel:
    """ẋ and the quantities behind it, all explicit in (x, u, p)."""

    xdot: ca.SX
    air: AirData
    coefficients: Coefficients
    thrust: ca.SX
    alpha_dot: ca.SX
    force: ca.SX    # body-axis aerodynamic + propulsive force (X, Y, Z)
    moment: ca.SX   # body-axis aerodynamic + propulsive moment (L, M, N)

    def air_data_vector(self) -> ca.SX:
        """The aircraft_air_data output, in the order of AIR_DATA_OUTPUTS."""
        air, c = self.air, self.coefficients
        return ca.vertcat(
            air.airspeed, air.alpha, air.beta, air.altitude, air.mach, air.dynamic_pressure,
            air.atmosphere.density, air.atmosphere.speed_of_sound,
            c.lift, c.drag, c.pitch, c.side, c.roll, c.yaw,
            self.thrust, self.alpha_dot, self.force, self.moment,
        )


def alpha_rate(velocity: ca.SX, u_dot: ca.SX, w_dot: ca.SX) -> ca.SX:
    """α̇ = d/dt atan2(w, u) = (u ẇ − w u̇)/(u² + w²)."""
    u, w = velocity[0], velocity[2]
    return (u * w_dot - w * u_dot) / (u ** 2 + w ** 2)


def total_force_moment(
    x: ca.SX, controls: Controls, params: AircraftParameters, alpha_dot: ca.SX,
) -> tuple[ca.SX, ca.SX, AirData, Coefficients, ca.SX]:
    """Aerodynamic plus propulsive force and moment for a given α̇."""
    state = rigid_body.RigidBodyState.from_vector(x)
    air = air_data(state.velocity, state.position[2])
    force, moment, c, thrust_force = force_moment_in(air, state.angular_rate, controls, params, alpha_dot)
    return force, moment, air, c, thrust_force


def force_moment_in(
    air: AirData, angular_rate: ca.SX, controls: Controls, params: AircraftParameters, alpha_dot: ca.SX,
) -> tuple[ca.SX, ca.SX, Coefficients, ca.SX]:
    """Aerodynamic plus propulsive force and moment in the air `air` at the
    body rates relative to it, for a given α̇: the one builder of the flat
    and the round Earth."""
    rates = nondimensional_rates(angular_rate, alpha_dot, air, params.geometry)
    c = coefficients(params.derivatives, air, rates, controls)
    aero_force, aero_moment = aerodynamic_force_moment(c, air, params.geometry)
    thrust_force = thrust(params.propulsion, controls, air)
    thrust_vector, thrust_moment = propulsive_force_moment(thrust_force, params.propulsion)
    return aero_force + thrust_vector, aero_moment + thrust_moment, c, thrust_force


def solve_2x2(matrix: ca.SX, rhs: ca.SX) -> ca.SX:
    """Cramer's rule: exact, and a handful of instructions."""
    determinant = matrix[0, 0] * matrix[1, 1] - matrix[0, 1] * matrix[1, 0]
    return ca.vertcat(
        (matrix[1, 1] * rhs[0] - matrix[0, 1] * rhs[1]) / determinant,
        (matrix[0, 0] * rhs[1] - matrix[1, 0] * rhs[0]) / determinant,
    )


def aircraft_model(x: ca.SX, u: ca.SX, p: ca.SX) -> AircraftModel:
    params = AircraftParameters.from_vector(p)
    controls = Controls.from_vector(u)
    state = rigid_body.RigidBodyState.from_vector(x)

    # (u̇, ẇ) as unknowns: the rigid-body equations written with them are the
    # implicit force equations.
    unknowns = ca.SX.sym("implicit_uw_dot", 2)
    alpha_dot_implicit = alpha_rate(state.velocity, unknowns[0], unknowns[1])
    force, moment, air, c, thrust_force = total_force_moment(x, controls, params, alpha_dot_implicit)
    xdot_implicit = rigid_body.state_derivative(x, force, moment, params.mass, params.g, params.inertia)
    residual = ca.vertcat(unknowns[0] - xdot_implicit[0], unknowns[1] - xdot_implicit[2])

    matrix = ca.jacobian(residual, unknowns)
    if ca.depends_on(matrix, unknowns):
        raise AssertionError("the implicit force equations must be linear in (u̇, ẇ)")
    rhs = -ca.substitute(residual, unknowns, ca.SX.zeros(2))
    solution = solve_2x2(matrix, rhs)

    def explicit(expression: ca.SX) -> ca.SX:
        return ca.substitute(expression, unknowns, solution)

    xdot = explicit(xdot_implicit)
    # u̇ and ẇ are the solution itself rather than the equations re-evaluated at it.
    xdot[0], xdot[2] = solution[0], solution[1]
    solved_c = Coefficients(*(explicit(getattr(c, f.name)) for f in fields(Coefficients)))
    return AircraftModel(
        xdot=xdot,
        air=air,
        coefficients=solved_c,
        thrust=thrust_force,
        alpha_dot=explicit(alpha_dot_implicit),
        force=explicit(force),
        moment=explicit(moment),
    )


def round_earth_force_moment(air: earth_vehicle.RoundEarthAir, u: ca.SX, p: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
    """Force and moment over a round Earth, α̇ exact: the force is affine in
    α̇, and α̇ = (u_a ẇ_a − w_a u̇_a)/(u_a² + w_a²) with (u̇_a, ẇ_a) = (X, Z)/m
    + a₀ is affine in the force, so α̇ solves one linear equation, read off
    by differentiation and solved in closed form (as aircraft_model solves
    the flat Earth's 2×2 system). The atmosphere is the air data's (the US
    1976 of the flat Earth's model), which gives density and speed of sound
    only: the model reads no more (derive fails if it ever does)."""
    params, controls = AircraftParameters.from_vector(p), Controls.from_vector(u)
    atmosphere = AtmosphereState(temperature=None, pressure=None, density=air.density,
                                 speed_of_sound=air.speed_of_sound)
    data = air_data_in(air.air_velocity, air.altitude, atmosphere)
    unknown = ca.SX.sym("implicit_alpha_dot")
    force, moment, _, _ = force_moment_in(data, air.rates, controls, params, unknown)
    a0 = air.air_acceleration
    u_dot, w_dot = force[0] / params.mass + a0[0], force[2] / params.mass + a0[2]
    residual = unknown - alpha_rate(air.air_velocity, u_dot, w_dot)
    slope = ca.jacobian(residual, unknown)
    if ca.depends_on(slope, unknown):
        raise AssertionError("the round-Earth force must be affine in α̇")
    alpha_dot = -ca.substitute(residual, unknown, ca.SX(0)) / slope
    return (ca.substitute(force, unknown, alpha_dot), ca.substitute(moment, unknown, alpha_dot),
            ca.SX(0, 1))


def round_earth_mass_inertia(p: ca.SX) -> tuple[ca.SX, rigid_body.InertiaTensor]:
    params = AircraftParameters.from_vector(p)
    return params.mass, params.inertia


ROUND_EARTH = earth_vehicle.Adaptor(
    prefix="aircraft", title="coefficient-form aircraft", source="derive/flightgen_derive/aircraft.py",
    control_names=CONTROL_NAMES, control_units=CONTROL_UNITS,
    parameter_names=PARAMETER_NAMES, parameter_units=PARAMETER_UNITS,
    force_moment_parameters=len(PARAMETERS), trim_parameters=len(PARAMETERS),
    own_state_names=(), own_state_units=(), own_rate_units=(),
    reads_air_acceleration=True, reads_motion=True,
    force_moment=round_earth_force_moment, mass_inertia=round_earth_mass_inertia,
)
