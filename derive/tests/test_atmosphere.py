"""U.S. Standard Atmosphere 1976 against published values and its own layers."""

from __future__ import annotations

import random
import unittest

import casadi as ca

from flightgen_derive import atmosphere

from .reference_aircraft import atmosphere as reference_atmosphere

# (geopotential altitude m, T K, p Pa, ρ kg/m³) from the published 1976 tables.
PUBLISHED = (
    (0.0, 288.15, 101_325.0, 1.2250),
    (5_000.0, 255.65, 54_019.9, 0.73612),
    (11_000.0, 216.65, 22_632.1, 0.36392),
    (15_000.0, 216.65, 12_044.6, 0.19367),
    (20_000.0, 216.65, 5_474.89, 0.088035),
    (25_000.0, 221.65, 2_511.02, 0.039466),
    (32_000.0, 228.65, 868.019, 0.013225),
)


def atmosphere_function() -> ca.Function:
    h = ca.SX.sym("h")
    state = atmosphere.standard_atmosphere(h)
    return ca.Function("atmosphere", [h], [ca.vertcat(state.temperature, state.pressure, state.density,
                                                     state.speed_of_sound)])


def at(function: ca.Function, h: float) -> list[float]:
    return [float(v) for v in ca.DM(function(h)).nonzeros()]


def geometric(geopotential: float) -> float:
    return atmosphere.EARTH_RADIUS * geopotential / (atmosphere.EARTH_RADIUS - geopotential)


class AtmosphereTest(unittest.TestCase):
    def test_published_table(self) -> None:
        f = atmosphere_function()
        for big_h, t, p, rho in PUBLISHED:
            temperature, pressure, density, _ = at(f, geometric(big_h))
            self.assertAlmostEqual(temperature, t, delta=1e-9)
            self.assertAlmostEqual(pressure / p, 1.0, delta=1e-5, msg=f"p at {big_h}")
            self.assertAlmostEqual(density / rho, 1.0, delta=1e-4, msg=f"ρ at {big_h}")

    def test_sea_level_density_and_speed_of_sound(self) -> None:
        self.assertAlmostEqual(atmosphere.SEA_LEVEL_DENSITY, 1.2250, delta=1e-7)
        _, _, _, a = at(atmosphere_function(), 0.0)
        self.assertAlmostEqual(a, 340.294, delta=1e-3)

    def test_continuous_at_layer_boundaries(self) -> None:
        f = atmosphere_function()
        for boundary in (11_000.0, 20_000.0):
            below, above = at(f, geometric(boundary) - 1e-6), at(f, geometric(boundary) + 1e-6)
            for b, a in zip(below, above):
                self.assertAlmostEqual(b / a, 1.0, delta=1e-9)

    def test_equals_independent_reference_including_continuations(self) -> None:
        f = atmosphere_function()
        rng = random.Random(30)
        for _ in range(500):
            h = rng.uniform(-2_000.0, 40_000.0)
            for actual, expected in zip(at(f, h), reference_atmosphere(h), strict=True):
                self.assertAlmostEqual(actual / expected, 1.0, delta=1e-13, msg=f"h = {h}")


if __name__ == "__main__":
    unittest.main()
