"""Every Jacobian kernel against central finite differences of its xdot kernel."""

from __future__ import annotations

import random
import unittest

import casadi as ca

from flightgen_derive.kernels import KERNELS, KERNELS_BY_NAME, Kernel

from .points import random_inputs
from .support import dense_column_major, evaluate

POINTS = 10
# Central differences: truncation O(h²) relative to the entry, rounding
# O(ε |ẋ| / h) absolute. h relative 1e-5 puts both far below the tolerances,
# which still catch an entry wrong by 1e-5 of itself.
RELATIVE_STEP = 1e-5
TOLERANCE = 1e-6
ROUNDING = 1e-13
ABSOLUTE = 1e-9

JACOBIAN_INPUT = {"dxdot_dx": "x", "dxdot_du": "u"}


def xdot_kernel_for(kernel: Kernel) -> Kernel:
    family = kernel.name.rsplit("_", 1)[0] if kernel.name.endswith("_fused") else kernel.name.rsplit("_", 2)[0]
    return KERNELS_BY_NAME[f"{family}_xdot"]


class FiniteDifferenceTest(unittest.TestCase):
    def check(self, kernel: Kernel, rng: random.Random) -> None:
        function = kernel.build()
        xdot_function = xdot_kernel_for(kernel).build()
        input_names = [info.name for info in kernel.inputs]
        for _ in range(POINTS):
            arguments = random_inputs(kernel, rng)
            results = evaluate(function, *arguments)
            (center,) = evaluate(xdot_function, *arguments)
            for index, info in enumerate(kernel.outputs):
                if info.name not in JACOBIAN_INPUT:
                    continue
                wrt = input_names.index(JACOBIAN_INPUT[info.name])
                jacobian = dense_column_major(function, index, results[index])
                for column, value in enumerate(arguments[wrt]):
                    step = RELATIVE_STEP * max(1.0, abs(value))
                    plus = [list(a) for a in arguments]
                    minus = [list(a) for a in arguments]
                    plus[wrt][column] += step
                    minus[wrt][column] -= step
                    (high,) = evaluate(xdot_function, *plus)
                    (low,) = evaluate(xdot_function, *minus)
                    for row in range(len(center)):
                        difference = (high[row] - low[row]) / (2 * step)
                        ad = jacobian[row][column]
                        rounding = ROUNDING * max(1.0, abs(center[row])) / step
                        allowed = TOLERANCE * max(abs(ad), abs(difference)) + rounding + ABSOLUTE
                        self.assertLessEqual(
                            abs(ad - difference), allowed,
                            f"{kernel.name} {info.name}[{row}, {column}]: AD {jacobian[row][column]} FD {difference}",
                        )

    def test_every_jacobian_kernel(self) -> None:
        rng = random.Random(20)
        checked = 0
        for kernel in KERNELS:
            if any(info.name in JACOBIAN_INPUT for info in kernel.outputs):
                with self.subTest(kernel=kernel.name):
                    self.check(kernel, rng)
                    checked += 1
        self.assertGreater(checked, 0)

    def test_fused_outputs_equal_separate_kernels(self) -> None:
        rng = random.Random(21)
        for kernel in KERNELS:
            if not kernel.name.endswith("_fused"):
                continue
            family = kernel.name[: -len("_fused")]
            fused = kernel.build()
            for _ in range(POINTS):
                arguments = random_inputs(kernel, rng)
                results = evaluate(fused, *arguments)
                for index, info in enumerate(kernel.outputs):
                    separate = KERNELS_BY_NAME.get(f"{family}_{info.name}")
                    if separate is None:
                        continue
                    (expected,) = evaluate(separate.build(), *arguments)
                    self.assertEqual(fused.sparsity_out(index).get_triplet(), separate.build().sparsity_out(0).get_triplet())
                    for a, e in zip(results[index], expected, strict=True):
                        self.assertAlmostEqual(a, e, delta=1e-13 * max(1.0, abs(e)), msg=f"{kernel.name} {info.name}")


if __name__ == "__main__":
    unittest.main()
