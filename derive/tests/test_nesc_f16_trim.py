"""The NESC F-16 (nesc_f16.py) trimmed for wings-level, horizontal flight at
the case-11 condition against the F-16 README's Table 11 (nasa/simupy-flight
@ 70754e6, F16_package/README/README.html): θ 2.6538°, stick 12.96 % aft,
horizontal tail −3.2410°, throttle 13.9019 %.

Interim: solved here by Newton on the model's exact Jacobian, until the
general trim (`<vehicle>_trim_steady`) is on main.
"""

from __future__ import annotations

import math
import unittest

import casadi as ca

from flightgen_derive import nesc_f16

FOOT = 0.3048
SLUG = 0.45359237 * 9.80665 / FOOT
# Table 11: 10 013 ft MSL, 565.6854 ft/s, CG 25 %; the README's 32.174 ft/s² gravity.
ALTITUDE = 10_013.0 * FOOT
SPEED = 565.6854 * FOOT
GRAVITY = 32.174 * FOOT
MASS = 637.1595 * SLUG  # F16_inertia.dml's totalMass
CG = 25.0
# What the README's round, rotating Earth adds to the lift this flat Earth
# needs, relative to the weight: the centripetal V²/R of flight along the
# curved surface and the vertical Coriolis term 2Ω V_E cos(latitude) of
# flight with an eastward component (WGS-84 a and Ω; KFFA 36.019167° N,
# V_E = 400 ft/s). θ, tail and throttle follow the lift needed to first order.
ROUND_EARTH_LIFT_SHARE = (SPEED**2 / 6_378_137.0
                          + 2.0 * 7.292115e-5 * 400.0 * FOOT * math.cos(math.radians(36.019167))) / GRAVITY


def level_trim(speed: float, altitude: float) -> tuple[float, float, float]:
    """(θ = α rad, elevator rad, throttle) of wings-level horizontal flight."""
    z = ca.SX.sym("z", 3)
    alpha, elevator, throttle = z[0], z[1], z[2]
    x = ca.vertcat(speed * ca.cos(alpha), 0, speed * ca.sin(alpha), 0, 0, 0, 0, alpha, 0, 0, 0, -altitude)
    xdot = nesc_f16.state_derivative(x, ca.vertcat(throttle, elevator, 0, 0), ca.vertcat(CG, MASS, GRAVITY))
    residual = ca.vertcat(xdot[0], xdot[2], xdot[4])
    step = ca.Function("step", [z], [residual, ca.jacobian(residual, z)])
    value = ca.DM([0.05, -0.05, 0.15])
    for _ in range(20):
        r, jacobian = step(value)
        value = value - ca.solve(jacobian, r)
    r, _ = step(value)
    assert float(ca.norm_inf(r)) < 1e-9, r
    return float(value[0]), float(value[1]), float(value[2])


class CaseElevenTrimTest(unittest.TestCase):
    def test_trim_matches_the_readme_table(self) -> None:
        theta, elevator, throttle = level_trim(SPEED, ALTITUDE)
        stick_pct = 100.0 * math.degrees(elevator) / nesc_f16.STICK_ELEVATOR_DEG
        # Stick: half a unit of the last printed digit (12.96 %).
        self.assertLessEqual(abs(stick_pct - 12.96), 0.005)
        # θ, tail, throttle: the README trimmed on an oblate rotating Earth,
        # not on this flat Earth, so they agree to the share of the lift that
        # Earth adds (1.9e-3), not to half a printed unit (docs/daveml.md,
        # "The NESC F-16 as a 6-DOF aircraft").
        for name, value, printed in (("θ deg", math.degrees(theta), 2.6538),
                                     ("tail deg", math.degrees(elevator), -3.2410),
                                     ("throttle %", 100.0 * throttle * nesc_f16.PLA_PER_THROTTLE / 100.0, 13.9019)):
            with self.subTest(name):
                self.assertLessEqual(abs(value - printed), ROUND_EARTH_LIFT_SHARE * abs(printed), f"{name}: {value}")


if __name__ == "__main__":
    unittest.main()
