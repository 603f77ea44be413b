"""The Stevens & Lewis F-16: the low-fidelity nonlinear model of *Aircraft
Control and Simulation* (Stevens, Lewis & Johnson, 3rd ed., 2015), Appendix A,
subroutine F (docs/conventions.md "F-16").

One function per group of equations of F: air data (ADC), the engine (TGEAR,
PDOT, RTAU, THRUST), the aerodynamic coefficients with their damping and
moment-reference terms, forces and moments; the rigid body of section 4.1
(rigid_body.py) integrates them.

The state is the project's body-axis state plus the engine power; SI inside.
The book works in ft, slug, lbf, °R and degrees; its constants are converted
to SI once, in `BookUnits` below, and its tables (derive/tables/f16/, in the
book's units) are called with the arguments in the book's units: α, β and the
surfaces in degrees, altitude in ft, thrust out in lbf.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import casadi as ca

from . import earth_vehicle, rigid_body, tables

# --- units -------------------------------------------------------------------


class BookUnits:
    """SI per unit of the book (foot–slug–second, pound-force, degree Rankine).
    Exact definitions: the international foot and pound, standard gravity."""

    METRE_PER_FOOT = 0.3048
    NEWTON_PER_POUND_FORCE = 0.45359237 * 9.80665
    KILOGRAM_PER_SLUG = NEWTON_PER_POUND_FORCE / METRE_PER_FOOT  # 1 slug = 1 lbf·s²/ft
    KELVIN_PER_RANKINE = 5.0 / 9.0
    DEGREE_PER_RADIAN = 180.0 / math.pi
    KG_M2_PER_SLUG_FT2 = KILOGRAM_PER_SLUG * METRE_PER_FOOT**2
    PASCAL_PER_PSF = NEWTON_PER_POUND_FORCE / METRE_PER_FOOT**2
    KG_PER_M3_PER_SLUG_PER_FT3 = KILOGRAM_PER_SLUG / METRE_PER_FOOT**3


# --- arrays ------------------------------------------------------------------

STATE_NAMES: tuple[str, ...] = rigid_body.STATE_NAMES + ("power",)
STATE_UNITS: tuple[str, ...] = rigid_body.STATE_UNITS + ("%",)
STATE_DERIVATIVE_UNITS: tuple[str, ...] = rigid_body.STATE_DERIVATIVE_UNITS + ("%/s",)
CONTROL_NAMES: tuple[str, ...] = ("throttle", "elevator", "aileron", "rudder")
CONTROL_UNITS: tuple[str, ...] = ("0…1", "rad", "rad", "rad")

PARAMETERS: tuple[tuple[str, str], ...] = (
    ("mass", "kg"), ("g", "m/s²"),
    ("ix", "kg·m²"), ("iy", "kg·m²"), ("iz", "kg·m²"), ("ixz", "kg·m²"),
    ("s_ref", "m²"), ("b_span", "m"), ("c_bar", "m"),
    ("xcg_ref", "–"), ("xcg", "–"), ("engine_momentum", "kg·m²/s"),
)
PARAMETER_NAMES: tuple[str, ...] = tuple(name for name, _ in PARAMETERS)
PARAMETER_UNITS: tuple[str, ...] = tuple(unit for _, unit in PARAMETERS)


@dataclass(frozen=True)
class BookConstants:
    """Appendix A.1 and A.5, in the book's units.

    The mass is the one the book's check values were computed with,
    1/m = 1.57e-3 slug⁻¹ (W = 20 490.446 lbf at g = 32.17 ft/s²), not the
    20 500 lb the text prints. Jxx is 9 496 as the book's code uses (the text
    prints 9 456). Jxz is the positive integral ∫xz dm, the project's Ixz.
    """

    inverse_mass: float = 1.57e-3  # 1/slug
    g: float = 32.17  # ft/s²
    jxx: float = 9496.0  # slug·ft²
    jyy: float = 55814.0
    jzz: float = 63100.0
    jxz: float = 982.0
    s: float = 300.0  # ft²
    b: float = 30.0  # ft
    c_bar: float = 11.32  # ft
    xcg_ref: float = 0.35  # fraction of c̄
    engine_momentum: float = 160.0  # slug·ft²/s, along +x body

    def parameters(self, xcg: float) -> list[float]:
        """The kernel's parameter array (PARAMETERS, SI) at the moment reference xcg."""
        u = BookUnits
        inertia = [j * u.KG_M2_PER_SLUG_FT2 for j in (self.jxx, self.jyy, self.jzz, self.jxz)]
        return [
            u.KILOGRAM_PER_SLUG / self.inverse_mass, self.g * u.METRE_PER_FOOT, *inertia,
            self.s * u.METRE_PER_FOOT**2, self.b * u.METRE_PER_FOOT, self.c_bar * u.METRE_PER_FOOT,
            self.xcg_ref, xcg, self.engine_momentum * u.KG_M2_PER_SLUG_FT2,
        ]


