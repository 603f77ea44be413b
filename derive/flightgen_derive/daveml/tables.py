"""Breakpoints, gridded tables and functions of a DAVE-ML file, as the
project's tables (flightgen_derive.tables: linear interpolation, one IR
`table` instruction per lookup, exact slopes by AD).

DAVE-ML stores a table's values with the LAST breakpoint set running fastest;
the project's tables run the first axis fastest, so a table's axes are the
file's breakpoint sets reversed, and a lookup passes its arguments reversed.

Edge rule of each independent variable (`independentVarRef`): `extrapolate`
is `neither` (the default: hold the end value), `min` (extrapolate the first
segment below the first breakpoint), `max` (the last segment above the last
one) or `both`. Its `min` and `max` attributes limit the variable before the
lookup. Held sides clamp the argument (`if_else`, so NaN stays NaN and the
slope is 0 strictly outside); extrapolated sides use the table's linear edge.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import casadi as ca

from .. import tables as project_tables
from .parse import Element

EXTRAPOLATE = ("neither", "min", "max", "both")
DOCUMENTATION = {"description", "provenance", "provenanceRef"}


@dataclass(frozen=True)
class Breakpoints:
    bp_id: str
    name: str
    units: str
    values: tuple[float, ...]
    line: int


@dataclass(frozen=True)
class GriddedTable:
    gt_id: str
    name: str
    bp_ids: tuple[str, ...]
    values: tuple[float, ...]
    element: Element


@dataclass(frozen=True)
class Independent:
    var_id: str
    minimum: float | None
    maximum: float | None
    extrapolate: str
    element: Element


@dataclass(frozen=True)
class Function:
    name: str
    independents: tuple[Independent, ...]
    dependent: str
    table: GriddedTable
    element: Element
    # The simple form (independentVarPts) carries its breakpoints inline.
    own_breakpoints: Breakpoints | None = None


def numbers(element: Element) -> tuple[float, ...]:
    """The comma- or space-separated numbers of an element's text."""
    words = [w for w in re.split(r"[\s,]+", element.text) if w]
    values = []
    for word in words:
        try:
            values.append(float(word))
        except ValueError:
            raise element.error(f"{word!r} is not a number") from None
    if not all(math.isfinite(v) for v in values):
        raise element.error("holds a non-finite number")
    return tuple(values)


def _float_attribute(element: Element, name: str) -> float | None:
    text = element.attributes.get(name)
    if text is None:
        return None
    try:
        return float(text)
    except ValueError:
        raise element.error(f"the attribute {name}={text!r} is not a number") from None


def parse_breakpoints(element: Element) -> Breakpoints:
    element.only({"bpVals"}, DOCUMENTATION)
    values_element = element.find("bpVals")
    if values_element is None:
        raise element.error("has no <bpVals>")
    values = numbers(values_element)
    if len(values) < 2:
        raise values_element.error(f"has {len(values)} breakpoints; at least 2 are needed")
    for i in range(len(values) - 1):
        if not values[i] < values[i + 1]:
            raise values_element.error(f"breakpoints {i} and {i + 1} ({values[i]!r}, {values[i + 1]!r}) "
                                       "are not strictly increasing")
    return Breakpoints(element.required("bpID"), element.attributes.get("name", ""),
                       element.attributes.get("units", ""), values, element.line)


def parse_gridded_table(element: Element, anonymous_id: str) -> GriddedTable:
    element.only({"breakpointRefs", "dataTable"}, DOCUMENTATION)
    refs = element.find("breakpointRefs")
    data = element.find("dataTable")
    if refs is None or data is None:
        raise element.error("needs <breakpointRefs> and <dataTable>")
    refs.only({"bpRef"})
    bp_ids = tuple(ref.required("bpID") for ref in refs.find_all("bpRef"))
    if not 1 <= len(bp_ids) <= project_tables.MAX_DIMENSIONS:
        raise refs.error(f"{len(bp_ids)} breakpoint sets; the project's tables have 1 to "
                         f"{project_tables.MAX_DIMENSIONS} dimensions")
    return GriddedTable(element.attributes.get("gtID", anonymous_id), element.attributes.get("name", ""),
                        bp_ids, numbers(data), element)


def parse_independent(element: Element) -> Independent:
    extrapolate = element.attributes.get("extrapolate", "neither")
    if extrapolate not in EXTRAPOLATE:
        raise element.error(f"extrapolate={extrapolate!r} is not one of {', '.join(EXTRAPOLATE)}")
    interpolate = element.attributes.get("interpolate", "linear")
    if interpolate != "linear":
        raise element.error(f"interpolate={interpolate!r} is not supported; only linear interpolation is")
    return Independent(element.required("varID"), _float_attribute(element, "min"),
                       _float_attribute(element, "max"), extrapolate, element)


