"""A small, independent interpreter of the flightgen IR (ARCHITECTURE.md).

It is written from the IR's documented semantics, not from CasADi, so that
agreement with casadi.Function evaluation tests the exporter end to end.
"""

from __future__ import annotations

import math
from typing import Any, Callable, Sequence

from flightgen_derive.ir_export import bits_to_float, constant_value


def _divide(a: float, b: float) -> float:
    try:
        return a / b
    except ZeroDivisionError:
        if a == 0 or math.isnan(a):
            return math.nan
        return math.copysign(math.inf, a) * math.copysign(1.0, b)


def _sign(a: float) -> float:
    return -1.0 if a < 0 else 1.0 if a > 0 else a


def _truth(a: float) -> float:
    return 1.0 if a else 0.0


UNARY: dict[str, Callable[[float], float]] = {
    "assign": lambda a: a, "neg": lambda a: -a, "twice": lambda a: 2.0 * a,
    "sq": lambda a: a * a, "inv": lambda a: _divide(1.0, a), "sqrt": math.sqrt,
    "exp": math.exp, "log": math.log, "log1p": math.log1p, "expm1": math.expm1,
    "sin": math.sin, "cos": math.cos, "tan": math.tan, "asin": math.asin,
    "acos": math.acos, "atan": math.atan, "sinh": math.sinh, "cosh": math.cosh,
    "tanh": math.tanh, "asinh": math.asinh, "acosh": math.acosh, "atanh": math.atanh,
    "fabs": math.fabs, "floor": math.floor, "ceil": math.ceil, "sign": _sign,
    "not": lambda a: _truth(not a),
}
BINARY: dict[str, Callable[[float, float], float]] = {
    "add": lambda a, b: a + b, "sub": lambda a, b: a - b, "mul": lambda a, b: a * b,
    "div": _divide, "pow": math.pow, "constpow": math.pow, "atan2": math.atan2,
    "copysign": math.copysign, "fmin": min, "fmax": max, "fmod": math.fmod,
    "hypot": math.hypot, "lt": lambda a, b: _truth(a < b), "le": lambda a, b: _truth(a <= b),
    "eq": lambda a, b: _truth(a == b), "ne": lambda a, b: _truth(a != b),
    "and": lambda a, b: _truth(a and b), "or": lambda a, b: _truth(a or b),
    "if_else_zero": lambda c, y: y if c != 0 else 0.0,
}


def _cell(points: Sequence[float], x: float) -> int:
    """The cell of x: the last k ≤ n − 2 with points[k] ≤ x, else 0."""
    k = 0
    for j in range(1, len(points) - 1):
        if points[j] <= x:
            k = j
    return k


def _corners(dims: int) -> list[tuple[int, ...]]:
    """Corners of a cell, first axis fastest (CasADi's casadi_flip order)."""
    return [tuple((c >> i) & 1 for i in range(dims)) for c in range(2 ** dims)]


def table_lookup(table: dict[str, Any], arguments: Sequence[float]) -> tuple[float, list[float]]:
    """Value and slopes of an IR table (ARCHITECTURE.md "Tables"), computed as
    CasADi's casadi_interpn and casadi_interpn_grad do."""
    grids = [[bits_to_float(b) for b in axis["breakpoints"]] for axis in table["axes"]]
    values = [bits_to_float(b) for b in table["values"]]
    dims = len(grids)
    points = list(arguments)
    outside = [False] * dims
    if table["edge"] == "clamp":
        for i, (g, x) in enumerate(zip(grids, arguments)):
            outside[i] = x < g[0] or x > g[-1]
            points[i] = x if math.isnan(x) else min(max(x, g[0]), g[-1])
    cells = [_cell(g, x) for g, x in zip(grids, points)]
    alpha = [_divide(x - g[k], g[k + 1] - g[k]) for g, x, k in zip(grids, points, cells)]

    def corner_value(corner: tuple[int, ...]) -> float:
        index, stride = 0, 1
        for i in range(dims):
            index += (cells[i] + corner[i]) * stride
            stride *= len(grids[i])
        return values[index]

    value = 0.0
    grad = [0.0] * dims
    for corner in _corners(dims):
        weight = 1.0
        prefix = []
        for i in range(dims):
            prefix.append(weight)
            weight *= alpha[i] if corner[i] else 1 - alpha[i]
        v = corner_value(corner)
        value += weight * v
        for i in reversed(range(dims)):
            if corner[i]:
                grad[i] += v * prefix[i]
                v *= alpha[i]
            else:
                grad[i] -= v * prefix[i]
                v *= 1 - alpha[i]
    slopes = []
    for i in range(dims):
        g, k = grids[i], cells[i]
        slope = _divide(grad[i], g[k + 1] - g[k])
        if math.isnan(arguments[i]):
            slope = math.nan
        elif outside[i]:
            slope = 0.0
        slopes.append(slope)
    return value, slopes


def run(ir: dict[str, Any], inputs: Sequence[Sequence[float]]) -> list[list[float]]:
    """Execute the instruction list; inputs and results are CCS nonzeros."""
    tables = {table["name"]: table for table in ir["tables"]}
    slots: list[float | None] = [None] * ir["n_slots"]
    results: list[list[float | None]] = [[None] * len(output["row"]) for output in ir["outputs"]]

    def read(slot: int) -> float:
        value = slots[slot]
        if value is None:
            raise AssertionError(f"slot {slot} read before it is written")
        return value

    for instruction in ir["instructions"]:
        op = instruction["op"]
        if op == "input":
            slots[instruction["out"]] = float(inputs[instruction["arg"]][instruction["nz"]])
        elif op == "output":
            target = results[instruction["res"]]
            if target[instruction["nz"]] is not None:
                raise AssertionError(f"output {instruction['res']}:{instruction['nz']} written twice")
            target[instruction["nz"]] = read(instruction["in"][0])
        elif op == "const":
            slots[instruction["out"]] = constant_value(instruction)
        elif op in ("table", "table_slope"):
            value, slopes = table_lookup(tables[instruction["table"]], [read(slot) for slot in instruction["in"]])
            slots[instruction["out"]] = value if op == "table" else slopes[instruction["axis"]]
        elif op in UNARY:
            slots[instruction["out"]] = UNARY[op](read(instruction["in"][0]))
        elif op in BINARY:
            a, b = (read(slot) for slot in instruction["in"])
            slots[instruction["out"]] = BINARY[op](a, b)
        else:
            raise AssertionError(f"unknown op {op!r}")
    for index, result in enumerate(results):
        if any(value is None for value in result):
            raise AssertionError(f"output {index} not completely written")
    return [[float(value) for value in result] for result in results]  # type: ignore[arg-type]