BOOK = BookConstants()


@dataclass(frozen=True)
class Parameters:
    mass: ca.SX
    g: ca.SX
    inertia: rigid_body.InertiaTensor
    s_ref: ca.SX
    b_span: ca.SX
    c_bar: ca.SX
    xcg_ref: ca.SX
    xcg: ca.SX
    engine_momentum: ca.SX

    @staticmethod
    def from_vector(p: ca.SX) -> "Parameters":
        return Parameters(p[0], p[1], rigid_body.InertiaTensor.symmetric(p[2], p[3], p[4], p[5]),
                          p[6], p[7], p[8], p[9], p[10], p[11])


# --- tables ------------------------------------------------------------------

TABLE_DIRECTORY = tables.TABLE_DIRECTORY / "f16"
DAMPING_NAMES: tuple[str, ...] = ("cxq", "cyr", "cyp", "czq", "clr", "clp", "cmq", "cnr", "cnp")
TABLE_NAMES: tuple[str, ...] = (
    *DAMPING_NAMES, "cx", "cz0", "cm", "cl", "cn", "dlda", "dldr", "dnda", "dndr",
    "thrust_idle", "thrust_mil", "thrust_max",
)


@dataclass(frozen=True)
class Tables:
    """Every table of Appendix A, by the book's name (file f16_<name>.toml)."""

    by_name: dict[str, tables.Table]

    @staticmethod
    def load(directory: Path = TABLE_DIRECTORY) -> "Tables":
        return Tables({name: tables.load(f"f16_{name}", directory) for name in TABLE_NAMES})

    def __getattr__(self, name: str) -> tables.Table:
        try:
            return self.__dict__["by_name"][name]
        except KeyError:
            raise AttributeError(name) from None


# --- air data (ADC) ----------------------------------------------------------


class Atmosphere:
    """The book's ADC, its constants in SI: T = T0 (1 − k h), frozen at 390 °R
    from 35 000 ft up; ρ = ρ0 (1 − k h)^4.14 at every altitude (only T is
    frozen)."""

    LAPSE = 0.703e-5 / BookUnits.METRE_PER_FOOT  # 1/m (book: 0.703e-5 per ft)
    T0 = 519.0 * BookUnits.KELVIN_PER_RANKINE  # K
    T_ABOVE_TROPOPAUSE = 390.0 * BookUnits.KELVIN_PER_RANKINE  # K
    TROPOPAUSE = 35000.0 * BookUnits.METRE_PER_FOOT  # m
    RHO0 = 2.377e-3 * BookUnits.KG_PER_M3_PER_SLUG_PER_FT3  # kg/m³
    DENSITY_EXPONENT = 4.14
    GAMMA = 1.4
    # 1716.3 ft·lbf/(slug·°R) = ft²/(s²·°R)
    GAS_CONSTANT = 1716.3 * BookUnits.METRE_PER_FOOT**2 / BookUnits.KELVIN_PER_RANKINE  # J/(kg·K)


@dataclass(frozen=True)
class AirData:
    speed: ca.SX  # m/s
    alpha: ca.SX  # rad
    beta: ca.SX  # rad
    altitude: ca.SX  # m
    mach: ca.SX
    qbar: ca.SX  # Pa


