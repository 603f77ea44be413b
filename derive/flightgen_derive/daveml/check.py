"""Check data against the SX: each static shot's inputs through the kernel's
own function (SI in, SI out, as exported), compared in the file's units to
the file's absolute tolerance."""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

from .manifest import Imported
from .model import si_unit


@dataclass(frozen=True)
class Result:
    shot: str
    shot_line: int
    var_id: str
    actual: float
    expected: float
    tolerance: float

    @property
    def error(self) -> float:
        return abs(self.actual - self.expected)

    @property
    def passed(self) -> bool:
        return self.error <= self.tolerance     # NaN fails

    def describe(self, file: str) -> str:
        return (f"{file}:{self.shot_line}: shot {self.shot!r}: {self.var_id} = {self.actual!r}, the file says "
                f"{self.expected!r} ± {self.tolerance!r} (off by {self.error:.3g})")


def function(item: Imported) -> ca.Function:
    x = ca.SX.sym("x", len(item.model.inputs))
    return ca.Function(item.kernel, [x], [item.model.si_outputs(x, item.outputs)], ["x"], ["y"])


def run_shots(item: Imported) -> list[Result]:
    """One result per checked output of every shot (outputs not kernel outputs are not checked)."""
    f = function(item)
    index = {v.var_id: k for k, v in enumerate(item.outputs)}
    results = []
    for shot in item.model.shots:
        x = [shot.inputs[v.var_id] * si_unit(v).factor for v in item.model.inputs]
        y = [float(v) for v in ca.DM(f(ca.DM(x))).nonzeros()]
        for expected in shot.outputs:
            if expected.var_id in index:
                k = index[expected.var_id]
                native = y[k] / si_unit(item.outputs[k]).factor
                results.append(Result(shot.name, shot.line, expected.var_id, native, expected.value,
                                      expected.tolerance))
    return results
