"""Random inputs (SI) for the kernels of the imported DAVE-ML models, by unit:
wide enough to cross every table edge of the NESC F-16."""

from __future__ import annotations

import math
import random

from flightgen_derive.kernels import Kernel

RANGES: dict[str, tuple[float, float]] = {
    "m/s": (30.0, 700.0), "rad": (-0.8, 1.2), "rad/s": (-2.0, 2.0), "m": (-1_000.0, 17_000.0),
    "%": (-10.0, 110.0), "–": (-0.2, 1.3),
}


def is_daveml(kernel: Kernel) -> bool:
    return kernel.source.startswith("derive/daveml/")


# A composed model's air data (daveml_vehicle.py, nesc_f16.AIR_NAMES).
AIR_RANGES: tuple[tuple[float, float], ...] = (
    (30.0, 300.0), (-30.0, 30.0), (-30.0, 60.0), (-2.0, 2.0), (-2.0, 2.0), (-2.0, 2.0),
    (0.0, 15_000.0), (0.2, 1.3), (290.0, 340.0),
)


def daveml_point(kernel: Kernel, rng: random.Random) -> list[list[float]]:
    def by_unit(units: tuple[str, ...]) -> list[float]:
        return [rng.uniform(*RANGES.get(unit, (-1.0, 1.0))) for unit in units]
    if len(kernel.inputs) == 3:          # <model>_force_moment(x = air data, u, p)
        x, u, p = kernel.inputs
        return [[rng.uniform(*r) for r in AIR_RANGES], by_unit(u.row_units), by_unit(p.row_units)]
    (x,) = kernel.inputs
    return [by_unit(x.row_units)]


def _model_vehicles() -> dict:
    """The vehicle of every kind made of a model alone (a DAVE-ML folder or an
    imported JSBSim aircraft), by kernel prefix."""
    from flightgen_derive import daveml_aircraft
    from flightgen_derive.jsbsim import registration
    vehicles = [a.vehicle() for a in daveml_aircraft.aircraft()] + list(registration.vehicles())
    return {v.prefix: v for v in vehicles}


def daveml_aircraft_prefix(kernel: Kernel) -> str | None:
    """The DAVE-ML aircraft (daveml_aircraft.py) or imported JSBSim aircraft
    whose flat- or round-Earth kernel this is, by prefix; None for any other."""
    if is_daveml(kernel):
        return None
    return next((prefix for prefix in _model_vehicles() if kernel.name.startswith(f"{prefix}_")), None)


def daveml_aircraft_point(kernel: Kernel, rng: random.Random) -> list[list[float]]:
    """Inputs of such an aircraft's kernels: a sensible flight, its controls
    by unit, its parameters within 10 % of the model's."""
    from . import support
    vehicle = _model_vehicles()[daveml_aircraft_prefix(kernel)]
    p = [q.default * rng.uniform(0.9, 1.1) for q in vehicle.parameters]
    controls = [rng.uniform(0.0, 1.0) if c.unit == "–" else rng.uniform(-0.3, 0.3) for c in vehicle.controls]
    if kernel.name.endswith("_earth_parameters"):
        return [p]
    if kernel.name.endswith(("_force_moment", "_force_moment_jacobian")):
        # The round-Earth air data (u_a, v_a, w_a, p, q, r, h, ρ, a) and the
        # parameters before mass and g, which the force and moment take.
        air = [rng.uniform(30.0, 120.0), *support.uniform(rng, [(-5, 5)] * 2), *support.uniform(rng, [(-0.3, 0.3)] * 3),
               rng.uniform(0.0, 5_000.0), rng.uniform(0.7, 1.2), rng.uniform(320.0, 340.0)]
        return [air, controls, p[:-2]]
    if kernel.name.endswith("_trim_steady"):
        c = [rng.uniform(30.0, 120.0), rng.uniform(0.0, 5_000.0), rng.uniform(-0.2, 0.2),
             rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2)]
        return [[rng.uniform(-0.1, 0.3), rng.uniform(-0.1, 0.1), *controls], c, p]
    if kernel.name.endswith("_wgs84_trim"):
        speed, course = rng.uniform(30.0, 120.0), rng.uniform(-3.1, 3.1)
        c = [rng.uniform(-1.4, 1.4), rng.uniform(-3.1, 3.1), rng.uniform(0.0, 5_000.0),
             speed * math.cos(course), speed * math.sin(course), rng.uniform(-5.0, 5.0), rng.uniform(-3.1, 3.1)]
        return [[rng.uniform(-0.1, 0.3), rng.uniform(0.0, 1.0), rng.uniform(-0.3, 0.3)], c, p]
    return [support.rigid_body_state(rng), controls, p]
