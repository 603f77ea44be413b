"""An imported JSBSim aircraft as a vehicle kind of the project: its
`[[kind]]` in derive/vehicles.toml (`jsbsim = "<slug>"`, from which
scripts/regen generates its kernels and registry entry) and its aircraft
file core/aircraft/jsbsim-<slug>.toml (docs/jsbsim.md, "As a vehicle").

The aircraft file is data the import derives by rule, not by hand: the
control travel is the range of the flight-control component that writes
each role's surface position, the α range the span of the aerodynamic
tables' α breakpoints (JSBSim clamps beyond it), and the default condition
the one of the aircraft's engine kind (DEFAULT_CONDITIONS).
"""

from __future__ import annotations

import math
from pathlib import Path

from . import data, trims
from .errors import JsbsimError
from .vehicle import ROLE_PROPERTIES

REPOSITORY = Path(__file__).resolve().parents[3]
VEHICLES = REPOSITORY / "derive" / "vehicles.toml"
AIRCRAFT = REPOSITORY / "core" / "aircraft"
KNOT = 1852.0 / 3600.0   # m/s
FOOT = 0.3048            # m

# (altitude m, true airspeed m/s) by the engine kind of the first engine:
# a cruise-climb condition of a jet transport or fighter, a light
# aircraft's cruise.
DEFAULT_CONDITIONS = {
    "turbine_engine": (10_000 * FOOT, 250 * KNOT),
    "piston_engine": (1000.0, 50.0),
}


def why_not_a_kind(model: dict) -> str | None:
    """Why an imported aircraft cannot be a vehicle kind yet, if it cannot."""
    engines = model["propulsion"]["engines"]
    if not engines:
        return ("it has no engine, and the steady trim solves for the throttle "
                "(a glide angle is not one of its unknowns yet)")
    if not any(engine["thrust_max_lbs"] > 0 for engine in engines):
        return ("the import's thrust law gives its engines no thrust (docs/jsbsim.md, "
                "\"approximated\"), so it has no trim")
    return None


def slugs() -> tuple[str, ...]:
    """The imported aircraft (`jsbsim = "<slug>"`) of every kind of
    derive/vehicles.toml that names one, in file order."""
    import tomllib
    with VEHICLES.open("rb") as handle:
        kinds = tomllib.load(handle).get("kind", [])
    return tuple(kind["jsbsim"] for kind in kinds if "jsbsim" in kind)


def vehicles() -> tuple:
    """The project.Vehicle of each of them."""
    from .vehicle import vehicle
    return tuple(vehicle(slug) for slug in slugs())


def kind_name(model: dict) -> str:
    return f"jsbsim-{data.slug(model['name'])}"


def travel(model: dict, position: str) -> tuple[float, float]:
    """The range of the component that writes `position` (rad), or its
    degree twin (JSBSim derives one from the other)."""
    degrees = position.removesuffix("-rad") + "-deg"
    for component in model["flight_control"]["components"]:
        outputs = component.get("outputs", [])
        if component.get("range") and (position in outputs or degrees in outputs):
            # An aerosurface_scale's output is its range times its gain.
            gain = (component.get("gain") or {"value": 1.0}).get("value")
            if not isinstance(gain, (int, float)):
                file, line = component["at"].rsplit(":", 1)
                raise JsbsimError(file, int(line), component["type"],
                                  f"the travel of {position} has a gain that is not a number")
            scale = gain * (1.0 if position in outputs else math.pi / 180)
            low, high = sorted(float(bound) * scale for bound in component["range"])
            return low, high
    raise JsbsimError(model["source"]["file"], 0, "flight_control",
                      f"no component writes {position} with a range: its travel is unknown")


def _alpha_axes(tree):
    """Every table axis of `tree` in α, as (low, high) rad."""
    if isinstance(tree, dict):
        scale = {"aero/alpha-rad": 1.0, "aero/alpha-deg": math.pi / 180}.get(tree.get("property"))
        if scale is not None and "breakpoints" in tree:
            yield min(tree["breakpoints"]) * scale, max(tree["breakpoints"]) * scale
        for value in tree.values():
            yield from _alpha_axes(value)
    elif isinstance(tree, list):
        for value in tree:
            yield from _alpha_axes(value)


