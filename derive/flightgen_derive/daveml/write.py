"""A model back to DAVE-ML 2.0 text, in the project's own layout.

Used to write the project's copies of published models from their facts
(variables, equations, breakpoints, tables, check data): the header, the
descriptions and the layout are the caller's and this module's, never the
source file's prose. Tables are written top-level with a gtID, values in
DAVE-ML order (last breakpoint set fastest), one row per run of the last set.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence
from xml.sax.saxutils import escape, quoteattr

from . import mathml
from .model import Model, Variable
from .tables import Function

DAVEML_NAMESPACE = "http://daveml.org/2010/DAVEML"
MATHML_NAMESPACE = "http://www.w3.org/1998/Math/MathML"


@dataclass(frozen=True)
class Header:
    """The project's own words for a written file."""

    name: str
    description: str
    source: str          # where the facts come from (repository, commit, path)
    author: str = "flightgen"
    date: str = "2026-12-16"


def number(value: float) -> str:
    text = repr(float(value))
    return text[:-2] if text.endswith(".0") else text


def _attributes(pairs: Sequence[tuple[str, str | None]]) -> str:
    return "".join(f" {key}={quoteattr(value)}" for key, value in pairs if value is not None)


def _math(expression: mathml.Expression, indent: str) -> list[str]:
    deeper = indent + "  "
    if isinstance(expression, mathml.Number):
        return [f"{indent}<cn>{number(expression.value)}</cn>"]
    if isinstance(expression, mathml.Variable):
        return [f"{indent}<ci>{escape(expression.var_id)}</ci>"]
    if isinstance(expression, mathml.Piecewise):
        lines = [f"{indent}<piecewise>"]
        for value, condition in expression.pieces:
            lines += [f"{deeper}<piece>", *_math(value, deeper + "  "), *_math(condition, deeper + "  "),
                      f"{deeper}</piece>"]
        if expression.otherwise is not None:
            lines += [f"{deeper}<otherwise>", *_math(expression.otherwise, deeper + "  "), f"{deeper}</otherwise>"]
        return lines + [f"{indent}</piecewise>"]
    if expression.operator == mathml.ATAN2_CSYMBOL:
        head = f'{deeper}<csymbol definitionURL="http://daveml.org/function_spaces.html#atan2">atan2</csymbol>'
    else:
        head = f"{deeper}<{expression.operator}/>"
    lines = [f"{indent}<apply>", head]
    if expression.degree is not None:
        tag = mathml.QUALIFIERS[expression.operator]
        lines += [f"{deeper}<{tag}>", *_math(expression.degree, deeper + "  "), f"{deeper}</{tag}>"]
    for argument in expression.arguments:
        lines += _math(argument, deeper)
    return lines + [f"{indent}</apply>"]


def _variable(variable: Variable, description: str | None) -> list[str]:
    attributes = _attributes([
        ("name", variable.name), ("varID", variable.var_id), ("units", variable.units),
        ("sign", variable.element.attributes.get("sign")),
        ("initialValue", number(variable.initial_value) if variable.initial_value is not None else None),
        ("minValue", number(variable.minimum) if variable.minimum is not None else None),
        ("maxValue", number(variable.maximum) if variable.maximum is not None else None),
    ])
    body = []
    if description:
        body.append(f"    <description>{escape(description)}</description>")
    if variable.calculation is not None:
        body += ["    <calculation>", f'      <math xmlns="{MATHML_NAMESPACE}">',
                 *_math(variable.calculation, "        "), "      </math>", "    </calculation>"]
    if variable.kind == "input":
        body.append("    <isInput/>")
    if variable.is_output:
        body.append("    <isOutput/>")
    if not body:
        return [f"  <variableDef{attributes}/>"]
    return [f"  <variableDef{attributes}>", *body, "  </variableDef>"]


def _rows(values: Sequence[float], width: int, indent: str) -> list[str]:
    return [indent + ", ".join(number(v) for v in values[i:i + width]) + ("," if i + width < len(values) else "")
            for i in range(0, len(values), width)]


