"""flightgen-derive as your own tool: describe your vehicle with CasADi and
export its kernels for your own crate (derive/README.md, "As a user's tool").

A crate made by `flightgen new PATH --vehicle NAME` has a `derive/model.py`
that describes its vehicle with the classes here and ends with

    if __name__ == "__main__":
        project.main(vehicles=(VEHICLE,))

so that

    python derive/model.py --out ir --registry src/registry.rs [--check]

writes the vehicle's kernels as IR (`ir/*.json`, which flightgen-codegen
turns into Rust) and the crate's registry of vehicle kinds
(`src/registry.rs`, which invokes `flightgen::registry!`).

A vehicle (`Vehicle`) is its controls, its parameters and two functions of
CasADi SX: `force_moment(air, u, p)`, the body-axis force and the moment
about the centre of mass from the air data, and `mass_inertia(p)`. From
them `vehicle_kernels` builds what flightgen flies: the 12 body-axis states
of the rigid body (u v w p q r phi theta psi x_n y_e z_d, docs/conventions.md)
on a flat Earth in still air with the US 1976 atmosphere at h = −z_d, its
steady-flight trim, and the vehicle over a round Earth (WGS-84). These are
the kernels of the repository's DAVE-ML aircraft kinds, made by this same
code, so the Rust side instantiates a user's vehicle with their macros.

Any other CasADi SX function with names and units for its arguments is
exported with `function_kernel`. Nothing here reads a file of the
repository: the installed package is the whole tool.
"""

from __future__ import annotations

import argparse
import math
import re
import sys
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, fields
from pathlib import Path
from typing import NoReturn

import casadi as ca

from . import CASADI_VERSION, atmosphere, earth_vehicle, kernel, rigid_body, trim, writing
from .ir_export import ArgumentInfo
from .kernel import Kernel, Model
from .rigid_body import InertiaTensor

__all__ = [
    "Air", "Argument", "Control", "DescriptionError", "InertiaTensor", "Kernel", "Naming", "Parameter", "ROLES",
    "Vehicle", "function_kernel", "main", "registry_text", "run", "vehicle_kernels",
]

ROLES: tuple[str, ...] = ("elevator", "aileron", "rudder", "throttle")
# The parameters every vehicle has, last and in this order: the rigid body's
# (mass_inertia reads them; the force-and-moment kernel takes the ones before).
OWN_PARAMETERS: tuple[tuple[str, str], ...] = (("mass", "kg"), ("g", "m/s²"))
KIND_PATTERN = re.compile(r"[a-z][a-z0-9]*(?:-[a-z0-9]+)*\Z")
LABEL_PATTERN = re.compile(r"[A-Za-z_][A-Za-z0-9_.]*\Z")
KERNEL_NAME_PATTERN = re.compile(r"[a-z][a-z0-9_]*\Z")
DEFAULT_SOURCE = "derive/model.py"


class DescriptionError(ValueError):
    """A description flightgen cannot use; the message names the vehicle or
    kernel, the field and what is wrong with it."""


class MissingParameter(DescriptionError, KeyError):
    """A function of a vehicle read a parameter it is not given."""

    def __str__(self) -> str:
        return str(self.args[0])


# --- the description ---------------------------------------------------------

def _text(owner: str, field: str, value: object, one_line: bool = True) -> None:
    if not isinstance(value, str) or not value.strip():
        raise DescriptionError(f"{owner}: `{field}` must be a non-empty string, got {value!r}")
    if one_line and ("\n" in value or "\r" in value):
        raise DescriptionError(f"{owner}: `{field}` must be one line, got {value!r}")


def _label(owner: str, field: str, value: object) -> None:
    if not isinstance(value, str) or not LABEL_PATTERN.match(value):
        raise DescriptionError(f"{owner}: `{field}` {value!r} is not a label: a letter or '_', then letters, "
                               "digits, '_' or '.' (it names an entry of a kernel's array)")


@dataclass(frozen=True)
class Parameter:
    """A number of the vehicle that a model file may set (its `[parameters]`),
    in SI. It is an input of the kernels (their `p`), not a constant folded
    into them, so changing it needs no regeneration.

    - `name`: its label in the kernels, e.g. "CD0" (a letter or '_', then
      letters, digits, '_' or '.');
    - `unit`: as the IR writes units, in Unicode ("kg", "m/s²", "kg·m²",
      "–" for none);
    - `default`: its value where a model file is silent (finite);
    - `source`: where that value comes from, for people ("derive/model.py",
      "standard gravity g0", a report and its page)."""

    name: str
    unit: str
    default: float
    source: str

    def __post_init__(self) -> None:
        owner = f"Parameter {self.name!r}"
        _label(owner, "name", self.name)
        _text(owner, "unit", self.unit)
        _text(owner, "source", self.source)
        if isinstance(self.default, bool) or not isinstance(self.default, (int, float)) \
                or not math.isfinite(self.default):
            raise DescriptionError(f"{owner}: `default` must be a finite number, got {self.default!r}")
        object.__setattr__(self, "default", float(self.default))


