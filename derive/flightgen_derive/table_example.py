"""A small example model built from tables: one 1-D, 2-D and 3-D table each,
uniform and non-uniform grids, both edge rules, and an odd-extended table.

It is the end-to-end test of tables through derive → IR → codegen → Rust, not
an aircraft: the F-16 tables it uses are from Stevens & Lewis (data files in
derive/tables/ name their sources). Inputs are SI; the tables keep the
book's units (degrees, feet, pounds-force), converted here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca

from . import tables

INPUT_NAMES: tuple[str, ...] = ("alpha", "beta", "da", "h", "mach", "power")
INPUT_UNITS: tuple[str, ...] = ("rad", "rad", "rad", "m", "–", "%")
OUTPUT_NAMES: tuple[str, ...] = ("cz0", "dlda", "cl", "temperature", "thrust", "c_roll")
OUTPUT_UNITS: tuple[str, ...] = ("–", "–", "–", "K", "N", "–")

DEGREES_PER_RADIAN = 180.0 / math.pi
METRES_PER_FOOT = 0.3048                  # exact, international foot
NEWTONS_PER_POUND_FORCE = 4.4482216152605  # exact: 0.45359237 kg × 9.80665 m/s²
AILERON_SCALE_DEG = 20.0                  # the book's DLDA is per (aileron/20°)
TABLE_NAMES: tuple[str, ...] = ("cz0", "dlda", "cl", "temperature", "thrust")


@dataclass(frozen=True)
class ExampleTables:
    cz0: tables.Table          # 1-D, uniform α
    dlda: tables.Table         # 2-D 12 × 7, uniform
    cl: tables.Table           # 2-D 12 × 13, odd-extended in β
    temperature: tables.Table  # 1-D, non-uniform altitude
    thrust: tables.Table       # 3-D 6 × 6 × 3, clamped

    @staticmethod
    def load() -> "ExampleTables":
        return ExampleTables(*(tables.load(name) for name in TABLE_NAMES))


def outputs(x: ca.SX, data: ExampleTables) -> ca.SX:
    """The example's outputs (OUTPUT_NAMES) at x (INPUT_NAMES)."""
    alpha_deg, beta_deg = x[0] * DEGREES_PER_RADIAN, x[1] * DEGREES_PER_RADIAN
    aileron = x[2] * DEGREES_PER_RADIAN / AILERON_SCALE_DEG
    altitude, mach, power = x[3], x[4], x[5]
    thrust = data.thrust(altitude / METRES_PER_FOOT, mach, power) * NEWTONS_PER_POUND_FORCE
    cl = data.cl(alpha_deg, beta_deg)
    dlda = data.dlda(alpha_deg, beta_deg)
    return ca.vertcat(data.cz0(alpha_deg), dlda, cl, data.temperature(altitude), thrust, cl + dlda * aileron)


def lookup_with_slopes(table: tables.Table, x: ca.SX) -> ca.SX:
    """[T(x), ∂T/∂x_0, …]: one table's value and slopes, the benchmark's kernel."""
    value = table(*[x[i] for i in range(x.numel())])
    return ca.vertcat(value, ca.jacobian(value, x).T)
