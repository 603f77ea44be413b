"""The aircraft model: exact α̇, the implicit force equations, reuse of the
rigid body, and the air-data kernel against an independent reference."""

from __future__ import annotations

import math
import random
import unittest
from typing import Iterator

import casadi as ca

from flightgen_derive.aircraft import AIR_DATA_OUTPUTS, PARAMETER_NAMES
from flightgen_derive.kernels import KERNELS_BY_NAME

from .reference_aircraft import forces_and_moments, named
from .support import aircraft_controls, aircraft_parameters, aircraft_state, evaluate

POINTS = 200
AIR_DATA_NAMES = tuple(name for name, _ in AIR_DATA_OUTPUTS)


def alpha_dot_of(x: list[float], xdot: list[float]) -> float:
    u, w, u_dot, w_dot = x[0], x[2], xdot[0], xdot[2]
    return (u * w_dot - w * u_dot) / (u * u + w * w)


class AircraftTest(unittest.TestCase):
    xdot: ca.Function
    air_data: ca.Function
    rigid_body: ca.Function

    @classmethod
    def setUpClass(cls) -> None:
        cls.xdot = KERNELS_BY_NAME["aircraft_xdot"].build()
        cls.air_data = KERNELS_BY_NAME["aircraft_air_data"].build()
        cls.rigid_body = KERNELS_BY_NAME["rigid_body_xdot"].build()

    def points(self, seed: int) -> Iterator[tuple[list[float], list[float], list[float]]]:
        rng = random.Random(seed)
        for _ in range(POINTS):
            yield aircraft_state(rng), aircraft_controls(rng), aircraft_parameters(rng)

    def test_parameter_table_has_44_names(self) -> None:
        self.assertEqual(len(PARAMETER_NAMES), 44)
        self.assertEqual(len(set(PARAMETER_NAMES)), 44)
        self.assertEqual(len(AIR_DATA_NAMES), 22)

    def test_solved_derivatives_satisfy_the_implicit_force_equations(self) -> None:
        """Plug ẋ back in: with α̇ from the solved u̇, ẇ, the forces evaluated at
        that α̇ satisfy X − m g sinθ = m (u̇ + q w − r v) and the Z equation."""
        for x, u, p in self.points(40):
            (xdot,) = evaluate(self.xdot, x, u, p)
            alpha_dot = alpha_dot_of(x, xdot)
            f = forces_and_moments(x, u, p, alpha_dot)
            m, g = named(p)["mass"], named(p)["g"]
            uu, v, w, pr, q, r, phi, theta = x[:8]
            residual_x = f["X"] - m * g * math.sin(theta) - m * (xdot[0] + q * w - r * v)
            residual_z = f["Z"] + m * g * math.cos(theta) * math.cos(phi) - m * (xdot[2] + pr * v - q * uu)
            scale = max(abs(f["X"]), abs(f["Z"]), m * g)
            self.assertLessEqual(abs(residual_x) / scale, 1e-12)
            self.assertLessEqual(abs(residual_z) / scale, 1e-12)

    def test_alpha_dot_output_is_the_exact_rate(self) -> None:
        for x, u, p in self.points(41):
            (xdot,), (y,) = evaluate(self.xdot, x, u, p), evaluate(self.air_data, x, u, p)
            expected = alpha_dot_of(x, xdot)
            self.assertAlmostEqual(y[AIR_DATA_NAMES.index("alpha_dot")], expected, delta=1e-12 * max(1.0, abs(expected)))

    def test_air_data_equals_independent_reference(self) -> None:
        for x, u, p in self.points(42):
            (y,) = evaluate(self.air_data, x, u, p)
            reference = forces_and_moments(x, u, p, y[AIR_DATA_NAMES.index("alpha_dot")])
            for name, value in zip(AIR_DATA_NAMES, y, strict=True):
                expected = reference[name]
                self.assertLessEqual(abs(value - expected), 1e-11 * max(1.0, abs(expected)),
                                     f"{name}: {value} vs {expected}")

    def test_aircraft_is_the_rigid_body_under_its_forces(self) -> None:
        """ẋ of the aircraft equals rigid_body_xdot driven by the aircraft's own
        total force and moment (the aircraft reuses the section 4.1 equations)."""
        index = {name: AIR_DATA_NAMES.index(name) for name in ("X", "Y", "Z", "L", "M", "N")}
        for x, u, p in self.points(43):
            (xdot,), (y,) = evaluate(self.xdot, x, u, p), evaluate(self.air_data, x, u, p)
            k = named(p)
            forces = [y[index[name]] for name in ("X", "Y", "Z", "L", "M", "N")]
            (expected,) = evaluate(self.rigid_body, x, forces, [k["mass"], k["g"], k["ix"], k["iy"], k["iz"], k["ixz"]])
            for group in (slice(0, 3), slice(3, 6), slice(6, 9), slice(9, 12)):
                norm = max(max(map(abs, expected[group])), 1e-300)
                error = max(abs(a - e) for a, e in zip(xdot[group], expected[group])) / norm
                self.assertLessEqual(error, 1e-12, f"{group}: {xdot[group]} vs {expected[group]}")

    def test_drag_does_not_depend_on_elevator_or_pitch_rate(self) -> None:
        air = KERNELS_BY_NAME["aircraft_air_data"]
        model = air.model()
        drag = model.outputs["y"][AIR_DATA_NAMES.index("CD")]
        self.assertFalse(ca.depends_on(drag, model.u[0]))
        self.assertFalse(ca.depends_on(drag, model.x[4]))


if __name__ == "__main__":
    unittest.main()
