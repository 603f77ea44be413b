"""MathML content (the subset DAVE-ML 2.0 calculations use) → expression tree → SX.

The tree keeps MathML's own operator names, so `write.py` can write it back.
Supported (docs/daveml.md): `apply` with the operators of OPERATORS below,
`ci` (a varID), `cn` (a real number), `piecewise`/`piece`/`otherwise`,
`csymbol` atan2 (DAVE-ML's function space), and the constants `pi`,
`exponentiale`, `true`, `false`. Anything else is a `DavemlError`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

import casadi as ca

from .parse import Element

ATAN2_CSYMBOL = "atan2"


@dataclass(frozen=True)
class Number:
    value: float


@dataclass(frozen=True)
class Variable:
    var_id: str
    line: int


@dataclass(frozen=True)
class Apply:
    operator: str               # the MathML element name, or "atan2"
    arguments: tuple["Expression", ...]
    degree: "Expression | None" = None    # root's degree, log's logbase


@dataclass(frozen=True)
class Piecewise:
    pieces: tuple[tuple["Expression", "Expression"], ...]   # (value, condition)
    otherwise: "Expression | None"


Expression = Number | Variable | Apply | Piecewise


def _nary(f: Callable[[ca.SX, ca.SX], ca.SX]) -> Callable[[Sequence[ca.SX]], ca.SX]:
    def apply(arguments: Sequence[ca.SX]) -> ca.SX:
        result = arguments[0]
        for argument in arguments[1:]:
            result = f(result, argument)
        return result
    return apply


def _chain(f: Callable[[ca.SX, ca.SX], ca.SX]) -> Callable[[Sequence[ca.SX]], ca.SX]:
    """MathML relations are n-ary: a < b < c is (a < b) and (b < c)."""
    def apply(arguments: Sequence[ca.SX]) -> ca.SX:
        result = f(arguments[0], arguments[1])
        for left, right in zip(arguments[1:], arguments[2:]):
            result = ca.logic_and(result, f(left, right))
        return result
    return apply


def _unary(f: Callable[[ca.SX], ca.SX]) -> Callable[[Sequence[ca.SX]], ca.SX]:
    return lambda arguments: f(arguments[0])


def _abs(x: ca.SX) -> ca.SX:
    """|x| with the right-hand derivative at 0 (+1), where fabs's AD gives
    sign(0) = 0. Odd-symmetric forms such as the NESC F-16's
    `β < 0 ? −T(|β|) : T(|β|)` then have their table's true slope at β = 0,
    where trims and linearisations are (docs/daveml.md, "The supported
    subset"). Same value as fabs everywhere, NaN included."""
    return ca.if_else(x < 0, -x, x)


def _minus(arguments: Sequence[ca.SX]) -> ca.SX:
    return -arguments[0] if len(arguments) == 1 else arguments[0] - arguments[1]


# name → (smallest, largest number of arguments (None: any), SX form)
OPERATORS: dict[str, tuple[int, int | None, Callable[[Sequence[ca.SX]], ca.SX]]] = {
    "plus": (1, None, _nary(lambda a, b: a + b)),
    "times": (1, None, _nary(lambda a, b: a * b)),
    "minus": (1, 2, _minus),
    "divide": (2, 2, lambda a: a[0] / a[1]),
    "power": (2, 2, lambda a: a[0] ** a[1]),
    "abs": (1, 1, _unary(_abs)),
    "sin": (1, 1, _unary(ca.sin)),
    "cos": (1, 1, _unary(ca.cos)),
    "tan": (1, 1, _unary(ca.tan)),
    "arcsin": (1, 1, _unary(ca.asin)),
    "arccos": (1, 1, _unary(ca.acos)),
    "arctan": (1, 1, _unary(ca.atan)),
    "sinh": (1, 1, _unary(ca.sinh)),
    "cosh": (1, 1, _unary(ca.cosh)),
    "tanh": (1, 1, _unary(ca.tanh)),
    "exp": (1, 1, _unary(ca.exp)),
    "ln": (1, 1, _unary(ca.log)),
    "floor": (1, 1, _unary(ca.floor)),
    "ceiling": (1, 1, _unary(ca.ceil)),
    "min": (1, None, _nary(ca.fmin)),
    "max": (1, None, _nary(ca.fmax)),
    "eq": (2, None, _chain(lambda a, b: a == b)),
    "neq": (2, 2, lambda a: a[0] != a[1]),
    "lt": (2, None, _chain(lambda a, b: a < b)),
    "leq": (2, None, _chain(lambda a, b: a <= b)),
    "gt": (2, None, _chain(lambda a, b: a > b)),
    "geq": (2, None, _chain(lambda a, b: a >= b)),
    "and": (1, None, _nary(ca.logic_and)),
    "or": (1, None, _nary(ca.logic_or)),
    "not": (1, 1, _unary(ca.logic_not)),
    ATAN2_CSYMBOL: (2, 2, lambda a: ca.atan2(a[0], a[1])),
    # root and log take their degree / logbase qualifier separately
    "root": (1, 1, _unary(ca.sqrt)),
    "log": (1, 1, _unary(lambda x: ca.log(x) / math.log(10.0))),
}
CONSTANTS: dict[str, float] = {"pi": math.pi, "exponentiale": math.e, "true": 1.0, "false": 0.0}
QUALIFIERS = {"root": "degree", "log": "logbase"}


# --- MathML → tree ---------------------------------------------------------------

def parse_math(math_element: Element) -> Expression:
    """The expression of a <math> element (exactly one child)."""
    if len(math_element.children) != 1:
        raise math_element.error(f"must hold exactly one expression, found {len(math_element.children)} elements")
    return parse_expression(math_element.children[0])


def _number(element: Element) -> Number:
    kind = element.attributes.get("type", "real")
    if kind not in ("real", "integer") or element.children:
        raise element.error(f"only real and integer numbers are supported (type {kind!r}; "
                            "write e-notation as 1.5e3 in the text)")
    try:
        return Number(float(element.text.strip()))
    except ValueError:
        raise element.error(f"{element.text.strip()!r} is not a number") from None


def parse_expression(element: Element) -> Expression:
    if element.tag == "cn":
        return _number(element)
    if element.tag == "ci":
        name = element.text.strip()
        if not name:
            raise element.error("is empty; it must name a variable's varID")
        return Variable(name, element.line)
    if element.tag in CONSTANTS:
        return Number(CONSTANTS[element.tag])
    if element.tag == "piecewise":
        return _piecewise(element)
    if element.tag == "apply":
        return _apply(element)
    raise element.error("is not a supported MathML element (see docs/daveml.md, \"The supported subset\")")


def _piecewise(element: Element) -> Piecewise:
    pieces: list[tuple[Expression, Expression]] = []
    otherwise: Expression | None = None
    for child in element.children:
        if child.tag == "piece" and otherwise is None:
            if len(child.children) != 2:
                raise child.error(f"must hold a value and a condition, found {len(child.children)} elements")
            pieces.append((parse_expression(child.children[0]), parse_expression(child.children[1])))
        elif child.tag == "otherwise" and otherwise is None:
            if len(child.children) != 1:
                raise child.error(f"must hold exactly one expression, found {len(child.children)} elements")
            otherwise = parse_expression(child.children[0])
        else:
            raise child.error("is not allowed here: <piecewise> holds <piece> elements, then at most one <otherwise>")
    if not pieces:
        raise element.error("has no <piece>")
    return Piecewise(tuple(pieces), otherwise)


def _operator_name(element: Element) -> str:
    if element.tag == "csymbol":
        url = element.attributes.get("definitionURL", "")
        if element.text.strip() == ATAN2_CSYMBOL or url.endswith("#" + ATAN2_CSYMBOL):
            return ATAN2_CSYMBOL
        raise element.error(f"csymbol {element.text.strip()!r} ({url}) is not supported; only atan2 is")
    if element.tag not in OPERATORS or element.children:
        raise element.error("is not a supported MathML operator (see docs/daveml.md, \"The supported subset\")")
    return element.tag


def _apply(element: Element) -> Expression:
    if not element.children:
        raise element.error("is empty; it needs an operator")
    head, *rest = element.children
    if head.tag == "piecewise" and not rest:
        return _piecewise(head)          # DAVE-ML files wrap piecewise in apply
    operator = _operator_name(head)
    qualifier: Expression | None = None
    arguments = []
    for child in rest:
        if child.tag == QUALIFIERS.get(operator):
            if qualifier is not None or len(child.children) != 1:
                raise child.error("must appear once and hold one expression")
            qualifier = parse_expression(child.children[0])
        else:
            arguments.append(parse_expression(child))
    low, high, _ = OPERATORS[operator]
    if len(arguments) < low or (high is not None and len(arguments) > high):
        expected = f"{low}" if low == high else f"{low} or more" if high is None else f"{low} to {high}"
        raise element.error(f"<{operator}> takes {expected} arguments, found {len(arguments)}")
    return Apply(operator, tuple(arguments), qualifier)


# --- tree → SX ---------------------------------------------------------------------

def variables(expression: Expression) -> list[Variable]:
    """Every variable reference, in order of appearance."""
    if isinstance(expression, Variable):
        return [expression]
    if isinstance(expression, Apply):
        found = [v for a in expression.arguments for v in variables(a)]
        return found + (variables(expression.degree) if expression.degree is not None else [])
    if isinstance(expression, Piecewise):
        found = [v for value, condition in expression.pieces for v in variables(value) + variables(condition)]
        return found + (variables(expression.otherwise) if expression.otherwise is not None else [])
    return []


def to_sx(expression: Expression, values: Mapping[str, ca.SX]) -> ca.SX:
    """The SX of an expression; `values` maps every varID it reads to its SX."""
    if isinstance(expression, Number):
        return ca.SX(expression.value)
    if isinstance(expression, Variable):
        return values[expression.var_id]
    if isinstance(expression, Piecewise):
        # No true piece and no otherwise: MathML leaves it undefined; NaN says so.
        result = to_sx(expression.otherwise, values) if expression.otherwise is not None else ca.SX(math.nan)
        for value, condition in reversed(expression.pieces):
            result = ca.if_else(to_sx(condition, values), to_sx(value, values), result)
        return result
    arguments = [to_sx(a, values) for a in expression.arguments]
    if expression.operator == "root" and expression.degree is not None:
        return arguments[0] ** (1.0 / to_sx(expression.degree, values))
    if expression.operator == "log" and expression.degree is not None:
        return ca.log(arguments[0]) / ca.log(to_sx(expression.degree, values))
    return OPERATORS[expression.operator][2](arguments)
