"""The NESC F-16 (NASA/TM-2015-218675, check cases 11-16) as a 6-DOF
aircraft: its DAVE-ML aerodynamics, propulsion and mass properties
(derive/daveml/nesc-f16/, docs/daveml.md) composed with the body-axis rigid
body on a flat Earth (`nesc_f16_*` kernels) and, through the same force and
moment, with the round-Earth equations of earth.py (`nesc_f16_force_moment`,
the `vehicle.nesc_f16` of core/src/simulate/earth/).

Facts (nasa/simupy-flight @ 70754e6: F16_package/README/README.html,
nesc_test_cases/F16_model.py, F16_control.dml):

- the aerodynamic moments are about the moment reference centre at 35 % MAC;
  the summed aero and propulsive force and moment are transferred to the
  centre of mass, whose position relative to that centre is
  F16_inertia.dml's bodyPositionOfCmWrtMrc (X forward, Y right, Z down):
  M_cm = M_mrc − r_cm/mrc × F;
- no engine state: thrust follows the power lever angle at once;
- with the stability augmentation and autopilot off, F16_control.dml maps
  the pilot's inputs to the surfaces linearly: elevator = −25° × stick
  (+aft), aileron = −21.5° × lateral stick, rudder = 0.008 aileron − 30° ×
  pedal, PLA = 100 % × throttle. The kernels take the surfaces and the
  throttle; `STICK_ELEVATOR_DEG` etc. are those gains for the callers.

Controls u (SI, the DAVE-ML files' signs): throttle (0…1, PLA/100 %),
elevator (rad, trailing edge down +), aileron (rad, + for left roll, as
F16_aero.dml), rudder (rad, trailing edge left +). The aerodynamic rates are
the body's rates relative to the air mass.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import casadi as ca

from . import atmosphere, earth_vehicle, rigid_body
from .daveml import manifest as daveml_manifest

CONTROL_NAMES: tuple[str, ...] = ("throttle", "elevator", "aileron", "rudder")
CONTROL_UNITS: tuple[str, ...] = ("0…1", "rad", "rad", "rad")
PARAMETERS: tuple[tuple[str, str], ...] = (("cg", "% MAC"), ("mass", "kg"), ("g", "m/s²"))
PARAMETER_NAMES: tuple[str, ...] = tuple(name for name, _ in PARAMETERS)
PARAMETER_UNITS: tuple[str, ...] = tuple(unit for _, unit in PARAMETERS)
# The force-and-moment kernel's air data, as the round-Earth outputs give them.
AIR_NAMES: tuple[str, ...] = earth_vehicle.AIR_NAMES
AIR_UNITS: tuple[str, ...] = earth_vehicle.AIR_UNITS
FORCE_MOMENT_PARAMETER_NAMES: tuple[str, ...] = ("cg",)
FORCE_MOMENT_PARAMETER_UNITS: tuple[str, ...] = ("% MAC",)
MASS_PROPERTY_NAMES: tuple[str, ...] = ("ix", "iy", "iz", "ixz", "ixy", "iyz", "mass", "dy_cg", "dz_cg", "dx_cg")

# F16_control.dml with SAS and autopilot off: degrees of surface per unit of
# pilot input (stick + aft, lateral stick + right wing down, pedal + nose right).
STICK_ELEVATOR_DEG = -25.0
LATERAL_STICK_AILERON_DEG = -21.5
PEDAL_RUDDER_DEG = -30.0
AILERON_RUDDER_INTERCONNECT = 0.008
PLA_PER_THROTTLE = 100.0  # %

MODEL = "nesc-f16"


@lru_cache(maxsize=None)
def _imported() -> dict[str, daveml_manifest.Imported]:
    manifest = next(m for m in daveml_manifest.manifests() if m.directory.name == MODEL)
    return {item.kernel: item for item in daveml_manifest.read(manifest)}


def dml(kernel: str, x: ca.SX) -> ca.SX:
    """The SI outputs of the imported file `kernel` (nesc_f16_aero, _prop,
    _inertia) at its SI inputs x: the same expressions as its own kernel."""
    item = _imported()[kernel]
    return item.model.si_outputs(x, item.outputs)


@dataclass(frozen=True)
class MassProperties:
    mass_dml: ca.SX               # kg, F16_inertia.dml's totalMass
    inertia: rigid_body.InertiaTensor
    cm_wrt_mrc: ca.SX             # m, body axes (X fwd, Y right, Z down)


def mass_properties(cg: ca.SX) -> MassProperties:
    """F16_inertia.dml at the centre of mass cg (% MAC)."""
    y = dml("nesc_f16_inertia", ca.vertcat(cg))
    ix, iy, iz, izx, ixy, iyz, mass, dy, dz, dx = (y[k] for k in range(10))
    return MassProperties(mass, rigid_body.InertiaTensor(ix, iy, iz, ixy, iyz, izx), ca.vertcat(dx, dy, dz))


def force_moment(air_velocity: ca.SX, rates: ca.SX, altitude: ca.SX, density: ca.SX,
                 speed_of_sound: ca.SX, u: ca.SX, cg: ca.SX) -> tuple[ca.SX, ca.SX]:
    """Body-axis aerodynamic plus propulsive force (N) and moment about the
    centre of mass (N·m): the one builder of both the flat and the round Earth."""
    ua, va, wa = air_velocity[0], air_velocity[1], air_velocity[2]
    speed = ca.sqrt(ua * ua + va * va + wa * wa)
    alpha, beta = ca.atan2(wa, ua), ca.asin(va / speed)
    throttle, elevator, aileron, rudder = u[0], u[1], u[2], u[3]
    aero = dml("nesc_f16_aero", ca.vertcat(speed, alpha, beta, rates, elevator, aileron, rudder))
    chord, span, area = aero[0], aero[1], aero[2]
    qbar_s = 0.5 * density * speed * speed * area
    aero_force = qbar_s * aero[3:6]
    aero_moment = qbar_s * ca.vertcat(span * aero[6], chord * aero[7], span * aero[8])
    prop = dml("nesc_f16_prop", ca.vertcat(PLA_PER_THROTTLE * throttle, altitude, speed / speed_of_sound))
    force = aero_force + prop[0:3]
    moment_mrc = aero_moment + prop[3:6]
    return force, moment_mrc - ca.cross(mass_properties(cg).cm_wrt_mrc, force)


def state_derivative(x: ca.SX, u: ca.SX, p: ca.SX) -> ca.SX:
    """ẋ (12, rigid_body.STATE_NAMES) on a flat Earth in still air, US 1976
    atmosphere at h = −z_d; p = (cg % MAC, mass kg, g m/s²)."""
    body = rigid_body.RigidBodyState.from_vector(x)
    cg, mass, g = p[0], p[1], p[2]
    altitude = -body.position[2]
    air = atmosphere.standard_atmosphere(altitude)
    force, moment = force_moment(body.velocity, body.angular_rate, altitude, air.density,
                                 air.speed_of_sound, u, cg)
    return rigid_body.state_derivative(x, force, moment, mass, g, mass_properties(cg).inertia)


def steady_residual(z: ca.SX, c: ca.SX, p: ca.SX, steady_body_state) -> tuple[ca.SX, ca.SX]:
    """z = (α, β, throttle, elevator, aileron, rudder); the residual
    r = (u̇ … ṙ) and the state, with `steady_body_state(α, β, c, g)` the
    general trim's construction of the state from (α, β) and c."""
    x = steady_body_state(z[0], z[1], c, p[2])
    xdot = state_derivative(x, z[2:6], p)
    return xdot[0:6], x


