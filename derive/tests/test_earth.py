"""The round-Earth models (earth.py) against independent statements of the same facts."""

from __future__ import annotations

import functools
import math
import random
import unittest
from decimal import Decimal, getcontext
from fractions import Fraction

import casadi as ca

from flightgen_derive import earth, frames
from flightgen_derive.kernels import KERNELS_BY_NAME

from .support import earth_parameters, earth_state, evaluate, uniform

POINTS = 500
# A double ECEF coordinate near the Earth's surface is itself only known to
# half a unit in the last place, ulp(6.4e6 m) = 9.3e-10 m: no f64 geodetic
# conversion can be better than about 1e-9 m. The kernels' closed form, in
# double, stays within this many ulp of |r| (measured: 2.5) of the exact
# geodetic coordinates of the double point; 4 ulp(|r|) is 3.7e-9 m at the
# surface and at most 1.5e-8 m out to 4e7 m.
ROUNDING_ULPS = 4.0
# The closed form evaluated in 60-digit decimal arithmetic must reproduce an
# exactly known point to far below a nanometre: it is exact, not iterated.
EXACT_TOLERANCE = Decimal("1e-20")  # m

getcontext().prec = 60


@functools.cache
def built(name: str) -> ca.Function:
    return KERNELS_BY_NAME[name].build()


