"""The CasADi side of scripts/bench (run with .venv's Python).

    python casadi_bench.py generate-c DIR          CasADi's own C for every benchmarked kernel
    python casadi_bench.py time INPUTS.json OUT.json

`generate-c` builds the same SX functions derive exports as IR (the kernel
registry, same options) and writes `f.generate()`'s C into DIR. It is run at
bench time only; the C is never part of the library. The F-16 kernels are
built with their tables in CasADi's own form, plain linear interpolants
(`f16_casadi.py`), for the C and for the Python timings alike.

`time` reads the samples the Rust bench drew, evaluates every kernel on them
(for the agreement check), times warm calls from Python, and times trim +
Jacobian + eigenvalues through CasADi's rootfinder for one condition and for
the sweep grid. Functions are built once, before any timing.
"""

from __future__ import annotations

import json
import math
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "derive"))
sys.path.insert(0, str(Path(__file__).resolve().parent))

import casadi as ca  # noqa: E402
import numpy as np  # noqa: E402

import f16_casadi  # noqa: E402
from flightgen_derive import kernels  # noqa: E402
from flightgen_derive.kernels import KERNELS_BY_NAME  # noqa: E402

BENCHMARKED = (
    "rigid_body_xdot", "rigid_body_dxdot_dx", "rigid_body_dxdot_du", "rigid_body_fused",
    "aircraft_xdot", "aircraft_dxdot_dx", "aircraft_dxdot_du", "aircraft_fused",
    *f16_casadi.KERNEL_NAMES,
    # The NESC F-16 imported from DAVE-ML: derive's own SX functions, whose
    # tables already are CasADi linear interpolants (docs/performance.md,
    # "NESC F-16 kernels").
    "nesc_f16_xdot", "nesc_f16_dxdot_dx", "nesc_f16_dxdot_du", "nesc_f16_fused",
)
# Compiled to C for the table lookup benchmark (bench/src/table_lookup.rs) and
# the round Earth's (bench/src/earth_timing.rs), not timed from Python.
C_ONLY = ("table_dlda", "earth_wgs84_xdot")


def build(name: str) -> ca.Function:
    """The CasADi Function benchmarked as kernel `name`."""
    if name in f16_casadi.KERNEL_NAMES:
        return f16_casadi.build(name)
    return KERNELS_BY_NAME[name].build()


def generate_c(directory: str) -> None:
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    for stale in out.glob("*.c"):
        stale.unlink()
    cwd = os.getcwd()
    os.chdir(out)
    try:
        for name in BENCHMARKED + C_ONLY:
            build(name).generate(f"{name}.c", {"with_header": False})
    finally:
        os.chdir(cwd)
    print(f"CasADi {ca.__version__} C for {len(BENCHMARKED + C_ONLY)} kernels in {out}")


