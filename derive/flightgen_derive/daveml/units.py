"""DAVE-ML unit strings (the S-119 encoding: `ft_s`, `slugft2`, `_rad`) and SI.

A kernel made from a DAVE-ML model takes and returns SI (docs/conventions.md):
each input is converted from SI to the model's unit on the way in, each
output from the model's unit to SI on the way out, with the factors below
(exact by definition: 1 ft = 0.3048 m, 1 lbm = 0.45359237 kg,
g0 = 9.80665 m/s²). The model's own arithmetic runs in its own units, as its
author wrote it. Units of internal variables are recorded, never converted.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

FOOT_M = 0.3048
POUND_MASS_KG = 0.45359237
STANDARD_GRAVITY_M_S2 = 9.80665
POUND_FORCE_N = POUND_MASS_KG * STANDARD_GRAVITY_M_S2
SLUG_KG = POUND_FORCE_N / FOOT_M
DEGREE_RAD = math.pi / 180.0


@dataclass(frozen=True)
class Unit:
    """A DAVE-ML unit: the SI unit it maps to (the project's symbol) and the
    factor with value_SI = factor · value_DAVE-ML."""

    si: str
    factor: float


UNITS: dict[str, Unit] = {
    "nd": Unit("–", 1.0),
    "pct": Unit("%", 1.0),
    "frac": Unit("–", 1.0),
    "s": Unit("s", 1.0),
    "m": Unit("m", 1.0),
    "m2": Unit("m²", 1.0),
    "m_s": Unit("m/s", 1.0),
    "m_s2": Unit("m/s²", 1.0),
    "kg": Unit("kg", 1.0),
    "kgm2": Unit("kg·m²", 1.0),
    "N": Unit("N", 1.0),
    "Nm": Unit("N·m", 1.0),
    "Pa": Unit("Pa", 1.0),
    "K": Unit("K", 1.0),
    "rad": Unit("rad", 1.0),
    "rad_s": Unit("rad/s", 1.0),
    "deg": Unit("rad", DEGREE_RAD),
    "deg_s": Unit("rad/s", DEGREE_RAD),
    "ft": Unit("m", FOOT_M),
    "ft2": Unit("m²", FOOT_M ** 2),
    "ft_s": Unit("m/s", FOOT_M),
    "ft_s2": Unit("m/s²", FOOT_M),
    "kt": Unit("m/s", 1852.0 / 3600.0),
    "nmi_h": Unit("m/s", 1852.0 / 3600.0),
    "lbf": Unit("N", POUND_FORCE_N),
    "lb": Unit("N", POUND_FORCE_N),        # S-119 files use lb for thrust (a force)
    "ftlbf": Unit("N·m", POUND_FORCE_N * FOOT_M),
    "lbf_ft2": Unit("Pa", POUND_FORCE_N / FOOT_M ** 2),
    "slug": Unit("kg", SLUG_KG),
    "slugft2": Unit("kg·m²", SLUG_KG * FOOT_M ** 2),
    "slug_ft3": Unit("kg/m³", SLUG_KG / FOOT_M ** 3),
    "degR": Unit("K", 5.0 / 9.0),
    "_rad": Unit("1/rad", 1.0),
    "_deg": Unit("1/rad", 1.0 / DEGREE_RAD),
}


def lookup(unit: str) -> Unit | None:
    return UNITS.get(unit)