def alpha_range(model: dict) -> tuple[float, float]:
    """Where every lift table in α is inside its breakpoints, rad (JSBSim
    clamps beyond them): the span of the LIFT axis's α axes."""
    lift = [f for f in model["aerodynamics"]["functions"] if f.get("axis") in ("LIFT", "Z")]
    spans = list(_alpha_axes(lift))
    if not spans:
        return -math.radians(5), math.radians(15)  # where no table says
    return max(low for low, _ in spans), min(high for _, high in spans)


def _limits(model: dict) -> str:
    alpha = alpha_range(model)
    lines = [f"alpha_min = {alpha[0]!r}", f"alpha_max = {alpha[1]!r}"]
    for role, position in ROLE_PROPERTIES:
        low, high = travel(model, position)
        lines += [f"{role}_min = {low!r}            # rad, {position}",
                  f"{role}_max = {high!r}"]
    return "\n".join(lines + ["throttle_min = 0.0", "throttle_max = 1.0"])


def _notes(model: dict) -> str:
    imported = model["imported"]
    lines = [f"#   imported: {imported['functions']} aerodynamic functions, {imported['components']} flight-control "
             f"components, {imported['engines']} engine(s); surface positions read: {', '.join(imported['positions'])}"]
    lines += [f"#   left out: {item}" for item in model["left_out"]]
    lines += [f"#   approximated: {item}" for item in model["approximated"]]
    return "\n".join(lines)


def aircraft_file(model: dict) -> str:
    """core/aircraft/jsbsim-<slug>.toml of an imported model."""
    engines = model["propulsion"]["engines"]
    kind = engines[0]["type"] if engines else ""
    if kind not in DEFAULT_CONDITIONS:
        raise JsbsimError(model["source"]["file"], 0, "propulsion",
                          f"no default flight condition for an aircraft whose engine is {kind or 'none'!r} "
                          f"(the import has one for {', '.join(DEFAULT_CONDITIONS)})")
    altitude, speed = DEFAULT_CONDITIONS[kind]
    source = model["source"]
    return f"""# @generated by scripts/import-jsbsim from JSBSim {source['jsbsim']}'s {source['file']} — do not edit;
# rerun the import. The aircraft flown through its imported model,
# derive/jsbsim/{data.slug(model['name'])}.json (docs/jsbsim.md). SI units, angles in rad.
{_notes(model)}

kind = "{kind_name(model)}"
name = "JSBSim {model['name']} ({model['title']}), imported from JSBSim {source['jsbsim']}"

[limits]
# α: the span of the lift tables' α breakpoints; the surfaces: the
# range of the flight-control component that writes each position.
{_limits(model)}

[flight_condition]
altitude = {altitude!r}                    # m
speed = {speed!r}                        # m/s true airspeed
gamma = 0.0                          # rad, level
"""


def kind_entry(model: dict) -> str:
    """The `[[kind]]` of derive/vehicles.toml for an imported model."""
    roles = ", ".join(f'{role} = "{role}"' for role in ("elevator", "aileron", "rudder", "throttle"))
    return f"""
[[kind]]
name = "{kind_name(model)}"
what = "JSBSim's {model['name']}, imported (derive/jsbsim/{data.slug(model['name'])}.json)"
holds = "vehicle"
jsbsim = "{data.slug(model['name'])}"
roles = {{ {roles} }}
"""


def registered(model: dict, vehicles: str) -> bool:
    return f'jsbsim = "{data.slug(model["name"])}"' in vehicles


def register(model: dict) -> list[str]:
    """Writes the aircraft file and JSBSim's trims of it (trims.py), and
    adds the `[[kind]]` (once); what changed."""
    from ..writing import write_atomically
    changed = []
    files = ((AIRCRAFT / f"{kind_name(model)}.toml", aircraft_file(model)),
             (trims.path(model), trims.trims_file(model, trims.trims(model))))
    for target, text in files:
        if not target.is_file() or target.read_text(encoding="utf-8") != text:
            target.parent.mkdir(parents=True, exist_ok=True)
            write_atomically(target, text)
            changed.append(str(target.relative_to(REPOSITORY)))
    vehicles = VEHICLES.read_text(encoding="utf-8")
    if not registered(model, vehicles):
        write_atomically(VEHICLES, vehicles.rstrip("\n") + "\n" + kind_entry(model))
        changed.append(str(VEHICLES.relative_to(REPOSITORY)))
    return changed
