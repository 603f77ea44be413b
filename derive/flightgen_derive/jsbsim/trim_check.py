"""An imported aircraft's trims and modes against JSBSim's own (jsbsim==1.3.3).

JSBSim flies a rotating WGS-84 Earth; the vehicle a flat one. To compare
like with like, JSBSim is set at 45° N geodetic, heading north (the Coriolis
force is then sideways, outside the longitudinal trim), at or below
15,000 ft, and the vehicle is given:

- g = the effective gravity JSBSim's trim balanced: |(X, Z)| of its total
  non-gravitational body force (forces/fb?-total-lbs) over its mass. That is
  gravitation (accelerations/gravity-ft_sec2, J2) less the centrifugal term
  of the Earth's rotation and the curvature of a level path (V²/r), about
  0.17% below gravitation at 45° N; gravitation alone would move α by
  ~1e-4 rad, half the tolerance;
- the altitude at which US 1976 has JSBSim's density (JSBSim's atmosphere
  differs by ~7e-6 at the same altitude; the altitudes then differ by < 1 ft);
- JSBSim's true airspeed.

JSBSim's trim is `do_simple_trim` 0 (α, throttle, pitch trim; elevator
command 0). A glider has no throttle and JSBSim's trim then fails (udot is
not trimmable; the gamma fallback is not reachable from Python), so a
glide is trimmed on JSBSim's own equations instead: Newton on (α, γ,
elevator command) over the accelerations `run_ic` gives.

The modes: eigenvalues of the longitudinal block (Vt, α, θ, q) and the
lateral block (β, φ, p, r) of JSBSim's FGLinearization A (ψ, position and
engine states dropped: the vehicle's flat Earth has no position dynamics
but density, and no engine state) against the (u, w, q, θ) and (v, p, r, φ)
blocks of the vehicle's ∂ẋ/∂x: the same modes in other coordinates.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from .. import atmosphere, project, rigid_body
from . import aircraft as jsb_aircraft, data, units, vehicle as jsb_vehicle
from .aircraft import Properties
from .oracle import new_fdm
from .steady_fcs import SteadyFcs

KNOT = 1852.0 / 3600.0 / units.FOOT   # ft/s
LONGITUDINAL, LATERAL = ("Vt", "Alpha", "Theta", "Q"), ("Beta", "Phi", "P", "R")
OUR_LONGITUDINAL, OUR_LATERAL = (0, 2, 4, 7), (1, 3, 5, 6)   # (u, w, q, θ), (v, p, r, φ)
PISTON_START = {"fcs/mixture-cmd-norm": 0.87, "propulsion/magneto_cmd": 3, "propulsion/starter_cmd": 1}


@dataclass
class Trim:
    """One trim, in JSBSim's units (rad, lbf, ft, ft/s), and its modes."""

    alpha: float
    theta: float
    elevator: float
    thrust: float
    gamma: float
    short_period: complex = 0j
    dutch_roll: complex = 0j
    extra: dict = field(default_factory=dict)


def _set_condition(fdm, knots: float, feet: float, gamma_deg: float) -> None:
    """45° N heading north, where JSBSim's Earth compares with a flat one (module docstring)."""
    for name, value in (("ic/lat-geod-deg", 45.0), ("ic/long-gc-deg", 0.0), ("ic/psi-true-deg", 0.0),
                        ("ic/h-sl-ft", feet), ("ic/vt-fps", knots * KNOT), ("ic/gamma-deg", gamma_deg),
                        ("ic/beta-deg", 0.0)):
        fdm[name] = value
    fdm.run_ic()


def start_engines(fdm, piston: bool) -> None:
    """All engines running; a piston engine needs its mixture, magnetos and
    starter and a few steps before JSBSim's trim can use its throttle."""
    fdm["propulsion/set-running"] = -1
    if piston:
        for name, value in PISTON_START.items():
            fdm[name] = value
        for _ in range(10):
            fdm.run()
    fdm.run_ic()