def air_data(velocity: ca.SX, altitude: ca.SX) -> AirData:
    """VT, α, β from the body-axis velocity; Mach and q̄ from the book's ADC."""
    u, v, w = velocity[0], velocity[1], velocity[2]
    speed = ca.sqrt(u * u + v * v + w * w)
    a = Atmosphere
    tfac = 1.0 - a.LAPSE * altitude
    temperature = ca.if_else(altitude >= a.TROPOPAUSE, a.T_ABOVE_TROPOPAUSE, a.T0 * tfac)
    rho = a.RHO0 * tfac**a.DENSITY_EXPONENT
    mach = speed / ca.sqrt(a.GAMMA * a.GAS_CONSTANT * temperature)
    return AirData(speed, ca.atan2(w, u), ca.asin(v / speed), altitude, mach, 0.5 * rho * speed * speed)


# --- engine ------------------------------------------------------------------

MILITARY_POWER = 50.0  # %, the power at which afterburning starts


def throttle_gearing(throttle: ca.SX) -> ca.SX:
    """TGEAR: commanded power (%) from throttle (0…1); 0.77 is military power."""
    return ca.if_else(throttle <= 0.77, 64.94 * throttle, 217.38 * throttle - 117.38)


def reciprocal_time_constant(power_change: ca.SX) -> ca.SX:
    """RTAU (1/s) of a power change (%)."""
    return ca.if_else(power_change <= 25.0, 1.0,
                      ca.if_else(power_change >= 50.0, 0.1, 1.9 - 0.036 * power_change))


def power_rate(power: ca.SX, commanded: ca.SX) -> ca.SX:
    """PDOT (%/s): the first-order lag of the power towards the command, through
    60 % when the command crosses military power from below, through 40 % from
    above; 5 1/s while afterburning."""
    afterburning = power >= MILITARY_POWER
    commanded_afterburner = commanded >= MILITARY_POWER
    target = ca.if_else(commanded_afterburner,
                        ca.if_else(afterburning, commanded, 60.0),
                        ca.if_else(afterburning, 40.0, commanded))
    rate = ca.if_else(afterburning, 5.0, reciprocal_time_constant(target - power))
    return rate * (target - power)


def engine_thrust(data: Tables, power: ca.SX, altitude: ca.SX, mach: ca.SX) -> ca.SX:
    """THRUST (N) along +x body: idle to military below 50 %, military to
    maximum above, each table bilinear in (altitude, Mach)."""
    altitude_ft = altitude / BookUnits.METRE_PER_FOOT
    idle = data.thrust_idle(altitude_ft, mach)
    military = data.thrust_mil(altitude_ft, mach)
    maximum = data.thrust_max(altitude_ft, mach)
    thrust_lbf = ca.if_else(power < MILITARY_POWER,
                            idle + (military - idle) * power * 0.02,
                            military + (maximum - military) * (power - MILITARY_POWER) * 0.02)
    return thrust_lbf * BookUnits.NEWTON_PER_POUND_FORCE


# --- aerodynamics ------------------------------------------------------------

AILERON_SCALE_DEG = 20.0  # DLDA, DNDA and CY are per (aileron / 20°), not per its 21.5° limit
RUDDER_SCALE_DEG = 30.0
ELEVATOR_SCALE_DEG = 25.0  # CZ's elevator term


@dataclass(frozen=True)
class Coefficients:
    """CXT, CYT, CZT, CLT, CMT, CNT of subroutine F (body axes)."""

    cx: ca.SX
    cy: ca.SX
    cz: ca.SX
    cl: ca.SX
    cm: ca.SX
    cn: ca.SX


