"""An imported JSBSim aircraft as a project.Vehicle, so that
project.vehicle_kernels gives it the kernels of every vehicle.

- controls: the positions of the elevator (fcs/elevator-pos-rad), the
  aileron (fcs/left-aileron-pos-rad) and the rudder (fcs/rudder-pos-rad), in
  rad, and the throttle (0…1). The flight controls run at steady state with
  every command 0 (trims, flaps, speed brakes, spoilers; gear down) and
  those three positions forced to the controls (steady_fcs.py);
- parameters: each engine's maximum thrust (N; its law is in the model's
  "approximated" list), then mass (kg) and g (m/s²);
- what JSBSim has that the force and moment cannot take is approximated,
  and `approximations(model)` says so by name: α̇ = β̇ = 0, h/b from the
  altitude, aero/cl-squared closed algebraically, other states 0.
"""

from __future__ import annotations

import casadi as ca

from .. import project
from ..rigid_body import InertiaTensor
from . import aircraft, data, units
from .aircraft import AIR, Properties, force_and_moment, thrust
from .expressions import error
from .steady_fcs import SteadyFcs

ROLE_PROPERTIES = (("elevator", "fcs/elevator-pos-rad"), ("aileron", "fcs/left-aileron-pos-rad"),
                   ("rudder", "fcs/rudder-pos-rad"))
STANDARD_GRAVITY = units.STANDARD_GRAVITY


def vehicle_air(air: project.Air, metrics: dict) -> ca.SX:
    """The AIR vector (aircraft.AIR) from the project's air data."""
    span = metrics["bw-ft"] * units.FOOT
    height = air.altitude / span if span > 0 else ca.SX(0.0)
    return ca.vertcat(air.air_velocity, air.rates, air.altitude, air.density, air.speed_of_sound,
                      air.dynamic_pressure, air.airspeed / air.speed_of_sound, 0.0, 0.0, height, height)


def _states(model: dict, closures: dict[str, ca.SX]):
    def state(tree: dict) -> ca.SX:
        name = tree["property"]
        if aircraft.STATE_PATTERN.match(name):
            if name not in closures:
                closures[name] = ca.SX.sym(name)
            return closures[name]
        raise error(tree, "property", f"{name!r} is not a property the importer knows (docs/jsbsim.md)")
    return state


def force_moment(model: dict, air: ca.SX, controls: ca.SX, thrust_max: ca.SX) -> tuple[ca.SX, ca.SX]:
    """Aerodynamics (FCS at steady state, controls forced) and thrust, SI."""
    states: dict[str, ca.SX] = {}
    overrides = {prop: controls[k] for k, (_, prop) in enumerate(ROLE_PROPERTIES)}
    commands = {}
    for k in range(len(model["propulsion"]["engines"])):  # FGFCS: throttle-pos-norm = throttle-cmd-norm
        for name in ("fcs/throttle-cmd-norm", "fcs/throttle-pos-norm"):
            commands[f"{name}[{k}]"] = controls[3]
            if k == 0:
                commands[name] = controls[3]
    fcs = SteadyFcs(model, commands, overrides, _states(model, states))
    props = Properties(model, air, fcs.resolve)
    fcs.props = props
    force, moment = force_and_moment(model, props)
    force, moment = _close_states(model, props, force, moment, states)
    engines = model["propulsion"]["engines"]
    if engines:
        t_force, t_moment = thrust(model, controls[3] * thrust_max)
        force, moment = force + t_force, moment + t_moment
    return force, moment


def _close_states(model: dict, props: Properties, force: ca.SX, moment: ca.SX,
                  states: dict[str, ca.SX]) -> tuple[ca.SX, ca.SX]:
    """aero/cl-squared := (lift/(q̄ S))² where q̄ > 1 psf, the lift (JSBSim's
    vFw, the body force back in wind axes) taken with cl-squared 0: JSBSim
    uses the previous step's value, which in steady flight is this one as
    long as the lift does not depend on the drag (it does not, in the
    library). Every other state is 0."""
    values = {}
    if "aero/cl-squared" in states:
        alpha, beta = props.values["aero/alpha-rad"], props.values["aero/beta-rad"]
        wind = ca.mtimes(aircraft._wind_to_body(alpha, beta).T, force / units.POUND_FORCE)
        qs = props.values["aero/qbar-psf"] * model["metrics"]["properties"]["Sw-sqft"]
        lift_sq = ca.substitute(wind[2] / qs, states["aero/cl-squared"], ca.SX(0.0)) ** 2
        values["aero/cl-squared"] = ca.if_else(props.values["aero/qbar-psf"] > 1.0, lift_sq, 0.0)
    names = list(states)
    symbols = ca.vertcat(*states.values()) if names else ca.SX(0, 1)
    replacement = ca.vertcat(*[values.get(n, ca.SX(0.0)) for n in names]) if names else ca.SX(0, 1)
    return ca.substitute(force, symbols, replacement), ca.substitute(moment, symbols, replacement)