def _glide(fdm, gamma_deg: float) -> None:
    """JSBSim's equations at rest in the wind frame: Newton on (α, γ,
    elevator command) to zero (u̇, ẇ, q̇) of `run_ic`, with a forward-difference
    Jacobian (JSBSim's trim cannot do it: no throttle)."""
    names = ("ic/alpha-rad", "ic/gamma-rad", "fcs/elevator-cmd-norm")
    x = np.array([0.05, math.radians(gamma_deg), 0.0])

    def residual(v: np.ndarray) -> np.ndarray:
        fdm["ic/gamma-rad"], fdm["ic/alpha-rad"], fdm[names[2]] = v[1], v[0], v[2]
        fdm.run_ic()
        return np.array([fdm["accelerations/udot-ft_sec2"], fdm["accelerations/wdot-ft_sec2"],
                         fdm["accelerations/qdot-rad_sec2"]])

    for _ in range(30):
        r = residual(x)
        if np.max(np.abs(r[:2])) < 1e-9 and abs(r[2]) < 1e-11:
            break
        jac = np.column_stack([(residual(x + dx) - r) / 1e-7 for dx in np.eye(3) * 1e-7])
        x = x - np.linalg.solve(jac, r)
    residual(x)


def trimmed_fdm(name: str, knots: float, feet: float, glide: bool = False):
    """A JSBSim of the aircraft in its longitudinal trim (or, for a glider,
    its glide) at 45° N heading north."""
    fdm = new_fdm(name)
    _set_condition(fdm, knots, feet, -3.0 if glide else 0.0)
    if glide:
        _glide(fdm, -3.0)
    else:
        start_engines(fdm, any(e["type"] == "piston_engine" for e in data.load(name)["propulsion"]["engines"]))
        fdm["simulation/do_simple_trim"] = 0
    return fdm


def jsbsim_trim(name: str, knots: float, feet: float, glide: bool = False) -> tuple[Trim, dict]:
    """JSBSim's longitudinal trim (or, for a glider, its glide) at 45° N
    heading north (`trimmed_fdm`), and its linearization there
    (FGLinearization A; not for an aircraft without engine, on which it
    crashes)."""
    import jsbsim
    fdm = trimmed_fdm(name, knots, feet, glide)
    count = fdm.get_propulsion().get_num_engines()
    mass = fdm["inertia/mass-slugs"]
    condition = {k: fdm[k] for k in ("velocities/vt-fps", "position/h-sl-ft", "atmosphere/rho-slugs_ft3",
                                     "atmosphere/a-fps", "accelerations/gravity-ft_sec2",
                                     "accelerations/udot-ft_sec2", "accelerations/wdot-ft_sec2",
                                     "accelerations/qdot-rad_sec2")}
    condition["states"] = {k: fdm[k] for k in jsb_aircraft.aerodynamics(data.load(name)).states}
    condition["g_effective"] = math.hypot(fdm["forces/fbx-total-lbs"], fdm["forces/fbz-total-lbs"]) / mass
    trim = Trim(fdm["aero/alpha-rad"], fdm["attitude/theta-rad"], fdm["fcs/elevator-pos-rad"],
                sum(fdm[f"propulsion/engine[{i}]/thrust-lbs"] for i in range(count)), fdm["flight-path/gamma-rad"])
    if not count:  # FGLinearization of an aircraft without engine crashes the process (1.3.3: SIGSEGV)
        return trim, condition
    lin = jsbsim.FGLinearization(fdm)
    a, names = np.array(lin.state_space[0]), list(lin.x_names)
    condition["A"], condition["x_names"] = a, names
    trim.short_period, trim.dutch_roll = modes(_block(a, names, LONGITUDINAL), _block(a, names, LATERAL))
    return trim, condition


def _block(a: np.ndarray, names: list[str], wanted: tuple[str, ...]) -> np.ndarray:
    """The rows and columns of the named states, in that order."""
    index = [names.index(n) for n in wanted]
    return a[np.ix_(index, index)]


def modes(longitudinal: np.ndarray, lateral: np.ndarray) -> tuple[complex, complex]:
    """The short period (the longitudinal block's faster oscillation) and the
    Dutch roll (the lateral block's oscillation), upper half-plane; NaN where
    the block has no oscillation (an overdamped mode cannot be matched)."""
    def fastest_pair(a: np.ndarray) -> complex:
        pairs = [e for e in np.linalg.eigvals(a) if e.imag > 1e-6]
        return max(pairs, key=abs) if pairs else complex("nan")
    return fastest_pair(longitudinal), fastest_pair(lateral)


