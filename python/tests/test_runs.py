"""simulate, sweep and montecarlo: the command line's runs, their CSV
columns as numpy arrays, a dict scenario the same as its file."""

import json
import tomllib

import numpy as np
import pytest

import flightgen
from conftest import AIRCRAFT, SCENARIOS, cli_json
from flightgen import _native

DOUBLET = SCENARIOS / "b747-elevator-doublet.toml"


def csv_columns(text: str) -> dict:
    lines = [line.split(",") for line in text.strip().split("\n")]
    return {name: [row[i] for row in lines[1:]] for i, name in enumerate(lines[0])}


def test_simulate_gives_the_cli_columns():
    run = flightgen.simulate(DOUBLET)
    expected = csv_columns(_native.execute(["simulate", str(DOUBLET), "--csv", "-"]))
    assert list(run.columns) == list(expected)
    for name, values in expected.items():
        if name == "status":
            assert list(run[name]) == values
        else:
            np.testing.assert_array_equal(run[name], np.array(values, dtype=float))
    assert run.summary == {**cli_json("simulate", str(DOUBLET)), "csv": None}
    assert run.stopped is None
    assert run["t"][-1] == 60.0


def test_dict_scenario_flies_as_its_file():
    table = tomllib.loads(DOUBLET.read_text())
    table["vehicle"]["aircraft"] = "b747.toml"  # relative to base_dir
    run = flightgen.simulate(table, base_dir=AIRCRAFT)
    from_file = flightgen.simulate(DOUBLET)
    for name, values in from_file.columns.items():
        np.testing.assert_array_equal(run[name], values)


def test_options_change_the_run():
    rk4 = flightgen.simulate(DOUBLET, integrator="rk4")
    dopri5 = flightgen.simulate(DOUBLET)
    assert rk4.summary["integrator"]["method"] == "rk4"
    assert not np.array_equal(rk4["theta"], dopri5["theta"])
    linear = flightgen.simulate(DOUBLET, linear=True)
    assert "lin_theta" in linear.columns and "lin_theta" not in dopri5.columns


def test_a_run_that_stops_returns_what_it_flew():
    # A body kicked by a 1e300 N·m pitching moment at t = 1.5 s: its state
    # overflows, and the run stops at the step that made it non-finite.
    state = dict.fromkeys(["u", "v", "w", "p", "r", "phi", "theta", "psi", "x_n", "y_e", "z_d"], 0.0)
    diverging = {
        "kind": "scenario",
        "name": "diverging body",
        "duration": 5.0,
        "output_interval": 0.1,
        "vehicle": {"rigid_body": {"mass": 1.0, "g": 0.0, "ix": 1.0, "iy": 1.0, "iz": 1.0, "ixz": 0.0}},
        "initial": {"state": {**state, "q": 1.0}},
        "input": [{"channel": "M", "shape": "step", "start": 1.5, "amplitude": 1e300}],
        "integrator": {"method": "rk4", "step": 0.01},
    }
    with pytest.warns(UserWarning, match="non-finite"):
        run = flightgen.simulate(diverging)
    assert "non-finite" in run.stopped
    assert run["status"][-1] == "stopped" and set(run["status"][:-1]) == {"ok"}
    assert 1.4 <= run["t"][-1] < 1.6


def test_pandas_frame_has_the_columns():
    pytest.importorskip("pandas")
    run = flightgen.simulate(DOUBLET)
    frame = run.to_pandas()
    assert list(frame.columns) == list(run.columns)
    assert len(frame) == len(run["t"])


def test_sweep_is_the_cli_sweep():
    path = str(AIRCRAFT / "b747.toml")
    result = flightgen.sweep(path, speed=(200, 250, 3), altitude=(10000, 11000, 2))
    assert result.summary == cli_json(
        "sweep", path, "--speed", "200:250:3", "--altitude", "10000:11000:2"
    )
    rows = result.rows
    assert len(rows["speed"]) == 3 * 2 * 5  # grid points × five modes
    assert set(rows["mode"]) == {"short_period", "phugoid", "roll", "spiral", "dutch_roll"}


def test_montecarlo_is_the_cli_montecarlo(tmp_path):
    scenario = SCENARIOS / "b747-elevator-doublet-dispersed.toml"
    result = flightgen.montecarlo(scenario, runs=12, seed=3)
    runs_csv = tmp_path / "runs.csv"
    summary = json.loads(
        _native.execute(
            ["montecarlo", str(scenario), "--runs", "12", "--seed", "3", "--json", "--csv", str(runs_csv)]
        )
    )
    assert result.summary == summary
    expected = csv_columns(runs_csv.read_text())
    np.testing.assert_array_equal(result.runs["run"], np.arange(12))
    for name in ("max_abs_alpha", "final_speed"):
        np.testing.assert_array_equal(result.runs[name], np.array(expected[name], dtype=float))
    assert result.bands["t"][0] == 0.0
    other = flightgen.montecarlo(scenario, runs=12, seed=4)
    assert not np.array_equal(other.runs["final_speed"], result.runs["final_speed"])
