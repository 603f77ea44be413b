"""The F-16 kernels as a CasADi user would build them, for scripts/bench.

The model is derive's own (`flightgen_derive.f16.state_derivative`, the same
equations, the same SX graph apart from the lookups, the same Function options
as derive's kernel registry); only the tables differ in how they are built:
each is a plain ``ca.interpolant(name, 'linear', grids, values)`` with
CasADi's default options, the form a CasADi user writes, called with SX
arguments. Derive's tables (`flightgen_derive.tables.interpolant`) are the
same interpolants with ``lookup_mode: binary`` for the IR's breakpoint rule.
The grids and values come from the project's files (derive/tables/f16/), so
the data is the project's, odd extension of CL and CN included.

Facts this relies on, measured with CasADi 3.8.2 (source:
/work/shared/casadi-tables.md, §1 and §2; restated in docs/performance.md,
"F-16 kernels"):

- a ``'linear'`` interpolant called with SX arguments stays one opaque
  ``OP_CALL`` per lookup in the SX graph (``expand()`` leaves it), and
  ``ca.jacobian`` differentiates it through ``fwd1_wrap_<name>`` calls, one
  per seed direction, with exact piecewise-constant slopes;
- beyond the outer breakpoints it extrapolates the end segments linearly,
  which is the project's ``edge = "linear"`` rule, the rule of all 21 F-16
  tables (derive/flightgen_derive/tables.py; checked below);
- CasADi's C generator emits each lookup as a call of its generic
  ``casadi_interpn`` (and its Jacobian wrappers), not as inline arithmetic.
"""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path
from typing import Callable

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "derive"))

import casadi as ca  # noqa: E402

from flightgen_derive import f16, kernels  # noqa: E402

KERNEL_NAMES: tuple[str, ...] = ("f16_xdot", "f16_dxdot_dx", "f16_dxdot_du", "f16_fused")


class UserTables:
    """The F-16's tables as plain CasADi linear interpolants, looked up by
    the book's name like `f16.Tables` (`data.cx(alpha_deg, elevator_deg)`)."""

    def __init__(self, data: f16.Tables) -> None:
        self._lookups: dict[str, Callable[..., ca.SX]] = {}
        for name, table in data.by_name.items():
            if table.edge != "linear":
                raise ValueError(f"table {name!r}: edge {table.edge!r}; CasADi's linear interpolant "
                                 "extrapolates, so only 'linear' tables have CasADi's form unchanged")
            function = ca.interpolant(f"user_{name}", "linear",
                                      [list(axis.breakpoints) for axis in table.axes], list(table.values))
            self._lookups[name] = _caller(function)

    def __getattr__(self, name: str) -> Callable[..., ca.SX]:
        try:
            return self.__dict__["_lookups"][name]
        except KeyError:
            raise AttributeError(name) from None


def _caller(function: ca.Function) -> Callable[..., ca.SX]:
    return lambda *arguments: function(ca.vertcat(*arguments))


def user_model() -> kernels.Model:
    """ẋ, ∂ẋ/∂x, ∂ẋ/∂u of the F-16 with CasADi-form tables."""
    x, u, p = ca.SX.sym("x", 13), ca.SX.sym("u", 4), ca.SX.sym("p", len(f16.PARAMETERS))
    xdot = f16.state_derivative(x, u, p, UserTables(f16.Tables.load()))  # type: ignore[arg-type]
    return kernels.with_jacobians(x, u, p, xdot)


def build(name: str) -> ca.Function:
    """The kernel `name` of derive's registry (same inputs, outputs, options)
    with CasADi-form tables."""
    if name not in KERNEL_NAMES:
        raise KeyError(f"{name!r} is not an F-16 kernel ({', '.join(KERNEL_NAMES)})")
    return dataclasses.replace(kernels.KERNELS_BY_NAME[name], model=user_model).build()
