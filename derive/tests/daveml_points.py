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


def daveml_point(kernel: Kernel, rng: random.Random) -> list[list[float]]:
    (x,) = kernel.inputs
    return [[rng.uniform(*RANGES.get(unit, (-1.0, 1.0))) for unit in x.row_units]]