def altitude_of_density(density: float) -> float:
    """The altitude (m) at which US 1976 has this density (kg/m³): Newton."""
    h = ca.SX.sym("h")
    rho = atmosphere.standard_atmosphere(h).density
    f = ca.Function("density", [h], [rho, ca.jacobian(rho, h)])
    altitude = 0.0
    for _ in range(20):
        value, slope = (float(v) for v in f(altitude))
        altitude -= (value - density) / slope
        if abs(value / density - 1) < 1e-15:
            break
    return altitude


class Ours:
    """The vehicle's kernels for one aircraft: its steady-trim residual with
    exact Jacobians in z and c, and its fused ∂ẋ/∂x; also, to explain a
    difference in the modes, ẋ with the α̇, β̇ and JSBSim-state inputs the
    vehicle sets to 0 (`jsbsim_like`)."""

    def __init__(self, name: str) -> None:
        self.model = data.load(name)
        self.vehicle = jsb_vehicle.vehicle_of(self.model)
        prefix = project.Naming.of(self.vehicle).prefix
        kernels = {k.name.removeprefix(prefix + "_"): k for k in project.vehicle_kernels(self.vehicle)}
        m = kernels["trim_steady"].model()
        z, c, r = m.other_inputs["z"], m.other_inputs["c"], m.outputs["r"]
        self.residual = ca.Function("r", [z, c, m.p], [r, ca.jacobian(r, z), ca.jacobian(r, c), m.outputs["x_trim"]])
        self.fused = kernels["fused"].build()
        self.engines = len(self.model["propulsion"]["engines"])

    def parameters(self, g: float, thrust_max: float | None = None) -> np.ndarray:
        """The defaults, with g (m/s²) and, where the import's law gives no
        thrust (a variable-pitch propeller: 0), a stand-in maximum (N)."""
        p = np.array([q.default for q in self.vehicle.parameters])
        p[-1] = g
        if thrust_max is not None:
            p[:self.engines] = thrust_max
        return p

    def trim(self, speed: float, altitude: float, p: np.ndarray, glide: bool = False) -> tuple[np.ndarray, np.ndarray, float]:
        """Newton with the exact Jacobian: level flight (unknowns α, β, the
        controls) or, for a glider, a glide at throttle 0 (the throttle's
        column replaced by γ's). Returns z, the trimmed state and γ."""
        z, c = np.array([0.05, 0, 0, 0, 0, 0 if glide else 0.5]), np.array([speed, altitude, 0.0, 0.0, 0.0])
        for _ in range(30):
            r, dr_dz, dr_dc, x = (np.array(v) for v in self.residual(z, c, p))
            r = r.ravel()
            if np.max(np.abs(r)) < 1e-12:
                return z, x.ravel(), float(c[2])
            jac = np.column_stack([dr_dz[:, :5], dr_dc[:, 2] if glide else dr_dz[:, 5]])
            step = np.linalg.solve(jac, r)
            z[:5] -= step[:5]
            if glide:
                c[2] -= step[5]
            else:
                z[5] -= step[5]
        raise RuntimeError(f"{self.model['name']}: our trim did not converge (residual {r})")

    def modes(self, x: np.ndarray, z: np.ndarray, p: np.ndarray) -> tuple[complex, complex]:
        """Short period and Dutch roll of the fused kernel's ∂ẋ/∂x at the trim."""
        a = np.array(self.fused(x, z[2:], p)[1])
        return modes(a[np.ix_(OUR_LONGITUDINAL, OUR_LONGITUDINAL)], a[np.ix_(OUR_LATERAL, OUR_LATERAL)])