@dataclass(frozen=True)
class Control:
    """An input of the vehicle that a pilot or controller sets: `name` (its
    label), `unit` ("rad", "–", …) and the `role` it plays, one of ROLES
    (elevator, aileron, rudder, throttle) or None. flightgen's trims and
    manoeuvres move controls by role, so each role is played by exactly one
    control."""

    name: str
    unit: str
    role: str | None = None

    def __post_init__(self) -> None:
        owner = f"Control {self.name!r}"
        _label(owner, "name", self.name)
        _text(owner, "unit", self.unit)
        if self.role is not None and self.role not in ROLES:
            raise DescriptionError(f"{owner}: `role` {self.role!r} is not one of {', '.join(ROLES)} (or None)")


@dataclass(frozen=True)
class Air:
    """What a vehicle's force and moment read: the air data, the same over a
    flat Earth (US 1976 at h = −z_d) and over a round one. Every field is SX.

    - `air_velocity`: (u_a, v_a, w_a), the velocity relative to the air, body
      axes, m/s (3 × 1);
    - `rates`: (p, q, r), the body's rates relative to the air, rad/s (3 × 1);
    - `altitude` m, `density` kg/m³, `speed_of_sound` m/s."""

    air_velocity: ca.SX
    rates: ca.SX
    altitude: ca.SX
    density: ca.SX
    speed_of_sound: ca.SX

    @property
    def airspeed(self) -> ca.SX:
        """True airspeed |v_a|, m/s."""
        u, v, w = self.air_velocity[0], self.air_velocity[1], self.air_velocity[2]
        return ca.sqrt(u * u + v * v + w * w)

    @property
    def alpha(self) -> ca.SX:
        """Angle of attack atan2(w_a, u_a), rad."""
        return ca.atan2(self.air_velocity[2], self.air_velocity[0])

    @property
    def beta(self) -> ca.SX:
        """Sideslip asin(v_a/|v_a|), rad, written with atan2 so that it is 0, not NaN, at rest."""
        u, v, w = self.air_velocity[0], self.air_velocity[1], self.air_velocity[2]
        return ca.atan2(v, ca.sqrt(u * u + w * w))

    @property
    def dynamic_pressure(self) -> ca.SX:
        """q̄ = ρ |v_a|² / 2, Pa."""
        u, v, w = self.air_velocity[0], self.air_velocity[1], self.air_velocity[2]
        return 0.5 * self.density * (u * u + v * v + w * w)


ForceMoment = Callable[[Air, ca.SX, Mapping[str, ca.SX]], tuple[ca.SX, ca.SX]]
MassInertia = Callable[[Mapping[str, ca.SX]], tuple[ca.SX, InertiaTensor]]


@dataclass(frozen=True)
class Vehicle:
    """A vehicle kind: what a model file with `kind = "<kind>"` flies.

    - `kind`: the model file's `kind`, lower case: letters, digits and '-'
      ("glider", "my-glider"); its kernels are named after it with '_' for
      '-' (`prefix`: my_glider_xdot, …);
    - `what`: what such a file holds, one line for messages and docs
      ("a small motor glider");
    - `source`: where the vehicle is described, e.g. "derive/model.py";
    - `controls`: the `Control`s, in the order of the kernels' u; each role
      played by exactly one;
    - `parameters`: the `Parameter`s, in the order of the kernels' p, ending
      with `mass` (kg) and `g` (m/s²), which the rigid body reads;
    - `force_moment(air, u, p)`: from the `Air`, the controls u (SX, in the
      order of `controls`) and p, a mapping of the name of every parameter
      before mass and g to its SX, the body-axis force (X, Y, Z) in N and the
      moment (L, M, N) about the centre of mass in N·m, each SX 3 × 1. Over
      a round Earth the force and moment kernel takes just those parameters,
      a leading slice of p, as a DAVE-ML aircraft's does;
    - `mass_inertia(p)`: from every parameter by name, (mass kg, an
      `InertiaTensor` in kg·m², Ixz = ∫ x z dm positive)."""

    kind: str
    what: str
    source: str
    controls: tuple[Control, ...]
    parameters: tuple[Parameter, ...]
    force_moment: ForceMoment
    mass_inertia: MassInertia

    def __post_init__(self) -> None:
        object.__setattr__(self, "controls", tuple(self.controls))
        object.__setattr__(self, "parameters", tuple(self.parameters))
        _check_vehicle_words(self)
        _check_controls(self)
        _check_parameters(self)
        for name in ("force_moment", "mass_inertia"):
            if not callable(getattr(self, name)):
                raise DescriptionError(f"{self.owner}: `{name}` must be a function, got {getattr(self, name)!r}")

    @property
    def owner(self) -> str:
        return f"Vehicle {self.kind!r}"

    @property
    def prefix(self) -> str:
        """Its kernels' prefix: the kind with '_' for '-'."""
        return self.kind.replace("-", "_")

    @property
    def control_names(self) -> tuple[str, ...]:
        return tuple(c.name for c in self.controls)

    @property
    def control_units(self) -> tuple[str, ...]:
        return tuple(c.unit for c in self.controls)

    @property
    def roles(self) -> dict[str, str]:
        """The control of each role, in the order of ROLES."""
        return {role: next(c.name for c in self.controls if c.role == role) for role in ROLES}

    @property
    def parameter_names(self) -> tuple[str, ...]:
        return tuple(q.name for q in self.parameters)

    @property
    def parameter_units(self) -> tuple[str, ...]:
        return tuple(q.unit for q in self.parameters)

    @property
    def force_moment_parameters(self) -> int:
        """How many parameters the force and moment take: all but mass and g."""
        return len(self.parameters) - len(OWN_PARAMETERS)


