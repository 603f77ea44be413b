"""The F-16 model (flightgen_derive.f16) in CasADi against the book.

Table 3.5-2 of Stevens, Lewis & Johnson (3rd ed., p. 185) is the book's check
of subroutine F; the values are copied here from the book.
"""

from __future__ import annotations

import math
import unittest

import casadi as ca

from flightgen_derive import f16
from flightgen_derive.f16 import BookUnits as U

FT = U.METRE_PER_FOOT

# Table 3.5-2: xcg = 0.4, book state (VT ft/s, α, β, φ, θ, ψ rad, P, Q, R rad/s,
# N, E, h ft, POW %), controls (throttle, el, ail, rdr in degrees) and ẋ.
CHECK_XCG = 0.4
CHECK_STATE = (500.0, 0.5, -0.2, -1.0, 1.0, -1.0, 0.7, -0.8, 0.9, 1000.0, 900.0, 10000.0, 90.0)
CHECK_CONTROLS = (0.9, 20.0, -15.0, -20.0)
CHECK_XDOT = (-75.23724, -0.8813491, -0.4759990, 2.505734, 0.3250820, 2.145926, 12.62679, 0.9649671,
              0.5809759, 342.4439, -266.7707, 248.1241, -58.68999)
# The book computed it with rounded inertia constants; with the exact inertia
# the data's analysis gives 2.0e-4 in Ṗ (docs/conventions.md "F-16").
CHECK_TOLERANCE = 3e-4


def body_state(book: tuple[float, ...]) -> list[float]:
    """The kernel's SI body-axis state from the book's (VT, α, β, …)."""
    vt, alpha, beta, phi, theta, psi, p, q, r, north, east, h, power = book
    return [vt * math.cos(alpha) * math.cos(beta) * FT, vt * math.sin(beta) * FT,
            vt * math.sin(alpha) * math.cos(beta) * FT, p, q, r, phi, theta, psi,
            north * FT, east * FT, -h * FT, power]


def book_derivative(x: list[float], xdot: list[float]) -> list[float]:
    """The book's (V̇T, α̇, β̇, φ̇, θ̇, ψ̇, Ṗ, Q̇, Ṙ, Ṅ, Ė, ḣ, POẆ) from the body-axis ẋ."""
    u, v, w = x[0:3]
    ud, vd, wd = xdot[0:3]
    speed = math.sqrt(u * u + v * v + w * w)
    speed_dot = (u * ud + v * vd + w * wd) / speed
    alpha_dot = (u * wd - w * ud) / (u * u + w * w)
    beta_dot = (speed * vd - v * speed_dot) / (speed * math.sqrt(u * u + w * w))
    return [speed_dot / FT, alpha_dot, beta_dot, *xdot[6:9], *xdot[3:6],
            xdot[9] / FT, xdot[10] / FT, -xdot[11] / FT, xdot[12]]