def static_coefficients(data: Tables, alpha_deg: ca.SX, beta_deg: ca.SX,
                        elevator_deg: ca.SX, aileron_deg: ca.SX, rudder_deg: ca.SX) -> Coefficients:
    """The tables and the book's closed forms CY and CZ, before damping."""
    aileron = aileron_deg / AILERON_SCALE_DEG
    rudder = rudder_deg / RUDDER_SCALE_DEG
    return Coefficients(
        cx=data.cx(alpha_deg, elevator_deg),
        cy=-0.02 * beta_deg + 0.021 * aileron + 0.086 * rudder,
        # 57.3 is the book's, part of the model (not the rad→deg conversion).
        cz=data.cz0(alpha_deg) * (1.0 - (beta_deg / 57.3) ** 2) - 0.19 * (elevator_deg / ELEVATOR_SCALE_DEG),
        cl=data.cl(alpha_deg, beta_deg) + data.dlda(alpha_deg, beta_deg) * aileron
        + data.dldr(alpha_deg, beta_deg) * rudder,
        cm=data.cm(alpha_deg, elevator_deg),
        cn=data.cn(alpha_deg, beta_deg) + data.dnda(alpha_deg, beta_deg) * aileron
        + data.dndr(alpha_deg, beta_deg) * rudder,
    )


def damped_coefficients(data: Tables, static: Coefficients, alpha_deg: ca.SX, speed: ca.SX,
                        angular_rate: ca.SX, p: Parameters) -> Coefficients:
    """The damping terms (body rates, per rad of p b/2V, q c̄/2V, r b/2V) and
    the move of the moment reference from xcg_ref to xcg. As in the book, Cm
    takes CZ and Cn takes CY after their damping terms."""
    d = {name: getattr(data, name)(alpha_deg) for name in DAMPING_NAMES}
    rate_p, rate_q, rate_r = angular_rate[0], angular_rate[1], angular_rate[2]
    half_over_speed = 0.5 / speed
    span_factor = p.b_span * half_over_speed
    pitch = p.c_bar * rate_q * half_over_speed
    cx = static.cx + pitch * d["cxq"]
    cy = static.cy + span_factor * (d["cyr"] * rate_r + d["cyp"] * rate_p)
    cz = static.cz + pitch * d["czq"]
    cl = static.cl + span_factor * (d["clr"] * rate_r + d["clp"] * rate_p)
    reference_shift = p.xcg_ref - p.xcg
    cm = static.cm + pitch * d["cmq"] + cz * reference_shift
    cn = static.cn + span_factor * (d["cnr"] * rate_r + d["cnp"] * rate_p) - cy * reference_shift * p.c_bar / p.b_span
    return Coefficients(cx, cy, cz, cl, cm, cn)


def force_moment(c: Coefficients, qbar: ca.SX, thrust: ca.SX, p: Parameters) -> tuple[ca.SX, ca.SX]:
    """Body-axis aerodynamic plus propulsive force (N) and moment (N·m)."""
    qs = qbar * p.s_ref
    force = ca.vertcat(qs * c.cx + thrust, qs * c.cy, qs * c.cz)
    moment = ca.vertcat(qs * p.b_span * c.cl, qs * p.c_bar * c.cm, qs * p.b_span * c.cn)
    return force, moment


def engine_gyroscopic_moment(angular_rate: ca.SX, engine_momentum: ca.SX) -> ca.SX:
    """−ω × h of the engine's angular momentum h = (h_x, 0, 0): the book's
    −R h_x in Q̇ and +Q h_x in the N of Ṗ and Ṙ."""
    return -ca.cross(angular_rate, ca.vertcat(engine_momentum, 0, 0))


# --- air data output -----------------------------------------------------------

AIR_DATA_OUTPUTS: tuple[tuple[str, str], ...] = (
    ("V", "m/s"), ("alpha", "rad"), ("beta", "rad"), ("h", "m"), ("mach", "–"), ("qbar", "Pa"),
    ("thrust", "N"), ("power_command", "%"),
)


def air_data_vector(x: ca.SX, u: ca.SX, data: Tables) -> ca.SX:
    """The book's air data (ADC), the engine's thrust and commanded power, in
    the order of AIR_DATA_OUTPUTS."""
    body = rigid_body.RigidBodyState.from_vector(x[0:12])
    air = air_data(body.velocity, -body.position[2])
    thrust = engine_thrust(data, x[12], air.altitude, air.mach)
    return ca.vertcat(air.speed, air.alpha, air.beta, air.altitude, air.mach, air.qbar,
                      thrust, throttle_gearing(u[0]))


