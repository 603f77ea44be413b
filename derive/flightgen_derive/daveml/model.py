"""A DAVE-ML model: its variables in dependency order, inputs, outputs,
constants, tables and check data, and its SX.

Each variableDef is exactly one of:
- an input: flagged <isInput/>, or with no calculation, no function and no
  initialValue (its initialValue, if any, is only a default);
- a constant: an initialValue and nothing else;
- a calculation: a MathML <calculation>;
- a function's output: the dependentVarRef of a <function> (table lookup).
Outputs are the variables flagged <isOutput/> unless the caller names them.
A variable's minValue / maxValue limit it (clamped with if_else, NaN stays NaN).
"""

from __future__ import annotations

import hashlib
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import casadi as ca

from . import mathml, tables, units
from .checkdata import Shot, parse_check_data
from .errors import DavemlError
from .parse import Element, parse_file

DOCUMENTATION = {"description", "provenance", "provenanceRef", "isStdAIAA"}
VARIABLE_CHILDREN = {"calculation", "isInput", "isOutput"}
TOP_LEVEL = {"variableDef", "breakpointDef", "griddedTableDef", "function", "checkData"}
TOP_LEVEL_DOCUMENTATION = {"fileHeader"}


@dataclass(frozen=True)
class Variable:
    var_id: str
    name: str
    units: str
    kind: str                               # "input", "constant", "calculation", "function"
    is_output: bool
    initial_value: float | None
    minimum: float | None
    maximum: float | None
    calculation: mathml.Expression | None
    element: Element


@dataclass
class Model:
    """One DAVEfunc file."""

    path: Path
    title: str
    variables: dict[str, Variable]          # varID → variable, in dependency order
    functions: dict[str, tables.Function]   # dependent varID → function
    breakpoints: dict[str, tables.Breakpoints]
    shots: list[Shot]
    table_prefix: str = "daveml"
    _tables: dict[str, object] = field(default_factory=dict)

    @property
    def inputs(self) -> list[Variable]:
        return [v for v in self.variables.values() if v.kind == "input"]

    def outputs(self, names: Sequence[str] | None = None) -> list[Variable]:
        """The flagged outputs in file order, or those named (by varID or name)."""
        if not names:
            flagged = [v for v in self.variables.values() if v.is_output]
            if not flagged:
                raise DavemlError(str(self.path), 1, "DAVEfunc", "no variableDef is flagged <isOutput/>; "
                                  "name the outputs (--outputs)")
            return flagged
        return [self.variable(name) for name in names]

    def variable(self, name: str) -> Variable:
        """A variable by varID, or by name if no varID matches and the name is unique."""
        if name in self.variables:
            return self.variables[name]
        matches = [v for v in self.variables.values() if v.name == name]
        if len(matches) == 1:
            return matches[0]
        problem = "names no variable" if not matches else f"is the name of {len(matches)} variables"
        raise DavemlError(str(self.path), 1, "DAVEfunc", f"{name!r} {problem} (by varID or name)")

    def table(self, function: tables.Function) -> "tables.project_tables.Table":
        key = function.dependent
        if key not in self._tables:
            variable = self.variables[key]
            name = _identifier(f"{self.table_prefix}_{function.table.gt_id}")
            self._tables[key] = tables.project_table(function, self.breakpoints, name, variable.units)
        return self._tables[key]  # type: ignore[return-value]

    def evaluate(self, inputs: dict[str, ca.SX], constants: dict[str, ca.SX] | None = None) -> dict[str, ca.SX]:
        """Every variable's SX, in the model's units, from the inputs' (by
        varID); `constants` replace the initialValue of those constants (by
        varID) and the limits `<varID>.minValue` / `.maxValue`."""
        values: dict[str, ca.SX] = {}
        constants = constants or {}
        for variable in self.variables.values():
            if variable.kind == "input":
                value = inputs[variable.var_id]
            elif variable.kind == "constant":
                value = constants.get(variable.var_id, ca.SX(variable.initial_value))
            elif variable.kind == "calculation":
                value = mathml.to_sx(variable.calculation, values)
            else:
                function = self.functions[variable.var_id]
                arguments = [values[i.var_id] for i in function.independents]
                value = tables.lookup(function, self.table(function), self.breakpoints, arguments)
            minimum = constants.get(f"{variable.var_id}.minValue", variable.minimum)
            maximum = constants.get(f"{variable.var_id}.maxValue", variable.maximum)
            if minimum is not None:
                value = ca.if_else(value < minimum, minimum, value)
            if maximum is not None:
                value = ca.if_else(value > maximum, maximum, value)
            values[variable.var_id] = value
        return values

    def si_outputs(self, x: ca.SX, outputs: Sequence[Variable],
                   constants: Sequence[tuple[str, Variable, ca.SX]] = ()) -> ca.SX:
        """The outputs in SI from the inputs in SI (x, in the order of
        `inputs`), with `constants` (key as for `evaluate`, its variable, the
        value in SI) in place of the file's values."""
        native = {v.var_id: x[k] / si_unit(v).factor for k, v in enumerate(self.inputs)}
        values = self.evaluate(native, {key: value / si_unit(v).factor for key, v, value in constants})
        return ca.vertcat(*[values[v.var_id] * si_unit(v).factor for v in outputs])