def timed(calls_per_round: int, rounds: int, run) -> float:
    """Median seconds per call over rounds."""
    samples = []
    for _ in range(rounds):
        start = time.perf_counter()
        for _ in range(calls_per_round):
            run()
        samples.append((time.perf_counter() - start) / calls_per_round)
    samples.sort()
    return samples[len(samples) // 2]


def kernel_results(spec: dict, quick: bool) -> dict:
    function = build(spec["name"])
    samples = [[np.array(a, dtype=float) for a in sample] for sample in spec["samples"]]
    outputs = []
    for x, u, p in samples:
        result = function(x, u, p)
        result = result if isinstance(result, tuple) else (result,)
        outputs.append([v for r in result for v in ca.DM(r).nonzeros()])
    state = {"k": 0}

    def one():
        x, u, p = samples[state["k"] % len(samples)]
        state["k"] += 1
        function(x, u, p)

    seconds = timed(50 if quick else 300, 5 if quick else 9, one)
    return {"name": spec["name"], "ns": seconds * 1e9, "outputs": outputs}


class Trimmer:
    """Trim by CasADi's rootfinder on (u̇, ẇ, q̇) in (α, δe, δT), θ = α + γ; the
    Jacobian of ẋ by CasADi; eigenvalues by numpy. All functions built once."""

    def __init__(self, params: list[float]):
        model = kernels.aircraft_with_symbols()
        self.params = np.array(params)
        xdot = ca.Function("xdot", [model.x, model.u, model.p], [model.outputs["xdot"]])
        z = ca.SX.sym("z", 3)
        cond = ca.SX.sym("cond", 3)  # speed, altitude, gamma
        speed, altitude, gamma = cond[0], cond[1], cond[2]
        alpha = z[0]
        x = ca.vertcat(speed * ca.cos(alpha), 0, speed * ca.sin(alpha), 0, 0, 0,
                       0, alpha + gamma, 0, 0, 0, -altitude)
        u = ca.vertcat(z[1], 0, 0, z[2])
        p = ca.SX.sym("p", len(params))
        rates = xdot(x, u, p)
        residual = ca.vertcat(rates[0], rates[2], rates[4])
        g = ca.Function("g", [z, ca.vertcat(cond, p)], [residual])
        self.rootfinder = ca.rootfinder("trim", "newton", g, {"abstol": 1e-10, "max_iter": 50})
        jac = ca.Function("linearization", [model.x, model.u, model.p],
                          [ca.jacobian(model.outputs["xdot"], model.x), ca.jacobian(model.outputs["xdot"], model.u)])
        self.jacobian = jac
        self.state = ca.Function("state", [z, cond], [x, u])

    def analyse(self, speed: float, altitude: float, gamma: float = 0.0):
        cond = np.array([speed, altitude, gamma])
        z = self.rootfinder(np.array([0.05, 0.0, 0.5]), np.concatenate([cond, self.params]))
        x, u = self.state(z, cond)
        a, _b = self.jacobian(x, u, self.params)
        a = np.array(a)
        longitudinal = a[np.ix_([0, 2, 4, 7], [0, 2, 4, 7])]
        lateral = a[np.ix_([1, 3, 5, 6], [1, 3, 5, 6])]
        return np.array(z).ravel(), np.linalg.eigvals(longitudinal), np.linalg.eigvals(lateral)


def analysis_results(spec: dict, quick: bool) -> dict:
    trimmer = Trimmer(spec["params"])
    speed, altitude, gamma = spec["trim"]
    z, longitudinal, lateral = trimmer.analyse(speed, altitude, gamma)
    one = timed(10 if quick else 50, 5 if quick else 9, lambda: trimmer.analyse(speed, altitude, gamma))
    grid = spec["sweep"]
    count = len(grid) if not quick else min(len(grid), 500)
    start = time.perf_counter()
    for speed_k, altitude_k in grid[:count]:
        trimmer.analyse(speed_k, altitude_k)
    sweep_seconds = (time.perf_counter() - start) * len(grid) / count

    def eig_list(values):
        return sorted([[float(v.real), float(v.imag)] for v in values])

    return {
        "flightgen_python": flightgen_python_results(spec, quick, one, float(z[0])),
        "trim": [float(v) for v in z],
        "eigenvalues": eig_list(longitudinal) + eig_list(lateral),
        "trim_linearize_eig_ns": one * 1e9,
        "sweep_seconds": sweep_seconds,
        "sweep_timed_conditions": count,
    }


def flightgen_python_results(spec: dict, quick: bool, casadi_seconds: float, casadi_alpha: float):
    """The flightgen Python package in this same process, where .venv has it
    (scripts/bench builds it, release): trim + linearize + modes at the
    benchmark's condition beside CasADi's, and aircraft_xdot over 10,000
    points through its batched kernels from numpy."""
    try:
        import flightgen
    except ImportError:
        return None
    aircraft = flightgen.Aircraft.shipped("b747")
    assert list(aircraft.parameters.values()) == list(spec["params"]), "the bench's 747 is b747.toml"
    speed, altitude, gamma = spec["trim"]

    def analyse():
        trim = aircraft.trim(speed=speed, altitude=altitude, gamma=gamma)
        aircraft.linearize(trim)
        aircraft.modes(trim)
        return trim

    alpha = analyse().alpha_rad
    assert abs(alpha - casadi_alpha) < 1e-8, f"trim α {alpha} differs from CasADi's {casadi_alpha}"
    one = timed(100 if quick else 1000, 5 if quick else 9, analyse)
    trim = analyse()
    rng = np.random.default_rng(7)
    points = 10_000
    x = trim.state * (1 + rng.uniform(-0.05, 0.05, (points, trim.state.size)))
    u = np.tile(trim.controls, (points, 1))
    p = np.tile(np.array(spec["params"]), (points, 1))
    batch = timed(3 if quick else 10, 5 if quick else 9, lambda: flightgen.kernels.aircraft_xdot(x, u, p))
    return {
        "trim_linearize_modes_ns": one * 1e9,
        "speedup_over_casadi_python": casadi_seconds / one,
        "xdot_batch_points": points,
        "xdot_batch_ns_per_point": batch / points * 1e9,
    }


def time_all(inputs_path: str, output_path: str) -> None:
    spec = json.loads(Path(inputs_path).read_text())
    quick = bool(spec.get("quick"))
    result = {
        "casadi_version": ca.__version__,
        "kernels": [kernel_results(kernel, quick) for kernel in spec["kernels"]],
        "analysis": analysis_results(spec, quick),
    }
    Path(output_path).write_text(json.dumps(result))


def main(argv: list[str]) -> int:
    if len(argv) == 2 and argv[0] == "generate-c":
        generate_c(argv[1])
        return 0
    if len(argv) == 3 and argv[0] == "time":
        time_all(argv[1], argv[2])
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