def _check_vehicle_words(v: Vehicle) -> None:
    if not isinstance(v.kind, str) or not KIND_PATTERN.match(v.kind):
        raise DescriptionError(f"Vehicle {v.kind!r}: `kind` must be lower case letters, digits and '-', starting "
                               "with a letter, without a '-' at either end or two in a row (e.g. 'my-glider')")
    _text(v.owner, "what", v.what)
    _text(v.owner, "source", v.source)


def _check_controls(v: Vehicle) -> None:
    if not v.controls or not all(isinstance(c, Control) for c in v.controls):
        raise DescriptionError(f"{v.owner}: `controls` must be a non-empty sequence of Control, got {v.controls!r}")
    _check_unique(v, "controls", v.control_names)
    for role in ROLES:
        players = [c.name for c in v.controls if c.role == role]
        if not players:
            raise DescriptionError(f"{v.owner}: `controls`: no control plays the role {role!r}; every role of "
                                   f"{', '.join(ROLES)} is played by exactly one (Control(..., role={role!r}))")
        if len(players) > 1:
            raise DescriptionError(f"{v.owner}: `controls`: the role {role!r} is played by "
                                   f"{' and '.join(map(repr, players))}; it must be played by exactly one")


def _check_unique(v: Vehicle, field: str, names: tuple[str, ...]) -> None:
    repeated = sorted({name for name in names if names.count(name) > 1})
    if repeated:
        raise DescriptionError(f"{v.owner}: `{field}`: {', '.join(map(repr, repeated))} given more than once")


def _check_parameters(v: Vehicle) -> None:
    if not all(isinstance(q, Parameter) for q in v.parameters):
        raise DescriptionError(f"{v.owner}: `parameters` must be a sequence of Parameter, got {v.parameters!r}")
    names = v.parameter_names
    _check_unique(v, "parameters", names)
    for name, unit in OWN_PARAMETERS:
        if name not in names:
            raise DescriptionError(f"{v.owner}: `parameters` has no {name!r} ({unit}): the rigid body needs it; "
                                   f"add Parameter({name!r}, {unit!r}, <value>, <source>)")
        q = v.parameters[names.index(name)]
        if q.unit != unit:
            raise DescriptionError(f"{v.owner}: parameter {name!r} must be in {unit!r}, not {q.unit!r}")
        if q.default <= 0.0:
            raise DescriptionError(f"{v.owner}: parameter {name!r}: `default` must be positive, got {q.default!r}")
    if names[-2:] != tuple(n for n, _ in OWN_PARAMETERS):
        raise DescriptionError(f"{v.owner}: `parameters` must end with 'mass' then 'g' (they are in the order "
                               f"{', '.join(names)}): the force and moment take the parameters before them")


# --- the kernels of a vehicle ------------------------------------------------

@dataclass(frozen=True)
class Naming:
    """The names and words of a vehicle's kernels (their IR's `name`, `doc`
    and `source`): `Naming.of(vehicle)` by default; the repository's DAVE-ML
    kinds keep their own (daveml_aircraft.py).

    - `prefix`: of the kernels' names;
    - `title`: the vehicle in the flat-Earth kernels' docs ("State
      derivative of <title> on a flat Earth, …");
    - `earth_title`: in the round-Earth ones ("… of the <earth_title> in
      wings-level steady flight …", "The <earth_title>'s mass …");
    - `source`: of the kernels but the force and moment's;
    - `controls`, `parameters`: the docs of u and p;
    - `force_moment`, `force_moment_source`, `force_moment_controls`,
      `force_moment_parameters`: the doc and source of `<prefix>_force_moment`
      and the docs of its u and p."""

    prefix: str
    title: str
    earth_title: str
    source: str
    controls: str
    parameters: str
    force_moment: str
    force_moment_source: str
    force_moment_controls: str
    force_moment_parameters: str

    @staticmethod
    def of(vehicle: Vehicle) -> "Naming":
        controls = f"controls: {', '.join(vehicle.control_names)}"
        own = vehicle.parameter_names[:vehicle.force_moment_parameters]
        return Naming(
            prefix=vehicle.prefix, title=f"{vehicle.what} ({vehicle.source})", earth_title=f"{vehicle.kind} vehicle",
            source=vehicle.source, controls=controls,
            parameters=f"parameters a model file may set: {', '.join(vehicle.parameter_names)}",
            force_moment=f"Body-axis force and moment about the centre of mass of {vehicle.what} from air data "
                         "(the vehicle over a round Earth).",
            force_moment_source=vehicle.source, force_moment_controls=controls,
            force_moment_parameters="the parameters of the force and moment (the first of the `_xdot` p): "
                                    + (", ".join(own) or "none"),
        )