def geodetic_via_kernel(planet: earth.Planet, position: list[float]) -> list[float]:
    x = [*position, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    (y,) = evaluate(built(f"earth_{planet.name}_outputs"), x, [0.0, 0.0, 0.0])
    return y


def vermeille_decimal(x: Decimal, y: Decimal, z: Decimal) -> tuple[Decimal, Decimal, Decimal]:
    """Vermeille (2002) in decimal arithmetic: (cos φ, sin φ, h)."""
    a = Decimal(earth.WGS84.equatorial_radius)
    e2 = Decimal(earth.WGS84.eccentricity_squared)
    e4 = e2 * e2
    rho2 = x * x + y * y
    p, q = rho2 / (a * a), (1 - e2) * z * z / (a * a)
    r = (p + q - e4) / 6
    s = e4 * p * q / (4 * r ** 3)
    t = (1 + s + (s * (2 + s)).sqrt()) ** (Decimal(1) / 3)
    u = r * (1 + t + 1 / t)
    v = (u * u + e4 * q).sqrt()
    w = e2 * (u + v - q) / (2 * v)
    k = (u + v + w * w).sqrt() - w
    d = k * rho2.sqrt() / (k + e2)
    hyp = (d * d + z * z).sqrt()
    return d / hyp, z / hyp, (k + e2 - 1) / k * hyp


def ecef_decimal(cos_lat: Decimal, sin_lat: Decimal, cos_lon: Decimal, sin_lon: Decimal,
                 h: Decimal) -> tuple[Decimal, Decimal, Decimal]:
    """NIMA TR8350.2 eq. 4-14 in decimal arithmetic, from sin and cos."""
    a = Decimal(earth.WGS84.equatorial_radius)
    e2 = Decimal(earth.WGS84.eccentricity_squared)
    n = a / (1 - e2 * sin_lat * sin_lat).sqrt()
    return ((n + h) * cos_lat * cos_lon, (n + h) * cos_lat * sin_lon, (n * (1 - e2) + h) * sin_lat)


def rational_unit(t: Fraction) -> tuple[Decimal, Decimal]:
    """(cos, sin) of 2 atan t, exactly: ((1 − t²), 2t) / (1 + t²)."""
    one_plus = 1 + t * t
    return (Decimal((1 - t * t).numerator) / Decimal((1 - t * t).denominator) / (Decimal(one_plus.numerator) / Decimal(one_plus.denominator)),
            Decimal((2 * t).numerator) / Decimal((2 * t).denominator) / (Decimal(one_plus.numerator) / Decimal(one_plus.denominator)))


class GeodeticTest(unittest.TestCase):
    def test_closed_form_is_exact(self) -> None:
        """At points of exactly known geodetic coordinates (rational sin and
        cos), the closed form evaluated exactly recovers h and φ."""
        rng = random.Random(1)
        for _ in range(100):
            # t = tan(φ/2) in (−1, 1): every latitude but the poles themselves.
            t = Fraction(rng.randint(-999_999, 999_999), 1_000_000)
            cos_lat, sin_lat = rational_unit(t)
            cos_lon, sin_lon = rational_unit(Fraction(rng.randint(-10**6, 10**6), 10**6))
            h = Decimal(rng.choice([rng.randint(-10_000, 100_000), rng.randint(0, 40_000_000)]))
            x, y, z = ecef_decimal(cos_lat, sin_lat, cos_lon, sin_lon, h)
            c, s, h_back = vermeille_decimal(x, y, z)
            self.assertLess(abs(h_back - h), EXACT_TOLERANCE)
            radius = (x * x + y * y + z * z).sqrt()
            self.assertLess(abs(s * cos_lat - c * sin_lat) * radius, EXACT_TOLERANCE)

    def test_kernel_within_rounding_of_exact(self) -> None:
        """The double kernel against the exact geodetic coordinates of the same
        double ECEF point, everywhere from 10 km below the surface to 4e7 m,
        the poles and the equator included."""
        rng = random.Random(2)
        for index in range(POINTS):
            lat = [math.pi / 2, -math.pi / 2, 0.0][index] if index < 3 else rng.uniform(-math.pi / 2, math.pi / 2)
            lon = rng.uniform(-math.pi, math.pi)
            h = rng.choice([rng.uniform(-1e4, 1e5), rng.uniform(1e5, 4e7)])
            (position,) = evaluate(built("earth_wgs84_state_from_geodetic"),
                                   [lat, lon, h] + [0.0] * 9)
            position = position[0:3]
            lat_k, lon_k, h_k = geodetic_via_kernel(earth.WGS84, position)[0:3]
            x, y, z = (Decimal(c) for c in position)
            cos_exact, sin_exact, h_exact = vermeille_decimal(x, y, z)
            radius = math.hypot(*position)
            allowed = ROUNDING_ULPS * math.ulp(radius)
            self.assertLessEqual(abs(float(Decimal(h_k) - h_exact)), allowed, f"h at {lat}, {lon}, {h}")
            lat_error = abs(float(Decimal(math.sin(lat_k)) * cos_exact - Decimal(math.cos(lat_k)) * sin_exact))
            self.assertLessEqual(lat_error * radius, allowed, f"latitude at {lat}, {lon}, {h}")
            # The round trip geodetic → ECEF → geodetic, in doubles throughout.
            self.assertLessEqual(abs(h_k - h), 2 * allowed)
            self.assertLessEqual(abs(lat_k - lat) * radius, 2 * allowed)
            if abs(lat) < math.pi / 2 - 1e-6:
                wrapped = math.remainder(lon_k - lon, 2 * math.pi)
                self.assertLessEqual(abs(wrapped) * math.hypot(position[0], position[1]), 2 * allowed)

    def test_series_and_closed_form_meet_at_the_switch(self) -> None:
        # (t + 1/t)/2 both ways at the switch and a decade either side: the
        # series' O(s³) error is 1e-24 there, so they agree to rounding.
        s = ca.SX.sym("s")
        t = (1 + s + ca.sqrt(s * (2 + s))) ** (1.0 / 3.0)
        closed = ca.Function("closed", [s], [(t + 1 / t) / 2])
        used = ca.Function("used", [s], [earth._half_t_plus_inverse(s)])
        for value in (earth.VERMEILLE_SERIES_BELOW * k for k in (0.1, 0.999999, 1.0, 10.0)):
            self.assertAlmostEqual(float(used(value)), float(closed(value)), delta=4e-16)

    def test_the_jacobians_are_finite_on_the_equator(self) -> None:
        # z = 0 exactly: the closed form's √ has an infinite slope there and
        # gave NaN derivatives of latitude and altitude (so no trim on it).
        x = ca.SX.sym("x", 3)
        g = earth.geodetic_from_ecef(earth.WGS84, x)
        jacobian = ca.Function("j", [x], [ca.jacobian(ca.vertcat(g.latitude, g.altitude), x)])
        for lon in (0.0, 1.0, -3.1):
            point = [6378137.0 * math.cos(lon), 6378137.0 * math.sin(lon), 0.0]
            values = jacobian(point).full().ravel()
            self.assertTrue(all(math.isfinite(v) for v in values), values)
            # ∂φ/∂z = 1/(M + h) on the equator, M = a (1 − e²).
            meridian = earth.WGS84.equatorial_radius * (1 - earth.WGS84.eccentricity_squared)
            self.assertAlmostEqual(values[2] * meridian, 1.0, delta=1e-9)

    def test_sphere(self) -> None:
        rng = random.Random(3)
        for _ in range(POINTS):
            lat, lon, h = rng.uniform(-1.57, 1.57), rng.uniform(-3.14, 3.14), rng.uniform(-1e4, 1e6)
            (x,) = evaluate(built("earth_sphere_state_from_geodetic"), [lat, lon, h] + [0.0] * 9)
            radius = earth.SPHERE.equatorial_radius + h
            expected = [radius * math.cos(lat) * math.cos(lon), radius * math.cos(lat) * math.sin(lon),
                        radius * math.sin(lat)]
            for a, e in zip(x[0:3], expected):
                self.assertAlmostEqual(a, e, delta=ROUNDING_ULPS * math.ulp(radius))
            back = geodetic_via_kernel(earth.SPHERE, x[0:3])
            self.assertAlmostEqual(back[2], h, delta=ROUNDING_ULPS * math.ulp(radius))
            self.assertAlmostEqual(back[0], lat, delta=ROUNDING_ULPS * math.ulp(radius) / radius)


class GravitationTest(unittest.TestCase):
    # WGS-84 normal gravity on the ellipsoid (NIMA TR8350.2, Table 3.4): the
    # gravitation of the full normal field plus the centrifugal acceleration.
    EQUATOR = 9.7803253359   # m/s²
    POLE = 9.8321849378      # m/s²
    # The J2 field leaves out the normal field's J4, J6, … terms. J4 of the
    # level ellipsoid (Heiskanen & Moritz, *Physical Geodesy*, 1967, eq. 2-92):
    # J4 = −(3/35) e⁴ (10 J2/e² − 1) ≈ −2.37e-6. Its radial gravity,
    # 5 |J4| (a/r)⁴ μ/r² |P4(sin φ)|, is 4.4e-5 m/s² at the equator and
    # 1.2e-4 m/s² at the pole; the difference must be that, to 5 % (J6 is
    # 0.3 % of J4).
    E2 = earth.WGS84.eccentricity_squared
    J4 = -3.0 / 35.0 * E2 ** 2 * (10 * earth.WGS84.j2 / E2 - 1)

    def j4_gravity(self, distance: float, p4: float) -> float:
        a, mu = earth.WGS84.equatorial_radius, earth.WGS84.gravitational_parameter
        return 5 * abs(self.J4) * (a / distance) ** 4 * mu / distance ** 2 * abs(p4)

    def gravity(self, position: list[float]) -> list[float]:
        r = ca.DM(position)
        g = ca.DM(earth.gravitation(earth.WGS84, ca.SX(r)))
        omega = earth.WGS84.rotation_rate
        return [float(g[0]) + omega ** 2 * position[0], float(g[1]) + omega ** 2 * position[1], float(g[2])]

    def test_normal_gravity_at_equator_and_pole(self) -> None:
        a = earth.WGS84.equatorial_radius
        b = a * (1 - earth.WGS84.flattening)
        equator = self.gravity([a, 0.0, 0.0])
        pole = self.gravity([0.0, 0.0, b])
        # P4(0) = 3/8, P4(1) = 1: with J4 < 0 the term adds to the inward pull at both.
        equator_j4, pole_j4 = self.j4_gravity(a, 3 / 8), self.j4_gravity(b, 1.0)
        self.assertAlmostEqual(math.hypot(*equator) + equator_j4, self.EQUATOR, delta=0.05 * equator_j4)
        self.assertAlmostEqual(math.hypot(*pole) + pole_j4, self.POLE, delta=0.05 * pole_j4)
        # Directions: along −r at both (normal gravity is normal to the ellipsoid there).
        self.assertLess(equator[0], 0.0)
        self.assertEqual(equator[1:], [0.0, 0.0])
        self.assertLess(pole[2], 0.0)

    def test_gravitation_is_the_gradient_of_the_j2_potential(self) -> None:
        """U = μ/r (1 − J2 (a/r)² P2(z/r)), P2(s) = (3 s² − 1)/2: g = ∇U."""
        planet = earth.WGS84
        r = ca.SX.sym("r", 3)
        distance = ca.norm_2(r)
        sine = r[2] / distance
        potential = planet.gravitational_parameter / distance * (
            1 - planet.j2 * (planet.equatorial_radius / distance) ** 2 * (3 * sine ** 2 - 1) / 2)
        difference = ca.Function("d", [r], [earth.gravitation(planet, r) - ca.gradient(potential, r)])
        rng = random.Random(4)
        for _ in range(POINTS):
            position = earth_state(rng)[0:3]
            for value in ca.DM(difference(position)).nonzeros():
                self.assertLess(abs(value), 1e-12 * 9.8)

    def test_spheres_have_inverse_square_gravitation(self) -> None:
        rng = random.Random(5)
        for planet in (earth.SPHERE, earth.ROTATING_SPHERE):
            for _ in range(100):
                position = earth_state(rng)[0:3]
                g = [float(v) for v in ca.DM(earth.gravitation(planet, ca.SX(ca.DM(position)))).nonzeros()]
                distance = math.hypot(*position)
                expected = planet.gravitational_parameter / distance ** 2
                self.assertAlmostEqual(math.hypot(*g), expected, delta=1e-14 * expected)
                for gi, ri in zip(g, position):
                    self.assertAlmostEqual(gi, -expected * ri / distance, delta=1e-14 * expected)


class AttitudeTest(unittest.TestCase):
    def test_quaternion_and_euler_agree(self) -> None:
        """The initial-state kernel's q_BE, through the output kernel, gives back
        the Euler angles, and C_BE(q) = L_BE(φ, θ, ψ) C_NE, including within
        1e-4 rad of θ = ±90°."""
        rng = random.Random(6)
        initial = built("earth_wgs84_state_from_geodetic")
        c_be = ca.Function("c", [q := ca.SX.sym("q", 4)], [earth.body_from_ecef(q)])
        for index in range(POINTS):
            theta = math.copysign(math.pi / 2 - 1e-4, rng.uniform(-1, 1)) if index % 5 == 0 else rng.uniform(-1.5, 1.5)
            g = [rng.uniform(-1.5, 1.5), rng.uniform(-3.1, 3.1), rng.uniform(0, 1e4), 0.0, 0.0, 0.0,
                 rng.uniform(-3.1, 3.1), theta, rng.uniform(-3.1, 3.1), 0.0, 0.0, 0.0]
            (x,) = evaluate(initial, g)
            self.assertAlmostEqual(math.sqrt(sum(c * c for c in x[6:10])), 1.0, delta=4e-16)
            (y,) = evaluate(built("earth_wgs84_outputs"), x, [0.0] * 3)
            # Near θ = ±90° only θ and the combination φ ∓ ψ are defined; compare
            # the rotation instead of the angles there.
            if index % 5 != 0:
                for got, want in zip(y[6:9], g[6:9]):
                    self.assertAlmostEqual(math.remainder(got - want, 2 * math.pi), 0.0, delta=1e-12)
            self.assertAlmostEqual(y[7], theta, delta=1e-9)
            lat, lon = g[0], g[1]
            c_ne = ca.DM(earth.ned_from_ecef(math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)))
            expected = ca.mtimes(ca.DM(frames.earth_to_body(*(ca.SX(v) for v in g[6:9]))), c_ne)
            got = ca.DM(c_be(x[6:10]))
            self.assertLess(float(ca.mmax(ca.fabs(got - ca.DM(ca.evalf(expected))))), 1e-14)

    def test_kinematics_rotate_c_be_at_the_earth_relative_rate(self) -> None:
        """d C_BE/dt = −[ω_BE ×] C_BE for the q̇ of the ẋ kernel (chain rule
        through body_from_ecef), on a rotating Earth."""
        planet = earth.WGS84
        q = ca.SX.sym("q", 4)
        q_dot = ca.SX.sym("qd", 4)
        c = earth.body_from_ecef(q)
        c_dot = ca.reshape(ca.mtimes(ca.jacobian(ca.vec(c), q), q_dot), 3, 3)
        derivative = ca.Function("cd", [q, q_dot], [c_dot, c])
        xdot = built("earth_wgs84_xdot")
        rng = random.Random(7)
        for _ in range(POINTS):
            x = earth_state(rng)
            norm = math.sqrt(sum(v * v for v in x[6:10]))
            x[6:10] = [v / norm for v in x[6:10]]
            (xd,) = evaluate(xdot, x, uniform(rng, [(-1e3, 1e3)] * 6), earth_parameters(rng))
            c_dot_value, c_value = (ca.DM(v) for v in derivative(x[6:10], xd[6:10]))
            omega_be = ca.DM(x[10:13]) - ca.mtimes(c_value, ca.DM([0, 0, planet.rotation_rate]))
            expected = -ca.mtimes(ca.skew(omega_be), c_value)
            self.assertLess(float(ca.mmax(ca.fabs(c_dot_value - expected))), 1e-14)

    def test_norm_error_decays_at_the_stated_rate(self) -> None:
        """d|q|²/dt = 2 q·q̇ = k (1 − |q|²) |q|²."""
        xdot = built("earth_wgs84_xdot")
        rng = random.Random(8)
        for _ in range(POINTS):
            x = earth_state(rng)
            (xd,) = evaluate(xdot, x, [0.0] * 6, earth_parameters(rng))
            n = sum(v * v for v in x[6:10])
            rate = 2 * sum(a * b for a, b in zip(x[6:10], xd[6:10]))
            self.assertAlmostEqual(rate, earth.QUATERNION_NORM_GAIN * (1 - n) * n, delta=1e-15)


