"""Shared paths and the command line run in-process (the same code as the
`flightgen` binary: flightgen_cli::execute) for the tests to compare with."""

import json
from pathlib import Path

import pytest

from flightgen import _native

ROOT = Path(__file__).resolve().parents[2]
AIRCRAFT = ROOT / "core" / "aircraft"
SCENARIOS = ROOT / "core" / "scenarios"

# Every vehicle file shipped in core/aircraft/ (the derivative tables are
# linear models, not vehicles).
VEHICLES = sorted(p for p in AIRCRAFT.glob("*.toml") if "etkin" not in p.name)


def cli_json(*args: str) -> dict:
    """`flightgen ARGS… --json`, parsed."""
    return json.loads(_native.execute([*args, "--json"]))


@pytest.fixture(params=VEHICLES, ids=lambda p: p.stem)
def vehicle_file(request) -> Path:
    return request.param
