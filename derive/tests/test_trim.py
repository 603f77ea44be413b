"""The trim kernel is the aircraft model at the trim state, and its Jacobian
is the derivative through the state construction."""

from __future__ import annotations

import math
import random
import unittest

from flightgen_derive import trim
from flightgen_derive.kernels import KERNELS_BY_NAME

from . import support


class TrimKernelTest(unittest.TestCase):
    def setUp(self) -> None:
        self.trim = KERNELS_BY_NAME["aircraft_trim"].build()
        self.xdot = KERNELS_BY_NAME["aircraft_xdot"].build()
        self.rng = random.Random(0x7A1)

    def point(self) -> tuple[list[float], list[float], list[float]]:
        rng = self.rng
        z = [rng.uniform(-0.1, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(0.0, 1.0)]
        c = [rng.uniform(60.0, 300.0), rng.uniform(0.0, 30_000.0), rng.uniform(-0.3, 0.3)]
        return z, c, support.aircraft_parameters(rng)

    def test_residual_is_the_aircraft_state_derivative_at_the_trim_state(self) -> None:
        for _ in range(50):
            z, c, p = self.point()
            alpha, speed = z[0], c[0]
            x = [0.0] * 12
            x[0], x[2] = speed * math.cos(alpha), speed * math.sin(alpha)
            x[7], x[11] = alpha + c[2], -c[1]
            u = [z[1], 0.0, 0.0, z[2]]
            xdot = self.xdot(x, u, p).full().ravel()
            r = self.trim(z, c, p)[0].full().ravel()
            for k, row in enumerate(trim.RESIDUAL_STATES):
                self.assertAlmostEqual(r[k], xdot[row], delta=1e-12 * max(1.0, abs(xdot[row])))

    def test_jacobian_matches_central_differences(self) -> None:
        for _ in range(20):
            z, c, p = self.point()
            jacobian = self.trim(z, c, p)[1].full()
            for j in range(3):
                h = 1e-6 * max(1.0, abs(z[j]))
                plus, minus = list(z), list(z)
                plus[j] += h
                minus[j] -= h
                difference = (self.trim(plus, c, p)[0] - self.trim(minus, c, p)[0]).full().ravel() / (2 * h)
                for i in range(3):
                    scale = max(1.0, abs(jacobian[i, j]))
                    self.assertLessEqual(abs(difference[i] - jacobian[i, j]), 1e-6 * scale, (i, j))


if __name__ == "__main__":
    unittest.main()
