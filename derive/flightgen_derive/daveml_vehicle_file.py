"""The starter vehicle file of a composed DAVE-ML model (`kind = "daveml"`,
core/vehicles/<model>.toml): what scripts/import-daveml writes, with the
units and the mapping of every variable in comments (docs/daveml.md,
"Flying a model")."""

from __future__ import annotations

import re

from . import daveml_vehicle as dv
from .daveml.model import si_unit


def _number(value: float) -> str:
    text = repr(float(value))
    return text if any(c in text for c in ".eEn") else f"{text}.0"


def _toml(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _key(text: str) -> str:
    return text if re.fullmatch(r"[A-Za-z0-9_-]+", text) else _toml(text)


def vehicle_file_text(c: dv.Composition, name: str, source: str) -> str:
    aero, inertia = c.aero.relative, c.inertia.relative
    lines = [
        f"# DAVE-ML vehicle {c.model!r}: a starter written by scripts/import-daveml; edit it freely",
        "# (docs/daveml.md, \"Flying a model\"). A round-Earth scenario flies it with",
        "#   [vehicle.daveml]",
        "#   file = \"<this file's path from the scenario's folder>\"",
        f"# through the kernel {c.kernel} (the [vehicle] of {c.source}). SI units throughout.",
        f"# The inputs of {aero}, from the air data (air-relative velocity v_a = (u_a, v_a, w_a),",
        "# the body's rates relative to the Earth p, q, r, geodetic altitude h, ρ, speed of sound a):",
    ]
    for v in c.aero.model.inputs:
        if v.name in dv.AIR_INPUTS:
            unit, formula, _ = dv.AIR_INPUTS[v.name]
            lines.append(f"#   {v.name} [{unit}] = {formula}")
        else:
            lines.append(f"#   {v.name} [{si_unit(v).si}]: a control, under [controls]")
    lines.append(f"# Its outputs, with q̄ = ρ |v_a|²/2 (moments moved to the centre of mass by {inertia}'s")
    lines.append("# bodyPositionOfCmWrtMrc r: M_cm = M_mrc − r × F):")
    for v in c.aero.outputs:
        lines.append(f"#   {v.name} [{si_unit(v).si}]: {dv.AERO_MEANING[v.name]}")
    lines += [
        "",
        'kind = "daveml"',
        f"name = {_toml(name)}",
        f"model = {_toml(c.model)}",
        f"source = {_toml(source)}",
    ]
    m, ix, iy, iz, ixy, iyz, ixz = dv.mass_properties(c)
    lines += [
        "",
        f"# Mass properties: {inertia}'s unless both lines below are given (kg; kg·m², products",
        "# positive integrals ∫xy dm …, docs/conventions.md \"Inertia\"):",
        f"# mass = {_number(m)}",
        f"# inertia = {{ ix = {_number(ix)}, iy = {_number(iy)}, iz = {_number(iz)}, "
        f"ixy = {_number(ixy)}, iyz = {_number(iyz)}, ixz = {_number(ixz)} }}",
    ]
    lines += [
        "",
        "# Constant controls, one per input of the model that is not air data; every one needs a value.",
        "[controls]",
    ]
    lines += [f"{_key(v.name)} = 0.0    # {si_unit(v).si}: {aero} varID {v.var_id} (line {v.element.line}), "
              "in SI" for v in c.controls] or ["# (this model has none)"]
    lines += [
        "",
        f"# Constants and limits of {aero} (model.toml vehicle.parameters), at the file's values in SI;",
        "# a scenario's [vehicle.daveml.parameters] replaces them.",
        "[parameters]",
    ]
    lines += [f"{_key(q.label)} = {_number(value)}    # {si_unit(q.variable).si}: {q.meaning} "
              f"(line {q.variable.element.line})"
              for q, value in zip(c.parameters, dv.parameter_defaults(c))] or ["# (none listed)"]
    return "\n".join(lines) + "\n"