def parse_function(element: Element, gridded: dict[str, GriddedTable]) -> Function:
    """A <function>: independentVarRef…, dependentVarRef, functionDefn with one
    gridded table (inline or by reference); or the simple form with
    independentVarPts / dependentVarPts (one dimension)."""
    name = element.required("name")
    if element.find("independentVarPts") is not None:
        return _simple_function(element, name)
    element.only({"independentVarRef", "dependentVarRef", "functionDefn"}, DOCUMENTATION)
    independents = tuple(parse_independent(e) for e in element.find_all("independentVarRef"))
    dependents = list(element.find_all("dependentVarRef"))
    definition = element.find("functionDefn")
    if len(dependents) != 1 or definition is None or not independents:
        raise element.error("needs independentVarRef elements, one dependentVarRef and a functionDefn")
    if len(definition.children) != 1:
        raise definition.error("must hold exactly one table (griddedTableDef or griddedTableRef)")
    body = definition.children[0]
    if body.tag == "griddedTableDef":
        table = parse_gridded_table(body, f"{name}_table")
    elif body.tag == "griddedTableRef":
        gt_id = body.required("gtID")
        if gt_id not in gridded:
            raise body.error(f"gtID {gt_id!r} names no griddedTableDef of this file")
        table = gridded[gt_id]
    elif body.tag in ("ungriddedTableDef", "ungriddedTableRef"):
        raise body.error("ungridded tables are not supported (grid the data, or see docs/daveml.md)")
    else:
        raise body.error("is not a supported table; a functionDefn holds a griddedTableDef or griddedTableRef")
    if len(independents) != len(table.bp_ids):
        raise element.error(f"{len(independents)} independent variables but its table has "
                            f"{len(table.bp_ids)} breakpoint sets")
    return Function(name, independents, dependents[0].required("varID"), table, element)


def _simple_function(element: Element, name: str) -> Function:
    element.only({"independentVarPts", "dependentVarPts"}, DOCUMENTATION)
    points = list(element.find_all("independentVarPts"))
    values = element.find("dependentVarPts")
    if len(points) != 1 or values is None:
        raise element.error("the simple form needs one independentVarPts and one dependentVarPts")
    point = points[0]
    bp_id = f"{name}_points"
    independent = parse_independent(point)
    table = GriddedTable(f"{name}_table", name, (bp_id,), numbers(values), element)
    own = Breakpoints(bp_id, name, "", numbers(point), point.line)
    return Function(name, (independent,), values.required("varID"), table, element, own)


def _limits(independent: Independent, points: Sequence[float]) -> tuple[float | None, float | None]:
    """The argument's lower and upper limits (None: unlimited)."""
    low_extrapolates = independent.extrapolate in ("min", "both")
    high_extrapolates = independent.extrapolate in ("max", "both")
    low = independent.minimum if low_extrapolates else max(points[0], independent.minimum
                                                          if independent.minimum is not None else -math.inf)
    high = independent.maximum if high_extrapolates else min(points[-1], independent.maximum
                                                            if independent.maximum is not None else math.inf)
    return low, high


def _clamp(x: ca.SX, low: float | None, high: float | None) -> ca.SX:
    if low is not None:
        x = ca.if_else(x < low, low, x)
    if high is not None:
        x = ca.if_else(x > high, high, x)
    return x


def project_table(function: Function, breakpoints: dict[str, Breakpoints], table_name: str,
                  units: str) -> project_tables.Table:
    """The function's table as a project table, axes in the project's order."""
    table = function.table
    sets = []
    for bp_id in table.bp_ids:
        if bp_id not in breakpoints:
            raise table.element.error(f"bpRef {bp_id!r} names no breakpointDef of this file")
        sets.append(breakpoints[bp_id])
    expected = math.prod(len(s.values) for s in sets)
    if len(table.values) != expected:
        raise table.element.error(f"{len(table.values)} values, expected {expected} "
                                  f"({' × '.join(f'{len(s.values)} ({s.bp_id})' for s in sets)})")
    axes = tuple(project_tables.Axis(s.bp_id, s.units, s.values) for s in reversed(sets))
    low_high = [_limits(i, s.values) for i, s in zip(function.independents, sets)]
    clamped = all(low == s.values[0] and high == s.values[-1] for (low, high), s in zip(low_high, sets))
    try:
        return project_tables.Table(table_name, f"{function.name} ({table.name or table.gt_id})",
                                    f"{_repository_relative(table.element.file)}:{table.element.line}", units,
                                    "clamp" if clamped else "linear", axes, table.values)
    except project_tables.TableError as error:
        raise table.element.error(str(error)) from None


def lookup(function: Function, table: project_tables.Table, breakpoints: dict[str, Breakpoints],
           arguments: Sequence[ca.SX]) -> ca.SX:
    """The function's value at `arguments` (one per independentVarRef, in the file's order)."""
    if table.edge == "clamp":
        return table(*reversed(arguments))
    limited = [_clamp(x, *_limits(i, breakpoints[b].values))
               for x, i, b in zip(arguments, function.independents, function.table.bp_ids)]
    return table(*reversed(limited))


REPOSITORY_ROOT = Path(__file__).resolve().parents[3]


def _repository_relative(file: str) -> str:
    """A file inside the repository by its path from the root, so generated
    code does not depend on where the checkout is; others as given."""
    path = Path(file).resolve()
    return str(path.relative_to(REPOSITORY_ROOT)) if path.is_relative_to(REPOSITORY_ROOT) else file
