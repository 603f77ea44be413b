"""JSBSim as the oracle of the import: set a state in JSBSim, read what its
aerodynamics used and computed, evaluate the import at the same inputs.

A state is set through JSBSim's initial conditions and `run_ic()` (one pass
of every model at dt = 0): ic/u-fps, v, w, ic/p-rad_sec, q, r, ic/h-sl-ft
and the commands fcs/*-cmd-norm. The import is then given JSBSim's own air
data at that state (velocities/*-aero, q̄, Mach, density, α̇, β̇, h/b) and
its own flight-control positions and states (aero/cl-squared …), so that
neither the atmospheres' constants nor the FCS enter the comparison of the
aerodynamics. Used by the tests and by `scripts/import-jsbsim --survey`.
"""

from __future__ import annotations

import contextlib
import os

import numpy as np
import casadi as ca

from . import units
from .aircraft import Aerodynamics

AIR_PROPERTIES = ("velocities/u-aero-fps", "velocities/v-aero-fps", "velocities/w-aero-fps",
                  "velocities/p-aero-rad_sec", "velocities/q-aero-rad_sec", "velocities/r-aero-rad_sec",
                  "position/h-sl-ft", "atmosphere/rho-slugs_ft3", "atmosphere/a-fps", "aero/qbar-psf",
                  "velocities/mach", "aero/alphadot-rad_sec", "aero/betadot-rad_sec", "aero/h_b-mac-ft",
                  "aero/h_b-cg-ft")
AIR_SCALE = (units.FOOT,) * 3 + (1.0,) * 3 + (units.FOOT, units.SLUG_PER_CUBIC_FOOT, units.FOOT, units.PSF,
                                              1.0, 1.0, 1.0, 1.0, 1.0)
OUTPUTS = ("forces/fbx-aero-lbs", "forces/fby-aero-lbs", "forces/fbz-aero-lbs",
           "moments/l-aero-lbsft", "moments/m-aero-lbsft", "moments/n-aero-lbsft")
COMMANDS = ("fcs/elevator-cmd-norm", "fcs/aileron-cmd-norm", "fcs/rudder-cmd-norm")


@contextlib.contextmanager
def quiet():
    """JSBSim writes its banner and the 737's socket errors to the process's
    own stdout and stderr, below Python's streams: both go to /dev/null."""
    saved = [os.dup(1), os.dup(2)]
    with open(os.devnull, "w") as null:
        os.dup2(null.fileno(), 1), os.dup2(null.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved[0], 1), os.dup2(saved[1], 2)
            os.close(saved[0]), os.close(saved[1])


def new_fdm(name: str, root: str | None = None):
    """A quiet FGFDMExec with the aircraft loaded (root: the wheel's)."""
    import jsbsim
    fdm = jsbsim.FGFDMExec(root)
    fdm.set_debug_level(0)
    if not fdm.load_model(name):
        raise RuntimeError(f"JSBSim cannot load {name!r}")
    return fdm


def random_states(rng: np.random.Generator, count: int, speed: tuple[float, float]) -> list[dict[str, float]]:
    """In-envelope initial conditions: α −6°…17°, β ±8.5°, rates ±0.5 rad/s,
    half of them in ground effect (5…60 ft), commands over their range."""
    states = []
    for _ in range(count):
        vt, alpha, beta = rng.uniform(*speed), rng.uniform(-0.1, 0.3), rng.uniform(-0.15, 0.15)
        state = {"ic/u-fps": vt * np.cos(alpha) * np.cos(beta), "ic/v-fps": vt * np.sin(beta),
                 "ic/w-fps": vt * np.sin(alpha) * np.cos(beta),
                 "ic/h-sl-ft": rng.uniform(5, 60) if rng.uniform() < 0.5 else rng.uniform(100, 30000)}
        state.update({f"ic/{axis}-rad_sec": rng.uniform(-0.5, 0.5) for axis in "pqr"})
        state.update({command: rng.uniform(-1, 1) for command in COMMANDS})
        states.append(state)
    return states


def sample(fdm, aero: Aerodynamics, states: list[dict[str, float]]) -> dict[str, np.ndarray]:
    """JSBSim at each state: the import's inputs (air SI, positions, states)
    and JSBSim's force (lbf) and moment (lbf·ft)."""
    rows: dict[str, list] = {"air": [], "positions": [], "states": [], "jsbsim": []}
    for state in states:
        for name, value in state.items():
            fdm[name] = value
        fdm.run_ic()
        rows["air"].append([fdm[p] * s for p, s in zip(AIR_PROPERTIES, AIR_SCALE)])
        rows["positions"].append([fdm[p] for p in aero.positions])
        rows["states"].append([fdm[p] for p in aero.states])
        rows["jsbsim"].append([fdm[p] for p in OUTPUTS])
    return {k: np.array(v, dtype=float).reshape(len(states), -1) for k, v in rows.items()}


def evaluate(aero: Aerodynamics, samples: dict[str, np.ndarray]) -> np.ndarray:
    """The import at every sample, in JSBSim's units (lbf, lbf·ft), batched with casadi map."""
    n = samples["air"].shape[0]
    mapped = aero.function.map(n)
    args = [ca.DM(samples[k].T) if samples[k].shape[1] else ca.DM(0, n) for k in ("air", "positions", "states")]
    force, moment = mapped(*args)
    return np.vstack([np.array(force) / units.POUND_FORCE,
                      np.array(moment) / (units.POUND_FORCE * units.FOOT)]).T


def relative_errors(model: dict, samples: dict[str, np.ndarray], ours: np.ndarray) -> np.ndarray:
    """|ours − JSBSim| / max(|JSBSim|, 1e-6 · q̄S·ℓ) per sample and axis (ℓ = 1
    for forces, b, c̄, b for the moments): relative, with a floor far below
    every term so that a component that is ~0 does not divide by 0."""
    metrics = model["metrics"]["properties"]
    qs = samples["air"][:, 9] / units.PSF * metrics["Sw-sqft"]
    lengths = (1.0, 1.0, 1.0, metrics["bw-ft"] or 1.0, metrics["cbarw-ft"] or 1.0, metrics["bw-ft"] or 1.0)
    floor = 1e-6 * np.column_stack([qs * length for length in lengths])
    reference = samples["jsbsim"]
    return np.abs(ours - reference) / np.maximum(np.abs(reference), np.maximum(floor, 1e-300))