def _function(function: Function) -> list[str]:
    lines = [f"  <function{_attributes([('name', function.name)])}>"]
    for independent in function.independents:
        lines.append("    <independentVarRef" + _attributes([
            ("varID", independent.var_id),
            ("min", number(independent.minimum) if independent.minimum is not None else None),
            ("max", number(independent.maximum) if independent.maximum is not None else None),
            ("extrapolate", independent.extrapolate)]) + "/>")
    lines += [f"    <dependentVarRef{_attributes([('varID', function.dependent)])}/>",
              f"    <functionDefn{_attributes([('name', function.name + '_definition')])}>",
              f"      <griddedTableRef{_attributes([('gtID', function.table.gt_id)])}/>",
              "    </functionDefn>", "  </function>"]
    return lines


def _signal(model: Model, var_id: str, value: float, tolerance: float | None, indent: str) -> list[str]:
    variable = model.variables[var_id]
    lines = [f"{indent}<signal>", f"{indent}  <signalName>{escape(variable.name)}</signalName>",
             f"{indent}  <signalUnits>{escape(variable.units)}</signalUnits>",
             f"{indent}  <signalValue>{number(value)}</signalValue>"]
    if tolerance is not None:
        lines.append(f"{indent}  <tol>{number(tolerance)}</tol>")
    return lines + [f"{indent}</signal>"]


def _check_data(model: Model) -> list[str]:
    if not model.shots:
        return []
    lines = ["  <checkData>"]
    for shot in model.shots:
        lines += [f"    <staticShot{_attributes([('name', shot.name)])}>", "      <checkInputs>"]
        for var_id, value in shot.inputs.items():
            lines += _signal(model, var_id, value, None, "        ")
        lines.append("      </checkInputs>")
        if shot.internal:
            lines.append("      <internalValues>")
            for var_id, value in shot.internal.items():
                lines.append(f"        <signal><varID>{escape(var_id)}</varID>"
                             f"<signalValue>{number(value)}</signalValue></signal>")
            lines.append("      </internalValues>")
        lines.append("      <checkOutputs>")
        for expected in shot.outputs:
            lines += _signal(model, expected.var_id, expected.value, expected.tolerance, "        ")
        lines += ["      </checkOutputs>", "    </staticShot>"]
    return lines + ["  </checkData>"]


def write(model: Model, header: Header, descriptions: dict[str, str] | None = None) -> str:
    """The DAVE-ML text of `model`; `descriptions` maps varIDs to the writer's own words."""
    descriptions = descriptions or {}
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<DAVEfunc xmlns="{DAVEML_NAMESPACE}">',
        f"  <fileHeader{_attributes([('name', header.name)])}>",
        f"    <author{_attributes([('name', header.author)])}/>",
        f"    <creationDate{_attributes([('date', header.date)])}/>",
        f"    <description>{escape(header.description)} Source of the facts: {escape(header.source)}.</description>",
        "  </fileHeader>",
    ]
    for variable in model.variables.values():
        lines += _variable(variable, descriptions.get(variable.var_id))
    written_bp = set()
    for function in model.functions.values():
        for bp_id in function.table.bp_ids:
            if bp_id in written_bp:
                continue
            written_bp.add(bp_id)
            bp = model.breakpoints[bp_id]
            lines += [f"  <breakpointDef{_attributes([('name', bp.name or bp_id), ('bpID', bp_id), ('units', bp.units)])}>",
                      f"    <bpVals>{', '.join(number(v) for v in bp.values)}</bpVals>", "  </breakpointDef>"]
    written_gt = set()
    for function in model.functions.values():
        table = function.table
        if table.gt_id in written_gt:
            continue
        written_gt.add(table.gt_id)
        width = len(model.breakpoints[table.bp_ids[-1]].values)
        lines += [f"  <griddedTableDef{_attributes([('name', table.name or table.gt_id), ('gtID', table.gt_id)])}>",
                  "    <breakpointRefs>",
                  *[f"      <bpRef{_attributes([('bpID', b)])}/>" for b in table.bp_ids],
                  "    </breakpointRefs>", "    <dataTable>", *_rows(table.values, width, "      "),
                  "    </dataTable>", "  </griddedTableDef>"]
    for function in model.functions.values():
        lines += _function(function)
    lines += _check_data(model)
    return "\n".join(lines + ["</DAVEfunc>"]) + "\n"