class _Parameters(Mapping[str, ca.SX]):
    """The parameters a vehicle's function is given, by name; reading any
    other is an error naming it."""

    def __init__(self, vehicle: Vehicle, p: ca.SX, count: int, reader: str) -> None:
        self._values = {name: p[k] for k, name in enumerate(vehicle.parameter_names[:count])}
        self._vehicle, self._reader = vehicle, reader

    def __getitem__(self, name: str) -> ca.SX:
        if name not in self._values:
            given = ", ".join(self._values) or "none"
            raise MissingParameter(f"{self._vehicle.owner}: `{self._reader}` reads the parameter {name!r}, which it "
                                   f"is not given (it is given {given}; `force_moment` gets every parameter but "
                                   "mass and g, `mass_inertia` all of them)")
        return self._values[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._values)

    def __len__(self) -> int:
        return len(self._values)


def _column(vehicle: Vehicle, reader: str, what: str, value: object, rows: int) -> ca.SX:
    if isinstance(value, (list, tuple)):
        value = ca.vertcat(*value)
    if not isinstance(value, ca.SX):
        try:
            value = ca.SX(value)
        except (NotImplementedError, TypeError, RuntimeError) as error:
            raise DescriptionError(
                f"{vehicle.owner}: `{reader}` returned a {what} that is not SX: {value!r}") from error
    if value.shape != (rows, 1):
        raise DescriptionError(f"{vehicle.owner}: `{reader}` returned a {what} of shape {value.shape[0]} × "
                               f"{value.shape[1]}; expected {rows} × 1")
    return value


def _force_and_moment(vehicle: Vehicle, air: Air, u: ca.SX, p: ca.SX) -> tuple[ca.SX, ca.SX]:
    """The vehicle's force and moment, checked: each SX 3 × 1."""
    result = vehicle.force_moment(air, u, _Parameters(vehicle, p, vehicle.force_moment_parameters, "force_moment"))
    if not isinstance(result, tuple) or len(result) != 2:
        raise DescriptionError(f"{vehicle.owner}: `force_moment` must return (force, moment), got {result!r}")
    force, moment = result
    return (_column(vehicle, "force_moment", "force (X, Y, Z N)", force, 3),
            _column(vehicle, "force_moment", "moment (L, M, N N·m)", moment, 3))


def _mass_and_inertia(vehicle: Vehicle, p: ca.SX) -> tuple[ca.SX, InertiaTensor]:
    """The vehicle's mass and inertia, checked: SX 1 × 1 and an InertiaTensor."""
    result = vehicle.mass_inertia(_Parameters(vehicle, p, len(vehicle.parameters), "mass_inertia"))
    if not isinstance(result, tuple) or len(result) != 2 or not isinstance(result[1], InertiaTensor):
        raise DescriptionError(f"{vehicle.owner}: `mass_inertia` must return (mass, InertiaTensor), got {result!r}")
    mass, inertia = result
    values = {f.name: getattr(inertia, f.name) for f in fields(inertia)}
    values = {name: v if isinstance(v, ca.SX) else _column(vehicle, "mass_inertia", f"inertia {name}", v, 1)
              for name, v in values.items()}
    return _column(vehicle, "mass_inertia", "mass", mass, 1), InertiaTensor(**values)


def flat_earth_state_derivative(vehicle: Vehicle, x: ca.SX, u: ca.SX, p: ca.SX) -> ca.SX:
    """ẋ (12, rigid_body.STATE_NAMES) on a flat Earth in still air, the US
    1976 atmosphere at h = −z_d; g is p's last entry."""
    body = rigid_body.RigidBodyState.from_vector(x)
    altitude = -body.position[2]
    air = atmosphere.standard_atmosphere(altitude)
    force, moment = _force_and_moment(
        vehicle, Air(body.velocity, body.angular_rate, altitude, air.density, air.speed_of_sound), u, p)
    mass, inertia = _mass_and_inertia(vehicle, p)
    return rigid_body.state_derivative(x, force, moment, mass, p[len(vehicle.parameters) - 1], inertia)


