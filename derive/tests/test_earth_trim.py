"""The round-Earth trim's geometry (earth_trim.py): the radii of curvature at
the equator and the pole, and the frame rate of a body at rest."""

from __future__ import annotations

import math
import unittest

import casadi as ca

from flightgen_derive import earth, earth_trim


def value(expression: ca.SX) -> list[float]:
    return [float(v) for v in ca.evalf(expression).nonzeros()]


class RadiiTest(unittest.TestCase):
    def test_equator_and_pole(self) -> None:
        """R_N = a, R_M = a (1 − e²) = b²/a at the equator; both
        a/√(1 − e²) = a²/b at the pole (b = a √(1 − e²), the polar radius)."""
        a, e2 = earth.WGS84.equatorial_radius, earth.WGS84.eccentricity_squared
        for lat, expected in ((0.0, (a, a * (1 - e2))),
                              (math.pi / 2, (a / math.sqrt(1 - e2), a / math.sqrt(1 - e2)))):
            rn, rm = earth_trim.radii_of_curvature(earth.WGS84, ca.SX(lat))
            for got, want in zip((value(rn)[0], value(rm)[0]), expected):
                self.assertAlmostEqual(got / want, 1.0, places=14)


class FrameRateTest(unittest.TestCase):
    def test_at_rest_the_frame_turns_with_the_earth(self) -> None:
        lat = 0.6
        rate = value(earth_trim.local_frame_rate(earth.WGS84, ca.SX(lat), ca.SX(3000.0), ca.DM([0, 0, 0])))
        omega = earth.WGS84.rotation_rate
        for got, want in zip(rate, (omega * math.cos(lat), 0.0, -omega * math.sin(lat))):
            self.assertAlmostEqual(got, want, places=18)

    def test_flying_east_on_the_equator_adds_v_over_r_about_north(self) -> None:
        rate = value(earth_trim.local_frame_rate(earth.WGS84, ca.SX(0.0), ca.SX(1000.0), ca.DM([0, 200.0, 0])))
        self.assertAlmostEqual(rate[0], earth.WGS84.rotation_rate + 200.0 / (6_378_137.0 + 1000.0), places=18)
        self.assertAlmostEqual(rate[1], 0.0, places=18)
        self.assertAlmostEqual(rate[2], 0.0, places=18)


if __name__ == "__main__":
    unittest.main()