class TranslationTest(unittest.TestCase):
    def test_jacobi_integral_is_conserved(self) -> None:
        """With no force, E = ½|v|² − U(r) − ½|ω_E × r|² is constant along
        the ECEF motion (the Coriolis force does no work): Ė = 0 from the
        kernel's v̇ and ṙ."""
        planet = earth.WGS84
        xdot = built("earth_wgs84_xdot")
        rng = random.Random(9)
        omega = [0.0, 0.0, planet.rotation_rate]
        for _ in range(POINTS):
            x = earth_state(rng)
            (xd,) = evaluate(xdot, x, [0.0] * 6, earth_parameters(rng))
            r, v = x[0:3], x[3:6]
            g = [float(c) for c in ca.DM(earth.gravitation(planet, ca.SX(ca.DM(r)))).nonzeros()]
            omega_r = [omega[1] * r[2] - omega[2] * r[1], omega[2] * r[0] - omega[0] * r[2], 0.0]
            omega_v = [omega[1] * v[2] - omega[2] * v[1], omega[2] * v[0] - omega[0] * v[2], 0.0]
            energy_rate = (sum(a * b for a, b in zip(v, xd[3:6])) - sum(a * b for a, b in zip(g, xd[0:3]))
                           - sum(a * b for a, b in zip(omega_r, omega_v)))
            self.assertAlmostEqual(energy_rate, 0.0, delta=1e-12 * 300 * 10)


if __name__ == "__main__":
    unittest.main()
