"""Aircraft, trim, linearize and modes against the command line's JSON for
the same request: every key equal, on every shipped vehicle kind."""

import math

import numpy as np
import pytest

import flightgen
from conftest import AIRCRAFT, cli_json


def test_trim_is_the_cli_trim(vehicle_file):
    trim = flightgen.Aircraft.load(vehicle_file).trim()
    assert trim.as_dict() == cli_json("trim", str(vehicle_file))


def test_trim_at_a_condition_is_the_cli_trim():
    path = str(AIRCRAFT / "b747.toml")
    trim = flightgen.Aircraft.load(path).trim(speed=220, altitude=11000, gamma=math.radians(-2))
    expected = cli_json("trim", path, "--speed", "220", "--altitude", "11000", "--gamma", "-2")
    assert trim.as_dict() == expected
    assert trim.from_command_line == ["speed", "altitude", "gamma"]


def test_turning_trim_is_the_cli_trim():
    path = str(AIRCRAFT / "f16.toml")
    trim = flightgen.Aircraft.load(path).trim(turn_rate=math.radians(17.19))
    assert trim.as_dict() == cli_json("trim", path, "--turn-rate", "17.19")
    assert trim.phi_rad > 0.5  # a steep right bank: 0.3 rad/s at 153 m/s


def test_state_and_controls_are_the_trims():
    aircraft = flightgen.Aircraft.shipped("b747")
    trim = aircraft.trim()
    assert trim.state.shape == (len(aircraft.states),)
    assert trim.controls.shape == (len(aircraft.controls),)
    assert trim.state[aircraft.states.index("theta")] == trim.theta_rad
    assert trim.controls[aircraft.controls.index("de")] == trim.elevator_rad


@pytest.mark.parametrize("axes", ["body", "stability"])
def test_linearize_is_the_cli_linear_model(vehicle_file, axes):
    aircraft = flightgen.Aircraft.load(vehicle_file)
    model = aircraft.linearize(aircraft.trim(), axes=axes)
    expected = cli_json("linearize", str(vehicle_file), "--axes", axes)
    np.testing.assert_array_equal(model.A, np.array(expected["A"]))
    np.testing.assert_array_equal(model.B, np.array(expected["B"]))
    assert (model.states, model.state_units) == (expected["states"], expected["state_units"])
    assert (model.inputs, model.input_units) == (expected["inputs"], expected["input_units"])
    assert model.axes == expected["axes"] == axes


def test_modes_are_the_cli_modes(vehicle_file):
    aircraft = flightgen.Aircraft.load(vehicle_file)
    assert aircraft.modes(aircraft.trim()) == cli_json("modes", str(vehicle_file))["modes"]


def test_with_parameters_is_the_cli_set():
    path = str(AIRCRAFT / "f16.toml")
    forward = flightgen.Aircraft.load(path).with_parameters(xcg=0.30)
    assert forward.parameters["xcg"] == 0.30
    expected = cli_json("modes", path, "--set", "xcg=0.30")
    assert forward.modes() == expected["modes"]
    assert forward.trim().set == ["xcg=0.3"]
    # The original is unchanged.
    assert flightgen.Aircraft.load(path).parameters["xcg"] != 0.30


def test_shipped_is_the_file():
    for name in flightgen.Aircraft.shipped_names():
        if "etkin" in name:
            continue
        shipped = flightgen.Aircraft.shipped(name)
        loaded = flightgen.Aircraft.load(AIRCRAFT / f"{name}.toml")
        assert shipped.parameters == loaded.parameters
        assert shipped.trim().alpha_rad == loaded.trim().alpha_rad


def test_parameters_carry_units_and_layout_names():
    aircraft = flightgen.Aircraft.shipped("b747")
    assert aircraft.parameter_units["mass"] == "kg"
    assert set(aircraft.parameters) == set(aircraft.parameter_units)
    assert aircraft.states[:3] == ["u", "v", "w"]
    assert aircraft.state_units[:3] == ["m/s", "m/s", "m/s"]


def test_beyond_limits_warns_with_limits_warn():
    aircraft = flightgen.Aircraft.shipped("b747")
    with pytest.raises(flightgen.AnalysisError):
        aircraft.trim(speed=90, altitude=12192)
    with pytest.warns(UserWarning):
        trim = aircraft.trim(speed=90, altitude=12192, limits="warn")
    assert trim.warnings