def approximations(model: dict) -> list[str]:
    """What the vehicle does differently from JSBSim (besides the model's own lists)."""
    a = aircraft.aerodynamics(model)
    found = ["aero/alphadot-rad_sec and aero/betadot-rad_sec are 0 (the force and moment take no accelerations)",
             "aero/h_b-mac-ft and aero/h_b-cg-ft are altitude / wingspan (ground at sea level; JSBSim adds the "
             "reference point's height over the CG)",
             "velocities/mach is |v_a| / speed of sound of the project's atmosphere; q̄ = ρ|v_a|²/2"]
    for name in a.states:
        found.append(f"{name}: " + ("(lift/(q̄ S))² of this same evaluation (JSBSim uses the previous step's)"
                                    if name == "aero/cl-squared" else "a JSBSim state, held at 0"))
    roles = dict(ROLE_PROPERTIES)
    for role, prop in roles.items():
        found.append(f"control {role!r} is {prop}: the flight controls from its command are bypassed")
    surfaces = tuple(prop.removeprefix("fcs/").removesuffix("-rad") for prop in roles.values())
    held = [p for p in a.positions if not any(p in (f"fcs/{s}-rad", f"fcs/{s}-deg", f"fcs/mag-{s}-rad")
                                              for s in surfaces)]
    if held:
        found.append(f"{', '.join(held)}: the flight controls' steady value with every command 0 "
                     "(trims, flaps, speed brakes, spoilers 0; gear down)")
    if not model["propulsion"]["engines"]:
        found.append("control 'throttle' has no effect: the aircraft has no engine")
    return found


def vehicle_of(model: dict) -> project.Vehicle:
    """The project.Vehicle of an imported model (a dict of reader.read / data.load)."""
    engines = model["propulsion"]["engines"]
    slug = data.slug(model["name"])
    controls = tuple(project.Control(role, "rad", role) for role, _ in ROLE_PROPERTIES) + (
        project.Control("throttle", "–", "throttle"),)
    source = f"derive/jsbsim/{slug}.json"
    parameters = tuple(project.Parameter(f"thrust_max_{e['index']}", "N", e["thrust_max_lbs"] * units.POUND_FORCE,
                                         f"{e['file']} ({model['source']['file']}, JSBSim {model['source']['jsbsim']})")
                       for e in engines)
    si = model["mass"]["si"]
    parameters += (project.Parameter("mass", "kg", si["mass"], f"{model['source']['file']}: weight after load"),
                   project.Parameter("g", "m/s²", STANDARD_GRAVITY, "standard gravity g0"))

    def fm(air: project.Air, u: ca.SX, p) -> tuple[ca.SX, ca.SX]:
        t_max = ca.vertcat(*[p[f"thrust_max_{e['index']}"] for e in engines]) if engines else ca.SX(0, 1)
        return force_moment(model, vehicle_air(air, model["metrics"]["properties"]), u, t_max)

    def mi(p) -> tuple[ca.SX, InertiaTensor]:
        return p["mass"], InertiaTensor(*(ca.SX(si[k]) for k in ("ix", "iy", "iz", "ixy", "iyz", "ixz")))

    return project.Vehicle(f"jsbsim-{slug}", f"JSBSim's {model['name']} ({model['title']})", source, controls,
                           parameters, fm, mi)


def vehicle(name: str) -> project.Vehicle:
    """The vehicle of derive/jsbsim/<name>.json (written by scripts/import-jsbsim)."""
    return vehicle_of(data.load(name))


__all__ = ["AIR", "vehicle", "vehicle_of", "approximations"]
