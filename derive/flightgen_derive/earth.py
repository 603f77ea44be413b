"""Round, rotating Earths: planets, geodesy, gravitation, and the 6-DOF
equations of motion in Earth-centred Earth-fixed axes (docs/conventions.md,
"Round Earths").

Sources of the equations:

- WGS-84 constants and geodetic → ECEF: NIMA TR8350.2, *Department of Defense
  World Geodetic System 1984*, 3rd ed. (2000), Tables 3.1 and 3.3 and eq. (4-14).
- ECEF → geodetic: H. Vermeille, "Direct transformation from geocentric
  coordinates to geodetic coordinates", Journal of Geodesy 76 (2002) 451-454,
  a closed form (no iteration), valid outside the evolute of the meridian
  ellipse, i.e. farther than a e² ≈ 43 km from the Earth's centre.
- J2 gravitation: the gradient of μ/r (1 − J2 (a/r)² P2(z/r)), as in
  D. A. Vallado, *Fundamentals of Astrodynamics and Applications*, 4th ed.
  (2013), section 8.6.1.
- Translational equations in a rotating frame (Coriolis and centrifugal terms)
  and the quaternion kinematics: B. L. Stevens, F. L. Lewis, E. N. Johnson,
  *Aircraft Control and Simulation*, 3rd ed. (2016), sections 1.3 and 1.8.
- Moment equations: rigid_body.moment_equations (the inertial body rates are
  the state, so Euler's equation holds as on the flat Earth).

The state (13) is the ECEF position r, the Earth-relative velocity v = dr/dt
in ECEF axes, the unit quaternion q_BE (scalar first) and the inertial body
rates ω_BI in body axes. Nothing depends on time, so the kernels are
autonomous and every output follows from the state alone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import casadi as ca

from . import atmosphere, rigid_body
from .frames import rotation_about_y, rotation_about_z

STATE_NAMES: tuple[str, ...] = (
    "x", "y", "z", "vx", "vy", "vz", "q0", "q1", "q2", "q3", "p", "q", "r",
)
STATE_UNITS: tuple[str, ...] = (
    "m", "m", "m", "m/s", "m/s", "m/s", "–", "–", "–", "–", "rad/s", "rad/s", "rad/s",
)
STATE_DERIVATIVE_UNITS: tuple[str, ...] = (
    "m/s", "m/s", "m/s", "m/s²", "m/s²", "m/s²", "1/s", "1/s", "1/s", "1/s",
    "rad/s²", "rad/s²", "rad/s²",
)
PARAMETER_NAMES: tuple[str, ...] = ("m", "Ix", "Iy", "Iz", "Ixy", "Iyz", "Ixz")
PARAMETER_UNITS: tuple[str, ...] = ("kg", "kg·m²", "kg·m²", "kg·m²", "kg·m²", "kg·m²", "kg·m²")
GEODETIC_STATE_NAMES: tuple[str, ...] = (
    "lat", "lon", "h", "v_n", "v_e", "v_d", "phi", "theta", "psi", "p", "q", "r",
)
GEODETIC_STATE_UNITS: tuple[str, ...] = (
    "rad", "rad", "m", "m/s", "m/s", "m/s", "rad", "rad", "rad", "rad/s", "rad/s", "rad/s",
)
WIND_NAMES: tuple[str, ...] = ("w_n", "w_e", "w_d")
WIND_UNITS: tuple[str, ...] = ("m/s", "m/s", "m/s")
OUTPUTS: tuple[tuple[str, str], ...] = (
    ("lat", "rad"), ("lon", "rad"), ("h", "m"),
    ("v_n", "m/s"), ("v_e", "m/s"), ("v_d", "m/s"),
    ("phi", "rad"), ("theta", "rad"), ("psi", "rad"),
    ("p_e", "rad/s"), ("q_e", "rad/s"), ("r_e", "rad/s"),
    ("u_a", "m/s"), ("v_a", "m/s"), ("w_a", "m/s"), ("airspeed", "m/s"),
    ("temperature", "K"), ("pressure", "Pa"), ("density", "kg/m³"), ("speed_of_sound", "m/s"),
    ("mach", "–"), ("dynamic_pressure", "Pa"), ("gravitation", "m/s²"), ("quaternion_norm", "–"),
)

# Rate (1/s) at which the quaternion kinematics pull |q| back to 1: the norm
# error e = |q|² − 1 obeys ė = −QUATERNION_NORM_GAIN e (1 + e) exactly, so
# integration drift decays with a 1 s time constant. Far below any step
# limit (RK4 is stable for gain × step < 2.78), and the term is along q, so
# it never changes the attitude that q stands for.
QUATERNION_NORM_GAIN = 1.0


@dataclass(frozen=True)
class Planet:
    """A rotating ellipsoid of revolution (a sphere when f = 0) and its gravitation."""

    name: str
    equatorial_radius: float        # m, a
    flattening: float               # –, f (0: a sphere of radius a)
    rotation_rate: float            # rad/s, ω_E about the ECEF z axis
    gravitational_parameter: float  # m³/s², GM
    j2: float                       # –, second zonal harmonic (0: 1/R² gravitation)

    @property
    def eccentricity_squared(self) -> float:
        """e² = f (2 − f)."""
        return self.flattening * (2.0 - self.flattening)

    @property
    def is_sphere(self) -> bool:
        return self.flattening == 0.0


# NIMA TR8350.2, Table 3.1 (defining parameters) and Table 3.3 (C̄₂,₀ of the
# WGS-84 EGM96 model; J2 = −√5 C̄₂,₀).
WGS84_NORMALIZED_C20 = -0.484166774985e-3
WGS84 = Planet(
    name="wgs84",
    equatorial_radius=6_378_137.0,
    flattening=1.0 / 298.257223563,
    rotation_rate=7.292115e-5,
    gravitational_parameter=3.986004418e14,
    j2=-math.sqrt(5.0) * WGS84_NORMALIZED_C20,
)
# The sphere of the NESC cases 4 and 5: the WGS-84 authalic radius (the sphere
# of the ellipsoid's area, NIMA TR8350.2 Table 3.5), to the digits the NESC
# simulators use (tests/data/nesc/cases.toml), and WGS-84's GM.
SPHERE = Planet(
    name="sphere",
    equatorial_radius=6_371_007.1809,
    flattening=0.0,
    rotation_rate=0.0,
    gravitational_parameter=WGS84.gravitational_parameter,
    j2=0.0,
)
ROTATING_SPHERE = replace(SPHERE, name="rotating_sphere", rotation_rate=WGS84.rotation_rate)
PLANETS: tuple[Planet, ...] = (SPHERE, ROTATING_SPHERE, WGS84)


# --- quaternions -------------------------------------------------------------

def quaternion_product(a: ca.SX, b: ca.SX) -> ca.SX:
    """Hamilton product a ⊗ b of scalar-first quaternions."""
    a0, av = a[0], a[1:4]
    b0, bv = b[0], b[1:4]
    return ca.vertcat(a0 * b0 - ca.dot(av, bv), a0 * bv + b0 * av + ca.cross(av, bv))


def body_from_ecef(q: ca.SX) -> ca.SX:
    """C_BE: ECEF components → body components, C_BE = R(q)ᵀ with R the
    rotation matrix of q. Written homogeneous in q and divided by |q|², so it
    is the exact rotation of q/|q| for any q ≠ 0: a norm drift between two
    renormalisations never scales a force or a velocity."""
    q0, q1, q2, q3 = q[0], q[1], q[2], q[3]
    n = q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3
    rotation = ca.vertcat(
        ca.horzcat(q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2)),
        ca.horzcat(2 * (q1 * q2 + q0 * q3), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, 2 * (q2 * q3 - q0 * q1)),
        ca.horzcat(2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3),
    )
    return rotation.T / n


def quaternion_kinematics(q: ca.SX, earth_relative_rate: ca.SX) -> ca.SX:
    """q̇ = ½ q ⊗ (0, ω_BE) + ½ k (1 − |q|²) q, with ω_BE the body's rate
    with respect to the Earth in body axes and k = QUATERNION_NORM_GAIN."""
    norm_error = 1 - ca.dot(q, q)
    rate = ca.vertcat(0, earth_relative_rate)
    return 0.5 * quaternion_product(q, rate) + 0.5 * QUATERNION_NORM_GAIN * norm_error * q


def axis_quaternion(axis: int, angle: ca.SX) -> ca.SX:
    """q of the component transformation for a rotation of the axes by
    `angle` about `axis` (0, 1, 2): R(q)ᵀ = frames.rotation_about_*(angle)."""
    half = angle / 2
    vector = [ca.SX(0), ca.SX(0), ca.SX(0)]
    vector[axis] = ca.sin(half)
    return ca.vertcat(ca.cos(half), *vector)


def quaternion_from_euler(phi: ca.SX, theta: ca.SX, psi: ca.SX) -> ca.SX:
    """q_BN of the 3-2-1 Euler angles: C_BN = rot_x(φ) rot_y(θ) rot_z(ψ) =
    R(q_z ⊗ q_y ⊗ q_x)ᵀ."""
    return quaternion_product(
        axis_quaternion(2, psi), quaternion_product(axis_quaternion(1, theta), axis_quaternion(0, phi)),
    )


def ned_quaternion(lat: ca.SX, lon: ca.SX) -> ca.SX:
    """q_NE: C_NE = rot_y(−φ − π/2) rot_z(λ) = R(q_z(λ) ⊗ q_y(−φ − π/2))ᵀ."""
    return quaternion_product(axis_quaternion(2, lon), axis_quaternion(1, -lat - math.pi / 2))


def euler_from_dcm(c_bn: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
    """(φ, θ, ψ) of C_BN = rot_x(φ) rot_y(θ) rot_z(ψ) (frames.earth_to_body).

    θ by atan2 of −c₁₃ against √(c₁₁² + c₁₂²) = |cos θ| rather than asin, so
    it is accurate near ±90° (where φ and ψ lose their meaning, as Euler
    angles must)."""
    phi = ca.atan2(c_bn[1, 2], c_bn[2, 2])
    theta = ca.atan2(-c_bn[0, 2], ca.sqrt(c_bn[0, 0] ** 2 + c_bn[0, 1] ** 2))
    psi = ca.atan2(c_bn[0, 1], c_bn[0, 0])
    return phi, theta, psi


# --- geodesy -----------------------------------------------------------------

def ned_from_ecef(sin_lat: ca.SX, cos_lat: ca.SX, sin_lon: ca.SX, cos_lon: ca.SX) -> ca.SX:
    """C_NE: ECEF components → local north-east-down components."""
    return ca.vertcat(
        ca.horzcat(-sin_lat * cos_lon, -sin_lat * sin_lon, cos_lat),
        ca.horzcat(-sin_lon, cos_lon, 0),
        ca.horzcat(-cos_lat * cos_lon, -cos_lat * sin_lon, -sin_lat),
    )


def ecef_from_geodetic(planet: Planet, lat: ca.SX, lon: ca.SX, h: ca.SX) -> ca.SX:
    """r = ((N + h) cos φ cos λ, (N + h) cos φ sin λ, (N (1 − e²) + h) sin φ),
    N = a / √(1 − e² sin² φ) (NIMA TR8350.2 eq. 4-14)."""
    e2 = planet.eccentricity_squared
    sin_lat = ca.sin(lat)
    normal_radius = planet.equatorial_radius / ca.sqrt(1 - e2 * sin_lat ** 2)
    horizontal = (normal_radius + h) * ca.cos(lat)
    return ca.vertcat(
        horizontal * ca.cos(lon), horizontal * ca.sin(lon), (normal_radius * (1 - e2) + h) * sin_lat,
    )


@dataclass(frozen=True)
class Geodetic:
    latitude: ca.SX      # rad, geodetic
    longitude: ca.SX     # rad, (−π, π]
    altitude: ca.SX      # m above the ellipsoid
    sin_latitude: ca.SX
    cos_latitude: ca.SX


# Below this s of Vermeille's form, (t + 1/t)/2 by its series in s.
VERMEILLE_SERIES_BELOW = 1e-8


def _half_t_plus_inverse(s: ca.SX) -> ca.SX:
    """(t + 1/t)/2 of Vermeille's t = (1 + s + √(s (2 + s)))^(1/3): with
    cosh A = 1 + s it is c = cosh(A/3), the root near 1 of 4c³ − 3c = 1 + s,
    an analytic function of s. The closed form's √ has an infinite slope at
    s = 0 (the equator, z = 0), where its derivative is 0·∞ = NaN; below
    VERMEILLE_SERIES_BELOW the series c = 1 + s/9 − 4 s²/243 + O(s³)
    (error below 1e-24) takes its place, so the Jacobians are finite there."""
    t = (1 + s + ca.sqrt(s * (2 + s))) ** (1.0 / 3.0)
    series = 1 + s / 9 - 4 * s * s / 243
    # s < 0 lies within 43 km of the Earth's centre, where no geodetic
    # position exists: the closed form's NaN stays.
    near_the_equator = ca.logic_and(s >= 0, s < VERMEILLE_SERIES_BELOW)
    return ca.if_else(near_the_equator, series, (t + 1 / t) / 2)


def geodetic_from_ecef(planet: Planet, r: ca.SX) -> Geodetic:
    """Geodetic latitude, longitude and altitude of the ECEF point r.

    The ellipsoid by Vermeille's closed form (2002, eqs. 1-10 in his
    notation p, q, r, s, t, u, v, w, k, D); the sphere by its own closed form.
    sin φ and cos φ come from the same quantities (tan φ = z / D), so the
    local frame needs no trigonometry of φ.
    """
    x, y, z = r[0], r[1], r[2]
    rho_squared = x * x + y * y
    longitude = ca.atan2(y, x)
    if planet.is_sphere:
        rho = ca.sqrt(rho_squared)
        distance = ca.sqrt(rho_squared + z * z)
        return Geodetic(ca.atan2(z, rho), longitude, distance - planet.equatorial_radius,
                        z / distance, rho / distance)
    a, e2 = planet.equatorial_radius, planet.eccentricity_squared
    e4 = e2 * e2
    p = rho_squared / (a * a)
    q = (1 - e2) * z * z / (a * a)
    r_ = (p + q - e4) / 6
    s = e4 * p * q / (4 * r_ ** 3)
    u = r_ * (1 + 2 * _half_t_plus_inverse(s))
    v = ca.sqrt(u * u + e4 * q)
    w = e2 * (u + v - q) / (2 * v)
    k = ca.sqrt(u + v + w * w) - w
    d = k * ca.sqrt(rho_squared) / (k + e2)
    hypotenuse = ca.sqrt(d * d + z * z)
    return Geodetic(ca.atan2(z, d), longitude, (k + e2 - 1) / k * hypotenuse,
                    z / hypotenuse, d / hypotenuse)


def ned_frame(geodetic: Geodetic, r: ca.SX) -> ca.SX:
    """C_NE at the point r of geodetic coordinates `geodetic`."""
    rho = ca.sqrt(r[0] ** 2 + r[1] ** 2)
    return ned_from_ecef(geodetic.sin_latitude, geodetic.cos_latitude, r[1] / rho, r[0] / rho)


# --- gravitation -------------------------------------------------------------

def gravitation(planet: Planet, r: ca.SX) -> ca.SX:
    """Gravitational acceleration (attraction only, no centrifugal term) in ECEF.

    μ/r² toward the centre, plus the J2 term (Vallado, section 8.6.1): with
    c = (3/2) J2 (a/r)² and ζ = z/r,
        g_x,y = −μ x,y / r³ (1 + c (1 − 5 ζ²)),  g_z = −μ z / r³ (1 + c (3 − 5 ζ²)).
    Axially symmetric, so the same in inertial and Earth-fixed axes.
    """
    x, y, z = r[0], r[1], r[2]
    distance_squared = x * x + y * y + z * z
    distance = ca.sqrt(distance_squared)
    mu_over_r3 = planet.gravitational_parameter / (distance_squared * distance)
    if planet.j2 == 0.0:
        return -mu_over_r3 * r
    c = 1.5 * planet.j2 * planet.equatorial_radius ** 2 / distance_squared
    zeta_squared = z * z / distance_squared
    equatorial = 1 + c * (1 - 5 * zeta_squared)
    polar = 1 + c * (3 - 5 * zeta_squared)
    return -mu_over_r3 * ca.vertcat(x * equatorial, y * equatorial, z * polar)


def earth_rate(planet: Planet) -> ca.SX:
    """ω_E in ECEF axes."""
    return ca.vertcat(0, 0, planet.rotation_rate)


# --- equations of motion -----------------------------------------------------

def translational_equations(planet: Planet, r: ca.SX, v: ca.SX, specific_force_ecef: ca.SX) -> ca.SX:
    """v̇ = f + g(r) − 2 ω_E × v − ω_E × (ω_E × r), Newton's law in the
    rotating ECEF frame (Stevens, Lewis & Johnson, section 1.8), with f the
    non-gravitational force per unit mass in ECEF axes."""
    omega = earth_rate(planet)
    if planet.rotation_rate == 0.0:
        return specific_force_ecef + gravitation(planet, r)
    return (specific_force_ecef + gravitation(planet, r)
            - 2 * ca.cross(omega, v) - ca.cross(omega, ca.cross(omega, r)))


def earth_relative_body_rate(planet: Planet, c_be: ca.SX, inertial_rate: ca.SX) -> ca.SX:
    """ω_BE = ω_BI − C_BE ω_E, in body axes."""
    if planet.rotation_rate == 0.0:
        return inertial_rate
    return inertial_rate - ca.mtimes(c_be, earth_rate(planet))


@dataclass(frozen=True)
class EarthState:
    """Named views of the 13-state vector (docs/conventions.md order)."""

    position: ca.SX       # m, ECEF
    velocity: ca.SX       # m/s, Earth-relative, ECEF axes
    quaternion: ca.SX     # q_BE, scalar first
    angular_rate: ca.SX   # rad/s, ω_BI in body axes

    @staticmethod
    def from_vector(x: ca.SX) -> "EarthState":
        return EarthState(x[0:3], x[3:6], x[6:10], x[10:13])


def inertia_from_parameters(p: ca.SX) -> tuple[ca.SX, rigid_body.InertiaTensor]:
    """(m, inertia) from p = (m, Ix, Iy, Iz, Ixy, Iyz, Ixz)."""
    return p[0], rigid_body.InertiaTensor(p[1], p[2], p[3], p[4], p[5], p[6])


def state_derivative(
    planet: Planet, x: ca.SX, force: ca.SX, moment: ca.SX, mass: ca.SX, inertia: rigid_body.InertiaTensor,
) -> ca.SX:
    """ẋ (13) under body-axis force (X, Y, Z) and moment (L, M, N) about the
    centre of mass; gravitation is added here, so `force` excludes it."""
    s = EarthState.from_vector(x)
    c_be = body_from_ecef(s.quaternion)
    specific_force_ecef = ca.mtimes(c_be.T, force) / mass
    return ca.vertcat(
        s.velocity,
        translational_equations(planet, s.position, s.velocity, specific_force_ecef),
        quaternion_kinematics(s.quaternion, earth_relative_body_rate(planet, c_be, s.angular_rate)),
        rigid_body.moment_equations(moment, inertia, s.angular_rate),
    )


def state_from_geodetic(planet: Planet, g: ca.SX) -> ca.SX:
    """The state x of a geodetic initial condition g = (φ, λ, h, v_N, v_E,
    v_D, Euler φ, θ, ψ with respect to NED, inertial body rates p, q, r)."""
    lat, lon, h = g[0], g[1], g[2]
    position = ecef_from_geodetic(planet, lat, lon, h)
    c_ne = ned_from_ecef(ca.sin(lat), ca.cos(lat), ca.sin(lon), ca.cos(lon))
    velocity = ca.mtimes(c_ne.T, g[3:6])
    # C_BE = C_BN C_NE = R(q_NE ⊗ q_BN)ᵀ.
    q_be = quaternion_product(ned_quaternion(lat, lon), quaternion_from_euler(g[6], g[7], g[8]))
    return ca.vertcat(position, velocity, q_be, g[9:12])


def outputs(planet: Planet, x: ca.SX, wind_ned: ca.SX) -> ca.SX:
    """The OUTPUTS vector: geodetic position, NED velocity, Euler angles,
    Earth-relative body rates, air data in the steady wind `wind_ned` (the
    air mass's velocity with respect to the Earth, NED), gravitation magnitude
    and |q|.

    On the Earth's axis (x = y = 0 exactly) the local frame, and so the
    velocity and Euler outputs, are undefined (NaN)."""
    s = EarthState.from_vector(x)
    geodetic = geodetic_from_ecef(planet, s.position)
    c_ne = ned_frame(geodetic, s.position)
    c_be = body_from_ecef(s.quaternion)
    c_bn = ca.mtimes(c_be, c_ne.T)
    phi, theta, psi = euler_from_dcm(c_bn)
    air_velocity_body = ca.mtimes(c_be, s.velocity - ca.mtimes(c_ne.T, wind_ned))
    airspeed = ca.norm_2(air_velocity_body)
    air = atmosphere.standard_atmosphere(geodetic.altitude)
    return ca.vertcat(
        geodetic.latitude, geodetic.longitude, geodetic.altitude,
        ca.mtimes(c_ne, s.velocity),
        phi, theta, psi,
        earth_relative_body_rate(planet, c_be, s.angular_rate),
        air_velocity_body, airspeed,
        air.temperature, air.pressure, air.density, air.speed_of_sound,
        airspeed / air.speed_of_sound, 0.5 * air.density * airspeed ** 2,
        ca.norm_2(gravitation(planet, s.position)),
        ca.norm_2(s.quaternion),
    )
