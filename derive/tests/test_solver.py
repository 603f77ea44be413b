"""The kernels for solvers (solver.py, docs/mpc.md) against CasADi's own
evaluation of the aircraft's ẋ and of its Jacobians, and against central
differences.

Tolerances, relative to max(1, |expected|) entry by entry: a product or a
step against the same arithmetic done from CasADi's ẋ and Jacobian values,
1e-12 (the operations differ only in order); a Jacobian or a Hessian against
central differences, test_jacobians.py's rule (1e-6 of the entry, plus the
rounding of the difference)."""

from __future__ import annotations

import random
import unittest
from typing import Sequence

from flightgen_derive.kernels import KERNELS_BY_NAME

from .points import random_inputs
from .support import dense_column_major, evaluate

POINTS = 10
EXACT = 1e-12
RELATIVE_STEP = 1e-5
TOLERANCE = 1e-6
ROUNDING = 1e-13
ABSOLUTE = 1e-9


def build(name: str):
    return KERNELS_BY_NAME[name].build()


def matrix_times(matrix: list[list[float]], vector: Sequence[float]) -> list[float]:
    return [sum(a * b for a, b in zip(row, vector, strict=True)) for row in matrix]


def transpose_times(matrix: list[list[float]], vector: Sequence[float]) -> list[float]:
    return [sum(matrix[i][j] * vector[i] for i in range(len(matrix))) for j in range(len(matrix[0]))]


def rk4(xdot, x: list[float], u: list[float], p: list[float], h: float) -> list[float]:
    def f(state: list[float]) -> list[float]:
        return evaluate(xdot, state, u, p)[0]
    k1 = f(x)
    k2 = f([a + h / 2 * b for a, b in zip(x, k1)])
    k3 = f([a + h / 2 * b for a, b in zip(x, k2)])
    k4 = f([a + h * b for a, b in zip(x, k3)])
    return [a + h / 6 * (b + 2 * c + 2 * d + e) for a, b, c, d, e in zip(x, k1, k2, k3, k4)]


class SolverKernelTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        cls.xdot, cls.fused = build("aircraft_xdot"), build("aircraft_fused")

    def assert_close(self, actual: Sequence[float], expected: Sequence[float], what: str) -> None:
        for k, (a, e) in enumerate(zip(actual, expected, strict=True)):
            self.assertLessEqual(abs(a - e), EXACT * max(1.0, abs(e)), f"{what}[{k}]: {a} vs {e}")

    def assert_difference(self, ad: float, high: float, low: float, step: float, center: float, what: str) -> None:
        difference = (high - low) / (2 * step)
        allowed = TOLERANCE * max(abs(ad), abs(difference)) + ROUNDING * max(1.0, abs(center)) / step + ABSOLUTE
        self.assertLessEqual(abs(ad - difference), allowed, f"{what}: AD {ad} FD {difference}")

    def jacobians(self, x, u, p) -> tuple[list[list[float]], list[list[float]]]:
        results = evaluate(self.fused, x, u, p)
        return dense_column_major(self.fused, 1, results[1]), dense_column_major(self.fused, 2, results[2])

    def test_forward_product_is_the_jacobian_times_the_direction(self) -> None:
        kernel, rng = KERNELS_BY_NAME["aircraft_xdot_jvp"], random.Random(27)
        for _ in range(POINTS):
            x, u, p, dx, du = random_inputs(kernel, rng)
            a, b = self.jacobians(x, u, p)
            expected = [s + t for s, t in zip(matrix_times(a, dx), matrix_times(b, du))]
            self.assert_close(evaluate(kernel.build(), x, u, p, dx, du)[0], expected, "jvp")

    def test_reverse_product_is_the_transposed_jacobian_times_the_multiplier(self) -> None:
        kernel, rng = KERNELS_BY_NAME["aircraft_xdot_vjp"], random.Random(28)
        for _ in range(POINTS):
            x, u, p, lam = random_inputs(kernel, rng)
            a, b = self.jacobians(x, u, p)
            vjp_x, vjp_u = evaluate(kernel.build(), x, u, p, lam)
            self.assert_close(vjp_x, transpose_times(a, lam), "vjp_x")
            self.assert_close(vjp_u, transpose_times(b, lam), "vjp_u")

    def test_rk4_step_is_four_stages_of_xdot(self) -> None:
        kernel, rng = KERNELS_BY_NAME["aircraft_rk4_step"], random.Random(29)
        for _ in range(POINTS):
            x, u, p, (h,) = random_inputs(kernel, rng)
            self.assert_close(evaluate(kernel.build(), x, u, p, [h])[0], rk4(self.xdot, x, u, p, h), "x_next")

    def test_rk4_step_jacobians_equal_central_differences_of_the_step(self) -> None:
        kernel, rng = KERNELS_BY_NAME["aircraft_rk4_step_jacobians"], random.Random(30)
        function, step = kernel.build(), build("aircraft_rk4_step")
        for _ in range(3):
            arguments = random_inputs(kernel, rng)
            results = evaluate(function, *arguments)
            for output, wrt in ((1, 0), (2, 1)):
                jacobian = dense_column_major(function, output, results[output])
                for column, value in enumerate(arguments[wrt]):
                    h = RELATIVE_STEP * max(1.0, abs(value))
                    plus, minus = [list(a) for a in arguments], [list(a) for a in arguments]
                    plus[wrt][column] += h
                    minus[wrt][column] -= h
                    (high,), (low,) = evaluate(step, *plus), evaluate(step, *minus)
                    for row in range(len(high)):
                        self.assert_difference(jacobian[row][column], high[row], low[row], h, results[0][row],
                                               f"{kernel.outputs[output].name}[{row}, {column}]")

    def test_rk4_step_reverse_product_is_the_transposed_step_jacobian(self) -> None:
        kernel, rng = KERNELS_BY_NAME["aircraft_rk4_step_vjp"], random.Random(31)
        jacobians = build("aircraft_rk4_step_jacobians")
        for _ in range(POINTS):
            x, u, p, h, lam = random_inputs(kernel, rng)
            results = evaluate(jacobians, x, u, p, h)
            a, b = (dense_column_major(jacobians, k, results[k]) for k in (1, 2))
            vjp_x, vjp_u = evaluate(kernel.build(), x, u, p, h, lam)
            self.assert_close(vjp_x, transpose_times(a, lam), "vjp_x")
            self.assert_close(vjp_u, transpose_times(b, lam), "vjp_u")

    def test_hessian_is_symmetric_and_the_jacobian_of_the_gradient(self) -> None:
        kernel, rng = KERNELS_BY_NAME["aircraft_lagrangian_hessian"], random.Random(32)
        function, gradient = kernel.build(), build("aircraft_xdot_vjp")
        for _ in range(3):
            x, u, p, lam = random_inputs(kernel, rng)
            hessian = dense_column_major(function, 0, evaluate(function, x, u, p, lam)[0])
            z, n = [*x, *u], len(x)
            center = [g for part in evaluate(gradient, x, u, p, lam) for g in part]
            for column, value in enumerate(z):
                self.assert_close([hessian[i][column] for i in range(len(z))], hessian[column], "symmetry")
                h = RELATIVE_STEP * max(1.0, abs(value))
                plus, minus = list(z), list(z)
                plus[column] += h
                minus[column] -= h
                high = [g for part in evaluate(gradient, plus[:n], plus[n:], p, lam) for g in part]
                low = [g for part in evaluate(gradient, minus[:n], minus[n:], p, lam) for g in part]
                for row in range(len(z)):
                    self.assert_difference(hessian[row][column], high[row], low[row], h, center[row],
                                           f"hessian[{row}, {column}]")


if __name__ == "__main__":
    unittest.main()