# --- subroutine F ------------------------------------------------------------


def force_moment_in(velocity: ca.SX, altitude: ca.SX, aero_rate: ca.SX, inertial_rate: ca.SX, power: ca.SX,
                    u: ca.SX, p: Parameters, data: Tables) -> tuple[ca.SX, ca.SX]:
    """Body-axis aerodynamic plus propulsive force (N) and moment (N·m) of
    subroutine F, with the engine's gyroscopic moment: the one builder of the
    flat and the round Earth. `velocity` is relative to the air and
    `aero_rate` the body's rate relative to it (the damping's); the rotor's
    angular momentum turns with the body's inertial rate `inertial_rate`.
    The air data are the book's ADC at the geometric altitude."""
    elevator, aileron, rudder = u[1], u[2], u[3]
    air = air_data(velocity, altitude)
    to_deg = BookUnits.DEGREE_PER_RADIAN
    alpha_deg = air.alpha * to_deg
    static = static_coefficients(data, alpha_deg, air.beta * to_deg,
                                 elevator * to_deg, aileron * to_deg, rudder * to_deg)
    coefficients = damped_coefficients(data, static, alpha_deg, air.speed, aero_rate, p)
    thrust = engine_thrust(data, power, air.altitude, air.mach)
    force, moment = force_moment(coefficients, air.qbar, thrust, p)
    return force, moment + engine_gyroscopic_moment(inertial_rate, p.engine_momentum)


def state_derivative(x: ca.SX, u: ca.SX, p_vector: ca.SX, data: Tables) -> ca.SX:
    """ẋ (13) of the F-16 at state x (STATE_NAMES), controls u (CONTROL_NAMES)
    and parameters p (PARAMETERS)."""
    p = Parameters.from_vector(p_vector)
    body = rigid_body.RigidBodyState.from_vector(x[0:12])
    power = x[12]
    force, moment = force_moment_in(body.velocity, -body.position[2], body.angular_rate, body.angular_rate,
                                    power, u, p, data)
    xdot_body = rigid_body.state_derivative(x[0:12], force, moment, p.mass, p.g, p.inertia)
    return ca.vertcat(xdot_body, power_rate(power, throttle_gearing(u[0])))


def round_earth_force_moment(air: earth_vehicle.RoundEarthAir, u: ca.SX, p_vector: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
    """Force, moment and power rate over a round Earth. The air data are the
    book's ADC at the geometric altitude (its tables, thrust deck and checks
    were computed in that atmosphere, not in US 1976), so the F-16 is the
    same model over every Earth; the power is the vehicle's own state."""
    p, power = Parameters.from_vector(p_vector), air.own_states[0]
    force, moment = force_moment_in(air.air_velocity, air.altitude, air.rates, air.inertial_rate, power, u, p,
                                    Tables.load())
    return force, moment, power_rate(power, throttle_gearing(u[0]))


def round_earth_mass_inertia(p_vector: ca.SX) -> tuple[ca.SX, rigid_body.InertiaTensor]:
    p = Parameters.from_vector(p_vector)
    return p.mass, p.inertia


ROUND_EARTH = earth_vehicle.Adaptor(
    prefix="f16", title="Stevens & Lewis F-16", source="derive/flightgen_derive/f16.py",
    control_names=CONTROL_NAMES, control_units=CONTROL_UNITS,
    parameter_names=PARAMETER_NAMES, parameter_units=PARAMETER_UNITS,
    force_moment_parameters=len(PARAMETERS), trim_parameters=len(PARAMETERS),
    own_state_names=("power",), own_state_units=("%",), own_rate_units=("%/s",),
    reads_air_acceleration=False, reads_motion=True,
    force_moment=round_earth_force_moment, mass_inertia=round_earth_mass_inertia,
)