def round_earth_adaptor(vehicle: Vehicle, naming: Naming) -> earth_vehicle.Adaptor:
    """How the vehicle meets the round Earth: its force and moment from the
    air data alone (no states of its own), its mass and inertia."""
    def force_moment(air: earth_vehicle.RoundEarthAir, u: ca.SX, p: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
        data = Air(air.air_velocity, air.rates, air.altitude, air.density, air.speed_of_sound)
        return (*_force_and_moment(vehicle, data, u, p), ca.SX(0, 1))

    return earth_vehicle.Adaptor(
        prefix=naming.prefix, title=naming.earth_title, source=naming.source,
        control_names=vehicle.control_names, control_units=vehicle.control_units,
        parameter_names=vehicle.parameter_names, parameter_units=vehicle.parameter_units,
        force_moment_parameters=vehicle.force_moment_parameters, trim_parameters=len(vehicle.parameters),
        own_state_names=(), own_state_units=(), own_rate_units=(),
        reads_air_acceleration=False, reads_motion=False,
        force_moment=force_moment, mass_inertia=lambda p: _mass_and_inertia(vehicle, p),
        roles=tuple(vehicle.roles.items()),
    )


def _flat_earth_kernels(vehicle: Vehicle, n: Naming, controls: ArgumentInfo,
                        parameters: ArgumentInfo) -> tuple[Kernel, ...]:
    """`<prefix>_xdot`, `_fused` and `_trim_steady`."""
    inputs = (kernel.STATE, controls, parameters)
    nu, np_ = len(vehicle.controls), len(vehicle.parameters)

    def model() -> Model:
        x, u, p = ca.SX.sym("x", len(rigid_body.STATE_NAMES)), ca.SX.sym("u", nu), ca.SX.sym("p", np_)
        return kernel.with_jacobians(x, u, p, flat_earth_state_derivative(vehicle, x, u, p))

    def residual(z: ca.SX, c: ca.SX, p: ca.SX) -> tuple[ca.SX, ca.SX]:
        x = trim.steady_body_state(z[0], z[1], c, p[np_ - 1])
        return flat_earth_state_derivative(vehicle, x, z[2:], p)[0:6], x

    def steady() -> Model:
        return kernel.steady_trim_model(residual, 2 + nu, np_)

    unknowns, r, jacobian, state = kernel.steady_trim_arguments(
        ("alpha", "beta", *vehicle.control_names), ("rad", "rad", *vehicle.control_units),
        trim.STEADY_RESIDUAL_NAMES, trim.STEADY_RESIDUAL_UNITS, rigid_body.STATE_NAMES, rigid_body.STATE_UNITS,
        "angle of attack, sideslip, the controls")
    return (
        Kernel(f"{n.prefix}_xdot", f"State derivative of {n.title} on a flat Earth, US 1976 air.",
               n.source, inputs, (kernel.XDOT,), model),
        Kernel(f"{n.prefix}_fused", f"State derivative and both Jacobians of {n.title} in one pass.",
               n.source, inputs, (kernel.XDOT, kernel.DXDOT_DX, kernel.dxdot_du(vehicle.control_names)), model),
        Kernel(f"{n.prefix}_trim_steady",
               f"Steady-flight residual (u̇, v̇, ẇ, ṗ, q̇, ṙ) of {n.title} climbing, turning or pulling up "
               "(Stevens & Lewis 3.6 constraints) and its Jacobian with respect to (α, β, the controls).",
               n.source, (unknowns, kernel.STEADY_CONDITION, parameters), (r, jacobian, state), steady),
    )


def force_moment_kernel(vehicle: Vehicle, naming: Naming, adaptor: earth_vehicle.Adaptor) -> Kernel:
    """`<prefix>_force_moment(x = air data, u, p = the leading parameters) → y`."""
    count = vehicle.force_moment_parameters
    inputs = (kernel.AIR_DATA_INPUT,
              ArgumentInfo("u", naming.force_moment_controls, vehicle.control_names, vehicle.control_units),
              ArgumentInfo("p", naming.force_moment_parameters, vehicle.parameter_names[:count],
                           vehicle.parameter_units[:count]))
    return Kernel(f"{naming.prefix}_force_moment", naming.force_moment, naming.force_moment_source, inputs,
                  (kernel.FORCE_MOMENT_OUTPUT,), kernel.round_earth_force_moment_model(adaptor))


def force_moment_jacobian_kernel(vehicle: Vehicle, naming: Naming, adaptor: earth_vehicle.Adaptor) -> Kernel:
    """`<prefix>_force_moment_jacobian(x, u, p) → (dy_dx, dy_du)`: the
    force and moment's Jacobians, which a closed loop's linearization
    chains through (docs/cli.md, "Closed-loop linearization")."""
    force = force_moment_kernel(vehicle, naming, adaptor)
    controls = force.inputs[1]
    a = kernel.round_earth_arguments(adaptor, controls, force.inputs[2])
    return Kernel(f"{naming.prefix}_force_moment_jacobian",
                  f"Jacobians of the force and moment of {vehicle.what} with respect to the air data and the controls.",
                  naming.force_moment_source, force.inputs, (a["dy_dx"], a["dy_du"]), force.model)


def vehicle_kernels(vehicle: Vehicle, naming: Naming | None = None) -> tuple[Kernel, ...]:
    """The kernels flightgen flies a vehicle with, in this order:

    - `<prefix>_xdot(x, u, p) → xdot` and `<prefix>_fused(x, u, p) → (xdot,
      dxdot_dx, dxdot_du)`: the 12 body-axis states on a flat Earth;
    - `<prefix>_trim_steady(z, c, p) → (r, dr_dz, x_trim)`: steady flight
      (level, climbing, turning, pulling up), unknowns (α, β, the controls),
      c = (V, h, γ, ψ̇, q_pull);
    - over a round Earth: `<prefix>_force_moment(x = air data, u, p) → y`
      (p: the parameters before mass and g), its Jacobians
      `<prefix>_force_moment_jacobian(x, u, p) → (dy_dx, dy_du)`,
      `<prefix>_wgs84_trim(z, c, p)`
      (wings-level, z = (θ, throttle, elevator)) and
      `<prefix>_earth_parameters(p) → p_earth` (mass and inertia)."""
    n = naming or Naming.of(vehicle)
    controls = ArgumentInfo("u", n.controls, vehicle.control_names, vehicle.control_units)
    parameters = ArgumentInfo("p", n.parameters, vehicle.parameter_names, vehicle.parameter_units)
    adaptor = round_earth_adaptor(vehicle, n)
    return (
        *_flat_earth_kernels(vehicle, n, controls, parameters),
        force_moment_kernel(vehicle, n, adaptor),
        force_moment_jacobian_kernel(vehicle, n, adaptor),
        kernel.wgs84_trim_kernel(adaptor, controls, parameters, n.source),
        kernel.earth_parameters_kernel(adaptor, n.source),
    )


# --- any other function ------------------------------------------------------

@dataclass(frozen=True)
class Argument:
    """An input or output of a `function_kernel`: its `name` (the CasADi
    function's), a label for each row and, for a column, a unit for each
    row; a matrix (a Jacobian) may have `col_labels` and no units (each of
    its entries has its own). `doc` says what it is, for people."""

    name: str
    labels: tuple[str, ...]
    units: tuple[str, ...] = ()
    doc: str = ""
    col_labels: tuple[str, ...] = ()

    @staticmethod
    def of(value: "Argument | Sequence") -> "Argument":
        """An Argument, or a tuple (name, labels, units[, doc])."""
        if isinstance(value, Argument):
            return value
        if not isinstance(value, (tuple, list)) or len(value) not in (3, 4):
            raise DescriptionError(f"an argument must be an Argument or (name, labels, units[, doc]), got {value!r}")
        name, labels, units, *doc = value
        return Argument(name, tuple(labels), tuple(units), *doc)

    def info(self, owner: str, sparsity: ca.Sparsity) -> ArgumentInfo:
        """Its IR description, checked against the function's argument."""
        nrow, ncol = sparsity.size1(), sparsity.size2()
        where = f"{owner}: argument {self.name!r} ({nrow} × {ncol})"
        for label in (*self.labels, *self.col_labels):
            _label(where, "labels", label)
        if len(self.labels) != nrow:
            raise DescriptionError(f"{where}: {len(self.labels)} labels, expected one per row ({nrow})")
        if len(self.units) != nrow and (ncol == 1 or self.units):
            raise DescriptionError(f"{where}: {len(self.units)} units, expected one per row ({nrow})")
        for unit in self.units:
            _text(where, "units", unit)
        if self.col_labels and len(self.col_labels) != ncol:
            raise DescriptionError(f"{where}: {len(self.col_labels)} col_labels, expected 0 or {ncol}")
        return ArgumentInfo(self.name, self.doc, tuple(self.labels), tuple(self.units), tuple(self.col_labels))


def _sx_function(name: str, function: ca.Function) -> ca.Function:
    if not isinstance(function, ca.Function):
        raise DescriptionError(f"kernel {name!r}: `function` must be a casadi.Function, got {function!r}")
    if function.is_a("SXFunction"):
        return function
    try:
        return function.expand()
    except RuntimeError as error:
        raise DescriptionError(f"kernel {name!r}: `function` is a {function.class_name()} that does not expand "
                               f"to SX: {error}") from error


def function_kernel(name: str, doc: str, function: ca.Function, inputs: Sequence, outputs: Sequence,
                    source: str = DEFAULT_SOURCE) -> Kernel:
    """Any CasADi function of SX as a kernel `name` (lower case, digits and
    '_'): `inputs` and `outputs` describe each of its arguments in order,
    as `Argument`s or tuples (name, labels, units[, doc]), with the
    function's names. An MX function is expanded to SX. Its Jacobians are
    yours to add as outputs (casadi.jacobian keeps their sparsity)."""
    if not isinstance(name, str) or not KERNEL_NAME_PATTERN.match(name):
        raise DescriptionError(f"kernel {name!r}: the name must be lower case letters, digits and '_', starting with "
                               "a letter (it is a Rust module and function)")
    _text(f"kernel {name!r}", "doc", doc)
    _text(f"kernel {name!r}", "source", source)
    f = _sx_function(name, function)
    described = {"input": [Argument.of(a) for a in inputs], "output": [Argument.of(a) for a in outputs]}
    actual = {"input": [f.name_in(i) for i in range(f.n_in())], "output": [f.name_out(i) for i in range(f.n_out())]}
    for side in ("input", "output"):
        names = [a.name for a in described[side]]
        if names != actual[side]:
            raise DescriptionError(f"kernel {name!r}: {side}s described as {names}, the function's are {actual[side]}")
    owner = f"kernel {name!r}"
    input_infos = tuple(a.info(owner, f.sparsity_in(i)) for i, a in enumerate(described["input"]))
    output_infos = tuple(a.info(owner, f.sparsity_out(i)) for i, a in enumerate(described["output"]))

    def model() -> Model:
        symbols = f.sx_in()
        values = f.call(symbols)
        empty = ca.SX(0, 1)
        return Model(empty, empty, empty, dict(zip(actual["output"], values)), dict(zip(actual["input"], symbols)))

    return Kernel(name, doc, source, input_infos, output_infos, model)


# --- the registry of the crate's vehicle kinds --------------------------------

REGISTRY_KERNELS: tuple[str, ...] = ("xdot", "fused", "trim_steady", "force_moment", "force_moment_jacobian",
                                     "wgs84_trim", "earth_parameters")


def rust_string(text: str) -> str:
    """A Rust string literal of `text`."""
    escapes = {"\\": "\\\\", '"': '\\"', "\n": "\\n", "\r": "\\r", "\t": "\\t", "\0": "\\0"}
    return '"' + "".join(escapes.get(ch, ch if ch.isprintable() else f"\\u{{{ord(ch):x}}}") for ch in text) + '"'


def camel(kind: str) -> str:
    """The kind in CamelCase ("my-glider" → "MyGlider"): its Rust type names."""
    return "".join(part[:1].upper() + part[1:] for part in kind.split("-"))


def _registry_block(v: Vehicle) -> list[str]:
    name = camel(v.kind)
    what = v.what if v.what.endswith(".") else f"{v.what}."
    return [
        f"    /// `kind = {rust_string(v.kind)}`: {what}",
        f"    {name} {{",
        f"        kind: {rust_string(v.kind)},",
        f"        what: {rust_string(v.what)},",
        f"        vehicle: {name}Vehicle,",
        f"        model: {name}Model,",
        f"        source: {rust_string(v.source)},",
        "        kernels: {",
        *(f"            {k}: {v.prefix}_{k}," for k in REGISTRY_KERNELS),
        "        },",
        f"        roles: [{', '.join(rust_string(v.roles[role]) for role in ROLES)}],",
        f"        defaults: [{', '.join(repr(q.default) for q in v.parameters)}],",
        f"        default_sources: [{', '.join(rust_string(q.source) for q in v.parameters)}],",
        "    }",
    ]


def registry_text(vehicles: Sequence[Vehicle], script: str) -> str:
    """The Rust source of the crate's registry of vehicle kinds: one block of
    `flightgen::registry!` per vehicle, in order; `script` is the model's
    path in the project (derive/model.py). The floats are Python's repr, so
    they are the very doubles of the defaults."""
    blocks = [_registry_block(v) for v in vehicles]
    body = [line for k, block in enumerate(blocks) for line in ([""] if k else []) + block]
    header = [
        f"// @generated by flightgen-derive from {script} (scripts/regen) — do not edit.",
        f"//! The vehicle kinds of this crate ({script}): what",
        "//! `flightgen_cli::run` and `flightgen::vehicle::Registry` load a model file's `kind` from.",
        "",
        "flightgen::registry! {",
    ]
    return "\n".join([*header, *body, "}"]) + "\n"


def script_path(vehicles: Sequence[Vehicle]) -> str:
    """The running script relative to its project (the nearest directory
    above it with a Cargo.toml), else the first vehicle's source."""
    main_module = sys.modules.get("__main__")
    file = getattr(main_module, "__file__", None)
    if file and getattr(main_module, "__spec__", None) is None:  # a script, not `python -m`
        path = Path(file).resolve()
        for root in path.parents:
            if (root / "Cargo.toml").is_file():
                return path.relative_to(root).as_posix()
    return vehicles[0].source if vehicles else DEFAULT_SOURCE


# --- the command line --------------------------------------------------------

def _arguments(argv: Sequence[str], program: str, vehicles: Sequence[Vehicle]) -> argparse.Namespace:
    parser = writing.OneLineArgumentParser(
        prog=program, program=program,
        description="Write the kernels of this project's vehicles as IR and its registry of vehicle kinds.")
    parser.add_argument("--out", metavar="DIR", help="directory of the IR files, e.g. ir")
    parser.add_argument("--registry", metavar="FILE", help="the Rust registry of the vehicle kinds, e.g. "
                                                           "src/registry.rs")
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 naming every file that would "
                                                             "change")
    parser.add_argument("--list", action="store_true", help="list the kernels and exit")
    arguments = parser.parse_args(argv)
    if not arguments.list and arguments.out is None:
        parser.error("--out DIR is required")
    if not arguments.list and vehicles and arguments.registry is None:
        parser.error("--registry FILE is required (the crate's registry of its vehicle kinds)")
    if arguments.registry is not None and not vehicles:
        parser.error("--registry FILE: there is no vehicle to register (main(vehicles=...) is empty)")
    return arguments


