"""Every aircraft of a JSBSim library through the import, and the imported
aerodynamics against JSBSim's at random states: the table of outcomes in
docs/jsbsim.md (`scripts/import-jsbsim --survey`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from . import oracle, reader
from .errors import JsbsimError
from .importer import import_model

STATES = 200
SPEED = (150.0, 500.0)   # ft/s: any aircraft's aerodynamics are a function there


def outcome(name: str, root: Path, version: str) -> tuple[str, str]:
    """(status, detail): "imported" with the worst relative error against
    JSBSim, "refused" with the importer's error, "jsbsim" if JSBSim itself
    cannot load it."""
    from .aircraft import aerodynamics
    try:
        model = import_model(name, root, version)
    except JsbsimError as problem:
        return "refused", str(problem)
    try:
        with oracle.quiet():
            fdm = oracle.new_fdm(name, str(root))
            aero = aerodynamics(model)
            samples = oracle.sample(fdm, aero, oracle.random_states(np.random.default_rng(7), STATES, SPEED))
    except RuntimeError as problem:
        return "jsbsim", str(problem)
    worst = float(oracle.relative_errors(model, samples, oracle.evaluate(aero, samples)).max())
    return "imported", f"worst relative error {worst:.1e} at {STATES} states"


def survey(root: Path | None, version: str) -> list[tuple[str, str, str]]:
    root = reader.find_root("c172p", None) if root is None else root.resolve()
    names = sorted(p.name for p in (root / "aircraft").iterdir() if (p / f"{p.name}.xml").is_file())
    return [(name, *outcome(name, root, version)) for name in names]
