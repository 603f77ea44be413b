"""What a kernel is, and the kernels every vehicle shares the form of.

A kernel is a model (symbols + expressions) plus the outputs taken from it:
the state derivative, and its Jacobians by automatic differentiation
(casadi.jacobian), which keep their sparsity. The repository's registry
(kernels.py) and a user's vehicle (project.py) build theirs from the
same descriptions here: the 12 body-axis states, the steady-flight trim,
and a vehicle over a round Earth (earth_vehicle.Adaptor). Reads no
repository file.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import casadi as ca

from . import earth, earth_trim, earth_vehicle, rigid_body, trim
from .ir_export import ArgumentInfo

FUNCTION_OPTIONS: dict[str, bool] = {"live_variables": False, "cse": True}


@dataclass(frozen=True)
class Model:
    """Symbolic inputs (x, u, p) of a model and the expressions derived from them."""

    x: ca.SX
    u: ca.SX
    p: ca.SX
    outputs: dict[str, ca.SX]
    # Inputs other than x, u and p, by name (the trim kernel's z and c).
    other_inputs: dict[str, ca.SX] = field(default_factory=dict)


@dataclass(frozen=True)
class Kernel:
    """One IR file, ir/<name>.json: its words, its arguments and the model
    its function is built from (only when exported, so that describing a
    kernel costs nothing)."""

    name: str
    doc: str
    source: str
    inputs: tuple[ArgumentInfo, ...]
    outputs: tuple[ArgumentInfo, ...]
    model: Callable[[], Model]
    # The flightgen crate's feature it sits behind (features.py); None: always compiled.
    cargo_feature: str | None = None

    def build(self) -> ca.Function:
        model = self.model()
        symbols = {"x": model.x, "u": model.u, "p": model.p, **model.other_inputs}
        return ca.Function(
            self.name,
            [symbols[info.name] for info in self.inputs],
            [model.outputs[info.name] for info in self.outputs],
            [info.name for info in self.inputs],
            [info.name for info in self.outputs],
            FUNCTION_OPTIONS,
        )


def with_jacobians(x: ca.SX, u: ca.SX, p: ca.SX, xdot: ca.SX, **extra: ca.SX) -> Model:
    return Model(x, u, p, {
        "xdot": xdot,
        "dxdot_dx": ca.jacobian(xdot, x),
        "dxdot_du": ca.jacobian(xdot, u),
        **extra,
    })


# --- argument descriptions ---------------------------------------------------

STATE = ArgumentInfo("x", "state", rigid_body.STATE_NAMES, rigid_body.STATE_UNITS)
XDOT = ArgumentInfo("xdot", "state derivative", rigid_body.STATE_NAMES, rigid_body.STATE_DERIVATIVE_UNITS)
DXDOT_DX = ArgumentInfo(
    "dxdot_dx", "Jacobian of the state derivative with respect to the state",
    rigid_body.STATE_NAMES, (), rigid_body.STATE_NAMES,
)


def dxdot_du(control_names: tuple[str, ...]) -> ArgumentInfo:
    return ArgumentInfo(
        "dxdot_du", "Jacobian of the state derivative with respect to the input",
        rigid_body.STATE_NAMES, (), control_names,
    )


# --- steady flight over a flat Earth (trim.py) -------------------------------

STEADY_CONDITION = ArgumentInfo(
    "c", "flight condition: true airspeed, altitude, flight-path angle, turn rate, pull-up pitch rate",
    trim.STEADY_CONDITION_NAMES, trim.STEADY_CONDITION_UNITS,
)


def steady_trim_arguments(unknown_names: tuple[str, ...], unknown_units: tuple[str, ...],
                          residual_names: tuple[str, ...], residual_units: tuple[str, ...],
                          state_names: tuple[str, ...], state_units: tuple[str, ...],
                          what: str) -> tuple[ArgumentInfo, ...]:
    """(z, r, dr_dz, x_trim) of a vehicle's steady-flight trim kernel."""
    return (
        ArgumentInfo("z", f"trim unknowns: {what}", unknown_names, unknown_units),
        ArgumentInfo("r", "steady-flight residual", residual_names, residual_units),
        ArgumentInfo("dr_dz", "Jacobian of the residual with respect to the unknowns", residual_names, (), unknown_names),
        ArgumentInfo("x_trim", "the state the residual was evaluated at (position and heading zero)",
                     state_names, state_units),
    )


