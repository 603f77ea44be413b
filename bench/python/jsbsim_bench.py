"""The JSBSim side of scripts/bench (run with .venv's Python, jsbsim pinned in
derive/requirements.txt).

    python jsbsim_bench.py OUT.json [--quick] SLUG...

For each imported aircraft (its JSBSim name, derive/jsbsim/<slug>.json) it
trims JSBSim as the kind's check data does (`do_simple_trim` 0 at 45° N
heading north, at the first condition of the engine kind:
derive/flightgen_derive/jsbsim/trims.py), then, with the controls held at
the trim:

- times `FGFDMExec.run()`, one step of JSBSim at its own rate, at that
  state: the median over rounds of the time per step;
- times 60 s of flight from that trim, the whole run from Python.

It writes, per aircraft, the condition and state the Rust side trims and
evaluates at (SI, rad) and both timings. Setting up and trimming JSBSim is
not timed.
"""

from __future__ import annotations

import json
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "derive"))

from flightgen_derive.jsbsim import data, trim_check, trims, units  # noqa: E402
from flightgen_derive.jsbsim.oracle import quiet  # noqa: E402

RUN_SECONDS = 60.0


def trimmed(slug: str):
    """A JSBSim of the aircraft trimmed at its kind's first condition."""
    model = data.load(slug)
    knots, feet = trims.CONDITIONS[model["propulsion"]["engines"][0]["type"]][0]
    with quiet():
        return trim_check.trimmed_fdm(model["name"], knots, feet)


def step_ns(fdm, rounds: int, steps: int) -> float:
    """Median over rounds of the wall time of one `run()`, ns."""
    per_step = []
    for _ in range(rounds):
        start = time.perf_counter_ns()
        for _ in range(steps):
            fdm.run()
        per_step.append((time.perf_counter_ns() - start) / steps)
    return statistics.median(per_step)


def run_seconds(slug: str, repeats: int) -> tuple[float, int]:
    """Median wall time (s) of 60 s of flight from the trim, and its steps."""
    times, steps = [], 0
    for _ in range(repeats):
        fdm = trimmed(slug)
        steps = round(RUN_SECONDS / fdm.get_delta_t())
        start = time.perf_counter()
        for _ in range(steps):
            fdm.run()
        times.append(time.perf_counter() - start)
    return statistics.median(times), steps


def measure(slug: str, quick: bool) -> dict:
    fdm = trimmed(slug)
    state = {
        "speed_m_s": fdm["velocities/vt-fps"] * units.FOOT,
        "altitude_m": fdm["position/h-sl-ft"] * units.FOOT,
        "alpha_rad": fdm["aero/alpha-rad"],
        "elevator_rad": fdm["fcs/elevator-pos-rad"],
    }
    dt = fdm.get_delta_t()
    step = step_ns(fdm, 5 if quick else 21, 100 if quick else 1000)
    seconds, steps = run_seconds(slug, 1 if quick else 3)
    return {"slug": slug, "dt_s": dt, **state, "step_ns": step, "run_s": seconds, "run_steps": steps}


def main(argv: list[str]) -> None:
    out, rest = Path(argv[0]), argv[1:]
    quick = "--quick" in rest
    slugs = [a for a in rest if a != "--quick"]
    result = {"run_seconds": RUN_SECONDS, "aircraft": [measure(slug, quick) for slug in slugs]}
    out.write_text(json.dumps(result))


if __name__ == "__main__":
    main(sys.argv[1:])
