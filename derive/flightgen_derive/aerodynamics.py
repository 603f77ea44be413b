"""Aerodynamic and propulsive model of the aircraft (docs/conventions.md
"Aircraft: model"): air data, non-dimensional rates, coefficients, body-axis
forces and moments, thrust."""

from __future__ import annotations

from dataclasses import dataclass

import casadi as ca

from .atmosphere import SEA_LEVEL_DENSITY, AtmosphereState, standard_atmosphere


@dataclass(frozen=True)
class Geometry:
    s_ref: ca.SX    # wing area S, m²
    c_bar: ca.SX    # mean aerodynamic chord, m
    b_span: ca.SX   # span, m


@dataclass(frozen=True)
class Propulsion:
    thrust_max: ca.SX                # N, at sea level
    thrust_density_exponent: ca.SX   # n in T = δT T_max (ρ/ρ0)^n
    thrust_z_offset: ca.SX           # m, thrust line below the centre of mass


@dataclass(frozen=True)
class CoefficientDerivatives:
    """Field names are the parameter names of docs/conventions.md."""

    mach_ref: ca.SX
    c_lift_0: ca.SX
    c_lift_alpha: ca.SX
    c_lift_mach: ca.SX
    c_lift_q: ca.SX
    c_lift_alpha_dot: ca.SX
    c_lift_de: ca.SX
    c_drag_0: ca.SX
    c_drag_k: ca.SX
    c_lift_min_drag: ca.SX
    c_drag_mach: ca.SX
    c_m_0: ca.SX
    c_m_alpha: ca.SX
    c_m_mach: ca.SX
    c_m_q: ca.SX
    c_m_alpha_dot: ca.SX
    c_m_de: ca.SX
    c_y_beta: ca.SX
    c_y_p: ca.SX
    c_y_r: ca.SX
    c_y_da: ca.SX
    c_y_dr: ca.SX
    c_roll_beta: ca.SX
    c_roll_p: ca.SX
    c_roll_r: ca.SX
    c_roll_da: ca.SX
    c_roll_dr: ca.SX
    c_n_beta: ca.SX
    c_n_p: ca.SX
    c_n_r: ca.SX
    c_n_da: ca.SX
    c_n_dr: ca.SX


@dataclass(frozen=True)
class Controls:
    elevator: ca.SX   # δe, rad, trailing edge down positive
    aileron: ca.SX    # δa, rad, right trailing edge down positive
    rudder: ca.SX     # δr, rad, trailing edge left positive
    throttle: ca.SX   # δT, 0…1

    @staticmethod
    def from_vector(u: ca.SX) -> "Controls":
        return Controls(u[0], u[1], u[2], u[3])


@dataclass(frozen=True)
class AirData:
    airspeed: ca.SX          # V, m/s
    alpha: ca.SX             # rad
    beta: ca.SX              # rad
    altitude: ca.SX          # h = −z_d, m
    mach: ca.SX
    dynamic_pressure: ca.SX  # q̄, Pa
    atmosphere: AtmosphereState


def air_data(velocity: ca.SX, z_down: ca.SX) -> AirData:
    """V, α, β from the body-axis velocity (still air); atmosphere at h = −z_d."""
    altitude = -z_down
    return air_data_in(velocity, altitude, standard_atmosphere(altitude))


def air_data_in(velocity: ca.SX, altitude: ca.SX, atmosphere: AtmosphereState) -> AirData:
    """V, α, β from the air-relative body-axis velocity, in `atmosphere`."""
    u, v, w = velocity[0], velocity[1], velocity[2]
    airspeed = ca.sqrt(u ** 2 + v ** 2 + w ** 2)
    return AirData(
        airspeed=airspeed,
        alpha=ca.atan2(w, u),
        beta=ca.asin(v / airspeed),
        altitude=altitude,
        mach=airspeed / atmosphere.speed_of_sound,
        dynamic_pressure=0.5 * atmosphere.density * airspeed ** 2,
        atmosphere=atmosphere,
    )


@dataclass(frozen=True)
class NondimensionalRates:
    p_hat: ca.SX          # stability-axis roll rate × b/2V
    q_hat: ca.SX          # q c̄/2V
    r_hat: ca.SX          # stability-axis yaw rate × b/2V
    alpha_dot_hat: ca.SX  # α̇ c̄/2V