def steady_trim_model(residual: Callable[[ca.SX, ca.SX, ca.SX], tuple[ca.SX, ca.SX]], unknowns: int,
                      parameters: int) -> Model:
    z, c = ca.SX.sym("z", unknowns), ca.SX.sym("c", len(trim.STEADY_CONDITION_NAMES))
    p = ca.SX.sym("p", parameters)
    r, x = residual(z, c, p)
    return Model(z, c, p, {"r": r, "dr_dz": ca.jacobian(r, z), "x_trim": x}, {"z": z, "c": c})


# --- a vehicle over a round Earth (earth_vehicle.py) -------------------------

# The round-Earth air data a force-and-moment kernel that reads nothing else
# takes (the DAVE-ML kinds', the NESC F-16's), and what it gives.
AIR_DATA_INPUT = ArgumentInfo(
    "x", "air-relative body velocity, body rates relative to the air, altitude, density, speed of sound",
    earth_vehicle.AIR_NAMES, earth_vehicle.AIR_UNITS,
)
FORCE_MOMENT_OUTPUT = ArgumentInfo(
    "y", "body-axis aerodynamic plus propulsive force and moment about the centre of mass",
    rigid_body.FORCE_MOMENT_NAMES, rigid_body.FORCE_MOMENT_UNITS,
)
WGS84_CONDITION = ArgumentInfo(
    "c", "flight condition: geodetic position, Earth-relative NED velocity, heading",
    earth_trim.CONDITION_NAMES, earth_trim.CONDITION_UNITS,
)


def round_earth_force_moment_model(vehicle: earth_vehicle.Adaptor) -> Callable[[], Model]:
    def model() -> Model:
        x = ca.SX.sym("x", len(earth_vehicle.AIR_NAMES))
        u = ca.SX.sym("u", len(vehicle.control_names))
        p = ca.SX.sym("p", vehicle.force_moment_parameters)
        if vehicle.reads_motion:
            s = ca.SX.sym("s", len(earth_vehicle.MOTION_NAMES) + vehicle.own_states)
            air = earth_vehicle.RoundEarthAir.from_vectors(x, s[0:6], s[6:])
        else:
            s, air = None, earth_vehicle.RoundEarthAir(x[0:3], x[3:6], x[6], x[7], x[8], None, None, ca.SX(0, 1))
        force, moment, own_rates = vehicle.force_moment(air, u, p)
        y = ca.vertcat(force, moment, own_rates)
        outputs = {"y": y, "dy_dx": ca.jacobian(y, x), "dy_du": ca.jacobian(y, u)}
        if s is None:
            return Model(x, u, p, outputs)
        return Model(x, u, p, {**outputs, "dy_ds": ca.jacobian(y, s)}, {"s": s})
    return model


def round_earth_trim_model(vehicle: earth_vehicle.Adaptor) -> Callable[[], Model]:
    def model() -> Model:
        roles = earth_vehicle.roles_of(vehicle)
        z = ca.SX.sym("z", 3 + vehicle.own_states)
        c, p = ca.SX.sym("c", len(earth_trim.CONDITION_NAMES)), ca.SX.sym("p", vehicle.trim_parameters)
        r, x = earth_vehicle.wgs84_trim(vehicle, roles, z, c, p)
        return Model(z, c, p, {"r": r, "dr_dz": ca.jacobian(r, z), "x_trim": x}, {"z": z, "c": c})
    return model


ROUND_EARTH_SOURCE = "derive/flightgen_derive/earth_vehicle.py"
ROUND_EARTH_AIR = ArgumentInfo(
    "x", "round-Earth air data: air-relative body velocity, body rates relative to the air, geodetic altitude, "
         "density, speed of sound", earth_vehicle.AIR_NAMES, earth_vehicle.AIR_UNITS,
)