class F16Model(unittest.TestCase):
    @classmethod
    def setUpClass(cls) -> None:
        x, u, p = ca.SX.sym("x", 13), ca.SX.sym("u", 4), ca.SX.sym("p", len(f16.PARAMETERS))
        cls.data = f16.Tables.load()
        xdot = f16.state_derivative(x, u, p, cls.data)
        cls.xdot = ca.Function("f16", [x, u, p], [xdot])
        cls.jacobian = ca.Function("f16_jac", [x, u, p], [ca.jacobian(xdot, x)])

    def evaluate(self, x: list[float], u: list[float], xcg: float) -> list[float]:
        return [float(v) for v in self.xdot(x, u, f16.BOOK.parameters(xcg)).full().ravel()]

    def test_table_3_5_2(self) -> None:
        x = body_state(CHECK_STATE)
        u = [CHECK_CONTROLS[0], *(math.radians(d) for d in CHECK_CONTROLS[1:])]
        got = book_derivative(x, self.evaluate(x, u, CHECK_XCG))
        for name, a, b in zip(f16.STATE_NAMES, got, CHECK_XDOT):
            with self.subTest(name):
                self.assertLessEqual(abs(a - b) / abs(b), CHECK_TOLERANCE, f"{name}: {a} vs book {b}")

    def test_unit_conversions(self) -> None:
        # 1 slug is the mass 1 lbf accelerates at 1 ft/s², so lbf/slug in ft/s²
        # times ft→m must be the same acceleration in m/s².
        self.assertAlmostEqual(U.NEWTON_PER_POUND_FORCE / U.KILOGRAM_PER_SLUG, FT, delta=1e-16)
        self.assertAlmostEqual(U.KILOGRAM_PER_SLUG, 14.593902937206364, delta=1e-12)
        self.assertAlmostEqual(U.NEWTON_PER_POUND_FORCE, 4.4482216152605, delta=1e-13)
        p = dict(zip(f16.PARAMETER_NAMES, f16.BOOK.parameters(0.35)))
        # W = g / (1/m) = 20 490.446 lbf, the mass of the book's checks.
        weight_lbf = p["mass"] * p["g"] / U.NEWTON_PER_POUND_FORCE
        self.assertAlmostEqual(weight_lbf, 32.17 / 1.57e-3, delta=1e-9)
        self.assertAlmostEqual(weight_lbf, 20490.446, delta=1e-3)
        # ISA-like sea level: 519 °R = 288.33 K, 2.377e-3 slug/ft³ = 1.2250 kg/m³,
        # the gas constant 1716.3 ft·lbf/(slug·°R) = 287.009 J/(kg·K).
        a = f16.Atmosphere
        self.assertAlmostEqual(a.T0, 288.333, delta=1e-3)
        self.assertAlmostEqual(a.RHO0, 1.22506, delta=1e-5)
        self.assertAlmostEqual(a.GAS_CONSTANT, 287.009, delta=1e-3)
        self.assertAlmostEqual(a.TROPOPAUSE, 10668.0, delta=1e-9)

    def test_engine_branches(self) -> None:
        x, c = ca.SX.sym("x"), ca.SX.sym("c")
        gear = ca.Function("g", [x], [f16.throttle_gearing(x)])
        rate = ca.Function("r", [x, c], [f16.power_rate(x, c)])
        self.assertAlmostEqual(float(gear(0.77)), 50.0, delta=0.01)   # military at 0.77
        self.assertAlmostEqual(float(gear(1.0)), 100.0, delta=1e-12)
        self.assertEqual(float(rate(40.0, 40.0)), 0.0)
        self.assertAlmostEqual(float(rate(20.0, 30.0)), 10.0, delta=1e-12)        # RTAU = 1
        self.assertAlmostEqual(float(rate(20.0, 90.0)), (1.9 - 0.036 * 40.0) * 40.0, delta=1e-12)  # to 60 %
        self.assertAlmostEqual(float(rate(5.0, 90.0)), 0.1 * 55.0, delta=1e-12)  # to 60 %, RTAU = 0.1
        self.assertAlmostEqual(float(rate(60.0, 30.0)), 5.0 * -20.0, delta=1e-12)  # to 40 % at 5 1/s
        self.assertAlmostEqual(float(rate(10.0, 40.0)), (1.9 - 0.036 * 30.0) * 30.0, delta=1e-12)

    def test_rolling_and_yawing_slopes_at_zero_sideslip(self) -> None:
        alpha, beta = ca.SX.sym("a"), ca.SX.sym("b")
        for name in ("cl", "cn"):
            table = getattr(self.data, name)
            value = ca.Function("v", [alpha, beta], [table(alpha, beta)])
            slope = ca.Function("s", [alpha, beta], [ca.jacobian(table(alpha, beta), beta)])
            with self.subTest(name):
                # at α = 2°: the secant of the first |β| segment, (T(2, 5) − 0)/5.
                expected = float(value(2.0, 5.0)) / 5.0
                self.assertNotEqual(expected, 0.0)
                self.assertAlmostEqual(float(slope(2.0, 0.0)), expected, delta=1e-15)

    def test_every_table_names_its_source(self) -> None:
        for name, table in self.data.by_name.items():
            with self.subTest(name):
                self.assertIn("Aircraft Control and Simulation", table.source)
                self.assertEqual(table.edge, "linear")


if __name__ == "__main__":
    unittest.main()