TRIM_UNKNOWN_NAMES: tuple[str, ...] = ("theta", "throttle", "elevator")
TRIM_UNKNOWN_UNITS: tuple[str, ...] = ("rad", "0…1", "rad")
TRIM_PARAMETERS: tuple[tuple[str, str], ...] = (("cg", "% MAC"), ("mass", "kg"))


def round_earth_force_moment(air: earth_vehicle.RoundEarthAir, u: ca.SX, p: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
    """Over a round Earth: the air data alone, p = (cg % MAC)."""
    force, moment = force_moment(air.air_velocity, air.rates, air.altitude, air.density, air.speed_of_sound,
                                 u, p[0])
    return force, moment, ca.SX(0, 1)


def round_earth_mass_inertia(p: ca.SX) -> tuple[ca.SX, rigid_body.InertiaTensor]:
    """p = (cg % MAC, mass kg): the mass given, F16_inertia.dml's inertia."""
    return p[1], mass_properties(p[0]).inertia


ROUND_EARTH = earth_vehicle.Adaptor(
    prefix="nesc_f16", title="NESC F-16", source="derive/flightgen_derive/nesc_f16.py",
    control_names=CONTROL_NAMES, control_units=CONTROL_UNITS,
    parameter_names=PARAMETER_NAMES, parameter_units=PARAMETER_UNITS,
    force_moment_parameters=len(FORCE_MOMENT_PARAMETER_NAMES), trim_parameters=len(TRIM_PARAMETERS),
    own_state_names=(), own_state_units=(), own_rate_units=(),
    reads_air_acceleration=False, reads_motion=False,
    force_moment=round_earth_force_moment, mass_inertia=round_earth_mass_inertia,
)