def round_earth_arguments(vehicle: earth_vehicle.Adaptor, controls: ArgumentInfo,
                          parameters: ArgumentInfo) -> dict[str, ArgumentInfo]:
    """The arguments of a vehicle's round-Earth kernels, by name."""
    own = vehicle.own_state_names
    own_rates = tuple(f"{name}_dot" for name in own)
    y_names = (*rigid_body.FORCE_MOMENT_NAMES, *own_rates)
    s_names = (*earth_vehicle.MOTION_NAMES, *own)
    roles = earth_vehicle.roles_of(vehicle)
    unknowns = ("theta", roles["throttle"], roles["elevator"], *own)
    arguments = {
        "s": ArgumentInfo("s", "free air acceleration (the body-frame rate of the air-relative velocity without "
                               "aerodynamic or propulsive force), inertial body rates"
                               + (", the vehicle's own states" if own else ""),
                          s_names, (*earth_vehicle.MOTION_UNITS, *vehicle.own_state_units)),
        "u": controls,
        "p": parameters,
        "y": ArgumentInfo("y", "body-axis aerodynamic plus propulsive force and moment about the centre of mass"
                               + (", the rates of the vehicle's own states" if own else ""),
                          y_names, (*rigid_body.FORCE_MOMENT_UNITS, *vehicle.own_rate_units)),
        "dy_dx": ArgumentInfo("dy_dx", "Jacobian of y with respect to the air data", y_names, (),
                              earth_vehicle.AIR_NAMES),
        "dy_ds": ArgumentInfo("dy_ds", "Jacobian of y with respect to s", y_names, (), s_names),
        "dy_du": ArgumentInfo("dy_du", "Jacobian of y with respect to the controls", y_names, (),
                              controls.row_labels),
        "z": ArgumentInfo("z", "trim unknowns: pitch angle, throttle, elevator" + (", own states" if own else ""),
                          unknowns, ("rad", *(controls.row_units[controls.row_labels.index(n)] for n in unknowns[1:3]),
                                     *vehicle.own_state_units)),
        "r": ArgumentInfo("r", "steady-flight residual (dV/dt, dv_D/dt, q̇" + (", own states' rates)" if own else ")"),
                          (*earth_trim.RESIDUAL_NAMES, *own_rates), (*earth_trim.RESIDUAL_UNITS, *vehicle.own_rate_units)),
        "x_trim": ArgumentInfo("x_trim", "the state the residual was evaluated at (the 13 round-Earth states"
                                         + (", then the vehicle's own)" if own else ")"),
                               (*earth.STATE_NAMES, *own), (*earth.STATE_UNITS, *vehicle.own_state_units)),
    }
    arguments["dr_dz"] = ArgumentInfo("dr_dz", "Jacobian of the residual with respect to the unknowns",
                                      arguments["r"].row_labels, (), unknowns)
    return arguments


def wgs84_trim_kernel(vehicle: earth_vehicle.Adaptor, controls: ArgumentInfo, parameters: ArgumentInfo,
                      source: str = ROUND_EARTH_SOURCE) -> Kernel:
    """`<prefix>_wgs84_trim` of a vehicle kind."""
    a = round_earth_arguments(vehicle, controls, parameters)
    name, title = vehicle.prefix, vehicle.title
    rates, states = (", own states' rates", ", own states") if vehicle.own_states else ("", "")
    return Kernel(f"{name}_wgs84_trim",
               f"Residual (dV/dt, dv_D/dt, q̇{rates}) of the {title} in wings-level steady flight over WGS-84, its "
               f"Jacobian with respect to (θ, throttle, elevator{states}), and the state "
               "(derive/flightgen_derive/earth_trim.py).",
               source, (a["z"], WGS84_CONDITION, a["p"]), (a["r"], a["dr_dz"], a["x_trim"]),
               round_earth_trim_model(vehicle))


def earth_parameters_kernel(vehicle: earth_vehicle.Adaptor, source: str = ROUND_EARTH_SOURCE) -> Kernel:
    """`<prefix>_earth_parameters`: the round-Earth kernels' mass properties
    from the kind's trim parameters (a leading slice of its parameters), so
    a runner needs no kind's own arithmetic."""
    count = vehicle.trim_parameters

    def model() -> Model:
        p = ca.SX.sym("p", count)
        mass, inertia = vehicle.mass_inertia(p)
        i = inertia
        return Model(ca.SX(0, 1), ca.SX(0, 1), p,
                     {"p_earth": ca.vertcat(mass, i.ix, i.iy, i.iz, i.ixy, i.iyz, i.ixz)})

    inputs = ArgumentInfo("p", "the vehicle's parameters the round Earth reads (the first of its `_xdot` p)",
                          vehicle.parameter_names[:count], vehicle.parameter_units[:count])
    output = ArgumentInfo("p_earth", "mass and full inertia tensor: the earth_*_xdot kernels' p",
                          earth.PARAMETER_NAMES, earth.PARAMETER_UNITS)
    return Kernel(f"{vehicle.prefix}_earth_parameters",
                  f"The {vehicle.title}'s mass and inertia for the round-Earth equations (earth_*_xdot's p).",
                  source, (inputs,), (output,), model)
