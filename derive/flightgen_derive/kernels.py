"""The registry of exported kernels: one IR file each in ir/<name>.json.

A kernel is a model (symbols + expressions) plus the outputs taken from it:
the state derivative, and its Jacobians by automatic differentiation
(casadi.jacobian), which keep their sparsity (kernel.py: what a kernel is,
and the forms every vehicle's kernels share).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Callable

import casadi as ca

from . import aircraft, casadi_laws, features, daveml_aircraft, daveml_vehicle, earth, earth_trim, earth_vehicle, f16, nesc_f16, project, rigid_body, sensed, solver, table_example, tables, trim
from .daveml import manifest as daveml_manifest
from .jsbsim import registration as jsbsim_registration
from .ir_export import ArgumentInfo
from .kernel import (  # noqa: F401 (the registry's names of them, kept for its readers)
    AIR_DATA_INPUT, DXDOT_DX, FORCE_MOMENT_OUTPUT, FUNCTION_OPTIONS, ROUND_EARTH_AIR, ROUND_EARTH_SOURCE,
    STATE, STEADY_CONDITION, WGS84_CONDITION, XDOT, Kernel, Model, dxdot_du, earth_parameters_kernel,
    round_earth_arguments, round_earth_force_moment_model, round_earth_trim_model, steady_trim_arguments,
    steady_trim_model, wgs84_trim_kernel, with_jacobians,
)


# --- argument descriptions ---------------------------------------------------

RIGID_BODY_INPUT = ArgumentInfo(
    "u", "body-axis aerodynamic plus propulsive force and moment",
    rigid_body.FORCE_MOMENT_NAMES, rigid_body.FORCE_MOMENT_UNITS,
)
RIGID_BODY_PARAMETERS = ArgumentInfo(
    "p", "mass, gravity and inertia (left/right symmetry: Ixy = Iyz = 0)",
    rigid_body.SYMMETRIC_PARAMETER_NAMES, rigid_body.SYMMETRIC_PARAMETER_UNITS,
)
FULL_TENSOR_PARAMETERS = ArgumentInfo(
    "p", "mass, gravity and full inertia tensor",
    rigid_body.FULL_TENSOR_PARAMETER_NAMES, rigid_body.FULL_TENSOR_PARAMETER_UNITS,
)
RIGID_BODY_DXDOT_DU = dxdot_du(rigid_body.FORCE_MOMENT_NAMES)

AIRCRAFT_CONTROLS = ArgumentInfo(
    "u", "controls: elevator, aileron, rudder, throttle", aircraft.CONTROL_NAMES, aircraft.CONTROL_UNITS,
)
AIRCRAFT_PARAMETERS = ArgumentInfo(
    "p", "mass, inertia, geometry, propulsion and aerodynamic derivatives",
    aircraft.PARAMETER_NAMES, aircraft.PARAMETER_UNITS,
)
AIRCRAFT_DXDOT_DU = dxdot_du(aircraft.CONTROL_NAMES)
AIR_DATA = ArgumentInfo(
    "y", "air data, coefficients, thrust, α̇ and body-axis total force and moment (including thrust)",
    tuple(name for name, _ in aircraft.AIR_DATA_OUTPUTS), tuple(unit for _, unit in aircraft.AIR_DATA_OUTPUTS),
)


# --- models ------------------------------------------------------------------

def rigid_body_model(full_tensor: bool) -> Model:
    x = ca.SX.sym("x", 12)
    u = ca.SX.sym("u", 6)
    p = ca.SX.sym("p", 8 if full_tensor else 6)
    unpack = rigid_body.full_tensor_parameters if full_tensor else rigid_body.symmetric_parameters
    mass, g, inertia = unpack(p)
    xdot = rigid_body.state_derivative(x, u[0:3], u[3:6], mass, g, inertia)
    return with_jacobians(x, u, p, xdot)


def symmetric_rigid_body() -> Model:
    return rigid_body_model(full_tensor=False)


def full_tensor_rigid_body() -> Model:
    return rigid_body_model(full_tensor=True)


def aircraft_with_symbols() -> Model:
    x, u, p = ca.SX.sym("x", 12), ca.SX.sym("u", 4), ca.SX.sym("p", len(aircraft.PARAMETERS))
    model = aircraft.aircraft_model(x, u, p)
    return with_jacobians(x, u, p, model.xdot, y=model.air_data_vector())


AIRCRAFT_STEADY_UNKNOWNS, AIRCRAFT_STEADY_RESIDUAL, AIRCRAFT_STEADY_JACOBIAN, AIRCRAFT_STEADY_STATE = (
    steady_trim_arguments(
        trim.AIRCRAFT_STEADY_UNKNOWN_NAMES, trim.AIRCRAFT_STEADY_UNKNOWN_UNITS,
        trim.STEADY_RESIDUAL_NAMES, trim.STEADY_RESIDUAL_UNITS,
        rigid_body.STATE_NAMES, rigid_body.STATE_UNITS,
        "angle of attack, sideslip, elevator, aileron, rudder, throttle",
    )
)


def aircraft_trim_steady() -> Model:
    return steady_trim_model(trim.aircraft_steady_residual, len(trim.AIRCRAFT_STEADY_UNKNOWN_NAMES),
                             len(aircraft.PARAMETERS))


# --- round Earths (earth.py) -------------------------------------------------

EARTH_SOURCE = "derive/flightgen_derive/earth.py"
EARTH_STATE = ArgumentInfo("x", "state: ECEF position, Earth-relative velocity (ECEF axes), q_BE, inertial body rates",
                           earth.STATE_NAMES, earth.STATE_UNITS)
EARTH_XDOT = ArgumentInfo("xdot", "state derivative", earth.STATE_NAMES, earth.STATE_DERIVATIVE_UNITS)
EARTH_DXDOT_DX = ArgumentInfo(
    "dxdot_dx", "Jacobian of the state derivative with respect to the state",
    earth.STATE_NAMES, (), earth.STATE_NAMES,
)
EARTH_DXDOT_DU = ArgumentInfo(
    "dxdot_du", "Jacobian of the state derivative with respect to force and moment",
    earth.STATE_NAMES, (), rigid_body.FORCE_MOMENT_NAMES,
)
EARTH_INPUT = ArgumentInfo(
    "u", "body-axis force (aerodynamic plus propulsive, no gravitation) and moment about the centre of mass",
    rigid_body.FORCE_MOMENT_NAMES, rigid_body.FORCE_MOMENT_UNITS,
)
EARTH_PARAMETERS = ArgumentInfo("p", "mass and full inertia tensor", earth.PARAMETER_NAMES, earth.PARAMETER_UNITS)
EARTH_WIND = ArgumentInfo("w", "wind: the air mass's velocity with respect to the Earth, NED axes",
                          earth.WIND_NAMES, earth.WIND_UNITS)
EARTH_OUTPUTS = ArgumentInfo(
    "y", "geodetic position, NED velocity, Euler angles, Earth-relative body rates, air data, gravitation, |q|",
    tuple(name for name, _ in earth.OUTPUTS), tuple(unit for _, unit in earth.OUTPUTS),
)
EARTH_SENSED = ArgumentInfo(
    "s", "angle of attack, sideslip, equivalent airspeed, body rates relative to NED, ground track and speed",
    tuple(name for name, _ in sensed.SENSED), tuple(unit for _, unit in sensed.SENSED),
)
EARTH_AIR_ACCELERATION = ArgumentInfo(
    "a", "free air acceleration: the body-frame rate of change of the air-relative velocity with no aerodynamic "
         "or propulsive force, in a steady wind", earth_vehicle.ACCELERATION_NAMES, earth_vehicle.ACCELERATION_UNITS,
)
EARTH_GEODETIC = ArgumentInfo(
    "g", "geodetic initial condition: position, NED velocity, Euler angles w.r.t. NED, inertial body rates",
    earth.GEODETIC_STATE_NAMES, earth.GEODETIC_STATE_UNITS,
)
EARTH_STATE_OUT = ArgumentInfo("x", "state", earth.STATE_NAMES, earth.STATE_UNITS)
EARTH_INPUTS = (EARTH_STATE, EARTH_INPUT, EARTH_PARAMETERS)


def earth_dynamics(planet: earth.Planet) -> Callable[[], Model]:
    def model() -> Model:
        x, u, p = ca.SX.sym("x", 13), ca.SX.sym("u", 6), ca.SX.sym("p", 7)
        mass, inertia = earth.inertia_from_parameters(p)
        return with_jacobians(x, u, p, earth.state_derivative(planet, x, u[0:3], u[3:6], mass, inertia))
    return model


def earth_outputs(planet: earth.Planet) -> Callable[[], Model]:
    def model() -> Model:
        x, w = ca.SX.sym("x", 13), ca.SX.sym("w", 3)
        return Model(x, w, ca.SX(0, 1), {"y": earth.outputs(planet, x, w)}, {"w": w})
    return model


def earth_sensed(planet: earth.Planet) -> Callable[[], Model]:
    def model() -> Model:
        x, w = ca.SX.sym("x", 13), ca.SX.sym("w", 3)
        return Model(x, w, ca.SX(0, 1), {"s": sensed.sensed(planet, x, w)}, {"w": w})
    return model


def earth_output_jacobians(planet: earth.Planet) -> Callable[[], Model]:
    """The outputs', the sensed values' and the free air acceleration's
    Jacobians with respect to the state and the wind: what a closed loop's
    linearization chains through (docs/cli.md, "Closed-loop linearization")."""
    def model() -> Model:
        x, w = ca.SX.sym("x", 13), ca.SX.sym("w", 3)
        values = {"y": earth.outputs(planet, x, w), "s": sensed.sensed(planet, x, w),
                  "a": earth_vehicle.air_acceleration(planet, x, w)}
        jacobians = {f"d{name}_d{by}": ca.jacobian(value, symbol)
                     for name, value in values.items() for by, symbol in (("x", x), ("w", w))}
        return Model(x, w, ca.SX(0, 1), jacobians, {"w": w})
    return model


def _jacobians_of(value: ArgumentInfo, kernel: str) -> tuple[ArgumentInfo, ...]:
    """∂value/∂x and ∂value/∂w of `value`, the output of the round-Earth
    kernel `earth_*_<kernel>(x, w)`."""
    return tuple(ArgumentInfo(f"d{value.name}_d{by.name}",
                              f"Jacobian of earth_*_{kernel}'s `{value.name}` with respect to the {what}",
                              value.row_labels, (), by.row_labels)
                 for by, what in ((EARTH_STATE, "state"), (EARTH_WIND, "wind")))


def earth_initial_state(planet: earth.Planet) -> Callable[[], Model]:
    def model() -> Model:
        g = ca.SX.sym("g", 12)
        return Model(g, ca.SX(0, 1), ca.SX(0, 1), {"x": earth.state_from_geodetic(planet, g)}, {"g": g})
    return model


EARTH_TITLES = {
    "sphere": "non-rotating sphere, 1/R² gravitation",
    "rotating_sphere": "rotating sphere, 1/R² gravitation",
    "wgs84": "rotating WGS-84 ellipsoid, J2 gravitation",
}


def earth_kernels(planet: earth.Planet) -> tuple[Kernel, ...]:
    title, name = EARTH_TITLES[planet.name], f"earth_{planet.name}"
    kernels = [
        Kernel(f"{name}_xdot", f"State derivative of the 6-DOF equations over a {title}.",
               EARTH_SOURCE, EARTH_INPUTS, (EARTH_XDOT,), earth_dynamics(planet)),
        Kernel(f"{name}_fused", f"State derivative and both Jacobians over a {title}, in one pass.",
               EARTH_SOURCE, EARTH_INPUTS, (EARTH_XDOT, EARTH_DXDOT_DX, EARTH_DXDOT_DU), earth_dynamics(planet)),
        Kernel(f"{name}_outputs", f"Geodetic position, Euler angles and air data over a {title}.",
               EARTH_SOURCE, (EARTH_STATE, EARTH_WIND), (EARTH_OUTPUTS,), earth_outputs(planet)),
        Kernel(f"{name}_sensed", f"What a control law senses over a {title}, beside the outputs "
               "(derive/flightgen_derive/sensed.py).",
               "derive/flightgen_derive/sensed.py", (EARTH_STATE, EARTH_WIND), (EARTH_SENSED,), earth_sensed(planet)),
        Kernel(f"{name}_output_jacobians", f"Jacobians of the outputs, the sensed values and the free air "
               f"acceleration over a {title} with respect to the state and the wind.", EARTH_SOURCE,
               (EARTH_STATE, EARTH_WIND),
               (*_jacobians_of(EARTH_OUTPUTS, "outputs"), *_jacobians_of(EARTH_SENSED, "sensed"),
                *_jacobians_of(EARTH_AIR_ACCELERATION, "air_acceleration")),
               earth_output_jacobians(planet)),
    ]
    # The initial state does not depend on the rotation rate.
    if planet.rotation_rate == 0.0 or not planet.is_sphere:
        shape = "sphere" if planet.is_sphere else "WGS-84 ellipsoid"
        kernels.append(Kernel(f"{name}_state_from_geodetic", f"State of a geodetic initial condition over a {shape}.",
                              EARTH_SOURCE, (EARTH_GEODETIC,), (EARTH_STATE_OUT,), earth_initial_state(planet)))
    return tuple(kernels)


EARTH_KERNELS: tuple[Kernel, ...] = tuple(kernel for planet in earth.PLANETS for kernel in earth_kernels(planet))


TABLE_EXAMPLE_INPUT = ArgumentInfo(
    "x", "angle of attack, sideslip, aileron, geopotential altitude, Mach number, engine power",
    table_example.INPUT_NAMES, table_example.INPUT_UNITS,
)
TABLE_EXAMPLE_OUTPUT = ArgumentInfo(
    "y", "table lookups: CZ0(α), DLDA(α, β), CL(α, β), T(h), thrust(h, M, power), Cl + DLDA·δa/20°",
    table_example.OUTPUT_NAMES, table_example.OUTPUT_UNITS,
)
TABLE_EXAMPLE_JACOBIAN = ArgumentInfo(
    "dy_dx", "Jacobian of the table lookups with respect to x",
    table_example.OUTPUT_NAMES, (), table_example.INPUT_NAMES,
)
TABLE_EXAMPLE_GRADIENT = ArgumentInfo(
    "dcroll_dx", "gradient of the rolling-moment coefficient Cl + DLDA·δa/20° (reverse mode)",
    table_example.INPUT_NAMES, (),
)


def table_lookup_kernel(name: str) -> Kernel:
    """`table_<name>`: one table's value and slopes, in the table's own units.
    CasADi's evaluation of these is the exactness reference
    (tests/data/tables/, written by flightgen_derive.table_samples)."""
    table = tables.load(name)
    labels = tuple(axis.name for axis in table.axes)
    inputs = ArgumentInfo("x", "the table's arguments", labels, tuple(axis.unit for axis in table.axes))
    outputs = ArgumentInfo(
        "y", f"{table.doc}: value, then its slope along each argument",
        (name, *(f"d{name}_d{label}" for label in labels)),
        (table.unit, *(f"{table.unit}/{axis.unit}" for axis in table.axes)),
    )

    def model() -> Model:
        x = ca.SX.sym("x", len(table.axes))
        return Model(x, ca.SX(0, 1), ca.SX(0, 1), {"y": table_example.lookup_with_slopes(table, x)})

    return Kernel(f"table_{name}", f"The table {name!r} ({table.doc}) and its slopes.",
                  TABLE_EXAMPLE_SOURCE, (inputs,), (outputs,), model)


def table_example_model() -> Model:
    x = ca.SX.sym("x", len(table_example.INPUT_NAMES))
    y = table_example.outputs(x, table_example.ExampleTables.load())
    return Model(x, ca.SX(0, 1), ca.SX(0, 1), {
        "y": y, "dy_dx": ca.jacobian(y, x), "dcroll_dx": ca.gradient(y[-1], x),
    })


F16_STATE = ArgumentInfo("x", "body-axis state and engine power", f16.STATE_NAMES, f16.STATE_UNITS)
F16_XDOT = ArgumentInfo("xdot", "state derivative", f16.STATE_NAMES, f16.STATE_DERIVATIVE_UNITS)
F16_CONTROLS = ArgumentInfo(
    "u", "controls: throttle, elevator, aileron, rudder (Stevens & Lewis signs)", f16.CONTROL_NAMES, f16.CONTROL_UNITS,
)
F16_PARAMETERS = ArgumentInfo(
    "p", "mass, gravity, inertia, geometry, moment references, engine angular momentum",
    f16.PARAMETER_NAMES, f16.PARAMETER_UNITS,
)
F16_DXDOT_DX = ArgumentInfo(
    "dxdot_dx", "Jacobian of the state derivative with respect to the state", f16.STATE_NAMES, (), f16.STATE_NAMES,
)
F16_DXDOT_DU = ArgumentInfo(
    "dxdot_du", "Jacobian of the state derivative with respect to the controls", f16.STATE_NAMES, (), f16.CONTROL_NAMES,
)


F16_AIR_DATA = ArgumentInfo(
    "y", "the book's air data (ADC), engine thrust and commanded power",
    tuple(name for name, _ in f16.AIR_DATA_OUTPUTS), tuple(unit for _, unit in f16.AIR_DATA_OUTPUTS),
)


def f16_model() -> Model:
    x, u, p = ca.SX.sym("x", 13), ca.SX.sym("u", 4), ca.SX.sym("p", len(f16.PARAMETERS))
    data = f16.Tables.load()
    return with_jacobians(x, u, p, f16.state_derivative(x, u, p, data), y=f16.air_data_vector(x, u, data))


F16_STEADY_UNKNOWNS, F16_STEADY_RESIDUAL, F16_STEADY_JACOBIAN, F16_STEADY_STATE = steady_trim_arguments(
    trim.F16_STEADY_UNKNOWN_NAMES, trim.F16_STEADY_UNKNOWN_UNITS,
    trim.F16_STEADY_RESIDUAL_NAMES, trim.F16_STEADY_RESIDUAL_UNITS,
    f16.STATE_NAMES, f16.STATE_UNITS,
    "angle of attack, sideslip, throttle, elevator, aileron, rudder, engine power",
)


def f16_trim_steady() -> Model:
    return steady_trim_model(trim.f16_steady_residual, len(trim.F16_STEADY_UNKNOWN_NAMES), len(f16.PARAMETERS))


def daveml_kernels() -> tuple[Kernel, ...]:
    """The kernels of every imported DAVE-ML model (derive/daveml/*/model.toml; docs/daveml.md)."""
    def model(spec: daveml_manifest.KernelSpec) -> Callable[[], Model]:
        def build() -> Model:
            x, outputs = spec.build()
            return Model(x, ca.SX(0, 1), ca.SX(0, 1), outputs)
        return build
    return tuple(Kernel(s.name, s.doc, s.source, s.inputs, s.outputs, model(s))
                 for s in daveml_manifest.all_kernel_specs())


def daveml_vehicle_kernels() -> tuple[Kernel, ...]:
    """`<model>_force_moment` and its `_jacobian` of every imported model with
    a [vehicle] table (daveml_vehicle.py). A model flown as an aircraft has
    its vehicle's force and moment (daveml_aircraft_kernels), the one code."""
    flown = daveml_aircraft_kernel_set()

    def kernel(c: daveml_vehicle.Composition) -> Kernel:
        def model() -> Model:
            x = ca.SX.sym("x", len(daveml_vehicle.AIR_NAMES))
            u, p = ca.SX.sym("u", len(c.controls)), ca.SX.sym("p", len(c.parameters))
            y = daveml_vehicle.force_moment(c, x, u, p)
            return Model(x, u, p, {"y": y, "dy_dx": ca.jacobian(y, x)})
        controls = ArgumentInfo(
            "u", f"controls: the inputs of {c.aero.relative} that are not air data, in SI (DAVE-ML varIDs: "
                 f"{', '.join(v.var_id for v in c.controls) or 'none'})",
            tuple(v.name for v in c.controls), tuple(daveml_si(v) for v in c.controls))
        parameters = ArgumentInfo(
            "p", f"constants and limits of {c.aero.relative} a vehicle file may set, in SI "
                 "(model.toml vehicle.parameters)",
            tuple(q.label for q in c.parameters), tuple(daveml_si(q.variable) for q in c.parameters))
        return Kernel(c.kernel, f"DAVE-ML model {c.model}: body-axis force and moment about the centre of mass "
                      "from air data (the round Earth's `vehicle.daveml`).", c.source,
                      (NESC_F16_AIR, controls, parameters), (NESC_F16_FORCE_MOMENT,), model)

    def with_jacobian(c: daveml_vehicle.Composition) -> tuple[Kernel, Kernel]:
        if c.kernel in flown:
            return flown[c.kernel], flown[f"{c.kernel}_jacobian"]
        force = kernel(c)
        return force, Kernel(f"{c.kernel}_jacobian", f"Jacobian of the DAVE-ML model {c.model}'s force and moment "
                             "with respect to the air data.", c.source, force.inputs,
                             (DAVEML_FORCE_MOMENT_JACOBIAN,), force.model)
    return tuple(k for c in daveml_vehicle.compositions(daveml_manifest.manifests()) for k in with_jacobian(c))


DAVEML_FORCE_MOMENT_JACOBIAN = ArgumentInfo(
    "dy_dx", "Jacobian of the force and moment with respect to the air data",
    rigid_body.FORCE_MOMENT_NAMES, (), nesc_f16.AIR_NAMES,
)


def daveml_si(variable: daveml_manifest.Variable) -> str:
    return daveml_manifest.si_unit(variable).si


# --- the NESC F-16 (nesc_f16.py) ---------------------------------------------

NESC_F16_SOURCE = "derive/flightgen_derive/nesc_f16.py"
NESC_F16_CONTROLS = ArgumentInfo(
    "u", "controls: throttle (PLA/100 %), elevator (TED +), aileron (+ left roll), rudder (TEL +)",
    nesc_f16.CONTROL_NAMES, nesc_f16.CONTROL_UNITS,
)
NESC_F16_PARAMETERS = ArgumentInfo(
    "p", "centre of mass (% MAC; moments transferred from 35 %), mass, gravity",
    nesc_f16.PARAMETER_NAMES, nesc_f16.PARAMETER_UNITS,
)
NESC_F16_INPUTS = (STATE, NESC_F16_CONTROLS, NESC_F16_PARAMETERS)
NESC_F16_DXDOT_DU = dxdot_du(nesc_f16.CONTROL_NAMES)
NESC_F16_AIR = AIR_DATA_INPUT
NESC_F16_FORCE_MOMENT = FORCE_MOMENT_OUTPUT
NESC_F16_FORCE_MOMENT_PARAMETERS = ArgumentInfo(
    "p", "centre of mass (% MAC)", nesc_f16.FORCE_MOMENT_PARAMETER_NAMES, nesc_f16.FORCE_MOMENT_PARAMETER_UNITS,
)


def nesc_f16_model() -> Model:
    x, u, p = ca.SX.sym("x", 12), ca.SX.sym("u", 4), ca.SX.sym("p", len(nesc_f16.PARAMETERS))
    return with_jacobians(x, u, p, nesc_f16.state_derivative(x, u, p))




NESC_F16_STEADY_UNKNOWNS, NESC_F16_STEADY_RESIDUAL, NESC_F16_STEADY_JACOBIAN, NESC_F16_STEADY_STATE = (
    steady_trim_arguments(
        trim.NESC_F16_STEADY_UNKNOWN_NAMES, trim.NESC_F16_STEADY_UNKNOWN_UNITS,
        trim.STEADY_RESIDUAL_NAMES, trim.STEADY_RESIDUAL_UNITS,
        rigid_body.STATE_NAMES, rigid_body.STATE_UNITS,
        "angle of attack, sideslip, throttle, elevator, aileron, rudder",
    )
)


def nesc_f16_trim_steady() -> Model:
    return steady_trim_model(trim.nesc_f16_steady_residual, len(trim.NESC_F16_STEADY_UNKNOWN_NAMES),
                             len(nesc_f16.PARAMETERS))


NESC_F16_TRIM_UNKNOWNS = ArgumentInfo("z", "trim unknowns: pitch angle, throttle, elevator",
                                      nesc_f16.TRIM_UNKNOWN_NAMES, nesc_f16.TRIM_UNKNOWN_UNITS)
NESC_F16_TRIM_CONDITION = WGS84_CONDITION
NESC_F16_TRIM_PARAMETERS = ArgumentInfo(
    "p", "centre of mass (% MAC), mass", tuple(n for n, _ in nesc_f16.TRIM_PARAMETERS),
    tuple(u for _, u in nesc_f16.TRIM_PARAMETERS),
)
NESC_F16_TRIM_RESIDUAL = ArgumentInfo("r", "steady-flight residual (dV/dt, dv_D/dt, q̇)",
                                      earth_trim.RESIDUAL_NAMES, earth_trim.RESIDUAL_UNITS)
NESC_F16_TRIM_JACOBIAN = ArgumentInfo("dr_dz", "Jacobian of the residual with respect to the unknowns",
                                      earth_trim.RESIDUAL_NAMES, (), nesc_f16.TRIM_UNKNOWN_NAMES)
NESC_F16_TRIM_STATE = ArgumentInfo("x_trim", "the 13-state the residual was evaluated at",
                                   earth.STATE_NAMES, earth.STATE_UNITS)


# --- the DAVE-ML aircraft (daveml_aircraft.py) -------------------------------

DAVEML_AIRCRAFT_SOURCE = daveml_aircraft.SOURCE


@lru_cache(maxsize=None)
def daveml_aircraft_kernel_set() -> dict[str, Kernel]:
    """Every kernel of every DAVE-ML aircraft, by name: its vehicle's
    (project.vehicle_kernels), placed in the registry where each part
    stood (flat Earth, force and moment, round Earth)."""
    return {k.name: k for a in daveml_aircraft.aircraft() for k in a.kernels()}


def daveml_aircraft_kernels(a: daveml_aircraft.Aircraft) -> tuple[Kernel, ...]:
    """`<model>_xdot`, `_fused` and `_trim_steady` of a DAVE-ML aircraft."""
    return tuple(daveml_aircraft_kernel_set()[f"{a.prefix}_{suffix}"] for suffix in ("xdot", "fused", "trim_steady"))


# --- every vehicle kind over a round Earth (earth_vehicle.py) ----------------

nesc_f16_force_moment_model = round_earth_force_moment_model(nesc_f16.ROUND_EARTH)
nesc_f16_wgs84_trim_model = round_earth_trim_model(nesc_f16.ROUND_EARTH)


NESC_F16_KERNELS: tuple[Kernel, ...] = (
    Kernel("nesc_f16_xdot",
           "State derivative of the NESC F-16 (DAVE-ML aero, prop, inertia) on a flat Earth, US 1976 air.",
           NESC_F16_SOURCE, NESC_F16_INPUTS, (XDOT,), nesc_f16_model),
    Kernel("nesc_f16_dxdot_dx", "Jacobian of the NESC F-16 state derivative with respect to the state.",
           NESC_F16_SOURCE, NESC_F16_INPUTS, (DXDOT_DX,), nesc_f16_model),
    Kernel("nesc_f16_dxdot_du", "Jacobian of the NESC F-16 state derivative with respect to the controls.",
           NESC_F16_SOURCE, NESC_F16_INPUTS, (NESC_F16_DXDOT_DU,), nesc_f16_model),
    Kernel("nesc_f16_fused", "NESC F-16 state derivative and both Jacobians in one pass.",
           NESC_F16_SOURCE, NESC_F16_INPUTS, (XDOT, DXDOT_DX, NESC_F16_DXDOT_DU), nesc_f16_model),
    Kernel("nesc_f16_force_moment",
           "NESC F-16 body-axis force and moment about the centre of mass from air data (the round Earth's vehicle).",
           NESC_F16_SOURCE, (NESC_F16_AIR, NESC_F16_CONTROLS, NESC_F16_FORCE_MOMENT_PARAMETERS),
           (NESC_F16_FORCE_MOMENT,), nesc_f16_force_moment_model),
    Kernel("nesc_f16_trim_steady",
           "Steady-flight residual (u̇, v̇, ẇ, ṗ, q̇, ṙ) of the NESC F-16 climbing, turning or pulling up "
           "(Stevens & Lewis 3.6 constraints) and its Jacobian with respect to (α, β, throttle, elevator, aileron, "
           "rudder).",
           "derive/flightgen_derive/trim.py", (NESC_F16_STEADY_UNKNOWNS, STEADY_CONDITION, NESC_F16_PARAMETERS),
           (NESC_F16_STEADY_RESIDUAL, NESC_F16_STEADY_JACOBIAN, NESC_F16_STEADY_STATE), nesc_f16_trim_steady),
    Kernel("nesc_f16_wgs84_trim",
           "Residual (dV/dt, dv_D/dt, q̇) of the NESC F-16 in wings-level steady flight over WGS-84, its "
           "Jacobian with respect to (θ, throttle, elevator), and the 13-state (derive/flightgen_derive/earth_trim.py).",
           NESC_F16_SOURCE, (NESC_F16_TRIM_UNKNOWNS, NESC_F16_TRIM_CONDITION, NESC_F16_TRIM_PARAMETERS),
           (NESC_F16_TRIM_RESIDUAL, NESC_F16_TRIM_JACOBIAN, NESC_F16_TRIM_STATE), nesc_f16_wgs84_trim_model),
)


def round_earth_vehicle_kernels(vehicle: earth_vehicle.Adaptor, controls: ArgumentInfo,
                                parameters: ArgumentInfo) -> tuple[Kernel, ...]:
    """`<prefix>_force_moment`, `_force_moment_jacobian` and `_wgs84_trim` of a
    vehicle kind that reads more than the air data (the NESC F-16's keep
    their own argument texts, NESC_F16_KERNELS)."""
    a = round_earth_arguments(vehicle, controls, parameters)
    inputs = (ROUND_EARTH_AIR, a["s"], a["u"], a["p"])
    force_moment = round_earth_force_moment_model(vehicle)
    name, title = vehicle.prefix, vehicle.title
    own = " and the rates of its own states" if vehicle.own_states else ""
    return (
        Kernel(f"{name}_force_moment",
               f"{title}: body-axis force and moment about the centre of mass{own} over a round Earth, from the "
               "air data, the free air acceleration and the inertial rates (docs/conventions.md, \"Round-Earth "
               "vehicles\").", vehicle.source, inputs, (a["y"],), force_moment),
        Kernel(f"{name}_force_moment_jacobian",
               f"Jacobians of the {title}'s round-Earth force and moment{own} with respect to the air data, s and "
               "the controls.", vehicle.source, inputs, (a["dy_dx"], a["dy_ds"], a["dy_du"]), force_moment),
        wgs84_trim_kernel(vehicle, controls, parameters),
    )


def earth_air_acceleration_model(planet: earth.Planet) -> Callable[[], Model]:
    def model() -> Model:
        x, w = ca.SX.sym("x", 13), ca.SX.sym("w", 3)
        return Model(x, w, ca.SX(0, 1), {"a": earth_vehicle.air_acceleration(planet, x, w)}, {"w": w})
    return model


EARTH_AIR_ACCELERATION_KERNELS: tuple[Kernel, ...] = tuple(
    Kernel(f"earth_{planet.name}_air_acceleration",
           f"Free air acceleration a₀ over a {EARTH_TITLES[planet.name]}: d/dt (u_a, v_a, w_a) = F/m + a₀ "
           "(derive/flightgen_derive/earth_vehicle.py).", ROUND_EARTH_SOURCE, (EARTH_STATE, EARTH_WIND),
           (EARTH_AIR_ACCELERATION,), earth_air_acceleration_model(planet))
    for planet in earth.PLANETS
)
NESC_F16_FORCE_MOMENT_JACOBIAN = Kernel(
    "nesc_f16_force_moment_jacobian",
    "Jacobians of the NESC F-16's force and moment from air data with respect to the air data and the controls.",
    NESC_F16_SOURCE, (NESC_F16_AIR, NESC_F16_CONTROLS, NESC_F16_FORCE_MOMENT_PARAMETERS),
    (ArgumentInfo("dy_dx", "Jacobian of the force and moment with respect to the air data",
                  rigid_body.FORCE_MOMENT_NAMES, (), nesc_f16.AIR_NAMES),
     ArgumentInfo("dy_du", "Jacobian of the force and moment with respect to the controls",
                  rigid_body.FORCE_MOMENT_NAMES, (), nesc_f16.CONTROL_NAMES)),
    nesc_f16_force_moment_model,
)


def round_earth_kernels() -> tuple[Kernel, ...]:
    """The round-Earth kernels of every vehicle kind of derive/vehicles.toml."""
    infos = {"aircraft": (AIRCRAFT_CONTROLS, AIRCRAFT_PARAMETERS), "f16": (F16_CONTROLS, F16_PARAMETERS)}
    daveml = {a.prefix for a in daveml_aircraft.aircraft()}
    adaptors = earth_vehicle.adaptors()
    kernels: list[Kernel] = [*EARTH_AIR_ACCELERATION_KERNELS, NESC_F16_FORCE_MOMENT_JACOBIAN]
    jsbsim = {v.prefix for v in jsbsim_registration.vehicles()}
    for prefix in earth_vehicle.roles():
        if prefix in jsbsim:
            continue  # its kernels are project.vehicle_kernels', listed with the JSBSim kinds
        if prefix not in adaptors:
            raise AssertionError(f"derive/vehicles.toml: kind with kernels {prefix!r} has no round-Earth adaptor "
                                 "(earth_vehicle.adaptors)")
        if prefix in daveml:
            # Its force and moment is `<model>_force_moment`, placed with the compositions' (daveml_vehicle_kernels).
            kernels.extend(daveml_aircraft_kernel_set()[f"{prefix}_{suffix}"]
                           for suffix in ("wgs84_trim", "earth_parameters"))
            continue
        if prefix != "nesc_f16":
            kernels.extend(round_earth_vehicle_kernels(adaptors[prefix], *infos[prefix]))
        kernels.append(earth_parameters_kernel(adaptors[prefix]))
    return tuple(kernels)


# --- kernels for solvers (solver.py, docs/mpc.md) ----------------------------

SOLVER_SOURCE = "derive/flightgen_derive/solver.py"
STEP = ArgumentInfo("h", "integration step", ("h",), ("s",))


@dataclass(frozen=True)
class SolverArguments:
    """The arguments of a vehicle's kernels for solvers, from its (x, u, p)
    and the labels and units of its state derivative."""

    x: ArgumentInfo
    u: ArgumentInfo
    p: ArgumentInfo
    xdot_units: tuple[str, ...]

    def direction(self, of: ArgumentInfo) -> ArgumentInfo:
        return ArgumentInfo(f"d{of.name}", f"direction in the {of.doc.split(':')[0]} (its units)",
                            of.row_labels, of.row_units)

    def multiplier(self, of: str) -> ArgumentInfo:
        return ArgumentInfo("lam", f"multiplier (adjoint) of each entry of {of}", self.x.row_labels)

    def gradients(self, of: str) -> tuple[ArgumentInfo, ArgumentInfo]:
        return (ArgumentInfo("vjp_x", f"(∂{of}/∂x)ᵀλ: the gradient of λᵀ{of} with respect to the state",
                             self.x.row_labels),
                ArgumentInfo("vjp_u", f"(∂{of}/∂u)ᵀλ: the gradient of λᵀ{of} with respect to the controls",
                             self.u.row_labels))

    def x_next(self) -> ArgumentInfo:
        return ArgumentInfo("x_next", "state after one RK4 step of h", self.x.row_labels, self.x.row_units)

    def step_jacobian(self, wrt: ArgumentInfo) -> ArgumentInfo:
        return ArgumentInfo(f"dx_next_d{wrt.name}", f"Jacobian of the RK4 step with respect to {wrt.name}",
                            self.x.row_labels, (), wrt.row_labels)

    def hessian(self) -> ArgumentInfo:
        z = (*self.x.row_labels, *self.u.row_labels)
        return ArgumentInfo("hessian", "∇²(λᵀẋ) over z = (x, u), the full symmetric matrix (structural zeros "
                                       "absent)", z, (), z)


def solver_models(dynamics: Callable[[ca.SX, ca.SX, ca.SX], ca.SX], nx: int, nu: int,
                  np_: int) -> tuple[Callable[[], Model], Callable[[], Model]]:
    """The models of one vehicle's kernels for solvers, from its ẋ: of ẋ
    (products, Hessian) and of one RK4 step (the step, its Jacobians, its
    reverse product)."""
    def symbols() -> tuple[ca.SX, ca.SX, ca.SX, ca.SX, dict[str, ca.SX]]:
        x, u, p = ca.SX.sym("x", nx), ca.SX.sym("u", nu), ca.SX.sym("p", np_)
        others = {"dx": ca.SX.sym("dx", nx), "du": ca.SX.sym("du", nu), "lam": ca.SX.sym("lam", nx),
                  "h": ca.SX.sym("h")}
        return x, u, p, dynamics(x, u, p), others

    def of_xdot() -> Model:
        x, u, p, xdot, others = symbols()
        adjoint = solver.transpose_jacobian_times(xdot, x, u, others["lam"])
        return Model(x, u, p, {
            "jvp": solver.jacobian_times(xdot, x, u, others["dx"], others["du"]),
            "vjp_x": adjoint.x, "vjp_u": adjoint.u,
            "hessian": solver.lagrangian_hessian(xdot, x, u, others["lam"]),
        }, others)

    def of_step() -> Model:
        x, u, p, xdot, others = symbols()
        f = ca.Function("f", [x, u, p], [xdot])
        step = solver.rk4_step(lambda xs, us: f(xs, us, p), x, u, others["h"])
        adjoint = solver.transpose_jacobian_times(step, x, u, others["lam"])
        return Model(x, u, p, {
            "x_next": step, "dx_next_dx": ca.jacobian(step, x), "dx_next_du": ca.jacobian(step, u),
            "vjp_x": adjoint.x, "vjp_u": adjoint.u,
        }, others)

    return of_xdot, of_step


def solver_kernels(prefix: str, title: str, a: SolverArguments,
                   models: tuple[Callable[[], Model], Callable[[], Model]]) -> tuple[Kernel, ...]:
    """`<prefix>_xdot_jvp`, `_xdot_vjp`, `_lagrangian_hessian`, `_rk4_step`,
    `_rk4_step_jacobians` and `_rk4_step_vjp`: a vehicle's kernels for solvers."""
    xdot_gradients, step_gradients = a.gradients("ẋ"), a.gradients("x_next")
    jvp = ArgumentInfo("jvp", "∂ẋ/∂x·dx + ∂ẋ/∂u·du", a.x.row_labels, a.xdot_units)
    step_inputs = (a.x, a.u, a.p, STEP)
    of_xdot, of_step = models
    return (
        Kernel(f"{prefix}_xdot_jvp", f"Forward product of {title}'s state derivative: ∂ẋ/∂x·dx + ∂ẋ/∂u·du, "
               "by one forward sweep, without forming the Jacobian.", SOLVER_SOURCE,
               (a.x, a.u, a.p, a.direction(a.x), a.direction(a.u)), (jvp,), of_xdot),
        Kernel(f"{prefix}_xdot_vjp", f"Reverse product of {title}'s state derivative: (∂ẋ/∂x)ᵀλ and (∂ẋ/∂u)ᵀλ, "
               "by one reverse sweep, without forming the Jacobian.", SOLVER_SOURCE,
               (a.x, a.u, a.p, a.multiplier("ẋ")), xdot_gradients, of_xdot),
        Kernel(f"{prefix}_lagrangian_hessian", f"Hessian of the Lagrangian λᵀẋ of {title} over (x, u), "
               "with its sparsity pattern as constants.", SOLVER_SOURCE,
               (a.x, a.u, a.p, a.multiplier("ẋ")), (a.hessian(),), of_xdot),
        Kernel(f"{prefix}_rk4_step", f"One classical Runge–Kutta step of {title} over h, the controls held.",
               SOLVER_SOURCE, step_inputs, (a.x_next(),), of_step),
        Kernel(f"{prefix}_rk4_step_jacobians", f"One RK4 step of {title} over h and its Jacobians with respect "
               "to the state and the controls.", SOLVER_SOURCE, step_inputs,
               (a.x_next(), a.step_jacobian(a.x), a.step_jacobian(a.u)), of_step),
        Kernel(f"{prefix}_rk4_step_vjp", f"Reverse product of one RK4 step of {title}: (∂x_next/∂x)ᵀλ and "
               "(∂x_next/∂u)ᵀλ, by one reverse sweep.", SOLVER_SOURCE,
               (*step_inputs, a.multiplier("x_next")), step_gradients, of_step),
    )


AIRCRAFT_SOLVER_ARGUMENTS = SolverArguments(STATE, AIRCRAFT_CONTROLS, AIRCRAFT_PARAMETERS,
                                            rigid_body.STATE_DERIVATIVE_UNITS)
AIRCRAFT_SOLVER_KERNELS = solver_kernels(
    "aircraft", "the coefficient aircraft", AIRCRAFT_SOLVER_ARGUMENTS,
    solver_models(lambda x, u, p: aircraft.aircraft_model(x, u, p).xdot, 12, 4, len(aircraft.PARAMETERS)),
)


# --- registry ----------------------------------------------------------------

RIGID_BODY_SOURCE = "derive/flightgen_derive/rigid_body.py"
RIGID_BODY_INPUTS = (STATE, RIGID_BODY_INPUT, RIGID_BODY_PARAMETERS)
FULL_TENSOR_INPUTS = (STATE, RIGID_BODY_INPUT, FULL_TENSOR_PARAMETERS)
AIRCRAFT_SOURCE = "derive/flightgen_derive/aircraft.py"
AIRCRAFT_INPUTS = (STATE, AIRCRAFT_CONTROLS, AIRCRAFT_PARAMETERS)
TABLE_EXAMPLE_SOURCE = "derive/flightgen_derive/table_example.py"
F16_SOURCE = "derive/flightgen_derive/f16.py"
F16_INPUTS = (F16_STATE, F16_CONTROLS, F16_PARAMETERS)

# The control laws written in CasADi (derive/laws/*.py; casadi_laws.py).
CASADI_LAWS: tuple[casadi_laws.Law, ...] = tuple(casadi_laws.discover())
# Every control law's kernel: the DAVE-ML ones in manifest order, then the
# CasADi ones by file name (control_laws.py, features.py).
LAW_NAMES: tuple[str, ...] = (*daveml_manifest.laws(), *(law.name for law in CASADI_LAWS))

KERNELS: tuple[Kernel, ...] = features.with_features((
    Kernel(
        "rigid_body_xdot",
        "State derivative of the rigid-body equations of motion (section 4.1).",
        RIGID_BODY_SOURCE, RIGID_BODY_INPUTS, (XDOT,), symmetric_rigid_body,
    ),
    Kernel(
        "rigid_body_dxdot_dx",
        "Jacobian of the rigid-body state derivative with respect to the state (section 4.1).",
        RIGID_BODY_SOURCE, RIGID_BODY_INPUTS, (DXDOT_DX,), symmetric_rigid_body,
    ),
    Kernel(
        "rigid_body_dxdot_du",
        "Jacobian of the rigid-body state derivative with respect to force and moment (section 4.1).",
        RIGID_BODY_SOURCE, RIGID_BODY_INPUTS, (RIGID_BODY_DXDOT_DU,), symmetric_rigid_body,
    ),
    Kernel(
        "rigid_body_fused",
        "Rigid-body state derivative and both Jacobians in one pass (section 4.1).",
        RIGID_BODY_SOURCE, RIGID_BODY_INPUTS, (XDOT, DXDOT_DX, RIGID_BODY_DXDOT_DU), symmetric_rigid_body,
    ),
    Kernel(
        "rigid_body_full_tensor_xdot",
        "State derivative of the rigid-body equations of motion with a full inertia tensor (section 4.1).",
        RIGID_BODY_SOURCE, FULL_TENSOR_INPUTS, (XDOT,), full_tensor_rigid_body,
    ),
    Kernel(
        "rigid_body_full_tensor_fused",
        "Rigid-body state derivative and both Jacobians with a full inertia tensor, in one pass (section 4.1).",
        RIGID_BODY_SOURCE, FULL_TENSOR_INPUTS, (XDOT, DXDOT_DX, RIGID_BODY_DXDOT_DU), full_tensor_rigid_body,
    ),
    Kernel(
        "aircraft_xdot",
        "State derivative of the aircraft: aerodynamics, thrust and the rigid-body equations, exact alpha-dot.",
        AIRCRAFT_SOURCE, AIRCRAFT_INPUTS, (XDOT,), aircraft_with_symbols,
    ),
    Kernel(
        "aircraft_dxdot_dx",
        "Jacobian of the aircraft state derivative with respect to the state.",
        AIRCRAFT_SOURCE, AIRCRAFT_INPUTS, (DXDOT_DX,), aircraft_with_symbols,
    ),
    Kernel(
        "aircraft_dxdot_du",
        "Jacobian of the aircraft state derivative with respect to the controls.",
        AIRCRAFT_SOURCE, AIRCRAFT_INPUTS, (AIRCRAFT_DXDOT_DU,), aircraft_with_symbols,
    ),
    Kernel(
        "aircraft_fused",
        "Aircraft state derivative and both Jacobians in one pass.",
        AIRCRAFT_SOURCE, AIRCRAFT_INPUTS, (XDOT, DXDOT_DX, AIRCRAFT_DXDOT_DU), aircraft_with_symbols,
    ),
    Kernel(
        "aircraft_air_data",
        "Aircraft air data, aerodynamic coefficients, thrust, alpha-dot and total body-axis force and moment.",
        AIRCRAFT_SOURCE, AIRCRAFT_INPUTS, (AIR_DATA,), aircraft_with_symbols,
    ),
    Kernel(
        "aircraft_trim_steady",
        "Steady-flight residual (u̇, v̇, ẇ, ṗ, q̇, ṙ) of a climbing, turning or pulling-up aircraft (Stevens & Lewis "
        "3.6 constraints) and its Jacobian with respect to (α, β, δe, δa, δr, δT).",
        "derive/flightgen_derive/trim.py", (AIRCRAFT_STEADY_UNKNOWNS, STEADY_CONDITION, AIRCRAFT_PARAMETERS),
        (AIRCRAFT_STEADY_RESIDUAL, AIRCRAFT_STEADY_JACOBIAN, AIRCRAFT_STEADY_STATE), aircraft_trim_steady,
    ),
    *EARTH_KERNELS,
    Kernel(
        "table_example",
        "Table lookups of the example model: a 1-D, 2-D and 3-D table, uniform and not, both edge rules.",
        TABLE_EXAMPLE_SOURCE, (TABLE_EXAMPLE_INPUT,), (TABLE_EXAMPLE_OUTPUT,), table_example_model,
    ),
    Kernel(
        "table_example_jacobian",
        "Jacobian of the example model's table lookups (forward mode).",
        TABLE_EXAMPLE_SOURCE, (TABLE_EXAMPLE_INPUT,), (TABLE_EXAMPLE_JACOBIAN,), table_example_model,
    ),
    Kernel(
        "table_example_gradient",
        "Gradient of the example model's rolling-moment coefficient (reverse mode).",
        TABLE_EXAMPLE_SOURCE, (TABLE_EXAMPLE_INPUT,), (TABLE_EXAMPLE_GRADIENT,), table_example_model,
    ),
    *(table_lookup_kernel(name) for name in table_example.TABLE_NAMES),
    Kernel(
        "f16_xdot",
        "State derivative of the Stevens & Lewis F-16 (subroutine F): tables, engine lag, rigid body.",
        F16_SOURCE, F16_INPUTS, (F16_XDOT,), f16_model,
    ),
    Kernel(
        "f16_dxdot_dx",
        "Jacobian of the F-16 state derivative with respect to the state.",
        F16_SOURCE, F16_INPUTS, (F16_DXDOT_DX,), f16_model,
    ),
    Kernel(
        "f16_dxdot_du",
        "Jacobian of the F-16 state derivative with respect to the controls.",
        F16_SOURCE, F16_INPUTS, (F16_DXDOT_DU,), f16_model,
    ),
    Kernel(
        "f16_fused",
        "F-16 state derivative and both Jacobians in one pass.",
        F16_SOURCE, F16_INPUTS, (F16_XDOT, F16_DXDOT_DX, F16_DXDOT_DU), f16_model,
    ),
    Kernel(
        "f16_air_data",
        "F-16 air data by the book's ADC (V, α, β, h, Mach, q̄), engine thrust and commanded power.",
        F16_SOURCE, F16_INPUTS, (F16_AIR_DATA,), f16_model,
    ),
    Kernel(
        "f16_trim_steady",
        "Steady-flight residual (u̇, v̇, ẇ, ṗ, q̇, ṙ, power rate) of the F-16 climbing, turning or pulling up "
        "(Stevens & Lewis 3.6 constraints) and its Jacobian with respect to (α, β, controls, power).",
        "derive/flightgen_derive/trim.py", (F16_STEADY_UNKNOWNS, STEADY_CONDITION, F16_PARAMETERS),
        (F16_STEADY_RESIDUAL, F16_STEADY_JACOBIAN, F16_STEADY_STATE), f16_trim_steady,
    ),
    *daveml_kernels(),
    *(k for law in CASADI_LAWS for k in law.kernels),
    *NESC_F16_KERNELS,
    *daveml_vehicle_kernels(),
    *(k for a in daveml_aircraft.aircraft() for k in daveml_aircraft_kernels(a)),
    *(k for v in jsbsim_registration.vehicles() for k in project.vehicle_kernels(v)),
    *round_earth_kernels(),
    *AIRCRAFT_SOLVER_KERNELS,
), LAW_NAMES)

casadi_laws.check_names(CASADI_LAWS, KERNELS)
KERNELS_BY_NAME: dict[str, Kernel] = {kernel.name: kernel for kernel in KERNELS}