def nondimensional_rates(
    angular_rate: ca.SX, alpha_dot: ca.SX, air: AirData, geometry: Geometry,
) -> NondimensionalRates:
    p, q, r = angular_rate[0], angular_rate[1], angular_rate[2]
    cos_alpha, sin_alpha = ca.cos(air.alpha), ca.sin(air.alpha)
    # Lateral derivatives are measured in stability axes at the current α.
    p_stability = p * cos_alpha + r * sin_alpha
    r_stability = r * cos_alpha - p * sin_alpha
    longitudinal = geometry.c_bar / (2 * air.airspeed)
    lateral = geometry.b_span / (2 * air.airspeed)
    return NondimensionalRates(
        p_hat=p_stability * lateral,
        q_hat=q * longitudinal,
        r_hat=r_stability * lateral,
        alpha_dot_hat=alpha_dot * longitudinal,
    )


@dataclass(frozen=True)
class Coefficients:
    lift: ca.SX    # CL
    drag: ca.SX    # CD
    pitch: ca.SX   # Cm
    side: ca.SX    # CY
    roll: ca.SX    # Cl, stability axes
    yaw: ca.SX     # Cn, stability axes


def coefficients(
    d: CoefficientDerivatives, air: AirData, rates: NondimensionalRates, controls: Controls,
) -> Coefficients:
    delta_mach = air.mach - d.mach_ref
    alpha, beta = air.alpha, air.beta
    lift_static = d.c_lift_0 + d.c_lift_alpha * alpha + d.c_lift_mach * delta_mach
    lift = (lift_static + d.c_lift_q * rates.q_hat + d.c_lift_alpha_dot * rates.alpha_dot_hat
            + d.c_lift_de * controls.elevator)
    # The polar uses the static lift, so drag does not depend on q̂, α̇̂ or δe.
    drag = d.c_drag_0 + d.c_drag_k * (lift_static - d.c_lift_min_drag) ** 2 + d.c_drag_mach * delta_mach
    pitch = (d.c_m_0 + d.c_m_alpha * alpha + d.c_m_mach * delta_mach + d.c_m_q * rates.q_hat
             + d.c_m_alpha_dot * rates.alpha_dot_hat + d.c_m_de * controls.elevator)
    side = (d.c_y_beta * beta + d.c_y_p * rates.p_hat + d.c_y_r * rates.r_hat
            + d.c_y_da * controls.aileron + d.c_y_dr * controls.rudder)
    roll = (d.c_roll_beta * beta + d.c_roll_p * rates.p_hat + d.c_roll_r * rates.r_hat
            + d.c_roll_da * controls.aileron + d.c_roll_dr * controls.rudder)
    yaw = (d.c_n_beta * beta + d.c_n_p * rates.p_hat + d.c_n_r * rates.r_hat
           + d.c_n_da * controls.aileron + d.c_n_dr * controls.rudder)
    return Coefficients(lift, drag, pitch, side, roll, yaw)


def thrust(propulsion: Propulsion, controls: Controls, air: AirData) -> ca.SX:
    """T = δT T_max (ρ/ρ0)^n, along body x."""
    density_ratio = air.atmosphere.density / SEA_LEVEL_DENSITY
    return controls.throttle * propulsion.thrust_max * density_ratio ** propulsion.thrust_density_exponent


def aerodynamic_force_moment(
    c: Coefficients, air: AirData, geometry: Geometry,
) -> tuple[ca.SX, ca.SX]:
    """Body-axis aerodynamic force (X, Y, Z) and moment (L, M, N).

    Lift and drag act in stability axes at the current α; Cl and Cn are
    stability-axis moments, rotated into body axes about y by α.
    """
    cos_alpha, sin_alpha = ca.cos(air.alpha), ca.sin(air.alpha)
    qs = air.dynamic_pressure * geometry.s_ref
    force = ca.vertcat(
        qs * (c.lift * sin_alpha - c.drag * cos_alpha),
        qs * c.side,
        -qs * (c.lift * cos_alpha + c.drag * sin_alpha),
    )
    moment = ca.vertcat(
        qs * geometry.b_span * (c.roll * cos_alpha - c.yaw * sin_alpha),
        qs * geometry.c_bar * c.pitch,
        qs * geometry.b_span * (c.roll * sin_alpha + c.yaw * cos_alpha),
    )
    return force, moment


def propulsive_force_moment(thrust_force: ca.SX, propulsion: Propulsion) -> tuple[ca.SX, ca.SX]:
    """Thrust along body x, its line z_T below the centre of mass: M = z_T T."""
    return ca.vertcat(thrust_force, 0, 0), ca.vertcat(0, propulsion.thrust_z_offset * thrust_force, 0)