def _force_moment(model: dict, air: ca.SX, controls: ca.SX, thrust_max: ca.SX,
                  held: dict[str, float]) -> tuple[ca.SX, ca.SX]:
    """vehicle.force_moment with JSBSim's states held at given values (the
    vehicle holds them at 0; aero/cl-squared is closed as there)."""
    states: dict[str, ca.SX] = {}
    overrides = {prop: controls[k] for k, (_, prop) in enumerate(jsb_vehicle.ROLE_PROPERTIES)}
    commands = {}
    for k in range(len(model["propulsion"]["engines"])):
        for name in ("fcs/throttle-cmd-norm", "fcs/throttle-pos-norm"):
            commands[f"{name}[{k}]"] = controls[3]
            commands.setdefault(name, controls[3])
    fcs = SteadyFcs(model, commands, overrides, jsb_vehicle._states(model, states))
    props = Properties(model, air, fcs.resolve)
    fcs.props = props
    force, moment = jsb_aircraft.force_and_moment(model, props)
    fixed = [n for n in held if n in states and n != "aero/cl-squared"]
    if fixed:
        symbols, values = ca.vertcat(*[states[n] for n in fixed]), ca.DM([held[n] for n in fixed])
        force, moment = ca.substitute(force, symbols, values), ca.substitute(moment, symbols, values)
    force, moment = jsb_vehicle._close_states(model, props, force, moment, states)
    if model["propulsion"]["engines"]:
        t_force, t_moment = jsb_aircraft.thrust(model, controls[3] * thrust_max)
        force, moment = force + t_force, moment + t_moment
    return force, moment


def _steady_positions(model: dict, air: ca.SX) -> ca.SX:
    """The three role positions the steady flight controls give from the
    air data with every command 0: their slope in the state is the
    feedback JSBSim flies (the 737's and the f15's yaw dampers)."""
    fcs = SteadyFcs(model, {}, {}, jsb_vehicle._states(model, {}))
    fcs.props = Properties(model, air, fcs.resolve)
    return ca.vertcat(*[fcs.resolve({"property": prop, "at": "trim_check"})
                        for _, prop in jsb_vehicle.ROLE_PROPERTIES])


def jsbsim_like_jacobian(ours: Ours, x0: np.ndarray, u0: np.ndarray, p0: np.ndarray, held: dict[str, float],
                         alpha_dot: bool = True, feedback: bool = True) -> np.ndarray:
    """∂ẋ/∂x as JSBSim's linearization computes it, to explain where the
    vehicle's modes differ: the steady flight controls' feedback of the state
    into the surfaces (f_x + f_u K: the 737's and f15's yaw dampers), JSBSim's
    states held at its values, and its α̇ and β̇: FGAuxiliary takes them from
    the previous pass's accelerations and FGStateSpace stops its passes as
    soon as the states' sum is unchanged (at once: integration is
    suspended), so the force rows see no α̇ and the moment rows the α̇ of
    one pass without it: rows 3–5 of A = A0 + f_α̇ α_x A0 (A0 without α̇).
    This reproduces JSBSim's modes to 1e-6 (737), 2e-3 (f15, whose CLadot
    is large), 7e-3 (c172p); the fixed point (I − f_α̇ α_x)⁻¹ A0 does not
    for the f15 (6%). With neither option and `held` empty it is the fused kernel's."""
    model, v = ours.model, ours.vehicle
    x, u, p = ca.SX.sym("x", 12), ca.SX.sym("u", 4), ca.SX.sym("p", len(v.parameters))
    rates = ca.SX.sym("rates", 2)
    body = rigid_body.RigidBodyState.from_vector(x)
    altitude = -body.position[2]
    atm = atmosphere.standard_atmosphere(altitude)
    air = project.Air(body.velocity, body.angular_rate, altitude, atm.density, atm.speed_of_sound)
    air_vector = jsb_vehicle.vehicle_air(air, model["metrics"]["properties"])
    air_vector = ca.vertcat(air_vector[:11], rates, air_vector[13:])
    force, moment = _force_moment(model, air_vector, u, p[:ours.engines], held)
    mass, inertia = v.mass_inertia({name: p[k] for k, name in enumerate(v.parameter_names)})
    xdot = rigid_body.state_derivative(x, force, moment, mass, p[-1], inertia)
    angles = ca.vertcat(air.alpha, air.beta)
    gains = ca.jacobian(_steady_positions(model, air_vector), x)
    f = ca.Function("f", [x, u, p, rates],
                    [ca.jacobian(xdot, x), ca.jacobian(xdot, u)[:, :3], ca.jacobian(xdot, rates),
                     ca.jacobian(angles, x), gains])
    f_x, f_u, f_rates, angles_x, k = (np.array(m) for m in f(x0, u0, p0, np.zeros(2)))
    a = f_x + (f_u @ k if feedback else 0.0)
    if alpha_dot:
        a = np.vstack([a[:3], a[3:6] + (f_rates @ angles_x @ a)[3:6], a[6:]])
    return a