def si_unit(variable: Variable) -> units.Unit:
    unit = units.lookup(variable.units)
    if unit is None:
        raise variable.element.error(
            f"units={variable.units!r} is not a known DAVE-ML unit ({', '.join(sorted(units.UNITS))}); "
            "inputs and outputs are converted to SI, so their units must be known "
            "(add it to derive/flightgen_derive/daveml/units.py)")
    return unit


def _identifier(text: str) -> str:
    name = re.sub(r"[^0-9a-z_]+", "_", text.lower()).strip("_")
    return name if name and not name[0].isdigit() else f"t_{name}"


def _float_attribute(element: Element, name: str) -> float | None:
    text = element.attributes.get(name)
    if text is None:
        return None
    try:
        value = float(text)
    except ValueError:
        raise element.error(f"the attribute {name}={text!r} is not a number") from None
    if not math.isfinite(value):
        raise element.error(f"the attribute {name}={text!r} is not finite")
    return value


def _variable(element: Element, function_outputs: set[str]) -> Variable:
    element.only(VARIABLE_CHILDREN, DOCUMENTATION)
    var_id = element.required("varID")
    calculation_element = element.find("calculation")
    calculation = None
    if calculation_element is not None:
        calculation_element.only({"math"}, {"description"})
        math_element = calculation_element.find("math")
        if math_element is None:
            raise calculation_element.error("has no <math>")
        calculation = mathml.parse_math(math_element)
    initial = _float_attribute(element, "initialValue")
    flagged_input = element.find("isInput") is not None
    is_function = var_id in function_outputs
    if flagged_input and (calculation is not None or is_function):
        raise element.error(f"{var_id!r} is flagged <isInput/> but is also computed "
                            f"({'a calculation' if calculation is not None else 'a function output'})")
    if calculation is not None and is_function:
        raise element.error(f"{var_id!r} has a calculation and is also a function's dependentVarRef")
    if flagged_input or (calculation is None and not is_function and initial is None):
        kind = "input"
    elif calculation is not None:
        kind = "calculation"
    elif is_function:
        kind = "function"
    else:
        kind = "constant"
    return Variable(var_id, element.attributes.get("name", var_id), element.attributes.get("units", ""), kind,
                    element.find("isOutput") is not None, initial, _float_attribute(element, "minValue"),
                    _float_attribute(element, "maxValue"), calculation, element)


def _dependencies(variable: Variable, functions: dict[str, tables.Function]) -> list[tuple[str, Element | None, int]]:
    if variable.kind == "calculation":
        return [(v.var_id, None, v.line) for v in mathml.variables(variable.calculation)]
    if variable.kind == "function":
        return [(i.var_id, i.element, i.element.line) for i in functions[variable.var_id].independents]
    return []


