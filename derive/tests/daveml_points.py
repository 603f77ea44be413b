"""Random inputs (SI) for the kernels of the imported DAVE-ML models, by unit:
wide enough to cross every table edge of the NESC F-16."""

from __future__ import annotations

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
