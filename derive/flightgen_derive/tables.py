"""Tables: gridded data looked up with linear interpolation inside SX expressions.

A table is declared once, in a data file of its own under `derive/tables/`
(TOML, naming its source), and used in any model by calling it with SX
arguments::

    cz0 = tables.load("cz0")
    cz = cz0(alpha_deg)                  # one casadi OP_CALL in the graph

Each call becomes one `OP_CALL` to a `ca.interpolant('linear')` Function, and
CasADi's AD differentiates it like everything else: `ca.jacobian` calls
`fwd1_wrap_<name>`, `ca.gradient` calls `adj1_wrap_<name>` (CasADi 3.8.2,
measured; see derive/README.md "Tables"). The exporter (`ir_export.py`) maps
exactly the calls of tables in the registry below to the IR's `table` and
`table_slope` instructions and rejects any other call.

The meaning of a lookup, which CasADi, the IR interpreter and the generated
Rust all compute, is in ARCHITECTURE.md ("Tables").
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

import casadi as ca

TABLE_DIRECTORY = Path(__file__).resolve().parent.parent / "tables"
EDGE_RULES: tuple[str, ...] = ("linear", "clamp")
MAX_DIMENSIONS = 3


class TableError(ValueError):
    """A table declaration or data file is not valid."""


@dataclass(frozen=True)
class Axis:
    """One argument of a table: its name, unit and strictly increasing breakpoints."""

    name: str
    unit: str
    breakpoints: tuple[float, ...]


@dataclass(frozen=True)
class Table:
    """A gridded function of 1 to MAX_DIMENSIONS arguments.

    `values` are in CasADi's order: the first axis runs fastest
    (`values[i0 + n0·(i1 + n1·i2)]`). `edge` is what happens beyond the
    outer breakpoints: "linear" extrapolates the end segments, "clamp" holds
    the end values (slope 0 strictly outside).
    """

    name: str
    doc: str
    source: str
    unit: str
    edge: str
    axes: tuple[Axis, ...]
    values: tuple[float, ...]

    def __post_init__(self) -> None:
        where = f"table {self.name!r}"
        if not self.name.isidentifier() or not self.name.isascii() or self.name != self.name.lower():
            raise TableError(f"{where}: the name must be a lower-case ASCII identifier")
        if self.edge not in EDGE_RULES:
            raise TableError(f"{where}: edge {self.edge!r} is not one of {', '.join(EDGE_RULES)}")
        if not 1 <= len(self.axes) <= MAX_DIMENSIONS:
            raise TableError(f"{where}: {len(self.axes)} axes, expected 1 to {MAX_DIMENSIONS}")
        for axis in self.axes:
            points = axis.breakpoints
            if len(points) < 2:
                raise TableError(f"{where}: axis {axis.name!r} has {len(points)} breakpoints, at least 2 needed")
            if not all(math.isfinite(p) for p in points):
                raise TableError(f"{where}: axis {axis.name!r} has a non-finite breakpoint")
            for i in range(len(points) - 1):
                if not points[i] < points[i + 1]:
                    raise TableError(f"{where}: axis {axis.name!r}: breakpoints {i} and {i + 1} "
                                     f"({points[i]!r}, {points[i + 1]!r}) are not strictly increasing")
        expected = math.prod(len(axis.breakpoints) for axis in self.axes)
        if len(self.values) != expected:
            raise TableError(f"{where}: {len(self.values)} values, expected {expected} "
                             f"({' × '.join(str(len(a.breakpoints)) for a in self.axes)})")
        for k, value in enumerate(self.values):
            if not math.isfinite(value):
                raise TableError(f"{where}: value {k} is {value!r}; every value must be finite")

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(len(axis.breakpoints) for axis in self.axes)

    def __call__(self, *arguments: ca.SX | float) -> ca.SX:
        """The table at `arguments` (one per axis), as an SX expression."""
        if len(arguments) != len(self.axes):
            raise TableError(f"table {self.name!r} takes {len(self.axes)} arguments, got {len(arguments)}")
        function = REGISTRY.register(self)
        points = [ca.SX(a) for a in arguments]
        if self.edge == "clamp":
            # CasADi's linear interpolant always extrapolates; clamping the
            # argument first gives the clamp rule, and AD of the if_else gives
            # slope 0 strictly outside (the inner slope on the edge). Not
            # fmin/fmax: fmax(NaN, low) is low, and NaN must stay NaN.
            points = [_clamp(p, a.breakpoints[0], a.breakpoints[-1]) for p, a in zip(points, self.axes)]
        return function(ca.vertcat(*points))


def _clamp(x: ca.SX, low: float, high: float) -> ca.SX:
    return ca.if_else(x < low, low, ca.if_else(x > high, high, x))


def interpolant(table: Table) -> ca.Function:
    """The CasADi Function behind a table. The binary lookup puts a point
    exactly on an inner breakpoint in the cell to its right, like the IR."""
    return ca.interpolant(
        table.name, "linear", [list(axis.breakpoints) for axis in table.axes], list(table.values),
        {"lookup_mode": ["binary"] * len(table.axes)},
    )


class Registry:
    """Every table used in a model, by name: the exporter's only source of
    table data (a CasADi interpolant does not expose its grid or values)."""

    def __init__(self) -> None:
        self._tables: dict[str, Table] = {}
        self._functions: dict[str, ca.Function] = {}

    def register(self, table: Table) -> ca.Function:
        known = self._tables.get(table.name)
        if known is None:
            self._tables[table.name] = table
            self._functions[table.name] = interpolant(table)
        elif known != table:
            raise TableError(f"table {table.name!r} is declared twice with different data")
        return self._functions[table.name]

    def get(self, name: str) -> Table | None:
        return self._tables.get(name)

    def __contains__(self, name: str) -> bool:
        return name in self._tables


REGISTRY = Registry()


# --- data files ----------------------------------------------------------------

def _float(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise TableError(f"{where}: expected a number, got {value!r}")
    return float(value)


def _flatten(values: Any, shape: Sequence[int], where: str) -> list[float]:
    """Nested lists, last axis outermost, innermost lists along the first
    axis (the printed layout of most books: one row per breakpoint of the
    last axis) → CasADi order, first axis fastest."""
    if len(shape) == 1:
        if not isinstance(values, list) or len(values) != shape[0]:
            count = len(values) if isinstance(values, list) else "not a list"
            raise TableError(f"{where}: expected a list of {shape[0]} numbers, got {count}")
        return [_float(v, f"{where}[{i}]") for i, v in enumerate(values)]
    if not isinstance(values, list) or len(values) != shape[-1]:
        count = len(values) if isinstance(values, list) else "not a list"
        raise TableError(f"{where}: expected {shape[-1]} nested lists (one per breakpoint of the last axis), got {count}")
    flat: list[float] = []
    for i, inner in enumerate(values):
        flat.extend(_flatten(inner, shape[:-1], f"{where}[{i}]"))
    return flat


def odd_extension(axes: Sequence[Axis], values: Sequence[float], axis: int, where: str) -> tuple[tuple[Axis, ...], tuple[float, ...]]:
    """The table over signed breakpoints from one given over b ≥ 0 with
    T(…, −b, …) = −T(…, b, …): the form to use instead of sign(b)·T(|b|).

    AD of sign(β)·T(|β|) gives d|β|/dβ = sign(0) = 0 at β = 0, so that form has
    a zero slope in β exactly at β = 0 (every lateral stability derivative at a
    symmetric trim would vanish). The odd-extended table has the true slope.
    """
    source = axes[axis]
    if source.breakpoints[0] != 0.0:
        raise TableError(f"{where}: axis {source.name!r} extends odd, so its first breakpoint must be 0, "
                         f"not {source.breakpoints[0]!r}")
    shape = [len(a.breakpoints) for a in axes]
    stride = math.prod(shape[:axis])
    n = shape[axis]
    outer = math.prod(shape[axis + 1:])
    extended: list[float] = []
    for o in range(outer):
        block = values[o * stride * n:(o + 1) * stride * n]
        rows = [block[i * stride:(i + 1) * stride] for i in range(n)]
        if any(v != 0.0 for v in rows[0]):
            raise TableError(f"{where}: axis {source.name!r} extends odd, so every value at "
                             f"{source.name} = 0 must be 0")
        for row in reversed(rows[1:]):
            extended.extend(-v for v in row)
        for row in rows:
            extended.extend(row)
    mirrored = tuple(-b for b in reversed(source.breakpoints[1:])) + source.breakpoints
    new_axes = tuple(Axis(a.name, a.unit, mirrored) if i == axis else a for i, a in enumerate(axes))
    return new_axes, tuple(extended)


def parse(text: str, where: str) -> Table:
    """A table from the text of its data file (format: derive/README.md "Tables")."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise TableError(f"{where}: {error}") from None
    known = {"name", "doc", "source", "unit", "edge", "axes", "values"}
    for key in data:
        if key not in known:
            raise TableError(f"{where}: unknown field {key!r} (expected {', '.join(sorted(known))})")
    for key in known:
        if key not in data:
            raise TableError(f"{where}: missing field {key!r}")
    for key in ("name", "doc", "source", "unit", "edge"):
        if not isinstance(data[key], str):
            raise TableError(f"{where}: field {key!r} must be a string")
    raw_axes = data["axes"]
    if not isinstance(raw_axes, list) or not raw_axes:
        raise TableError(f"{where}: 'axes' must be a non-empty array of tables ([[axes]])")
    axes: list[Axis] = []
    odd: list[int] = []
    for i, raw in enumerate(raw_axes):
        axis_where = f"{where}: axes[{i}]"
        if not isinstance(raw, dict):
            raise TableError(f"{axis_where} must be a table")
        unknown = set(raw) - {"name", "unit", "breakpoints", "extend"}
        if unknown:
            raise TableError(f"{axis_where}: unknown field {sorted(unknown)[0]!r}")
        if not isinstance(raw.get("name"), str) or not isinstance(raw.get("unit"), str):
            raise TableError(f"{axis_where}: 'name' and 'unit' must be strings")
        points = raw.get("breakpoints")
        if not isinstance(points, list):
            raise TableError(f"{axis_where}: 'breakpoints' must be a list of numbers")
        extend = raw.get("extend")
        if extend is not None:
            if extend != "odd":
                raise TableError(f"{axis_where}: extend {extend!r} is not 'odd'")
            odd.append(i)
        axes.append(Axis(raw["name"], raw["unit"],
                         tuple(_float(p, f"{axis_where}.breakpoints[{k}]") for k, p in enumerate(points))))
    for axis in axes:
        if len(axis.breakpoints) < 2:
            raise TableError(f"{where}: axis {axis.name!r} has {len(axis.breakpoints)} breakpoints, at least 2 needed")
    values = tuple(_flatten(data["values"], [len(a.breakpoints) for a in axes], f"{where}: values"))
    axes_tuple = tuple(axes)
    for i in odd:
        axes_tuple, values = odd_extension(axes_tuple, values, i, where)
    try:
        return Table(data["name"], data["doc"], data["source"], data["unit"], data["edge"], axes_tuple, values)
    except TableError as error:
        raise TableError(f"{where}: {error}") from None


def load(name: str, directory: Path = TABLE_DIRECTORY) -> Table:
    """The table in `<directory>/<name>.toml`; its `name` field must be `name`."""
    path = directory / f"{name}.toml"
    table = parse(path.read_text(encoding="utf-8"), str(path))
    if table.name != name:
        raise TableError(f"{path}: name is {table.name!r}, expected {name!r} (the file name)")
    return table
