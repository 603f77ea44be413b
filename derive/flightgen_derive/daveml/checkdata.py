"""checkData static shots: inputs, expected outputs with their tolerances,
and internal values, as the file states them (in the model's units).

A signal names its variable by <signalName> (the variableDef's name) or
<varID>; its <signalUnits>, when given, must be the variable's units. The
tolerance (<tol>) is absolute; an output signal without one is an error.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from .parse import Element
from .tables import numbers

if TYPE_CHECKING:
    from .model import Model, Variable

DOCUMENTATION = {"description", "provenance", "provenanceRef"}
SIGNAL_CHILDREN = {"signalName", "signalUnits", "signalValue", "tol", "varID"}


@dataclass(frozen=True)
class Expected:
    var_id: str
    value: float
    tolerance: float
    line: int


@dataclass(frozen=True)
class Shot:
    name: str
    line: int
    inputs: dict[str, float]
    outputs: tuple[Expected, ...]
    internal: dict[str, float]


def _signal(element: Element, model: "Model", need_tolerance: bool) -> tuple["Variable", float, float | None]:
    if element.tag != "signal":
        raise element.error("is not a <signal>")
    element.only(SIGNAL_CHILDREN)
    name, var_id = element.find("signalName"), element.find("varID")
    if (name is None) == (var_id is None):
        raise element.error("needs exactly one of <signalName> and <varID>")
    if var_id is not None:
        key = var_id.text.strip()
        variable = model.variables.get(key)
        if variable is None:
            raise var_id.error(f"{key!r} is not the varID of any variableDef")
    else:
        key = name.text.strip()
        matches = [v for v in model.variables.values() if v.name == key]
        if len(matches) != 1:
            raise name.error(f"{key!r} is the name of {len(matches)} variableDefs; a signal must name exactly one")
        variable = matches[0]
    units = element.find("signalUnits")
    if units is not None and units.text.strip() != variable.units:
        raise units.error(f"{units.text.strip()!r} is not the units of {variable.var_id!r} ({variable.units!r})")
    value_element = element.find("signalValue")
    if value_element is None:
        raise element.error("has no <signalValue>")
    value = numbers(value_element)
    if len(value) != 1:
        raise value_element.error("must hold exactly one number")
    tolerance_element = element.find("tol")
    tolerance = None
    if tolerance_element is not None:
        (tolerance,) = numbers(tolerance_element) or (None,)
    if need_tolerance and (tolerance is None or not tolerance >= 0):
        raise element.error(f"the check output {variable.var_id!r} has no non-negative <tol>")
    return variable, value[0], tolerance


def _shot(element: Element, model: "Model") -> Shot:
    element.only({"checkInputs", "internalValues", "checkOutputs"}, DOCUMENTATION)
    name = element.attributes.get("name", f"line {element.line}")
    inputs: dict[str, float] = {}
    given = element.find("checkInputs")
    for signal in given.children if given is not None else []:
        variable, value, _ = _signal(signal, model, False)
        if variable.kind != "input":
            raise signal.error(f"{variable.var_id!r} is a check input but not an input of the model ({variable.kind})")
        inputs[variable.var_id] = value
    missing = [v.var_id for v in model.inputs if v.var_id not in inputs and v.initial_value is None]
    if missing:
        raise element.error(f"shot {name!r} gives no value for the inputs {', '.join(missing)} "
                            "(and they have no initialValue)")
    for v in model.inputs:
        inputs.setdefault(v.var_id, v.initial_value)  # type: ignore[arg-type]
    internal: dict[str, float] = {}
    section = element.find("internalValues")
    for signal in section.children if section is not None else []:
        variable, value, _ = _signal(signal, model, False)
        internal[variable.var_id] = value
    outputs = []
    section = element.find("checkOutputs")
    if section is None or not section.children:
        raise element.error(f"shot {name!r} has no <checkOutputs>")
    for signal in section.children:
        variable, value, tolerance = _signal(signal, model, True)
        outputs.append(Expected(variable.var_id, value, tolerance, signal.line))  # type: ignore[arg-type]
    return Shot(name, element.line, inputs, tuple(outputs), internal)


def parse_check_data(element: Element, model: "Model") -> list[Shot]:
    element.only({"staticShot"}, DOCUMENTATION)
    return [_shot(shot, model) for shot in element.find_all("staticShot")]