def _order(variables: list[Variable], functions: dict[str, tables.Function], path: Path) -> dict[str, Variable]:
    """Variables in dependency order (depth first, file order among equals)."""
    by_id = {v.var_id: v for v in variables}
    done: dict[str, Variable] = {}
    visiting: list[str] = []

    def visit(variable: Variable) -> None:
        if variable.var_id in done:
            return
        if variable.var_id in visiting:
            cycle = " → ".join(visiting[visiting.index(variable.var_id):] + [variable.var_id])
            raise variable.element.error(f"its definition depends on itself: {cycle}")
        visiting.append(variable.var_id)
        for var_id, element, line in _dependencies(variable, functions):
            if var_id not in by_id:
                where = element.tag if element is not None else "ci"
                raise DavemlError(str(path), line, where, f"{var_id!r} is not the varID of any variableDef "
                                  f"(used by {variable.var_id!r})")
            visit(by_id[var_id])
        visiting.pop()
        done[variable.var_id] = variable

    for variable in variables:
        visit(variable)
    return done


def load(path: Path, table_prefix: str | None = None) -> Model:
    """Read and check one DAVE-ML file (every error is a DavemlError).

    `table_prefix` starts the names of its tables (unique among every table
    of a kernel); by default it is made from the file's path.
    """
    if table_prefix is None:
        digest = hashlib.sha1(str(path.resolve()).encode()).hexdigest()[:8]
        table_prefix = _identifier(f"daveml_{path.stem}_{digest}")
    root = parse_file(path)
    root.only(TOP_LEVEL, TOP_LEVEL_DOCUMENTATION)
    header = root.find("fileHeader")
    title = header.attributes.get("name", path.stem) if header is not None else path.stem

    breakpoints: dict[str, tables.Breakpoints] = {}
    for element in root.find_all("breakpointDef"):
        bp = tables.parse_breakpoints(element)
        if bp.bp_id in breakpoints:
            raise element.error(f"bpID {bp.bp_id!r} is defined twice (first on line {breakpoints[bp.bp_id].line})")
        breakpoints[bp.bp_id] = bp
    gridded: dict[str, tables.GriddedTable] = {}
    for k, element in enumerate(root.find_all("griddedTableDef")):
        table = tables.parse_gridded_table(element, f"table_{k}")
        if "gtID" not in element.attributes:
            raise element.error("a top-level griddedTableDef needs a gtID (functions refer to it by gtID)")
        if table.gt_id in gridded:
            raise element.error(f"gtID {table.gt_id!r} is defined twice")
        gridded[table.gt_id] = table
    functions: dict[str, tables.Function] = {}
    for element in root.find_all("function"):
        function = tables.parse_function(element, gridded)
        if function.dependent in functions:
            raise element.error(f"{function.dependent!r} is the dependentVarRef of two functions "
                                f"({functions[function.dependent].name!r} and {function.name!r})")
        if function.own_breakpoints is not None:
            own = function.own_breakpoints
            values = own.values
            if len(values) < 2 or any(not values[i] < values[i + 1] for i in range(len(values) - 1)):
                raise element.error("independentVarPts must hold at least 2 strictly increasing values")
            breakpoints[own.bp_id] = own
        functions[function.dependent] = function

    variables: list[Variable] = []
    seen: dict[str, int] = {}
    for element in root.find_all("variableDef"):
        variable = _variable(element, set(functions))
        if variable.var_id in seen:
            raise element.error(f"varID {variable.var_id!r} is defined twice (first on line {seen[variable.var_id]})")
        seen[variable.var_id] = element.line
        variables.append(variable)
    for dependent, function in functions.items():
        if dependent not in seen:
            raise function.element.error(f"its dependentVarRef {dependent!r} is not the varID of any variableDef")
    ordered = _order(variables, functions, path)
    model = Model(path, title, ordered, functions, breakpoints, [], table_prefix)
    for element in root.find_all("checkData"):
        model.shots.extend(parse_check_data(element, model))
    for function in functions.values():
        model.table(function)            # every table error now, not at first use
    return model