def _all_kernels(program: str, vehicles: Sequence[Vehicle], kernels: Sequence[Kernel]) -> list[Kernel] | None:
    if not all(isinstance(v, Vehicle) for v in vehicles) or not all(isinstance(k, Kernel) for k in kernels):
        print(f"{program}: error: `vehicles` must be Vehicles and `kernels` Kernels", file=sys.stderr)
        return None
    found = [k for v in vehicles for k in vehicle_kernels(v)] + list(kernels)
    names = [k.name for k in found]
    repeated = sorted({name for name in names if names.count(name) > 1})
    if repeated:
        print(f"{program}: error: more than one kernel is named {', '.join(map(repr, repeated))}", file=sys.stderr)
        return None
    return found


def run(vehicles: Sequence[Vehicle] = (), kernels: Sequence[Kernel] = (), argv: Sequence[str] | None = None,
        script: str | None = None) -> int:
    """The command line of `main`, returning its exit code instead of
    exiting: 0 success, 1 `--check` found differences or a kernel failed to
    export (nothing written), 2 usage error or wrong casadi version.
    `script` overrides the model's path that the registry names."""
    script = script or script_path(vehicles)
    program = f"python {script}"
    try:
        arguments = _arguments(sys.argv[1:] if argv is None else list(argv), program, vehicles)
    except SystemExit as stop:  # a usage error (2), or --help (0)
        return int(stop.code or 0)
    if ca.__version__ != CASADI_VERSION:
        print(f"{program}: error: casadi {ca.__version__} found, {CASADI_VERSION} required "
              f"(flightgen-derive pins casadi=={CASADI_VERSION})", file=sys.stderr)
        return writing.EXIT_USAGE
    selected = _all_kernels(program, vehicles, kernels)
    if selected is None:
        return writing.EXIT_USAGE
    if arguments.list:
        for k in selected:
            print(f"{k.name}: {k.doc}")
        return 0
    exported = writing.export_all(selected, program)
    if exported is None:
        return writing.EXIT_DIFFERENT
    out = Path(arguments.out)
    if out.exists() and not out.is_dir():
        print(f"{program}: error: --out {out} is not a directory", file=sys.stderr)
        return writing.EXIT_USAGE
    changed, stale = writing.ir_changes(out, exported, full=True)
    writing.report(exported, changed, arguments.check)
    if arguments.registry is not None:
        path, text = Path(arguments.registry), registry_text(vehicles, script)
        differs = writing.read_or_none(path) != text
        state = ("would change" if arguments.check else "written") if differs else "unchanged"
        print(f"registry of {len(vehicles)} vehicle kind(s): {state}")
        changed += [(path, text)] if differs else []
    return writing.apply(changed, stale, arguments.check)


def main(vehicles: Sequence[Vehicle] = (), kernels: Sequence[Kernel] = (),
         argv: Sequence[str] | None = None) -> NoReturn:
    """The command line a project's `derive/model.py` ends with:

        python derive/model.py --out DIR --registry FILE [--check] [--list]

    writes the IR of every kernel of `vehicles` (vehicle_kernels, in order)
    and of `kernels` (function_kernel) into DIR, each file atomically and
    only if it changes, removing the `*.json` of DIR that no kernel
    produces, and the registry of the vehicle kinds into FILE; nothing is
    written unless every kernel exported. `--check` writes nothing and
    exits 1 naming each file that would change. Exits with `run`'s code."""
    raise SystemExit(run(vehicles, kernels, argv))
